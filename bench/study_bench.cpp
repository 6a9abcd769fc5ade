// Whole-study benchmark (issue 6): the GMED study (normal gait + Ipopt optimization + data
// outputs, no video) run as a user runs it, `gaitapp STUDY --no-report --threads N`, with one
// thread and with every core. Prints the wall time against the 20 s goal (5 s stretch goal),
// the evaluations per second, and the speed-up of N threads over the one-thread baseline
// measured in the same run.
#include "bench/study_bench.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "core/common/error.h"
#include "core/study/study_summary.h"

namespace gaitapp {

namespace {

struct StudyRun {
  bool ok = false;
  double wall = 0;       // s
  long evaluations = 0;  // pipeline evaluations of the optimization
};

StudyRun runStudy(const std::string& study, const std::string& out, unsigned threads) {
  namespace fs = std::filesystem;
  fs::remove_all(out);
  const std::string cmd = std::string("'") + GAITAPP_APP_PATH + "' '" + study + "' --out '" + out +
                          "' --no-report --threads " + std::to_string(threads) + " >/dev/null 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  StudyRun r;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ifstream in(out + "/summary.json");
  if (rc != 0 || !in) return r;
  std::stringstream text;
  text << in.rdbuf();
  try {
    const StudySummary s = parseStudySummary(text.str(), out + "/summary.json");
    if (!s.optimization) return r;
    r.evaluations = s.optimization->evaluations;
    r.ok = true;
  } catch (const InputError&) {
  }
  return r;
}

}  // namespace

void benchGmedStudy() {
  const std::string study = std::string(GAITAPP_SOURCE_DIR) + "/examples/gmed_weakness/study.xml";
  const std::string out = (std::filesystem::temp_directory_path() / "gaitapp_bench_gmed").string();
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const StudyRun one = runStudy(study, out, 1);
  const StudyRun all = cores > 1 ? runStudy(study, out, cores) : one;
  // Issue 17, criterion 6: the same study with the session-6 start (the run-in's state for
  // every p: <steady><periodic>false</periodic></steady>), one thread, in the same run.
  const std::string runInStudy = (std::filesystem::temp_directory_path() / "gaitapp_bench_gmed_run_in.xml").string();
  {
    std::ifstream in(study);
    std::stringstream text;
    text << in.rdbuf();
    std::string xml = text.str();
    const std::string tag = "<pipeline>";
    const size_t at = xml.find(tag);
    if (at != std::string::npos) xml.insert(at + tag.size(), "<steady><periodic>false</periodic></steady>");
    std::ofstream(runInStudy) << xml;
  }
  const StudyRun runIn = runStudy(runInStudy, out, 1);
  std::filesystem::remove(runInStudy);
  std::filesystem::remove_all(out);
  if (!one.ok || !all.ok) {
    std::printf("GMED study: FAILED to run (%s)\n", study.c_str());
    return;
  }
  std::printf("GMED study, 1 thread: %.2f s, %ld evaluations (%.0f /s)\n", one.wall, one.evaluations,
              one.evaluations / one.wall);
  if (runIn.ok)
    std::printf("GMED study, 1 thread, the run-in's start (session 6): %.2f s, %ld evaluations; periodic / run-in = "
                "%.2f (goal <= 1.5)\n",
                runIn.wall, runIn.evaluations, one.wall / runIn.wall);
  std::printf("%-44s %10.2f s    goal %8.1f s   %s   (stretch goal 5 s: %s)   speed-up over 1 thread %.2fx\n",
              ("GMED study, " + std::to_string(cores) + " threads, no video").c_str(), all.wall, 20.0,
              all.wall <= 20.0 ? "met " : "MISSED", all.wall <= 5.0 ? "met" : "missed", one.wall / all.wall);
}

}  // namespace gaitapp
