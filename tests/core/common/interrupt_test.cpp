#include "core/common/interrupt.h"

#include <signal.h>

#include <gtest/gtest.h>

namespace gaitapp {
namespace {

TEST(Interrupt, ASignalInAScopeSetsTheFlagAndTheExitCode) {
  InterruptScope scope;
  EXPECT_FALSE(interruptRequested());
  EXPECT_NO_THROW(throwIfInterrupted("nothing"));
  std::raise(SIGTERM);  // the handler only records it: the test keeps running
  EXPECT_EQ(interruptSignal(), SIGTERM);
  EXPECT_EQ(interruptExitCode(0), 143);
  try {
    throwIfInterrupted("the test loop");
    FAIL() << "no Interrupted";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.exitCode(), 143);
    EXPECT_NE(std::string(e.what()).find("SIGTERM during the test loop"), std::string::npos) << e.what();
  }
  clearInterrupt();
}

TEST(Interrupt, ScopesRestoreThePreviousHandlersAndNest) {
  struct sigaction before {}, inside {}, after {};
  sigaction(SIGINT, nullptr, &before);
  {
    InterruptScope outer;
    {
      InterruptScope inner;
      std::raise(SIGINT);
    }
    // The inner scope ended: the outer one still holds the handlers and the flag.
    sigaction(SIGINT, nullptr, &inside);
    EXPECT_NE(inside.sa_handler, before.sa_handler);
    EXPECT_EQ(interruptExitCode(0), 130);
  }
  sigaction(SIGINT, nullptr, &after);
  EXPECT_EQ(after.sa_handler, before.sa_handler);
  // Outside every scope a stale flag does not count.
  EXPECT_FALSE(interruptRequested());
  InterruptScope fresh;  // and a new scope starts clear
  EXPECT_FALSE(interruptRequested());
}

}  // namespace
}  // namespace gaitapp
