// eipmMargins: the closed-form feasibility margins of the EIPM (docs/eipm.md 3.6) equal the
// plan's own numbers where planEipm succeeds and change sign exactly where it starts to throw.
#include "core/plan/eipm.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "tests/max_error.h"

namespace gaitapp {
namespace {

constexpr double kFloor = 0.01;  // the eipm plugin's drop floor

double minMargin(const EipmMargins& m) {
  return std::min({m.hr_after_oto, m.oic_after_hr, m.accel_drop, m.ms_after_oic, m.ms_before_to, m.min_speed_sq});
}

bool plans(const EipmParams& p) {
  try {
    planEipm(p);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// Random p in a box around the defaults, wide enough that about half of them fail to plan.
EipmParams randomParams(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  EipmParams p;
  p.x_oto = -0.3 + 0.2 * u(rng);
  p.x_hr = 0.05 + 0.2 * u(rng);
  p.x_oic = 0.2 + 0.3 * u(rng);
  p.v_oto = 0.4 + 1.4 * u(rng);
  return p;
}

TEST(EipmMargins, EqualThePlansNumbersWhereItSucceeds) {
  std::mt19937 rng(11);
  int planned = 0;
  test::MaxError worstMs;
  test::MaxError worstSpeed;
  for (int n = 0; n < 1500; ++n) {
    const EipmParams p = randomParams(rng);
    const EipmMargins m = eipmMargins(p, kFloor);
    if (!plans(p) || m.accel_drop < kFloor) continue;
    ++planned;
    const EipmPlan plan = planEipm(p);
    const auto& x = plan.x_events;
    EXPECT_NEAR(m.hr_after_oto, x[1] - x[0], 1e-15);
    EXPECT_NEAR(m.oic_after_hr, x[2] - x[1], 1e-15);
    EXPECT_NEAR(m.accel_drop, (plan.a_events[2] - plan.a_events[4]) * (p.height + p.pivot_height) / p.gravity, 1e-12);
    worstMs.add(m.ms_after_oic - (x[3] - x[2]));
    worstMs.add(m.ms_before_to - (x[4] - x[3]));
    // Smallest v^2 against the plan sampled densely (an upper bound that converges to it).
    double vmin2 = 1e300;
    for (int k = 0; k <= 4000; ++k) {
      const double v = sampleEipm(plan, plan.half_cycle * k / 4000.0).cog_vel.x();
      vmin2 = std::min(vmin2, v * v);
    }
    const double stopped = 1e-6 * p.v_oto * p.v_oto;  // the plan's standstill threshold
    EXPECT_LE(m.min_speed_sq + stopped, vmin2 + 1e-12);
    worstSpeed.add(vmin2 - m.min_speed_sq - stopped);
  }
  EXPECT_GT(planned, 100);
  EXPECT_TRUE(worstMs.within(1e-12));
  EXPECT_TRUE(worstSpeed.within(1e-4));
  std::printf("%d planned p: |MS margins - plan| <= %.1e m, sampled min v^2 - margin <= %.1e m^2/s^2\n", planned,
              worstMs.value(), worstSpeed.value());
}

TEST(EipmMargins, AreFiniteAndPositiveExactlyWherePlanEipmSucceeds) {
  std::mt19937 rng(5);
  int agree = 0, fail = 0;
  for (int n = 0; n < 2000; ++n) {
    const EipmParams p = randomParams(rng);
    const EipmMargins m = eipmMargins(p, kFloor);
    for (double v : {m.hr_after_oto, m.oic_after_hr, m.accel_drop, m.ms_after_oic, m.ms_before_to, m.min_speed_sq})
      ASSERT_TRUE(std::isfinite(v));
    const bool ok = plans(p);
    EXPECT_EQ(ok, minMargin(m) > 0) << "x_oto " << p.x_oto << " x_hr " << p.x_hr << " x_oic " << p.x_oic << " v_oto "
                                    << p.v_oto << " margin " << minMargin(m);
    agree += ok == (minMargin(m) > 0);
    fail += !ok;
  }
  EXPECT_GT(fail, 200);
  EXPECT_LT(fail, 1800);
  std::printf("2000 random p: %d fail to plan, sign of the smallest margin agrees for %d\n", fail, agree);
}

// Along a line in p, the first p where planEipm throws (bisection) is where the margin that
// names it crosses zero (bisection on the margin), to 1e-12 of the line.
void expectSameBoundary(EipmParams p0, double EipmParams::*field, double from, double to,
                        double EipmMargins::*margin) {
  auto at = [&](double s) {
    EipmParams p = p0;
    p.*field = from + s * (to - from);
    return p;
  };
  ASSERT_TRUE(plans(at(0)));
  ASSERT_FALSE(plans(at(1)));
  double lo = 0, hi = 1, mlo = 0, mhi = 1;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (plans(at(mid)) ? lo : hi) = mid;
    const double mm = 0.5 * (mlo + mhi);
    (eipmMargins(at(mm), kFloor).*margin > 0 ? mlo : mhi) = mm;
  }
  EXPECT_NEAR(lo, mlo, 1e-12);
  EXPECT_GT(eipmMargins(at(0), kFloor).*margin, 0.0);
  EXPECT_LT(eipmMargins(at(1), kFloor).*margin, 0.0);
  std::printf("boundary at %.9f of the line (plan), %.9f (margin)\n", from + lo * (to - from), from + mlo * (to - from));
}

// The GMED study's failure: x_oic lowered until x_MS passes the COG at TO.
TEST(EipmMargins, MsBeforeToVanishesWherePlanEipmStartsToThrow) {
  EipmParams p;
  p.step_length = 0.55;
  p.x_oto = -0.15;
  p.x_hr = 0.12;
  p.v_oto = 1.2;
  expectSameBoundary(p, &EipmParams::x_oic, 0.30, 0.16, &EipmMargins::ms_before_to);
}

TEST(EipmMargins, MsAfterOicVanishesWherePlanEipmStartsToThrow) {
  EipmParams p;
  expectSameBoundary(p, &EipmParams::x_oic, 0.34, 0.47, &EipmMargins::ms_after_oic);
}

TEST(EipmMargins, MinSpeedVanishesWherePlanEipmStartsToThrow) {
  EipmParams p;
  expectSameBoundary(p, &EipmParams::v_oto, 1.38, 0.05, &EipmMargins::min_speed_sq);
}

TEST(EipmMargins, AreContinuousAcrossTheAccelerationDrop) {
  // x_oic through toe + x_oto - heel, where a_OIC = a_TO: the floored margins stay finite and
  // are continuous there: the largest change between neighbouring samples shrinks with the
  // step like the step itself (a jump would keep it), and stays below a Lipschitz bound.
  EipmParams p;
  p.x_oto = 0.0;
  p.x_hr = 0.02;
  p.step_length = 0.6;
  const double wall = p.toe + p.x_oto - p.heel;
  // Largest |change| of each margin between neighbouring x_oic, n steps over +-2 cm.
  auto largestSteps = [&](int n) {
    Eigen::Vector3d worst = Eigen::Vector3d::Zero();
    p.x_oic = wall - 0.02;
    EipmMargins prev = eipmMargins(p, kFloor);
    for (int k = 1; k <= n; ++k) {
      p.x_oic = wall - 0.02 + 0.04 * k / n;
      const EipmMargins m = eipmMargins(p, kFloor);
      const Eigen::Vector3d d(m.ms_after_oic - prev.ms_after_oic, m.ms_before_to - prev.ms_before_to,
                              m.min_speed_sq - prev.min_speed_sq);
      EXPECT_TRUE(d.allFinite()) << p.x_oic;
      worst = worst.cwiseMax(d.cwiseAbs());
      if (m.accel_drop <= 0) EXPECT_FALSE(plans(p)) << p.x_oic;
      prev = m;
    }
    return worst;
  };
  const Eigen::Vector3d coarse = largestSteps(200), fine = largestSteps(800);
  const double h = 0.04 / 200;
  std::printf("largest change per %.0e m step: %.3g %.3g %.3g; per step / 4: %.3g %.3g %.3g\n", h, coarse[0],
              coarse[1], coarse[2], fine[0], fine[1], fine[2]);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(fine[i], 0.35 * coarse[i] + 1e-12) << "margin " << i << ": a jump, not O(step)";
    EXPECT_LE(coarse[i], 200.0 * h) << "margin " << i;  // steep near the wall: measured |dm/dx_oic| <= 131
  }
}

}  // namespace
}  // namespace gaitapp
