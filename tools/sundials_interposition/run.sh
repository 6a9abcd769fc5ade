#!/usr/bin/env bash
# Reduced reproducer of the CVODE crash of docs/errors.md ("Sanitizer suite"): the same CVODE
# code in a shared library linked (a) against the shared libsundials_cvode and (b) with the
# static archive and --exclude-libs (what core/CMakeLists.txt does), each loaded by a program
# that loads libSimTKmath first. Expected: (a) SEGV (exit 139), (b) y(1) = exp(-1).
set -u
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
here=$(cd "$(dirname "$0")" && pwd)
gcc -fPIC -shared -o "$tmp/libshared.so" "$here/cvode_decay.c" -lsundials_cvode
gcc -fPIC -shared -o "$tmp/libstatic.so" "$here/cvode_decay.c" /usr/lib/x86_64-linux-gnu/libsundials_cvode.a -lm \
  -Wl,--exclude-libs,libsundials_cvode.a
for v in shared static; do
  gcc "$here/main.c" -o "$tmp/m_$v" -L"$tmp" -Wl,--no-as-needed -lSimTKmath -l$v -Wl,-rpath,"$tmp"
  "$tmp/m_$v"; echo "$v: exit $?"
done
