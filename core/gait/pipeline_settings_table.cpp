#include "core/gait/pipeline_settings_table.h"

namespace gaitapp {

namespace {
using S = PipelineSettings;
constexpr bool kVar = true, kFixed = false;
}  // namespace

const std::vector<PipelineSettingDef>& pipelineSettingTable() {
  // key, meaning, unit, range, variable, field (defaults: PipelineSettings, docs/whole_body_ik.md).
  static const std::vector<PipelineSettingDef> table = {
      {"foot.clearance", "swing foot clearance at the heel's apex", "m", 0.0, 0.2, kVar,
       [](S& s) -> double& { return s.foot.clearance; }},
      {"foot.pitch_ic", "foot pitch (toes up) at initial contact", "rad", 0.01, 0.8, kVar,
       [](S& s) -> double& { return s.foot.pitchIc; }},
      {"foot.pitch_to", "foot pitch (heel up) at toe off", "rad", -1.5, -0.05, kVar,
       [](S& s) -> double& { return s.foot.pitchTo; }},
      {"foot.mtp_to", "mtp dorsiflexion at toe off", "rad", 0.0, 1.0, kVar, [](S& s) -> double& { return s.foot.mtpTo; }},
      {"foot.tip_roll", "fraction of HR->TO rolled about the toe tip", "-", 0.05, 0.95, kVar,
       [](S& s) -> double& { return s.foot.tipRoll; }},
      {"foot.mtp_return", "fraction of the swing in which the mtp returns", "-", 0.05, 1.0, kVar,
       [](S& s) -> double& { return s.foot.mtpReturn; }},
      {"foot.l_s", "lift-off length (heel speed at TO x swing time)", "m", 0.01, 0.6, kVar,
       [](S& s) -> double& { return s.foot.lS; }},
      {"foot.apex_time", "heel apex, fraction of the swing", "-", 0.05, 0.95, kVar,
       [](S& s) -> double& { return s.foot.apexTime; }},
      {"foot.acceleration_blend", "window blending out the foot trajectory's acceleration jumps (0: C1 cubics)", "s",
       0.0, 0.2, kVar, [](S& s) -> double& { return s.foot.accelerationBlend; }},
      {"foot.half_width", "half width of the feet's contact corners", "m", 0.01, 0.2, kFixed,
       [](S& s) -> double& { return s.footHalfWidth; }},
      {"contact.height", "band above a foot's lowest corner in which a corner can push (its bound falls to 0 at the top)",
       "m", 0.002, 0.05, kFixed, [](S& s) -> double& { return s.contact.contactHeight; }},
      {"ik.kp", "task-space position gain", "1/s^2", 1.0, 1e4, kFixed, [](S& s) -> double& { return s.ik.kp; }},
      {"ik.kd", "task-space velocity gain", "1/s", 0.1, 1e3, kFixed, [](S& s) -> double& { return s.ik.kd; }},
      {"ik.posture_k", "upright posture stiffness", "1/s^2", 0.0, 1e4, kVar, [](S& s) -> double& { return s.ik.postureK; }},
      {"ik.posture_d", "upright posture damping", "1/s", 0.0, 1e3, kVar, [](S& s) -> double& { return s.ik.postureD; }},
      {"ik.trunk_pitch", "trunk (lumbar extension) target, + leaning back", "rad", -0.5, 0.5, kVar,
       [](S& s) -> double& { return s.ik.trunkPitch; }},
      {"ik.trunk_roll", "trunk (lumbar bending) target", "rad", -0.5, 0.5, kVar,
       [](S& s) -> double& { return s.ik.trunkRoll; }},
      {"ik.trunk_ground_gain", "whole-trunk posture in ground (ik.trunk_ground): feedback rate", "1/s", 0.0, 100.0, kFixed,
       [](S& s) -> double& { return s.ik.trunkGroundGain; }},
      {"ik.trunk_ground_blend", "whole-trunk posture: time its targets blend in from the start", "s", 0.0, 10.0,
       kFixed, [](S& s) -> double& { return s.ik.trunkGroundBlend; }},
      {"ik.trunk_ground_pitch", "whole-trunk pitch in ground (pelvis_tilt + lumbar_extension), + leaning back", "rad",
       -0.5, 0.5, kVar, [](S& s) -> double& { return s.ik.trunkTarget.pitch; }},
      {"ik.trunk_ground_roll", "whole-trunk roll toward the stance leg, amplitude (pelvis_list + lumbar_bending)",
       "rad", -0.5, 0.5, kVar, [](S& s) -> double& { return s.ik.trunkTarget.rollAmplitude; }},
      {"ik.reg_weight", "weight of the other coordinates' regularisation", "-", 0.0, 100.0, kFixed,
       [](S& s) -> double& { return s.ik.regWeight; }},
      {"ik.vertical_momentum_weight", "soft vertical angular momentum task weight", "-", 0.0, 100.0, kFixed,
       [](S& s) -> double& { return s.ik.verticalMomentumWeight; }},
  };
  return table;
}

const PipelineSettingDef* findPipelineSetting(const std::string& key) {
  for (const PipelineSettingDef& d : pipelineSettingTable())
    if (key == d.key) return &d;
  return nullptr;
}

}  // namespace gaitapp
