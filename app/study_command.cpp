// `gaitapp STUDY.xml [--out DIR] [--threads N] [--no-report]`: the command line of
// core/study/study_main.h (the study's normal gait and, with an <optimizer>, its
// pathological gait; outputs in docs/study.md).
#include "app/commands.h"
#include "app/options.h"
#include "core/study/study_main.h"

namespace gaitapp::app {

int runStudy(Registry& registry, const std::vector<std::string>& args) {
  Options o("study", {{"out"}, {"threads"}, {"no-report", false}}, args);
  if (o.positional().size() != 1)
    throw UsageError("usage: gaitapp STUDY.xml [--out DIR] [--threads N] [--no-report]");
  StudyFileOptions options;
  if (o.has("out")) options.outputDir = o.get("out");
  options.threads = o.getInt("threads", 0);
  options.report = !o.has("no-report");
  return runStudyFile(registry, o.positional()[0], options);
}

}  // namespace gaitapp::app
