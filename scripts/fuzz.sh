#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang + ASan + UBSan) in build-fuzz/ and runs each
# for N seconds (default 60), one at a time, starting from the committed seed corpus.
# New interesting inputs go to build-fuzz/corpus/<target>/ (not committed); crashes are
# written to build-fuzz/crashes/. Usage: scripts/fuzz.sh [seconds] [target...]
# GAITAPP_FUZZ_RUNS=N also stops each target after N executions (the long run: 1000000).
# The mutation seed is fixed (GAITAPP_FUZZ_SEED, default 1) so that the smoke run of CI walks
# the same inputs as the proof run before it (a slower machine walks a prefix of them); an
# exploratory run sets another seed (GAITAPP_FUZZ_SEED=0: libFuzzer picks one).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET="${1:-60}"
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(fuzz_storage fuzz_actuator_set fuzz_external_loads fuzz_osim fuzz_study fuzz_sweep)
CLANG="${CLANG:-$(command -v clang-14 || command -v clang)}"
CLANGXX="${CLANGXX:-$(command -v clang++-14 || command -v clang++)}"
[ -n "$CLANG" ] && [ -n "$CLANGXX" ] || { echo "clang not found: run scripts/setup_fuzz.sh" >&2; exit 2; }

cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_COMPILER="$CLANG" -DCMAKE_CXX_COMPILER="$CLANGXX" \
  -DGAITAPP_FUZZ=ON -DGAITAPP_BUILD_TESTS=OFF -DGAITAPP_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j2 --target "${TARGETS[@]}"

mkdir -p build-fuzz/crashes
# Leak checking is on; tests/fuzz/lsan.supp names the few third-party allocations that are
# never freed by design (each documented there).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
status=0
for t in "${TARGETS[@]}"; do
  mkdir -p "build-fuzz/corpus/$t"
  echo "== $t: ${SECONDS_PER_TARGET}s"
  "build-fuzz/tests/fuzz/$t" "build-fuzz/corpus/$t" "tests/fuzz/corpus/$t" \
    -max_total_time="$SECONDS_PER_TARGET" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
    -seed="${GAITAPP_FUZZ_SEED:-1}" ${GAITAPP_FUZZ_RUNS:+-runs="$GAITAPP_FUZZ_RUNS"} \
    -artifact_prefix="build-fuzz/crashes/$t-" -print_final_stats=1 >"build-fuzz/$t.log" 2>&1 || status=1
  # The cause of a finding (the abort's message, a sanitizer report) comes first in the log;
  # the stack and libFuzzer's statistics after it.
  grep -m 5 -E "fuzz finding|ERROR: |runtime error|terminate called|what\(\)" "build-fuzz/$t.log" || true
  tail -n 12 "build-fuzz/$t.log"
done
exit $status
