// The outer optimization driver: an Ipopt TNLP over the free planner parameters whose
// objective and gradient come from a CachedObjective (docs/optimization.md). The one source
// of libgaitapp_optimize.so, the only gaitapp library that links Ipopt (and MUMPS, SCOTCH):
// core/optimize/outer_optimizer.cpp loads it on the first optimizeGait call, so that the
// commands that do not optimize (inspect, so, id, ...) do not load them.
#include "core/optimize/optimizer_module.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include <coin/IpDenseVector.hpp>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpIpoptData.hpp>
#include <coin/IpTNLP.hpp>

#include "core/common/interrupt.h"

namespace gaitapp {

namespace {

using Ipopt::Index;
using Ipopt::Number;

std::string statusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Ipopt_Status_" + std::to_string(static_cast<int>(s));
}

// Everything one run shares between the TNLP callbacks and the driver.
struct Run {
  std::vector<int> freeIndex;          // nfree: indices into p of the optimized parameters
  Eigen::VectorXd p0, lower, upper;    // np
  CachedObjective* J = nullptr;
  const OuterOptions* options = nullptr;
  OptimizationResult* result = nullptr;
  std::ostream* out = nullptr;
  std::chrono::steady_clock::time_point start;
  const OuterConstraints* constraints = nullptr;
  Eigen::VectorXd g;                   // m, the constraint values at gAt
  Eigen::VectorXd gAt;                 // np, where g was last computed (empty: nowhere)
  Eigen::VectorXd lastGradientAt;      // np, where eval_grad_f was last called
  bool haveFinal = false;
  Eigen::VectorXd pFinal;              // np, from finalize_solution
  std::exception_ptr error;            // an exception thrown inside a callback

  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
  Eigen::VectorXd full(const Number* x) const {
    Eigen::VectorXd p = p0;
    for (size_t k = 0; k < freeIndex.size(); ++k) p[freeIndex[k]] = x[k];
    return p;
  }
  int ncon() const { return constraints->size(); }
  // g(p), planned once per point: eval_f, eval_grad_f and eval_g at one iterate share it (valid
  // until the next call with another point).
  const Eigen::VectorXd& constraintValues(const Eigen::VectorXd& p) {
    if (gAt.size() == p.size() && gAt == p) return g;
    gAt.resize(0);  // nowhere while values() runs (it may throw)
    constraints->values(p, g);
    GAITAPP_DEMAND(g.size() == ncon(), "constraint values: expected " + std::to_string(ncon()) + ", got " +
                                           std::to_string(g.size()));
    gAt = p;
    return g;
  }
  // Whether p has a plan: every hard constraint's margin g + clearance > 0.
  bool plannable(const Eigen::VectorXd& p) {
    if (ncon() == 0) return true;
    const Eigen::VectorXd& v = constraintValues(p);
    for (int j = 0; j < ncon(); ++j)
      if (constraints->info[j].hard && !(v[j] + constraints->info[j].clearance > 0)) return false;
    return true;
  }
  // A finite-difference point q for the gradient at x: crosses no constraint that x keeps
  // (g_j(q) >= min(0, g_j(x)) for all j), hence also has a plan.
  bool admissibleStep(const Eigen::VectorXd& gx, const Eigen::VectorXd& q) {
    const Eigen::VectorXd& v = constraintValues(q);
    for (int j = 0; j < ncon(); ++j)
      if (v[j] < std::min(0.0, gx[j])) return false;
    return true;
  }
};

class GaitNlp : public Ipopt::TNLP {
 public:
  explicit GaitNlp(Run& run) : run_(run) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnzJ, Index& nnzH, IndexStyleEnum& style) override {
    n = static_cast<Index>(run_.freeIndex.size());
    m = run_.ncon();
    nnzJ = n * m;  // dense
    nnzH = 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index k = 0; k < n; ++k) {
      xl[k] = run_.lower[run_.freeIndex[k]];
      xu[k] = run_.upper[run_.freeIndex[k]];
    }
    // g(p) in [0, inf) (Ipopt's nlp_upper_bound_inf is 1e19).
    for (Index j = 0; j < m; ++j) {
      gl[j] = 0.0;
      gu[j] = 2e19;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index k = 0; k < n; ++k) x[k] = run_.p0[run_.freeIndex[k]];
    return true;
  }

  // A trial point with no plan, or whose pipeline evaluation fails, is an evaluation error:
  // Ipopt shortens the step (a finite failure value could pass its filter as a step that
  // reduces the constraint violation). The pipeline is never run where there is no plan.
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    bool ok = true;
    const bool fine = guarded([&] {
      const Eigen::VectorXd p = run_.full(x);
      if (!run_.plannable(p)) {
        ++run_.result->rejectedPoints;
        ok = false;
        return;
      }
      const PointValue v = run_.J->evaluate(p);
      f = v.objective;
      ok = !v.failed;
    });
    return fine && ok;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    return guarded([&] {
      const Eigen::VectorXd p = run_.full(x);
      run_.lastGradientAt = p;
      std::function<bool(const Eigen::VectorXd&)> admissible;
      Eigen::VectorXd gx;
      if (run_.ncon() > 0) {
        gx = run_.constraintValues(p);
        admissible = [&](const Eigen::VectorXd& q) { return run_.admissibleStep(gx, q); };
      }
      const Eigen::VectorXd gp = finiteDifferenceGradient(*run_.J, p, run_.lower, run_.upper,
                                                          run_.options->finiteDifferenceStep,
                                                          run_.options->centralDifferences, nullptr, admissible);
      for (Index k = 0; k < n; ++k) g[k] = gp[run_.freeIndex[k]];
    });
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    return guarded([&] {
      const Eigen::VectorXd& v = run_.constraintValues(run_.full(x));
      for (Index j = 0; j < m; ++j) g[j] = v[j];
    });
  }

  // Dense Jacobian of g by central differences of the constraint functions alone (closed
  // forms: no pipeline evaluation); step 1e-6 max(|x_k|, 0.1 (upper_k - lower_k)).
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      for (Index j = 0; j < m; ++j)
        for (Index k = 0; k < n; ++k) {
          iRow[j * n + k] = j;
          jCol[j * n + k] = k;
        }
      return true;
    }
    return guarded([&] {
      const Eigen::VectorXd p = run_.full(x);
      for (Index k = 0; k < n; ++k) {
        const int i = run_.freeIndex[k];
        const double h = 1e-6 * std::max(std::abs(p[i]), 0.1 * (run_.upper[i] - run_.lower[i]));
        Eigen::VectorXd q = p;
        q[i] = p[i] + h;
        const Eigen::VectorXd gp = run_.constraintValues(q);
        q[i] = p[i] - h;
        const Eigen::VectorXd& gm = run_.constraintValues(q);
        for (Index j = 0; j < m; ++j) values[j * n + k] = (gp[j] - gm[j]) / (2 * h);
      }
    });
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    run_.haveFinal = true;
    run_.pFinal = run_.full(x);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData* data,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (mode != Ipopt::RegularMode) return !stopRequested();
    bool keepGoing = true;
    guarded([&] {
      // The current iterate (Ipopt's x is the free parameters, unscaled).
      Eigen::VectorXd p = run_.lastGradientAt.size() ? run_.lastGradientAt : run_.p0;
      if (data && Ipopt::IsValid(data->curr())) {
        const auto* dx = dynamic_cast<const Ipopt::DenseVector*>(Ipopt::GetRawPtr(data->curr()->x()));
        if (dx) p = run_.full(dx->ExpandedValues());
      }
      const PointValue v = run_.J->evaluate(p);
      OptimizationIteration it{static_cast<int>(iter), p, v.objective, v.terms, run_.J->evaluations(), run_.elapsed()};
      run_.result->history.push_back(it);
      run_.result->iterations = static_cast<int>(iter);
      if (!run_.options->quiet)
        *run_.out << progressLine(it, run_.result->termLabels, run_.result->termWeights, run_.J->failures(),
                                  run_.options->maxIterations)
                  << std::endl;
      // Stall: the lowest iterate J improved by less than tolerance x max(1, |J|) over the last
      // 3 iterations (the finite-difference error floors Ipopt's dual infeasibility, and a
      // failing region next to the iterate makes every line search back off to tiny steps).
      // The lowest, not the last: with constraints Ipopt may raise J for a while to leave one.
      const auto& h = run_.result->history;
      double before = HUGE_VAL, now = HUGE_VAL;  // lowest J up to 3 iterations ago, and up to now
      for (size_t k = 0; k < h.size(); ++k) {
        if (k + 3 < h.size()) before = std::min(before, h[k].objective);
        now = std::min(now, h[k].objective);
      }
      if (h.size() > 3 && !v.failed && before - now < run_.options->tolerance * std::max(1.0, std::abs(now))) {
        run_.result->stalled = true;
        keepGoing = false;
      }
      // The paper's stop: J below the threshold.
      if (run_.options->objectiveThreshold >= 0 && !v.failed && v.objective < run_.options->objectiveThreshold) {
        run_.result->thresholdReached = true;
        keepGoing = false;
      }
    });
    if (run_.error) return false;
    if (stopRequested()) {
      run_.result->interrupted = true;
      keepGoing = false;
    }
    return keepGoing;
  }

 private:
  bool stopRequested() const { return interruptRequested() || (run_.options->stop && run_.options->stop->load()); }

  // Ipopt must not see C++ exceptions from callbacks: keep the first, make Ipopt stop.
  template <class F>
  bool guarded(F f) {
    if (run_.error) return false;
    try {
      f();
      return true;
    } catch (...) {
      run_.error = std::current_exception();
      return false;
    }
  }

  Run& run_;
};

}  // namespace

OptimizationResult optimizeGaitIpopt(const std::vector<PlanParameter>& parameters, const CompositeObjective& objective,
                                     const GaitEvaluator& evaluate, const OuterOptions& options,
                                     const OuterConstraints& constraints) {
  const int np = static_cast<int>(parameters.size());
  GAITAPP_DEMAND(np > 0, "no parameters to optimize");
  OptimizationResult res;
  Run run;
  run.start = std::chrono::steady_clock::now();
  run.options = &options;
  run.constraints = &constraints;
  run.result = &res;
  run.out = options.progress ? options.progress : &std::cout;
  run.p0.resize(np);
  run.lower.resize(np);
  run.upper.resize(np);
  for (int i = 0; i < np; ++i) {
    const PlanParameter& q = parameters[i];
    res.parameterNames.push_back(q.name);
    run.p0[i] = q.value;
    run.lower[i] = q.lower;
    run.upper[i] = q.upper;
    GAITAPP_DEMAND(q.lower <= q.value && q.value <= q.upper, "parameter " + q.name + " outside its bounds");
    if (q.lower < q.upper) run.freeIndex.push_back(i);
  }
  for (const PlanConstraint& c : constraints.info) res.constraintNames.push_back(c.name);
  res.constraintsInitial = run.ncon() ? run.constraintValues(run.p0) : Eigen::VectorXd();
  res.termLabels = objective.labels();
  res.termWeights = objective.weights();
  // One worker per point of a gradient batch at most.
  const int batch = std::max<int>(1, static_cast<int>(run.freeIndex.size()) * (options.centralDifferences ? 2 : 1));
  res.threads = resolveThreadCount(options.threads, batch);
  WorkerPool pool(res.threads);
  CachedObjective J(objective, evaluate, pool);
  run.J = &J;
  // The reported best gait satisfies the constraints (to Ipopt's constr_viol_tol 1e-4) if any
  // evaluation does.
  if (run.ncon() > 0)
    J.setFeasibility([&run](const Eigen::VectorXd& p, const GaitResult&) {
      return run.constraintValues(p).minCoeff() >= -1e-4;
    });

  // J at the initial parameters: must succeed; it sets the failure value.
  const PointValue v0 = J.evaluate(run.p0);
  if (v0.failed) std::rethrow_exception(v0.exception);
  // A weight or a term that overflows makes J meaningless: a numerical failure, not a result.
  if (!std::isfinite(v0.objective)) {
    std::ostringstream terms;
    for (int k = 0; k < v0.terms.size(); ++k)
      terms << (k ? ", " : "") << (k < static_cast<int>(res.termLabels.size()) ? res.termLabels[k] : "term") << " "
            << v0.terms[k];
    throw NumericalError("outer optimization", 0, "objective J at the initial p",
                         "not finite (" + std::to_string(v0.objective) + "; terms: " + terms.str() + ")");
  }
  res.pInitial = run.p0;
  res.objectiveInitial = v0.objective;
  res.termsInitial = v0.terms;
  const double penalty = options.failurePenalty >= 0 ? options.failurePenalty : 10 * std::max(std::abs(v0.objective), 1.0);
  J.setFailureValue(v0.objective + penalty);
  res.failureValue = J.failureValue();

  // Ctrl-C or SIGTERM stops after the current iteration (core/common/interrupt.h).
  std::optional<InterruptScope> interrupts;
  if (options.handleSigint) interrupts.emplace();
  if (options.objectiveThreshold >= 0 && v0.objective < options.objectiveThreshold) {
    // Already below the threshold: nothing to do.
    res.thresholdReached = true;
    res.status = "Threshold_Reached_At_Start";
    res.history.push_back({0, run.p0, v0.objective, v0.terms, J.evaluations(), run.elapsed()});
  } else if (run.freeIndex.empty()) {
    res.status = "No_Free_Parameters";
    res.history.push_back({0, run.p0, v0.objective, v0.terms, J.evaluations(), run.elapsed()});
  } else {
    // Ipopt: bounds only, limited-memory Hessian, silent unless asked; no ipopt.opt file read.
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", options.ipoptPrintLevel);
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetStringValue("hessian_approximation", "limited-memory");
    app->Options()->SetIntegerValue("max_iter", options.maxIterations);
    app->Options()->SetNumericValue("tol", options.tolerance);
    app->Options()->SetNumericValue("bound_relax_factor", 0.0);
    // No watchdog: it would accept trial points with a higher J (a failed evaluation's).
    app->Options()->SetIntegerValue("watchdog_shortened_iter_trigger", 0);
    std::istringstream noOptionsFile;
    Ipopt::ApplicationReturnStatus st = app->Initialize(noOptionsFile);
    if (st != Ipopt::Solve_Succeeded) throw InputError("Ipopt failed to initialize: " + statusName(st));
    Ipopt::SmartPtr<Ipopt::TNLP> nlp = new GaitNlp(run);
    st = app->OptimizeTNLP(nlp);
    if (run.error) std::rethrow_exception(run.error);
    res.status = statusName(st);
    if (st == Ipopt::Invalid_Number_Detected)
      throw NumericalError("outer optimization", 0, "objective J or its gradient",
                           "Ipopt stopped with Invalid_Number_Detected (a NaN or infinity) after " +
                               std::to_string(res.history.size()) + " iterations");
  }

  // Final point: Ipopt's, else the last iterate.
  res.pFinal = run.haveFinal ? run.pFinal : res.history.back().p;
  const PointValue vf = J.evaluate(res.pFinal);
  res.objectiveFinal = vf.objective;
  res.constraintsFinal = run.ncon() ? run.constraintValues(res.pFinal) : Eigen::VectorXd();
  res.termsFinal = vf.terms;
  res.evaluations = J.evaluations();
  res.failedEvaluations = J.failures();
  res.failureCauses = J.failureCauses();
  res.objectiveBest = J.bestObjective();
  res.bestFeasible = J.bestFeasible();
  res.best = J.best();
  res.wallSeconds = run.elapsed();
  return res;
}

}  // namespace gaitapp

extern "C" const gaitapp::OptimizerModule* gaitapp_optimizer_module() {
  static const gaitapp::OptimizerModule module{gaitapp::kOptimizerModuleVersion, gaitapp::optimizeGaitIpopt};
  return &module;
}
