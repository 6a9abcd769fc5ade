#!/usr/bin/env bash
# `cmake --install` gives a working gaitapp anywhere: install into a temporary prefix, move
# the prefix (the bundled data is found from libgaitapp_core.so's folder, not from a path
# fixed at build time), then run the installed GMED example (the README's main job, report
# included) from an unrelated folder. The study names no model: the bundled one must come
# from <prefix>/share/gaitapp. Its gait and optimization must equal the build tree's run of
# the same study (REFERENCE_DIR, the gmed_report fixture), which used the same libraries.
# usage: installed_gmed_study.sh BUILD_DIR [REFERENCE_DIR]
set -euo pipefail
build=$1 reference=${2:-}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/gaitapp_install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
step() { echo "--- $*"; }

step "install into $tmp/staged, then move it to $tmp/prefix"
cmake --install "$build" --prefix "$tmp/staged" >"$tmp/install.log"
mv "$tmp/staged" "$tmp/prefix"
prefix=$tmp/prefix
for f in bin/gaitapp share/gaitapp/models/osim/komura2004_29dof86.osim \
         share/gaitapp/examples/gmed_weakness/study.xml share/gaitapp/examples/normal_gait/study.xml \
         share/man/man1/gaitapp.1 share/doc/gaitapp/LICENSE; do
  test -f "$prefix/$f" || { echo "not installed: $f"; exit 1; }
done

step "the installed GMED study from an unrelated folder"
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
"$prefix/bin/gaitapp" --version | grep -q "^gaitapp [0-9]"
study=$prefix/share/gaitapp/examples/gmed_weakness/study.xml
env -u GAITAPP_PLUGIN_PATH "$prefix/bin/gaitapp" "$study" --out result --threads 2 >"$tmp/run.log" 2>&1 ||
  { cat "$tmp/run.log"; exit 1; }
for f in summary.json optimization.sto normal/muscle_forces.sto pathological/muscle_forces.sto \
         report/index.html report/gait.mp4; do
  test -s "result/$f" || { echo "not written: result/$f"; ls -R result; exit 1; }
done

step "bundled model from the prefix; same gait as the build tree's run"
python3 - "$prefix" result/summary.json "$reference" <<'PY'
import json, os, sys
prefix, summary, reference = sys.argv[1:4]
s = json.load(open(summary))
want = os.path.join(prefix, "share/gaitapp/models/osim/komura2004_29dof86.osim")
if s["model"] != want:
    sys.exit(f"model read from {s['model']}, expected the installed {want}")
def timeless(v):  # wall_s is the one volatile number of a section (tools/update_golden.py)
    return {k: timeless(x) for k, x in v.items() if k != "wall_s"} if isinstance(v, dict) else v
if reference:
    r = json.load(open(os.path.join(reference, "summary.json")))
    for key in ("normal", "pathological", "optimization"):
        if timeless(s[key]) != timeless(r[key]):
            sys.exit(f"summary /{key} differs from the build tree's run in {reference}")
    print("installed run equals the build tree's:", s["optimization"].get("iterations"), "iterations")
PY
echo "installed gaitapp: OK"
