#pragma once
// The outer optimization of the pathological gait (paper section 5, eq. 9; docs/optimization.md):
//   minimize_p  J(p) = sum_i w_i J_i(evaluate(p))   subject to  lower <= p <= upper
// with Ipopt (TNLP interface, limited-memory BFGS Hessian), gradients by forward (or central)
// finite differences evaluated in parallel, failed evaluations mapped to a finite penalty, and
// the paper's stop "until it is smaller than the threshold".
#include <atomic>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/gait/gait_result.h"
#include "core/optimize/cached_objective.h"
#include "core/optimize/composite_objective.h"
#include "core/plan/planner.h"
#include "core/study/study_spec.h"

namespace gaitapp {

struct OuterOptions {
  int maxIterations = 30;             // Ipopt max_iter
  double tolerance = 1e-4;            // Ipopt tol (scaled NLP error), and the stall test:
                                      // stop when J falls by < tolerance max(1,|J|) in 3 iterations
  double objectiveThreshold = -1;     // stop once J < threshold; off if < 0
  double finiteDifferenceStep = 1e-4; // relative FD step (cached_objective.h)
  int threads = 0;                    // 0: the machine's cores (at most the batch size)
  bool centralDifferences = false;    // false: forward differences (np new evaluations)
  double failurePenalty = -1;         // J(failed p) = J(p_initial) + this; < 0: 10 max(|J0|, 1)
  int ipoptPrintLevel = 0;            // Ipopt print_level (0: silent; 5: Ipopt's table)
  std::ostream* progress = nullptr;   // one line per iteration; nullptr: std::cout
  bool quiet = false;                 // no progress lines at all
  bool handleSigint = true;           // Ctrl-C stops after the current iteration's batch
  const std::atomic<bool>* stop = nullptr;  // set to true to stop the same way (e.g. tests)

  /// The study's <optimizer> settings, the rest at their defaults.
  static OuterOptions fromSpec(const OptimizerSpec& spec);
};

/// Inequality constraints g(p) >= 0 on the whole parameter vector, e.g. a planner's
/// (Planner::constraints, constraintValues; docs/optimization.md, "Planner constraints"). Ipopt
/// keeps them with a finite-difference Jacobian of g alone (no pipeline evaluation); a trial
/// point where a hard constraint's margin g + clearance is <= 0 has no plan and is not evaluated.
struct OuterConstraints {
  std::vector<PlanConstraint> info;                                          // m
  std::function<void(const Eigen::VectorXd& p, Eigen::VectorXd& g)> values;  // g (m) at p (np)

  /// The planner's constraints (none if it declares none).
  static OuterConstraints of(const Planner& planner);
  int size() const { return static_cast<int>(info.size()); }
};

/// One accepted Ipopt iterate.
struct OptimizationIteration {
  int iteration = 0;
  Eigen::VectorXd p;        // np
  double objective = 0;     // J
  Eigen::VectorXd terms;    // nterm, unweighted
  int evaluations = 0;      // distinct pipeline evaluations so far
  double elapsed = 0;       // s since the start
};

struct OptimizationResult {
  std::vector<std::string> parameterNames;  // np
  std::vector<std::string> termLabels;      // nterm
  Eigen::VectorXd termWeights;              // nterm
  int iterations = 0;            // Ipopt iterations done
  int evaluations = 0;           // distinct pipeline evaluations (cached repeats excluded)
  int failedEvaluations = 0;     // of which threw InputError / NumericalError
  std::map<std::string, FailureCause> failureCauses;  // failed evaluations by "stage: quantity" (or "input")
  int rejectedPoints = 0;        // Ipopt trial points with no plan (a hard constraint's margin <= 0):
                                 // not evaluated, an evaluation error for Ipopt (it shortens the step)
  std::vector<std::string> constraintNames;        // m
  Eigen::VectorXd constraintsInitial, constraintsFinal;  // m, g at pInitial and pFinal
  int threads = 1;               // workers used
  Eigen::VectorXd pInitial, pFinal;          // np
  double objectiveInitial = 0, objectiveFinal = 0;
  Eigen::VectorXd termsInitial, termsFinal;  // nterm
  double failureValue = 0;       // J used for a failed evaluation
  std::vector<OptimizationIteration> history;  // iteration 0 = Ipopt's (bound-pushed) start
  std::string status;            // Ipopt's return status, e.g. "Solve_Succeeded"
  bool thresholdReached = false; // stopped because J < objectiveThreshold
  bool interrupted = false;      // stopped by SIGINT or options.stop
  bool stalled = false;          // stopped because J improved by less than tolerance x
                                 // max(1, |J|) over the last 3 iterations
  double wallSeconds = 0;
  // The best evaluation found (lowest J over every successful evaluation, finite-difference
  // points included, that satisfies the constraints to 1e-4; over all successful ones if none
  // does) and its GaitResult (result.p is its p).
  bool bestFeasible = true;       // the best satisfies the constraints
  double objectiveBest = 0;
  GaitResult best;
};

/// Runs the outer optimization over the planner's parameters (initial values and bounds;
/// parameters with lower == upper stay fixed). evaluate(p, thread) runs one pipeline
/// evaluation; J(p_initial) must succeed (its error is rethrown). Deterministic: the same
/// inputs give the same history for any thread count.
/// SIGINT: while this runs (options.handleSigint), the first Ctrl-C sets a flag so that the
/// run stops at the next iteration (status "User_Requested_Stop", interrupted = true, results
/// kept); a second Ctrl-C kills the process as usual. The previous handler is restored after.
/// `constraints` (optional): g(p) >= 0 kept by Ipopt; finite-difference steps that would cross
/// one go the other way.
OptimizationResult optimizeGait(const std::vector<PlanParameter>& parameters, const CompositeObjective& objective,
                                const GaitEvaluator& evaluate, const OuterOptions& options,
                                const OuterConstraints& constraints = {});

/// "iter 3  J 123.4  gmed_force 120.1  penalty 3.3  evals 28 (0 failed)  2.1 s  ETA 19 s"
std::string progressLine(const OptimizationIteration& it, const std::vector<std::string>& labels,
                         const Eigen::VectorXd& weights, int failed, int maxIterations);

}  // namespace gaitapp
