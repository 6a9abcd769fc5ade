#include "core/sweep/study_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>

#include "core/common/error.h"
#include "core/io/atomic_file.h"

namespace gaitapp {

pid_t startStudyProcess(const SweepStudy& study, const std::string& dir, int threads, const StudyFunction& run) {
  OutputDir out(dir);
  const std::string file = out.file("study.xml");
  writeTextAtomically(file, study.studyXml);
  const std::string log = out.file("log.txt");
  // Nothing buffered in this process may be written twice by the child.
  std::fflush(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a study process: ") + std::strerror(errno));
  if (pid > 0) return pid;
  // Child: dies with the sweep, own process group, default signals, output to log.txt.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(128 + SIGKILL);
  setpgid(0, 0);
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, 1);
    dup2(fd, 2);
    ::close(fd);
  }
  int code = 1;
  try {
    code = run(file, dir, threads);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gaitapp: %s\n", errorLine(e).c_str());
    code = exitStatusOf(e);
  }
  std::fflush(nullptr);
  std::cout.flush();
  _exit(code);
}

int exitCodeOf(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

StudyOutcome runStudyProcess(const SweepStudy& study, const std::string& dir, int threads, const StudyFunction& run) {
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = startStudyProcess(study, dir, threads, run);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return readStudyOutcome(dir, exitCodeOf(status), wall);
}

}  // namespace gaitapp
