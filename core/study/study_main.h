#pragma once
// One study from its file to its output folder: parseStudy -> compileStudy -> runStudy ->
// files (and the report), what `gaitapp STUDY.xml` and each study of a sweep do.
#include <iosfwd>
#include <string>

#include "core/common/registry.h"

namespace gaitapp {

struct StudyFileOptions {
  std::string outputDir;   // "" : the study's <output>
  int threads = 0;         // 0: the study's <threads>
  bool report = true;      // also <out>/report/ (loads the report library)
};

/// Reads, compiles and runs the study file, writes its outputs. Everything is read and
/// checked before any computation or output. Returns 0, or 130 when Ctrl-C stopped the
/// optimization (the files then hold the best gait so far; no report). Throws InputError /
/// NumericalError / InternalError (the caller prints them once).
int runStudyFile(Registry& registry, const std::string& file, const StudyFileOptions& options);

}  // namespace gaitapp
