// Foot trajectories: continuity at the keyframes, derivatives equal finite differences, the
// pivot (heel, then the flat toes, then the toe tip) does not slip during stance, the calcn,
// toes and mtp targets agree with the model's mtp joint, bad keyframes are rejected.
#include "core/kinematics/foot_trajectory.h"

#include <Eigen/Geometry>

#include "core/common/error.h"
#include "core/common/registry.h"
#include "core/model/model_data.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct FootTrajectoryTest : ::testing::Test {
  static void SetUpTestSuite() {
    model = loadModel(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::builtinRegistry())
                .release();
  }
  static Model* model;
  // Two stance phases of the right foot with a swing between them.
  static std::vector<StancePhase> phases() {
    return {{0.0, 0.08, 0.35, 0.66, 0.2, 0.08}, {1.1, 1.18, 1.45, 1.76, 1.2, 0.08}};
  }
  // Push-off with a visible mtp part and toe-tip roll.
  static FootMotionParams params(double blend = 0) {
    FootMotionParams p;
    p.accelerationBlend = blend;
    p.pitchTo = -0.7;
    p.mtpTo = 0.4;
    p.tipRoll = 0.4;
    return p;
  }
  FootTrajectory make(const std::string& side = "r", double blend = 0) const {
    return FootTrajectory(footGeometryFromModel(*model, side), params(blend), phases());
  }
  // The cubic pieces (C1, the default) and the continuous-acceleration trajectory.
  static constexpr double kBlends[2] = {0.0, 0.03};
};
Model* FootTrajectoryTest::model = nullptr;

Eigen::Vector3d rotVec(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TEST_F(FootTrajectoryTest, GeometryPointsLieOnTheGroundAtTheDefaultPose) {
  const FootGeometry g = footGeometryFromModel(*model, "r");
  const Eigen::Vector3d d = g.R_flat * (g.ball - g.heel), dt = g.R_flat * (g.tipInCalcn - g.heel);
  EXPECT_NEAR(d.y(), 0, 1e-12);       // both on y = 0
  EXPECT_NEAR(dt.y(), 0, 1e-12);
  EXPECT_GT(d.x(), 0.12);             // the ball is well in front of the heel
  EXPECT_LT(d.x(), 0.25);
  EXPECT_NEAR(dt.x() - d.x(), 0.06, 1e-12);  // the tip 6 cm ahead of the ball
  // The same tip point seen from the toes frame.
  EXPECT_LT((g.R_toes_flat * (g.tip - g.ballInToes) - g.R_flat * (g.tipInCalcn - g.ball)).norm(), 1e-12);
}

// The mtp axis measured by finite rotation equals the one in the .osim file (toes frame
// (-0.5809544, 0, 0.81393611) on the right, (0.5809544, 0, 0.81393611) on the left), signed
// so that a positive rotation raises the heel, with a positive mtp angle being dorsiflexion.
TEST_F(FootTrajectoryTest, MtpAxisMatchesTheModelFile) {
  for (const char* side : {"r", "l"}) {
    const FootGeometry g = footGeometryFromModel(*model, side);
    const double sx = side[0] == 'r' ? -1 : 1;
    const Eigen::Vector3d file = g.R_toes_flat * Eigen::Vector3d(sx * 0.5809544, 0, 0.81393611);
    EXPECT_LT((g.axis + file).norm(), 1e-6) << side;  // n = -file axis (n.z < 0)
    EXPECT_NEAR(g.mtpSign, 1.0, 1e-9) << side;
    EXPECT_NEAR(g.mtpMax, 1.57079633, 1e-8);
  }
}

TEST_F(FootTrajectoryTest, DerivativesEqualFiniteDifferences) {
 for (double blend : kBlends) {
  SCOPED_TRACE(blend);
  const FootTrajectory ft = make("r", blend);
  const double h = 1e-6;
  test::MaxError worstAl;
  test::MaxError worstV;
  test::MaxError worstW;
  test::MaxError worstA;
  for (double t = 0.003; t < 1.76; t += 0.0137) {
    FootState s, sp, sm;
    ft.eval(t, s);
    ft.eval(t + h, sp);
    ft.eval(t - h, sm);
    worstV.add(((sp.p - sm.p) / (2 * h) - s.v).norm());
    worstA.add(((sp.v - sm.v) / (2 * h) - s.a).norm());
    worstW.add((rotVec(sp.R * sm.R.transpose()) / (2 * h) - s.w).norm());
    worstAl.add(((sp.w - sm.w) / (2 * h) - s.alpha).norm());
    worstV.add(std::abs((sp.mtp - sm.mtp) / (2 * h) - s.mtpV));
    worstA.add(std::abs((sp.mtpV - sm.mtpV) / (2 * h) - s.mtpA));
    if (s.toes && sp.toes && sm.toes) {
      worstW.add((rotVec(sp.tR * sm.tR.transpose()) / (2 * h) - s.tw).norm());
      worstAl.add(((sp.tw - sm.tw) / (2 * h) - s.talpha).norm());
    }
  }
  EXPECT_TRUE(worstV.within(1e-6));
  EXPECT_TRUE(worstA.within(1e-4));
  EXPECT_TRUE(worstW.within(1e-6));
  EXPECT_TRUE(worstAl.within(1e-4));
 }
}

TEST_F(FootTrajectoryTest, PoseAndVelocityAreContinuousAtKeyframes) {
 for (double blend : kBlends) {
  SCOPED_TRACE(blend);
  const FootTrajectory ft = make("r", blend);
  const double e = 1e-9;
  int n = 0;
  for (const StancePhase& p : phases())
    for (double tk : {p.tIc, p.tFf, p.tHr, ft.tipRollStart(p), p.tTo, p.tTo + 0.5 * (1.1 - 0.66)}) {
      if (tk > 1.76) continue;
      FootState a, b;
      ft.eval(std::max(tk - e, 0.0), a);
      ft.eval(std::min(tk + e, 1.76), b);
      EXPECT_LT((a.p - b.p).norm(), 1e-7) << "t = " << tk;
      EXPECT_LT((a.v - b.v).norm(), 1e-6) << "t = " << tk;
      EXPECT_LT((a.R - b.R).norm(), 1e-7) << "t = " << tk;
      EXPECT_LT((a.w - b.w).norm(), 1e-6) << "t = " << tk;
      EXPECT_LT(std::abs(a.mtp - b.mtp), 1e-7) << "t = " << tk;
      EXPECT_LT(std::abs(a.mtpV - b.mtpV), 1e-6) << "t = " << tk;
      ++n;
    }
  EXPECT_EQ(n, 11);
 }
}

// Continuous accelerations (issue 17 criterion 4): with the blend, the heel's linear and the
// calcn's angular acceleration, the mtp acceleration and (inside push-off) the toes' angular
// acceleration agree on both sides of every place where a piece starts or ends -- keyframes,
// the tip-roll start, the apex, the end of the mtp return and the ends of the blend windows --
// while the cubic pieces jump there (this test fails on them).
TEST_F(FootTrajectoryTest, AccelerationsContinuousWithTheBlendAndJumpingWithoutIt) {
  const double e = 1e-8, w = kBlends[1];
  for (double blend : kBlends) {
    SCOPED_TRACE(blend);
    const FootTrajectory ft = make("r", blend);
    const StancePhase p = phases()[0], q = phases()[1];
    const double tm = ft.swingApexTime(0), tr = ft.swingMtpReturnTime(0);
    struct Knot {
      double t;
      bool cubicJumps;  // the cubic pieces' acceleration jumps here
    };
    const std::vector<Knot> knots = {{p.tFf, false},    {p.tHr, true},     {ft.tipRollStart(p), true}, {p.tTo, true},
                                     {p.tTo + w, false}, {tm - w, false},  {tm, true},                 {tm + w, false},
                                     {tr - w, false},    {tr, true},       {q.tIc - w, false},         {q.tIc, true},
                                     {q.tFf, false},     {q.tHr, true},    {ft.tipRollStart(q), true}};
    for (const Knot& k : knots) {
      FootState a, b;
      ft.eval(k.t - e, a);
      ft.eval(k.t + e, b);
      double jump = std::max({(a.a - b.a).norm(), (a.alpha - b.alpha).norm(), std::abs(a.mtpA - b.mtpA)});
      if (a.toes && b.toes) jump = std::max(jump, (a.talpha - b.talpha).norm());
      if (blend > 0) {
        EXPECT_LT(jump, 1e-3) << "t = " << k.t;
      } else if (k.cubicJumps) {
        EXPECT_GT(jump, 0.5) << "t = " << k.t;  // m/s^2 or rad/s^2
      }
    }
  }
}

// The C2 push-off starts from rest (zero rate and acceleration at HR and at t_sw), keeps the
// toe-off state's angles and rates, and rises monotonically; its lift-off bound is
// rate span <= 45/13 angle against the cubic's 3 angle.
TEST_F(FootTrajectoryTest, ContinuousPushOffStartsFromRestAndIsMonotone) {
  const FootTrajectory c2 = make("r", 0.03), c1 = make("r", 0);
  const StancePhase p = phases()[0];
  const double tsw = c2.tipRollStart(p);
  FootState s, o;
  c2.eval(p.tHr + 1e-9, s);
  EXPECT_LT(s.alpha.norm() + std::abs(s.mtpA), 1e-4);  // jerk x 1e-9 s
  c2.eval(tsw + 1e-9, s);
  EXPECT_LT(s.talpha.norm(), 1e-4);
  c1.eval(tsw + 1e-9, o);
  EXPECT_GT(o.talpha.norm(), 1.0);  // the cubic starts the roll with a step in acceleration
  c2.eval(p.tTo, s);
  c1.eval(p.tTo, o);
  EXPECT_LT((s.p - o.p).norm() + (s.v - o.v).norm() + (s.R - o.R).norm() + (s.w - o.w).norm(), 1e-12);
  double last = -1, lastMtp = -1;
  for (double t = p.tHr; t <= p.tTo; t += 0.002) {
    c2.eval(t, s);
    const double roll = -rotVec(s.tR * c2.geometry().R_toes_flat.transpose()).z();
    EXPECT_GE(roll, last - 1e-12) << t;
    EXPECT_GE(s.mtp, lastMtp - 1e-12) << t;
    last = roll;
    lastMtp = s.mtp;
  }
  // A lift-off speed between the two bounds: refused by the cubic, accepted by the C2 push-off.
  FootMotionParams par = params(0.03);
  const FootTrajectory probe(footGeometryFromModel(*model, "r"), par, phases());
  const double S = par.tipRoll * (p.tTo - p.tHr), Psi = -par.pitchTo - par.mtpTo;
  const double ratio = probe.pitchRateAtToeOff(0) * S / Psi;  // rate span / angle at l_s = 0.2
  // rate span = 3.1 angle (3.41 in the last phase, whose swing counts as 0.4 s instead of 0.44).
  par.lS *= 3.1 / ratio;
  EXPECT_NO_THROW(FootTrajectory(footGeometryFromModel(*model, "r"), par, phases()));
  par.accelerationBlend = 0;
  EXPECT_THROW(FootTrajectory(footGeometryFromModel(*model, "r"), par, phases()), InputError);
  par.accelerationBlend = 0.03;
  par.lS *= 3.6 / 3.1;
  EXPECT_THROW(FootTrajectory(footGeometryFromModel(*model, "r"), par, phases()), InputError);
}

// Velocities by finite differences over a wide step across each switch (heel rise, start of
// the toe-tip roll, toe off): the one-sided differences on both sides agree to O(h).
TEST_F(FootTrajectoryTest, FiniteDifferenceVelocitiesContinuousAcrossPushOffSwitches) {
  const FootTrajectory ft = make();
  const double h = 1e-4;
  for (const StancePhase& p : phases())
    for (double tk : {p.tHr, ft.tipRollStart(p), p.tTo}) {
      if (tk + 2 * h > 1.76) continue;
      FootState m2, m1, c, p1, p2;
      ft.eval(tk - 2 * h, m2);
      ft.eval(tk - h, m1);
      ft.eval(tk, c);
      ft.eval(tk + h, p1);
      ft.eval(tk + 2 * h, p2);
      // Second-order one-sided differences at tk from the left and from the right.
      const Eigen::Vector3d vl = (3 * c.p - 4 * m1.p + m2.p) / (2 * h), vr = (-3 * c.p + 4 * p1.p - p2.p) / (2 * h);
      const Eigen::Vector3d wl = (4 * rotVec(c.R * m1.R.transpose()) - rotVec(c.R * m2.R.transpose())) / (2 * h);
      const Eigen::Vector3d wr = (4 * rotVec(p1.R * c.R.transpose()) - rotVec(p2.R * c.R.transpose())) / (2 * h);
      EXPECT_LT((vl - vr).norm(), 2e-3) << "t = " << tk;
      EXPECT_LT((wl - wr).norm(), 2e-2) << "t = " << tk;
      EXPECT_LT((vl - c.v).norm(), 2e-3) << "t = " << tk;
      EXPECT_LT(std::abs((3 * c.mtp - 4 * m1.mtp + m2.mtp) - (-3 * c.mtp + 4 * p1.mtp - p2.mtp)) / (2 * h), 2e-2);
    }
}

TEST_F(FootTrajectoryTest, StanceRotatesAboutHeelThenToesThenTipAndSwingArrivesAtRest) {
 for (double blend : kBlends) {
  SCOPED_TRACE(blend);
  const FootTrajectory ft = make("r", blend);
  const FootGeometry& g = ft.geometry();
  const StancePhase p = phases()[0];
  const double tsw = ft.tipRollStart(p);
  const Eigen::Vector3d heel(p.x, 0, p.z), tip = heel + g.R_flat * (g.tipInCalcn - g.heel);
  const Eigen::Vector3d ball = heel + g.R_flat * (g.ball - g.heel);
  FootState s;
  test::MaxError toesTurn;
  test::MaxError ballLift;
  test::MaxError slip;
  for (double t = p.tIc; t <= p.tTo; t += 0.005) {
    ft.eval(t, s);
    EXPECT_TRUE(s.stance);
    EXPECT_EQ(s.toes, t >= p.tHr);
    if (t < p.tHr) {
      slip.add((s.p - heel).norm());
      continue;
    }
    // Push-off: the tip never moves; before the roll the toes are flat and the ball stays down.
    slip.add((s.tp - tip).norm());
    const Eigen::Vector3d ballNow = s.tp + s.tR * (g.ballInToes - g.tip);
    if (t <= tsw) {
      toesTurn.add(rotVec(s.tR * g.R_toes_flat.transpose()).norm());
      ballLift.add((ballNow - ball).norm());
    } else {
      EXPECT_GT(ballNow.y(), 0) << t;  // the toes lift behind the tip
    }
  }
  EXPECT_TRUE(slip.within(1e-12));
  EXPECT_TRUE(toesTurn.within(1e-12));
  EXPECT_TRUE(ballLift.within(1e-12));
  // Pitched up at contact; at toe off the toes pitched by |pitch_to| - mtp_to, the mtp at mtp_to.
  ft.eval(p.tIc, s);
  EXPECT_NEAR(std::atan2(s.R(1, 0), s.R(0, 0)) - std::atan2(g.R_flat(1, 0), g.R_flat(0, 0)), 0.25, 1e-12);
  ft.eval(p.tTo, s);
  EXPECT_NEAR(rotVec(s.tR * g.R_toes_flat.transpose()).z(), -(0.7 - 0.4), 1e-12);
  EXPECT_NEAR(s.mtp, 0.4, 1e-12);
  // Lift-off forward speed l_s / T_swing, contact at rest.
  EXPECT_NEAR(s.v.x(), 0.2 / (1.1 - 0.66), 1e-12);
  ft.eval(0.9, s);
  EXPECT_FALSE(s.stance);
  EXPECT_GT(s.p.y(), 0.05);
  ft.eval(1.1, s);
  EXPECT_LT(s.v.norm() + s.w.norm() + std::abs(s.mtp) + std::abs(s.mtpV), 1e-12);
 }
}

// Minimum foot clearance: at the heel's apex the lowest of heel point, ball and toe tip is at
// least `clearance` above the ground, no point goes below the ground during the swing, and the
// apex is no higher than one of the two needs (the toes turned about the mtp axis by the dorsiflexion: a positive
// calcn rotation about n with the toes still raises the heel, so the toes turn by -phi about n
// relative to calcn).
TEST_F(FootTrajectoryTest, MinimumFootClearanceAtMidSwingAndNothingBelowTheGround) {
 for (double blend : kBlends) {
  SCOPED_TRACE(blend);
  FootMotionParams par = params(blend);
  par.clearance = 0.015;
  const FootTrajectory ft(footGeometryFromModel(*model, "r"), par, phases());
  const FootGeometry& g = ft.geometry();
  const Eigen::Vector3d nc = g.R_flat.transpose() * g.axis;  // mtp axis in the calcn frame
  auto lowest = [&](const FootState& s) {
    const double phi = s.mtp / g.mtpSign;
    const Eigen::Vector3d tip = g.mtpCentre + Eigen::AngleAxisd(-phi, nc) * (g.tipInCalcn - g.mtpCentre);
    return std::min({s.p.y(), (s.p + s.R * (g.ball - g.heel)).y(), (s.p + s.R * (tip - g.heel)).y()});
  };
  FootState s;
  const double tm = ft.swingApexTime(0);
  EXPECT_NEAR(tm, phases()[0].tTo + par.apexTime * (phases()[1].tIc - phases()[0].tTo), 1e-15);
  ft.eval(tm, s);
  EXPECT_NEAR(s.v.y(), 0.0, 1e-12);  // the heel's apex
  const double atMid = lowest(s);
  EXPECT_GE(atMid, 0.015 - 1e-12);
  double worst = 1;
  for (double t = phases()[0].tTo + 0.005; t < phases()[1].tIc; t += 0.005) {
    ft.eval(t, s);
    worst = std::min(worst, lowest(s));
  }
  EXPECT_GT(worst, -1e-3);  // the apex bound is taken at 40 samples of the swing
  EXPECT_LT(std::min(atMid - 0.015, worst), 1e-3);
  // The session-2 rule: the heel `clearance` above the higher end point.
  par.toeClearance = false;
  const FootTrajectory old(footGeometryFromModel(*model, "r"), par, phases());
  FootState to;
  old.eval(phases()[0].tTo, to);
  old.eval(tm, s);
  EXPECT_NEAR(s.p.y(), to.p.y() + 0.015, 1e-12);
 }
}

// The three push-off targets (calcn heel frame, toes tip frame, mtp angle) are one pose of the
// model: with the mtp coordinate at its target, the model's calcn-to-toes transform carries the
// calcn target onto the toes target (Simbody forward kinematics, an independent path).
TEST_F(FootTrajectoryTest, PushOffTargetsAgreeWithTheMtpJoint) {
  for (const char* side : {"r", "l"}) {
    const FootTrajectory ft = make(side);
    const FootGeometry& g = ft.geometry();
    ModelData d(*model);
    Eigen::VectorXd q = model->defaultCoordinates();
    const auto& calcn = model->matter().getMobilizedBody(model->bodies()[g.body].mobod);
    const auto& toes = model->matter().getMobilizedBody(model->bodies()[g.toes].mobod);
    test::MaxError worstP;
    test::MaxError worstR;
    for (double t = 0.35; t <= 0.66; t += 0.01) {
      FootState s;
      ft.eval(t, s);
      q[g.mtp] = s.mtp;
      setCoordinates(*model, d, q);
      // Toes relative to calcn, and the tip in the calcn frame, at this mtp angle.
      const SimTK::Rotation Rct = ~calcn.getBodyRotation(d.state) * toes.getBodyRotation(d.state);
      const SimTK::Vec3 tipG = toes.findStationLocationInGround(d.state, SimTK::Vec3(g.tip.x(), g.tip.y(), g.tip.z()));
      const SimTK::Vec3 tipC = calcn.findStationAtGroundPoint(d.state, tipG);
      Eigen::Matrix3d R;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R(i, j) = Rct[i][j];
      worstR.add(rotVec((s.R * R) * s.tR.transpose()).norm());
      worstP.add((s.p + s.R * (Eigen::Vector3d(tipC[0], tipC[1], tipC[2]) - g.heel) - s.tp).norm());
    }
    EXPECT_TRUE(worstR.within(1e-9)) << side;
    EXPECT_TRUE(worstP.within(1e-9)) << side;
  }
}

TEST_F(FootTrajectoryTest, RejectsBadKeyframesAndTimes) {
  const FootGeometry g = footGeometryFromModel(*model, "r");
  std::vector<StancePhase> bad = phases();
  bad[0].tHr = 0.01;  // heel rise before foot flat
  EXPECT_THROW(FootTrajectory(g, {}, bad), InputError);
  FootMotionParams mtp;
  mtp.mtpTo = 0.7;  // more than |pitch_to|
  EXPECT_THROW(FootTrajectory(g, mtp, phases()), InputError);
  mtp.pitchTo = -2.0;
  mtp.mtpTo = 1.8;  // past the model's mtp range (+-90 deg)
  EXPECT_THROW(FootTrajectory(g, mtp, phases()), InputError);
  mtp = FootMotionParams{};
  mtp.tipRoll = 1.0;
  EXPECT_THROW(FootTrajectory(g, mtp, phases()), InputError);
  FootMotionParams fast;
  fast.lS = 5.0;  // lift-off speed the toe rotation cannot reach
  EXPECT_THROW(FootTrajectory(g, fast, phases()), InputError);
  const FootTrajectory ft = make();
  FootState s;
  EXPECT_THROW(ft.eval(2.0, s), InputError);
}

}  // namespace
}  // namespace gaitapp
