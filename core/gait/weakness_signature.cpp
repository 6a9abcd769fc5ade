#include "core/gait/weakness_signature.h"

#include <algorithm>
#include <cmath>

namespace gaitapp {

namespace {

constexpr double kDeg = 180.0 / M_PI;

int coord(const GaitResult& r, const std::string& name) {
  const auto& c = r.motion.coordinates;
  const auto it = std::find(c.begin(), c.end(), name);
  return it == c.end() ? -1 : static_cast<int>(it - c.begin());
}

// sign x the torque (N m) or the angle (deg) of a coordinate; zeros when the model lacks it.
Eigen::VectorXd torque(const GaitResult& r, const char* name, double sign) {
  const int c = coord(r, name);
  return c < 0 || c >= r.tau.cols() ? Eigen::VectorXd::Zero(r.nframe()) : Eigen::VectorXd(sign * r.tau.col(c));
}
Eigen::VectorXd angle(const GaitResult& r, const char* name, double sign) {
  const int c = coord(r, name);
  return c < 0 ? Eigen::VectorXd::Zero(r.nframe()) : Eigen::VectorXd(sign * kDeg * r.motion.q.col(c));
}

double peak(const Eigen::VectorXd& v) { return v.size() ? v.maxCoeff() : 0.0; }
double peakIn(const Eigen::VectorXd& v, const std::vector<int>& frames) {
  double m = frames.empty() ? 0.0 : -INFINITY;
  for (int i : frames) m = std::max(m, v[i]);
  return m;
}
double meanIn(const Eigen::VectorXd& v, const std::vector<int>& frames) {
  double s = 0;
  for (int i : frames) s += v[i];
  return frames.empty() ? 0.0 : s / static_cast<double>(frames.size());
}

// Trunk pitch in the ground's sagittal plane: pelvis tilt + lumbar extension (+: back), deg.
Eigen::VectorXd trunkPitch(const GaitResult& r) { return angle(r, "pelvis_tilt", 1) + angle(r, "lumbar_extension", 1); }

// Mean trunk tilt toward the stance leg in single support (as summary.json's), deg.
double leanTowardStance(const GaitResult& r) {
  double rs = 0, ls = 0;
  int nr = 0, nl = 0;
  for (int i = 0; i < r.nframe(); ++i) {
    if (r.stance[i][0] && !r.stance[i][1]) rs += r.thoraxTilt[i], ++nr;
    if (r.stance[i][1] && !r.stance[i][0]) ls += r.thoraxTilt[i], ++nl;
  }
  return ((nr ? rs / nr : 0.0) - (nl ? ls / nl : 0.0)) * 0.5 * kDeg;
}

struct Group {
  const char* group;
  const char* label;
  std::vector<const char*> prefixes;  // muscle name prefixes (either side)
  std::vector<const char*> right;     // the right leg's muscles of the model
};

const std::vector<Group>& groups() {
  static const std::vector<Group> g = {
      // gait2392's names, then Rajagopal's.
      {"hip abductors", "GMED+GMIN", {"glut_med", "glut_min", "glmed", "glmin"},
       {"glut_med1_r", "glut_med2_r", "glut_med3_r", "glut_min1_r", "glut_min2_r", "glut_min3_r", "glmed1_r", "glmed2_r",
        "glmed3_r", "glmin1_r", "glmin2_r", "glmin3_r"}},
      {"gluteus maximus", "GMAX", {"glut_max", "glmax"},
       {"glut_max1_r", "glut_max2_r", "glut_max3_r", "glmax1_r", "glmax2_r", "glmax3_r"}},
      {"vasti", "VAS", {"vas_", "vasmed", "vasint", "vaslat"},
       {"vas_med_r", "vas_int_r", "vas_lat_r", "vasmed_r", "vasint_r", "vaslat_r"}},
      {"plantarflexors", "SOL+GAS", {"soleus", "med_gas", "lat_gas", "gasmed", "gaslat"},
       {"soleus_r", "med_gas_r", "lat_gas_r", "gasmed_r", "gaslat_r"}},
      {"hip flexors", "ILIACUS+PSOAS", {"iliacus", "psoas"}, {"iliacus_r", "psoas_r"}},
  };
  return g;
}

std::vector<SignatureQuantity> quantitiesOf(const std::string& group) {
  using R = const GaitResult&;
  if (group == "hip abductors")
    return {{"thorax_frontal_range_deg", "Trunk lateral tilt", "deg", [](R r) -> Eigen::VectorXd { return kDeg * r.thoraxTilt; },
             [](R r) { return r.nframe() ? kDeg * (r.thoraxTilt.maxCoeff() - r.thoraxTilt.minCoeff()) : 0.0; }},
            {"thorax_lean_toward_stance_deg", "Trunk lateral tilt (+ = right), lean toward stance", "deg",
             [](R r) -> Eigen::VectorXd { return kDeg * r.thoraxTilt; }, leanTowardStance},
            {"peak_hip_abduction_moment_nm", "Hip abduction moment (right)", "N m",
             [](R r) { return torque(r, "hip_adduction_r", -1); }, [](R r) { return peak(torque(r, "hip_adduction_r", -1)); }}};
  if (group == "gluteus maximus")
    return {{"loading_response_trunk_extension_deg", "Trunk pitch (pelvis tilt + lumbar extension, + = back)", "deg",
             trunkPitch, [](R r) { return meanIn(trunkPitch(r), loadingResponseFrames(r)); }},
            {"loading_response_peak_hip_extension_moment_nm", "Hip extension moment (right)", "N m",
             [](R r) { return torque(r, "hip_flexion_r", -1); },
             [](R r) { return peakIn(torque(r, "hip_flexion_r", -1), loadingResponseFrames(r)); }}};
  if (group == "vasti")
    return {{"loading_response_peak_knee_flexion_deg", "Knee flexion (right)", "deg",
             [](R r) { return angle(r, "knee_angle_r", r.kneeFlexionSign); },
             [](R r) { return peakIn(angle(r, "knee_angle_r", r.kneeFlexionSign), loadingResponseFrames(r)); }},
            {"loading_response_peak_knee_extension_moment_nm", "Knee extension moment (right)", "N m",
             [](R r) { return torque(r, "knee_angle_r", -r.kneeFlexionSign); },
             [](R r) { return peakIn(torque(r, "knee_angle_r", -r.kneeFlexionSign), loadingResponseFrames(r)); }}};
  if (group == "plantarflexors")
    return {{"peak_ankle_plantarflexion_moment_nm", "Ankle plantarflexion moment (right)", "N m",
             [](R r) { return torque(r, "ankle_angle_r", -1); }, [](R r) { return peak(torque(r, "ankle_angle_r", -1)); }},
            {"step_length_m", "", "m", nullptr, [](R r) { return r.stepLength; }},
            {"speed_m_s", "", "m/s", nullptr, [](R r) { return r.speed; }}};
  if (group == "hip flexors")
    return {{"peak_hip_flexion_moment_nm", "Hip flexion moment (right)", "N m",
             [](R r) { return torque(r, "hip_flexion_r", 1); }, [](R r) { return peak(torque(r, "hip_flexion_r", 1)); }},
            {"hip_flexion_range_deg", "Hip flexion (right)", "deg", [](R r) { return angle(r, "hip_flexion_r", 1); },
             [](R r) {
               const Eigen::VectorXd a = angle(r, "hip_flexion_r", 1);
               return a.size() ? a.maxCoeff() - a.minCoeff() : 0.0;
             }}};
  return {};
}

}  // namespace

std::vector<int> loadingResponseFrames(const GaitResult& r) {
  const int n = r.nframe();
  std::vector<int> out;
  // Right initial contact: the right foot down where it was not one frame earlier (cyclic).
  int ic = -1;
  for (int i = 0; i < n && ic < 0; ++i)
    if (r.stance[i][0] && !r.stance[(i + n - 1) % n][0]) ic = i;
  if (ic < 0) return out;
  for (int k = 0; k < n; ++k) {
    const int i = (ic + k) % n;
    if (!(r.stance[i][0] && r.stance[i][1])) break;
    out.push_back(i);
  }
  return out;
}

WeaknessSignature weaknessSignature(const std::vector<std::string>& weak) {
  WeaknessSignature s;
  size_t best = 0;
  const Group* found = nullptr;
  for (const Group& g : groups()) {
    size_t count = 0;
    for (const std::string& m : weak)
      for (const char* p : g.prefixes) count += m.rfind(p, 0) == 0 ? 1 : 0;
    if (count > best) best = count, found = &g;
  }
  if (!found) return s;
  s.group = found->group;
  s.label = found->label;
  // The right-leg muscles of the group that are weakened (the report's support leg).
  for (const char* m : found->right)
    if (std::find(weak.begin(), weak.end(), m) != weak.end()) s.rightMuscles.push_back(m);
  if (s.rightMuscles.empty())
    for (const char* m : found->right) s.rightMuscles.push_back(m);
  s.quantities = quantitiesOf(s.group);
  return s;
}

}  // namespace gaitapp
