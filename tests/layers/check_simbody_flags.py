#!/usr/bin/env python3
"""Every compiled file that includes a Simbody header is compiled with NDEBUG undefined.

Debian's libSimTKcommon is built without NDEBUG, and SimTKcommon/internal/StateImpl.h lays
out CacheEntryInfo differently with it (CMakeLists.txt, gaitapp_simbody). The build type's
flags may define NDEBUG (CMake's Release does); the -UNDEBUG of gaitapp_simbody must come
after it. For each object of the Ninja build: its header dependencies (`ninja -t deps`, from
the last build) and its command (`ninja -t compdb`); the last -DNDEBUG / -UNDEBUG on a command
whose file includes a Simbody header must be -UNDEBUG.

usage: check_simbody_flags.py BUILD_DIR
"""
import json
import shlex
import subprocess
import sys

build = sys.argv[1]
deps_text = subprocess.run(["ninja", "-C", build, "-t", "deps"], check=True, capture_output=True,
                           text=True).stdout
simbody_objects = set()
obj = None
for line in deps_text.splitlines():
    if line and not line[0].isspace():
        obj = line.split(":", 1)[0]
    elif obj and "/simbody/" in line:
        simbody_objects.add(obj)

compdb = json.loads(subprocess.run(["ninja", "-C", build, "-t", "compdb"], check=True,
                                   capture_output=True, text=True).stdout)
checked, bad, ndebug_elsewhere = 0, [], 0
for entry in compdb:
    out = entry.get("output", "")
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    last = None
    for a in args:
        if a == "-DNDEBUG" or a.startswith("-DNDEBUG="):
            last = "define"
        elif a == "-UNDEBUG":
            last = "undefine"
    if out in simbody_objects:
        checked += 1
        if last == "define":
            bad.append(out)
    elif last == "define":
        ndebug_elsewhere += 1

if bad:
    print(f"{len(bad)} of {checked} files that include Simbody headers are compiled with NDEBUG:")
    for b in bad[:20]:
        print("  " + b)
    sys.exit(1)
# The build must have been made (deps are known) for the check to mean anything.
if checked < 50:
    sys.exit(f"only {checked} objects with Simbody headers in {build}'s deps: build it first")
print(f"{checked} files include Simbody headers, all compiled without NDEBUG; "
      f"{ndebug_elsewhere} other files compiled with NDEBUG")
