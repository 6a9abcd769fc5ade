// Finite-difference gradients, the evaluation cache and failure handling.
#include "core/optimize/cached_objective.h"

#include <atomic>

#include "core/common/registry.h"
#include "synthetic_gait.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct CachedObjectiveTest : ::testing::Test {
  CachedObjectiveTest() {
    ObjectiveSpec force;
    force.type = "muscle_force_integral";
    force.properties.values["muscles"] = {"glut_med*_r", 5};
    ObjectiveContext ctx;
    ctx.muscleNames = {"glut_med1_r", "glut_med2_r", "glut_med1_l", "soleus_r"};
    J = std::make_unique<CompositeObjective>(test::builtinRegistry(), std::vector<ObjectiveSpec>{force}, ctx);
    gait.pstar = Eigen::Vector3d(0.1, -0.2, 1.5);
    gait.c = Eigen::Vector3d(300, 50, 7);
    x = Eigen::Vector3d(0.2, -0.1, 1.0);
    lower = Eigen::Vector3d(-1, -1, 0.2);
    upper = Eigen::Vector3d(1, 1, 4);
  }
  Eigen::VectorXd analytic(const Eigen::VectorXd& p) const {
    return 2 * (gait.c.array() * (p - gait.pstar).array()).matrix();
  }
  std::unique_ptr<CompositeObjective> J;
  test::SyntheticGait gait;
  Eigen::VectorXd x, lower, upper;
};

// Forward differences of a quadratic: error c_i h_i exactly (h_i = 1e-4 max(|x_i|, 0.1 range)).
TEST_F(CachedObjectiveTest, ForwardGradientErrorIsTheQuadraticsTruncationTerm) {
  WorkerPool pool(2);
  CachedObjective f(*J, [&](const Eigen::VectorXd& p, int) { return gait(p); }, pool);
  const Eigen::VectorXd g = finiteDifferenceGradient(f, x, lower, upper, 1e-4, false);
  const Eigen::Vector3d h(1e-4 * 0.2, 1e-4 * 0.2, 1e-4 * 1.0);
  const Eigen::VectorXd err = g - analytic(x);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(err[i], gait.c[i] * h[i], 1e-6) << i;
  EXPECT_EQ(f.evaluations(), 4);  // x and three steps
  // Central differences are exact for a quadratic up to rounding.
  const Eigen::VectorXd gc = finiteDifferenceGradient(f, x, lower, upper, 1e-4, true);
  EXPECT_LT(test::maxAbs(gc - analytic(x)), 1e-6);
  EXPECT_EQ(f.evaluations(), 7);  // the forward points are reused
}

TEST_F(CachedObjectiveTest, RepeatedPointsAreNotRecomputed) {
  WorkerPool pool(2);
  std::atomic<int> calls{0};
  CachedObjective f(*J, [&](const Eigen::VectorXd& p, int) { ++calls; return gait(p); }, pool);
  const auto v = f.evaluate(std::vector<Eigen::VectorXd>{x, x, lower, x});
  f.evaluate(lower);
  EXPECT_EQ(calls.load(), 2);
  EXPECT_EQ(v[0].objective, v[3].objective);
  EXPECT_NEAR(v[0].objective, gait.A(x), 1e-9);
}

// At the upper bound the step goes backward; a failing forward step falls back to backward.
TEST_F(CachedObjectiveTest, StepsStayInBoundsAndFailedStepsUseTheOtherSide) {
  WorkerPool pool(1);
  int nout = 0;
  CachedObjective f(*J, [&](const Eigen::VectorXd& p, int) {
    for (int i = 0; i < 3; ++i) nout += p[i] < lower[i] || p[i] > upper[i];
    if (p[1] > -0.1) throw NumericalError("so", 0.5, "hip", "infeasible");
    return gait(p);
  }, pool);
  f.setFailureValue(1e6);
  Eigen::VectorXd xb = x;
  xb[0] = upper[0];
  int failed = 0;
  const Eigen::VectorXd g = finiteDifferenceGradient(f, xb, lower, upper, 1e-4, false, &failed);
  EXPECT_EQ(nout, 0);
  EXPECT_EQ(failed, 1);
  EXPECT_EQ(f.failures(), 1);
  const Eigen::VectorXd err = g - analytic(xb);
  EXPECT_NEAR(err[0], -gait.c[0] * 1e-4, 1e-6);    // backward (h = 1e-4 |x|): error -c h
  EXPECT_NEAR(err[1], -gait.c[1] * 0.2e-4, 1e-6);  // the fallback
  EXPECT_EQ(f.evaluate(Eigen::Vector3d(0, 0, 1)).objective, 1e6);
}

// Failures are tallied by "stage: quantity" (NumericalError) or "input" (InputError), each
// with the message of the first one in point order, whatever the thread count.
// An inadmissible forward step (it would cross a constraint) goes backward and is never
// evaluated: the error is then -c_i h_i (backward differences of a quadratic).
TEST_F(CachedObjectiveTest, InadmissibleStepsGoTheOtherWayWithoutBeingEvaluated) {
  WorkerPool pool(1);
  std::vector<Eigen::VectorXd> seen;
  CachedObjective f(*J, [&](const Eigen::VectorXd& p, int) { seen.push_back(p); return gait(p); }, pool);
  // Admissible: p_0 <= x_0 (a constraint active at x on the first parameter only).
  auto admissible = [&](const Eigen::VectorXd& q) { return q[0] <= x[0]; };
  const Eigen::VectorXd g = finiteDifferenceGradient(f, x, lower, upper, 1e-4, false, nullptr, admissible);
  const Eigen::Vector3d h(1e-4 * 0.2, 1e-4 * 0.2, 1e-4 * 1.0);
  const Eigen::VectorXd err = g - analytic(x);
  EXPECT_NEAR(err[0], -gait.c[0] * h[0], 1e-6);
  for (int i = 1; i < 3; ++i) EXPECT_NEAR(err[i], gait.c[i] * h[i], 1e-6) << i;
  EXPECT_EQ(f.evaluations(), 4);
  for (const auto& p : seen) EXPECT_LE(p[0], x[0]);
  // Central differences leave the inadmissible side out: one-sided on p_0, exact elsewhere.
  const Eigen::VectorXd gc = finiteDifferenceGradient(f, x, lower, upper, 1e-4, true, nullptr, admissible);
  EXPECT_NEAR(gc[0] - analytic(x)[0], -gait.c[0] * h[0], 1e-6);
  EXPECT_LT(test::maxAbs((gc - analytic(x)).tail(2)), 1e-6);
  for (const auto& p : seen) EXPECT_LE(p[0], x[0]);
}

// At the upper bound the step must go backward; if that crosses a constraint too it is
// halved until it does not (here twice: h / 4).
TEST_F(CachedObjectiveTest, InadmissibleStepsAtABoundAreHalved) {
  WorkerPool pool(1);
  std::vector<Eigen::VectorXd> seen;
  CachedObjective f(*J, [&](const Eigen::VectorXd& p, int) { seen.push_back(p); return gait(p); }, pool);
  upper[0] = x[0];
  const double h = 1e-4 * 0.2;
  auto admissible = [&](const Eigen::VectorXd& q) { return q[0] >= x[0] - 0.3 * h; };
  const Eigen::VectorXd g = finiteDifferenceGradient(f, x, lower, upper, 1e-4, false, nullptr, admissible);
  EXPECT_NEAR(g[0] - analytic(x)[0], -gait.c[0] * h / 4, 1e-6);
  EXPECT_EQ(f.evaluations(), 4);
  for (const auto& p : seen) EXPECT_TRUE(admissible(p)) << p.transpose();
}

TEST_F(CachedObjectiveTest, FailuresAreCountedByCauseWithTheFirstMessage) {
  for (int threads : {1, 2}) {
    WorkerPool pool(threads);
    CachedObjective f(*J, [&](const Eigen::VectorXd& p, int) {
      if (p[0] > 0.5) throw NumericalError("whole-body IK", p[0], "knee_angle_r", "outside its range");
      if (p[0] < -0.5) throw InputError(SourceLoc{"s.xml", 3, "x_oic"}, "no periodic solution " + std::to_string(p[0]));
      return gait(p);
    }, pool);
    f.evaluate(std::vector<Eigen::VectorXd>{Eigen::Vector3d(0.7, 0, 1), Eigen::Vector3d(-0.6, 0, 1),
                                            Eigen::Vector3d(0.8, 0, 1), Eigen::Vector3d(0, 0, 1),
                                            Eigen::Vector3d(-0.9, 0, 1)});
    const auto& c = f.failureCauses();
    ASSERT_EQ(c.size(), 2u) << threads;
    EXPECT_EQ(c.at("whole-body IK: knee_angle_r").count, 2);
    EXPECT_NE(c.at("whole-body IK: knee_angle_r").first.find("t=0.7"), std::string::npos) << c.at("whole-body IK: knee_angle_r").first;
    EXPECT_EQ(c.at("input").count, 2);
    EXPECT_NE(c.at("input").first.find("-0.6"), std::string::npos) << c.at("input").first;
    EXPECT_EQ(f.failures(), 4);
  }
}

}  // namespace
}  // namespace gaitapp
