#pragma once
// `gaitapp run-tool SETUP.xml`: OpenSim 4.x setup files run by gaitapp (docs/run_tool.md).
#include <string>

#include "core/setup/ik_tool.h"

namespace gaitapp {

class Registry;

/// Loads the setup, dispatches on its tool element (InverseKinematicsTool,
/// InverseDynamicsTool, AnalyzeTool), reads every element (InputError at the first it cannot
/// honour), runs it and writes OpenSim's files. `modelOverride` replaces model_file. `models`
/// (optional) shares the models of several setups run one after the other.
ToolRun runSetupFile(const std::string& setupFile, const Registry& registry, const std::string& modelOverride,
                     ToolModels* models = nullptr);

/// The template setup file of a tool ("InverseKinematicsTool", ...), every element gaitapp
/// honours with its default; InputError listing the tools for another name.
std::string setupTemplate(const std::string& tool);

}  // namespace gaitapp
