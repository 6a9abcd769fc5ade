#pragma once
// OpenSim's InverseKinematicsTool setup file (docs/run_tool.md): read, then run with
// gaitapp's marker IK (core/ik/marker_ik.h), writing OpenSim's output files.
#include <memory>
#include <string>
#include <vector>

#include "core/ik/marker_ik.h"
#include "core/setup/setup_element.h"

namespace gaitapp {

class ToolModels;  // core/setup/tool_models.h: models shared by the setups of one run

class Registry;

struct IkCoordinateTaskSetup {
  std::string name;
  double weight = 1;
  std::string valueType = "default_value";  // default_value, manual_value, from_file
  double value = 0;
  SourceLoc loc;
};

struct IkToolSetup {
  std::string file, name;          // setup file; the tool's name (trial name of the outputs)
  ToolPaths paths;                 // input_directory, model_file, results_directory
  std::string markerFile, coordinateFile;  // resolved paths ("" if none)
  std::string outputMotionFile;    // resolved against the setup's folder, as OpenSim does
  double startTime = -HUGE_VAL, endTime = HUGE_VAL;
  double accuracy = 1e-5, constraintWeight = HUGE_VAL;
  bool reportErrors = true, reportMarkerLocations = false;
  std::vector<IkMarkerTask> markerTasks;
  std::vector<IkCoordinateTaskSetup> coordinateTasks;
  SourceLoc constraintWeightLoc;
};

/// Reads <InverseKinematicsTool>. Throws InputError at any element it cannot honour.
IkToolSetup readIkTool(const SetupDocument& doc);

/// What run-tool did: the files it wrote and one summary line.
struct ToolRun {
  std::vector<std::string> files;
  std::string summary;
  std::vector<std::string> warnings;  // e.g. infeasible static-optimization frames (exit status 3)
};

/// Runs the tool: `modelOverride` (non-empty) replaces the setup's model_file. Reads and checks
/// every input before writing anything; writes output_motion_file (coordinates, rotations in
/// degrees, as OpenSim) and, with report_errors, <results>/<name>_ik_marker_errors.sto.
ToolRun runIkTool(const IkToolSetup& setup, const Registry& registry, const std::string& modelOverride,
                 ToolModels* models = nullptr);

}  // namespace gaitapp
