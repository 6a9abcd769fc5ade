#include "core/kinematics/whole_body_ik.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/common/error.h"
#include "core/common/smooth_step.h"

namespace gaitapp {

namespace {

const char* const kStage = "whole-body IK";
const char* const kFootName[2] = {"foot_r", "foot_l"};

// Rotation vector e with R_ref = exp(e) R (ground frame).
Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_ref, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(R_ref * R.transpose()));
  return aa.angle() * aa.axis();
}

// Row of the vertical angular momentum (ground y) in the hard task set, or -1.
int verticalRow(const WholeBodyIkData& w) { return w.settings.verticalMomentumHard ? 5 : -1; }
// Rows per foot: 6-D contact-body frame (calcn heel point, or the toe tip in push-off), mtp.
constexpr int kFootRows = 7;
// First row of foot s.
int footRow(const WholeBodyIkData& w, int s) { return (w.settings.verticalMomentumHard ? 6 : 5) + kFootRows * s; }

// Names the task whose rows dominate the near-null direction of the scaled Schur complement.
std::string dominantTask(const WholeBodyIkData& w, const Eigen::MatrixXd& Ss) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Ss);
  Eigen::Index row = 0;
  es.eigenvectors().col(0).cwiseAbs().maxCoeff(&row);
  std::ostringstream os;
  os << "task Jacobian is rank deficient (smallest scaled pivot " << es.eigenvalues()[0]
     << "); the conflicting direction is dominated by " << taskRowName(w, static_cast<int>(row))
     << " (a target the body cannot reach, e.g. a COG above the leg length, or a stretched leg)";
  return os.str();
}

}  // namespace

Eigen::VectorXd restingPose(const Model& model) {
  Eigen::VectorXd q = model.defaultCoordinates();
  for (int i = 0; i < model.ncoord(); ++i) {
    const CoordinateInfo& c = model.coordinates()[i];
    const double width = c.rangeMax - c.rangeMin, margin = std::min(kRestMargin, 0.25 * width);
    if (!(width > 0)) continue;
    if (q[i] < c.rangeMin + 0.01 * width) q[i] = c.rangeMin + margin;
    if (q[i] > c.rangeMax - 0.01 * width) q[i] = c.rangeMax - margin;
  }
  return q;
}

std::string taskRowName(const WholeBodyIkData& w, int row) {
  static const char* const axis[3] = {"x", "y", "z"};
  if (row == 1 && w.targets.knees.blend > 0) return "cog.y and the stance knee";
  if (row < 3) return std::string("cog.") + axis[row];
  if (row == 3) return "angular_momentum.x (frontal)";
  if (row == 4) return "angular_momentum.z (sagittal)";
  if (row == verticalRow(w)) return "angular_momentum.y (vertical)";
  const int s = row >= footRow(w, 1) ? 1 : 0, k = row - footRow(w, s);
  if (k == 6) return std::string(kFootName[s]) + ".mtp";
  return std::string(kFootName[s]) + (k < 3 ? ".angular." : ".linear.") + axis[k % 3];
}

WholeBodyIkData::WholeBodyIkData(const Model& model, const WholeBodyIkSettings& s)
    : settings(s), md(model), cd(model) {
  const int n = model.ncoord();
  feet = {footGeometryFromModel(model, "r"), footGeometryFromModel(model, "l")};
  // Upright posture set (eq. 21) and the regularisation of the others.
  for (const char* name : {"pelvis_tilt", "pelvis_list", "pelvis_rotation", "lumbar_extension", "lumbar_bending",
                           "lumbar_rotation"}) {
    const int i = model.coordinateIndex(name);
    if (i < 0) throw InputError(SourceLoc{"", 0, "whole-body IK"}, std::string("model has no coordinate ") + name);
    posture.push_back(i);
  }
  knee = {model.coordinateIndex("knee_angle_r"), model.coordinateIndex("knee_angle_l")};
  q0 = restingPose(model);
  weight = Eigen::VectorXd::Constant(n, s.regWeight);
  kStiff = Eigen::VectorXd::Constant(n, s.regK);
  dDamp = Eigen::VectorXd::Constant(n, s.regD);
  for (int i : posture) {
    q0[i] = 0;
    weight[i] = 1;
    kStiff[i] = s.postureK;
    dDamp[i] = s.postureD;
  }
  q0[posture[3]] = s.trunkPitch;  // lumbar_extension
  q0[posture[4]] = s.trunkRoll;   // lumbar_bending
  // Pelvis translations are fully set by the tasks: no spring towards the default.
  for (const char* name : {"pelvis_tx", "pelvis_ty", "pelvis_tz"}) {
    const int i = model.coordinateIndex(name);
    if (i >= 0) kStiff[i] = dDamp[i] = 0;
  }
  m = (s.verticalMomentumHard ? 6 : 5) + 2 * kFootRows;
  J.setZero(m, n);
  r.setZero(m);
  Jf.setZero(6, n);
  Hd.setZero(n);
  Ha.setZero(n);
  HdinvA.setZero(n);
  aY.setZero(m);
  f.setZero(n);
  Y.setZero(n, m);
  S.setZero(m, m);
  x0.setZero(n);
  lambda.setZero(m);
  rs.setZero(m);
  // Size the factorization once (compute, not assignment: a copied, never-computed LDLT
  // reads its uninitialized info field, which UBSan reports).
  ldltS.compute(Eigen::MatrixXd::Identity(m, m));
  udot.setZero(n);
  sagC0 = sagC1 = s.sagittalOffset;
  pitchRow.setZero(n);
  for (const char* name : {"pelvis_tilt", "lumbar_extension"}) pitchRow[model.coordinateIndex(name)] = 1;
  rollRow.setZero(n);
  for (const char* name : {"pelvis_list", "lumbar_bending"}) rollRow[model.coordinateIndex(name)] = 1;
}

void sagittalOffset(const WholeBodyIkData& w, double t, double& c, double& cdot) {
  const double tau = w.settings.sagittalBlend, x = (t - w.sagBlendStart) / tau;
  if (!(x > 0) || !(tau > 0)) {
    c = x > 0 ? w.sagC1 : w.sagC0;
    cdot = 0;
  } else if (x >= 1) {
    c = w.sagC1;
    cdot = 0;
  } else {
    const double sm = quinticStep(x), ds = quinticStepRate(x) / tau;
    c = w.sagC0 + (w.sagC1 - w.sagC0) * sm;
    cdot = (w.sagC1 - w.sagC0) * ds;
  }
}

namespace {

enum class Level { kVelocity, kAcceleration };

// The whole-trunk targets' blend from the start: b quintic 0 -> 1 over trunkGroundBlend, and b'.
void trunkBlend(const WholeBodyIkData& w, double t, double& b, double& bd) {
  const double tau = w.settings.trunkGroundBlend, x = tau > 0 ? (t - w.trunkStartTime) / tau : 1.0;
  b = 1;
  bd = 0;
  if (x <= 0) {
    b = 0;
  } else if (x < 1) {
    b = quinticStep(x);
    bd = quinticStepRate(x) / tau;
  }
}

// Whole-trunk posture in ground (settings.trunkGroundTask): the momentum that turns the
// trunk toward its target, added to the angular momentum reference and its rate. The target
// blends from the start angles: theta*(t) = start + (target(t) - start) b(t), b quintic 0 -> 1
// over trunkGroundBlend. Delta h = I (theta_dot* + k (theta* - theta)); its rate
// I (k (theta_dot* - theta_dot)) (the target's second derivative is left out).
void trunkPostureMomentum(const WholeBodyIkData& w, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                          Eigen::Vector3d& hRef, Eigen::Vector3d& hRefRate) {
  const WholeBodyIkSettings& s = w.settings;
  const TrunkTask& tt = w.targets.trunk;
  double b = 0, bd = 0;
  trunkBlend(w, t, b, bd);
  const double k = s.trunkGroundGain;
  auto add = [&](int comp, double inertia, const Eigen::VectorXd& dir, double start, double target, double rate) {
    if (!(inertia > 0)) return;
    const double th = start + (target - start) * b, thd = (target - start) * bd + rate * b;
    const double now = dir.dot(q), nowRate = dir.dot(u);
    hRef[comp] += inertia * (thd + k * (th - now));
    hRefRate[comp] += inertia * k * (thd - nowRate);
  };
  add(0, w.trunkInertiaRoll, w.rollRow, w.trunkStartRoll, tt.roll, tt.rollRate);
  add(2, w.trunkInertiaPitch, w.pitchRow, w.trunkStartPitch, tt.pitch, tt.pitchRate);
}

// Sets the state and fills J, r (hard tasks) and H, f (objective) at the given level.
void assemble(const Model& model, WholeBodyIkData& w, const WholeBodyTargets& targets, double t,
              const Eigen::VectorXd& q, const Eigen::VectorXd& u, Level level) {
  const WholeBodyIkSettings& s = w.settings;
  for (int i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]) || !std::isfinite(u[i]))
      throw NumericalError(kStage, t, model.coordinates()[i].name, "coordinate or speed is not finite");
  setCoordinatesAndSpeeds(model, w.md, q, u);
  computeCentroidal(model, w.md, w.cd);
  targets.eval(t, w.targets);
  const TaskTargets& tg = w.targets;
  const CentroidalData& c = w.cd;
  const bool acc = level == Level::kAcceleration;
  // COG (eq. 17).
  w.J.topRows<3>() = c.Jcog;
  if (acc)
    w.r.head<3>() = tg.cogAcc + s.kd * (tg.cogVel - c.cogVel) + s.kp * (tg.cog - c.cog) - c.cogBias;
  else
    w.r.head<3>() = tg.cogVel;
  if (tg.knees.blend > 0) {
    if (w.knee[0] < 0 || w.knee[1] < 0)
      throw InputError(SourceLoc{model.spec().file, 0, "CoordinateSet"},
                       "the stance-knee task needs the coordinates knee_angle_r and knee_angle_l");
    const KneeHeightTask& kt = tg.knees;
    const double b = kt.blend, l = kKneeLever * b;
    w.J.row(1) *= 1 - b;
    w.r[1] *= 1 - b;
    for (int side = 0; side < 2; ++side) {
      const int i = w.knee[side];
      w.J(1, i) += l * kt.weight[side];
      w.r[1] += l * kt.weight[side] *
                (acc ? kt.acc[side] + s.kd * (kt.rate[side] - u[i]) + s.kp * (kt.angle[side] - q[i]) : kt.rate[side]);
    }
  }
  // Angular momentum about the COG (eq. 18): frontal (x), sagittal (z), vertical (y) if hard.
  double sc = 0, scdot = 0;
  sagittalOffset(w, t, sc, scdot);
  Eigen::Vector3d hRef = tg.angMom + Eigen::Vector3d(0, 0, sc);
  Eigen::Vector3d hRefRate = tg.angMomRate + Eigen::Vector3d(0, 0, scdot);
  if (s.trunkGroundTask) trunkPostureMomentum(w, t, q, u, hRef, hRefRate);
  const Eigen::Vector3d hdot = hRefRate + s.kh * (hRef - c.angMom) - c.angBias;
  const int comp[3] = {0, 2, 1};
  const int nh = s.verticalMomentumHard ? 3 : 2;
  for (int k = 0; k < nh; ++k) {
    w.J.row(3 + k) = c.A.row(comp[k]);
    w.r[3 + k] = acc ? hdot[comp[k]] : hRef[comp[k]];
  }
  // Feet (eq. 19): the 6-D frame of the contact body -- calcn at the heel point, or in
  // push-off the toes at the toe tip (the calcn then follows through the mtp row) -- angular
  // rows then linear rows; then the mtp coordinate on its prescribed trajectory.
  for (int side = 0; side < 2; ++side) {
    const FootGeometry& g = w.feet[side];
    const FootState& ft = tg.feet[side];
    const int body = ft.toes ? g.toes : g.body;
    const Eigen::Vector3d& point = ft.toes ? g.tip : g.heel;
    Eigen::Matrix<double, 6, 1> bias;
    pointFrameJacobian(model, w.md, c, body, point, w.Jf, bias);
    const int r0 = footRow(w, side);
    w.J.middleRows<6>(r0) = w.Jf;
    w.J.row(r0 + 6).setZero();
    w.J(r0 + 6, g.mtp) = 1;
    const Eigen::Vector3d& pRef = ft.toes ? ft.tp : ft.p;
    const Eigen::Vector3d& vRef = ft.toes ? ft.tv : ft.v;
    const Eigen::Vector3d& aRef = ft.toes ? ft.ta : ft.a;
    const Eigen::Matrix3d& RRef = ft.toes ? ft.tR : ft.R;
    const Eigen::Vector3d& wRef = ft.toes ? ft.tw : ft.w;
    const Eigen::Vector3d& alRef = ft.toes ? ft.talpha : ft.alpha;
    if (acc) {
      Eigen::Vector3d p;
      Eigen::Matrix3d R;
      pointFramePose(model, w.md, body, point, p, R);
      Eigen::Matrix<double, 6, 1> twist;
      twist.noalias() = w.Jf * u;
      w.r.segment<3>(r0) = alRef + s.kd * (wRef - twist.head<3>()) + s.kp * rotationError(RRef, R) - bias.head<3>();
      w.r.segment<3>(r0 + 3) = aRef + s.kd * (vRef - twist.tail<3>()) + s.kp * (pRef - p) - bias.tail<3>();
      w.r[r0 + 6] = ft.mtpA + s.kd * (ft.mtpV - u[g.mtp]) + s.kp * (ft.mtp - q[g.mtp]);
    } else {
      w.r.segment<3>(r0) = wRef;
      w.r.segment<3>(r0 + 3) = vRef;
      w.r[r0 + 6] = ft.mtpV;
    }
  }
  // Objective: weighted distance to the posture springs (eq. 21) / minimum norm speeds (eq. 22).
  w.Hd = w.weight;
  w.Hw = 0;
  if (acc)
    w.f = w.weight.cwiseProduct(-w.kStiff.cwiseProduct(q - w.q0) - w.dDamp.cwiseProduct(u));
  else
    w.f.setZero();
  if (!s.verticalMomentumHard) {
    const double wv = s.verticalMomentumWeight;
    const double target = acc ? hdot[1] : hRef[1];
    w.Hw = wv;
    w.Ha = c.A.row(1).transpose();
    w.f.noalias() += (wv * target) * w.Ha;
  }
}

// min 1/2 x'Hx - f'x subject to J x = r, by the Schur complement of the KKT system:
// x = H^-1 (f + J' lambda), (J H^-1 J') lambda = r - J H^-1 f. Throws on rank loss.
void solveKkt(const Model& model, WholeBodyIkData& w, double t, Eigen::VectorXd& x) {
  GAITAPP_DEMAND(w.Hd.minCoeff() > 0, "objective weights must be positive");
  // H^-1 = D^-1 - g D^-1 a a' D^-1, g = Hw / (1 + Hw a' D^-1 a)  (Sherman-Morrison).
  w.Y = w.Hd.cwiseInverse().asDiagonal() * w.J.transpose();
  w.x0 = w.f.cwiseQuotient(w.Hd);
  if (w.Hw > 0) {
    w.HdinvA = w.Ha.cwiseQuotient(w.Hd);
    const double g = w.Hw / (1 + w.Hw * w.Ha.dot(w.HdinvA));
    w.aY.noalias() = w.Ha.transpose() * w.Y;
    w.Y.noalias() -= (g * w.HdinvA) * w.aY;
    w.x0 -= (g * w.Ha.dot(w.x0)) * w.HdinvA;
  }
  w.S.noalias() = w.J * w.Y;
  w.rs = w.r;
  w.rs.noalias() -= w.J * w.x0;
  // Jacobi scaling so that the pivots measure rank independently of the task units.
  for (int i = 0; i < w.m; ++i) {
    const double d = w.S(i, i);
    if (!(d > 0)) throw NumericalError(kStage, t, taskRowName(w, i), "task row has a zero Jacobian");
    w.lambda[i] = 1.0 / std::sqrt(d);
  }
  for (int j = 0; j < w.m; ++j)
    for (int i = 0; i < w.m; ++i) w.S(i, j) *= w.lambda[i] * w.lambda[j];
  w.ldltS.compute(w.S);
  const double minPivot = w.ldltS.vectorD().minCoeff();
  w.minPivot = minPivot;
  if (!(minPivot > w.settings.rankTol)) throw NumericalError(kStage, t, "task Jacobian", dominantTask(w, w.S));
  w.rs = w.rs.cwiseProduct(w.lambda);
  w.ldltS.solveInPlace(w.rs);
  w.rs = w.rs.cwiseProduct(w.lambda);
  x = w.x0;
  x.noalias() += w.Y * w.rs;
  for (int i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) throw NumericalError(kStage, t, model.coordinates()[i].name, "solution is not finite");
}

}  // namespace

void wholeBodyAcceleration(const Model& model, WholeBodyIkData& w, const WholeBodyTargets& targets, double t,
                           const Eigen::VectorXd& q, const Eigen::VectorXd& u, Eigen::VectorXd& udot) {
  assemble(model, w, targets, t, q, u, Level::kAcceleration);
  solveKkt(model, w, t, udot);
  w.udot = udot;
}

double momentumGain(WholeBodyIkData& w, int row, const Eigen::VectorXd& dir) {
  // Sensitivity of the acceleration of dir . q to the rate of a momentum row:
  // d udot = Y D S^-1 D e_row (D the Jacobi scaling), projected on dir.
  w.rs.setZero();
  w.rs[row] = w.lambda[row];
  w.ldltS.solveInPlace(w.rs);
  w.rs = w.rs.cwiseProduct(w.lambda);
  w.x0.noalias() = w.Y * w.rs;
  return dir.dot(w.x0);
}

double trunkPitchGain(WholeBodyIkData& w) { return momentumGain(w, 4, w.pitchRow); }

TaskErrors wholeBodyTaskErrors(const Model& model, WholeBodyIkData& w, const WholeBodyTargets& targets,
                               double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  setCoordinatesAndSpeeds(model, w.md, q, u);
  computeCentroidal(model, w.md, w.cd);
  targets.eval(t, w.targets);
  return wholeBodyTaskErrors(model, w);
}

TaskErrors wholeBodyTaskErrors(const Model& model, WholeBodyIkData& w) {
  TaskErrors e;
  e.cog = w.cd.cog - w.targets.cog;
  e.cogVel = w.cd.cogVel - w.targets.cogVel;
  // Where the stance knee carries the cog.y row, the height is the leg's: only the cog.y part
  // of the row is a task error.
  e.cog.y() *= 1 - w.targets.knees.blend;
  e.cogVel.y() *= 1 - w.targets.knees.blend;
  e.angMom = w.cd.angMom - w.targets.angMom;
  for (int side = 0; side < 2; ++side) {
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
    pointFramePose(model, w.md, w.feet[side].body, w.feet[side].heel, p, R);
    const FootState& ft = w.targets.feet[side];
    e.footPos[side] = p - ft.p;
    e.footRot[side] = -rotationError(ft.R, R);
    e.mtp[side] = w.md.state.getQ()[model.coordinates()[w.feet[side].mtp].qIndex] - ft.mtp;
    e.toesPos[side].setZero();
    e.toesRot[side].setZero();
    if (ft.toes) {
      pointFramePose(model, w.md, w.feet[side].toes, w.feet[side].tip, p, R);
      e.toesPos[side] = p - ft.tp;
      e.toesRot[side] = -rotationError(ft.tR, R);
    }
  }
  return e;
}

void wholeBodyInitialState(const Model& model, WholeBodyIkData& w, const WholeBodyTargets& targets, double t0,
                           Eigen::VectorXd& q, Eigen::VectorXd& u) {
  const int n = model.ncoord();
  TaskTargets tg;
  targets.eval(t0, tg);
  // Start from the seed, or from a slight squat under the COG target (keeps the knees off the
  // straight-leg singularity).
  const bool seeded = w.settings.seedQ.size() == n && w.settings.seedU.size() == n;
  q = seeded ? w.settings.seedQ : restingPose(model);
  u = Eigen::VectorXd::Zero(n);
  auto set = [&](const std::string& name, double v) {
    const int i = model.coordinateIndex(name);
    if (i >= 0) q[i] = v;
  };
  // The knee flexed in the model's sign (its range's long side: gait2392 -1, Rajagopal +1).
  auto flex = [&](const std::string& name, double v) {
    const int i = model.coordinateIndex(name);
    if (i >= 0) q[i] = v * flexionSign(model.coordinates()[i]);
  };
  if (!seeded)
    for (const char* side : {"_r", "_l"}) {
      set(std::string("hip_flexion") + side, 0.2);
      flex(std::string("knee_angle") + side, 0.4);
      set(std::string("ankle_angle") + side, 0.2);
    }
  setCoordinates(model, w.md, q);
  const SimTK::Vec3 c0 = model.matter().calcSystemMassCenterLocationInGround(w.md.state);
  const int itx = model.coordinateIndex("pelvis_tx"), ity = model.coordinateIndex("pelvis_ty"),
            itz = model.coordinateIndex("pelvis_tz");
  q[itx] += tg.cog.x() - c0[0];
  q[ity] += tg.cog.y() - c0[1];
  q[itz] += tg.cog.z() - c0[2];
  // Gauss-Newton with weighted minimum-norm steps on [COG; foot_r; foot_l] poses; only the
  // pelvis and the legs (hip, knee, ankle, subtalar) move.
  const int mp = 17;
  Eigen::MatrixXd Jp(mp, n), Jf(6, n), Y, S;
  Eigen::VectorXd e(mp), W = Eigen::VectorXd::Constant(n, 1e6), dq(n);
  for (const CoordinateInfo& ci : model.coordinates()) {
    const std::string& nm = ci.name;
    if (nm.rfind("pelvis", 0) == 0 || nm.rfind("hip", 0) == 0 || nm.rfind("knee", 0) == 0 ||
        nm.rfind("ankle", 0) == 0 || nm.rfind("subtalar", 0) == 0)
      W[model.coordinateIndex(nm)] = 1;
  }
  for (const FootGeometry& g : w.feet) W[g.mtp] = 1;
  // Keep the upright-posture coordinates near zero unless the legs cannot do it.
  for (int i : w.posture) W[i] = 1e3;
  double worst = 0;
  int worstRow = 0;
  for (int it = 0; it <= w.settings.newtonIterations; ++it) {
    setCoordinatesAndSpeeds(model, w.md, q, u);
    computeCentroidal(model, w.md, w.cd);
    Jp.topRows<3>() = w.cd.Jcog;
    e.head<3>() = tg.cog - w.cd.cog;
    for (int side = 0; side < 2; ++side) {
      Eigen::Matrix<double, 6, 1> bias;
      pointFrameJacobian(model, w.md, w.cd, w.feet[side].body, w.feet[side].heel, Jf, bias);
      Jp.middleRows<6>(3 + 6 * side) = Jf;
      Eigen::Vector3d p;
      Eigen::Matrix3d R;
      pointFramePose(model, w.md, w.feet[side].body, w.feet[side].heel, p, R);
      e.segment<3>(3 + 6 * side) = rotationError(tg.feet[side].R, R);
      e.segment<3>(6 + 6 * side) = tg.feet[side].p - p;
      // The mtp coordinate on its target (the trailing foot may start in push-off).
      const int im = w.feet[side].mtp;
      Jp.row(15 + side).setZero();
      Jp(15 + side, im) = 1;
      e[15 + side] = tg.feet[side].mtp - q[im];
    }
    Eigen::Index row;
    worst = e.cwiseAbs().maxCoeff(&row);
    worstRow = static_cast<int>(row);
    if (worst < w.settings.newtonTol) break;
    // dq = W^-1 J' (J W^-1 J')^-1 e, limited to 0.2 per step.
    Y = W.cwiseInverse().asDiagonal() * Jp.transpose();
    S = Jp * Y;
    Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
    dq = Y * ldlt.solve(e);
    const double big = dq.cwiseAbs().maxCoeff();
    if (!std::isfinite(big)) break;
    if (big > 0.2) dq *= 0.2 / big;
    q += dq;
  }
  if (!(worst < 1e3 * w.settings.newtonTol)) {
    static const char* const names[6] = {"cog",           "foot_r.angular", "foot_r.linear",
                                         "foot_l.angular", "foot_l.linear", "mtp"};
    std::ostringstream os;
    os << "initial posture does not converge: residual " << worst << " in " << names[worstRow / 3]
       << " (is the target reachable? COG above the leg length or feet too far apart)";
    throw NumericalError(kStage, t0, names[worstRow / 3], os.str());
  }
  // Initial speeds (eq. 22): minimum weighted norm u with J_all u = lambda_0; with a seed, the
  // u nearest seedU in that norm (min 1/2 |u - seedU|_W^2 + soft rows: f += W seedU).
  assemble(model, w, targets, t0, q, u, Level::kVelocity);
  if (seeded) w.f += w.Hd.cwiseProduct(w.settings.seedU);
  solveKkt(model, w, t0, u);
}

}  // namespace gaitapp
