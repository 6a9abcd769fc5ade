// The smooth double-support ZMP law (docs/eipm.md 3.8): zero ZMP rate at OIC and TO, the
// VPP dynamics, continuity with the single support, periodicity, timing and the margins.
#include "core/plan/eipm.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <random>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "tests/core/plan/plans_eipm.h"

namespace gaitapp {
namespace {

EipmParams smoothDefaults() {
  EipmParams p;
  p.smoothDoubleSupport = true;
  return p;
}

bool plans(const EipmParams& p) { return test::plansEipm(p); }

TEST(EipmSmoothDs, ZmpLeavesTheToeAndReachesTheHeelWithZeroRate) {
  const EipmPlan plan = planEipm(smoothDefaults());
  const EipmParams& p = plan.params;
  const double tOic = plan.events[2], tTo = plan.events[4], h = 1e-6;
  // ZMP rate by one-sided differences just inside the double support.
  const double rateOut = (sampleEipm(plan, tOic + 2 * h).zmp.x() - sampleEipm(plan, tOic + h).zmp.x()) / h;
  const double rateIn = (sampleEipm(plan, tTo - h).zmp.x() - sampleEipm(plan, tTo - 2 * h).zmp.x()) / h;
  EXPECT_LT(std::abs(rateOut), 1e-3);  // m/s (the middle: ~5 m/s)
  EXPECT_LT(std::abs(rateIn), 1e-3);
  const double mid = (sampleEipm(plan, 0.5 * (tOic + tTo) + h).zmp.x() - sampleEipm(plan, 0.5 * (tOic + tTo)).zmp.x()) / h;
  EXPECT_GT(mid, 1.0);
  // The linear law leaves the toe at its full rate.
  const EipmPlan lin = planEipm(EipmParams{});
  const double linOut = (sampleEipm(lin, lin.events[2] + 2 * h).zmp.x() - sampleEipm(lin, lin.events[2] + h).zmp.x()) / h;
  EXPECT_GT(linOut, 1.0);
  // Ends at the toe and at the next heel, monotone in between.
  EXPECT_NEAR(sampleEipm(plan, tOic + 1e-9).zmp.x(), p.toe, 1e-6);
  EXPECT_NEAR(sampleEipm(plan, tTo - 1e-9).zmp.x(), p.stepLength + p.heel, 1e-6);
  double prev = -1e9;
  for (int k = 0; k <= 200; ++k) {
    const double z = sampleEipm(plan, tOic + (tTo - tOic) * k / 200.0 * (1 - 1e-12)).zmp.x();
    EXPECT_GE(z, prev - 1e-12);
    prev = z;
  }
}

// The quantity the feet's loads follow (the contact split shares the ground force by where the
// ZMP lies between the trailing toe and the leading heel): the part of that transfer done in the
// first and in the last 10 ms frame of the double support. Defaults: linear 8.9 / 11.4 % (the
// normal gait's trailing foot still carried 123 N 4 ms before toe off), smooth 2.0 / 3.4 %.
TEST(EipmSmoothDs, TransfersLittleOfTheLoadInTheFirstAndLastFrame) {
  auto endShares = [](const EipmPlan& plan) {
    const EipmParams& p = plan.params;
    const double D = p.stepLength + p.heel - p.toe, tOic = plan.events[2], tTo = plan.events[4];
    const double first = (sampleEipm(plan, tOic + 0.01).zmp.x() - p.toe) / D;
    const double last = (p.stepLength + p.heel - sampleEipm(plan, tTo - 0.01).zmp.x()) / D;
    return std::make_pair(first, last);
  };
  const auto [linFirst, linLast] = endShares(planEipm(EipmParams{}));
  const auto [smFirst, smLast] = endShares(planEipm(smoothDefaults()));
  std::printf("ZMP transfer in the first / last 10 ms of double support: linear %.3f / %.3f, smooth %.3f / %.3f\n",
              linFirst, linLast, smFirst, smLast);
  EXPECT_GT(std::min(linFirst, linLast), 0.08);
  EXPECT_LT(smFirst, 0.4 * linFirst);
  EXPECT_LT(smLast, 0.4 * linLast);
}

TEST(EipmSmoothDs, FollowsTheVppDynamicsAndItsSamplesAreConsistent) {
  const EipmPlan plan = planEipm(smoothDefaults());
  const EipmParams& p = plan.params;
  const double kv = p.gravity / (p.height + p.pivotHeight);
  const double tOic = plan.events[2], tTo = plan.events[4];
  double worstV = 0, worstA = 0, worstVpp = 0, worstL = 0;
  for (int k = 1; k < 40; ++k) {
    const double t = tOic + (tTo - tOic) * k / 40.0, h = 1e-5;
    const EipmSample s = sampleEipm(plan, t), a = sampleEipm(plan, t - h), b = sampleEipm(plan, t + h);
    worstV = std::max(worstV, std::abs((b.cog.x() - a.cog.x()) / (2 * h) - s.cogVel.x()));
    worstA = std::max(worstA, std::abs((b.cogVel.x() - a.cogVel.x()) / (2 * h) - s.cogAcc.x()));
    worstVpp = std::max(worstVpp, std::abs(s.cogAcc.x() - kv * (s.cog.x() - s.zmp.x())));
    worstL = std::max(worstL, std::abs((b.angMom.y() - a.angMom.y()) / (2 * h) - s.angMomRate.y()));
  }
  EXPECT_LT(worstV, 1e-7);   // m/s: x(t) is the inverse of the tabulated time
  EXPECT_LT(worstA, 1e-6);   // m/s^2
  EXPECT_LT(worstVpp, 1e-12);
  EXPECT_LT(worstL, 1e-5);   // N m: L_y = m r v + c has the moment's rate
}

TEST(EipmSmoothDs, ContinuousAtOicAndToAndPeriodic) {
  const EipmPlan plan = planEipm(smoothDefaults());
  const EipmParams& p = plan.params;
  for (double te : {plan.events[2], plan.halfCycle}) {
    const EipmSample a = sampleEipm(plan, te - 1e-9), b = sampleEipm(plan, te + 1e-9);
    EXPECT_NEAR(a.cog.x(), b.cog.x(), 1e-8);
    EXPECT_NEAR(a.cogVel.x(), b.cogVel.x(), 1e-7);
    EXPECT_NEAR(a.cogAcc.x(), b.cogAcc.x(), 1e-6);
    EXPECT_NEAR(a.zmp.x(), b.zmp.x(), 1e-6);
    EXPECT_NEAR(a.angMom.y(), b.angMom.y(), 1e-6);
  }
  // One half cycle later the state repeats one step ahead.
  const EipmSample s0 = sampleEipm(plan, 0.05), s1 = sampleEipm(plan, 0.05 + plan.halfCycle);
  EXPECT_NEAR(s1.cog.x() - s0.cog.x(), p.stepLength, 1e-9);
  EXPECT_NEAR(s1.cogVel.x(), s0.cogVel.x(), 1e-9);
  EXPECT_NEAR(s1.angMom.y(), s0.angMom.y(), 1e-9);
  EXPECT_NEAR(plan.vEvents[4], plan.vEvents[0], 1e-9);
  // Zero-mean sagittal momentum, L_y = m r (v - speed) as in the linear law (3.3).
  double sum = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const EipmSample s = sampleEipm(plan, (k + 0.5) * plan.halfCycle / n);
    sum += s.angMom.y();
    EXPECT_NEAR(s.angMom.y(), p.mass * p.pivotHeight * (s.cogVel.x() - plan.speed), 2e-3);
  }
  EXPECT_LT(std::abs(sum / n), 1e-3);
  // The time table: the double support's duration against a fine midpoint rule of dx / v.
  double T = 0;
  const SmoothDoubleSupport& ds = plan.smoothDs;
  const int m = 200000;
  for (int k = 0; k < m; ++k) T += ds.dx / m / std::sqrt(ds.speedSq((k + 0.5) / m));
  EXPECT_NEAR(plan.halfCycle - plan.events[2], T, 1e-9);
}

TEST(EipmSmoothDs, MarginsArePositiveExactlyWherePlanEipmSucceeds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int fail = 0, disagree = 0;
  for (int n = 0; n < 2000; ++n) {
    EipmParams p = smoothDefaults();
    p.xOto = -0.3 + 0.2 * u(rng);
    p.xHr = 0.05 + 0.2 * u(rng);
    p.xOic = 0.2 + 0.3 * u(rng);
    p.vOto = 0.4 + 1.4 * u(rng);
    const EipmMargins m = eipmMargins(p, 0.01);
    const double least = std::min({m.hrAfterOto, m.oicAfterHr, m.accelDrop, m.msAfterOic, m.msBeforeTo, m.minSpeedSq});
    for (double v : {m.msAfterOic, m.msBeforeTo, m.minSpeedSq}) ASSERT_TRUE(std::isfinite(v));
    const bool ok = plans(p);
    disagree += ok != (least > 0);
    fail += !ok;
  }
  EXPECT_EQ(disagree, 0);
  EXPECT_GT(fail, 200);
  EXPECT_LT(fail, 1800);
}

TEST(EipmSmoothDs, RefusesABumpThatLeavesTheSupport) {
  // A COG that leaves OIC fast and far ahead needs more deceleration than the ZMP can give
  // between the toe and the next heel: |lambda| > 3 D, named at x_oic.
  EipmParams p = smoothDefaults();
  p.xOic = 0.47;
  const EipmMargins m = eipmMargins(p, 0.01);
  EXPECT_LT(std::min(m.msAfterOic, m.msBeforeTo), 0);
  try {
    planEipm(p);
    FAIL() << "planned";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().element, "eipm.x_oic");
  }
}

}  // namespace
}  // namespace gaitapp
