// Fuzz target: the study reader and every check `gaitapp STUDY.xml` makes before it computes,
// against a fixed small model (the pendulum fixture: one muscle 'flexor', no feet): the
// planner from the study's settings and bounds (including planning the initial p), the
// weakness patterns, the objectives with their weights and muscle patterns, the optimizer
// options and the pipeline settings. Model files and plugin libraries the study names are
// resolved but never loaded.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include <unistd.h>

#include "core/common/registry.h"
#include "core/model/model.h"
#include "core/optimize/composite_objective.h"
#include "core/optimize/outer_optimizer.h"
#include "core/study/weakness.h"
#include "core/study/study_compile.h"
#include "plugins/builtin/register_builtins.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

struct Fixture {
  gaitapp::Registry registry;
  std::unique_ptr<gaitapp::Model> model;
  std::vector<std::string> muscleNames;
  std::string studyPath;  // where the fuzzed study "lives": an empty temporary folder
  Fixture() {
    namespace fs = std::filesystem;
    gaitapp::registerBuiltins(registry);
    model = gaitapp::loadModel(GAITAPP_FUZZ_PENDULUM, registry);
    for (const auto& m : model->muscles()) muscleNames.push_back(m.name);
    fs::path dir = fs::temp_directory_path() / ("gaitapp_fuzz_study_" + std::to_string(getpid()));
    fs::create_directories(dir);
    studyPath = (dir / "study.xml").string();
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitapp;
  static const Fixture f;
  fuzz::runGuarded([&] {
    StudySpec study = parseStudy(fuzz::text(data, size), f.studyPath);
    auto planner = makeStudyPlanner(study, *f.model, f.registry);
    Weakness weak = study.hasWeakness ? resolveWeakness(study.weakness, f.muscleNames)
                                      : noWeakness(f.model->nmuscle());
    if (!study.objectives.empty())
      CompositeObjective(f.registry, study.objectives, objectiveContext(*f.model, weak), study.optimizer.loc);
    if (study.optimize) OuterOptions::fromSpec(study.optimizer);
    makePipelineSettings(study, weak.soForceScale());
  });
  return 0;
}
