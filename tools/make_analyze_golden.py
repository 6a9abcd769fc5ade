#!/usr/bin/env python3
"""Golden files for `gaitapp run-tool` AnalyzeTool: OpenSim 4.6 (the oracle, Python bindings)
runs a reduced copy of subject01's analyze setup and its outputs are copied to
tests/data/analyze_tool/ (tests/core/setup/muscle_analysis_test.cpp compares gaitapp's files
with them, column by column).

The reduced setup (0.6-0.7 s, 7 frames) has Kinematics (q, u and the forward-dynamics dudt),
MuscleAnalysis (8 muscles, 3 moment-arm coordinates, compute_moments) and StaticOptimization
(its controls .xml, trimmed to three actuators: the activations themselves are compared
with OpenSim's on the whole trial), with
solve_for_equilibrium_for_auxiliary_states true; a second one runs Kinematics and
MuscleAnalysis without equilibrium (fibers at default_fiber_length; the files it drives kept).

    python3 tools/make_analyze_golden.py [--shared ../shared] [--out tests/data/analyze_tool]
"""
import argparse
import os
import re
import shutil
import tempfile

import opensim as osim

MUSCLES = "glut_med1_r semimem_r rect_fem_r vas_int_r med_gas_r soleus_r tib_ant_r psoas_l"
COORDS = "hip_flexion_r knee_angle_r ankle_angle_l"
DEFAULT_FIBER_FILES = ("_FiberLength.sto", "_TendonForce.sto", "_FiberVelocity.sto", "_FiberActivePower.sto",
                       "_Kinematics_dudt.sto")


def reduced(setup, results, equilibrate, with_so):
    s = setup.replace("<results_directory>analyze_out", "<results_directory>" + results)
    s = s.replace("<final_time>1.8", "<final_time>0.7").replace("<end_time>1.8", "<end_time>0.7")
    s = re.sub(r"<muscle_list>.*?</muscle_list>", "<muscle_list>" + MUSCLES + "</muscle_list>", s)
    s = re.sub(r"<moment_arm_coordinate_list>.*?</moment_arm_coordinate_list>",
               "<moment_arm_coordinate_list>" + COORDS + "</moment_arm_coordinate_list>", s)
    s = s.replace("<solve_for_equilibrium_for_auxiliary_states>true",
                  "<solve_for_equilibrium_for_auxiliary_states>" + ("true" if equilibrate else "false"))
    if not with_so:
        s = re.sub(r"<StaticOptimization name.*?</StaticOptimization>", "", s, flags=re.S)
    return s


def trim_static_optimization(dest):
    """SO's activations are checked on the whole trial (../shared); here only the controls
    file's layout matters: its first two and its last ControlLinear, OpenSim's text kept."""
    for f in os.listdir(dest):
        if f.endswith(("_StaticOptimization_activation.sto", "_StaticOptimization_force.sto")):
            os.remove(os.path.join(dest, f))
        if f.endswith("_StaticOptimization_controls.xml"):
            path = os.path.join(dest, f)
            text = open(path).read()
            blocks = list(re.finditer(r"\t\t\t<ControlLinear name=.*?</ControlLinear>\n", text, flags=re.S))
            keep = blocks[:2] + blocks[-1:]
            body = "".join(b.group(0) for b in keep)
            text = text[:blocks[0].start()] + body + text[blocks[-1].end():]
            open(path, "w").write(text)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("--shared", default=os.path.join(here, "..", "..", "shared"))
    ap.add_argument("--out", default=os.path.join(here, "..", "tests", "data", "analyze_tool"))
    args = ap.parse_args()
    ref = os.path.join(args.shared, "reference", "opensim46")
    trial = os.path.join(ref, "subject01_walk1")
    work = tempfile.mkdtemp(prefix="analyze_golden_")
    for f in os.listdir(trial):
        if f.endswith(".xml") or f in ("subject01_walk1_ik.mot", "subject01_walk1_grf.mot"):
            shutil.copy(os.path.join(trial, f), work)
    shutil.copy(os.path.join(ref, "models", "subject01_simbody_adjusted.osim"), work)
    setup = open(os.path.join(work, "subject01_walk1_analyze_setup.xml")).read()
    os.makedirs(args.out, exist_ok=True)
    for name, results, eq, so in (("analyze_equilibrium.xml", "eq", True, True),
                                  ("analyze_default_fibers.xml", "default", False, False)):
        text = reduced(setup, results, eq, so)
        with open(os.path.join(work, name), "w") as f:
            f.write(text)
        with open(os.path.join(args.out, name), "w") as f:
            f.write(text)
        cwd = os.getcwd()
        os.chdir(work)
        osim.AnalyzeTool(name).run()
        os.chdir(cwd)
        dest = os.path.join(args.out, results)
        shutil.rmtree(dest, ignore_errors=True)
        shutil.copytree(os.path.join(work, results), dest)
        if so:
            trim_static_optimization(dest)
        else:  # without equilibrium: the files the fiber length drives
            for f in os.listdir(dest):
                if not f.endswith(DEFAULT_FIBER_FILES):
                    os.remove(os.path.join(dest, f))
    print("OpenSim", osim.GetVersion(), "->", args.out)


if __name__ == "__main__":
    main()
