#pragma once
// Shared helpers for the test suite: where the sources, fixtures and ../shared are.
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gaitapp::test {
/// The project's source folder.
std::string sourceDir();
/// tests/data/<rel>
std::string dataPath(const std::string& rel);
/// ../shared/reference/opensim46/<rel> next to the source folder, or "" if absent.
std::string referencePath(const std::string& rel);
/// A fresh empty temporary folder, removed at process exit.
std::string tempDir(const std::string& tag);
/// Counts heap allocations (malloc, calloc, realloc: operator new and Eigen end there) made
/// anywhere in the test binary from start until stop, which returns the count. malloc is
/// interposed for the whole binary (test_support.cpp); measure single-threaded code only.
void startCountingAllocations();
long stopCountingAllocations();
}  // namespace gaitapp::test

namespace gaitapp::test {
/// ../shared/<rel> next to the source folder (or under GAITAPP_SHARED_DIR), or "" if absent.
std::string sharedPath(const std::string& rel);
/// True when GAITAPP_REQUIRE_SHARED=1 (set by .ci/run): a test that cannot find what it needs
/// in ../shared, or a tool it needs (mpirun, ffprobe), then fails instead of skipping.
bool skipsAreFailures();
}  // namespace gaitapp::test

/// Skips the test, saying why (or fails under GAITAPP_REQUIRE_SHARED=1, as in CI, where
/// ../shared must be present): use it for every environmental precondition.
#define GAITAPP_SKIP_UNLESS(cond, why)                                                      \
  if (!(cond)) {                                                                            \
    if (::gaitapp::test::skipsAreFailures())                                                \
      GTEST_FAIL() << "GAITAPP_REQUIRE_SHARED=1 and " << why;                               \
    else                                                                                    \
      GTEST_SKIP() << why;                                                                  \
  }

/// `var` = ../shared/reference/opensim46/<rel>; skips (or fails, see above) when absent.
#define GAITAPP_REQUIRE_REFERENCE(var, rel)                                                 \
  const std::string var = ::gaitapp::test::referencePath(rel);                              \
  GAITAPP_SKIP_UNLESS(!var.empty(), "../shared/reference/opensim46/"                         \
                                        << (rel) << " is absent (reference data is not part of the project)")

/// `var` = ../shared/<rel> (any file or folder of ../shared); skips (or fails) when absent.
#define GAITAPP_REQUIRE_SHARED(var, rel)                                                    \
  const std::string var = ::gaitapp::test::sharedPath(rel);                                 \
  GAITAPP_SKIP_UNLESS(!var.empty(), "../shared/" << (rel) << " is absent (shared data is not part of the project)")

namespace gaitapp {
class Registry;
namespace test {
/// A registry with every builtin registered (shared by the tests; do not modify).
const Registry& builtinRegistry();
}  // namespace test
}  // namespace gaitapp

namespace gaitapp::test {
struct RunResult {
  int exitCode = -1;
  std::string out, err;
};
/// Runs the gaitapp executable (GAITAPP_EXE, set by ctest) with shell-quoted args.
RunResult runGaitapp(const std::vector<std::string>& args);
/// The gaitapp executable: GAITAPP_EXE (set by ctest), else the build tree's app/gaitapp.
std::string gaitappExe();
/// A file's whole contents, byte for byte ("" if it cannot be opened).
std::string slurp(const std::string& path);
/// `s` with the first occurrence of `from` replaced by `to`; a test failure naming `from`
/// (and `s` unchanged) when it does not occur.
std::string replaced(std::string s, const std::string& from, const std::string& to);
/// How many times `what` occurs in `text` (overlapping occurrences counted).
int occurrences(const std::string& text, const std::string& what);
}  // namespace gaitapp::test

namespace gaitapp::test {
/// False in sanitizer builds, where malloc cannot be interposed.
bool allocationCounterAvailable();
}  // namespace gaitapp::test

/// Skips a test that counts heap allocations when the counter is not available.
#define GAITAPP_REQUIRE_ALLOCATION_COUNTER()                                                   \
  if (!::gaitapp::test::allocationCounterAvailable())                                          \
  GTEST_SKIP() << "allocation counting is not available in a sanitizer build"

#include "core/common/error.h"

namespace gaitapp::test {
/// The message of the InputError that fn throws ("" if it throws none).
template <class F>
std::string inputErrorOf(F fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace gaitapp::test
