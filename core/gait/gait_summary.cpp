#include "core/gait/gait_summary.h"

#include <cmath>

#include "core/gait/gait_metrics.h"

namespace gaitapp {

namespace {
constexpr double kDeg = 180.0 / M_PI;

double range(const Eigen::VectorXd& v) { return v.size() ? v.maxCoeff() - v.minCoeff() : 0.0; }

Eigen::VectorXd column(const Model& model, const GaitResult& r, const std::string& name) {
  int c = model.coordinateIndex(name);
  return c >= 0 ? Eigen::VectorXd(r.motion.q.col(c)) : Eigen::VectorXd::Zero(r.nframe());
}
}  // namespace

double forceIntegral(const GaitResult& r, int m) {
  double s = 0;
  for (int i = 0; i + 1 < r.nframe(); ++i)
    s += 0.5 * (r.muscleForce(i, m) + r.muscleForce(i + 1, m)) * (r.motion.time[i + 1] - r.motion.time[i]);
  return s;
}

void addWalkMetrics(const Model& model, const GaitResult& r, GaitSummary& s) {
  // A gait without a complete step on its ground forces has no measures; the study still runs.
  try {
    const WalkRecord w = walkRecordOf(model, r);
    s.metrics = summarizeWalkMetrics(w, measureWalk(w));
  } catch (const InputError& e) {
    s.metricsError = e.message();
  }
}

double frontalAngularMomentumP2P(const GaitResult& r) { return r.nframe() ? range(r.angMom.col(0)) : 0.0; }

GaitSummary summarizeGait(const Model& model, const GaitResult& r) {
  GaitSummary j;
  const double weight = model.totalMass();
  j.speed = r.speed;
  j.cycleTime = r.cycleTime;
  j.stepLength = r.stepLength;
  j.stepWidth = r.stepWidth;
  j.stanceFraction = r.stanceFraction;
  j.hipFlexionRange = range(column(model, r, "hip_flexion_r")) * kDeg;
  j.kneePeakFlexion = (r.kneeFlexionSign * column(model, r, "knee_angle_r")).maxCoeff() * kDeg;
  j.ankleRange = range(column(model, r, "ankle_angle_r")) * kDeg;
  j.pelvisListRange = range(column(model, r, "pelvis_list")) * kDeg;
  j.thoraxFrontalRange = range(r.thoraxTilt) * kDeg;
  // Lean toward the stance leg in single support: mean tilt (toward +z = right positive)
  // while only the right foot is down, minus while only the left is.
  double rs = 0, ls = 0;
  int nr = 0, nl = 0;
  for (int i = 0; i < r.nframe(); ++i) {
    if (r.stance[i][0] && !r.stance[i][1]) rs += r.thoraxTilt[i], ++nr;
    if (r.stance[i][1] && !r.stance[i][0]) ls += r.thoraxTilt[i], ++nl;
  }
  j.thoraxLeanTowardStance = ((nr ? rs / nr : 0.0) - (nl ? ls / nl : 0.0)) * 0.5 * kDeg;
  j.frontalAngularMomentumP2p = frontalAngularMomentumP2P(r);
  // Peak hip abduction moment (abduction = negative hip_adduction torque), N m per kg.
  double abd = 0;
  for (const char* n : {"hip_adduction_r", "hip_adduction_l"}) {
    int c = model.coordinateIndex(n);
    if (c >= 0) abd = std::max(abd, -r.tau.col(c).minCoeff());
  }
  j.peakHipAbductionMomentPerKg = abd / weight;
  j.maxPelvisResidualForce = r.maxPelvisResidualForce;
  j.maxPelvisResidualMoment = r.maxPelvisResidualMoment;
  j.comMaxError = r.comMaxError;
  j.angularMomentumMaxRelError = r.angMomMaxRelError;
  j.sagittalAngularMomentumOffset = r.sagittalMomentumOffset;
  j.stanceFootMaxSlip = r.stanceFootMaxSlip;
  j.maxReserveTorque = r.reserve.size() ? r.reserve.cwiseAbs().maxCoeff() : 0.0;
  // Reserves relative to each driven joint's peak torque.
  double worstRel = 0;
  for (size_t k = 0; k < r.drivenCoordinates.size(); ++k) {
    int c = model.coordinateIndex(r.drivenCoordinates[k]);
    double peak = r.tau.col(c).cwiseAbs().maxCoeff();
    if (peak > 1e-6) worstRel = std::max(worstRel, r.reserve.col(k).cwiseAbs().maxCoeff() / peak);
  }
  j.maxReserveFractionOfPeakTorque = worstRel;
  for (int m = 0; m < static_cast<int>(r.muscleNames.size()); ++m) j.muscleForceIntegral.emplace_back(r.muscleNames[m], forceIntegral(r, m));
  addWalkMetrics(model, r, j);
  j.warnings = static_cast<int>(r.warnings.size());
  j.wallSeconds = r.wallSeconds;
  return j;
}

}  // namespace gaitapp
