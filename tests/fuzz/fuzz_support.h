#pragma once
// Shared by the fuzz targets: expected errors (InputError, NumericalError) end an input
// quietly; anything else escapes, and libFuzzer reports it as a crash. With
// GAITAPP_FUZZ_VERBOSE set, the message of each expected error is printed (to replay a corpus).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>
#include <string>

#include "core/common/error.h"

namespace gaitapp::fuzz {

/// Runs f. With simbodyBackstopIsAFinding, an InputError the model builder made from an
/// escaped SimTK exception (a validation is missing) aborts: it is a fuzz finding.
template <class F>
void runGuarded(F&& f, bool simbodyBackstopIsAFinding = false) {
  static const bool verbose = std::getenv("GAITAPP_FUZZ_VERBOSE") != nullptr;
  try {
    f();
    if (verbose) std::fprintf(stderr, "accepted\n");
  } catch (const InputError& e) {
    if (verbose) std::fprintf(stderr, "InputError: %s\n", e.what());
    // The backstop's message starts with this text; user text never starts a message.
    if (simbodyBackstopIsAFinding && e.message().rfind("Simbody rejected this element: ", 0) == 0) {
      std::fprintf(stderr, "fuzz finding: %s\n", e.what());
      std::abort();
    }
  } catch (const NumericalError& e) {
    if (verbose) std::fprintf(stderr, "NumericalError: %s\n", e.what());
  }
}

/// Hostile numbers for the numeric mutation: NaN, infinities, the largest and smallest
/// doubles, denormals, hex floats, signed zero and values just past the usual bounds.
inline const char* const kHostileNumbers[] = {
    "NaN", "nan", "-nan", "inf", "-inf", "Infinity", "1e308", "-1e308", "1.7976931348623157e308", "1e309",
    "4.9e-324", "2.2250738585072014e-308", "1e-320", "-1e-320", "0x1p-1074", "0x1.fffffffffffffp+1023",
    "0x1p+1024", "0x10", "-0", "0", "1e6", "1e300", "-1e300", "99999999999", "2147483648", "-2147483649", "1e-9"};

/// With probability 1/2: replaces one number in the text (a run of digits, '.', '-', '+',
/// 'e', 'x' starting with a digit or sign) by a hostile number, so that inputs reach the
/// checks and the computations past the readers; otherwise libFuzzer's own mutation. For
/// LLVMFuzzerCustomMutator.
size_t mutateNumbers(uint8_t* data, size_t size, size_t maxSize, unsigned int seed);

inline std::string text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline bool numberChar(uint8_t c) {
  return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E' || c == 'x' ||
         (c >= 'a' && c <= 'f') || c == 'p';
}

}  // namespace gaitapp::fuzz

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t maxSize);

inline size_t gaitapp::fuzz::mutateNumbers(uint8_t* data, size_t size, size_t maxSize, unsigned int seed) {
  std::minstd_rand rng(seed);
  if (rng() % 2 == 0 || size == 0) return LLVMFuzzerMutate(data, size, maxSize);
  // Numbers: a digit (or a sign before one) not inside a word.
  std::vector<std::pair<size_t, size_t>> numbers;
  for (size_t i = 0; i < size;) {
    const bool start = (data[i] >= '0' && data[i] <= '9') ||
                       ((data[i] == '-' || data[i] == '+') && i + 1 < size && data[i + 1] >= '0' && data[i + 1] <= '9');
    const bool wordBefore = i > 0 && (std::isalnum(data[i - 1]) || data[i - 1] == '_');
    if (!start || wordBefore) {
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j < size && numberChar(data[j])) ++j;
    numbers.push_back({i, j});
    i = j;
  }
  if (numbers.empty()) return LLVMFuzzerMutate(data, size, maxSize);
  const auto [b, e] = numbers[rng() % numbers.size()];
  const char* repl = kHostileNumbers[rng() % (sizeof kHostileNumbers / sizeof kHostileNumbers[0])];
  const size_t n = std::strlen(repl);
  if (size - (e - b) + n > maxSize) return LLVMFuzzerMutate(data, size, maxSize);
  std::memmove(data + b + n, data + e, size - e);
  std::memcpy(data + b, repl, n);
  return size - (e - b) + n;
}
