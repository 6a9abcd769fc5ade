#include "core/kinematics/foot_trajectory.h"

#include "core/common/simtk_eigen.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/common/error.h"
#include "core/common/smooth_step.h"
#include "core/model/model_data.h"
#include "core/plan/vertical_motion.h"

namespace gaitapp {

namespace {

// Cubic Hermite on [t0, t1] through (p0, v0) and (p1, v1): value, rate, second derivative.
void hermite(double t0, double p0, double v0, double t1, double p1, double v1, double t, double& p,
             double& v, double& a) {
  const double T = t1 - t0, s = (t - t0) / T;
  const double s2 = s * s, s3 = s2 * s;
  p = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * T * v0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * T * v1;
  v = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * T * v0 + (-6 * s2 + 6 * s) * p1 + (3 * s2 - 2 * s) * T * v1) / T;
  a = ((12 * s - 6) * p0 + (6 * s - 4) * T * v0 + (-12 * s + 6) * p1 + (6 * s - 2) * T * v1) / (T * T);
}

// Second derivative at the start and at the end of that cubic Hermite (T = t1 - t0).
double hermiteStartAcc(double T, double p0, double v0, double p1, double v1) {
  return (6 * (p1 - p0) - (4 * v0 + 2 * v1) * T) / (T * T);
}
double hermiteEndAcc(double T, double p0, double v0, double p1, double v1) {
  return (6 * (p0 - p1) + (2 * v0 + 4 * v1) * T) / (T * T);
}

// Quintic Hermite on [t0, t1] through (p0, v0, a0) and (p1, v1, a1): value, rate, second derivative.
void hermite5(double t0, double p0, double v0, double a0, double t1, double p1, double v1, double a1, double t,
              double& p, double& v, double& a) {
  const HeightSample h = quinticJoin(t0, HeightSample{p0, v0, a0}, t1, HeightSample{p1, v1, a1}, t);
  p = h.z;
  v = h.zd;
  a = h.zdd;
}

// End acceleration of the rotation from rest (zero rate and acceleration) to (P, R) in the span
// T that minimises the integral of its squared acceleration: the quintic Hermite
// H5(0, 0, 0; P, R, A1) with A1 = (11 R T - 15 P) / (3 T^2) (docs/whole_body_ik.md section 2).
double fromRestEndAcc(double T, double P, double R) { return (11 * R * T - 15 * P) / (3 * T * T); }

// Blend of an acceleration jump (docs/whole_body_ik.md section 2, "Continuous accelerations"):
// adds c(t) = A w^2 e(u / w), u = side (t - tk) in [0, w], e(s) = (s^2 - 3 s^3 + 3 s^4 - s^5) / 2,
// which has zero value and rate at tk, acceleration A there, and zero value, rate and
// acceleration at tk + side w. side +1: the window after tk, -1: before. Outside: nothing.
void addBlend(double tk, double A, double w, int side, double t, double& p, double& v, double& a) {
  const double u = side * (t - tk);
  if (!(w > 0) || u < 0 || u > w) return;
  const double s = u / w, s2 = s * s, s3 = s2 * s, s4 = s3 * s;
  p += A * w * w * 0.5 * (s2 - 3 * s3 + 3 * s4 - s4 * s);
  v += side * A * w * 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4);
  a += A * 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3);
}

// A cubic Hermite piece on [t0, t1] whose acceleration is blended at both ends to a0 (start) and
// a1 (end) over windows w0, w1 (w = 0: that end keeps the cubic's acceleration).
void hermiteC2(double t0, double p0, double v0, double a0, double w0, double t1, double p1, double v1, double a1,
               double w1, double t, double& p, double& v, double& a) {
  hermite(t0, p0, v0, t1, p1, v1, t, p, v, a);
  const double T = t1 - t0;
  if (w0 > 0) addBlend(t0, a0 - hermiteStartAcc(T, p0, v0, p1, v1), w0, +1, t, p, v, a);
  if (w1 > 0) addBlend(t1, a1 - hermiteEndAcc(T, p0, v0, p1, v1), w1, -1, t, p, v, a);
}

// Quintic smoothstep 0 -> 1 on [t0, t1] with zero rate and acceleration at both ends.
void smoothstep(double t0, double t1, double t, double& s, double& sd, double& sdd) {
  const double T = t1 - t0, x = (t - t0) / T;
  s = quinticStep(x);
  sd = quinticStepRate(x) / T;
  sdd = quinticStepCurvature(x) / (T * T);
}

Eigen::Matrix3d rotZ(double th) {
  Eigen::Matrix3d R;
  const double c = std::cos(th), s = std::sin(th);
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

std::string phaseName(int k) { return "stance phase " + std::to_string(k); }

// Rotation by th about the unit axis n.
Eigen::Matrix3d rotAbout(const Eigen::Vector3d& n, double th) { return Eigen::AngleAxisd(th, n).toRotationMatrix(); }


}  // namespace

FootGeometry footGeometryFromModel(const Model& model, const std::string& side, double toeLength) {
  const SourceLoc loc{"", 0, "foot geometry"};
  FootGeometry g;
  g.body = model.bodyIndex("calcn_" + side);
  g.toes = model.bodyIndex("toes_" + side);
  if (g.body < 0 || g.toes < 0) throw InputError("foot geometry: model has no calcn_" + side + "/toes_" + side);
  for (int c = 0; c < model.ncoord(); ++c)
    if (model.coordinates()[c].body == g.toes) {
      GAITAPP_THROW_UNLESS(g.mtp < 0, loc, "toes_" + side + " must have one coordinate (a pin mtp joint)");
      g.mtp = c;
    }
  GAITAPP_THROW_UNLESS(g.mtp >= 0, loc, "toes_" + side + " has no coordinate (locked or welded mtp joint)");
  const CoordinateInfo& ci = model.coordinates()[g.mtp];
  g.mtpMin = ci.rangeMin;
  g.mtpMax = ci.rangeMax;
  ModelData data(model);
  Eigen::VectorXd q = model.defaultCoordinates();
  q[g.mtp] = 0;
  setCoordinates(model, data, q);
  const SimTK::MobilizedBody& calcn = model.matter().getMobilizedBody(model.bodies()[g.body].mobod);
  const SimTK::MobilizedBody& toe = model.matter().getMobilizedBody(model.bodies()[g.toes].mobod);
  const SimTK::Vec3 o = toe.getBodyOriginLocation(data.state);
  g.R_flat = toEigen(calcn.getBodyRotation(data.state));
  g.R_toes_flat = toEigen(toe.getBodyRotation(data.state));
  // Project the calcn origin and the mtp joint centre (toes origin) to the ground plane y = 0.
  SimTK::Vec3 h = calcn.getBodyOriginLocation(data.state), b = o;
  h[1] = 0;
  b[1] = 0;
  g.heel = toEigen(calcn.findStationAtGroundPoint(data.state, h));
  g.ball = toEigen(calcn.findStationAtGroundPoint(data.state, b));
  g.mtpCentre = toEigen(calcn.findStationAtGroundPoint(data.state, o));
  g.ballInToes = toEigen(toe.findStationAtGroundPoint(data.state, b));
  const SimTK::Vec3 tip = b + SimTK::Vec3(toeLength, 0, 0);
  g.tip = toEigen(toe.findStationAtGroundPoint(data.state, tip));
  g.tipInCalcn = toEigen(calcn.findStationAtGroundPoint(data.state, tip));
  // The mtp axis in ground: the toes' rotation per unit mtp angle (a pin about the toes origin).
  const double eps = 1e-6;
  q[g.mtp] = eps;
  setCoordinates(model, data, q);
  const Eigen::AngleAxisd d(Eigen::Matrix3d(toEigen(toe.getBodyRotation(data.state)) * g.R_toes_flat.transpose()));
  const Eigen::Vector3d a = d.axis() * (d.angle() / eps);
  GAITAPP_THROW_UNLESS(std::abs(a.norm() - 1) < 1e-6 && (toEigen(toe.getBodyOriginLocation(data.state)) - toEigen(o)).norm() < 1e-9,
                       loc, "mtp_" + side + " must be a pin joint about the toes origin");
  g.axis = a.z() < 0 ? a : Eigen::Vector3d(-a);
  g.mtpSign = -g.axis.dot(a);
  return g;
}

void checkFootMotionParams(const FootMotionParams& par) {
  // Each error names its setting (<pipeline><foot><name>) as the element: compileStudy points
  // it at the study's line.
  auto check = [](bool ok, const char* name, const std::string& msg) {
    if (!ok) throw InputError(SourceLoc{"", 0, std::string("foot.") + name}, msg);
  };
  check(par.pitchIc > 0, "pitch_ic", "pitch_ic must be > 0 (toes up), got " + std::to_string(par.pitchIc));
  check(par.pitchTo < 0, "pitch_to", "pitch_to must be < 0 (heel up), got " + std::to_string(par.pitchTo));
  check(par.mtpTo >= 0 && par.mtpTo <= -par.pitchTo, "mtp_to",
        "mtp_to must lie in [0, |pitch_to|], got " + std::to_string(par.mtpTo));
  check(par.tipRoll > 0 && par.tipRoll < 1, "tip_roll", "tip_roll must lie in (0, 1), got " + std::to_string(par.tipRoll));
  check(par.apexTime > 0 && par.apexTime < 1, "apex_time",
        "apex_time must lie in (0, 1), got " + std::to_string(par.apexTime));
  check(par.mtpReturn > 0 && par.mtpReturn <= 1, "mtp_return",
        "mtp_return must lie in (0, 1], got " + std::to_string(par.mtpReturn));
  check(par.lS > 0, "l_s", "l_s must be > 0 m, got " + std::to_string(par.lS));
  check(par.accelerationBlend >= 0 && par.accelerationBlend <= 0.2, "acceleration_blend",
        "acceleration_blend must lie in [0, 0.2] s, got " + std::to_string(par.accelerationBlend));
}

FootTrajectory::FootTrajectory(FootGeometry geometry, FootMotionParams params, std::vector<StancePhase> phases)
    : geom_(std::move(geometry)), par_(params), phases_(std::move(phases)) {
  const SourceLoc loc{"", 0, "foot trajectory"};
  GAITAPP_THROW_UNLESS(!phases_.empty(), loc, "no stance phases");
  checkFootMotionParams(par_);
  const double qmtp = geom_.mtpSign * par_.mtpTo;
  GAITAPP_THROW_UNLESS(qmtp >= geom_.mtpMin && qmtp <= geom_.mtpMax, (SourceLoc{"", 0, "foot.mtp_to"}),
                       "mtp_to = " + std::to_string(par_.mtpTo) + " rad puts the mtp coordinate outside its range [" +
                           std::to_string(geom_.mtpMin) + ", " + std::to_string(geom_.mtpMax) + "]");
  heelToBall_ = geom_.R_flat * (geom_.ball - geom_.heel);
  heelToMtp_ = geom_.R_flat * (geom_.mtpCentre - geom_.heel);
  heelToTip_ = geom_.R_flat * (geom_.tipInCalcn - geom_.heel);
  GAITAPP_THROW_UNLESS(heelToBall_.x() > 0 && heelToTip_.x() > heelToBall_.x(), loc,
                       "ball and toe tip must lie in front of the heel, in that order");
  psi_to_ = -par_.pitchTo - par_.mtpTo;
  const bool roll = psi_to_ > 1e-12;
  rate_to_.assign(phases_.size(), 0.0);
  phid_to_.assign(phases_.size(), 0.0);
  psid_to_.assign(phases_.size(), 0.0);
  phidd_to_.assign(phases_.size(), 0.0);
  psidd_to_.assign(phases_.size(), 0.0);
  for (size_t k = 0; k < phases_.size(); ++k) {
    const StancePhase& p = phases_[k];
    GAITAPP_THROW_UNLESS(p.tIc < p.tFf && p.tFf <= p.tHr && p.tHr < p.tTo, loc,
                         phaseName(k) + ": keyframe times must satisfy t_ic < t_ff <= t_hr < t_to");
    if (k + 1 < phases_.size())
      GAITAPP_THROW_UNLESS(p.tTo < phases_[k + 1].tIc, loc, phaseName(k) + ": toe off after the next contact");
    // Rotation rate at TO such that the heel's forward speed is l_s / T_swing. The last
    // rotation acting (the tip roll, or the mtp when there is none) takes it; the other ends at rest.
    const double Tsw = k + 1 < phases_.size() ? phases_[k + 1].tIc - p.tTo : 0.4;
    const double v0 = par_.lS / Tsw;
    FootState unit;
    pushOff(Eigen::Vector3d::Zero(), par_.mtpTo, roll ? 0.0 : 1.0, 0, psi_to_, roll ? 1.0 : 0.0, 0, unit);
    const double rate = v0 / unit.v.x();
    const double angle = roll ? psi_to_ : par_.mtpTo, span = (roll ? par_.tipRoll : 1.0) * (p.tTo - p.tHr);
    // Monotone last rotation: the cubic from rest needs rate span < 3 angle, the C2 one from
    // rest (fromRestEndAcc) rate span <= 45/13 angle (docs/whole_body_ik.md section 2).
    const double monotone = par_.accelerationBlend > 0 ? 45.0 / 13.0 : 3.0;
    GAITAPP_THROW_UNLESS(rate > 0 && rate * span < monotone * angle, (SourceLoc{"", 0, "foot.l_s"}),
                         phaseName(k) + ": lift-off speed l_s/T_swing = " + std::to_string(v0) +
                             " m/s is too fast for the " + (roll ? "toe-tip roll" : "heel rise") +
                             " (lower l_s, or raise |pitch_to| - mtp_to or tip_roll)");
    (roll ? psid_to_[k] : phid_to_[k]) = rate;
    rate_to_[k] = rate;
    // Their accelerations at TO, where the swing takes them over (the push-off's blends end
    // before TO).
    const double T = p.tTo - p.tHr, S = par_.tipRoll * T;
    const bool c2 = par_.accelerationBlend > 0;
    phidd_to_[k] = c2 ? fromRestEndAcc(T, par_.mtpTo, phid_to_[k]) : hermiteEndAcc(T, 0, 0, par_.mtpTo, phid_to_[k]);
    psidd_to_[k] = !roll ? 0.0 : c2 ? fromRestEndAcc(S, psi_to_, psid_to_[k]) : hermiteEndAcc(S, 0, 0, psi_to_, psid_to_[k]);
  }
  // Toe-off states and swing apex heights (need the toe-off rates above; the apex search
  // evaluates swing orientations, which do not read apex_).
  toeOff_.resize(phases_.size());
  for (size_t k = 0; k < phases_.size(); ++k) evalStance(phases_[k], static_cast<int>(k), phases_[k].tTo, toeOff_[k]);
  apex_.assign(phases_.size(), 0.0);
  for (size_t k = 0; k + 1 < phases_.size(); ++k) apex_[k] = swingApex(static_cast<int>(k));
}

double FootTrajectory::lowestPointAbove(int k, double t) const {
  // The swing's orientation and mtp at t (they do not depend on the apex height), then the
  // lowest of heel point, ball and toe tip relative to the heel point. The toes turn by -phi
  // about the mtp axis relative to calcn (a +phi calcn turn with the toes still raises the heel).
  FootState s;
  evalSwing(k, t, s);
  const double phi = s.mtp / geom_.mtpSign;
  const Eigen::Vector3d nc = geom_.R_flat.transpose() * geom_.axis;
  const Eigen::Vector3d tip = geom_.mtpCentre + rotAbout(nc, -phi) * (geom_.tipInCalcn - geom_.mtpCentre);
  return std::min({0.0, (s.R * (geom_.ball - geom_.heel)).y(), (s.R * (tip - geom_.heel)).y()});
}

double FootTrajectory::swingApex(int k) const {
  const StancePhase& a = phases_[k];
  const StancePhase& b = phases_[k + 1];
  const FootState& to = toeOff_[k];
  if (!par_.toeClearance) return std::max(to.p.y(), par_.ground) + par_.clearance;
  // Minimum foot clearance: the lowest foot point `clearance` above the ground at mid swing,
  // and raised further if some point would go below the ground elsewhere in the swing. The
  // heel height is linear in the apex (Hermite end-value basis), so each sample gives a bound.
  // The heel height is affine in the apex y_a (Hermite end-value basis; the blends'
  // amplitudes are linear in the end values too): y = y0(t) + y_a b(t), b = y(1) - y(0).
  const double tm = swingApexTime(k);
  double y0, y1, v, acc;
  swingHeight(k, tm, 0.0, y0, v, acc);
  swingHeight(k, tm, 1.0, y1, v, acc);
  double apex = (par_.ground + par_.clearance - lowestPointAbove(k, tm) - y0) / (y1 - y0);
  for (int i = 1; i < 40; ++i) {
    const double t = a.tTo + (b.tIc - a.tTo) * i / 40.0;
    swingHeight(k, t, 0.0, y0, v, acc);
    swingHeight(k, t, 1.0, y1, v, acc);
    const double basis = y1 - y0;
    if (basis > 0.05) apex = std::max(apex, (par_.ground - lowestPointAbove(k, t) - y0) / basis);
  }
  return apex;
}

void FootTrajectory::pitchAbout(const Eigen::Vector3d& pivot, const Eigen::Vector3d& heelFlat, double th,
                                double thd, double thdd, FootState& out) const {
  const Eigen::Vector3d r = rotZ(th) * (heelFlat - pivot);
  const Eigen::Vector3d zr(-r.y(), r.x(), 0.0);  // z x r
  out.p = pivot + r;
  out.v = thd * zr;
  out.a = thdd * zr - thd * thd * Eigen::Vector3d(r.x(), r.y(), 0.0);
  out.R = rotZ(th) * geom_.R_flat;
  out.w = Eigen::Vector3d(0, 0, thd);
  out.alpha = Eigen::Vector3d(0, 0, thdd);
}

void FootTrajectory::pushOff(const Eigen::Vector3d& heelFlat, double phi, double phid, double phidd, double psi,
                             double psid, double psidd, FootState& out) const {
  // R_calcn = A B R_flat, A = rotation psi about m = -z through the tip T0, B = rotation phi
  // about the mtp axis n through the mtp centre O0 (docs/whole_body_ik.md section 2).
  const Eigen::Vector3d m(0, 0, -1);
  const Eigen::Vector3d O0 = heelFlat + heelToMtp_, T0 = heelFlat + heelToTip_;
  const Eigen::Matrix3d A = rotZ(-psi), B = rotAbout(geom_.axis, phi);
  const Eigen::Vector3d n = A * geom_.axis;  // the mtp axis, turned with the toes
  // Heel relative to the (moved) mtp centre and to the toe tip.
  const Eigen::Vector3d s1 = A * (B * (heelFlat - O0));
  const Eigen::Vector3d s2 = A * (O0 - T0) + s1;
  out.w = psid * m + phid * n;
  out.alpha = psidd * m + phidd * n + phid * psid * m.cross(n);
  out.p = T0 + s2;
  out.v = psid * m.cross(s2) + phid * n.cross(s1);
  const Eigen::Vector3d s1d = out.w.cross(s1);
  out.a = psidd * m.cross(s2) + psid * m.cross(out.v) + phidd * n.cross(s1) + phid * (psid * m.cross(n)).cross(s1) +
          phid * n.cross(s1d);
  out.R = A * B * geom_.R_flat;
  out.mtp = geom_.mtpSign * phi;
  out.mtpV = geom_.mtpSign * phid;
  out.mtpA = geom_.mtpSign * phidd;
  // The toes turn only with the tip roll, about a line through the tip: the tip stays put.
  out.toes = true;
  out.tp = T0;
  out.tv.setZero();
  out.ta.setZero();
  out.tR = A * geom_.R_toes_flat;
  out.tw = psid * m;
  out.talpha = psidd * m;
}

void FootTrajectory::pushOffAngles(const StancePhase& ph, int k, double t, double* phi, double* psi) const {
  // phi: mtp dorsiflexion over [HR, TO]; psi: toe-tip roll over [t_sw, TO]; cubic Hermite, at
  // rest at the start, their start acceleration blended to 0 (C2 from rest; blend 0: the cubic).
  const double w = par_.accelerationBlend;
  const double tsw = tipRollStart(ph);
  if (w > 0) {
    hermite5(ph.tHr, 0, 0, 0, ph.tTo, par_.mtpTo, phid_to_[k], phidd_to_[k], t, phi[0], phi[1], phi[2]);
    if (psi_to_ > 1e-12 && t > tsw)
      hermite5(tsw, 0, 0, 0, ph.tTo, psi_to_, psid_to_[k], psidd_to_[k], t, psi[0], psi[1], psi[2]);
    else
      psi[0] = psi[1] = psi[2] = 0;
    return;
  }
  hermite(ph.tHr, 0, 0, ph.tTo, par_.mtpTo, phid_to_[k], t, phi[0], phi[1], phi[2]);
  if (psi_to_ > 1e-12 && t > tsw)
    hermite(tsw, 0, 0, ph.tTo, psi_to_, psid_to_[k], t, psi[0], psi[1], psi[2]);
  else
    psi[0] = psi[1] = psi[2] = 0;
}

void FootTrajectory::evalStance(const StancePhase& ph, int k, double t, FootState& out) const {
  const Eigen::Vector3d heel(ph.x, par_.ground, ph.z);
  out.stance = true;
  out.toes = false;
  out.mtp = out.mtpV = out.mtpA = 0;
  double s, sd, sdd;
  if (t < ph.tFf) {
    // Heel strike to foot flat: rotate about the heel from pitch_ic to 0.
    smoothstep(ph.tIc, ph.tFf, t, s, sd, sdd);
    pitchAbout(heel, heel, par_.pitchIc * (1 - s), -par_.pitchIc * sd, -par_.pitchIc * sdd, out);
  } else if (t < ph.tHr) {
    pitchAbout(heel, heel, 0, 0, 0, out);
  } else {
    // Heel rise to toe off: calcn about the mtp axis (toes flat), then the foot about the toe tip.
    double phi[3], psi[3];
    pushOffAngles(ph, k, t, phi, psi);
    pushOff(heel, phi[0], phi[1], phi[2], psi[0], psi[1], psi[2], out);
  }
}

void FootTrajectory::evalSwing(int k, double t, FootState& out) const {
  const StancePhase& a = phases_[k];
  const StancePhase& b = phases_[k + 1];
  // Toe-off state (end of the stance rotation) and the next contact pose.
  const FootState& to = toeOff_[k];
  // Each cubic leaves with the toe-off acceleration and arrives with zero acceleration
  // (blends; the landing rotation starts at rest).
  const double w = std::min(par_.accelerationBlend, b.tIc - a.tTo);
  hermiteC2(a.tTo, to.p.x(), to.v.x(), to.a.x(), w, b.tIc, b.x, 0, 0, w, t, out.p.x(), out.v.x(), out.a.x());
  hermiteC2(a.tTo, to.p.z(), to.v.z(), to.a.z(), w, b.tIc, b.z, 0, 0, w, t, out.p.z(), out.v.z(), out.a.z());
  swingHeight(k, t, apex_[k], out.p.y(), out.v.y(), out.a.y());
  // Orientation R = Rz(th) Rn(be) R_flat, continuing the push-off's A B R_flat: the mtp part
  // be about the axis n unwinds while the pitch th about ground z goes from -psi_to to pitch_ic.
  const Eigen::Vector3d& n = geom_.axis;
  double th, thd, thdd, be, bed, bedd;
  hermiteC2(a.tTo, -psi_to_, -psid_to_[k], -psidd_to_[k], w, b.tIc, par_.pitchIc, 0, 0, w, t, th, thd, thdd);
  hermiteC2(a.tTo, par_.mtpTo, phid_to_[k], phidd_to_[k], w, b.tIc, 0, 0, 0, w, t, be, bed, bedd);
  const Eigen::Matrix3d Rz = rotZ(th);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), wn = Rz * n;
  out.R = Rz * rotAbout(n, be) * geom_.R_flat;
  out.w = thd * z + bed * wn;
  out.alpha = thdd * z + bedd * wn + thd * bed * z.cross(wn);
  // The mtp returns from its toe-off angle to 0 in the first mtp_return of the swing.
  const double tr = swingMtpReturnTime(k);
  double ph = 0, phd = 0, phdd = 0;
  if (t < tr) {
    const double wr = std::min(par_.accelerationBlend, tr - a.tTo);
    hermiteC2(a.tTo, par_.mtpTo, phid_to_[k], phidd_to_[k], wr, tr, 0, 0, 0, wr, t, ph, phd, phdd);
  }
  out.mtp = geom_.mtpSign * ph;
  out.mtpV = geom_.mtpSign * phd;
  out.mtpA = geom_.mtpSign * phdd;
  out.stance = false;
  out.toes = false;
}

void FootTrajectory::swingHeight(int k, double t, double apex, double& y, double& v, double& a) const {
  // Two cubic pieces through the apex (zero vertical rate at t_a): the first leaves with the
  // toe-off acceleration, the second arrives with zero acceleration, and at t_a both blend to
  // the mean of their accelerations there (blend 0: the cubics).
  const StancePhase& pa = phases_[k];
  const StancePhase& pb = phases_[k + 1];
  const FootState& to = toeOff_[k];
  const double tm = swingApexTime(k), bl = par_.accelerationBlend;
  const double w0 = std::min(bl, tm - pa.tTo), w1 = std::min(bl, pb.tIc - tm);
  const double am = 0.5 * (hermiteEndAcc(tm - pa.tTo, to.p.y(), to.v.y(), apex, 0) +
                           hermiteStartAcc(pb.tIc - tm, apex, 0, par_.ground, 0));
  if (t < tm)
    hermiteC2(pa.tTo, to.p.y(), to.v.y(), to.a.y(), w0, tm, apex, 0, am, w0, t, y, v, a);
  else
    hermiteC2(tm, apex, 0, am, w1, pb.tIc, par_.ground, 0, 0, w1, t, y, v, a);
}

void FootTrajectory::eval(double t, FootState& out) const {
  if (!(t >= phases_.front().tIc && t <= phases_.back().tTo))
    throw InputError(SourceLoc{"", 0, "foot trajectory"},
                     "time " + std::to_string(t) + " s outside the footstep data [" +
                         std::to_string(phases_.front().tIc) + ", " + std::to_string(phases_.back().tTo) + "]");
  for (size_t k = 0; k < phases_.size(); ++k) {
    if (t <= phases_[k].tTo) {
      if (t >= phases_[k].tIc) evalStance(phases_[k], static_cast<int>(k), t, out);
      else evalSwing(static_cast<int>(k) - 1, t, out);
      return;
    }
  }
}

}  // namespace gaitapp
