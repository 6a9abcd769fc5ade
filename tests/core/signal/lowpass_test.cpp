#include "core/signal/lowpass.h"

#include <cmath>

#include <gtest/gtest.h>
#include "tests/max_error.h"

namespace gaitapp {
namespace {

// Amplitude of a zero-mean sinusoid over the middle half of a signal.
double midAmplitude(const Eigen::VectorXd& y) {
  int n = static_cast<int>(y.size());
  return test::maxAbs(y.segment(n / 4, n / 2));
}

Eigen::VectorXd sine(int n, double dt, double f) {
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) y[i] = std::sin(2 * M_PI * f * i * dt);
  return y;
}

TEST(Lowpass, PassesLowFrequencyWithZeroPhase) {
  const double dt = 0.01;
  Eigen::VectorXd y = sine(1000, dt, 1.0);
  Eigen::VectorXd f = lowpassIIR(y, dt, 6.0);
  // Forward-backward 3rd-order Butterworth: |H| = 1/(1+(f/fc)^6) in the analogue limit.
  EXPECT_NEAR(midAmplitude(f), 1.0, 1e-3);
  // Zero phase: the filtered signal lines up with the input in the middle.
  EXPECT_LT(test::maxAbs((f - y).segment(250, 500)), 2e-3);
}

TEST(Lowpass, RejectsHighFrequency) {
  const double dt = 0.01;
  Eigen::VectorXd f = lowpassIIR(sine(1000, dt, 30.0), dt, 6.0);
  EXPECT_LT(midAmplitude(f), 1e-3);
}

TEST(Lowpass, HalfPowerAtCutoff) {
  // Two passes of a Butterworth: gain 1/2 at the cutoff (bilinear pre-warping keeps fc exact).
  const double dt = 0.001;
  Eigen::VectorXd f = lowpassIIR(sine(20000, dt, 6.0), dt, 6.0);
  EXPECT_NEAR(midAmplitude(f), 0.5, 2e-3);
}

TEST(Lowpass, PadReflectsAndNegates) {
  Eigen::VectorXd y(5);
  y << 1, 2, 4, 7, 11;
  Eigen::VectorXd p = padSignal(y, 2);
  ASSERT_EQ(p.size(), 9);
  // Front: 2*y0 - y[2], 2*y0 - y[1]; back: 2*y4 - y[3], 2*y4 - y[2].
  Eigen::VectorXd expect(9);
  expect << 2 - 4, 2 - 2, 1, 2, 4, 7, 11, 22 - 7, 22 - 4;
  EXPECT_EQ(test::maxAbs(p - expect), 0.0);
}

TEST(Lowpass, PadKeepsALineALine) {
  Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(10, 0.5, 2.0);
  Eigen::VectorXd p = padSignal(y, 5);
  double step = y[1] - y[0];
  for (int i = 1; i < p.size(); ++i) EXPECT_NEAR(p[i] - p[i - 1], step, 1e-12);
}

TEST(Lowpass, TableFilterResamplesNonUniformTimes) {
  Table t;
  t.labels = {"a"};
  t.time.resize(50);
  t.data.resize(50, 1);
  for (int i = 0; i < 50; ++i) {
    t.time[i] = 0.01 * i + (i % 2 ? 1e-6 : 0.0);
    t.data(i, 0) = 2.0;
  }
  Table f = lowpassIIRTable(t, 6.0);
  // Step is the smallest one; a constant stays constant.
  EXPECT_NEAR(f.time[1] - f.time[0], 0.01 - 1e-6, 1e-12);
  EXPECT_EQ(f.nrow(), 50);  // t = 0, dt, ... while t <= 0.49
  EXPECT_NEAR(f.time[49], 49 * (0.01 - 1e-6), 1e-12);
  EXPECT_LT((f.data.array() - 2.0).abs().maxCoeff(), 1e-9);
}

TEST(Lowpass, DegreesToRadiansOnlyNamedColumns) {
  Table t;
  t.labels = {"knee", "pelvis_tx"};
  t.time = Eigen::VectorXd::Zero(1);
  t.data.resize(1, 2);
  t.data << 180.0, 0.5;
  t.header["inDegrees"] = "yes";
  degreesToRadians(t, {"knee"});
  EXPECT_DOUBLE_EQ(t.data(0, 0), M_PI);
  EXPECT_DOUBLE_EQ(t.data(0, 1), 0.5);
  EXPECT_FALSE(t.inDegrees());
}

}  // namespace
}  // namespace gaitapp
