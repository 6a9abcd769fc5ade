#!/usr/bin/env bash
# Refreshes the README's frame (docs/images/gmed_weakness_frame.png) from the report of the
# default study (examples/gmed_weakness, the README's main command): the report's poster
# frame, copied as is. Usage: tools/update_readme_frame.sh [OUT_DIR]
#   OUT_DIR: an existing output folder of that study (with report/poster.png); without it
#   the study is run into a temporary folder with build/app/gaitapp.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-}"
if [[ -z "$out" ]]; then
  out="$(mktemp -d)"
  trap 'rm -rf "$out"' EXIT
  build/app/gaitapp examples/gmed_weakness/study.xml --out "$out" --threads 2
fi
cp "$out/report/poster.png" docs/images/gmed_weakness_frame.png
echo "docs/images/gmed_weakness_frame.png <- $out/report/poster.png"
