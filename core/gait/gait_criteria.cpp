#include "core/gait/gait_criteria.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gaitapp {

namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// The worse of two legs: the larger value.
double worse(const std::array<double, 2>& v) { return std::max(v[0], v[1]); }

}  // namespace

std::string Criterion::goal() const {
  if (std::isinf(lo) && std::isinf(hi)) return "";
  if (std::isinf(lo)) return "<= " + number(hi);
  if (std::isinf(hi)) return ">= " + number(lo);
  return number(lo) + "-" + number(hi);
}

std::vector<Criterion> normalGaitCriteria(const WalkMetrics& m, const WalkComparison* c) {
  std::vector<Criterion> out;
  auto add = [&](const char* key, const char* id, std::string what, const char* unit, double v, double lo, double hi,
                 bool measured = true) {
    Criterion k;
    k.key = key, k.id = id, k.what = std::move(what), k.unit = unit, k.value = v, k.lo = lo, k.hi = hi, k.measured = measured;
    out.push_back(k);
  };
  const double inf = INFINITY;
  add("closure_worst", "1", "cycle closure, worst coordinate (" + m.closureWorstCoordinate + ")", "deg or mm", std::abs(m.closureWorst), -inf, 0.5);
  add("knee_flexion_at_heel_strike", "2", "knee flexion at heel strike (worse leg)", "deg", worse(m.kneeFlexionAtHeelStrike), -inf, 10);
  add("knee_flexion_stance_min", "2", "smallest knee flexion in stance (worse leg)", "deg", worse(m.kneeFlexionStanceMin), -inf, 10);
  add("knee_flexion_swing_peak_right", "2", "swing peak knee flexion, right", "deg", m.kneeFlexionSwingPeak[0], 55, 70);
  add("knee_flexion_swing_peak_left", "2", "swing peak knee flexion, left", "deg", m.kneeFlexionSwingPeak[1], 55, 70);
  add("cadence", "2", "cadence", "steps/min", m.cadence, 95, 120);
  add("speed", "2", "speed", "m/s", m.speed, 1.1, 1.4);
  add("step_length", "-", "step length", "m", m.stepLength, -inf, inf);
  add("stance_fraction_right", "-", "stance fraction, right", "-", m.stanceFraction[0], -inf, inf);
  const bool ref = c && c->hasReference;
  for (const char* joint : {"hip_flexion_r", "knee_angle_r", "ankle_angle_r"}) {
    const CurveComparison* cc = nullptr;
    if (ref)
      for (const CurveComparison& x : c->curves)
        if (x.coordinate == joint) cc = &x;
    add((std::string(joint) + "_rms").c_str(), "3", std::string(joint) + " RMS vs reference", "deg", cc ? cc->rms : 0, -inf, 6, cc != nullptr);
    add((std::string(joint) + "_r").c_str(), "3", std::string(joint) + " r vs reference", "-", cc ? cc->r : 0, 0.9, inf, cc != nullptr);
  }
  add("pelvis_list_range_ratio", "3", "pelvis list range / reference", "-", ref ? c->pelvisListRatio : 0, 0.5, 1.5, ref && c->pelvisListRatio >= 0);
  add("pelvis_tilt_range_ratio", "3", "pelvis tilt range / reference", "-", ref ? c->pelvisTiltRatio : 0, 0.5, 1.5, ref && c->pelvisTiltRatio >= 0);
  add("pelvis_rotation_range_ratio", "3", "pelvis rotation range / reference", "-", ref ? c->pelvisRotationRatio : 0, 0.5, 1.5, ref && c->pelvisRotationRatio >= 0);
  add("frontal_angular_momentum_ratio", "3", "frontal angular momentum p2p / reference", "-", ref ? c->frontalAngularMomentumRatio : 0, 0.6, 1.4,
      ref && c->frontalAngularMomentumRatio >= 0);
  add("frontal_angular_momentum_p2p", "-", "frontal angular momentum p2p", "kg m^2/s", m.frontalAngularMomentumP2P, -inf, inf, m.frontalAngularMomentumP2P >= 0);
  add("vertical_angular_momentum_p2p", "-", "vertical angular momentum p2p", "kg m^2/s", m.verticalAngularMomentumP2P, -inf, inf, m.verticalAngularMomentumP2P >= 0);
  add("so_force_jump", "4", "SO force jump per 10 ms / cycle peak (" + m.forceJumpMuscle + " at " + number(m.forceJumpPercent) + " %)", "-",
      m.forceJump, -inf, 0.2, m.forceJump >= 0);
  add("emg_timing_agreement", "4", "EMG on/off agreement with the table (mean)", "-", c ? c->emgAgreementMean : 0, 0.8, inf,
      c && c->emgAgreementMean >= 0);
  add("early_swing_hip_flexion_moment", "4", "early-swing hip flexion moment (worse leg)", "N m/kg", worse(m.earlySwingHipFlexionMoment), -inf, 0.8,
      worse(m.earlySwingHipFlexionMoment) >= 0);
  return out;
}

std::string formatCriteria(const std::vector<Criterion>& rows, bool markdown) {
  std::string s;
  char b[512];
  if (markdown) s += "| criterion | measure | value | goal | met |\n|---|---|---|---|---|\n";
  else s += "criterion  measure                                                          value        goal        met\n";
  for (const Criterion& k : rows) {
    const std::string value = k.measured ? number(k.value) + " " + (k.unit == "-" ? "" : k.unit) : "not measured";
    const char* met = !k.measured || k.goal().empty() ? "" : k.met() ? "yes" : "NO";
    if (markdown) std::snprintf(b, sizeof b, "| %s | %s | %s | %s | %s |\n", k.id.c_str(), k.what.c_str(), value.c_str(), k.goal().c_str(), met);
    else std::snprintf(b, sizeof b, "%-10s %-64s %-12s %-11s %s\n", k.id.c_str(), k.what.c_str(), value.c_str(), k.goal().c_str(), met);
    s += b;
  }
  return s;
}

}  // namespace gaitapp
