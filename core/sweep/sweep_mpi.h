#pragma once
// Running a sweep across machines with MPI (built only when CMake finds MPI).
#include "core/sweep/sweep_run.h"

namespace gaitapp {

/// Runs the sweep over MPI_COMM_WORLD (calls MPI_Init and MPI_Finalize). Rank 0 keeps the
/// books (resume, sweep.tsv, progress) and hands out one study at a time to whichever rank
/// is free, so long and short studies balance; ranks 1..N-1 each run one study at a time in a
/// child process with options.studyThreads (default 1) threads and send back its outcome.
/// With a single rank it runs locally (runSweepLocal). Studies' folders are written by the
/// rank that runs them: outDir must be the same shared folder on every machine.
/// Lives in the MPI library (libgaitapp_mpi.so, built when CMake finds MPI); call it through
/// mpiSweepModule().
SweepRunSummary runSweepMpi(const SweepSpec& spec, const std::vector<SweepStudy>& studies, const std::string& outDir,
                            const SweepRunOptions& options);

using MpiSweepFunction = SweepRunSummary (*)(const SweepSpec&, const std::vector<SweepStudy>&, const std::string&,
                                             const SweepRunOptions&);

/// runSweepMpi loaded from libgaitapp_mpi.so (dlopen on first use: only `gaitapp sweep` under
/// mpirun loads MPI); nullptr when gaitapp was built without MPI or the library is absent.
MpiSweepFunction mpiSweepModule();

}  // namespace gaitapp
