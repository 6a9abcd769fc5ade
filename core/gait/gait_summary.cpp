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

nlohmann::ordered_json gaitMetricsBlock(const Model& model, const GaitResult& r) {
  // A gait without a complete step on its ground forces has no measures; the study still runs.
  try {
    const WalkRecord w = walkRecordOf(model, r);
    return walkMetricsJson(w, measureWalk(w));
  } catch (const InputError& e) {
    return {{"error", e.message()}};
  }
}

double frontalAngularMomentumP2P(const GaitResult& r) { return r.nframe() ? range(r.angMom.col(0)) : 0.0; }

nlohmann::ordered_json summarizeGait(const Model& model, const GaitResult& r) {
  nlohmann::ordered_json j;
  const double weight = model.totalMass();
  j["speed_m_s"] = r.speed;
  j["cycle_time_s"] = r.cycleTime;
  j["step_length_m"] = r.stepLength;
  j["step_width_m"] = r.stepWidth;
  j["stance_fraction"] = r.stanceFraction;
  j["hip_flexion_range_deg"] = range(column(model, r, "hip_flexion_r")) * kDeg;
  j["knee_peak_flexion_deg"] = -column(model, r, "knee_angle_r").minCoeff() * kDeg;
  j["ankle_range_deg"] = range(column(model, r, "ankle_angle_r")) * kDeg;
  j["pelvis_list_range_deg"] = range(column(model, r, "pelvis_list")) * kDeg;
  j["thorax_frontal_range_deg"] = range(r.thoraxTilt) * kDeg;
  // Lean toward the stance leg in single support: mean tilt (toward +z = right positive)
  // while only the right foot is down, minus while only the left is.
  double rs = 0, ls = 0;
  int nr = 0, nl = 0;
  for (int i = 0; i < r.nframe(); ++i) {
    if (r.stance[i][0] && !r.stance[i][1]) rs += r.thoraxTilt[i], ++nr;
    if (r.stance[i][1] && !r.stance[i][0]) ls += r.thoraxTilt[i], ++nl;
  }
  j["thorax_lean_toward_stance_deg"] = ((nr ? rs / nr : 0.0) - (nl ? ls / nl : 0.0)) * 0.5 * kDeg;
  j["frontal_angular_momentum_p2p"] = frontalAngularMomentumP2P(r);
  // Peak hip abduction moment (abduction = negative hip_adduction torque), N m per kg.
  double abd = 0;
  for (const char* n : {"hip_adduction_r", "hip_adduction_l"}) {
    int c = model.coordinateIndex(n);
    if (c >= 0) abd = std::max(abd, -r.tau.col(c).minCoeff());
  }
  j["peak_hip_abduction_moment_nm_per_kg"] = abd / weight;
  j["max_pelvis_residual_force_n"] = r.maxPelvisResidualForce;
  j["max_pelvis_residual_moment_nm"] = r.maxPelvisResidualMoment;
  j["com_max_error_m"] = r.comMaxError;
  j["angular_momentum_max_rel_error"] = r.angMomMaxRelError;
  j["sagittal_angular_momentum_offset"] = r.sagittalMomentumOffset;
  j["stance_foot_max_slip_m"] = r.stanceFootMaxSlip;
  j["max_reserve_torque_nm"] = r.reserve.size() ? r.reserve.cwiseAbs().maxCoeff() : 0.0;
  // Reserves relative to each driven joint's peak torque.
  double worstRel = 0;
  for (size_t k = 0; k < r.drivenCoordinates.size(); ++k) {
    int c = model.coordinateIndex(r.drivenCoordinates[k]);
    double peak = r.tau.col(c).cwiseAbs().maxCoeff();
    if (peak > 1e-6) worstRel = std::max(worstRel, r.reserve.col(k).cwiseAbs().maxCoeff() / peak);
  }
  j["max_reserve_fraction_of_peak_torque"] = worstRel;
  nlohmann::ordered_json fi;
  for (int m = 0; m < static_cast<int>(r.muscleNames.size()); ++m) fi[r.muscleNames[m]] = forceIntegral(r, m);
  j["muscle_force_integral_ns"] = fi;
  j["metrics"] = gaitMetricsBlock(model, r);
  j["warnings"] = r.warnings.size();
  j["wall_s"] = r.wallSeconds;
  return j;
}

}  // namespace gaitapp
