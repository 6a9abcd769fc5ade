#pragma once
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/registry.h"

namespace gaitapp::app {

/// A bad command line (unknown option, missing argument). Exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The commands (one function each, in app/*_commands.cpp).
int runInspect(Registry& registry, const std::vector<std::string>& args);
int runPaths(Registry& registry, const std::vector<std::string>& args);
int runId(Registry& registry, const std::vector<std::string>& args);
int runSo(Registry& registry, const std::vector<std::string>& args);
int runStudy(Registry& registry, const std::vector<std::string>& args);
int runCentroidal(Registry& registry, const std::vector<std::string>& args);
int runRender(Registry& registry, const std::vector<std::string>& args);
int runSweep(Registry& registry, const std::vector<std::string>& args);
int runRunTool(Registry& registry, const std::vector<std::string>& args);
int runPrintSetup(Registry& registry, const std::vector<std::string>& args);
int runCompare(Registry& registry, const std::vector<std::string>& args);

/// Runs fn, catching every error once and printing it as one line on stderr; returns fn's
/// exit status or the error's: 2 usage / bad input, 3 numerical failure, 1 anything else.
/// (main, and each study process of a sweep.)
int runGuarded(const std::function<int()>& fn);

/// Dispatches `gaitapp COMMAND ...`; returns the exit status.
int runCommand(Registry& registry, const std::vector<std::string>& args);

}  // namespace gaitapp::app
