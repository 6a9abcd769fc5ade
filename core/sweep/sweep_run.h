#pragma once
// Running a sweep on one machine: up to T study processes at once, each with T / running
// optimizer threads (at least 1), so the machine is never oversubscribed (docs/sweep.md).
#include <iosfwd>
#include <string>
#include <vector>

#include "core/common/registry.h"
#include "core/sweep/sweep_book.h"

namespace gaitapp {

struct SweepRunOptions {
  Registry* registry = nullptr;  // the builtins and plugins each study is compiled with (required)
  bool report = false;           // each study also writes its report
  int threads = 0;               // total threads (0: the machine's cores)
  int studyThreads = 0;          // threads per study (0: threads / concurrent studies, >= 1)
  bool retryFailed = false;      // rerun studies that failed in an earlier run
  std::ostream* progress = nullptr;  // progress lines; nullptr: none
};

struct SweepRunSummary {
  int total = 0, reused = 0, ran = 0, failed = 0, interrupted = 0;
  int workers = 0, studyThreads = 0;
  bool mpiWorker = false;        // this process was an MPI worker rank (rank 0 has the books)
  bool stopped = false;          // Ctrl-C / SIGTERM: the running studies were stopped
  double wallSeconds = 0;
};

/// What each study process runs: core/study/study_main.h's runStudyFile into the study's
/// folder with the options' registry, report flag and the given thread budget.
StudyFunction studyRunner(const SweepRunOptions& options);

/// Runs the pending studies of the sweep in child processes on this machine and writes
/// outDir/sweep.tsv (after every study). The first SIGINT or SIGTERM stops launching, forwards
/// SIGINT to the running studies (their optimizers stop after the current iteration; they
/// are rerun next time) and returns with stopped set; a second one kills the sweep.
SweepRunSummary runSweepLocal(const SweepSpec& spec, const std::vector<SweepStudy>& studies, const std::string& outDir,
                              const SweepRunOptions& options);

/// The number of MPI ranks this process was started with by mpirun / mpiexec (from Open MPI's,
/// PMI's or PMIx's environment), or 0 when it was not started by an MPI launcher.
int mpiLaunchSize();

}  // namespace gaitapp
