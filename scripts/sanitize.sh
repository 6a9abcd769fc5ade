#!/usr/bin/env bash
# The sanitizer suite: builds gaitapp and its whole test suite with gcc, AddressSanitizer and
# UndefinedBehaviorSanitizer (-DGAITAPP_SANITIZE=ON) in build-san/ and runs ctest there.
# Debian's libraries (Simbody, Ipopt, ...) stay uninstrumented. Any ASan or UBSan report fails
# the test it occurs in; leaks are checked at exit with the suppressions in tests/fuzz/lsan.supp.
# Usage: scripts/sanitize.sh [ctest arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
cmake -S . -B build-san -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAITAPP_SANITIZE=ON -DGAITAPP_BUILD_BENCH=OFF >/dev/null
cmake --build build-san -j"$(nproc)"
echo "sanitizer build: $((SECONDS - start)) s"
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
start=$SECONDS
ctest --test-dir build-san --output-on-failure -j"$(nproc)" --timeout 1200 "$@"
echo "sanitizer tests: $((SECONDS - start)) s"
