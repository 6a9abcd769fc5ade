// PhaseHeight: the periodic COG height over the half cycle (core/plan/phase_height.h).
#include "core/plan/phase_height.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tests/max_error.h"

namespace gaitapp {
namespace {

// z(s) = 0.95 + 0.02 cos(2 pi s) - 0.005 sin(2 pi s) + 0.003 cos(6 pi s): three harmonics.
double truth(double s) {
  return 0.95 + 0.02 * std::cos(2 * M_PI * s) - 0.005 * std::sin(2 * M_PI * s) + 0.003 * std::cos(6 * M_PI * s);
}

TEST(PhaseHeight, FitRecoversATrigonometricPolynomialExactly) {
  const int n = 64;
  std::vector<double> z(n);
  for (int k = 0; k < n; ++k) z[k] = truth(static_cast<double>(k) / n);
  const PhaseHeight h = PhaseHeight::fit(z, 5);
  ASSERT_EQ(h.cosines.size(), 5u);
  EXPECT_NEAR(h.mean, 0.95, 1e-14);
  EXPECT_NEAR(h.cosines[0], 0.02, 1e-14);
  EXPECT_NEAR(h.sines[0], -0.005, 1e-14);
  EXPECT_NEAR(h.cosines[2], 0.003, 1e-14);
  EXPECT_NEAR(h.cosines[1], 0.0, 1e-14);
  EXPECT_NEAR(h.sines[4], 0.0, 1e-14);
  // Between the samples too, for any half-cycle duration, periodic.
  test::MaxError e;
  for (double tau = -0.3; tau < 1.2; tau += 0.0137) e.add(std::abs(h.at(tau, 0.45).z - truth(tau / 0.45)));
  EXPECT_TRUE(e.within(1e-14));
}

TEST(PhaseHeight, RatesAreTheTimeDerivatives) {
  std::vector<double> z(40);
  for (size_t k = 0; k < z.size(); ++k) z[k] = truth(static_cast<double>(k) / z.size()) + 0.001 * std::sin(0.7 * k);
  const PhaseHeight h = PhaseHeight::fit(z, 8);
  const double T = 0.47, d = 1e-5;
  test::MaxError ev, ea;
  for (double tau = 0; tau < T; tau += 0.011) {
    const HeightSample a = h.at(tau - d, T), b = h.at(tau + d, T), c = h.at(tau, T);
    ev.add(std::abs((b.z - a.z) / (2 * d) - c.zd));
    ea.add(std::abs((b.zd - a.zd) / (2 * d) - c.zdd));
  }
  EXPECT_TRUE(ev.within(1e-7));
  EXPECT_TRUE(ea.within(1e-5));
}

TEST(PhaseHeight, RelaxMovesPartWayHarmonicByHarmonic) {
  PhaseHeight a, b;
  a.mean = 1.0;
  a.cosines = {0.1};
  a.sines = {0.0};
  b.mean = 2.0;
  b.cosines = {0.3, 0.2};
  b.sines = {0.1, -0.2};
  a.relaxTowards(b, 0.25);
  EXPECT_DOUBLE_EQ(a.mean, 1.25);
  ASSERT_EQ(a.cosines.size(), 2u);
  EXPECT_DOUBLE_EQ(a.cosines[0], 0.15);
  EXPECT_DOUBLE_EQ(a.cosines[1], 0.05);
  EXPECT_DOUBLE_EQ(a.sines[1], -0.05);
}

}  // namespace
}  // namespace gaitapp
