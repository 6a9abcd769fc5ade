// Muscle geometry on the project's own small fixture models (no ../shared needed):
// an analytic two-point moment arm, moment arms equal to finite differences of length
// (spline-driven joint, moving and conditional points, coupled coordinates), and a
// conditional path point switching at its range limit.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/muscle/muscle_paths.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

std::unique_ptr<Model> fixture(const std::string& name) {
  return loadModel(test::dataPath("fixtures/" + name), test::builtinRegistry());
}

// Length of every muscle at q (u = 0).
Eigen::VectorXd lengths(const Model& model, ModelData& data, PathData& paths, const Eigen::VectorXd& q) {
  setCoordinatesAndSpeeds(model, data, q, Eigen::VectorXd::Zero(model.ncoord()));
  computeMusclePaths(model, data, paths);
  return paths.length;
}

TEST(FixtureGeometry, PendulumTwoPointMuscleHasAnalyticMomentArm) {
  auto model = fixture("pendulum.osim");
  ModelData data(*model);
  PathData paths(*model);
  test::MaxError worstL;
  test::MaxError worstR;
  for (double th = -1.4; th <= 1.4; th += 0.1) {
    Eigen::VectorXd q(1);
    q[0] = th;
    lengths(*model, data, paths, q);
    // Ground point P1 = (0.1, 0.9, 0); bob point (0.05, -0.3, 0) rotating about z through (0, 1, 0).
    const double c = std::cos(th), s = std::sin(th);
    Eigen::Vector3d p2(0.05 * c + 0.3 * s, 1 + 0.05 * s - 0.3 * c, 0), p1(0.1, 0.9, 0);
    Eigen::Vector3d dp2(-0.05 * s + 0.3 * c, 0.05 * c + 0.3 * s, 0);
    const double L = (p2 - p1).norm(), r = -(p2 - p1).dot(dp2) / L;
    worstL.add(std::abs(paths.length[0] - L));
    worstR.add(std::abs(paths.momentArm(0, 0) - r));
  }
  EXPECT_TRUE(worstL.within(1e-14));
  EXPECT_TRUE(worstR.within(1e-14));
}

// r = -dL/dq by central differences at seeded random poses, for every muscle and coordinate.
test::MaxError worstFiniteDifferenceError(const Model& model, int poses, unsigned seed, double avoidWithin) {
  ModelData data(model);
  PathData paths(model);
  std::mt19937 rng(seed);
  test::MaxError worst;
  for (int k = 0; k < poses; ++k) {
    Eigen::VectorXd q = model.defaultCoordinates();
    for (int c = 0; c < model.ncoord(); ++c) {
      const auto& ci = model.coordinates()[c];
      double lo = std::isfinite(ci.rangeMin) ? ci.rangeMin : -1, hi = std::isfinite(ci.rangeMax) ? ci.rangeMax : 1;
      if (ci.independent < 0) q[c] = lo + (hi - lo) * std::uniform_real_distribution<double>(0.05, 0.95)(rng);
    }
    for (int c = 0; c < model.ncoord(); ++c)
      if (model.coordinates()[c].independent >= 0)
        q[c] = model.coordinates()[c].coupling->value(q[model.coordinates()[c].independent]);
    lengths(model, data, paths, q);
    Eigen::MatrixXd r = paths.momentArm;
    for (int c = 0; c < model.ncoord(); ++c) {
      if (model.coordinates()[c].independent >= 0) continue;
      // Ball and Free joints have u = angular velocity, not qdot: their moment arm is the
      // generalized-force one (-dL/du), which a finite difference in q does not give.
      const std::string& joint = model.bodies()[model.coordinates()[c].body].joint;
      bool qdotIsU = true;
      for (const auto& j : model.spec().joints)
        if (j.name == joint && (j.kind == JointType::Ball || j.kind == JointType::Free)) qdotIsU = false;
      if (!qdotIsU) continue;
      // Conditional points switch discontinuously: skip poses next to a range limit.
      bool nearSwitch = false;
      for (const auto& m : model.muscles())
        for (const auto& p : m.path)
          if (p.kind == PathPointKind::Conditional && p.coordinate == c &&
              (std::abs(q[c] - p.rangeMin) < avoidWithin || std::abs(q[c] - p.rangeMax) < avoidWithin))
            nearSwitch = true;
      if (nearSwitch) continue;
      const double h = 1e-6;
      Eigen::VectorXd qp = q, qm = q;
      qp[c] += h;
      qm[c] -= h;
      for (int d = 0; d < model.ncoord(); ++d)
        if (model.coordinates()[d].independent == c) {
          qp[d] = model.coordinates()[d].coupling->value(qp[c]);
          qm[d] = model.coordinates()[d].coupling->value(qm[c]);
        }
      Eigen::VectorXd dL = (lengths(model, data, paths, qp) - lengths(model, data, paths, qm)) / (2 * h);
      for (int m = 0; m < model.nmuscle(); ++m)
        worst.add(r(m, c) + dL[m], [&] { return model.muscles()[m].name + " / " + model.coordinates()[c].name; });
    }
  }
  return worst;
}

TEST(FixtureGeometry, SplineDrivenJointMomentArmsEqualFiniteDifferences) {
  auto model = fixture("pendulum_custom.osim");
  EXPECT_TRUE(worstFiniteDifferenceError(*model, 30, 7, 0).within(1e-8));
}

TEST(FixtureGeometry, ChainOfEveryJointTypeMomentArmsEqualFiniteDifferences) {
  auto model = fixture("chain.osim");
  EXPECT_TRUE(worstFiniteDifferenceError(*model, 30, 11, 1e-3).within(1e-8));
}

TEST(FixtureGeometry, BundledModelMomentArmsEqualFiniteDifferences) {
  auto model = loadModel(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::builtinRegistry());
  EXPECT_TRUE(worstFiniteDifferenceError(*model, 5, 13, 1e-3).within(1e-7));
}

TEST(FixtureGeometry, ConditionalPointSwitchesAtItsRangeLimit) {
  auto model = fixture("chain.osim");
  const int m = model->muscleIndex("lift"), c = model->coordinateIndex("b1");
  ASSERT_GE(m, 0);
  ASSERT_GE(c, 0);
  ModelData data(*model);
  PathData paths(*model);
  Eigen::Matrix<double, 3, Eigen::Dynamic> pts;
  auto activeCount = [&](double b1) {
    Eigen::VectorXd q = model->defaultCoordinates();
    q[c] = b1;
    setCoordinates(*model, data, q);
    return activePathPoints(*model, data, m, pts);
  };
  // Range [-0.5, 0.5], bounds included (OpenSim's rule).
  EXPECT_EQ(activeCount(0.5) - activeCount(0.5 + 1e-9), 1);
  EXPECT_EQ(activeCount(-0.5) - activeCount(-0.5 - 1e-9), 1);
  EXPECT_EQ(activeCount(0.0), activeCount(0.5));
}

}  // namespace
}  // namespace gaitapp
