// The commands of `gaitapp` (libgaitapp_commands.so, loaded by app/main.cpp): dispatch by
// name, errors caught once.
#include "app/commands.h"

#include <cstdio>
#include <functional>
#include <map>

#include "app/help.h"
#include "app/plugins_command.h"
#include "core/common/error.h"
#include "plugins/builtin/register_builtins.h"

namespace gaitapp::app {

namespace {

using CommandFunction = int (*)(Registry&, const std::vector<std::string>&);

const std::map<std::string, CommandFunction>& commands() {
  static const std::map<std::string, CommandFunction> table = {
      {"inspect", runInspect}, {"paths", runPaths},   {"id", runId},         {"so", runSo},
      {"centroidal", runCentroidal}, {"sweep", runSweep}, {"plugins", runPluginsCommand}, {"render", runRender},
      {"run-tool", runRunTool}, {"print-setup", runPrintSetup}, {"compare", runCompare},
  };
  return table;
}

}  // namespace

int runGuarded(const std::function<int()>& fn) {
  try {
    return fn();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "gaitapp: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gaitapp: %s\n", errorLine(e).c_str());
    return exitStatusOf(e);
  }
}

int runCommand(Registry& registry, const std::vector<std::string>& args) {
  if (std::optional<int> status = printHelpIfAsked(args)) return *status;
  // `gaitapp STUDY.xml ...` runs a study.
  if (isStudyFile(args[0])) {
    std::vector<std::string> rest = args;
    loadCommandLinePlugins(registry, rest);
    return runStudy(registry, rest);
  }
  auto it = commands().find(args[0]);
  if (it == commands().end()) throw UsageError("unknown command '" + args[0] + "' (see gaitapp --help)");
  std::vector<std::string> rest(args.begin() + 1, args.end());
  // Every command accepts --plugin FILE and sees the GAITAPP_PLUGIN_PATH libraries.
  loadCommandLinePlugins(registry, rest);
  return it->second(registry, rest);
}

}  // namespace gaitapp::app

extern "C" int gaitapp_run_command(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return gaitapp::app::runGuarded([&] {
    gaitapp::Registry registry;
    gaitapp::registerBuiltins(registry);
    return gaitapp::app::runCommand(registry, args);
  });
}
