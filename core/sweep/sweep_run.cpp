#include "core/sweep/sweep_run.h"

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <map>
#include <ostream>

#include "core/common/error.h"
#include "core/optimize/worker_pool.h"
#include "core/optimize/optimizer_module.h"
#include "core/plugin/module_loader.h"
#include "core/sweep/sweep_mpi.h"
#include "core/study/study_main.h"
#include "core/sweep/study_process.h"

namespace gaitapp {

namespace {

volatile sig_atomic_t gStop = 0;

void onStop(int sig) {
  gStop = 1;
  // A second signal takes the default action (the study processes die with the sweep).
  signal(sig, SIG_DFL);
}

// Installs the stop handler for the lifetime of a run (no SA_RESTART: waitpid returns EINTR).
class StopHandler {
 public:
  StopHandler() {
    gStop = 0;
    struct sigaction sa {};
    sa.sa_handler = onStop;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &oldInt_);
    sigaction(SIGTERM, &sa, &oldTerm_);
  }
  ~StopHandler() {
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
  }

 private:
  struct sigaction oldInt_ {}, oldTerm_ {};
};

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

MpiSweepFunction mpiSweepModule() {
  // The optimizer library first, as when libgaitapp_core.so linked Ipopt: libdmumps_seq
  // exports MPI_Init, MPI_Comm_rank, ... stubs of its own, and loaded after Open MPI its calls
  // to them would bind to Open MPI's (docs/architecture.md).
  optimizerModule();
  try {
    using Entry = MpiSweepFunction (*)();
    return reinterpret_cast<Entry>(loadModuleSymbol("libgaitapp_mpi.so", "gaitapp_mpi_sweep"))();
  } catch (const InternalError&) {
    return nullptr;  // built without MPI
  }
}

int mpiLaunchSize() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (const char* v = std::getenv(var)) return std::max(1, std::atoi(v));
  return 0;
}

StudyFunction studyRunner(const SweepRunOptions& options) {
  if (!options.registry) throw InternalError("studyRunner", "SweepRunOptions::registry", "not set");
  Registry* registry = options.registry;
  const bool report = options.report;
  return [registry, report](const std::string& file, const std::string& dir, int threads) {
    StudyFileOptions o;
    o.outputDir = dir;
    o.threads = threads;
    o.report = report;
    return runStudyFile(*registry, file, o);
  };
}

SweepRunSummary runSweepLocal(const SweepSpec& spec, const std::vector<SweepStudy>& studies, const std::string& outDir,
                              const SweepRunOptions& options) {
  const double t0 = nowSeconds();
  const StudyFunction run = studyRunner(options);
  SweepBook book(spec, studies, outDir, options.retryFailed, options.progress);
  SweepRunSummary sum;
  const int npending = static_cast<int>(book.pending().size());
  const int threads = resolveThreadCount(options.threads, 1 << 20);
  // Continuation chains run one study at a time each: no more workers than chains.
  sum.workers = std::max(1, std::min(threads, book.maxConcurrent()));
  sum.studyThreads = options.studyThreads > 0 ? options.studyThreads : std::max(1, threads / sum.workers);
  if (options.progress && npending > 0)
    *options.progress << "running " << npending << " studies, " << sum.workers << " at a time, " << sum.studyThreads
                      << " thread" << (sum.studyThreads > 1 ? "s" : "") << " each" << std::endl;

  StopHandler stopHandler;
  std::map<pid_t, std::pair<int, double>> running;  // pid -> (study index, start time)
  bool forwarded = false;
  for (;;) {
    // Launch what can start while there is room and no stop was asked for.
    while (!gStop && static_cast<int>(running.size()) < sum.workers) {
      const int i = book.nextReady();
      if (i < 0) break;
      running[startStudyProcess(book.study(i), book.studyDir(i), sum.studyThreads, run)] = {i, nowSeconds()};
    }
    if (gStop && !forwarded) {
      for (const auto& r : running) kill(r.first, SIGINT);
      forwarded = true;
      sum.stopped = true;
    }
    if (running.empty()) break;  // nothing left that can start
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto [index, started] = it->second;
    running.erase(it);
    StudyOutcome o = readStudyOutcome(book.studyDir(index), exitCodeOf(status), nowSeconds() - started);
    book.record(index, o);
    ++sum.ran;
  }
  sum.total = book.total();
  sum.reused = book.reused();
  sum.failed = book.failed();
  sum.interrupted = book.interrupted() + book.notStarted();
  sum.wallSeconds = nowSeconds() - t0;
  return sum;
}

}  // namespace gaitapp
