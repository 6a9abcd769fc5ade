// A walk beside a measured one (core/gait/walk_comparison.h) on synthetic signals: RMS and
// Pearson r of known sines, a cycle normalized from its own heel strike, EMG on/off agreement
// of a known burst, the table reader's errors, and the criteria table built from them.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/gait/gait_criteria.h"
#include "core/gait/walk_comparison.h"
#include "test_support.h"

namespace gaitapp {
namespace {

// n samples of one period (end excluded) of amplitude * sin(2 pi s + phase) + offset.
Eigen::VectorXd sine(int n, double amplitude, double phase, double offset) {
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) y[i] = amplitude * std::sin(2 * M_PI * i / n + phase) + offset;
  return y;
}

TEST(WalkComparison, RmsAndPearsonOfKnownSines) {
  const Eigen::VectorXd a = sine(200, 1, 0, 0);
  EXPECT_NEAR(rmsDifference(a, sine(200, 1, 0, 0.3)), 0.3, 1e-12);
  EXPECT_NEAR(pearsonR(a, sine(200, 1, 0, 0.3)), 1, 1e-12);
  // A phase lag phi: r = cos(phi), RMS = sqrt(1 - cos(phi)) (unit amplitudes).
  const double phi = 0.7;
  EXPECT_NEAR(pearsonR(a, sine(200, 1, phi, 5)), std::cos(phi), 1e-12);
  EXPECT_NEAR(rmsDifference(a, sine(200, 1, phi, 0)), std::sqrt(1 - std::cos(phi)), 1e-12);
  EXPECT_NEAR(pearsonR(a, sine(200, 2, M_PI, 0)), -1, 1e-12);
  EXPECT_EQ(pearsonR(a, Eigen::VectorXd::Constant(200, 3)), 0.0);
}

// A periodic cycle (T = 1 s, 200 Hz): right heel strike at hs, the knee angle a sine of the
// phase since it, and one activation on from 0 to 30 % of the cycle.
WalkRecord cycleFrom(double hs) {
  WalkRecord w;
  w.coordinates = {"pelvis_tx", "hip_flexion_r", "knee_angle_r", "ankle_angle_r"};
  w.rotational = {false, true, true, true};
  const int n = 200;
  w.time = Eigen::VectorXd::LinSpaced(n, 0, 1 - 1.0 / n);
  w.q.resize(n, 4);
  w.grfVertical.resize(n, 2);
  w.muscles = {"m"};
  w.activation.resize(n, 1);
  w.muscleForce.resize(n, 1);
  for (int i = 0; i < n; ++i) {
    const double t = w.time[i];
    double ph = std::fmod(t - hs + 1, 1.0);  // phase since the right heel strike
    w.q.row(i) << t, 0.3 * std::sin(2 * M_PI * ph), -0.5 * (1 - std::cos(2 * M_PI * ph)), 0.1 * std::cos(2 * M_PI * ph);
    auto force = [](double p) { return 20 + 500 * (std::cos(2 * M_PI * (p - 0.3)) - std::cos(M_PI * 0.6)); };
    w.grfVertical(i, 0) = std::max(0.0, std::max(force(ph), force(ph - 1)));
    const double pl = std::fmod(ph + 0.5, 1.0);
    w.grfVertical(i, 1) = std::max(0.0, std::max(force(pl), force(pl - 1)));
    w.activation(i, 0) = ph < 0.3 ? 1.0 : 0.05;
    w.muscleForce(i, 0) = 100 * w.activation(i, 0);
  }
  w.grfTime = w.time;
  w.period = 1;
  w.advance = 1;
  w.mass = 70;
  return w;
}

TEST(WalkComparison, CycleIsNormalizedFromTheRightHeelStrike) {
  // The same walk sampled from two different starts gives the same normalized curve.
  const WalkRecord a = cycleFrom(0.137), b = cycleFrom(0.61);
  const Eigen::MatrixXd ca = normalizedCycle(a, measureWalk(a).events, {"knee_angle_r"});
  const Eigen::MatrixXd cb = normalizedCycle(b, measureWalk(b).events, {"knee_angle_r"});
  ASSERT_EQ(ca.rows(), 101);
  EXPECT_NEAR(ca(0, 0), 0, 0.05);                      // straight knee at heel strike
  EXPECT_NEAR(ca(50, 0), -180 / M_PI, 0.05);           // -1 rad at 50 %
  EXPECT_LT(rmsDifference(ca.col(0), cb.col(0)), 0.05);  // deg
  EXPECT_GT(pearsonR(ca.col(0), cb.col(0)), 0.9999);
}

TEST(WalkComparison, EmgAgreementOfAKnownBurst) {
  const WalkRecord w = cycleFrom(0.25);
  const GaitEvents e = measureWalk(w).events;
  EmgGroup g;
  g.name = "G";
  g.muscles = {"m"};
  g.on = {{0, 29}, {95, 100}};
  // On at 0-30 % (bins 0.5 .. 29.5); the table: 0.5 .. 28.5 and 95.5 .. 99.5: 6 of 100 bins differ.
  EXPECT_NEAR(emgTimingAgreement(w, e, g), 0.94, 1e-12);
  g.on = {{0, 30}};
  EXPECT_NEAR(emgTimingAgreement(w, e, g), 1.0, 1e-12);
  g.muscles = {"absent"};
  EXPECT_THROW(emgTimingAgreement(w, e, g), InputError);
}

std::string writeTable(const std::string& text) {
  const std::string path = test::tempDir("emg") + "/timing.tsv";
  std::ofstream(path) << text;
  return path;
}

TEST(WalkComparison, EmgTableIsRead) {
  const auto groups = readEmgTiming(writeTable("# comment\ngroup\tmuscles\ton_off\nGMED\ta_r b_r\t0-29;95-100\nRF\tc_r\t55-66\n"));
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].muscles, (std::vector<std::string>{"a_r", "b_r"}));
  ASSERT_EQ(groups[0].on.size(), 2u);
  EXPECT_EQ(groups[0].on[1], (std::pair<double, double>{95, 100}));
  EXPECT_EQ(groups[1].line, 4);
}

TEST(WalkComparison, BadEmgRowNamesItsLine) {
  try {
    readEmgTiming(writeTable("group\tmuscles\ton_off\nGMED\ta_r\t29-3\n"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 2);
    EXPECT_NE(std::string(e.what()).find("29-3"), std::string::npos) << e.what();
  }
}

TEST(WalkComparison, TheSameWalkMeasuredMeetsTheCurveCriteria) {
  // The periodic cycle against the same walk as a measured trial of three cycles.
  const WalkRecord a = cycleFrom(0.137), b = unrollPeriodic(cycleFrom(0.61), 3);
  const WalkMetrics m = measureWalk(a);
  const WalkComparison c = compareWalks(a, m, &b, {});
  ASSERT_EQ(c.curves.size(), 3u);
  for (const CurveComparison& cc : c.curves) {
    EXPECT_LT(cc.rms, 0.1) << cc.coordinate;
    EXPECT_GT(cc.r, 0.999) << cc.coordinate;
  }
  EXPECT_NEAR(c.reference.cycleTime, 1, 1e-3);
  // No pelvis angles in either walk: those ratios are not measured, the curves are met.
  EXPECT_LT(c.pelvisListRatio, 0);
  int met = 0, unmeasured = 0;
  for (const Criterion& k : normalGaitCriteria(m, &c)) {
    if (k.id == "3" && k.what.find("vs reference") != std::string::npos) met += k.met();
    if (k.id == "3" && k.what.find("pelvis") != std::string::npos) unmeasured += !k.measured;
  }
  EXPECT_EQ(met, 6);
  EXPECT_EQ(unmeasured, 3);
  EXPECT_NE(formatCriteria(normalGaitCriteria(m, &c), true).find("| 3 | knee_angle_r RMS vs reference |"), std::string::npos);
}

}  // namespace
}  // namespace gaitapp
