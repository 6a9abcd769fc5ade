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
#include "tests/core/plan/plans_eipm.h"

namespace gaitapp {
namespace {

constexpr double kFloor = 0.01;  // the eipm plugin's drop floor

double minMargin(const EipmMargins& m) {
  return std::min({m.hrAfterOto, m.oicAfterHr, m.accelDrop, m.msAfterOic, m.msBeforeTo, m.minSpeedSq});
}

bool plans(const EipmParams& p) { return test::plansEipm(p); }

// Random p in a box around the defaults, wide enough that about half of them fail to plan.
EipmParams randomParams(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  EipmParams p;
  p.xOto = -0.3 + 0.2 * u(rng);
  p.xHr = 0.05 + 0.2 * u(rng);
  p.xOic = 0.2 + 0.3 * u(rng);
  p.vOto = 0.4 + 1.4 * u(rng);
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
    if (!plans(p) || m.accelDrop < kFloor) continue;
    ++planned;
    const EipmPlan plan = planEipm(p);
    const auto& x = plan.xEvents;
    EXPECT_NEAR(m.hrAfterOto, x[1] - x[0], 1e-15);
    EXPECT_NEAR(m.oicAfterHr, x[2] - x[1], 1e-15);
    EXPECT_NEAR(m.accelDrop, (plan.aEvents[2] - plan.aEvents[4]) * (p.height + p.pivotHeight) / p.gravity, 1e-12);
    worstMs.add(m.msAfterOic - (x[3] - x[2]));
    worstMs.add(m.msBeforeTo - (x[4] - x[3]));
    // Smallest v^2 against the plan sampled densely (an upper bound that converges to it).
    double vmin2 = 1e300;
    for (int k = 0; k <= 4000; ++k) {
      const double v = sampleEipm(plan, plan.halfCycle * k / 4000.0).cogVel.x();
      vmin2 = std::min(vmin2, v * v);
    }
    const double stopped = 1e-6 * p.vOto * p.vOto;  // the plan's standstill threshold
    EXPECT_LE(m.minSpeedSq + stopped, vmin2 + 1e-12);
    worstSpeed.add(vmin2 - m.minSpeedSq - stopped);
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
    for (double v : {m.hrAfterOto, m.oicAfterHr, m.accelDrop, m.msAfterOic, m.msBeforeTo, m.minSpeedSq})
      ASSERT_TRUE(std::isfinite(v));
    const bool ok = plans(p);
    EXPECT_EQ(ok, minMargin(m) > 0) << "x_oto " << p.xOto << " x_hr " << p.xHr << " x_oic " << p.xOic << " v_oto "
                                    << p.vOto << " margin " << minMargin(m);
    agree += ok == (minMargin(m) > 0);
    fail += !ok;
  }
  EXPECT_GT(fail, 200);
  EXPECT_LT(fail, 1800);
  std::printf("2000 random p: %d fail to plan, sign of the smallest margin agrees for %d\n", fail, agree);
}

// Rule by rule (the margins are the planner's rules, core/plan/eipm.cpp sagittalRules): on
// random p in a box wide enough that each rule is the first to fail for many of them,
// planEipm plans exactly where every margin is > 0, and otherwise refuses p with the message
// of the first rule, in its order, whose margin is not > 0.
TEST(EipmMargins, EachRulesSignIsThePlannersAcceptOrRefuse) {
  struct Rule {
    const char* name;
    double EipmMargins::*margin;
    const char* words;  // in planEipm's message when this rule refuses p
  };
  const Rule rules[] = {
      {"hr_after_oto", &EipmMargins::hrAfterOto, "must lie ahead of the COG at OTO"},
      {"oic_after_hr", &EipmMargins::oicAfterHr, "must lie ahead of the COG at HR"},
      {"accel_drop", &EipmMargins::accelDrop, "must exceed the one at TO"},
      {"ms_after_oic", &EipmMargins::msAfterOic, "no periodic solution"},
      {"ms_before_to", &EipmMargins::msBeforeTo, "no periodic solution"},
      {"min_speed_sq", &EipmMargins::minSpeedSq, "stops before reaching"},
  };
  constexpr int kRules = 6;
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int firstFails[kRules] = {}, planned = 0, behindTo = 0;
  for (int n = 0; n < 4000; ++n) {
    EipmParams p;
    p.xOto = -0.3 + 0.2 * u(rng);
    p.xHr = -0.25 + 0.5 * u(rng);
    p.xOic = 0.05 + 0.45 * u(rng);
    p.vOto = 0.05 + 1.75 * u(rng);
    const EipmMargins m = eipmMargins(p, kFloor);
    int first = 0;
    while (first < kRules && m.*rules[first].margin > 0) ++first;
    std::string error;
    try {
      planEipm(p);
    } catch (const InputError& e) {
      error = e.what();
    }
    const std::string where = "x_oto " + std::to_string(p.xOto) + " x_hr " + std::to_string(p.xHr) + " x_oic " +
                              std::to_string(p.xOic) + " v_oto " + std::to_string(p.vOto) + ": " + error;
    if (first == kRules) {
      EXPECT_EQ(error, "") << where;
      ++planned;
      continue;
    }
    ++firstFails[first];
    ASSERT_NE(error, "") << rules[first].name << " " << m.*rules[first].margin << " but it plans: " << where;
    // x_oic >= x_oto + L: refused before the acceleration rule; then the acceleration or an MS
    // margin is the first that fails (the two MS margins sum to (x_TO - x_OIC) k_v accel_drop / D).
    if (error.find("must lie behind the COG at TO") != std::string::npos) {
      EXPECT_TRUE(first >= 2 && first <= 4) << rules[first].name << ": " << where;
      ++behindTo;
      continue;
    }
    EXPECT_NE(error.find(rules[first].words), std::string::npos) << rules[first].name << ": " << where;
  }
  for (int r = 0; r < kRules; ++r) {
    std::printf("%-13s first to fail for %4d of 4000 p\n", rules[r].name, firstFails[r]);
    EXPECT_GE(firstFails[r], 20) << rules[r].name;
  }
  std::printf("%d plan, %d refused as x_oic behind the COG at TO\n", planned, behindTo);
  EXPECT_GE(planned, 100);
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
  p.stepLength = 0.55;
  p.xOto = -0.15;
  p.xHr = 0.12;
  p.vOto = 1.2;
  expectSameBoundary(p, &EipmParams::xOic, 0.30, 0.16, &EipmMargins::msBeforeTo);
}

TEST(EipmMargins, MsAfterOicVanishesWherePlanEipmStartsToThrow) {
  EipmParams p;
  expectSameBoundary(p, &EipmParams::xOic, 0.34, 0.47, &EipmMargins::msAfterOic);
}

TEST(EipmMargins, MinSpeedVanishesWherePlanEipmStartsToThrow) {
  EipmParams p;
  expectSameBoundary(p, &EipmParams::vOto, 1.38, 0.05, &EipmMargins::minSpeedSq);
}

TEST(EipmMargins, AreContinuousAcrossTheAccelerationDrop) {
  // x_oic through toe + x_oto - heel, where a_OIC = a_TO: the floored margins stay finite and
  // are continuous there: the largest change between neighbouring samples shrinks with the
  // step like the step itself (a jump would keep it), and stays below a Lipschitz bound.
  EipmParams p;
  p.xOto = 0.0;
  p.xHr = 0.02;
  p.stepLength = 0.6;
  const double wall = p.toe + p.xOto - p.heel;
  // Largest |change| of each margin between neighbouring x_oic, n steps over +-2 cm.
  auto largestSteps = [&](int n) {
    Eigen::Vector3d worst = Eigen::Vector3d::Zero();
    p.xOic = wall - 0.02;
    EipmMargins prev = eipmMargins(p, kFloor);
    for (int k = 1; k <= n; ++k) {
      p.xOic = wall - 0.02 + 0.04 * k / n;
      const EipmMargins m = eipmMargins(p, kFloor);
      const Eigen::Vector3d d(m.msAfterOic - prev.msAfterOic, m.msBeforeTo - prev.msBeforeTo,
                              m.minSpeedSq - prev.minSpeedSq);
      EXPECT_TRUE(d.allFinite()) << p.xOic;
      worst = worst.cwiseMax(d.cwiseAbs());
      if (m.accelDrop <= 0) {
        EXPECT_FALSE(plans(p)) << p.xOic;
      }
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
