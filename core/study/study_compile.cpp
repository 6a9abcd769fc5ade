#include "core/study/study_compile.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/gait/pipeline_settings_table.h"
#include "core/gait/plan_targets.h"
#include "core/gait/walk_record_io.h"
#include "core/io/table.h"
#include "core/plugin/plugin_loader.h"
#include "core/study/setting_variables.h"

namespace gaitapp {

namespace {

// The model's foot, when it has one (a planner of a model without feet gets no foot defaults).
std::optional<FootMeasures> modelFoot(const Model& model) {
  if (model.bodyIndex("calcn_r") < 0 || model.bodyIndex("talus_r") < 0) return std::nullopt;
  return measureFoot(model);
}

// Rethrows an error of a pipeline setting (element "foot.<name>") at its line in the study.
[[noreturn]] void rethrowAtSetting(const InputError& e, const PropertyMap& pipeline) {
  const std::string& key = e.loc().element;
  if (e.loc().file.empty() && pipeline.has(key)) throw InputError(pipeline.locOf(key), e.message());
  if (e.loc().file.empty() && key.rfind("foot.", 0) == 0)
    throw InputError(pipeline.loc.file.empty() ? SourceLoc{pipeline.loc.file, 0, "pipeline"} : pipeline.loc,
                     key + " (default): " + e.message());
  throw e;
}

}  // namespace

std::unique_ptr<Planner> makeStudyPlanner(const StudySpec& study, const Model& model, const Registry& registry) {
  return makeStudyPlanner(study, model, registry, modelFoot(model));
}

std::unique_ptr<Planner> makeStudyPlanner(const StudySpec& study, const Model& model, const Registry& registry,
                                          const std::optional<FootMeasures>& foot) {
  PropertyMap props = study.planner;
  auto setDefault = [&](const char* key, double v) {
    if (!props.has(key)) props.values[key] = PropertyValue{formatDouble(v), study.plannerLoc.line};
  };
  setDefault("mass", model.totalMass());
  setDefault("gravity", model.spec().gravity.norm());
  // The feet's contact half width (the pipeline's, one default: PipelineSettings) bounds the
  // planned ZMP in double support, for a planner that declares the setting.
  const std::vector<ParamDoc>& declared = registry.planners.info(study.plannerType, study.plannerLoc).params;
  if (std::any_of(declared.begin(), declared.end(), [](const ParamDoc& d) { return d.name == "foot_half_width"; }))
    setDefault("foot_half_width", study.pipeline.getDouble("foot.half_width", PipelineSettings{}.footHalfWidth));
  if (foot) {
    const FootMeasures& fm = *foot;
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
  for (const ParamDoc& d : declared) known.push_back(d.name);
  for (const PlanParameter& p : planner->parameters()) known.push_back("bounds." + p.name);
  for (const PlanParameter& v : planner->variableSettings()) known.push_back("bounds." + v.name);
  const std::string owner = "<planner type=\"" + study.plannerType + "\">";
  rejectUnknownBounds(study.planner, known, owner);
  rejectUnknownKeys(study.planner, known, owner);
  return planner;
}

PipelineSettings makePipelineSettings(const StudySpec& study, const std::vector<double>& forceScale) {
  PipelineSettings s;
  s.sampleRate = study.sampleRate;
  s.cycles = study.cycles;
  s.reserveOptimalForce = study.reserveOptimalForce;
  s.muscleForceScale = forceScale;
  const PropertyMap& p = study.pipeline;
  StanceKnee knee;
  bool heightFromLegs = false;
  // Every <pipeline> setting, once: the numbers of PipelineSettings declared in
  // core/gait/pipeline_settings_table.h (with the variable ones, whose bounds
  // setting_variables.h reads), the height-from-legs ones and the flags here.
  const std::pair<const char*, double*> heightNumbers[] = {
      {"height.knee_ic", &knee.ic},          {"height.knee_peak", &knee.peak},        {"height.knee_min", &knee.min},
      {"height.knee_to", &knee.to},          {"height.peak_at", &knee.peakAt},        {"height.min_at", &knee.minAt},
      {"height.blend", &knee.blend},         {"height.softness", &knee.softness},    {"height.relaxation", &knee.relaxation}};
  const std::pair<const char*, bool*> flags[] = {{"foot.toe_clearance", &s.foot.toeClearance},
                                                 {"include_passive", &s.includePassive},
                                                 {"compliant_tendons", &s.compliantTendons},
                                                 {"ik.vertical_momentum_hard", &s.ik.verticalMomentumHard},
                                                 {"ik.trunk_ground", &s.ik.trunkGroundTask},
                                                 {"ik.adapt_sagittal_momentum", &s.adaptSagittalMomentum},
                                                 {"steady.periodic", &s.periodicStart},
                                                 {"steady.linear", &s.linearStart},
                                                 {"height.from_legs", &heightFromLegs}};
  std::vector<std::string> known;
  for (const PipelineSettingDef& d : pipelineSettingTable()) known.push_back(d.key);
  for (const auto& [key, field] : heightNumbers) known.push_back(key);
  for (const auto& [key, field] : flags) known.push_back(key);
  for (const char* key : {"height.iterations", "height.harmonics"}) known.push_back(key);
  for (const PipelineSettingDef& d : pipelineSettingTable())
    if (d.variable) known.push_back(std::string("bounds.") + d.key);
  rejectUnknownBounds(p, known, "<pipeline>");
  rejectUnknownKeys(p, known, "<pipeline>");
  for (const PipelineSettingDef& d : pipelineSettingTable()) d.field(s) = p.getDouble(d.key, d.field(s));
  for (const auto& [key, field] : heightNumbers) *field = p.getDouble(key, *field);
  for (const auto& [key, field] : flags) *field = p.getBool(key, *field);
  if (!(knee.peakAt > 0 && knee.peakAt < knee.minAt && knee.minAt < 1))
    throw InputError(p.locOf(p.has("height.min_at") ? "height.min_at" : "height.peak_at"),
                     "height: 0 < peak_at < min_at < 1 is needed");
  if (!(knee.blend > 0 && knee.blend < 0.2)) throw InputError(p.locOf("height.blend"), "height.blend must be in (0, 0.2) s");
  // Whole numbers, each in its range.
  for (auto [key, field, lo, hi] : {std::tuple<const char*, int*, int, int>{"height.iterations", &knee.iterations, 1, 10},
                                    {"height.harmonics", &knee.harmonics, 1, 30}}) {
    const double v = p.getDouble(key, *field);
    if (!(v >= lo && v <= hi && v == std::floor(v)))
      throw InputError(p.locOf(key), std::string(key) + " must be a whole number in [" + std::to_string(lo) + ", " +
                                         std::to_string(hi) + "]");
    *field = static_cast<int>(v);
  }
  if (heightFromLegs) s.heightFromLegs = knee;
  if (!(s.footHalfWidth > 0)) throw InputError(p.locOf("foot.half_width"), "foot.half_width must be > 0 m");
  if (!(s.contact.contactHeight >= 0.002 && s.contact.contactHeight <= 0.05))
    throw InputError(p.locOf("contact.height"),
                     "contact.height must lie in [0.002, 0.05] m, got " + std::to_string(s.contact.contactHeight));
  try {
    checkFootMotionParams(s.foot);
  } catch (const InputError& e) {
    rethrowAtSetting(e, p);
  }
  return s;
}

void loadStudyPlugins(const StudySpec& spec, Registry& registry) {
  for (const auto& lib : spec.pluginLibraries) loadPlugin(registry, lib, SourceLoc{spec.file, 0, "plugins"});
}

Eigen::VectorXd Study::initialParameters() const { return gaitapp::initialParameters(*planner); }

std::unique_ptr<const Study> compileStudy(const StudySpec& spec, const Registry& registry) {
  auto study = std::make_unique<Study>();
  study->spec = spec;
  // A model path that is no readable file (a folder, a FIFO, a device) is the study's error.
  std::unique_ptr<Model> model = [&] {
    try {
      return loadModel(spec.modelFile, registry);
    } catch (const InputError& e) {
      if (e.loc().file != spec.modelFile || e.loc().line != 0) throw;
      throw InputError(spec.modelLoc, "model file '" + spec.modelFile + "': " + e.message());
    }
  }();
  // Every role the pipeline and the report need, found or declared, before anything is computed.
  study->roles = findGaitRoles(*model, spec.roles, spec.modelLoc);
  // The foot, measured once: the planner's defaults and both pipelines use it.
  const std::optional<FootMeasures> foot = modelFoot(*model);
  study->planner = makeStudyPlanner(spec, *model, registry, foot);
  std::vector<std::string> muscleNames;
  for (const auto& m : model->muscles()) muscleNames.push_back(m.name);
  study->weakness = spec.hasWeakness ? resolveWeakness(spec.weakness, muscleNames) : noWeakness(model->nmuscle());
  if (spec.optimize) {
    if (spec.objectives.empty()) throw InputError(spec.optimizer.loc, "<optimizer> needs at least one <objective>");
    study->objective = std::make_unique<CompositeObjective>(registry, spec.objectives,
                                                            objectiveContext(*model, study->weakness), spec.optimizer.loc);
    study->outer = OuterOptions::fromSpec(spec.optimizer);
  }
  PipelineSettings healthy = makePipelineSettings(spec, {});
  healthy.footMeasures = foot;
  healthy.drivenCoordinates = study->roles.driven;
  healthy.pelvisBody = study->roles.pelvis;
  healthy.torsoBody = study->roles.torso;
  study->variables = settingVariables(spec, *study->planner, healthy);  // before any run-in is computed
  PipelineSettings weakened = makePipelineSettings(spec, study->weakness.soForceScale());
  weakened.footMeasures = foot;
  weakened.drivenCoordinates = healthy.drivenCoordinates;
  weakened.pelvisBody = healthy.pelvisBody;
  weakened.torsoBody = healthy.torsoBody;
  if (spec.reference.present) {
    if (!spec.reference.modelFile.empty()) study->referenceModel = loadModel(spec.reference.modelFile, registry);
    const Model& refModel = study->referenceModel ? *study->referenceModel : *model;
    study->reference = std::make_unique<const WalkRecord>(
        readMeasuredWalk(refModel, spec.reference.motionFile, spec.reference.loadsFile));
    // A reference without a complete cycle is refused here, not after the study has run.
    try {
      findGaitEvents(*study->reference);
    } catch (const InputError& e) {
      throw InputError(spec.reference.loc, e.message());
    }
    if (!spec.reference.emgFile.empty()) study->emg = readEmgTiming(spec.reference.emgFile);
    for (const EmgGroup& g : study->emg)
      for (const std::string& m : g.muscles)
        if (model->muscleIndex(m) < 0)
          throw InputError(SourceLoc{spec.reference.emgFile, g.line, g.name},
                           "EMG group '" + g.name + "': the model has no muscle '" + m + "'");
  }
  study->model = std::move(model);
  study->healthy = std::make_unique<GaitPipeline>(*study->model, *study->planner, std::move(healthy));
  // The same kinematics: the height from the legs and the steady start computed once.
  weakened.measuredHeight = study->healthy->heightFromLegs();
  weakened.storedSteadyStart = study->healthy->steadyStart();
  study->weakened = std::make_unique<GaitPipeline>(*study->model, *study->planner, std::move(weakened));
  return study;
}

}  // namespace gaitapp
