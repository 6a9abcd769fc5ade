// The outer optimizer on synthetic evaluators with a known minimum (synthetic_gait.h).
#include "core/optimize/outer_optimizer.h"

#include <cmath>
#include <csignal>
#include <cstring>
#include <mutex>
#include <sstream>

#include "core/common/registry.h"
#include "synthetic_gait.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

// The eipm planner's six parameters and default bounds, with a start inside them.
std::vector<PlanParameter> params() {
  return {{"x_oto", "", "m", -0.15, -0.40, 0.0}, {"x_hr", "", "m", 0.10, 0.0, 0.40},
          {"x_oic", "", "m", 0.30, 0.10, 0.60},  {"v_oto", "", "m/s", 1.2, 0.5, 2.5},
          {"s", "", "m", 0.06, 0.01, 0.20},      {"c_y", "", "-", 1.0, 0.2, 4.0}};
}

// Minimum inside the bounds except x_oic (0.75 > upper 0.60).
test::SyntheticGait synthetic() {
  test::SyntheticGait g;
  g.pstar.resize(6);
  g.pstar << -0.25, 0.18, 0.75, 1.6, 0.09, 2.0;
  g.c.resize(6);
  g.c << 400, 300, 200, 50, 2000, 10;
  return g;
}

struct OuterOptimizerTest : ::testing::Test {
  OuterOptimizerTest() {
    ObjectiveSpec force;
    force.type = "muscle_force_integral";
    force.properties.values["muscles"] = {"glut_med*_r", 5};
    force.properties.loc = force.loc = {"study.xml", 4, "objective"};
    specs.push_back(force);
    ctx.muscleNames = {"glut_med1_r", "glut_med2_r", "glut_med1_l", "soleus_r"};
    options.quiet = true;
    options.maxIterations = 100;
    options.tolerance = 1e-8;
    options.handleSigint = false;
    // Debugging aid: GAITAPP_TEST_IPOPT_PRINT=5 shows Ipopt's iteration table.
    if (getenv("GAITAPP_TEST_IPOPT_PRINT")) options.ipoptPrintLevel = atoi(getenv("GAITAPP_TEST_IPOPT_PRINT"));
  }
  CompositeObjective composite() const { return CompositeObjective(test::builtinRegistry(), specs, ctx); }
  std::vector<ObjectiveSpec> specs;
  ObjectiveContext ctx;
  OuterOptions options;
  test::SyntheticGait gait = synthetic();
};

TEST_F(OuterOptimizerTest, FindsTheKnownMinimumWithTheBoundActive) {
  CompositeObjective J = composite();
  const OptimizationResult r = optimizeGait(params(), J, [&](const Eigen::VectorXd& p, int) { return gait(p); }, options);
  Eigen::VectorXd expected = gait.pstar;
  expected[2] = 0.60;  // at its upper bound
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(r.pFinal[i], expected[i], 1e-4) << r.parameterNames[i] << " " << r.status;
  // J* = A(p*) T with the x_oic term c (0.60 - 0.75)^2 = 4.5 left.
  EXPECT_NEAR(r.objectiveFinal, 204.5, 1e-5);
  EXPECT_LT(r.objectiveFinal, r.objectiveInitial);
  EXPECT_EQ(r.failedEvaluations, 0);
  EXPECT_LE(r.objectiveBest, r.objectiveFinal);
  EXPECT_EQ(r.best.p.size(), 6);
  // Each recorded iterate's objective is J of its recorded p.
  for (const auto& it : r.history) EXPECT_NEAR(it.objective, gait.A(it.p), 1e-9) << it.iteration;
  EXPECT_EQ(r.history.front().iteration, 0);
  EXPECT_NEAR(gait.A(r.best.p), r.objectiveBest, 1e-9);
  std::printf("minimum: status %s, %d iterations, %d evaluations, max |p - p*| %.2e, J %.9g (exact 204.5)\n",
              r.status.c_str(), r.iterations, r.evaluations, test::maxAbs(r.pFinal - expected),
              r.objectiveFinal);
}

// The study's defaults (tolerance 1e-4, 30 iterations, forward differences, step 1e-4).
TEST_F(OuterOptimizerTest, WithTheStudyDefaultsGetsCloseToTheMinimum) {
  CompositeObjective J = composite();
  OuterOptions d = OuterOptions::fromSpec(OptimizerSpec{});
  d.quiet = true;
  d.handleSigint = false;
  const OptimizationResult r = optimizeGait(params(), J, [&](const Eigen::VectorXd& p, int) { return gait(p); }, d);
  EXPECT_LT(r.objectiveFinal - 204.5, 0.2) << r.status;  // 0.1 % of J*
  EXPECT_LE(r.iterations, 30);
  std::printf("defaults: status %s, stalled %d, %d iterations, %d evaluations, J %.6g - J* = %.3g, J0 %.6g\n",
              r.status.c_str(), r.stalled, r.iterations, r.evaluations, r.objectiveFinal, r.objectiveFinal - 204.5,
              r.objectiveInitial);
}

TEST_F(OuterOptimizerTest, EveryEvaluatedPointIsWithinTheBounds) {
  CompositeObjective J = composite();
  const auto ps = params();
  std::mutex m;
  int outside = 0, total = 0;
  options.maxIterations = 15;
  auto eval = [&](const Eigen::VectorXd& p, int) {
    std::lock_guard<std::mutex> lock(m);
    ++total;
    for (int i = 0; i < 6; ++i) outside += p[i] < ps[i].lower || p[i] > ps[i].upper;
    return gait(p);
  };
  const OptimizationResult r = optimizeGait(ps, J, eval, options);
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(total, r.evaluations);  // each distinct point once: the cache absorbs repeats
  EXPECT_GT(total, 6);
}

TEST_F(OuterOptimizerTest, OneAndTwoThreadsGiveBitIdenticalHistories) {
  CompositeObjective J = composite();
  auto eval = [&](const Eigen::VectorXd& p, int) { return gait(p); };
  options.maxIterations = 12;
  options.threads = 1;
  const OptimizationResult a = optimizeGait(params(), J, eval, options);
  options.threads = 2;
  const OptimizationResult b = optimizeGait(params(), J, eval, options);
  EXPECT_EQ(a.threads, 1);
  EXPECT_EQ(b.threads, 2);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t k = 0; k < a.history.size(); ++k) {
    EXPECT_EQ(std::memcmp(a.history[k].p.data(), b.history[k].p.data(), 6 * sizeof(double)), 0) << k;
    EXPECT_EQ(a.history[k].objective, b.history[k].objective) << k;
    EXPECT_EQ(a.history[k].evaluations, b.history[k].evaluations) << k;
  }
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(std::memcmp(a.pFinal.data(), b.pFinal.data(), 6 * sizeof(double)), 0);
}

// The pipeline fails for x_oto < -0.2 (the unconstrained minimum is at -0.25).
TEST_F(OuterOptimizerTest, AFailingRegionGivesFiniteObjectivesAndCountedFailures) {
  CompositeObjective J = composite();
  options.maxIterations = 40;
  auto eval = [&](const Eigen::VectorXd& p, int) {
    if (p[0] < -0.2) throw NumericalError("whole-body IK", 0.31, "pelvis_tx", "cannot follow the plan");
    return gait(p);
  };
  const OptimizationResult r = optimizeGait(params(), J, eval, options);
  EXPECT_GT(r.failedEvaluations, 0);
  EXPECT_GE(r.pFinal[0], -0.2);
  EXPECT_NEAR(r.pFinal[0], -0.2, 2e-3) << r.status;
  EXPECT_TRUE(r.stalled);
  EXPECT_TRUE(std::isfinite(r.objectiveFinal));
  EXPECT_NEAR(r.failureValue, r.objectiveInitial + 10 * r.objectiveInitial, 1e-9);
  for (const auto& it : r.history) {
    EXPECT_TRUE(std::isfinite(it.objective));
    EXPECT_LT(it.objective, r.failureValue);
  }
  std::printf("failing region: %s, %d iterations, %d evaluations, %d failed, x_oto %.6f (boundary -0.2), J %.6g "
              "(constrained minimum 205.5)\n",
              r.status.c_str(), r.iterations, r.evaluations, r.failedEvaluations, r.pFinal[0], r.objectiveFinal);
}

// Two planner-style constraints whose unconstrained optimum lies beyond them: a hard one,
// x_oto >= -0.2 (margin x_oto + 0.2, clearance 0.01; the evaluator has no plan at or below
// -0.2), and a soft nonlinear one, s <= 0.08 - 0.05 (v_oto - 1.2)^2 (clearance 0).
OuterConstraints syntheticConstraints() {
  OuterConstraints c;
  c.info = {{"x_oto_min", "", "m", 0.01, true}, {"s_max", "", "m", 0.0, false}};
  c.values = [](const Eigen::VectorXd& p, Eigen::VectorXd& g) {
    g.resize(2);
    g[0] = p[0] + 0.2 - 0.01;
    g[1] = 0.08 - p[4] - 0.05 * (p[3] - 1.2) * (p[3] - 1.2);
  };
  return c;
}

// min over v of 50 (v - 1.6)^2 + 2000 (s(v) - 0.09)^2 on s(v) = 0.08 - 0.05 (v - 1.2)^2
// (golden section; the soft constraint active), the (v_oto, s) part of A(p) - 200.
double constrainedVsMinimum(double& vBest) {
  auto f = [](double v) {
    const double s = 0.08 - 0.05 * (v - 1.2) * (v - 1.2);
    return 50 * (v - 1.6) * (v - 1.6) + 2000 * (s - 0.09) * (s - 0.09);
  };
  double a = 1.0, b = 2.0;
  const double r = 0.5 * (std::sqrt(5.0) - 1);
  for (int k = 0; k < 200; ++k) {
    const double c = b - r * (b - a), d = a + r * (b - a);
    if (f(c) < f(d)) b = d;
    else a = c;
  }
  vBest = 0.5 * (a + b);
  return f(vBest);
}

TEST_F(OuterOptimizerTest, ConstraintsStopIpoptOnThemWithoutFailedEvaluations) {
  CompositeObjective J = composite();
  const OuterConstraints cons = syntheticConstraints();
  std::mutex m;
  int noPlan = 0;
  double worstSoft = 0;
  auto eval = [&](const Eigen::VectorXd& p, int) {
    std::lock_guard<std::mutex> lock(m);
    if (p[0] + 0.2 <= 0) {
      ++noPlan;
      throw InputError("eipm: no plan");
    }
    Eigen::VectorXd g;
    cons.values(p, g);
    worstSoft = std::min(worstSoft, g[1]);
    return gait(p);
  };
  const OptimizationResult r = optimizeGait(params(), J, eval, options, cons);
  double v = 0;
  const double vs = constrainedVsMinimum(v);
  // x_oto on its constraint (-0.19), v_oto and s on theirs, x_oic on its bound, the rest at p*.
  const double expected = 200 + 400 * 0.06 * 0.06 + 200 * 0.15 * 0.15 + vs;
  EXPECT_EQ(r.failedEvaluations, 0);
  EXPECT_EQ(noPlan, 0);
  EXPECT_NEAR(r.pFinal[0], -0.19, 1e-4) << r.status;
  EXPECT_NEAR(r.pFinal[3], v, 1e-3);
  EXPECT_NEAR(r.pFinal[4], 0.08 - 0.05 * (v - 1.2) * (v - 1.2), 1e-4);
  EXPECT_NEAR(r.pFinal[2], 0.60, 1e-6);
  EXPECT_NEAR(r.objectiveFinal, expected, 2e-2);
  ASSERT_EQ(r.constraintsFinal.size(), 2);
  EXPECT_GT(r.constraintsFinal.minCoeff(), -1e-4);
  EXPECT_TRUE(r.bestFeasible);
  std::printf("constrained: %s, %d iterations, %d evaluations (%d failed, %d trial points rejected), x_oto %.6f "
              "(constraint -0.19), g %.2e %.2e, J %.6g (constrained minimum %.6g), most violated soft g at an "
              "evaluated point %.2e\n",
              r.status.c_str(), r.iterations, r.evaluations, r.failedEvaluations, r.rejectedPoints, r.pFinal[0],
              r.constraintsFinal[0], r.constraintsFinal[1], r.objectiveFinal, expected, worstSoft);
}

TEST_F(OuterOptimizerTest, StopsOnceTheObjectiveIsBelowTheThreshold) {
  CompositeObjective J = composite();
  auto eval = [&](const Eigen::VectorXd& p, int) { return gait(p); };
  const double J0 = gait.A(Eigen::Map<const Eigen::VectorXd>(std::vector<double>{-0.15, 0.10, 0.30, 1.2, 0.06, 1.0}.data(), 6));
  options.objectiveThreshold = 204.5 + 0.2 * (J0 - 204.5);
  const OptimizationResult r = optimizeGait(params(), J, eval, options);
  EXPECT_TRUE(r.thresholdReached);
  EXPECT_EQ(r.status, "User_Requested_Stop");
  ASSERT_FALSE(r.history.empty());
  EXPECT_LT(r.history.back().objective, options.objectiveThreshold);
  for (size_t k = 0; k + 1 < r.history.size(); ++k) EXPECT_GE(r.history[k].objective, options.objectiveThreshold);
  EXPECT_LT(r.objectiveFinal, options.objectiveThreshold);
  EXPECT_GT(r.objectiveFinal, 204.5 + 1e-3);  // stopped early, not at the minimum
}

TEST_F(OuterOptimizerTest, AThresholdAboveTheInitialObjectiveStopsBeforeIpopt) {
  CompositeObjective J = composite();
  options.objectiveThreshold = 1e9;
  const OptimizationResult r = optimizeGait(params(), J, [&](const Eigen::VectorXd& p, int) { return gait(p); }, options);
  EXPECT_EQ(r.status, "Threshold_Reached_At_Start");
  EXPECT_EQ(r.evaluations, 1);
}

TEST_F(OuterOptimizerTest, SigintStopsTheRunAndTheHandlerIsRestored) {
  CompositeObjective J = composite();
  options.handleSigint = true;
  options.threads = 1;
  int n = 0;
  auto eval = [&](const Eigen::VectorXd& p, int) {
    if (++n == 20) std::raise(SIGINT);
    return gait(p);
  };
  struct sigaction before {}, after {};
  sigaction(SIGINT, nullptr, &before);
  const OptimizationResult r = optimizeGait(params(), J, eval, options);
  sigaction(SIGINT, nullptr, &after);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.status, "User_Requested_Stop");
  EXPECT_LT(r.evaluations, 40);
  EXPECT_EQ(before.sa_handler, after.sa_handler);
}

TEST_F(OuterOptimizerTest, AFailingInitialPointIsRethrown) {
  CompositeObjective J = composite();
  auto eval = [&](const Eigen::VectorXd&, int) -> GaitResult { throw InputError("eipm: x_oto has no solution"); };
  EXPECT_THROW(optimizeGait(params(), J, eval, options), InputError);
}

TEST_F(OuterOptimizerTest, ProgressLinesNameTheFirstTermAndThePenalty) {
  ObjectiveSpec reserve;
  reserve.type = "reserve_penalty";
  reserve.weight = 0.5;
  specs.push_back(reserve);
  CompositeObjective J = composite();
  gait.reserveFrom = -0.2;  // the start (x_oto = -0.15) has a hip reserve of 0.5 N m
  std::ostringstream out;
  options.quiet = false;
  options.progress = &out;
  options.maxIterations = 3;
  const OptimizationResult r = optimizeGait(params(), J, [&](const Eigen::VectorXd& p, int) { return gait(p); }, options);
  const std::string text = out.str();
  EXPECT_NE(text.find("iter   0  J "), std::string::npos) << text;
  EXPECT_NE(text.find("force_integral "), std::string::npos) << text;
  EXPECT_NE(text.find("penalty "), std::string::npos) << text;
  EXPECT_NE(text.find("ETA"), std::string::npos) << text;
  // The initial penalty is 0.5 * int (10 * 0.05)^2 dt = 0.125.
  EXPECT_NEAR(r.termsInitial[1], 0.25, 1e-12);
  EXPECT_NEAR(r.objectiveInitial - r.termsInitial[0], 0.125, 1e-9);
}

}  // namespace
}  // namespace gaitapp
