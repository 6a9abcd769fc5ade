#pragma once
// OpenSim's InverseDynamicsTool setup file (docs/run_tool.md).
#include <string>
#include <vector>

#include "core/setup/ik_tool.h"
#include "core/setup/setup_element.h"

namespace gaitapp {

class ToolModels;  // core/setup/tool_models.h: models shared by the setups of one run

struct IdToolSetup {
  std::string file, name;
  ToolPaths paths;                 // input_directory, model_file, results_directory
  std::string coordinatesFile, externalLoadsFile, outputFile;
  double startTime = -HUGE_VAL, endTime = HUGE_VAL;
  double lowpassHz = -1;
  std::vector<std::string> forcesToExclude;
  SourceLoc excludeLoc;
};

IdToolSetup readIdTool(const SetupDocument& doc);

/// Writes <results>/<output_gen_force_file>: generalized forces in OpenSim 4.6's layout
/// (columns in multibody-tree order, <coordinate>_moment or _force).
ToolRun runIdTool(const IdToolSetup& setup, const Registry& registry, const std::string& modelOverride,
                 ToolModels* models = nullptr);

/// The model's forces that `forcesToExclude` leaves in, which gaitapp's inverse dynamics does
/// not apply: InputError at `where` naming the first, if any (OpenSim would apply them).
void requireForcesExcluded(const Model& model, const std::vector<std::string>& forcesToExclude, const SourceLoc& where);

}  // namespace gaitapp
