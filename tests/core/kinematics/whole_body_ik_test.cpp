// The whole-body IK follows synthetic targets: a COG walking forward at constant speed with a
// lateral sway, small sinusoidal centroidal angular momentum, feet on a stepping pattern.
#include "core/kinematics/whole_body_ik.h"

#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "core/common/error.h"
#include "core/common/registry.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Walking plan: step time Ts, double support Td, step length L, speed L / Ts.
struct SyntheticTargets : WholeBodyTargets {
  double Ts = 0.55, Td = 0.11, L = 0.5, H = 0.89, sway = 0.025, halfWidth = 0.08;
  double hx = 0.1, hz = 0.2;  // angular momentum amplitudes (frontal, sagittal), kg m^2/s
  double rise = 0;            // COG vertical speed (0: constant height), m/s
  std::unique_ptr<FootTrajectory> feet[2];

  SyntheticTargets(const Model& model, double height, const FootMotionParams& fp = {}) : H(height) {
    const double C = 2 * Ts;
    const double x0 = 0.2;  // right heel at the first contact
    std::vector<StancePhase> right, left;
    for (int k = 0; k < 3; ++k) {
      const double ic = k * C - Td;
      right.push_back({ic, ic + 0.08, ic + 0.35, k * C + Ts, x0 + 2 * k * L, halfWidth});
    }
    for (int k = -1; k < 2; ++k) {
      const double ic = k * C + Ts - Td;
      left.push_back({ic, ic + 0.08, ic + 0.35, k * C + C, x0 + (2 * k + 1) * L, -halfWidth});
    }
    feet[0] = std::make_unique<FootTrajectory>(footGeometryFromModel(model, "r"), fp, right);
    feet[1] = std::make_unique<FootTrajectory>(footGeometryFromModel(model, "l"), fp, left);
  }

  void eval(double t, TaskTargets& out) const override {
    const double v = L / Ts, w = 2 * kPi / (2 * Ts), tc = 0.5 * (Ts - Td);
    out.cog = {v * t, H + rise * t, sway * std::cos(w * (t - tc))};
    out.cogVel = {v, rise, -sway * w * std::sin(w * (t - tc))};
    out.cogAcc = {0, 0, -sway * w * w * std::cos(w * (t - tc))};
    out.angMom = {hx * std::sin(w * t), 0, hz * std::sin(2 * w * t)};
    out.angMomRate = {hx * w * std::cos(w * t), 0, 2 * w * hz * std::cos(2 * w * t)};
    feet[0]->eval(t, out.feet[0]);
    feet[1]->eval(t, out.feet[1]);
  }
};

struct WholeBodyIkTest : ::testing::Test {
  static void SetUpTestSuite() {
    model = loadModel(test::sourceDir() + "/models/osim/komura2004_29dof86.osim", test::builtinRegistry())
                .release();
  }
  static Model* model;
};
Model* WholeBodyIkTest::model = nullptr;

TEST_F(WholeBodyIkTest, FollowsSyntheticWalkingTargets) {
  const SyntheticTargets tg(*model, 0.91);
  const double t1 = 1.1;
  const WholeBodyMotion mo = solveWholeBodyMotion(*model, tg, 0.0, t1);
  ASSERT_EQ(mo.q.cols(), model->ncoord());
  ASSERT_EQ(mo.time.size(), 111);
  WholeBodyIkData w(*model, WholeBodyIkSettings{});
  double hPeak = 0;
  test::MaxError stanceErr;
  test::MaxError swingErr;
  test::MaxError rotErr;
  test::MaxError hErr;
  test::MaxError cogErr;
  int nStance = 0, nSwing = 0;
  for (int k = 0; k < mo.time.size(); ++k) {
    const Eigen::VectorXd q = mo.q.row(k).transpose(), u = mo.u.row(k).transpose();
    ASSERT_TRUE(q.allFinite() && u.allFinite() && mo.udot.row(k).allFinite()) << "t = " << mo.time[k];
    for (int i = 0; i < model->ncoord(); ++i) {
      const CoordinateInfo& ci = model->coordinates()[i];
      EXPECT_GE(q[i], ci.rangeMin) << ci.name;
      EXPECT_LE(q[i], ci.rangeMax) << ci.name;
    }
    const TaskErrors e = wholeBodyTaskErrors(*model, w, tg, mo.time[k], q, u);
    cogErr.add(e.cog.norm());
    hErr.add(std::abs(e.angMom.x()));
    hErr.add(std::abs(e.angMom.z()));
    hPeak = std::max({hPeak, std::abs(w.targets.angMom.x()), std::abs(w.targets.angMom.z())});
    for (int s = 0; s < 2; ++s) {
      rotErr.add(e.footRot[s].norm());
      if (w.targets.feet[s].stance) {
        stanceErr.add(e.footPos[s].norm());
        ++nStance;
      } else {
        swingErr.add(e.footPos[s].norm());
        ++nSwing;
      }
    }
  }
  std::printf("whole-body IK, %.2f s: cog %.3g m, h %.3g (peak %.3g), stance foot %.3g m, swing foot %.3g m, "
              "foot rotation %.3g rad; %ld steps, %ld rhs, %.1f ms (%.1f ms per simulated s)\n",
              t1, cogErr.value(), hErr.value(), hPeak, stanceErr.value(), swingErr.value(), rotErr.value(), mo.steps, mo.rhsEvals,
              1e3 * mo.wallSeconds, 1e3 * mo.wallSeconds / t1);
  EXPECT_GT(nStance, 0);
  EXPECT_GT(nSwing, 0);
  EXPECT_TRUE(cogErr.within(1e-3));
  EXPECT_TRUE(hErr.within(0.01 * hPeak));
  EXPECT_TRUE(stanceErr.within(1e-3));
  EXPECT_TRUE(swingErr.within(1e-3));
  EXPECT_TRUE(rotErr.within(1e-3));
}

// Push-off with 0.4 rad of mtp dorsiflexion: from heel rise to the toe-tip roll the toes
// segment of the solved motion (forward kinematics of q, not the task errors) lies flat and
// still on the ground; during the roll its tip stays put; the mtp reaches its toe-off angle.
TEST_F(WholeBodyIkTest, ToesStayFlatAndStillInPushOff) {
  FootMotionParams fp;
  fp.pitchTo = -0.7;
  fp.mtpTo = 0.4;
  fp.tipRoll = 0.35;
  const SyntheticTargets tg(*model, 0.91, fp);
  const WholeBodyMotion mo = solveWholeBodyMotion(*model, tg, 0.0, 0.6);
  const FootTrajectory& ft = *tg.feet[0];
  const FootGeometry& g = ft.geometry();
  const StancePhase& ph = ft.phases()[0];  // right stance: heel rise 0.24 s, toe off 0.55 s
  const double tsw = ft.tipRollStart(ph);
  FootState flat;
  ft.eval(ph.tHr, flat);  // toes pose at heel rise
  ModelData d(*model);
  const auto& toes = model->matter().getMobilizedBody(model->bodies()[g.toes].mobod);
  double mtpAtTo = 0;
  test::MaxError rollPos;
  test::MaxError flatRot;
  test::MaxError flatPos;
  int nFlat = 0, nRoll = 0;
  for (int k = 0; k < mo.time.size(); ++k) {
    const double t = mo.time[k];
    if (t < ph.tHr || t > ph.tTo + 1e-9) continue;
    setCoordinates(*model, d, mo.q.row(k).transpose());
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = toes.getBodyRotation(d.state)[i][j];
    const SimTK::Vec3 tip = toes.findStationLocationInGround(d.state, SimTK::Vec3(g.tip.x(), g.tip.y(), g.tip.z()));
    const double pos = (Eigen::Vector3d(tip[0], tip[1], tip[2]) - flat.tp).norm();
    if (t <= tsw) {
      flatRot.add(Eigen::AngleAxisd(Eigen::Matrix3d(R * g.R_toes_flat.transpose())).angle());
      flatPos.add(pos);
      ++nFlat;
    } else {
      rollPos.add(pos);
      ++nRoll;
    }
    if (std::abs(t - ph.tTo) < 1e-9) mtpAtTo = mo.q(k, g.mtp);
  }
  std::printf("push-off: toes flat phase %d samples, rotation %.3g rad, tip %.3g m; toe-tip roll %d samples, tip %.3g m; "
              "mtp at toe off %.4f rad\n", nFlat, flatRot.value(), flatPos.value(), nRoll, rollPos.value(), mtpAtTo);
  EXPECT_GT(nFlat, 5);
  EXPECT_GT(nRoll, 5);
  EXPECT_TRUE(flatRot.within(1e-3));
  EXPECT_TRUE(flatPos.within(1e-3));
  EXPECT_TRUE(rollPos.within(1e-3));
  EXPECT_NEAR(mtpAtTo, g.mtpSign * fp.mtpTo, 1e-3);
}

TEST_F(WholeBodyIkTest, UnreachableInitialCogIsANamedError) {
  const SyntheticTargets tg(*model, 1.10);  // COG above the leg length
  try {
    solveWholeBodyMotion(*model, tg, 0.0, 0.2);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    std::printf("%s\n", e.what());
    EXPECT_EQ(e.time(), 0.0);
    EXPECT_NE(std::string(e.what()).find("initial posture"), std::string::npos) << e.what();
  }
}

TEST_F(WholeBodyIkTest, CogRisingAboveLegLengthStopsWithTimeAndCause) {
  SyntheticTargets tg(*model, 0.91);
  tg.rise = 0.25;  // m/s: the legs are stretched after a few tenths of a second
  try {
    solveWholeBodyMotion(*model, tg, 0.0, 1.0);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    std::printf("%s\n", e.what());
    EXPECT_GT(e.time(), 0.05);
    EXPECT_LT(e.time(), 1.0);
    EXPECT_EQ(e.stage(), "whole-body IK");
    EXPECT_NE(std::string(e.what()).find("knee_angle"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("leg length"), std::string::npos) << e.what();
  }
}

// At 1 kHz the sampled u and udot are the central differences of the sampled q and u.
TEST_F(WholeBodyIkTest, SampledSpeedsAndAccelerationsAreDerivatives) {
  const SyntheticTargets tg(*model, 0.91);
  WholeBodyIkSettings s;
  s.sampleRate = 1000;
  const WholeBodyMotion mo = solveWholeBodyMotion(*model, tg, 0.0, 0.3, s);
  // Foot keyframes, toe-tip roll starts, swing apexes and mtp returns: target accelerations jump.
  std::vector<double> jumps;
  for (const auto& f : tg.feet) {
    const std::vector<StancePhase>& ph = f->phases();
    for (size_t i = 0; i < ph.size(); ++i) {
      jumps.insert(jumps.end(), {ph[i].tIc, ph[i].tFf, ph[i].tHr, ph[i].tTo, f->tipRollStart(ph[i])});
      if (i + 1 < ph.size()) jumps.insert(jumps.end(), {f->swingApexTime(static_cast<int>(i)), f->swingMtpReturnTime(static_cast<int>(i))});
    }
  }
  auto nearJump = [&](double t) {
    for (double j : jumps)
      if (std::abs(t - j) < 2.5e-3) return true;
    return false;
  };
  // The sampled speeds and accelerations are the derivatives of the sampled q and u.
  test::MaxError dq, du;
  double uMax = 0, aMax = 0;
  const double dt = mo.time[1] - mo.time[0];
  for (int k = 1; k + 1 < mo.time.size(); ++k) {
    if (nearJump(mo.time[k])) continue;
    dq.add(test::maxAbs((mo.q.row(k + 1) - mo.q.row(k - 1)) / (2 * dt) - mo.u.row(k)));
    du.add(test::maxAbs((mo.u.row(k + 1) - mo.u.row(k - 1)) / (2 * dt) - mo.udot.row(k)));
    uMax = std::max(uMax, test::maxAbs(mo.u.row(k)));
    aMax = std::max(aMax, test::maxAbs(mo.udot.row(k)));
  }
  std::printf("q' - u %.3g (|u| <= %.3g), u' - udot %.3g (|udot| <= %.3g)\n", dq.value(), uMax, du.value(), aMax);
  EXPECT_TRUE(dq.within(1e-3 * uMax));
  EXPECT_TRUE(du.within(1e-2 * aMax));
}

// The rank test: with a tolerance no Jacobian can meet, the solve names the time and a task row.
TEST_F(WholeBodyIkTest, RankLossNamesTimeAndTask) {
  const SyntheticTargets tg(*model, 0.91);
  WholeBodyIkData w(*model, WholeBodyIkSettings{});
  Eigen::VectorXd q, u, udot(model->ncoord());
  wholeBodyInitialState(*model, w, tg, 0.0, q, u);
  wholeBodyAcceleration(*model, w, tg, 0.0, q, u, udot);
  EXPECT_GT(w.minPivot, 1e-6);
  w.settings.rankTol = 2.0;  // pivots of the scaled Schur complement are <= 1 < 2
  try {
    wholeBodyAcceleration(*model, w, tg, 0.25, q, u, udot);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.time(), 0.25);
    const std::string what = e.what();
    EXPECT_NE(what.find("rank deficient"), std::string::npos) << what;
    EXPECT_TRUE(what.find("cog.") != std::string::npos || what.find("foot_") != std::string::npos ||
                what.find("angular_momentum") != std::string::npos) << what;
  }
}

// Initial speeds (eq. 22) reproduce the task velocities exactly.
// The unseeded initial state (q, u) at the synthetic targets of COG height H, and its task errors.
TaskErrors initialStateAt(const Model& model, WholeBodyIkData& w, double H, Eigen::VectorXd& q, Eigen::VectorXd& u) {
  const SyntheticTargets tg(model, H);
  wholeBodyInitialState(model, w, tg, 0.0, q, u);
  return wholeBodyTaskErrors(model, w, tg, 0.0, q, u);
}

TEST_F(WholeBodyIkTest, InitialStateMeetsPositionAndVelocityTasks) {
  WholeBodyIkData w(*model, WholeBodyIkSettings{});
  Eigen::VectorXd q, u;
  const TaskErrors e = initialStateAt(*model, w, 0.91, q, u);
  EXPECT_LT(e.cog.norm(), 1e-9);
  EXPECT_LT(e.cogVel.norm(), 1e-9);
  EXPECT_LT(std::abs(e.angMom.x()) + std::abs(e.angMom.z()), 1e-9);
  for (int s = 0; s < 2; ++s) {
    EXPECT_LT(e.footPos[s].norm(), 1e-9);
    EXPECT_LT(e.footRot[s].norm(), 1e-9);
  }
  // The foot twists: J_foot u equals the target twist.
  Eigen::MatrixXd Jf(6, model->ncoord());
  Eigen::Matrix<double, 6, 1> bias;
  for (int s = 0; s < 2; ++s) {
    pointFrameJacobian(*model, w.md, w.cd, w.feet[s].body, w.feet[s].heel, Jf, bias);
    const Eigen::Matrix<double, 6, 1> tw = Jf * u;
    EXPECT_LT((tw.head<3>() - w.targets.feet[s].w).norm(), 1e-9);
    EXPECT_LT((tw.tail<3>() - w.targets.feet[s].v).norm(), 1e-9);
  }
}

// The initial squat flexes the knee in the model's sign (kneeFlexionSign): on Rajagopal2016
// (knee_angle in [0, 2.09]) gait2392's -0.4 rad seed left the range at t = 0. The arms start
// at the resting pose, inside their ranges (Rajagopal's elbow default 0 is its range end).
TEST(WholeBodyIkOtherModels, RajagopalStartsWithItsKneesFlexedAndArmsInRange) {
  GAITAPP_REQUIRE_SHARED(path, "reference/opensim-models/models/Rajagopal2016.osim");
  const auto model = loadModel(path, test::builtinRegistry());
  WholeBodyIkData w(*model, WholeBodyIkSettings{});
  Eigen::VectorXd q, u;
  const TaskErrors e = initialStateAt(*model, w, 0.87, q, u);
  EXPECT_LT(e.cog.norm(), 1e-9);
  for (const char* knee : {"knee_angle_r", "knee_angle_l"}) EXPECT_GT(q[model->coordinateIndex(knee)], 0.05) << knee;
  for (int i = 0; i < model->ncoord(); ++i) {
    const CoordinateInfo& c = model->coordinates()[i];
    EXPECT_TRUE(q[i] > c.rangeMin && q[i] < c.rangeMax) << c.name << " " << q[i];
  }
}

}  // namespace
}  // namespace gaitapp
