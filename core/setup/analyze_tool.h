#pragma once
// OpenSim's AnalyzeTool setup file with the analyses gaitapp runs along a coordinates file:
// Kinematics, StaticOptimization and MuscleAnalysis. docs/run_tool.md.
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
  std::vector<std::string> momentArmCoordinates = {"all"};  // MuscleAnalysis moment_arm_coordinate_list
  bool computeMoments = true;            // MuscleAnalysis compute_moments: MomentArm_ and Moment_ files
  SourceLoc loc;
};

struct AnalyzeToolSetup {
  std::string file, name;
  ToolPaths paths;                 // input_directory, model_file, results_directory
  std::string coordinatesFile, externalLoadsFile;
  std::vector<std::string> forceSetFiles;
  double initialTime = -HUGE_VAL, finalTime = HUGE_VAL, lowpassHz = -1;
  bool equilibrate = false;        // solve_for_equilibrium_for_auxiliary_states (fiber lengths)
  std::vector<AnalysisSetup> analyses;
};

AnalyzeToolSetup readAnalyzeTool(const SetupDocument& doc);

/// Writes, into the results directory, OpenSim's <name>_Kinematics_q.sto / _u.sto / _dudt.sto,
/// <name>_StaticOptimization_activation.sto / _force.sto / _controls.xml and the
/// <name>_MuscleAnalysis_*.sto files (Length, the fiber and tendon quantities, MomentArm_<c>
/// and Moment_<c>). Exit-worthy infeasible SO frames are
/// reported in ToolRun::summary and `warnings`.
ToolRun runAnalyzeTool(const AnalyzeToolSetup& setup, const Registry& registry, const std::string& modelOverride,
                 ToolModels* models = nullptr);

}  // namespace gaitapp
