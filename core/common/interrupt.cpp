#include "core/common/interrupt.h"

#include <signal.h>

#include <atomic>
#include <mutex>

namespace gaitapp {

namespace {

volatile std::sig_atomic_t gSignal = 0;

extern "C" void onStopSignal(int sig) {
  if (gSignal) {  // the second signal: the default action (terminate now)
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  gSignal = sig;
}

std::mutex gMutex;
std::atomic<int> gDepth{0};  // live scopes
struct sigaction gOldInt {}, gOldTerm {};

}  // namespace

Interrupted::Interrupted(int signal, const std::string& where)
    : std::runtime_error(std::string(signal == SIGTERM ? "SIGTERM" : signal == SIGINT ? "SIGINT (Ctrl-C)" : "signal") +
                         " during " + where),
      signal_(signal) {}

InterruptScope::InterruptScope() {
  std::lock_guard<std::mutex> lock(gMutex);
  if (gDepth++ > 0) return;
  gSignal = 0;
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &gOldInt);
  sigaction(SIGTERM, &sa, &gOldTerm);
}

InterruptScope::~InterruptScope() {
  std::lock_guard<std::mutex> lock(gMutex);
  if (--gDepth > 0) return;
  sigaction(SIGINT, &gOldInt, nullptr);
  sigaction(SIGTERM, &gOldTerm, nullptr);
}

// Outside every scope the default handlers are in place: a flag left from an ended scope
// does not count.
int interruptSignal() { return gDepth.load() > 0 ? static_cast<int>(gSignal) : 0; }

void throwIfInterrupted(const std::string& where) {
  if (const int s = interruptSignal()) throw Interrupted(s, where);
}

int interruptExitCode(int otherwise) {
  const int s = interruptSignal();
  return s ? 128 + s : otherwise;
}

void clearInterrupt() { gSignal = 0; }

}  // namespace gaitapp
