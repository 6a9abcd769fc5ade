// The measures of a walk (core/gait/gait_metrics.h) on synthetic signals whose answers are
// known in closed form: a periodic cycle with smooth ground forces (heel strike and toe off
// where they cross 20 N), sinusoidal knee and pelvis angles, a force step, a drifting hip.
#include <cmath>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/gait/gait_metrics.h"

namespace gaitapp {
namespace {

constexpr double kT = 1.0, kDt = 0.01, kStance = 0.6, kSpeed = 1.2, kMass = 70;
constexpr double kHeelR = 0.13;  // s: right heel strike (the right vertical force rises through 20 N)
constexpr double kDeg = M_PI / 180;

// Vertical force of a foot whose heel strikes at hs: above 20 N for kStance of the cycle.
double verticalForce(double t, double hs) {
  const double c = hs + 0.5 * kStance * kT;
  return 20 + 600 * (std::cos(2 * M_PI * (t - c) / kT) - std::cos(M_PI * kStance));
}
// Knee flexion (deg) of the right leg at time t: 20 + 15 sin(2 pi t / T).
double kneeFlexR(double t) { return 20 + 15 * std::sin(2 * M_PI * t / kT); }

// One periodic cycle at 100 Hz, 0 .. T - dt.
WalkRecord syntheticCycle() {
  WalkRecord w;
  w.coordinates = {"pelvis_tx", "pelvis_list", "pelvis_tilt", "pelvis_rotation", "hip_flexion_r", "hip_flexion_l",
                   "knee_angle_r", "knee_angle_l"};
  w.rotational = {false, true, true, true, true, true, true, true};
  const int n = static_cast<int>(std::lround(kT / kDt));
  w.time = Eigen::VectorXd::LinSpaced(n, 0, kT - kDt);
  w.q.resize(n, w.coordinates.size());
  w.grfVertical.resize(n, 2);
  w.angMom = Eigen::MatrixXd::Zero(n, 3);
  w.tau = Eigen::MatrixXd::Zero(n, w.coordinates.size());
  w.muscles = {"step", "smooth", "tiny"};
  w.muscleForce.resize(n, 3);
  w.activation.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = w.time[i], ph = 2 * M_PI * t / kT;
    w.q.row(i) << kSpeed * t, 3 * kDeg * std::sin(ph), 2 * kDeg * std::cos(ph), 5 * kDeg * std::sin(ph), 0.3 * std::sin(ph),
        -0.3 * std::sin(ph), -kneeFlexR(t) * kDeg, -kneeFlexR(t + 0.5 * kT) * kDeg;
    w.grfVertical(i, 0) = std::max(0.0, verticalForce(t, kHeelR));
    w.grfVertical(i, 1) = std::max(0.0, verticalForce(t, kHeelR + 0.5 * kT) + (t < 0.5 ? 0.0 : 0.0));
    w.angMom.row(i) << 2 * std::sin(ph), 0.5 * std::cos(ph), 0;
    // 100 N, 150 N from frame 30 to 59: a step of 50 N (1/3 of the peak) at frame 29 -> 30.
    w.muscleForce.row(i) << (i >= 30 && i < 60 ? 150.0 : 100.0), 200 + 100 * std::sin(ph), (i % 2 ? 5.0 : 0.0);
    w.activation.row(i) << 0.1, 0.1, 0.1;
  }
  // Left vertical force: its own heel strike half a cycle later (wrapping through t = T).
  for (int i = 0; i < n; ++i) {
    const double t = w.time[i];
    w.grfVertical(i, 1) = std::max(0.0, std::max(verticalForce(t, kHeelR + 0.5 * kT), verticalForce(t, kHeelR - 0.5 * kT)));
    w.grfVertical(i, 0) = std::max(0.0, std::max(verticalForce(t, kHeelR), verticalForce(t, kHeelR + kT)));
  }
  w.grfTime = w.time;
  w.mass = kMass;
  w.period = kT;
  w.advance = kSpeed * kT;
  return w;
}

TEST(GaitMetrics, ThresholdCrossingsInterpolateBetweenSamples) {
  Eigen::VectorXd t(4), f(4);
  t << 0, 1, 2, 3;
  f << 0, 40, 40, 0;
  const auto up = thresholdCrossings(t, f, 20, true), down = thresholdCrossings(t, f, 20, false);
  ASSERT_EQ(up.size(), 1u);
  ASSERT_EQ(down.size(), 1u);
  EXPECT_DOUBLE_EQ(up[0], 0.5);
  EXPECT_DOUBLE_EQ(down[0], 2.5);
}

TEST(GaitMetrics, HeelStrikesAndToeOffsComeFromTheGroundForce) {
  const WalkRecord w = syntheticCycle();
  const GaitEvents e = findGaitEvents(unrollPeriodic(w, 3));
  EXPECT_NEAR(e.cycleStart, kHeelR, 1e-4);
  EXPECT_NEAR(e.cycleEnd, kHeelR + kT, 1e-4);
  EXPECT_NEAR(e.legs[0].toeOff, kHeelR + kStance * kT, 1e-4);
  EXPECT_NEAR(e.legs[1].heelStrike, kHeelR + 0.5 * kT, 1e-4);
  EXPECT_NEAR(e.legs[1].toeOff, kHeelR + (0.5 + kStance) * kT, 1e-4);
}

TEST(GaitMetrics, KnownCycleMeasures) {
  const WalkMetrics m = measureWalk(syntheticCycle());
  EXPECT_NEAR(m.cycleTime, kT, 1e-4);
  EXPECT_NEAR(m.cadence, 120 / kT, 1e-2);
  EXPECT_NEAR(m.speed, kSpeed, 1e-9);
  EXPECT_NEAR(m.stepLength, 0.5 * kSpeed * kT, 1e-4);
  EXPECT_NEAR(m.stanceFraction[0], kStance, 1e-4);
  EXPECT_NEAR(m.stanceFraction[1], kStance, 1e-4);
  // Knee flexion at heel strike, its smallest value in stance and largest in swing.
  EXPECT_NEAR(m.kneeFlexionAtHeelStrike[0], kneeFlexR(kHeelR), 0.01);
  double lo = 1e9, hi = -1e9;
  for (double t = kHeelR; t <= kHeelR + kStance; t += 1e-4) lo = std::min(lo, kneeFlexR(t));
  for (double t = kHeelR + kStance; t <= kHeelR + 1; t += 1e-4) hi = std::max(hi, kneeFlexR(t));
  EXPECT_NEAR(m.kneeFlexionStanceMin[0], lo, 0.05);
  EXPECT_NEAR(m.kneeFlexionSwingPeak[0], hi, 0.05);
  // The left leg is the right one half a cycle later.
  EXPECT_NEAR(m.kneeFlexionAtHeelStrike[1], m.kneeFlexionAtHeelStrike[0], 0.01);
  EXPECT_NEAR(m.pelvisListRange, 6, 0.01);
  EXPECT_NEAR(m.pelvisTiltRange, 4, 0.01);
  EXPECT_NEAR(m.pelvisRotationRange, 10, 0.02);
  EXPECT_NEAR(m.frontalAngularMomentumP2P, 4, 0.01);
  EXPECT_NEAR(m.verticalAngularMomentumP2P, 1, 0.01);
}

TEST(GaitMetrics, ForceStepIsTheWorstJumpAndSmallMusclesAreNotJudged) {
  const WalkMetrics m = measureWalk(syntheticCycle());
  EXPECT_EQ(m.forceJumpMuscle, "step");  // not "tiny" (5 N peak, below the 10 N floor), which jumps 100 %
  EXPECT_NEAR(m.forceJump, 50.0 / 150.0, 1e-12);
  EXPECT_NEAR(m.forceJumpPeak, 150, 1e-12);
  // The first jump of the step: frame 29 -> 30 (the step down at 59 -> 60 is as large).
  EXPECT_NEAR(m.forceJumpTime, 0.29, 1e-9);
  EXPECT_NEAR(m.forceJumpPercent, 100 * (0.29 - kHeelR) / kT, 0.02);
}

TEST(GaitMetrics, ForceJumpAcrossTheCycleEndCounts) {
  WalkRecord w = syntheticCycle();
  w.muscleForce.col(0).setConstant(100);
  w.muscleForce(w.nframe() - 1, 0) = 300;  // last frame, then the next cycle's first (100): 2/3
  const WalkMetrics m = measureWalk(w);
  EXPECT_NEAR(m.forceJump, 200.0 / 300.0, 1e-12);
}

TEST(GaitMetrics, EarlySwingHipMomentIgnoresStance) {
  WalkRecord w = syntheticCycle();
  const int h = w.coordinateIndex("hip_flexion_r");
  const double toeOff = kHeelR + kStance * kT, swing = (1 - kStance) * kT;
  for (int i = 0; i < w.nframe(); ++i) {
    const double t = w.time[i];
    // 2 N m/kg in mid stance (not early swing), a 0.5 N m/kg bump in early swing.
    const double x = (t - (toeOff + swing / 6)) / (swing / 12);
    w.tau(i, h) = kMass * (0.5 * std::exp(-x * x) + (t > kHeelR + 0.2 && t < kHeelR + 0.4 ? 2.0 : 0.0));
  }
  const WalkMetrics m = measureWalk(w);
  EXPECT_NEAR(m.earlySwingHipFlexionMoment[0], 0.5, 0.01);
}

TEST(GaitMetrics, ClosureIsTheDriftOverOneCycle) {
  WalkRecord w = syntheticCycle();
  const int h = w.coordinateIndex("hip_flexion_r");
  for (int i = 0; i < w.nframe(); ++i) w.q(i, h) += 0.01 * w.time[i] / kT;  // 0.573 deg per cycle
  const WalkMetrics m = measureWalk(w);
  EXPECT_EQ(m.closureWorstCoordinate, "hip_flexion_r");
  // The end is the quadratic through the last three samples at t = T: its error on the
  // 0.3 rad sine of the hip is q''' h1 h2 h3 / 6 = 0.0043 deg (h = 10, 20, 30 ms).
  EXPECT_NEAR(m.closureWorst, 0.01 / kDeg, 5e-3);
  // pelvis_tx advances by exactly the stride: no closure error.
  EXPECT_NEAR(m.closure[w.coordinateIndex("pelvis_tx")], 0, 1e-6);
}

TEST(GaitMetrics, MeasuredTrialIsCutBetweenItsHeelStrikes) {
  // Two cycles of the synthetic walk as a measured (not periodic) trial.
  const WalkRecord w = unrollPeriodic(syntheticCycle(), 2);
  const WalkMetrics m = measureWalk(w);
  EXPECT_NEAR(m.events.cycleStart, kHeelR, 1e-4);
  EXPECT_NEAR(m.cycleTime, kT, 1e-4);
  EXPECT_NEAR(m.speed, kSpeed, 1e-6);
  EXPECT_NEAR(m.kneeFlexionSwingPeak[0], measureWalk(syntheticCycle()).kneeFlexionSwingPeak[0], 1e-9);
}

TEST(GaitMetrics, NoHeelStrikeIsAnInputError) {
  WalkRecord w = syntheticCycle();
  w.grfVertical.setConstant(700);  // both feet always down
  EXPECT_THROW(measureWalk(w), InputError);
}

}  // namespace
}  // namespace gaitapp
