// `gaitapp sweep SWEEP.xml [--out DIR] [--threads N] ...`: many studies, each in its own
// process, on this machine's cores or (under mpirun, when built with MPI) across machines.
// Each study is run by the same runStudy as `gaitapp STUDY.xml` (docs/sweep.md).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/commands.h"
#include "app/options.h"
#include "core/io/atomic_file.h"
#include "core/io/output_folder.h"
#include "core/io/table.h"
#include "core/optimize/worker_pool.h"
#include "core/study/study_spec.h"
#include "core/report/report_module.h"
#include "core/sweep/feasibility_thresholds.h"
#include "core/sweep/sweep_mpi.h"

namespace gaitapp::app {

namespace {

namespace fs = std::filesystem;

// A strength axis (k) gives strength.png (core/report/sweep_plot.h); only then is the report
// library loaded.
bool hasStrengthAxis(const SweepSpec& spec) {
  for (const auto& a : spec.axes)
    if (a.name == "k") return true;
  return false;
}

// sweep.tsv without its wall_s column: what must not depend on threads or ranks.
std::string rowsWithoutTimes(const std::string& tsv) {
  std::ifstream in(tsv);
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind('\t')) + "\n";
  return out;
}

// --bench: the sweep from scratch with 1 thread and with N, studies per minute and the ratio.
int benchmark(const SweepSpec& spec, const std::vector<SweepStudy>& studies, const std::string& outDir,
              SweepRunOptions options) {
  const int n = resolveThreadCount(options.threads, 1 << 20);
  std::printf("sweep benchmark: %s, %zu studies, 1 and %d threads\n", spec.name.c_str(), studies.size(), n);
  double perMinute[2] = {0, 0};
  std::string rows[2];
  const int counts[2] = {1, n};
  for (int i = 0; i < 2; ++i) {
    const std::string dir = outDir + "/bench_" + std::to_string(counts[i]);
    fs::remove_all(dir);
    options.threads = counts[i];
    SweepRunSummary s = runSweepLocal(spec, studies, dir, options);
    if (s.failed > 0 || s.stopped) {
      std::fprintf(stderr, "gaitapp: sweep benchmark: %d studies failed (see %s/sweep.tsv)\n", s.failed, dir.c_str());
      return 3;
    }
    perMinute[i] = 60.0 * s.ran / s.wallSeconds;
    rows[i] = rowsWithoutTimes(dir + "/sweep.tsv");
    std::printf("  %d thread%s: %6.2f studies/min  (%d studies in %.1f s, %d at a time)\n", counts[i],
                counts[i] > 1 ? "s" : " ", perMinute[i], s.ran, s.wallSeconds, s.workers);
  }
  std::printf("  speed-up %.2fx with %d threads against 1 thread (same run); rows %s\n", perMinute[1] / perMinute[0], n,
              rows[0] == rows[1] ? "identical" : "DIFFER");
  return rows[0] == rows[1] ? 0 : 1;
}

}  // namespace

int runSweep(Registry& registry, const std::vector<std::string>& args) {
  Options o("sweep", {{"out"}, {"threads"}, {"study-threads"}, {"retry-failed", false}, {"report", false}, {"bench", false}},
            args);
  if (o.positional().size() != 1) throw UsageError("usage: gaitapp sweep SWEEP.xml [--out DIR] [--threads N] (see --help)");
  // Read and expand everything before any study runs: a bad sweep file stops here.
  SweepSpec spec = readSweep(o.positional()[0]);
  const std::vector<SweepStudy> studies = expandSweep(spec);
  const std::string outDir = o.has("out") ? o.get("out") : spec.outputDir;
  SweepRunOptions options;
  options.threads = o.getInt("threads", spec.threads, 0, 1024);
  options.studyThreads = o.getInt("study-threads", 0, 0, 1024);
  options.retryFailed = o.has("retry-failed");
  options.progress = &std::cout;
  if (options.threads < 0 || options.studyThreads < 0) throw UsageError("sweep: --threads and --study-threads must be >= 0");
  // Each study: core/study/study_main.h's runStudyFile (as `gaitapp STUDY.xml`), in its own process.
  options.registry = &registry;
  options.report = o.has("report");
  if (o.has("bench")) {
    FolderLock lock(outDir);  // one sweep at a time in a folder
    return benchmark(spec, studies, outDir, options);
  }

  SweepRunSummary s;
  const int mpiSize = mpiLaunchSize();
  // The MPI library is loaded only under mpirun.
  const MpiSweepFunction mpi = mpiSize > 1 ? mpiSweepModule() : nullptr;
  if (mpi) {
    s = mpi(spec, studies, outDir, options);
    if (s.mpiWorker) return 0;
  } else {
    if (mpiSize > 1) {
      // Started by mpirun but built without MPI: rank 0 runs the sweep alone.
      const char* r = std::getenv("OMPI_COMM_WORLD_RANK");
      if (!r) r = std::getenv("PMIX_RANK");
      if (r && std::atoi(r) != 0) return 0;
      std::fprintf(stderr, "gaitapp: warning: built without MPI: rank 0 runs the whole sweep on this machine\n");
    }
    FolderLock lock(outDir);  // one sweep at a time in a folder: a second exits 2, "in use by PID N"
    s = runSweepLocal(spec, studies, outDir, options);
  }
  const std::string tsv = (fs::path(outDir) / "sweep.tsv").string();
  std::printf("sweep %s: %d studies (%d reused, %d ran, %d failed) in %.1f s", spec.name.c_str(), s.total, s.reused, s.ran,
              s.failed, s.wallSeconds);
  if (s.ran > 0) std::printf(", %.2f studies/min", 60.0 * s.ran / s.wallSeconds);
  std::printf("\nwrote %s\n", tsv.c_str());
  if (!s.stopped && hasStrengthAxis(spec) && reportModule().writeStrengthPlot(tsv, (fs::path(outDir) / "strength.png").string()))
    std::printf("wrote %s\n", (fs::path(outDir) / "strength.png").string().c_str());
  // Robustness to weakness: per group, the strength below which no feasible gait was found.
  if (!s.stopped && hasStrengthAxis(spec)) {
    const std::vector<FeasibilityThreshold> t = feasibilityThresholds((std::ostringstream() << std::ifstream(tsv).rdbuf()).str());
    if (!t.empty()) {
      const std::string out = (fs::path(outDir) / "thresholds.tsv").string();
      writeTextAtomically(out, thresholdsTsv(t));
      for (const FeasibilityThreshold& g : t)
        std::printf("  %s: %s\n", g.group.empty() ? "-" : g.group.c_str(),
                    g.feasible ? ("feasible down to k = " + formatDouble(g.threshold)).c_str() : "no feasible gait");
      std::printf("wrote %s\n", out.c_str());
      if (reportModule().writeThresholdPlot(tsv, (fs::path(outDir) / "thresholds.png").string()))
        std::printf("wrote %s\n", (fs::path(outDir) / "thresholds.png").string().c_str());
    }
  }
  if (s.stopped) {
    std::fprintf(stderr, "gaitapp: interrupted: %d studies not finished; rerun the same command to complete them\n",
                 s.interrupted);
    return 130;
  }
  return s.failed > 0 ? 3 : 0;
}

}  // namespace gaitapp::app
