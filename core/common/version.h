#pragma once
// Which gaitapp wrote a file: the release version (CMake's project VERSION) and the git
// revision of the source tree at configure time (cmake/version.cmake). Stamped into every
// .sto header, summary.json and the report.
#include <string>

namespace gaitapp {

/// "0.1.0"
const char* version();
/// Short git revision, "-dirty" appended when the tree had changes; "unknown" outside git.
const char* gitRevision();
/// "gaitapp 0.1.0 (git 1a2b3c4)"
std::string versionLine();

/// Version of the summary.json layout (docs/study.md); raised when a field changes meaning.
constexpr int kSummarySchemaVersion = 2;

}  // namespace gaitapp
