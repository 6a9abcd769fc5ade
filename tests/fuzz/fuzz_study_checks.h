#pragma once
// Shared by fuzz_study and fuzz_sweep: a fixed small model (the pendulum fixture: one muscle
// 'flexor', no feet) and every check `gaitapp STUDY.xml` makes before it computes: the planner
// from the study's settings and bounds (including planning the initial p), the weakness
// patterns, the objectives with their weights and muscle patterns, the optimizer options and
// the pipeline settings. Model files and plugin libraries a study names are resolved but never
// loaded.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/common/registry.h"
#include "core/model/model.h"
#include "core/optimize/composite_objective.h"
#include "core/optimize/outer_optimizer.h"
#include "core/study/study_compile.h"
#include "core/study/weakness.h"
#include "plugins/builtin/register_builtins.h"

namespace gaitapp::fuzz {

struct StudyFixture {
  Registry registry;
  std::unique_ptr<Model> model;
  std::vector<std::string> muscleNames;
  std::filesystem::path dir;  // an empty temporary folder where the fuzzed files "live"
  explicit StudyFixture(const std::string& tag) {
    registerBuiltins(registry);
    model = loadModel(GAITAPP_FUZZ_PENDULUM, registry);
    for (const auto& m : model->muscles()) muscleNames.push_back(m.name);
    dir = std::filesystem::temp_directory_path() / ("gaitapp_fuzz_" + tag + "_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
  }
};

/// The checks of one parsed study against the fixture's model (throws what they throw).
inline void checkStudy(const StudyFixture& f, const StudySpec& study) {
  auto planner = makeStudyPlanner(study, *f.model, f.registry);
  Weakness weak =
      study.hasWeakness ? resolveWeakness(study.weakness, f.muscleNames) : noWeakness(f.model->nmuscle());
  if (!study.objectives.empty())
    CompositeObjective(f.registry, study.objectives, objectiveContext(*f.model, weak), study.optimizer.loc);
  if (study.optimize) OuterOptions::fromSpec(study.optimizer);
  makePipelineSettings(study, weak.soForceScale());
}

}  // namespace gaitapp::fuzz
