#!/usr/bin/env python3
"""Regenerates the golden gaits (tests/data/golden/<case>/, checked by
tests/app/golden_gait_test.cpp) and prints what moved against the files it replaces.

    python3 tools/update_golden.py [--gaitapp build/app/gaitapp] [--check] [--case NAME]

The cases are tests/data/golden/cases.tsv: a study, an optional text edit (e.g. fewer optimizer
iterations) and a thread count. For each case the study runs with --no-report into a temporary
folder; every .sto/.mot table and summary.json are copied into the case's folder. The diff
gives, per file, the largest change of each column that moved (and where), and every summary
field that changed. --check prints the diff and writes nothing (exit 1 if anything moved). A
change meant to move the gait runs this in the same commit and puts the diff in its message."""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GOLDEN = os.path.join(ROOT, "tests", "data", "golden")
VOLATILE_KEYS = {"wall_s", "git_revision", "gaitapp_version"}
VOLATILE_COLUMNS = {"elapsed_s"}


def read_cases():
    cases = []
    with open(os.path.join(GOLDEN, "cases.tsv")) as f:
        for line in f:
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            name, study, edit, threads = line.split("\t")
            frm, to = (edit.split("=>", 1) if edit != "-" else (None, None))
            cases.append(dict(name=name, study=study, frm=frm, to=to, threads=threads))
    return cases


def read_table(path):
    """(labels, rows) of an OpenSim .sto/.mot: labels include the first column."""
    with open(path) as f:
        lines = f.read().splitlines()
    end = lines.index("endheader")
    labels = lines[end + 1].split("\t")
    rows = [[float(x) for x in ln.split("\t")] for ln in lines[end + 2:] if ln.strip()]
    return labels, rows


def diff_table(rel, old, new, out):
    ol, orows = read_table(old)
    nl, nrows = read_table(new)
    if ol != nl or len(orows) != len(nrows):
        out.append(f"  {rel}: shape changed ({len(ol)} x {len(orows)} -> {len(nl)} x {len(nrows)})")
        return
    moved = []
    for c in range(1, len(nl)):
        if nl[c] in VOLATILE_COLUMNS:
            continue
        worst, at, peak = 0.0, 0, 0.0
        for r in range(len(nrows)):
            d = abs(nrows[r][c] - orows[r][c]) if not (math.isnan(nrows[r][c]) or math.isnan(orows[r][c])) else math.inf
            peak = max(peak, abs(orows[r][c]))
            if d > worst:
                worst, at = d, r
        if worst > 0:
            moved.append((worst / max(peak, 1e-12), worst, nl[c], nrows[at][0], orows[at][c], nrows[at][c]))
    if not moved:
        return
    moved.sort(reverse=True)
    out.append(f"  {rel}: {len(moved)} of {len(nl) - 1} columns moved; largest (relative to the column's peak):")
    for rel_d, d, label, t, a, b in moved[:8]:
        out.append(f"    {label:28s} max |change| {d:.4g} at t {t:.3f} ({a:.6g} -> {b:.6g}, {100 * rel_d:.3g} % of peak)")


def flatten(j, path=""):
    if isinstance(j, dict):
        for k, v in j.items():
            if k not in VOLATILE_KEYS:
                yield from flatten(v, f"{path}/{k}")
    elif isinstance(j, list):
        for i, v in enumerate(j):
            yield from flatten(v, f"{path}/{i}")
    else:
        yield path, j


def diff_summary(old, new, out):
    with open(old) as f:
        a = dict(flatten(json.load(f)))
    with open(new) as f:
        b = dict(flatten(json.load(f)))
    for k in sorted(set(a) | set(b)):
        if k == "/model":
            continue
        va, vb = a.get(k, "(absent)"), b.get(k, "(absent)")
        same = va == vb
        if isinstance(va, float) and isinstance(vb, float):
            same = abs(va - vb) <= 1e-12 * max(1.0, abs(va))
        if not same:
            out.append(f"    summary {k}: {va} -> {vb}")


def tables(folder):
    for d, _, files in os.walk(folder):
        for f in sorted(files):
            if f.endswith((".sto", ".mot")):
                yield os.path.relpath(os.path.join(d, f), folder)


def run_case(case, gaitapp, tmp):
    study = os.path.join(ROOT, case["study"])
    if case["frm"] is not None:
        with open(study) as f:
            text = f.read()
        if case["frm"] not in text:
            sys.exit(f"update_golden: {case['study']} no longer contains {case['frm']!r} (tests/data/golden/cases.tsv)")
        study = os.path.join(tmp, case["name"] + ".xml")
        with open(study, "w") as f:
            f.write(text.replace(case["frm"], case["to"], 1))
    out = os.path.join(tmp, case["name"])
    r = subprocess.run([gaitapp, study, "--out", out, "--no-report", "--threads", case["threads"]],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"update_golden: {case['name']} failed (exit {r.returncode}): {r.stderr.strip()}")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gaitapp", default=os.path.join(ROOT, "build", "app", "gaitapp"))
    ap.add_argument("--check", action="store_true", help="print the diff only; exit 1 if anything moved")
    ap.add_argument("--case", help="only this case")
    args = ap.parse_args()
    moved_any = False
    with tempfile.TemporaryDirectory() as tmp:
        for case in read_cases():
            if args.case and case["name"] != args.case:
                continue
            out = run_case(case, args.gaitapp, tmp)
            dest = os.path.join(GOLDEN, case["name"])
            lines = []
            if os.path.isdir(dest):
                old, new = set(tables(dest)), set(tables(out))
                for rel in sorted(old - new):
                    lines.append(f"  {rel}: no longer written")
                for rel in sorted(new - old):
                    lines.append(f"  {rel}: new")
                for rel in sorted(old & new):
                    diff_table(rel, os.path.join(dest, rel), os.path.join(out, rel), lines)
                diff_summary(os.path.join(dest, "summary.json"), os.path.join(out, "summary.json"), lines)
            else:
                lines.append("  (new case)")
            moved_any = moved_any or bool(lines)
            print(f"{case['name']}: " + ("unchanged" if not lines else "moved"))
            print("\n".join(lines))
            if args.check:
                continue
            shutil.rmtree(dest, ignore_errors=True)
            for rel in tables(out):
                os.makedirs(os.path.dirname(os.path.join(dest, rel)), exist_ok=True)
                shutil.copyfile(os.path.join(out, rel), os.path.join(dest, rel))
            shutil.copyfile(os.path.join(out, "summary.json"), os.path.join(dest, "summary.json"))
    if args.check and moved_any:
        sys.exit(1)


if __name__ == "__main__":
    main()
