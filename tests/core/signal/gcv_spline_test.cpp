#include "core/signal/gcv_spline.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include "tests/max_error.h"

namespace gaitapp {
namespace {

TEST(GcvSpline, InterpolatesAndDifferentiatesSmoothFunction) {
  // Non-uniform knots on f(x) = sin(2x) + 0.3 x^2.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.004, 0.004);
  const int n = 201;
  Eigen::VectorXd x(n), y(n);
  for (int i = 0; i < n; ++i) x[i] = 0.01 * i + (i > 0 && i < n - 1 ? jitter(rng) : 0.0);
  for (int i = 0; i < n; ++i) y[i] = std::sin(2 * x[i]) + 0.3 * x[i] * x[i];
  GcvSpline s = GcvSpline::fit(x, y);
  test::MaxError e1;
  test::MaxError e2;
  test::MaxError eKnot;
  test::MaxError e0;
  for (int i = 0; i < n; ++i) eKnot.add(std::abs(s.eval(x[i]) - y[i]));
  // Away from the ends (natural end conditions bias the last few intervals).
  for (double t = 0.3; t <= 1.7; t += 0.00731) {
    e0.add(std::abs(s.eval(t, 0) - (std::sin(2 * t) + 0.3 * t * t)));
    e1.add(std::abs(s.eval(t, 1) - (2 * std::cos(2 * t) + 0.6 * t)));
    e2.add(std::abs(s.eval(t, 2) - (-4 * std::sin(2 * t) + 0.6)));
  }
  EXPECT_TRUE(eKnot.within(1e-12));
  EXPECT_TRUE(e0.within(1e-10));
  EXPECT_TRUE(e1.within(1e-8));
  EXPECT_TRUE(e2.within(1e-6));
}

// A table's splines (banded LU, docs/io.md "GCV spline") at the size of subject01's padded 6 Hz
// kinematics (211 rows padded to 421 knots): interpolation holds to the bit at the knots and the
// second derivative is within 5e-8 of the truth. The banded LU gives 0 and 1.4e-8 here; the
// sparse LU of GcvSpline::fit gave 1.3e-11 and 4.4e-7 (rounding, not approximation: udot, and
// so the SO forces, carry it).
TEST(GcvSpline, TableOfFourHundredKnotsIsExactAtKnotsAndAccurateInSecondDerivative) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> jitter(-0.004, 0.004);
  const int n = 421;
  Table t;
  t.time.resize(n);
  t.labels = {"y"};
  t.data.resize(n, 1);
  for (int i = 0; i < n; ++i) t.time[i] = 0.01 * i + (i > 0 && i < n - 1 ? jitter(rng) : 0.0);
  for (int i = 0; i < n; ++i) t.data(i, 0) = std::sin(2 * t.time[i]) + 0.3 * t.time[i] * t.time[i];
  const GcvSplineSet set(t);
  const GcvSpline& s = set.spline(0);
  test::MaxError eKnot, e1, e2;
  for (int i = 0; i < n; ++i) eKnot.add(std::abs(s.eval(t.time[i]) - t.data(i, 0)));
  for (double x = 0.3; x <= t.time[n - 1] - 0.3; x += 0.00731) {
    e1.add(std::abs(s.eval(x, 1) - (2 * std::cos(2 * x) + 0.6 * x)));
    e2.add(std::abs(s.eval(x, 2) - (-4 * std::sin(2 * x) + 0.6)));
  }
  EXPECT_TRUE(eKnot.within(0.0));
  EXPECT_TRUE(e1.within(2e-10));
  EXPECT_TRUE(e2.within(5e-8));
}

// A table's columns are solved together (one factorization, all right-hand sides in one
// dgbtrs): each column's spline is the table of that column alone, to the bit.
TEST(GcvSpline, TableColumnsEqualTheirOneColumnTables) {
  Table t;
  const int n = 40;
  t.time = Eigen::VectorXd::LinSpaced(n, 0, 1.3);
  t.time[7] += 0.004;
  t.labels = {"a", "b", "c"};
  t.data.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double x = t.time[i];
    t.data.row(i) << std::sin(3 * x), std::exp(x) - x * x, std::cos(7 * x) * x;
  }
  const GcvSplineSet set(t);
  for (int c = 0; c < 3; ++c) {
    Table one = t;
    one.labels = {t.labels[c]};
    one.data = t.data.col(c);
    const GcvSplineSet alone(one);
    for (double x = 0; x <= 1.3; x += 0.0173)
      for (int order = 0; order <= 2; ++order) EXPECT_EQ(set.spline(c).eval(x, order), alone.spline(0).eval(x, order));
  }
}

// The banded and the sparse factorization solve one system: they agree to rounding.
TEST(GcvSpline, TableSplinesAgreeWithSingleFitsToRounding) {
  const int n = 60;
  Table t;
  t.time = Eigen::VectorXd::LinSpaced(n, 0, 2);
  t.labels = {"y"};
  t.data = t.time.array().sin().matrix() + 0.1 * t.time.array().square().matrix();
  const GcvSpline banded = GcvSplineSet(t).spline(0), sparse = GcvSpline::fit(t.time, t.data.col(0));
  test::MaxError e0, e2;
  for (double x = 0; x <= 2; x += 0.0137) {
    e0.add(std::abs(banded.eval(x) - sparse.eval(x)));
    e2.add(std::abs(banded.eval(x, 2) - sparse.eval(x, 2)));
  }
  EXPECT_TRUE(e0.within(1e-12));
  EXPECT_TRUE(e2.within(1e-8));
}

TEST(GcvSpline, DerivativesAgreeWithFiniteDifferences) {
  const int n = 30;
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, 0, 3);
  Eigen::VectorXd y = x.array().exp().sin();
  GcvSpline s = GcvSpline::fit(x, y);
  const double h = 1e-5;
  for (double t : {0.37, 1.234, 2.71}) {
    EXPECT_NEAR(s.eval(t, 1), (s.eval(t + h) - s.eval(t - h)) / (2 * h), 1e-7);
    EXPECT_NEAR(s.eval(t, 2), (s.eval(t + h, 1) - s.eval(t - h, 1)) / (2 * h), 1e-6);
  }
}

TEST(GcvSpline, NaturalEndConditionsHold) {
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(12, 0, 1);
  Eigen::VectorXd y = (5 * x).array().cos();
  GcvSpline s = GcvSpline::fit(x, y);
  EXPECT_NEAR(s.eval(0.0, 3), 0.0, 1e-8);
  EXPECT_NEAR(s.eval(0.0, 4), 0.0, 1e-6);
  EXPECT_NEAR(s.eval(1.0, 3), 0.0, 1e-8);
  EXPECT_NEAR(s.eval(1.0, 4), 0.0, 1e-6);
}

TEST(GcvSpline, GcvSmoothsNoiseTowardTheTruth) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  const int n = 120;
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, 0, 2 * M_PI);
  Eigen::VectorXd truth = x.array().sin(), y(n);
  for (int i = 0; i < n; ++i) y[i] = truth[i] + noise(rng);
  GcvSpline s = GcvSpline::fit(x, y, -1.0);
  double rmsFit = 0, rmsNoise = 0;
  for (int i = 0; i < n; ++i) {
    rmsFit += std::pow(s.eval(x[i]) - truth[i], 2);
    rmsNoise += std::pow(y[i] - truth[i], 2);
  }
  EXPECT_GT(s.smoothing(), 0.0);
  EXPECT_LT(std::sqrt(rmsFit / n), 0.5 * std::sqrt(rmsNoise / n));
  // Residual degrees of freedom are between 0 and n - 3 (the quadratic null space).
  EXPECT_GT(s.traceInfluence(), 3.0);
  EXPECT_LT(s.traceInfluence(), n);
}

TEST(GcvSpline, LargeSmoothingGivesQuadraticFit) {
  // p -> infinity: the least-squares quadratic (null space of s''').
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(20, -1, 1);
  Eigen::VectorXd y = 1 + 2 * x.array() + 3 * x.array().square();
  y[7] += 0.1;
  GcvSpline s = GcvSpline::fitWithSmoothing(x, y, 1e4);
  // Independent least-squares quadratic.
  Eigen::MatrixXd V(20, 3);
  V.col(0).setOnes();
  V.col(1) = x;
  V.col(2) = x.array().square();
  Eigen::Vector3d c = V.colPivHouseholderQr().solve(y);
  for (double t : {-0.8, 0.1, 0.5}) EXPECT_NEAR(s.eval(t), c[0] + c[1] * t + c[2] * t * t, 1e-4);
  EXPECT_NEAR(s.eval(0.5, 2), 2 * c[2], 1e-2);
}

}  // namespace
}  // namespace gaitapp
