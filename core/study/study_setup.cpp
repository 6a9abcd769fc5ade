#include "core/study/study_setup.h"

#include "core/gait/plan_targets.h"
#include "core/io/table.h"

namespace gaitapp {

std::unique_ptr<Planner> makeStudyPlanner(const StudySpec& study, const Model& model, const Registry& registry) {
  PropertyMap props = study.planner;
  auto setDefault = [&](const char* key, double v) {
    if (!props.has(key)) props.values[key] = PropertyValue{formatDouble(v), study.plannerLoc.line};
  };
  setDefault("mass", model.totalMass());
  setDefault("gravity", model.spec().gravity.norm());
  // The feet's contact half width (the pipeline's) bounds the planned ZMP in double support.
  if (study.plannerType == "eipm") setDefault("foot_half_width", study.pipeline.getDouble("foot.half_width", PipelineSettings{}.footHalfWidth));
  if (model.bodyIndex("calcn_r") >= 0 && model.bodyIndex("talus_r") >= 0) {
    const FootMeasures fm = measureFoot(model);
    // The planned ZMP stays inside the part of the foot on the ground: 1 cm ahead of the heel
    // point at OTO; at HR (heel rise starts) 5 mm ahead of the ball line, which both the flat
    // foot and the toes' footprint contain; at OIC, heel up, a quarter of the toe length ahead
    // of the ball (docs/whole_body_ik.md, push-off).
    setDefault("heel", fm.heel + 0.01);
    setDefault("toe", fm.ball + 0.25 * (fm.tip - fm.ball));
    setDefault("metatarsal", fm.ball + 0.005);
  }
  std::unique_ptr<Planner> planner = registry.planners.create(study.plannerType, study.plannerLoc, props);
  // The study's own settings must be ones the planner declares (gaitapp plugins lists them),
  // or bounds of its parameters p.
  std::vector<std::string> known;
  for (const ParamDoc& d : registry.planners.info(study.plannerType, study.plannerLoc).params) known.push_back(d.name);
  for (const PlanParameter& p : planner->parameters()) known.push_back("bounds." + p.name);
  rejectUnknownKeys(study.planner, known, "<planner type=\"" + study.plannerType + "\">");
  return planner;
}

PipelineSettings makePipelineSettings(const StudySpec& study, const std::vector<double>& strength) {
  PipelineSettings s;
  s.sampleRate = study.sampleRate;
  s.cycles = study.cycles;
  s.reserveOptimalForce = study.reserveOptimalForce;
  s.muscleStrength = strength;
  const PropertyMap& p = study.pipeline;
  rejectUnknownKeys(p,
                    {"foot.clearance", "foot.pitch_ic", "foot.pitch_to", "foot.mtp_to", "foot.tip_roll", "foot.mtp_return",
                     "foot.l_s", "foot.half_width", "foot.toe_clearance", "foot.apex_time", "include_passive",
                     "ik.kp", "ik.kd", "ik.posture_k", "ik.posture_d", "ik.adapt_sagittal_momentum",
                     "ik.vertical_momentum_weight", "ik.vertical_momentum_hard", "ik.reg_weight"},
                    "<pipeline>");
  s.foot.clearance = p.getDouble("foot.clearance", s.foot.clearance);
  s.foot.pitch_ic = p.getDouble("foot.pitch_ic", s.foot.pitch_ic);
  s.foot.pitch_to = p.getDouble("foot.pitch_to", s.foot.pitch_to);
  s.foot.mtp_to = p.getDouble("foot.mtp_to", s.foot.mtp_to);
  s.foot.tip_roll = p.getDouble("foot.tip_roll", s.foot.tip_roll);
  s.foot.mtp_return = p.getDouble("foot.mtp_return", s.foot.mtp_return);
  s.foot.l_s = p.getDouble("foot.l_s", s.foot.l_s);
  s.foot.toe_clearance = p.getBool("foot.toe_clearance", s.foot.toe_clearance);
  s.foot.apex_time = p.getDouble("foot.apex_time", s.foot.apex_time);
  s.footHalfWidth = p.getDouble("foot.half_width", s.footHalfWidth);
  s.includePassive = p.getBool("include_passive", s.includePassive);
  s.ik.kp = p.getDouble("ik.kp", s.ik.kp);
  s.ik.kd = p.getDouble("ik.kd", s.ik.kd);
  s.ik.posture_k = p.getDouble("ik.posture_k", s.ik.posture_k);
  s.ik.posture_d = p.getDouble("ik.posture_d", s.ik.posture_d);
  s.ik.vertical_momentum_weight = p.getDouble("ik.vertical_momentum_weight", s.ik.vertical_momentum_weight);
  s.ik.vertical_momentum_hard = p.getBool("ik.vertical_momentum_hard", s.ik.vertical_momentum_hard);
  s.ik.reg_weight = p.getDouble("ik.reg_weight", s.ik.reg_weight);
  s.adaptSagittalMomentum = p.getBool("ik.adapt_sagittal_momentum", s.adaptSagittalMomentum);
  return s;
}

}  // namespace gaitapp
