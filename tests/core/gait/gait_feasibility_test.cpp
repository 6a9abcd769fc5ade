// assessFeasibility: reserves above 5 % of a joint's peak torque and pelvis residuals above
// 2 N m / 7.4 N make a gait infeasible, each named with its joint and amount.
#include "core/gait/gait_feasibility.h"

#include <gtest/gtest.h>

#include "core/render/render_fixture.h"
#include "core/report/synthetic_gait.h"
#include "test_support.h"

namespace gaitapp {
namespace {

// The synthetic gait with torques and reserves: every driven joint peaks at 100 N m, its
// reserve at `reserve` N m (the knee's at kneeReserve).
GaitResult gaitWith(double reserve, double kneeReserve, double residualMoment, double residualForce) {
  const Model& model = test::bundledModel();
  GaitResult r = test::syntheticGait(model, false, 20);
  r.drivenCoordinates = {"hip_flexion_r", "hip_adduction_r", "knee_angle_r", "ankle_angle_r"};
  r.tau.setZero(r.nframe(), model.ncoord());
  r.reserve.setZero(r.nframe(), 4);
  for (int k = 0; k < 4; ++k) {
    const int c = model.coordinateIndex(r.drivenCoordinates[k]);
    r.tau(3, c) = -100;
    r.reserve(5, k) = k == 2 ? kneeReserve : -reserve;
  }
  r.maxPelvisResidualMoment = residualMoment;
  r.maxPelvisResidualForce = residualForce;
  return r;
}

TEST(GaitFeasibility, WithinTheLimitsIsFeasible) {
  const Feasibility f = assessFeasibility(test::bundledModel(), gaitWith(4.9, 4.9, 1.9, 7.3));
  EXPECT_TRUE(f.feasible);
  EXPECT_TRUE(f.violations.empty());
}

TEST(GaitFeasibility, EachExceededLimitIsNamedWithItsJointAndAmount) {
  const Feasibility f = assessFeasibility(test::bundledModel(), gaitWith(6, 17, 8.8, 7.5));
  EXPECT_FALSE(f.feasible);
  ASSERT_EQ(f.violations.size(), 6u);
  // Reserves, largest first: the knee (17 %), then the others (6 %) in driven order.
  EXPECT_EQ(f.violations[0].joint, "knee_angle_r");
  EXPECT_NEAR(f.violations[0].amount, 0.17, 1e-12);
  EXPECT_EQ(f.violations[0].peakTorque, 100);
  EXPECT_EQ(f.violations[1].joint, "hip_flexion_r");
  EXPECT_NEAR(f.violations[1].amount, 0.06, 1e-12);
  EXPECT_EQ(f.violations[4].quantity, "pelvis_residual_moment");
  EXPECT_EQ(f.violations[4].amount, 8.8);
  EXPECT_EQ(f.violations[5].quantity, "pelvis_residual_force");
  EXPECT_EQ(describeViolation(f.violations[0]), "knee_angle_r: reserves 17.0 % of its peak torque 100.0 N m (limit 5 %)");
  EXPECT_EQ(describeViolation(f.violations[4]), "pelvis residual moment 8.80 N m (limit 2.0 N m)");
  // Other limits.
  FeasibilityLimits loose;
  loose.reserveFraction = 0.2;
  loose.residualMoment = 10;
  loose.residualForce = 10;
  EXPECT_TRUE(assessFeasibility(test::bundledModel(), gaitWith(6, 17, 8.8, 7.5), loose).feasible);
}

}  // namespace
}  // namespace gaitapp
