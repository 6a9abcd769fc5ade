// gaitapp: the command-line entry point. It links no gaitapp library: the help is answered
// here (app/help.cpp), and every command runs in libgaitapp_commands.so (app/commands.cpp),
// loaded only then, which catches its errors once and prints them as one line. So
// `gaitapp --help` starts in a few milliseconds, and a command loads only the layers it uses
// (docs/architecture.md).
#include <dlfcn.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "app/help.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (std::optional<int> status = gaitapp::app::printHelpIfAsked(args)) return *status;
  // Found through this executable's RUNPATH (the build tree's core/app folders, or ../lib).
  // RTLD_DEEPBIND: the commands library and its dependencies (Simbody first, app/CMakeLists.txt)
  // are searched before the global scope (this executable, libstdc++, libgcc_s, libc, libm,
  // ld.so) when the loader binds their symbols: Simbody's 24,000 load-time relocations, mostly
  // to itself, stop at once instead of first failing six objects each (inspect gait2392 66.5 M ->
  // 58.9 M instructions; docs/architecture.md, "Session 8"). The bindings are the same: this
  // executable defines no dynamic symbol (it writes its errors with dprintf, not through a copy
  // of `stderr`; tests/layers/check_links.sh checks), and every other global object is also in
  // the commands' own list. AddressSanitizer refuses RTLD_DEEPBIND: not in that build.
#if defined(__SANITIZE_ADDRESS__)
  const int bind = 0;
#else
  const int bind = RTLD_DEEPBIND;
#endif
  void* lib = dlopen("libgaitapp_commands.so", RTLD_NOW | RTLD_GLOBAL | bind);
  if (!lib) {
    dprintf(STDERR_FILENO, "gaitapp: internal error: main: libgaitapp_commands.so: %s\n", dlerror());
    return 1;
  }
  using Run = int (*)(int, char**);
  auto run = reinterpret_cast<Run>(dlsym(lib, "gaitapp_run_command"));
  if (!run) {
    dprintf(STDERR_FILENO, "gaitapp: internal error: main: gaitapp_run_command: %s\n", dlerror());
    return 1;
  }
  return run(argc, argv);
}
