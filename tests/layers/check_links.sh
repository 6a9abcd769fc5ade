#!/bin/bash
# The layer rule of docs/architecture.md: the lower library (libgaitapp_core.so) and the
# gaitapp executable load no GL, libav, PLplot, FreeType or MPI library, directly or through
# their dependencies (ldd lists the whole load closure); the report library does link the
# render stack (a check that the pattern finds what it should). Fails naming the offender.
# The gaitapp launcher itself loads no gaitapp library (app/main.cpp). Neither the core nor the
# commands library loads Ipopt or MUMPS (libgaitapp_optimize.so, loaded by the first
# optimizeGait call). The launcher defines no dynamic symbol (it loads the commands with
# RTLD_DEEPBIND).
# usage: check_links.sh CORE_LIB COMMANDS_LIB REPORT_LIB GAITAPP_EXE
set -u
heavy='lib(OSMesa|GL|GLX|EGL|LLVM|avcodec|avformat|avutil|swscale|plplot|freetype|png16|mpi|open-pal|open-rte|pmix)[.-]'
status=0
for f in "$1" "$2"; do
  bad=$(ldd "$f" | grep -E "$heavy")
  if [ -n "$bad" ]; then
    echo "FAIL: $f loads heavy libraries:"
    echo "$bad"
    status=1
  else
    echo "ok: $f loads $(ldd "$f" | wc -l) libraries, none of GL/libav/PLplot/FreeType/MPI"
  fi
done
for f in "$1" "$2"; do
  if ldd "$f" | grep -qE "lib(ipopt|dmumps)"; then
    echo "FAIL: $f loads the optimizer's libraries (Ipopt, MUMPS):"
    ldd "$f" | grep -E "lib(ipopt|dmumps)"
    status=1
  else
    echo "ok: $f loads no Ipopt or MUMPS"
  fi
done
for lib in OSMesa avcodec plplot freetype; do
  if ! ldd "$3" | grep -qE "lib$lib[.-]"; then
    echo "FAIL: $3 does not load lib$lib (the check's pattern is stale)"
    status=1
  fi
done
if ldd "$4" | grep -q "libgaitapp"; then
  echo "FAIL: $4 links a gaitapp library (it must load them when a command runs):"
  ldd "$4" | grep "libgaitapp"
  status=1
else
  echo "ok: $4 loads $(ldd "$4" | wc -l) libraries, no gaitapp library"
fi
# app/main.cpp loads the commands with RTLD_DEEPBIND: a symbol the launcher defined (a copy
# relocation of stderr, say) would then have two instances. It must define none.
defined=$(nm -D --defined-only "$4" 2>/dev/null)
if [ -n "$defined" ]; then
  echo "FAIL: $4 defines dynamic symbols, which RTLD_DEEPBIND would duplicate in the commands:"
  echo "$defined"
  status=1
else
  echo "ok: $4 defines no dynamic symbol"
fi
exit $status
