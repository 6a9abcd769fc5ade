#include "core/study/study_run.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "core/gait/gait_summary.h"

namespace gaitapp {

double forceIntegralOf(const GaitResult& r, const std::vector<int>& muscles) {
  double s = 0;
  for (int m : muscles) s += forceIntegral(r, m);
  return s;
}

StudyResult runStudy(const Study& study, const StudyRunOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  std::ostream& progress = options.progress ? *options.progress : std::cout;
  StudyResult res;
  // The normal gait: the healthy model at the study's initial parameters.
  const Eigen::VectorXd p0 = study.initialParameters();
  PipelineWorkspace ws0(*study.healthy);
  try {
    res.normal = study.healthy->evaluate(p0, ws0);
  } catch (const InputError& e) {
    // A foot setting the plan cannot meet (l_s, mtp_to): at its line in the study.
    const PropertyMap& pipeline = study.spec.pipeline;
    if (e.loc().file.empty() && pipeline.has(e.loc().element)) throw InputError(pipeline.locOf(e.loc().element), e.message());
    throw;
  }
  for (const auto& w : res.normal.warnings) std::fprintf(stderr, "gaitapp: warning: normal gait: %s\n", w.c_str());
  char line[160];
  std::snprintf(line, sizeof line, "normal gait: %.3f m/s, cycle %.3f s, %d frames, %.3f s\n", res.normal.speed,
                res.normal.cycleTime, res.normal.nframe(), res.normal.wallSeconds);
  progress << line << std::flush;
  res.weakForceIntegralNormal = forceIntegralOf(res.normal, study.weakness.muscles);

  // The pathological gait: the outer optimization over p with the weakened model.
  if (study.optimizes()) {
    OuterOptions outer = study.outer;
    if (options.threads > 0) outer.threads = options.threads;
    if (options.progress) outer.progress = options.progress;
    const int threads = outer.threads > 0 ? outer.threads : std::max(1u, std::thread::hardware_concurrency());
    // The variables: p and the settings the study bounds (core/study/setting_variables.h).
    const std::vector<PlanParameter> variables = optimizationParameters(*study.planner, study.variables);
    const OuterConstraints constraints = settingConstraints(*study.planner, study.variables);
    std::vector<std::unique_ptr<PipelineWorkspace>> ws;
    for (int t = 0; t < std::min(threads, static_cast<int>(variables.size()) + 1); ++t)
      ws.push_back(std::make_unique<PipelineWorkspace>(*study.weakened));
    const GaitPipeline& weakened = *study.weakened;
    res.optimization = optimizeGait(
        variables, *study.objective,
        [&](const Eigen::VectorXd& x, int thread) { return evaluateWithSettings(weakened, study.variables, x, *ws[thread]); },
        outer, constraints);
    const GaitResult& patho = res.optimization->best;
    for (const auto& w : patho.warnings) std::fprintf(stderr, "gaitapp: warning: pathological gait: %s\n", w.c_str());
    if (!res.optimization->constraintNames.empty()) constraints.values(patho.p, res.constraintsFinal);
    res.weakForceIntegralPathological = forceIntegralOf(patho, study.weakness.muscles);
  }
  // Feasibility is a result (docs/study.md): the reported gait against the limits.
  FeasibilityLimits limits;
  limits.reserveFraction = study.spec.reserveLimitFraction;
  res.feasibility = assessFeasibility(*study.model, res.reported(), limits);
  res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace gaitapp
