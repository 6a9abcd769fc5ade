// gaitapp: the command-line entry point. It links no gaitapp library: the help is answered
// here (app/help.cpp), and every command runs in libgaitapp_commands.so (app/commands.cpp),
// loaded only then, which catches its errors once and prints them as one line. So
// `gaitapp --help` starts in a few milliseconds, and a command loads only the layers it uses
// (docs/architecture.md).
#include <dlfcn.h>

#include <cstdio>
#include <string>
#include <vector>

#include "app/help.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (std::optional<int> status = gaitapp::app::printHelpIfAsked(args)) return *status;
  // Found through this executable's RUNPATH (the build tree's core/app folders, or ../lib).
  void* lib = dlopen("libgaitapp_commands.so", RTLD_NOW | RTLD_GLOBAL);
  if (!lib) {
    std::fprintf(stderr, "gaitapp: internal error: main: libgaitapp_commands.so: %s\n", dlerror());
    return 1;
  }
  using Run = int (*)(int, char**);
  auto run = reinterpret_cast<Run>(dlsym(lib, "gaitapp_run_command"));
  if (!run) {
    std::fprintf(stderr, "gaitapp: internal error: main: gaitapp_run_command: %s\n", dlerror());
    return 1;
  }
  return run(argc, argv);
}
