#pragma once
// The compile stage of a study (docs/architecture.md): StudySpec -> const Study, the objects
// that run it - the model, the planner (with the model's mass, gravity and foot geometry as
// defaults), the weakness, the two pipelines (healthy, weakened) with every measured quantity
// (the foot) computed once, the objective and the optimizer options. Every check of the
// study's values happens here or in parseStudy; runStudy (core/study/study_run.h) only
// computes.
#include <memory>

#include "core/common/registry.h"
#include "core/gait/gait_pipeline.h"
#include "core/gait/gait_roles.h"
#include "core/gait/walk_comparison.h"
#include "core/gait/plan_targets.h"
#include "core/model/model.h"
#include "core/optimize/composite_objective.h"
#include "core/optimize/outer_optimizer.h"
#include "core/study/study_spec.h"
#include "core/study/setting_variables.h"
#include "core/study/weakness.h"

namespace gaitapp {

/// A compiled study: immutable, shared by every evaluation and thread of runStudy.
struct Study {
  StudySpec spec;
  std::unique_ptr<const Model> model;
  GaitRoles roles;                               // the model's parts the pipeline and report use
  std::unique_ptr<const Planner> planner;
  Weakness weakness;
  std::unique_ptr<const GaitPipeline> healthy;   // full strength: the normal gait
  std::unique_ptr<const GaitPipeline> weakened;  // F0 x weakness.forceScale (mode weaken)
  std::unique_ptr<const CompositeObjective> objective;  // null without <optimizer>
  OuterOptions outer;                            // the <optimizer> settings
  // Settings the optimizer varies besides p (<bounds> of planner and pipeline settings;
  // core/study/setting_variables.h): x = (p, their values).
  std::vector<SettingVariable> variables;
  // <reference>: the measured walk (read once) and the EMG timing table (empty without).
  std::unique_ptr<const Model> referenceModel;   // its <model>, else null (the study's model)
  std::unique_ptr<const WalkRecord> reference;   // null without <reference>
  std::vector<EmgGroup> emg;

  bool optimizes() const { return objective != nullptr; }
  /// The planner's initial parameters p (np).
  Eigen::VectorXd initialParameters() const;
};

/// Compiles a spec (its plugin libraries must be loaded into the registry already: see
/// loadStudyPlugins). Throws InputError naming the study file, line and element for an
/// unknown planner, objective or setting, a bad initial p, out-of-range pipeline settings
/// (foot apex_time, l_s, ...), a weakness pattern that matches no muscle, or a model that
/// lacks a part for one of the pipeline's roles (pelvis, feet, knees, trunk, driven
/// coordinates, report panels: findGaitRoles).
std::unique_ptr<const Study> compileStudy(const StudySpec& spec, const Registry& registry);

/// Loads the spec's <plugins> libraries into the registry.
void loadStudyPlugins(const StudySpec& spec, Registry& registry);

/// The study's planner, with mass/gravity/foot geometry from the model unless the study sets
/// them (`foot`: the model's foot, measured once). Throws InputError (at the planner element)
/// for an unknown planner or a bad p.
std::unique_ptr<Planner> makeStudyPlanner(const StudySpec& study, const Model& model, const Registry& registry,
                                          const std::optional<FootMeasures>& foot);
/// The same, measuring the model's foot.
std::unique_ptr<Planner> makeStudyPlanner(const StudySpec& study, const Model& model, const Registry& registry);

/// Pipeline settings from the study (sample rate, cycles, reserves, foot motion, ...).
/// `forceScale` (nmuscle or empty) scales the muscles' F0 (weakness mode `weaken`). Throws
/// InputError at the setting's line for an unknown key or a value out of range.
PipelineSettings makePipelineSettings(const StudySpec& study, const std::vector<double>& forceScale);

}  // namespace gaitapp
