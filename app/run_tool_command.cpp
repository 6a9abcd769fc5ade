// `gaitapp run-tool SETUP.xml` and `gaitapp print-setup TOOL`: OpenSim setup files.
#include <cstdio>

#include "app/commands.h"
#include "app/options.h"
#include "core/setup/run_tool.h"
#include "core/setup/tool_models.h"

namespace gaitapp::app {

int runRunTool(Registry& registry, const std::vector<std::string>& args) {
  Options o("run-tool", {{"model"}}, args);
  if (o.positional().empty())
    throw UsageError("run-tool: expected a setup file (gaitapp run-tool SETUP.xml [SETUP2.xml ...])");
  // Several setups (a chain: IK, then ID and SO on its output) run in order in this process,
  // as `gaitapp run-tool A && gaitapp run-tool B ...` would: each one whole before the next is
  // read, and the first that fails or warns ends the run with its exit status.
  ToolModels models;  // a chain's setups that name the same model share one load
  for (const std::string& setup : o.positional()) {
    ToolRun r = runSetupFile(setup, registry, o.get("model"), &models);
    for (const auto& w : r.warnings) std::fprintf(stderr, "gaitapp: warning: %s\n", w.c_str());
    std::printf("%s\n", r.summary.c_str());
    for (const auto& f : r.files) std::printf("wrote %s\n", f.c_str());
    std::fflush(stdout);
    if (!r.warnings.empty()) return 3;
  }
  return 0;
}

int runPrintSetup(Registry&, const std::vector<std::string>& args) {
  Options o("print-setup", {}, args);
  if (o.positional().size() != 1)
    throw UsageError("print-setup: expected one tool name (InverseKinematicsTool, InverseDynamicsTool, AnalyzeTool)");
  std::fputs(setupTemplate(o.positional()[0]).c_str(), stdout);
  return 0;
}

}  // namespace gaitapp::app
