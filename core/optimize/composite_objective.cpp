#include "core/optimize/composite_objective.h"

#include <cmath>

namespace gaitapp {

CompositeObjective::CompositeObjective(const Registry& registry, const std::vector<ObjectiveSpec>& specs,
                                       const ObjectiveContext& context, const SourceLoc& where) {
  if (specs.empty()) throw InputError(where, "the study has no <objectives> to optimize");
  weights_.resize(static_cast<Eigen::Index>(specs.size()));
  for (size_t i = 0; i < specs.size(); ++i) {
    const ObjectiveSpec& s = specs[i];
    if (!std::isfinite(s.weight)) throw InputError(s.loc, "objective weight must be finite");
    // The factory sees the element's location in the PropertyMap it is given.
    PropertyMap props = s.properties;
    if (props.loc.file.empty() && props.loc.line == 0) props.loc = s.loc;
    std::unique_ptr<Objective> o = registry.objectives.create(s.type, s.loc, props);
    std::vector<std::string> known;
    for (const ParamDoc& d : registry.objectives.info(s.type, s.loc).params) known.push_back(d.name);
    rejectUnknownKeys(s.properties, known, "<objective type=\"" + s.type + "\">");
    o->bind(context);
    labels_.push_back(o->label());
    weights_[static_cast<Eigen::Index>(i)] = s.weight;
    terms_.push_back(std::move(o));
  }
}

double CompositeObjective::evaluate(const GaitResult& result, Eigen::VectorXd& terms) const {
  terms.resize(nterm());
  double J = 0;
  for (int i = 0; i < nterm(); ++i) {
    terms[i] = terms_[i]->evaluate(result);
    if (!std::isfinite(terms[i]))
      throw NumericalError("objective", 0.0, labels_[i], "value is " + std::to_string(terms[i]));
    J += weights_[i] * terms[i];
  }
  return J;
}

}  // namespace gaitapp
