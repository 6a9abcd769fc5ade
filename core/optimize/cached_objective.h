#pragma once
// J(p) for the outer optimization: runs the gait evaluator (one pipeline evaluation per p) on
// a WorkerPool, scores it with the CompositeObjective, caches every value by the exact bits
// of p, maps failed evaluations to a finite penalty, keeps the best GaitResult, and forms
// finite-difference gradients. Everything is a function of the points alone (never of the
// thread that ran them), so results are identical for any thread count.
#include <exception>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/gait/gait_result.h"
#include "core/optimize/composite_objective.h"
#include "core/optimize/worker_pool.h"

namespace gaitapp {

/// One pipeline evaluation p -> GaitResult on worker `thread` (0 .. threads-1; one workspace
/// per thread). May throw InputError or NumericalError for a p where the pipeline fails
/// (e.g. the IK cannot follow the plan): that p counts as a failed evaluation.
using GaitEvaluator = std::function<GaitResult(const Eigen::VectorXd& p, int thread)>;

/// The value at one point.
struct PointValue {
  double objective = 0;       // J (sum w_i J_i); for a failure, the failure value at lookup
  Eigen::VectorXd terms;      // nterm unweighted J_i (zeros for a failure)
  bool failed = false;
  std::string error;          // the failure's message
  std::string cause;          // the failure's kind: "stage: quantity" (NumericalError) or "input"
  std::exception_ptr exception;  // the failure itself (rethrown if the initial point fails)
};

/// The failed evaluations of one cause: how many, and the message of the first one met (in
/// point order, so the same for any thread count).
struct FailureCause {
  int count = 0;
  std::string first;
};

class CachedObjective {
 public:
  CachedObjective(const CompositeObjective& objective, GaitEvaluator evaluator, WorkerPool& pool);

  /// Values at the points (in order), evaluating in parallel only the points not cached.
  /// Failed points get objective = failureValue().
  std::vector<PointValue> evaluate(const std::vector<Eigen::VectorXd>& points);
  PointValue evaluate(const Eigen::VectorXd& p) { return evaluate(std::vector<Eigen::VectorXd>{p}).front(); }

  /// J given to the optimizer for a failed evaluation (set once J(p_initial) is known).
  void setFailureValue(double J) { failureValue_ = J; }
  double failureValue() const { return failureValue_; }

  int evaluations() const { return evaluations_; }  // distinct points evaluated
  int failures() const { return failures_; }        // of which failed
  /// Failed evaluations by cause (PointValue::cause), for the summary.
  const std::map<std::string, FailureCause>& failureCauses() const { return causes_; }
  /// Evaluations for which `feasible` holds (e.g. every constraint g(p) >= 0) rank before the
  /// others when the best one is chosen (default: all are feasible). Called once per
  /// successful evaluation, in point order.
  using Feasibility = std::function<bool(const Eigen::VectorXd& p, const GaitResult& result)>;
  void setFeasibility(Feasibility feasible) { feasible_ = std::move(feasible); }
  bool hasBest() const { return hasBest_; }
  /// Lowest J of the successful evaluations at feasible points (of all, if none was feasible).
  const GaitResult& best() const { return best_; }
  double bestObjective() const { return bestObjective_; }
  bool bestFeasible() const { return bestFeasible_; }
  const CompositeObjective& objective() const { return objective_; }

 private:
  const CompositeObjective& objective_;
  GaitEvaluator evaluator_;
  WorkerPool& pool_;
  std::map<std::vector<double>, PointValue> cache_;
  double failureValue_ = 0;
  int evaluations_ = 0, failures_ = 0;
  std::map<std::string, FailureCause> causes_;
  Feasibility feasible_;
  bool hasBest_ = false, bestFeasible_ = false;
  GaitResult best_;
  double bestObjective_ = 0;
};

/// Finite-difference gradient of J at x within [lower, upper]. Step on parameter i:
/// h_i = relStep * max(|x_i|, 0.1 (upper_i - lower_i)) (or max(|x_i|, 1) if unbounded),
/// forward, or backward where x_i + h_i passes the upper bound; central uses x +- h_i where
/// both fit. All points of one gradient are evaluated as one parallel batch. A failed point
/// is replaced by the step on the other side (a second batch); if that fails too the
/// difference uses the failure value (a steep slope away from the failing region).
/// `failedPoints` (optional) receives the number of failed points met. `admissible`
/// (optional, e.g. "crosses no planner constraint"): a step whose point is not admissible goes
/// the other way instead, where that fits the bounds and is admissible (that point is then
/// never evaluated); if neither side is, the step is halved until one is (at most 20 times,
/// then the last step is evaluated). For central differences an inadmissible side is left out.
Eigen::VectorXd finiteDifferenceGradient(CachedObjective& J, const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                                         const Eigen::VectorXd& upper, double relStep, bool central,
                                         int* failedPoints = nullptr,
                                         const std::function<bool(const Eigen::VectorXd&)>& admissible = nullptr);

}  // namespace gaitapp
