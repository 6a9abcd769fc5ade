#include "example_study.h"

#include <map>

#include "core/common/registry.h"
#include "core/study/study_compile.h"
#include "test_support.h"

namespace gaitapp::test {

const ExampleStudy& exampleStudy(const std::string& name) {
  static std::map<std::string, std::unique_ptr<ExampleStudy>> cache;
  auto& e = cache[name];
  if (!e) {
    const Registry& reg = builtinRegistry();
    e = std::make_unique<ExampleStudy>();
    e->study = readStudy(sourceDir() + "/examples/" + name + "/study.xml");
    e->model = loadModel(bundledModelPath(), reg);
    e->planner = makeStudyPlanner(e->study, *e->model, reg);
    e->p0.resize(e->planner->parameters().size());
    for (size_t i = 0; i < e->planner->parameters().size(); ++i) e->p0[i] = e->planner->parameters()[i].value;
  }
  return *e;
}

}  // namespace gaitapp::test
