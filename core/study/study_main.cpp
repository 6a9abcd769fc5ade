#include "core/study/study_main.h"

#include <chrono>
#include <cstdio>

#include "core/io/atomic_file.h"
#include "core/report/report_module.h"
#include "core/study/study_outputs.h"

namespace gaitapp {

int runStudyFile(Registry& registry, const std::string& file, const StudyFileOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  StudySpec spec = readStudy(file);
  const bool outFromCommandLine = !options.outputDir.empty();
  if (outFromCommandLine) spec.outputDir = options.outputDir;
  loadStudyPlugins(spec, registry);
  std::unique_ptr<const Study> study = compileStudy(spec, registry);
  // An unusable <output> folder is an error at that element; one from --out names the folder.
  OutputDir out = [&] {
    try {
      return OutputDir(spec.outputDir);
    } catch (const InputError& e) {
      if (outFromCommandLine || spec.outputLoc.line == 0) throw;
      throw InputError(spec.outputLoc, "'" + spec.outputDir + "': " + e.message());
    }
  }();

  StudyRunOptions run;
  run.threads = options.threads;
  StudyResult result = runStudy(*study, run);
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  writeStudyFiles(*study, result, out.path());

  // The offscreen report (video, figures, index.html), from the report library.
  if (options.report && !result.interrupted()) {
    const double seconds = reportModule().writeStudyReport(*study, result, out.path());
    std::printf("report: %s/report/index.html (%.1f s)\n", out.path().c_str(), seconds);
  }
  std::printf("wrote %s\n", out.path().c_str());
  if (result.interrupted()) {
    // Ctrl-C: the optimization stopped after the running iteration; what is written is complete
    // (the best gait found so far) and summary.json says so. Exit status 130 (128 + SIGINT).
    std::fprintf(stderr, "gaitapp: interrupted: the optimization stopped early; %s holds the best gait so far\n",
                 out.path().c_str());
    return 130;
  }
  return 0;
}

}  // namespace gaitapp
