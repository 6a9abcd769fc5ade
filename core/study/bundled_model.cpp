// The bundled data folder (models/, examples/) and the default model's path. The only source
// compiled with the source tree's absolute path (GAITAPP_SOURCE_DIR_FOR_MODELS,
// core/CMakeLists.txt), so that the other objects do not depend on where the tree lies.
#include <filesystem>
#include <string>

#include "core/plugin/module_loader.h"
#include "core/study/study_spec.h"

namespace gaitapp {

std::string bundledDataFolder() {
#ifdef GAITAPP_DATA_FROM_LIBDIR
  // Installed: <prefix>/share/gaitapp beside <prefix>/lib/libgaitapp_core.so, wherever the
  // prefix was moved (cmake --install --prefix, DESTDIR); checked first, so that an installed
  // gaitapp never reads the source tree it was built from.
  namespace fs = std::filesystem;
  const std::string lib = coreLibraryFolder();
  if (!lib.empty()) {
    std::error_code ec;
    const fs::path installed = fs::path(lib) / GAITAPP_DATA_FROM_LIBDIR;
    if (fs::is_directory(installed / "models", ec)) return installed.lexically_normal().string();
  }
#endif
#ifdef GAITAPP_SOURCE_DIR_FOR_MODELS
  return GAITAPP_SOURCE_DIR_FOR_MODELS;  // the build tree: the sources' models/ and examples/
#else
  return ".";
#endif
}

std::string bundledModelPath() { return bundledDataFolder() + "/models/osim/komura2004_29dof86.osim"; }

}  // namespace gaitapp
