#pragma once
// `gaitapp plugins`: lists every registered muscle model, objective and planner with its
// parameters; and the `--plugin FILE` option every command accepts.
#include <ostream>
#include <string>
#include <vector>

#include "core/common/registry.h"

namespace gaitapp::app {

/// Prints every muscle model, objective and planner: name, origin, summary, aliases and
/// one line per parameter (name, unit, default, bounds, meaning).
void printPlugins(const Registry& registry, std::ostream& os);

/// Loads the libraries of $GAITAPP_PLUGIN_PATH, then removes every `--plugin FILE` pair
/// from args and loads FILE. Throws UsageError if --plugin has no argument, InputError
/// (one line) if a library fails to load.
void loadCommandLinePlugins(Registry& registry, std::vector<std::string>& args);

/// The `plugins` command (takes no arguments besides --plugin).
int runPluginsCommand(Registry& registry, const std::vector<std::string>& args);

}  // namespace gaitapp::app
