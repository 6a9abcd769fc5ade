// gaitapp: command-line entry point. Errors from every stage are caught here, once,
// and printed as one line.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/common/error.h"
#include "core/common/registry.h"
#include "plugins/builtin/register_builtins.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return gaitapp::app::runGuarded([&] {
    gaitapp::Registry registry;
    gaitapp::registerBuiltins(registry);
    return gaitapp::app::runCommand(registry, args);
  });
}
