// The outer optimizer's settings and progress line, and optimizeGait, which runs the Ipopt
// driver of libgaitapp_optimize.so (core/optimize/ipopt_optimizer.cpp), loaded on first use.
#include "core/optimize/outer_optimizer.h"

#include <cstdio>

#include "core/common/error.h"
#include "core/optimize/optimizer_module.h"
#include "core/plugin/module_loader.h"

namespace gaitapp {

OuterOptions OuterOptions::fromSpec(const OptimizerSpec& spec) {
  OuterOptions o;
  o.maxIterations = spec.maxIterations;
  o.tolerance = spec.tolerance;
  o.objectiveThreshold = spec.objectiveThreshold;
  o.finiteDifferenceStep = spec.finiteDifferenceStep;
  o.threads = spec.threads;
  if (o.maxIterations < 0) throw InputError(spec.loc, "max_iterations must be >= 0");
  if (!(o.tolerance > 0)) throw InputError(spec.loc, "tolerance must be > 0");
  if (!(o.finiteDifferenceStep > 0 && o.finiteDifferenceStep < 0.1))
    throw InputError(spec.loc, "finite_difference_step must be in (0, 0.1)");
  if (o.threads < 0) throw InputError(spec.loc, "threads must be >= 0");
  return o;
}

std::string progressLine(const OptimizationIteration& it, const std::vector<std::string>& labels,
                         const Eigen::VectorXd& weights, int failed, int maxIterations) {
  char buf[512];
  const double first = it.terms.size() ? it.terms[0] : 0.0;
  const double penalty = it.objective - (it.terms.size() ? weights[0] * first : 0.0);
  std::string eta = "-";
  if (it.iteration > 0 && maxIterations > it.iteration) {
    char e[32];
    std::snprintf(e, sizeof e, "%.0f s", it.elapsed / it.iteration * (maxIterations - it.iteration));
    eta = e;
  }
  std::snprintf(buf, sizeof buf, "iter %3d  J %.6g  %s %.6g  penalty %.6g  evals %d (%d failed)  %.1f s  ETA %s",
                it.iteration, it.objective, labels.empty() ? "-" : labels[0].c_str(), first, penalty, it.evaluations,
                failed, it.elapsed, eta.c_str());
  return buf;
}

OuterConstraints OuterConstraints::of(const Planner& planner) {
  OuterConstraints c;
  c.info = planner.constraints();
  c.values = [&planner](const Eigen::VectorXd& p, Eigen::VectorXd& g) { planner.constraintValues(p, g); };
  return c;
}

const OptimizerModule& optimizerModule() {
  static const OptimizerModule* module = [] {
    using Entry = const OptimizerModule* (*)();
    const OptimizerModule* m =
        reinterpret_cast<Entry>(loadModuleSymbol("libgaitapp_optimize.so", "gaitapp_optimizer_module"))();
    if (!m || m->version != kOptimizerModuleVersion)
      throw InternalError("optimizerModule", "libgaitapp_optimize.so version",
                          "expected " + std::to_string(kOptimizerModuleVersion) + ", got " +
                              std::to_string(m ? m->version : -1));
    return m;
  }();
  return *module;
}

OptimizationResult optimizeGait(const std::vector<PlanParameter>& parameters, const CompositeObjective& objective,
                                const GaitEvaluator& evaluate, const OuterOptions& options,
                                const OuterConstraints& constraints) {
  return optimizerModule().optimizeGait(parameters, objective, evaluate, options, constraints);
}

}  // namespace gaitapp
