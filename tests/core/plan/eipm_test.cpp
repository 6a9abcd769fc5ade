#include "core/plan/eipm.h"

#include <cmath>
#include <functional>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/common/error.h"

namespace gaitapp {
namespace {

// Adaptive Simpson quadrature of f over [a, b] to absolute tolerance tol.
double simpsonStep(const std::function<double(double)>& f, double a, double b, double fa,
                   double fm, double fb, double whole, double tol, int depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::fabs(left + right - whole) <= 15.0 * tol)
    return left + right + (left + right - whole) / 15.0;
  return simpsonStep(f, a, m, fa, flm, fm, left, 0.5 * tol, depth - 1) +
         simpsonStep(f, m, b, fm, frm, fb, right, 0.5 * tol, depth - 1);
}
double simpson(const std::function<double(double)>& f, double a, double b, double tol) {
  const double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
  return simpsonStep(f, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), tol, 40);
}

// Twice Richardson-extrapolated central second difference (error O(h^6)).
double secondDerivative(const std::function<double(double)>& f, double t, double h) {
  auto d2 = [&](double hh) { return (f(t + hh) - 2.0 * f(t) + f(t - hh)) / (hh * hh); };
  auto r1 = [&](double hh) { return (4.0 * d2(0.5 * hh) - d2(hh)) / 3.0; };
  return (16.0 * r1(0.5 * h) - r1(h)) / 15.0;
}

EipmParams asymmetricFrontal() {
  EipmParams p;
  p.cY = 1.3;  // frontal moment present
  return p;
}

TEST(Eipm, EveryStageSatisfiesItsOde) {
  const EipmPlan plan = planEipm(asymmetricFrontal());
  const double gH = plan.params.gravity / plan.params.height;
  auto check = [&](const EipmStage& st) {
    auto x = [&](double t) { return evalStage(st, t).x; };
    for (double f : {0.1, 0.5, 0.9}) {
      const double t = f * st.duration;
      EXPECT_NEAR(secondDerivative(x, t, 5e-3), gH * (st.c * x(t) + st.d), 1e-9) << "t0=" << st.t0;
    }
  };
  for (const auto& st : plan.sagittal) check(st);
  for (const auto& st : plan.frontal) check(st);
  // Both regimes occur: hyperbolic single support, oscillatory double support.
  EXPECT_GT(plan.sagittal[0].c, 0.0);
  EXPECT_LT(plan.sagittal[3].c, 0.0);
  EXPECT_LT(plan.frontal[1].k, 0.0);
}

TEST(Eipm, PositionAndVelocityContinuousAtBoundaries) {
  const EipmPlan plan = planEipm(asymmetricFrontal());
  auto joins = [](const EipmStage& a, const EipmStage& b) {
    const StageEval ea = evalStage(a, a.duration), eb = evalStage(b, 0.0);
    EXPECT_NEAR(a.t0 + a.duration, b.t0, 1e-12);
    EXPECT_NEAR(ea.x, eb.x, 1e-9);
    EXPECT_NEAR(ea.v, eb.v, 1e-9);
    EXPECT_NEAR(ea.a, eb.a, 1e-9);  // the boundary accelerations are shared (C^2)
  };
  for (int i = 0; i < 3; ++i) joins(plan.sagittal[i], plan.sagittal[i + 1]);
  joins(plan.frontal[0], plan.frontal[1]);
  // Through sampling, across every event of both half cycles (and the cycle wrap).
  for (int h = 0; h < 2; ++h)
    for (int ev = 1; ev < 5; ++ev) {
      const double t = eipmEventTime(plan, h, static_cast<EipmEvent>(ev));
      const EipmSample lo = sampleEipm(plan, t - 1e-10), hi = sampleEipm(plan, t + 1e-10);
      EXPECT_LT((lo.cog - hi.cog).norm(), 1e-9) << "h=" << h << " ev=" << ev;
      EXPECT_LT((lo.cogVel - hi.cogVel).norm(), 1e-8);
      EXPECT_LT((lo.zmp - hi.zmp).norm(), 1e-8);
      EXPECT_LT((lo.angMom - hi.angMom).norm(), 1e-8);
      EXPECT_LT((lo.angMomRate - hi.angMomRate).norm(), 1e-6);
    }
}

TEST(Eipm, HalfCycleIsPeriodic) {
  const EipmPlan plan = planEipm(asymmetricFrontal());
  const double L = plan.params.stepLength;
  const EipmSample oto = sampleEipm(plan, 0.0), to = sampleEipm(plan, plan.halfCycle);
  // Sagittal shifted by one step, frontal mirrored about the midline.
  EXPECT_NEAR(to.cog.x(), oto.cog.x() + L, 1e-9);
  EXPECT_NEAR(to.cogVel.x(), oto.cogVel.x(), 1e-9);
  EXPECT_NEAR(to.cogAcc.x(), oto.cogAcc.x(), 1e-9);
  EXPECT_NEAR(to.cog.y(), -oto.cog.y(), 1e-9);
  EXPECT_NEAR(to.cogVel.y(), -oto.cogVel.y(), 1e-9);
  EXPECT_NEAR(to.angMom.y(), oto.angMom.y(), 1e-9);
  EXPECT_NEAR(to.angMom.x(), -oto.angMom.x(), 1e-9);
  // Right-stance end state (stage functions) equals the start shifted by L.
  const EipmStage& last = plan.sagittal[3];
  const StageEval e = evalStage(last, last.duration);
  EXPECT_NEAR(e.x, plan.params.xOto + L, 1e-12);
  EXPECT_NEAR(e.v, plan.params.vOto, 1e-12);
  // The whole cycle repeats one stride ahead.
  const EipmSample next = sampleEipm(plan, plan.cycle + 0.123), first = sampleEipm(plan, 0.123);
  EXPECT_NEAR(next.cog.x(), first.cog.x() + 2 * L, 1e-9);
  EXPECT_NEAR(next.cog.y(), first.cog.y(), 1e-9);
  EXPECT_NEAR(next.angMom.x(), first.angMom.x(), 1e-9);
}

TEST(Eipm, FrontalSingleSupportSymmetricInTime) {
  const EipmPlan plan = planEipm(asymmetricFrontal());
  const double mid = 0.5 * plan.events[2];
  const double zmp = -(plan.params.s + plan.beta);
  for (double u : {0.0, 0.05, 0.1, 0.2, mid}) {
    const EipmSample a = sampleEipm(plan, mid - u), b = sampleEipm(plan, mid + u);
    EXPECT_NEAR(a.cog.y(), b.cog.y(), 1e-12) << u;
    EXPECT_NEAR(a.cogVel.y(), -b.cogVel.y(), 1e-12) << u;
    EXPECT_NEAR(a.zmp.y(), zmp, 1e-15);
  }
  // The COG is s from the stance ZMP at OTO and OIC and moves 2 beta across double support.
  EXPECT_NEAR(sampleEipm(plan, 0.0).cog.y() - zmp, plan.params.s, 1e-12);
  EXPECT_NEAR(sampleEipm(plan, plan.halfCycle).cog.y(), plan.beta, 1e-12);
  EXPECT_NEAR(plan.stepWidth, 2 * (plan.params.s + plan.beta), 1e-15);
  // Double support odd about its middle; its EIPM coefficient equals c_y (docs/eipm.md 4.3).
  const double dmid = 0.5 * (plan.events[2] + plan.halfCycle);
  EXPECT_NEAR(sampleEipm(plan, dmid - 0.02).cog.y(), -sampleEipm(plan, dmid + 0.02).cog.y(), 1e-12);
  EXPECT_NEAR(plan.c3, plan.params.cY, 1e-9);
}

TEST(Eipm, AngularMomentumMatchesNumericalIntegralOfMoment) {
  const EipmPlan plan = planEipm(asymmetricFrontal());
  const EipmParams& p = plan.params;
  auto check = [&](const EipmStage& st) {
    auto moment = [&](double t) { return stageMoment(st, evalStage(st, t), p.mass, p.gravity, p.height); };
    for (double f : {0.3, 1.0}) {
      const double t = f * st.duration;
      const double closed = stageAngularMomentum(st, evalStage(st, t), t, p.mass, p.gravity, p.height) - st.L0;
      const double numeric = simpson(moment, 0.0, t, 1e-14);
      EXPECT_NEAR(closed, numeric, 1e-8 * std::fabs(numeric) + 1e-13) << "t0=" << st.t0 << " f=" << f;
    }
  };
  for (const auto& st : plan.sagittal) check(st);
  for (const auto& st : plan.frontal) check(st);
}

TEST(Eipm, MomentIsGroundForceAtZmpAboutCog) {
  // Independent path: r x F with r = ZMP - COG and F = m (x'', y'', g).
  const EipmPlan plan = planEipm(asymmetricFrontal());
  for (double t : {0.05, 0.3, 0.45, 0.5, 0.7, 0.98}) {
    const EipmSample s = sampleEipm(plan, t);
    const Eigen::Vector3d r(s.zmp.x() - s.cog.x(), s.zmp.y() - s.cog.y(), -s.cog.z());
    const Eigen::Vector3d M = r.cross(s.force);
    EXPECT_NEAR(M.x(), s.angMomRate.x(), 1e-9) << t;
    EXPECT_NEAR(M.y(), s.angMomRate.y(), 1e-9) << t;
    // And the rate is the time derivative of the sampled angular momentum.
    const double h = 1e-6;
    const Eigen::Vector3d dL = (sampleEipm(plan, t + h).angMom - sampleEipm(plan, t - h).angMom) / (2 * h);
    EXPECT_NEAR(dL.x(), s.angMomRate.x(), 1e-5) << t;
    EXPECT_NEAR(dL.y(), s.angMomRate.y(), 1e-5) << t;
  }
}

TEST(Eipm, SagittalAngularMomentumIsPivotTimesMomentumWithZeroMean) {
  // With the force through the virtual pivot, L_y' = m r x'': L_y = m r (v - speed).
  const EipmPlan plan = planEipm(EipmParams{});
  const EipmParams& p = plan.params;
  double mean = 0;
  const int n = 2000;
  for (int j = 0; j < n; ++j) {
    const EipmSample s = sampleEipm(plan, (j + 0.5) * plan.cycle / n);
    EXPECT_NEAR(s.angMom.y(), p.mass * p.pivotHeight * (s.cogVel.x() - plan.speed), 1e-9);
    mean += s.angMom.y() / n;
  }
  EXPECT_NEAR(mean, 0.0, 1e-5);
}

TEST(Eipm, ZmpAndForceAtBoundaryPostures) {
  const EipmPlan plan = planEipm(EipmParams{});
  const EipmParams& p = plan.params;
  auto at = [&](EipmEvent ev) { return sampleEipm(plan, eipmEventTime(plan, 0, ev) + 1e-13); };
  EXPECT_NEAR(at(EipmEvent::kOTO).zmp.x(), p.heel, 1e-9);
  EXPECT_NEAR(at(EipmEvent::kHR).zmp.x(), p.metatarsal, 1e-9);
  EXPECT_NEAR(at(EipmEvent::kOIC).zmp.x(), p.toe, 1e-9);
  EXPECT_NEAR(sampleEipm(plan, plan.halfCycle - 1e-13).zmp.x(), p.stepLength + p.heel, 1e-9);
  // MS: vertical ground force, ZMP under the COG, peak forward speed of the double support.
  const EipmSample ms = at(EipmEvent::kMS);
  EXPECT_NEAR(ms.force.x(), 0.0, 1e-9);
  EXPECT_NEAR(ms.zmp.x(), ms.cog.x(), 1e-9);
  EXPECT_NEAR(ms.force.z(), p.mass * p.gravity, 1e-12);
  EXPECT_GT(ms.cogVel.x(), at(EipmEvent::kOIC).cogVel.x());
  EXPECT_GT(ms.cogVel.x(), sampleEipm(plan, plan.halfCycle).cogVel.x());
  // Supports.
  EXPECT_EQ(sampleEipm(plan, 0.1).support, EipmSupport::kRight);
  EXPECT_EQ(sampleEipm(plan, 0.5 * (plan.events[2] + plan.halfCycle)).support, EipmSupport::kDouble);
  EXPECT_EQ(sampleEipm(plan, plan.halfCycle + 0.1).support, EipmSupport::kLeft);
}

TEST(Eipm, DefaultsGiveNormalAdultGait) {
  const EipmPlan plan = planEipm(EipmParams{});
  EXPECT_GE(plan.speed, 1.1);
  EXPECT_LE(plan.speed, 1.5);
  EXPECT_GE(plan.stanceFraction, 0.58);
  EXPECT_LE(plan.stanceFraction, 0.65);
  EXPECT_GE(plan.cycle, 0.95);
  EXPECT_LE(plan.cycle, 1.15);
  EXPECT_GE(plan.doubleSupportFraction, 0.08);
  EXPECT_LE(plan.doubleSupportFraction, 0.12);
  EXPECT_GT(plan.stepWidth, 0.05);
  EXPECT_LT(plan.stepWidth, 0.25);
  // Mean speed from the sampled trajectory (independent of the bookkeeping).
  const double dx = sampleEipm(plan, plan.cycle).cog.x() - sampleEipm(plan, 0.0).cog.x();
  EXPECT_NEAR(dx / plan.cycle, plan.speed, 1e-9);
}

// Expects InputError naming the parameter.
void expectInputError(const EipmParams& p, const std::string& param) {
  try {
    planEipm(p);
    ADD_FAILURE() << "expected InputError for " << param;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("eipm." + param), std::string::npos) << e.what();
  }
}

TEST(Eipm, BadParametersThrowInputError) {
  EipmParams p;
  p.height = 0.0;
  expectInputError(p, "height");
  p = {};
  p.stepLength = -0.6;
  expectInputError(p, "step_length");
  p = {};
  p.xHr = p.xOto - 0.01;  // COG positions not increasing
  expectInputError(p, "x_hr");
  p = {};
  p.xOic = p.xOto + p.stepLength + 0.01;
  expectInputError(p, "x_oic");
  p = {};
  p.vOto = 0.3;  // the COG stops before HR
  expectInputError(p, "v_oto");
  p = {};
  p.xOic = 0.45;  // too much speed gained in single support: no periodic MS
  expectInputError(p, "x_oic");
  p = {};
  p.cY = 0.0;
  expectInputError(p, "c_y");
  p = {};
  p.s = -0.01;
  expectInputError(p, "s");
  p = {};
  p.toe = p.heel;
  expectInputError(p, "metatarsal");
  p = {};
  p.mass = std::nan("");
  expectInputError(p, "mass");
}

}  // namespace
}  // namespace gaitapp
