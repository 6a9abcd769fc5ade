#pragma once
// The run stage of a study (docs/architecture.md): const Study -> StudyResult, a typed
// struct; the files (normal/, pathological/, optimization.sto, summary.json) and the report
// are free functions over it (study_outputs.h, core/report/study_report.h).
#include <iosfwd>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/gait/gait_feasibility.h"
#include "core/gait/gait_result.h"
#include "core/optimize/outer_optimizer.h"
#include "core/study/study_compile.h"

namespace gaitapp {

struct StudyRunOptions {
  int threads = 0;                  // optimizer threads; 0: the study's <threads> (0 there: the cores)
  std::ostream* progress = nullptr; // the normal-gait line and the optimizer's; nullptr: std::cout
};

struct StudyResult {
  GaitResult normal;                              // the healthy model at the initial p
  std::optional<OptimizationResult> optimization; // with <optimizer>: best = the pathological gait
  Eigen::VectorXd constraintsFinal;               // m: the planner's g(p) at the pathological p
  double weakForceIntegralNormal = 0;             // N s: the weakened muscles' force integral
  double weakForceIntegralPathological = 0;       // N s (with <optimizer>)
  double wallSeconds = 0;                         // s: the whole study (set by the caller that timed it)
  Feasibility feasibility;                        // of the reported gait (pathological if any, else normal)

  /// The reported gait: the pathological one when the study optimized, else the normal one.
  const GaitResult& reported() const { return optimization ? optimization->best : normal; }

  const GaitResult* pathological() const { return optimization ? &optimization->best : nullptr; }
  /// Ctrl-C stopped the optimization: the results are the best so far.
  bool interrupted() const { return optimization && optimization->interrupted; }
};

/// Runs the study: the normal gait (healthy pipeline, initial p), then, with an <optimizer>,
/// the outer optimization of the weakened pipeline over p. Warnings go to stderr. Throws
/// InputError / NumericalError when the normal gait cannot be computed (a foot setting
/// named at its study line).
StudyResult runStudy(const Study& study, const StudyRunOptions& options = {});

/// Integral over the cycle of the given muscles' forces (trapezoid), N s.
double forceIntegralOf(const GaitResult& r, const std::vector<int>& muscles);

}  // namespace gaitapp
