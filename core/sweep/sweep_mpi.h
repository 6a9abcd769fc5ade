#pragma once
// Running a sweep across machines with MPI (built only when CMake finds MPI: GAITAPP_HAVE_MPI).
#include "core/sweep/sweep_run.h"

namespace gaitapp {

#ifdef GAITAPP_HAVE_MPI
/// Runs the sweep over MPI_COMM_WORLD (calls MPI_Init and MPI_Finalize). Rank 0 keeps the
/// books (resume, sweep.tsv, progress) and hands out one study at a time to whichever rank
/// is free, so long and short studies balance; ranks 1..N-1 each run one study at a time in a
/// child process with options.studyThreads (default 1) threads and send back its outcome.
/// With a single rank it runs locally (runSweepLocal). Studies' folders are written by the
/// rank that runs them: outDir must be the same shared folder on every machine.
SweepRunSummary runSweepMpi(const SweepSpec& spec, const std::vector<SweepStudy>& studies, const std::string& outDir,
                            const StudyFunction& run, const SweepRunOptions& options);
#endif

/// True when gaitapp was built with MPI.
constexpr bool kHaveMpi =
#ifdef GAITAPP_HAVE_MPI
    true;
#else
    false;
#endif

}  // namespace gaitapp
