#pragma once
// One study of a sweep in a child process: a crash, an abort or an exit in one study never
// stops the sweep, and studies share no process state (Ipopt's MUMPS and PLplot are not
// thread-safe, the optimizer's Ctrl-C handler is per process).
#include <sys/types.h>

#include <string>

#include "core/sweep/sweep_book.h"

namespace gaitapp {

/// Writes dir/study.xml (atomically) and forks a child that runs run(dir/study.xml, dir,
/// threads) with stdout and stderr in dir/log.txt, in its own process group (a terminal's
/// Ctrl-C reaches the sweep, which forwards it), killed if the sweep process dies. Returns
/// the child's pid.
pid_t startStudyProcess(const SweepStudy& study, const std::string& dir, int threads, const StudyFunction& run);

/// The exit status of a waitpid() status: the exit code, or 128 + the signal.
int exitCodeOf(int waitStatus);

/// Blocking: starts the study, waits for it and reads its outcome.
StudyOutcome runStudyProcess(const SweepStudy& study, const std::string& dir, int threads, const StudyFunction& run);

}  // namespace gaitapp
