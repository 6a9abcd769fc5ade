#include "core/common/version.h"

// Set on this file only, by cmake/version.cmake.
#ifndef GAITAPP_VERSION_STRING
#define GAITAPP_VERSION_STRING "0.0.0"
#endif
#ifndef GAITAPP_GIT_REVISION
#define GAITAPP_GIT_REVISION "unknown"
#endif

namespace gaitapp {

const char* version() { return GAITAPP_VERSION_STRING; }
const char* gitRevision() { return GAITAPP_GIT_REVISION; }
std::string versionLine() { return std::string("gaitapp ") + version() + " (git " + gitRevision() + ")"; }

}  // namespace gaitapp
