#pragma once
// Loading gaitapp's own optional libraries (the report library, the MPI sweep) at run time,
// so that a command links only the layers it uses (docs/architecture.md).
#include <string>

namespace gaitapp {

/// The folder that holds libgaitapp_core.so as loaded (dladdr), e.g. <prefix>/lib when
/// installed or build/core in the build tree; "" if the loader cannot say.
std::string coreLibraryFolder();

/// dlopen of `library` (a file name, e.g. "libgaitapp_report.so") from the folder that holds
/// libgaitapp_core.so, else through the loader's search path, and dlsym of `symbol`. The
/// library stays loaded. Throws InternalError naming the library, the symbol and dlerror().
void* loadModuleSymbol(const std::string& library, const char* symbol);

}  // namespace gaitapp
