#pragma once
// The models and trial inputs of one run-tool invocation: setups that name the same model file
// (a chain's ID and AnalyzeTool) share one load, and setups that read the same coordinates and
// ground reactions (the chain's ID and SO read the IK's .mot and one GRF file) share one read.
// Models and inputs are immutable once read, so sharing them is safe; a file that changed
// between setups (the IK writing the .mot the next setup reads) is read again.
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/dynamics/motion.h"
#include "core/io/external_loads.h"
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

  /// readKinematics of the whole `coordinatesFile` for `model` (low-pass `lowpassHz`, <= 0: none),
  /// read once per model, lowpassHz and file bytes.
  const Motion& kinematics(const Model& model, const std::string& coordinatesFile, double lowpassHz);

  /// readExternalLoads(`file`), read once per state of the XML and of its data file (canonical
  /// path, size and modification time of both).
  const ExternalLoadsSpec& externalLoads(const std::string& file);

 private:
  struct Kinematics {
    const Model* model;
    double lowpassHz;
    std::string bytes;  // the coordinates file's
    Motion motion;
  };
  struct Loads {
    std::string xmlState, dataState;  // fileState() of the XML and of its data file
    ExternalLoadsSpec spec;
  };
  std::deque<Kinematics> kinematics_;  // deques: the references handed out stay valid
  std::deque<Loads> loads_;
  std::map<std::string, std::shared_ptr<const Model>> models_;  // by path, size and time
  std::vector<std::pair<std::string, std::shared_ptr<const Model>>> byContent_;  // file bytes, model
};

/// The model of a run: from `models` when given (shared), else freshly loaded.
std::shared_ptr<const Model> toolModel(const ToolPaths& paths, const std::string& modelOverride,
                                       const Registry& registry, ToolModels* models);

}  // namespace gaitapp
