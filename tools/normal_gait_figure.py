#!/usr/bin/env python3
"""The normal gait beside subject01's measured walk for docs/results.md (issue 17, criterion 7).

    python3 tools/normal_gait_figure.py [--gaitapp build/app/gaitapp] [--study examples/normal_gait/study.xml]
                                        [--shared ../shared] [--out out/normal_gait]
                                        [--figure docs/images/normal_gait_vs_subject01.png] [--no-run]

Runs the study (--no-report; --no-run: uses the results already in --out), then
`gaitapp compare OUT/normal` against subject01's walk (OpenSim's IK motion and ground forces,
its scaled model for the angular momentum) and Perry's EMG timing, all read from ../shared at
run time. Writes the figure (hip flexion, knee, ankle and pelvis list / tilt / rotation over
one cycle, right heel strike to right heel strike, gaitapp solid, subject01 dashed; and the
same as .svg), OUT/normal_cycle_curves.tsv, OUT/criteria.md (the criteria table as markdown,
for docs/results.md) and OUT/criteria.json, and prints the table."""
import argparse
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gaitapp", default=os.path.join(ROOT, "build", "app", "gaitapp"))
    ap.add_argument("--study", default=os.path.join(ROOT, "examples", "normal_gait", "study.xml"))
    ap.add_argument("--shared", default=os.path.join(os.path.dirname(ROOT), "shared"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "normal_gait"))
    ap.add_argument("--figure", default=os.path.join(ROOT, "docs", "images", "normal_gait_vs_subject01.png"))
    ap.add_argument("--no-run", action="store_true", help="use the results already in --out")
    a = ap.parse_args()
    ref = os.path.join(a.shared, "reference")
    walk = os.path.join(ref, "opensim46", "subject01_walk1")
    inputs = {
        "--reference": os.path.join(walk, "subject01_walk1_ik.mot"),
        "--reference-loads": os.path.join(walk, "subject01_walk1_grf.xml"),
        "--reference-model": os.path.join(ref, "opensim46", "models", "subject01_simbody_adjusted.osim"),
        "--emg": os.path.join(ref, "perry_emg_timing.tsv"),
    }
    for opt, path in inputs.items():
        if not os.path.exists(path):
            sys.exit(f"normal_gait_figure: {path} ({opt}) is absent: the reference data live in ../shared")
    if not a.no_run:
        subprocess.run([a.gaitapp, a.study, "--out", a.out, "--no-report"], check=True)
    args = [a.gaitapp, "compare", os.path.join(a.out, "normal"), "--markdown",
            "--curves", os.path.join(a.out, "normal_cycle_curves.tsv"), "--figure", a.figure,
            "--json", os.path.join(a.out, "criteria.json")]
    for opt, path in inputs.items():
        args += [opt, path]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    print(out, end="")
    table = out[out.index("| criterion |"):]
    table = "\n".join(line for line in table.splitlines() if line.startswith("|")) + "\n"
    with open(os.path.join(a.out, "criteria.md"), "w") as f:
        f.write(table)
    print(f"wrote {os.path.join(a.out, 'criteria.md')}")


if __name__ == "__main__":
    main()
