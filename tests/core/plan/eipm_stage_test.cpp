#include "core/plan/eipm_stage.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace gaitapp {
namespace {

// Second derivative by twice Richardson-extrapolated central differences (error O(h^6)).
template <class F>
double secondDerivative(F f, double t, double h) {
  auto d2 = [&](double hh) { return (f(t + hh) - 2.0 * f(t) + f(t - hh)) / (hh * hh); };
  auto r1 = [&](double hh) { return (4.0 * d2(0.5 * hh) - d2(hh)) / 3.0; };
  return (16.0 * r1(0.5 * h) - r1(h)) / 15.0;
}

EipmStage makeStage(double k) {
  EipmStage s;
  s.x0 = -0.2;
  s.v0 = 1.3;
  s.a0 = -1.1;
  s.k = k;
  return s;
}

TEST(EipmStage, StumpffSeriesMatchesClosedFormsAcrossSwitch) {
  // Closed forms at |z| = 4 +- tiny from the definitions (cosh, sinh / cos, sin).
  for (double z : {-4.0 - 1e-9, 4.0 + 1e-9, -3.999999, 3.999999}) {
    double c[5];
    stumpff(z, c);
    const double r = std::sqrt(std::fabs(z));
    const double c0 = z > 0 ? std::cosh(r) : std::cos(r);
    const double c1 = z > 0 ? std::sinh(r) / r : std::sin(r) / r;
    EXPECT_NEAR(c[0], c0, 1e-13);
    EXPECT_NEAR(c[1], c1, 1e-13);
    EXPECT_NEAR(c[2], (c0 - 1.0) / z, 1e-13);
    EXPECT_NEAR(c[3], (c1 - 1.0) / z, 1e-13);
    EXPECT_NEAR(c[4], ((c0 - 1.0) / z - 0.5) / z, 1e-13);
  }
}

TEST(EipmStage, SatisfiesOdeForEverySignOfK) {
  for (double k : {10.0, 3.2, 1e-13, 0.0, -1e-13, -4.0, -21.0}) {
    const EipmStage s = makeStage(k);
    const double e = s.a0 - k * s.x0;
    auto x = [&](double t) { return evalStage(s, t).x; };
    for (double t : {0.01, 0.1, 0.25, 0.4}) {
      const StageEval ev = evalStage(s, t);
      EXPECT_NEAR(secondDerivative(x, t, 5e-3), k * ev.x + e, 1e-9) << "k=" << k << " t=" << t;
      EXPECT_NEAR(ev.a, k * ev.x + e, 1e-12) << "k=" << k;
    }
  }
}

TEST(EipmStage, IntegralsDifferentiateBack) {
  // X' = x, XX' = X, x' = v by central differences.
  for (double k : {6.0, 0.0, -15.0}) {
    const EipmStage s = makeStage(k);
    const double h = 1e-5;
    for (double t : {0.05, 0.2}) {
      const StageEval lo = evalStage(s, t - h), hi = evalStage(s, t + h), mid = evalStage(s, t);
      EXPECT_NEAR((hi.X - lo.X) / (2 * h), mid.x, 1e-9);
      EXPECT_NEAR((hi.XX - lo.XX) / (2 * h), mid.X, 1e-9);
      EXPECT_NEAR((hi.x - lo.x) / (2 * h), mid.v, 1e-9);
    }
  }
}

TEST(EipmStage, SmoothThroughZeroK) {
  // The representation by start state makes k -> 0 a removable point.
  const StageEval a = evalStage(makeStage(1e-9), 0.3), b = evalStage(makeStage(0.0), 0.3),
                  c = evalStage(makeStage(-1e-9), 0.3);
  EXPECT_NEAR(a.x, b.x, 1e-10);
  EXPECT_NEAR(c.x, b.x, 1e-10);
  EXPECT_NEAR(a.XX, c.XX, 1e-10);
  EXPECT_NEAR(b.x, -0.2 + 1.3 * 0.3 - 0.5 * 1.1 * 0.09, 1e-15);
}

TEST(EipmStage, TimeToReachLandsOnEndPosition) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> kd(-25.0, 12.0), dxd(0.02, 0.4), vd(0.6, 1.8),
      ad(-1.5, 1.5);
  int checked = 0;
  for (int n = 0; n < 200; ++n) {
    const double dx = dxd(rng), v0 = vd(rng), a0 = ad(rng);
    const double k = n % 10 == 0 ? 0.0 : kd(rng);
    const double a1 = a0 + k * dx;
    if (stageMinSquaredVelocity(dx, v0 * v0, a0, a1) <= 0.0) continue;
    const double v1 = std::sqrt(v0 * v0 + dx * (a0 + a1));
    const double T = stageTimeToReach(k, dx, v0, v1);
    ASSERT_GT(T, 0.0);
    EipmStage s = makeStage(k);
    s.v0 = v0;
    s.a0 = a0;
    const StageEval e = evalStage(s, T);
    EXPECT_NEAR(e.x, s.x0 + dx, 1e-12) << "k=" << k;
    EXPECT_NEAR(e.v, v1, 1e-11) << "k=" << k;
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(EipmStage, UnreachableEndIsReported) {
  // Strong deceleration: v^2 goes negative before dx.
  EXPECT_LE(stageMinSquaredVelocity(0.3, 0.5 * 0.5, -2.0, -1.0), 0.0);
  // Hyperbolic dip: a0 < 0 < a1 with v^2 dipping below zero inside, positive at both ends.
  EXPECT_LE(stageMinSquaredVelocity(0.3, 0.2 * 0.2, -3.0, 3.0), 0.0);
  EXPECT_LT(stageTimeToReach(20.0, 0.3, 0.2, 0.2), 0.0);
}

}  // namespace
}  // namespace gaitapp
