#pragma once
// Stop requests from SIGINT (Ctrl-C) and SIGTERM (docs/errors.md, "Signals"). While an
// InterruptScope lives, the first SIGINT or SIGTERM only sets a flag, which the long loops
// (the outer optimization, the report's video, `gaitapp render`) check; they stop cleanly and
// the command exits with 128 + the signal (130, 143). A second signal takes the default
// action at once (the process dies; the next run removes what it left, core/io/output_folder.h).
// A signal handler can only reach a global: the flag is process-wide.
#include <csignal>
#include <stdexcept>
#include <string>

namespace gaitapp {

/// Thrown by throwIfInterrupted: the run stops and writes nothing more. app/ prints it as one
/// line and exits with exitCode().
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& where);
  int signal() const { return signal_; }
  int exitCode() const { return 128 + signal_; }

 private:
  int signal_;
};

/// Installs the SIGINT and SIGTERM flag handlers for its lifetime (nested scopes share one
/// installation) and restores the previous handlers after. The flag is cleared on entry to
/// the outermost scope.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

/// The signal that asked to stop (SIGINT, SIGTERM) or 0.
int interruptSignal();
inline bool interruptRequested() { return interruptSignal() != 0; }
/// Throws Interrupted(signal, where) if a stop was requested.
void throwIfInterrupted(const std::string& where);
/// 128 + the signal that asked to stop, or `otherwise` when none did.
int interruptExitCode(int otherwise);
/// Clears the flag (tests).
void clearInterrupt();

}  // namespace gaitapp
