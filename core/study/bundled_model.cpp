// The bundled default model's path. The only source compiled with the source tree's absolute
// path (GAITAPP_SOURCE_DIR_FOR_MODELS, core/CMakeLists.txt), so that the other objects do not
// depend on where the tree lies.
#include <string>

#include "core/study/study_spec.h"

namespace gaitapp {

std::string bundledModelPath() {
#ifdef GAITAPP_SOURCE_DIR_FOR_MODELS
  return std::string(GAITAPP_SOURCE_DIR_FOR_MODELS) + "/models/osim/komura2004_29dof86.osim";
#else
  return "models/osim/komura2004_29dof86.osim";
#endif
}

}  // namespace gaitapp
