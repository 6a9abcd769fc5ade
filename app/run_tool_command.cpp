// `gaitapp run-tool SETUP.xml` and `gaitapp print-setup TOOL`: OpenSim setup files.
#include <cstdio>

#include "app/commands.h"
#include "app/options.h"
#include "core/setup/run_tool.h"

namespace gaitapp::app {

int runRunTool(Registry& registry, const std::vector<std::string>& args) {
  Options o("run-tool", {{"model"}}, args);
  if (o.positional().size() != 1) throw UsageError("run-tool: expected one setup file (gaitapp run-tool SETUP.xml)");
  ToolRun r = runSetupFile(o.positional()[0], registry, o.get("model"));
  for (const auto& w : r.warnings) std::fprintf(stderr, "gaitapp: warning: %s\n", w.c_str());
  std::printf("%s\n", r.summary.c_str());
  for (const auto& f : r.files) std::printf("wrote %s\n", f.c_str());
  return r.warnings.empty() ? 0 : 3;
}

int runPrintSetup(Registry&, const std::vector<std::string>& args) {
  Options o("print-setup", {}, args);
  if (o.positional().size() != 1)
    throw UsageError("print-setup: expected one tool name (InverseKinematicsTool, InverseDynamicsTool, AnalyzeTool)");
  std::fputs(setupTemplate(o.positional()[0]).c_str(), stdout);
  return 0;
}

}  // namespace gaitapp::app
