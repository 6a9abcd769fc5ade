#!/usr/bin/env python3
"""Golden data for the dynamic consistency of what gaitapp writes (issue 17, criterion 5).

Development oracle only (OpenSim 4.6 Python bindings); the output is committed under
tests/data/gait_id/ so that the C++ tests need nothing outside the repository.

  python3 tools/opensim_id_golden.py [build_dir] [out_dir]

Runs the examples' studies with build_dir/app/gaitapp (examples/normal_gait, and the normal
and weak-GMED gaits of examples/gmed_weakness), then for each gait folder runs OpenSim's own
InverseDynamicsTool on the written motion.mot with the written external_loads.xml + grf.mot
(no low-pass filter: OpenSim then fits its quintic GCV spline through the coordinates and
differentiates it, as `gaitapp id` does; muscles excluded). Stores per gait, in
out_dir/<name>/: the inputs (motion.mot, grf.mot, external_loads.xml), gaitapp's own
joint_torques.sto and summary numbers, and OpenSim's result opensim_id.sto. Prints the pelvis
residuals and the driven coordinates' RMS difference / peak, the numbers the test
(tests/core/gait/gait_consistency_test.cpp) holds to the bounds.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import opensim as osim

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "tests", "data", "gait_id")
MODEL = os.path.join(ROOT, "models", "osim", "komura2004_29dof86.osim")
# (golden name, study, gait folder inside the study's output)
GAITS = [("normal_gait", "examples/normal_gait/study.xml", "normal"),
         ("gmed_weakness_normal", "examples/gmed_weakness/study.xml", "normal"),
         ("gmed_weakness_pathological", "examples/gmed_weakness/study.xml", "pathological")]
INPUTS = ["motion.mot", "grf.mot", "external_loads.xml", "joint_torques.sto"]


def read_sto(path):
    lines = open(path).read().splitlines()
    i = lines.index("endheader")
    labels = lines[i + 1].split("\t")
    data = np.array([[float(x) for x in l.split()] for l in lines[i + 2:] if l.strip()])
    return labels, data


def opensim_id(folder, out_sto):
    model = osim.Model(MODEL)
    model.initSystem()
    tool = osim.InverseDynamicsTool()
    tool.setModel(model)
    tool.setCoordinatesFileName(os.path.join(folder, "motion.mot"))
    tool.setExternalLoadsFileName(os.path.join(folder, "external_loads.xml"))
    tool.setLowpassCutoffFrequency(-1)
    labels, data = read_sto(os.path.join(folder, "motion.mot"))
    tool.setStartTime(data[0, 0])
    tool.setEndTime(data[-1, 0])
    excluded = osim.ArrayStr()
    excluded.append("Muscles")
    tool.setExcludedForces(excluded)
    tool.setResultsDir(os.path.dirname(out_sto))
    tool.setOutputGenForceFileName(os.path.basename(out_sto))
    if not tool.run():
        raise RuntimeError("InverseDynamicsTool failed on " + folder)


def compare(folder, driven):
    la, a = read_sto(os.path.join(folder, "opensim_id.sto"))
    lb, b = read_sto(os.path.join(folder, "joint_torques.sto"))
    ib = {l: k for k, l in enumerate(lb)}
    out = {"pelvis_moment": 0.0, "pelvis_force": 0.0, "driven_rms_over_peak": {}}
    for k, l in enumerate(la):
        if l.startswith("pelvis"):
            key = "pelvis_moment" if l.endswith("_moment") else "pelvis_force"
            out[key] = max(out[key], float(abs(a[:, k]).max()))
    for c in driven:
        l = c + "_moment"
        x, y = a[:, la.index(l)], b[:, ib[l]]
        out["driven_rms_over_peak"][c] = float(np.sqrt(((x - y) ** 2).mean()) / abs(y).max())
    return out


def main():
    gaitapp = os.path.join(BUILD, "app", "gaitapp")
    os.makedirs(OUT, exist_ok=True)
    summary = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, study, gait in GAITS:
            run = os.path.join(tmp, os.path.basename(os.path.dirname(study)))
            if not os.path.isdir(run):  # each study runs once
                subprocess.run([gaitapp, os.path.join(ROOT, study), "--out", run, "--no-report"], check=True,
                               stdout=subprocess.DEVNULL)
            src = os.path.join(run, gait)
            dst = os.path.join(OUT, name)
            os.makedirs(dst, exist_ok=True)
            for f in INPUTS:
                shutil.copy(os.path.join(src, f), os.path.join(dst, f))
            opensim_id(dst, os.path.join(dst, "opensim_id.sto"))
            s = json.load(open(os.path.join(run, "summary.json")))
            driven = [l[len("reserve_"):] for l in read_sto(os.path.join(dst, "joint_torques.sto"))[0]
                      if l.startswith("reserve_")]
            summary[name] = compare(dst, driven)
            g = s.get(gait, {})
            summary[name]["gaitapp_pelvis_moment"] = g.get("max_pelvis_residual_moment_nm")
            summary[name]["gaitapp_pelvis_force"] = g.get("max_pelvis_residual_force_n")
            r = summary[name]
            print("%-22s OpenSim pelvis residual %.3f N m, %.3f N; driven torques RMS/peak max %.4f (%s)" %
                  (name, r["pelvis_moment"], r["pelvis_force"], max(r["driven_rms_over_peak"].values()),
                   max(r["driven_rms_over_peak"], key=r["driven_rms_over_peak"].get)))
    with open(os.path.join(OUT, "README.md"), "w") as f:
        f.write("# Dynamic consistency golden data (issue 17, criterion 5)\n\n"
                "Written by `python3 tools/opensim_id_golden.py` (OpenSim %s): per gait the written\n"
                "motion.mot, grf.mot, external_loads.xml and joint_torques.sto of gaitapp, and OpenSim's\n"
                "InverseDynamicsTool result on them (opensim_id.sto, no low-pass filter, muscles excluded).\n"
                "Used by tests/core/gait/gait_consistency_test.cpp. Numbers at generation:\n\n```\n%s\n```\n"
                % (osim.GetVersion(), json.dumps(summary, indent=1, sort_keys=True)))


if __name__ == "__main__":
    main()
