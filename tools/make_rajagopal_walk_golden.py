#!/usr/bin/env python3
"""Golden inverse dynamics and static optimization of Rajagopal2016 on its walking trial
(issue 19, point 4).

Development oracle only (OpenSim 4.6 Python bindings). Reads, from
../shared/reference/opensim-models, models/Rajagopal2016.osim and data/rajagopal2016_walk/
(coordinates.mot: OpenSim IK, degrees; grf_walk.xml + grf_walk.mot). Runs over the whole trial
(0-2.37 s, 238 frames):

- InverseDynamicsTool: low-pass 6 Hz on the coordinates (OpenSim's pipeline: pad, 3rd-order
  zero-phase Butterworth, quintic GCV spline derivatives), muscles excluded;
- AnalyzeTool + StaticOptimization: low-pass 6 Hz, activation exponent 2, rigid tendon with the
  muscles' physiology (OpenSim's defaults), the model's own 17 CoordinateActuators plus the
  pelvis residuals of tests/data/rajagopal_walk/residual_actuators.xml (our file).

and keeps every STRIDE-th frame (40 of 238) of OpenSim's results in tests/data/rajagopal_walk/:
opensim_id.sto, opensim_so_activation.sto, opensim_so_force.sto. The inputs are not copied
(they stay in ../shared; the tests that use these files skip without it).

  python3 tools/make_rajagopal_walk_golden.py [shared_dir] [out_dir]
"""
import os
import shutil
import sys
import tempfile
import time

import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "shared")
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "tests", "data", "rajagopal_walk")
REF = os.path.join(SHARED, "reference", "opensim-models")
MODEL = os.path.join(REF, "models", "Rajagopal2016.osim")
TRIAL = os.path.join(REF, "data", "rajagopal2016_walk")
RESIDUALS = os.path.join(OUT, "residual_actuators.xml")
LOWPASS = 6.0
STRIDE = 6


def loads_xml(tmp):
    """grf_walk.xml with its datafile pointing at the trial's grf_walk.mot (the original names
    ../../ExpData/grf_walk.mot, a path of the opensim-models pipeline folder)."""
    loads = osim.ExternalLoads(os.path.join(TRIAL, "grf_walk.xml"), True)
    loads.setDataFileName(os.path.join(TRIAL, "grf_walk.mot"))
    path = os.path.join(tmp, "grf_walk.xml")
    loads.printToXML(path)
    return path


def subsample(src, dst, stride):
    """src's header and every stride-th data row, from row 0."""
    lines = open(src).read().splitlines()
    end = lines.index("endheader")
    rows = [l for l in lines[end + 2:] if l.strip()][::stride]
    head = [("nRows=%d" % len(rows)) if l.startswith("nRows=") else l for l in lines[:end + 2]]
    with open(dst, "w") as f:
        f.write("\n".join(head + rows) + "\n")
    return len(rows)


def run_id(tmp, loads, t0, t1):
    model = osim.Model(MODEL)
    model.initSystem()
    tool = osim.InverseDynamicsTool()
    tool.setModel(model)
    tool.setCoordinatesFileName(os.path.join(TRIAL, "coordinates.mot"))
    tool.setExternalLoadsFileName(loads)
    tool.setLowpassCutoffFrequency(LOWPASS)
    tool.setStartTime(t0)
    tool.setEndTime(t1)
    excluded = osim.ArrayStr()
    excluded.append("Muscles")
    tool.setExcludedForces(excluded)
    tool.setResultsDir(tmp)
    tool.setOutputGenForceFileName("id.sto")
    start = time.perf_counter()
    if not tool.run():
        raise RuntimeError("InverseDynamicsTool failed")
    return os.path.join(tmp, "id.sto"), time.perf_counter() - start


def run_so(tmp, loads, t0, t1):
    """AnalyzeTool from a setup file (as OpenSim's GUI runs it: the tool then loads the model,
    appends the residual ForceSet and reads the coordinates itself)."""
    tool = osim.AnalyzeTool()
    tool.setName("rajagopal_walk")
    tool.setModelFilename(MODEL)
    files = osim.ArrayStr()
    files.append(RESIDUALS)
    tool.setForceSetFiles(files)
    tool.setReplaceForceSet(False)
    tool.setCoordinatesFileName(os.path.join(TRIAL, "coordinates.mot"))
    tool.setExternalLoadsFileName(loads)
    tool.setLowpassCutoffFrequency(LOWPASS)
    tool.setInitialTime(t0)
    tool.setFinalTime(t1)
    tool.setResultsDir(tmp)
    so = osim.StaticOptimization()
    so.setStartTime(t0)
    so.setEndTime(t1)
    so.setUseModelForceSet(True)
    so.setActivationExponent(2)
    so.setUseMusclePhysiology(True)
    so.setConvergenceCriterion(1e-4)
    so.setMaxIterations(100)
    tool.getAnalysisSet().cloneAndAppend(so)
    setup = os.path.join(tmp, "so_setup.xml")
    tool.printToXML(setup)
    tool = osim.AnalyzeTool(setup)
    start = time.perf_counter()
    if not tool.run():
        raise RuntimeError("AnalyzeTool (StaticOptimization) failed")
    took = time.perf_counter() - start
    base = os.path.join(tmp, "rajagopal_walk_StaticOptimization_")
    return base + "activation.sto", base + "force.sto", took


def main():
    os.makedirs(OUT, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        loads = loads_xml(tmp)
        t0, t1 = 0.0, 2.37
        id_sto, id_s = run_id(tmp, loads, t0, t1)
        n = subsample(id_sto, os.path.join(OUT, "opensim_id.sto"), STRIDE)
        print("InverseDynamicsTool %.2f s; kept %d frames" % (id_s, n))
        act, force, so_s = run_so(tmp, loads, t0, t1)
        subsample(act, os.path.join(OUT, "opensim_so_activation.sto"), STRIDE)
        subsample(force, os.path.join(OUT, "opensim_so_force.sto"), STRIDE)
        print("StaticOptimization %.2f s (%.1f ms per frame)" % (so_s, 1e3 * so_s / 238))


if __name__ == "__main__":
    main()
