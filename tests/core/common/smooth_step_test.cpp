// The smooth steps of core/common/smooth_step.h: end values, vanishing end rates (and, for the
// quintic, end curvatures), monotonicity, and derivatives against central differences.
#include "core/common/smooth_step.h"

#include <gtest/gtest.h>

namespace gaitapp {
namespace {

TEST(SmoothStep, QuinticEndsAndDerivatives) {
  EXPECT_EQ(quinticStep(0), 0);
  EXPECT_EQ(quinticStep(1), 1);
  EXPECT_EQ(quinticStepRate(0), 0);
  EXPECT_EQ(quinticStepRate(1), 0);
  EXPECT_EQ(quinticStepCurvature(0), 0);
  EXPECT_EQ(quinticStepCurvature(1), 0);
  EXPECT_DOUBLE_EQ(quinticStep(0.5), 0.5);
  const double h = 1e-5;
  for (double x = 0.01; x < 1; x += 0.0137) {
    EXPECT_NEAR(quinticStepRate(x), (quinticStep(x + h) - quinticStep(x - h)) / (2 * h), 1e-8) << x;
    EXPECT_NEAR(quinticStepCurvature(x), (quinticStepRate(x + h) - quinticStepRate(x - h)) / (2 * h), 1e-7) << x;
    EXPECT_GT(quinticStep(x + 0.01), quinticStep(x)) << x;
  }
}

TEST(SmoothStep, QuinticBetweenMapsTheIntervalAndClamps) {
  double y, yd, ydd;
  quinticStepBetween(2, 5, 4, -1, 1, y, yd, ydd);  // before x0: held at y0, at rest
  EXPECT_EQ(y, 5);
  EXPECT_EQ(yd, 0);
  quinticStepBetween(2, 5, 4, -1, 3, y, yd, ydd);  // mid: half way, rate d * 30/16 / L
  EXPECT_DOUBLE_EQ(y, 2);
  EXPECT_DOUBLE_EQ(yd, -6 * 1.875 / 2);
  EXPECT_NEAR(ydd, 0, 1e-15);
  EXPECT_EQ(quinticStepBetween(2, 5, 4, -1, 9), -1);  // after x1: held at y1
  const double h = 1e-6, x = 2.7;
  quinticStepBetween(2, 5, 4, -1, x, y, yd, ydd);
  EXPECT_NEAR(yd, (quinticStepBetween(2, 5, 4, -1, x + h) - quinticStepBetween(2, 5, 4, -1, x - h)) / (2 * h), 1e-7);
}

TEST(SmoothStep, CubicClampedIsC1WithUnitEnds) {
  EXPECT_EQ(cubicStepClamped(-1), 0);
  EXPECT_EQ(cubicStepClamped(0), 0);
  EXPECT_EQ(cubicStepClamped(1), 1);
  EXPECT_EQ(cubicStepClamped(2), 1);
  EXPECT_DOUBLE_EQ(cubicStepClamped(0.5), 0.5);
  const double h = 1e-7;  // the rate vanishes at both ends: no kink where the clamp takes over
  EXPECT_NEAR((cubicStepClamped(h) - cubicStepClamped(0)) / h, 0, 1e-6);
  EXPECT_NEAR((cubicStepClamped(1) - cubicStepClamped(1 - h)) / h, 0, 1e-6);
}

}  // namespace
}  // namespace gaitapp
