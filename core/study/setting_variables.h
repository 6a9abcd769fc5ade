#pragma once
// Settings as optimization variables (docs/study.md, "Variable settings"): a study's
// <planner><bounds> and <pipeline><bounds> may name, besides the planner's p, any setting
// that the planner (Planner::variableSettings) or the pipeline (pipelineSettingTable, the
// entries marked variable) declares. The outer optimization then runs over
// x = (p, the named settings' values), each evaluation on a copy of the planner and the
// pipeline with those values (the same stored steady start), so every evaluation is still a
// pure function of x.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/properties.h"
#include "core/gait/gait_pipeline.h"
#include "core/optimize/outer_optimizer.h"
#include "core/plan/planner.h"
#include "core/study/study_spec.h"

namespace gaitapp {

/// One setting that the optimization varies besides p.
struct SettingVariable {
  enum class Owner { kPlanner, kPipeline };
  Owner owner = Owner::kPlanner;
  std::string key;     // the setting: planner "step_length", pipeline "foot.pitch_to"
  PlanParameter param; // name in the outputs (= key), meaning, unit, initial value, bounds
};

/// Throws InputError at the first "bounds.<name>" key of `props` that is not in `known`,
/// naming it, the owner and the names that may be bounded (the keys of `known` that are
/// bounds). Other unknown keys are left to rejectUnknownKeys.
void rejectUnknownBounds(const PropertyMap& props, const std::vector<std::string>& known, const std::string& owner);

/// The study's variables: the planner's variable settings with bounds in <planner><bounds>
/// (in the planner's order), then the pipeline's in <pipeline><bounds> (in table order).
/// `pipeline`: the settings the study compiled (their values are the initial ones). Throws
/// InputError at the bound's line for bounds that are not two numbers min <= max inside the
/// setting's declared range, or that exclude the setting's value.
std::vector<SettingVariable> settingVariables(const StudySpec& spec, const Planner& planner,
                                              const PipelineSettings& pipeline);

/// The optimization's variables: the planner's p, then the settings.
std::vector<PlanParameter> optimizationParameters(const Planner& planner, const std::vector<SettingVariable>& vars);

/// Evaluates x = (p, settings) (size np + vars.size()) on `base` (its planner with the
/// planner settings of x, its settings with the pipeline settings of x). Without variables:
/// base.evaluate(x, ws), bit for bit. The result's p and parameterNames are all of x. Throws
/// like GaitPipeline::evaluate (InputError also for a combination of foot settings that
/// checkFootMotionParams refuses).
GaitResult evaluateWithSettings(const GaitPipeline& base, const std::vector<SettingVariable>& vars,
                                const Eigen::VectorXd& x, PipelineWorkspace& ws);

/// The planner's constraints g as functions of x (the planner settings of x applied).
OuterConstraints settingConstraints(const Planner& planner, const std::vector<SettingVariable>& vars);

}  // namespace gaitapp
