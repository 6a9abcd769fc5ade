// solvePeriodicStart (core/gait/periodic_start.h) on synthetic cycle maps: a linear map with an
// unstable mode (1.33) and a slow one (0.96), as the GMED study's IK has (docs/whole_body_ik.md,
// "Periodic start"), and a column the projection ignores.
#include <cmath>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/gait/periodic_start.h"

namespace gaitapp {
namespace {

// s (2n = 4) -> M s + b c + G p + k, the projection setting s[0] to 0 (an inert seed, as the
// pelvis translations are: the start puts the COG on its target) and the end meeting it too.
struct LinearCycle {
  Eigen::Matrix4d M;
  Eigen::Vector4d b, k;
  Eigen::Matrix<double, 4, 2> G;
  int calls = 0;
  LinearCycle() {
    Eigen::Matrix4d V;
    V << 1, 0.2, 0, 0.1, 0.3, 1, 0.1, 0, 0, 0.2, 1, 0.3, 0.1, 0, 0.2, 1;
    M = V * Eigen::Vector4d(1.33, 0.96, 0.09, 0.02).asDiagonal() * V.inverse();
    M.col(0).setZero();
    M.row(0).setZero();
    b << 0, -1, 2, 0.3;
    k << 0, 0.02, -0.03, 0.04;
    G << 0, 0, 0.5, 2, -1, 0.3, 0, 1;
  }
  CycleFunction fn() {
    return [this](const Eigen::VectorXd& p, const Eigen::VectorXd& z) {
      ++calls;
      Eigen::Vector4d s = z.head(4);
      s[0] = 0;
      CycleEnds e;
      e.start = s;
      e.end = M * s + b * z[4] + G * p + k;
      return e;
    };
  }
};

TEST(PeriodicStart, NewtonFindsTheFixedPointOfAnUnstableLinearCycleAndItsChangeWithP) {
  LinearCycle lc;
  const Eigen::Vector2d p0(0.1, -0.2);
  Eigen::VectorXd z0 = Eigen::VectorXd::Zero(5);
  z0 << 0.3, 0.1, -0.1, 0.2, 0.05;
  const Eigen::VectorXd scale = Eigen::VectorXd::Ones(2);  // closure over the first two ("q")
  const PeriodicStart ps = solvePeriodicStart(lc.fn(), p0, z0, scale, {0});
  // One base cycle, 4 Jacobian columns (the inert one skipped), one Newton step (exact for a
  // linear map), two parameter columns.
  EXPECT_EQ(ps.cycles, 1 + 4 + 1 + 2);
  EXPECT_EQ(ps.iterations, 1);
  EXPECT_GT(ps.closure0, 0.05);
  EXPECT_LT(ps.closure, 1e-9);
  const CycleEnds at = lc.fn()(p0, ps.z);
  EXPECT_LT((at.end - at.start).cwiseAbs().maxCoeff(), 1e-9);
  // At another p the first-order move is exact too (the map is linear in p).
  const Eigen::Vector2d p(0.4, 0.1);
  const CycleEnds moved = lc.fn()(p, ps.z + ps.dzdp * (p - p0));
  EXPECT_LT((moved.end - moved.start).cwiseAbs().maxCoeff(), 1e-8);
  const CycleEnds stale = lc.fn()(p, ps.z);
  EXPECT_GT((stale.end - stale.start).cwiseAbs().maxCoeff(), 0.1);
}

TEST(PeriodicStart, AFailingStepKeepsTheBestStateAndAFailingStartThrows) {
  LinearCycle lc;
  const Eigen::Vector2d p0(0.1, -0.2);
  Eigen::VectorXd z0 = Eigen::VectorXd::Zero(5);
  int n = 0;
  // Every cycle after the Jacobian's fails: the solve keeps z0.
  const CycleFunction failing = [&](const Eigen::VectorXd& p, const Eigen::VectorXd& z) {
    if (++n > 5) throw NumericalError("whole-body IK", 0.5, "knee_angle_r", "outside its range");
    return lc.fn()(p, z);
  };
  const PeriodicStart ps = solvePeriodicStart(failing, p0, z0, Eigen::VectorXd::Ones(2), {0});
  EXPECT_EQ(ps.iterations, 0);
  EXPECT_EQ(ps.z, z0);
  EXPECT_EQ(ps.closure, ps.closure0);
  EXPECT_EQ(ps.dzdp, Eigen::MatrixXd::Zero(5, 2));
  const CycleFunction never = [](const Eigen::VectorXd&, const Eigen::VectorXd&) -> CycleEnds {
    throw NumericalError("whole-body IK", 0.1, "cog", "task error");
  };
  EXPECT_THROW(solvePeriodicStart(never, p0, z0, Eigen::VectorXd::Ones(2), {0}), NumericalError);
}

}  // namespace
}  // namespace gaitapp
