#pragma once
// The study's objective J = sum_i w_i J_i(GaitResult) (paper eq. 9: the weakened muscles'
// force integral plus the penalty alpha), built from the registry's `objectives` catalog.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/registry.h"
#include "core/objective/objective.h"
#include "core/study/study_spec.h"

namespace gaitapp {

class CompositeObjective {
 public:
  /// Creates each term from the registry (an unknown type throws InputError at its element,
  /// listing the registered names) and binds it to the context. No specs throws InputError at
  /// `where` (the study's <optimizer>, say).
  CompositeObjective(const Registry& registry, const std::vector<ObjectiveSpec>& specs,
                     const ObjectiveContext& context, const SourceLoc& where = {});

  int nterm() const { return static_cast<int>(terms_.size()); }
  /// Term labels (the objectives' label()), in study order.
  const std::vector<std::string>& labels() const { return labels_; }
  /// Term weights w_i.
  const Eigen::VectorXd& weights() const { return weights_; }

  /// Writes the unweighted term values J_i (nterm) and returns sum w_i J_i. Throws
  /// NumericalError if a term is not finite. Thread-safe (the terms are const).
  double evaluate(const GaitResult& result, Eigen::VectorXd& terms) const;

 private:
  std::vector<std::unique_ptr<Objective>> terms_;
  std::vector<std::string> labels_;
  Eigen::VectorXd weights_;  // nterm
};

}  // namespace gaitapp
