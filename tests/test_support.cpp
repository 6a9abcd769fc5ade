#include "test_support.h"

#include <filesystem>
#include <random>

#include "core/common/registry.h"

namespace fs = std::filesystem;

// Heap allocation counter: malloc, calloc and realloc are interposed for the whole test
// binary and forward to glibc. Not under AddressSanitizer, which owns malloc itself.
#if defined(__SANITIZE_ADDRESS__)
#define GAITAPP_NO_ALLOCATION_COUNTER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GAITAPP_NO_ALLOCATION_COUNTER 1
#endif
#endif
namespace {
volatile bool g_countAllocations = false;
volatile long g_allocations = 0;
}  // namespace
#ifndef GAITAPP_NO_ALLOCATION_COUNTER
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* malloc(size_t s) {
  if (g_countAllocations) g_allocations = g_allocations + 1;
  return __libc_malloc(s);
}
void* calloc(size_t a, size_t s) {
  if (g_countAllocations) g_allocations = g_allocations + 1;
  return __libc_calloc(a, s);
}
void* realloc(void* p, size_t s) {
  if (g_countAllocations) g_allocations = g_allocations + 1;
  return __libc_realloc(p, s);
}
}
#endif

namespace gaitapp::test {

std::string sourceDir() { return GAITAPP_SOURCE_DIR; }

std::string dataPath(const std::string& rel) { return sourceDir() + "/tests/data/" + rel; }

std::string sharedPath(const std::string& rel) {
  const char* env = std::getenv("GAITAPP_SHARED_DIR");
  fs::path shared = env ? fs::path(env) : fs::path(sourceDir()).parent_path() / "shared";
  fs::path p = shared / rel;
  return fs::exists(p) ? p.string() : std::string();
}

std::string referencePath(const std::string& rel) { return sharedPath("reference/opensim46/" + rel); }

bool skipsAreFailures() {
  const char* env = std::getenv("GAITAPP_REQUIRE_SHARED");
  return env && std::string(env) == "1";
}

std::string tempDir(const std::string& tag) {
  static std::mt19937_64 rng(std::random_device{}());
  fs::path p = fs::temp_directory_path() / ("gaitapp_test_" + tag + "_" + std::to_string(rng()));
  fs::create_directories(p);
  return p.string();
}

bool allocationCounterAvailable() {
#ifdef GAITAPP_NO_ALLOCATION_COUNTER
  return false;
#else
  return true;
#endif
}

void startCountingAllocations() {
  g_allocations = 0;
  g_countAllocations = true;
}

long stopCountingAllocations() {
  g_countAllocations = false;
  return g_allocations;
}

}  // namespace gaitapp::test

#include "plugins/builtin/register_builtins.h"

namespace gaitapp::test {
const Registry& builtinRegistry() {
  static Registry* r = [] {
    auto* reg = new Registry();
    registerBuiltins(*reg);
    return reg;
  }();
  return *r;
}
}  // namespace gaitapp::test

#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace gaitapp::test {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

int occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

std::string gaitappExe() {
  const char* exe = std::getenv("GAITAPP_EXE");
  return exe ? exe : std::string(GAITAPP_BINARY_DIR) + "/app/gaitapp";
}

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

RunResult runGaitapp(const std::vector<std::string>& args) {
  std::string dir = tempDir("run");
  std::string cmd = quote(gaitappExe());
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " >" + dir + "/out 2>" + dir + "/err";
  int st = std::system(cmd.c_str());
  RunResult r;
  r.exitCode = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(dir + "/out");
  r.err = slurp(dir + "/err");
  fs::remove_all(dir);
  return r;
}
}  // namespace gaitapp::test
