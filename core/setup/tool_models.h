#pragma once
// The models of one run-tool invocation: setups that name the same model file (a chain's ID
// and AnalyzeTool) share one load. A Model is immutable, so sharing it is safe.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/model/model.h"
#include "core/setup/setup_element.h"

namespace gaitapp {

class Registry;

class ToolModels {
 public:
  /// The model of a run (`modelOverride`, else the setup's model_file; toolModelFile), loaded
  /// once per file: a file is the same when its canonical path, size and modification time are,
  /// or when its bytes are another's (the model then keeps the first file's name in its messages).
  std::shared_ptr<const Model> load(const ToolPaths& paths, const std::string& modelOverride, const Registry& registry);

 private:
  std::map<std::string, std::shared_ptr<const Model>> models_;  // by path, size and time
  std::vector<std::pair<std::string, std::shared_ptr<const Model>>> byContent_;  // file bytes, model
};

/// The model of a run: from `models` when given (shared), else freshly loaded.
std::shared_ptr<const Model> toolModel(const ToolPaths& paths, const std::string& modelOverride,
                                       const Registry& registry, ToolModels* models);

}  // namespace gaitapp
