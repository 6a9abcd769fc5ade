// VerticalMotion: the planned COG height profiles and the angular momentum that keeps the
// ground force at the EIPM's ZMP under a varying height (core/plan/vertical_motion.h).
#include "core/plan/vertical_motion.h"

#include <cmath>
#include <memory>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "tests/max_error.h"

namespace gaitapp {
namespace {

// The default study's walk (examples/normal_gait/study.xml) on the 75 kg model.
EipmParams walk() {
  EipmParams p;
  p.mass = 75.16;
  p.height = 0.93;
  p.stepLength = 0.55;
  p.heel = -0.039;
  p.metatarsal = 0.094;
  p.toe = 0.124;
  p.xOto = -0.12;
  p.xHr = 0.12;
  p.xOic = 0.26;
  p.vOto = 1.2;
  return p;
}

VerticalProfile cosine(double A, double lateral = 0.03) {
  VerticalProfile v;
  v.kind = VerticalProfile::Kind::kCosine;
  v.amplitude = A;
  v.zmpLateralLimit = lateral;
  return v;
}

VerticalProfile arc(double R, double apex, double lateral = 0.03) {
  VerticalProfile v;
  v.kind = VerticalProfile::Kind::kArc;
  v.radius = R;
  v.apex = apex;
  v.zmpLateralLimit = lateral;
  return v;
}

// The cosine of amplitude A as a table (PhaseHeight): cos(w (tau - t0)) = cos(w t0) cos(w tau)
// + sin(w t0) sin(w tau), t0 = t_OIC / 2.
VerticalProfile tableCosine(const EipmPlan& plan, double A, double lateral = 0.03) {
  auto h = std::make_shared<PhaseHeight>();
  const double w = 2 * M_PI / plan.events[4], t0 = 0.5 * plan.events[2];
  h->mean = plan.params.height;
  h->cosines = {A * std::cos(w * t0)};
  h->sines = {A * std::sin(w * t0)};
  VerticalProfile v;
  v.kind = VerticalProfile::Kind::kTable;
  v.table = h;
  v.zmpLateralLimit = lateral;
  return v;
}

// The lateral ZMP (EIPM world) that the frontal rate Mx implies under the planned height.
double frontalZmp(const EipmParams& p, const EipmSample& s, const HeightSample& h, double Mx) {
  return s.cog.y() + (Mx / p.mass - h.z * s.cogAcc.y()) / (p.gravity + h.zdd);
}

// Height at world time t (COG x taken relative to the stance ankle of t's half cycle).
HeightSample heightAt(const EipmPlan& plan, const VerticalMotion& vm, double t) {
  const EipmSample s = sampleEipm(plan, t);
  return vm.height(s.tau, s.cog.x() - s.ankle, s.cogVel.x(), s.cogAcc.x());
}

// A table holding the cosine gives the cosine profile's heights and momentum.
TEST(VerticalMotion, TableHeightReproducesTheCosine) {
  const EipmPlan plan = planEipm(walk());
  const VerticalMotion a(plan, cosine(0.02)), b(plan, tableCosine(plan, 0.02));
  test::MaxError dz, dL;
  for (double t = 0; t < 2 * plan.cycle; t += 0.0071) {
    const HeightSample ha = heightAt(plan, a, t), hb = heightAt(plan, b, t);
    dz.add(std::abs(ha.z - hb.z) + std::abs(ha.zd - hb.zd) + std::abs(ha.zdd - hb.zdd));
    const EipmSample s = sampleEipm(plan, t);
    Eigen::Vector3d La, Lda, Lb, Ldb;
    a.momentum(s.tau, s.half, La, Lda);
    b.momentum(s.tau, s.half, Lb, Ldb);
    dL.add((La - Lb).norm() + (Lda - Ldb).norm());
  }
  EXPECT_TRUE(dz.within(1e-12));
  EXPECT_TRUE(dL.within(1e-9));
}

TEST(VerticalMotion, QuinticJoinMatchesBothEnds) {
  const HeightSample a{0.95, -0.3, 2.0}, b{0.97, 0.15, -1.0};
  const HeightSample s0 = quinticJoin(0.2, a, 0.35, b, 0.2), s1 = quinticJoin(0.2, a, 0.35, b, 0.35);
  EXPECT_NEAR(s0.z, a.z, 1e-14);
  EXPECT_NEAR(s0.zd, a.zd, 1e-12);
  EXPECT_NEAR(s0.zdd, a.zdd, 1e-9);
  EXPECT_NEAR(s1.z, b.z, 1e-14);
  EXPECT_NEAR(s1.zd, b.zd, 1e-12);
  EXPECT_NEAR(s1.zdd, b.zdd, 1e-9);
  // Rates are the derivatives of the values (central differences inside).
  const double t = 0.27, h = 1e-5;
  const HeightSample m = quinticJoin(0.2, a, 0.35, b, t), p = quinticJoin(0.2, a, 0.35, b, t + h),
                     q = quinticJoin(0.2, a, 0.35, b, t - h);
  EXPECT_NEAR(m.zd, (p.z - q.z) / (2 * h), 1e-7);
  EXPECT_NEAR(m.zdd, (p.zd - q.zd) / (2 * h), 1e-5);
}

// With a constant height the table must reproduce the EIPM's closed-form momentum, and the
// closed form already integrates to zero (no double-support correction).
TEST(VerticalMotion, ConstantHeightReproducesTheEipmMomentum) {
  const EipmPlan plan = planEipm(walk());
  const VerticalMotion vm(plan, VerticalProfile{});
  double peak = 0;
  test::MaxError worst;
  for (double t = 0; t < plan.cycle; t += 0.0037) {
    const EipmSample s = sampleEipm(plan, t);
    Eigen::Vector3d L, Ld;
    vm.momentum(s.tau, s.half, L, Ld);
    peak = std::max(peak, s.angMom.norm());
    worst.add((L - s.angMom).norm());
    EXPECT_NEAR(Ld.y(), s.angMomRate.y(), 1e-3) << t;
    EXPECT_NEAR(Ld.x(), s.angMomRate.x(), 1e-3) << t;
  }
  EXPECT_TRUE(worst.within(1e-6 * peak));
  EXPECT_LT(std::abs(vm.sagittalImbalance()), 1e-8);
}

// In single support the momentum rate is exactly the moment of m (x'', y'', g + z'') at the
// planned ZMP about the COG at the planned height (frontal: with a zero lateral limit); the
// momentum is its integral and periodic.
TEST(VerticalMotion, MomentIsGroundForceAtPlannedZmpUnderTheHeight) {
  const EipmPlan walkPlan = planEipm(walk());
  for (const VerticalProfile& prof : {cosine(0.03, 0.0), arc(1.1, 0.03, 0.0), cosine(0.03), arc(1.1, 0.03),
                                      tableCosine(walkPlan, 0.02, 0.0), tableCosine(walkPlan, 0.02)}) {
    const EipmPlan plan = planEipm(walk());
    const VerticalMotion vm(plan, prof);
    const EipmParams& p = plan.params;
    EXPECT_GT(std::abs(vm.sagittalImbalance()), 1e-3);  // a varying height needs the correction
    for (double t = 0.01; t < plan.cycle; t += 0.0113) {
      const EipmSample s = sampleEipm(plan, t);
      if (s.support == EipmSupport::kDouble) continue;
      const HeightSample h = heightAt(plan, vm, t);
      const Eigen::Vector3d cog(s.cog.x(), s.cog.y(), h.z), zmp(s.zmp.x(), s.zmp.y(), 0);
      const Eigen::Vector3d F = p.mass * Eigen::Vector3d(s.cogAcc.x(), s.cogAcc.y(), p.gravity + h.zdd);
      const Eigen::Vector3d M = (zmp - cog).cross(F);
      Eigen::Vector3d L, Ld;
      vm.momentum(s.tau, s.half, L, Ld);
      EXPECT_NEAR(Ld.y(), M.y(), 0.02 + 1e-3 * std::abs(M.y())) << t;
      if (prof.zmpLateralLimit == 0) {
        EXPECT_NEAR(Ld.x(), M.x(), 0.02 + 1e-3 * std::abs(M.x())) << t;
      }
    }
    // L is the integral of its rate (trapezoid over 1 ms), and periodic over the cycle with
    // the frontal component continuous across the mirrored half cycles.
    Eigen::Vector3d L0, Ld0, L1, Ld1;
    double peak = 0;
    test::MaxError maxErr;
    for (double t = 0; t + 1e-3 < 2 * plan.cycle; t += 1e-3) {
      const EipmSample a = sampleEipm(plan, t), b = sampleEipm(plan, t + 1e-3);
      vm.momentum(a.tau, a.half, L0, Ld0);
      vm.momentum(b.tau, b.half, L1, Ld1);
      // The frontal rate jumps at OIC and TO (the ZMP changes its law): the trapezoid rule
      // holds on the steps between them; L itself is continuous everywhere.
      EXPECT_LT((L1 - L0).norm(), 1e-3 * std::max(Ld0.norm(), Ld1.norm()) * 1.05 + 1e-6) << t;
      if (a.stage != b.stage || a.half != b.half) continue;
      maxErr.add((L1 - L0 - 0.5e-3 * (Ld0 + Ld1)).norm());
      peak = std::max(peak, L0.norm());
    }
    EXPECT_TRUE(maxErr.within(1e-3 * peak + 1e-6));  // the clamp puts kinks inside 1 ms steps
    EXPECT_GT(peak, 0.01);
  }
}

// The correction lives in double support only and moves the ZMP the motion needs by less
// than a centimetre there.
TEST(VerticalMotion, PeriodicityCorrectionIsSmallAndInDoubleSupport) {
  const EipmPlan plan = planEipm(walk());
  const VerticalMotion vm(plan, arc(1.1, 0.03));
  const EipmParams& p = plan.params;
  test::MaxError worstShift;
  for (double t = plan.events[2] + 1e-4; t < plan.halfCycle; t += 0.002) {
    const EipmSample s = sampleEipm(plan, t);
    const HeightSample h = heightAt(plan, vm, t);
    Eigen::Vector3d L, Ld;
    vm.momentum(s.tau, s.half, L, Ld);
    // zmp_x the sagittal rate implies: M_y = m [(g + z'')(x - zmp) - z x''].
    const double zmp = s.cog.x() - (Ld.y() / p.mass + h.z * s.cogAcc.x()) / (p.gravity + h.zdd);
    worstShift.add(std::abs(zmp - s.zmp.x()));
  }
  EXPECT_GT(worstShift.value(), 1e-5);
  EXPECT_TRUE(worstShift.within(0.01));
}

// Frontally the EIPM's momentum is kept while the ZMP it implies stays within the lateral
// limit of the stance foot's line, and the ZMP is held at the limit otherwise.
TEST(VerticalMotion, FrontalZmpStaysWithinTheLateralLimit) {
  const EipmPlan plan = planEipm(walk());
  const EipmParams& p = plan.params;
  const VerticalMotion keep(plan, cosine(0.03, HUGE_VAL)), lim(plan, cosine(0.03, 0.03));
  test::MaxError worstFree;
  test::MaxError maxKeepErr;
  test::MaxError worstLim;
  for (double t = 0.005; t < plan.cycle; t += 0.0071) {
    const EipmSample s = sampleEipm(plan, t);
    const HeightSample h = heightAt(plan, keep, t);
    Eigen::Vector3d L, Ld, L2, Ld2;
    keep.momentum(s.tau, s.half, L, Ld);
    lim.momentum(s.tau, s.half, L2, Ld2);
    maxKeepErr.add(std::abs(Ld.x() - s.angMomRate.x()));
    if (s.support == EipmSupport::kDouble) continue;
    worstFree.add(std::abs(frontalZmp(p, s, h, Ld.x()) - s.zmp.y()));
    worstLim.add(std::abs(frontalZmp(p, s, h, Ld2.x()) - s.zmp.y()));
  }
  EXPECT_TRUE(maxKeepErr.within(1e-3));     // unlimited: the EIPM's frontal rate
  EXPECT_GT(worstFree.value(), 0.05);      // which, under the cosine's z'' = -5.5 m/s^2, leaves the foot
  EXPECT_TRUE(worstLim.within(0.03 + 1e-3));  // the limit holds it (Hermite interpolation error < 1 mm)
  EXPECT_GT(worstLim.value(), 0.029);
}

TEST(VerticalMotion, HeightIsContinuousWithItsRates) {
  for (const VerticalProfile& prof : {cosine(0.03), arc(1.1, 0.03), arc(0.9, -0.02)}) {
    const EipmPlan plan = planEipm(walk());
    const VerticalMotion vm(plan, prof);
    // Across OIC, TO (= next OTO) and the cycle boundary: value, rate and acceleration.
    for (double tb : {plan.events[2], plan.halfCycle, plan.halfCycle + plan.events[2], plan.cycle}) {
      const HeightSample a = heightAt(plan, vm, tb - 1e-7), b = heightAt(plan, vm, tb + 1e-7);
      EXPECT_NEAR(a.z, b.z, 1e-7) << tb;
      EXPECT_NEAR(a.zd, b.zd, 1e-5) << tb;
      EXPECT_NEAR(a.zdd, b.zdd, 1e-3) << tb;
    }
    // Rates by central differences at interior points of each phase.
    for (double t : {0.05, 0.21, plan.events[2] + 0.03, plan.halfCycle + 0.1}) {
      const double h = 1e-5;
      const HeightSample m = heightAt(plan, vm, t), p = heightAt(plan, vm, t + h), q = heightAt(plan, vm, t - h);
      EXPECT_NEAR(m.zd, (p.z - q.z) / (2 * h), 1e-6) << t;
      EXPECT_NEAR(m.zdd, (p.zd - q.zd) / (2 * h), 1e-4) << t;
    }
  }
}

TEST(VerticalMotion, ArcTopIsTheHeightOverTheApex) {
  const EipmPlan plan = planEipm(walk());
  const VerticalMotion vm(plan, arc(1.0, 0.05));
  EXPECT_NEAR(vm.height(0.1, 0.05, 1.2, 0.0).z, plan.params.height, 1e-14);
  EXPECT_LT(vm.height(0.1, 0.2, 1.2, 0.0).z, plan.params.height - 0.01);
  EXPECT_LT(vm.height(0.1, 0.05, 1.2, 0.0).zdd, -1.2 * 1.2 / 1.0 + 1e-9);  // -v^2/R at the top
}

TEST(VerticalMotion, ArcShorterThanTheCogTravelIsAnInputError) {
  const EipmPlan plan = planEipm(walk());
  try {
    VerticalMotion vm(plan, arc(0.2, 0.0));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().element, "eipm.vertical_radius");
  }
}

}  // namespace
}  // namespace gaitapp
