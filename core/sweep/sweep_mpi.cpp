// Compiled only when CMake finds MPI (core/CMakeLists.txt, option GAITAPP_MPI).
#include "core/sweep/sweep_mpi.h"

// The C API only (Open MPI and MPICH would otherwise pull in their deprecated C++ bindings).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
// Every MPI call goes through Open MPI's profiling entry points (PMPI_*: the same functions).
// libdmumps_seq, Ipopt's sequential MUMPS that libgaitapp_core loads, exports a fake MPI_Init,
// MPI_Comm_rank and MPI_Finalize; this library is dlopen'ed after it, so the loader would bind
// those names to the fakes ("MPI_Comm_size() called before MPI_INIT").

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/sweep/study_process.h"

namespace gaitapp {

namespace {

constexpr int kTagWork = 1;    // rank 0 -> worker: study index, or -1 (no more work)
constexpr int kTagXml = 3;     // rank 0 -> worker, after an index >= 0: the study file to run
constexpr int kTagResult = 2;  // worker -> rank 0: the outcome as JSON text

std::string encode(int index, const StudyOutcome& o) {
  nlohmann::ordered_json j;
  j["index"] = index;
  j["status"] = o.status;
  j["exit"] = o.exitCode;
  j["error"] = o.error;
  if (o.summary) j["summary"] = studySummaryJson(*o.summary);
  j["wall_s"] = o.wallSeconds;
  return j.dump();
}

StudyOutcome decode(const std::string& text, int& index) {
  auto j = nlohmann::ordered_json::parse(text);
  StudyOutcome o;
  index = j["index"];
  o.status = j["status"];
  o.exitCode = j["exit"];
  o.error = j["error"];
  if (j.contains("summary")) o.summary = readStudySummary(j["summary"], "the MPI result of study " + std::to_string(index));
  o.wallSeconds = j["wall_s"];
  return o;
}

// A worker rank: run what rank 0 hands out until it says stop.
void workerLoop(const std::vector<SweepStudy>& studies, const std::string& outDir, const StudyFunction& run,
                int threads) {
  for (;;) {
    // Poll rather than block: an idle rank (waiting for a continuation chain) costs no core.
    int index = -1, flag = 0;
    while (PMPI_Iprobe(0, kTagWork, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE), !flag)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    PMPI_Recv(&index, 1, MPI_INT, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    // The study file as rank 0 has it (a continuation study's is seeded there).
    MPI_Status st;
    PMPI_Probe(0, kTagXml, MPI_COMM_WORLD, &st);
    int count = 0;
    PMPI_Get_count(&st, MPI_CHAR, &count);
    SweepStudy study = studies[index];
    study.studyXml.assign(static_cast<size_t>(count), '\0');
    PMPI_Recv(study.studyXml.data(), count, MPI_CHAR, 0, kTagXml, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const std::string dir = (std::filesystem::path(outDir) / study.id).string();
    StudyOutcome o;
    try {
      o = runStudyProcess(study, dir, threads, run);
    } catch (const std::exception& e) {
      o.status = "failed";
      o.exitCode = 1;
      o.error = std::string("cannot run the study: ") + e.what();
    }
    const std::string msg = encode(index, o);
    PMPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
  }
}

// Rank 0: hand out studies as ranks become free; record outcomes. Polls with a short sleep
// rather than a blocking receive, which Open MPI would busy-wait on (a core lost to bookkeeping).
SweepRunSummary masterLoop(const SweepSpec& spec, const std::vector<SweepStudy>& studies, const std::string& outDir,
                           const SweepRunOptions& options, int nrank) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepBook book(spec, studies, outDir, options.retryFailed, options.progress);
  SweepRunSummary sum;
  sum.workers = nrank - 1;
  sum.studyThreads = options.studyThreads > 0 ? options.studyThreads : 1;
  if (options.progress && !book.pending().empty())
    *options.progress << "running " << book.pending().size() << " studies on " << sum.workers << " MPI worker ranks, "
                      << sum.studyThreads << " thread" << (sum.studyThreads > 1 ? "s" : "") << " each" << std::endl;
  // Idle ranks wait (polling) until a study can start: a continuation study starts only
  // once its predecessor is done.
  std::vector<int> idle;
  for (int r = nrank - 1; r >= 1; --r) idle.push_back(r);
  int busy = 0;
  auto handOut = [&] {
    while (!idle.empty()) {
      const int index = book.nextReady();
      if (index < 0) break;
      const int r = idle.back();
      idle.pop_back();
      const std::string& xml = book.study(index).studyXml;
      PMPI_Send(&index, 1, MPI_INT, r, kTagWork, MPI_COMM_WORLD);
      PMPI_Send(xml.data(), static_cast<int>(xml.size()), MPI_CHAR, r, kTagXml, MPI_COMM_WORLD);
      ++busy;
    }
  };
  handOut();
  while (busy > 0) {
    int flag = 0;
    MPI_Status st;
    PMPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    int count = 0;
    PMPI_Get_count(&st, MPI_CHAR, &count);
    std::string msg(static_cast<size_t>(count), '\0');
    PMPI_Recv(msg.data(), count, MPI_CHAR, st.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    int index = -1;
    StudyOutcome o = decode(msg, index);
    book.record(index, o);
    ++sum.ran;
    --busy;
    idle.push_back(st.MPI_SOURCE);
    handOut();
  }
  // Nothing left that can start: every rank stops.
  const int stop = -1;
  for (int r = 1; r < nrank; ++r) PMPI_Send(&stop, 1, MPI_INT, r, kTagWork, MPI_COMM_WORLD);
  sum.total = book.total();
  sum.reused = book.reused();
  sum.failed = book.failed();
  sum.interrupted = book.interrupted() + book.notStarted();
  sum.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace

SweepRunSummary runSweepMpi(const SweepSpec& spec, const std::vector<SweepStudy>& studies, const std::string& outDir,
                            const SweepRunOptions& options) {
  const StudyFunction run = studyRunner(options);
  PMPI_Init(nullptr, nullptr);
  int rank = 0, nrank = 1;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  PMPI_Comm_size(MPI_COMM_WORLD, &nrank);
  SweepRunSummary sum;
  try {
    if (nrank == 1) {
      sum = runSweepLocal(spec, studies, outDir, options);
    } else if (rank == 0) {
      sum = masterLoop(spec, studies, outDir, options, nrank);
    } else {
      workerLoop(studies, outDir, run, options.studyThreads > 0 ? options.studyThreads : 1);
      sum.mpiWorker = true;
    }
  } catch (const std::exception& e) {
    // A rank cannot go on (e.g. rank 0 cannot write sweep.tsv): stop every rank.
    std::fprintf(stderr, "gaitapp: error: rank %d: %s\n", rank, e.what());
    std::fflush(stderr);
    PMPI_Abort(MPI_COMM_WORLD, 2);
  }
  PMPI_Finalize();
  return sum;
}

}  // namespace gaitapp

extern "C" gaitapp::MpiSweepFunction gaitapp_mpi_sweep() { return &gaitapp::runSweepMpi; }
