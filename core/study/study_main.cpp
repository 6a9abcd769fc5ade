#include "core/study/study_main.h"

#include <chrono>
#include <cstdio>

#include "core/common/interrupt.h"
#include "core/io/output_folder.h"
#include "core/report/report_module.h"
#include "core/study/study_outputs.h"

namespace gaitapp {

namespace {
// What a study writes into its output folder (replaced as a whole by each run).
const std::vector<std::string> kStudyOutputs = {"normal", "pathological", "optimization.sto", "report", "summary.json"};
}  // namespace

int runStudyFile(Registry& registry, const std::string& file, const StudyFileOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  // Ctrl-C / SIGTERM: the optimization stops after its iteration; elsewhere the run stops and
  // leaves the output folder as it was (core/common/interrupt.h, core/io/output_folder.h).
  InterruptScope interrupts;
  StudySpec spec = readStudy(file);
  const bool outFromCommandLine = !options.outputDir.empty();
  if (outFromCommandLine) spec.outputDir = options.outputDir;
  else if (spec.outputLoc.line == 0) requirePlainName(spec.name, spec.nameLoc, "study name");
  loadStudyPlugins(spec, registry);
  std::unique_ptr<const Study> study = compileStudy(spec, registry);
  // An unusable <output> folder is an error at that element; one from --out names the folder.
  // The results are staged and committed at the end; the folder is locked meanwhile.
  std::unique_ptr<OutputFolder> folder;
  try {
    folder = std::make_unique<OutputFolder>(spec.outputDir, kStudyOutputs);
  } catch (const InputError& e) {
    if (outFromCommandLine || spec.outputLoc.line == 0) throw;
    throw InputError(spec.outputLoc, "'" + spec.outputDir + "': " + e.message());
  }
  const OutputFolder& out = *folder;

  StudyRunOptions run;
  run.threads = options.threads;
  StudyResult result = runStudy(*study, run);
  if (!result.interrupted()) throwIfInterrupted("the study");
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  writeStudyFiles(*study, result, out.path());
  if (!result.interrupted()) throwIfInterrupted("writing the results");

  // The offscreen report (video, figures, index.html), from the report library.
  if (options.report && !result.interrupted()) {
    const double seconds = reportModule().writeStudyReport(*study, result, out.path());
    std::printf("report: %s/report/index.html (%.1f s)\n", out.finalPath().c_str(), seconds);
    throwIfInterrupted("the report");
  }
  folder->commit();
  std::printf("wrote %s\n", out.finalPath().c_str());
  // Infeasible is a result, not an error (exit status 0; docs/errors.md): said on stdout.
  if (!result.feasibility.feasible) {
    std::printf("status: infeasible (%s gait)\n", result.optimization ? "pathological" : "normal");
    for (const FeasibilityViolation& v : result.feasibility.violations) std::printf("  %s\n", describeViolation(v).c_str());
  }
  if (result.interrupted()) {
    // Ctrl-C: the optimization stopped after the running iteration; what is written is complete
    // (the best gait found so far) and summary.json says so. Exit status 130 (128 + SIGINT).
    std::fprintf(stderr, "gaitapp: interrupted: the optimization stopped early; %s holds the best gait so far\n",
                 out.finalPath().c_str());
    return interruptExitCode(130);
  }
  return 0;
}

}  // namespace gaitapp
