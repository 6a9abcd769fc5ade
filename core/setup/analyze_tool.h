#pragma once
// OpenSim's AnalyzeTool setup file with the analyses gaitapp runs along a coordinates file:
// Kinematics, StaticOptimization and MuscleAnalysis (lengths and moment arms). docs/run_tool.md.
#include <string>
#include <vector>

#include "core/setup/ik_tool.h"
#include "core/setup/setup_element.h"

namespace gaitapp {

class ToolModels;  // core/setup/tool_models.h: models shared by the setups of one run

struct AnalysisSetup {
  std::string type, name;  // Kinematics, StaticOptimization, MuscleAnalysis
  double startTime = -HUGE_VAL, endTime = HUGE_VAL;
  int stepInterval = 1;
  bool inDegrees = true;
  std::vector<std::string> coordinates;  // Kinematics: "all" or names
  double activationExponent = 2;         // StaticOptimization
  std::vector<std::string> muscles;      // MuscleAnalysis muscle_list
  std::vector<std::string> momentArmCoordinates;  // MuscleAnalysis moment_arm_coordinate_list
  SourceLoc loc;
};

struct AnalyzeToolSetup {
  std::string file, name;
  ToolPaths paths;                 // input_directory, model_file, results_directory
  std::string coordinatesFile, externalLoadsFile;
  std::vector<std::string> forceSetFiles;
  double initialTime = -HUGE_VAL, finalTime = HUGE_VAL, lowpassHz = -1;
  std::vector<AnalysisSetup> analyses;
};

AnalyzeToolSetup readAnalyzeTool(const SetupDocument& doc);

/// Writes, into the results directory, OpenSim's <name>_Kinematics_q.sto / _u.sto,
/// <name>_StaticOptimization_activation.sto / _force.sto, <name>_MuscleAnalysis_Length.sto and
/// <name>_MuscleAnalysis_MomentArm_<coordinate>.sto. Exit-worthy infeasible SO frames are
/// reported in ToolRun::summary and `warnings`.
ToolRun runAnalyzeTool(const AnalyzeToolSetup& setup, const Registry& registry, const std::string& modelOverride,
                 ToolModels* models = nullptr);

}  // namespace gaitapp
