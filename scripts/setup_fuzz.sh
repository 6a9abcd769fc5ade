#!/usr/bin/env bash
# Installs clang and its runtime (libFuzzer, ASan, UBSan) from Debian 12 for scripts/fuzz.sh,
# and clang's OpenMP (SUNDIALSConfig.cmake requires OpenMP::OpenMP_C for every compiler).
# Separate from scripts/setup.sh: the normal build uses gcc and needs none of this.
set -euo pipefail
# The fuzz build's compiler and sanitizer runtime, installed by the one set-up script.
exec bash "$(dirname "$0")/setup.sh" clang-14 libclang-rt-14-dev libomp-14-dev
