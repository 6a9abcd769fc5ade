#!/usr/bin/env bash
# Installs dependencies (idempotent), builds everything and runs the whole test suite, then
# the robustness stages of docs/errors.md:
#  * fuzz smoke: every libFuzzer target for GAITAPP_FUZZ_SECONDS (default 30) s, clang-14
#    ASan + UBSan + LSan (scripts/fuzz.sh); GAITAPP_FUZZ_SECONDS=0 skips it;
#  * sanitizer suite: the whole ctest suite built with gcc ASan + UBSan (scripts/sanitize.sh),
#    when GAITAPP_SANITIZE_TESTS=1 (about 20 min of build on 2 idle cores, 71 min measured
#    on a loaded machine, plus 11 min of tests; docs/errors.md "Sanitizer suite").
# Any failure in any stage fails the script. CI (.ci/run) runs exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
FUZZ_SECONDS="${GAITAPP_FUZZ_SECONDS:-30}"
stage() { echo "=== $* ($(date +%T), ${SECONDS}s)"; }

stage "setup"
bash scripts/setup.sh
[ "$FUZZ_SECONDS" != 0 ] && bash scripts/setup_fuzz.sh  # clang-14 and its runtimes

# A compiler cache, when the machine has one: the build dirs' paths are taken relative to
# this tree (CCACHE_BASEDIR), so a fresh clone at another path reuses what was compiled.
if command -v ccache >/dev/null 2>&1; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR="$PWD"
fi

stage "build and test"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"

if [ "$FUZZ_SECONDS" != 0 ]; then
  stage "fuzz smoke, ${FUZZ_SECONDS}s per target"
  bash scripts/fuzz.sh "$FUZZ_SECONDS"
fi

if [ "${GAITAPP_SANITIZE_TESTS:-0}" = 1 ]; then
  stage "sanitizer suite"
  bash scripts/sanitize.sh
fi
stage "all stages passed"
