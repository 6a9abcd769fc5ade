#!/usr/bin/env python3
"""OpenSim 4.6 baseline timings for gaitapp's benchmark (development tool only).

Usage: opensim_baseline.py REFERENCE_DIR
Prints one line per measurement: `name seconds` (best of a few runs), for
  load_build        Model(gait2392) + initSystem()
  load_build_cpu    its CPU time (process_time), best of 3
  paths_one_pose    getLength + computeMomentArm (all muscles x all coordinates) at one pose
  rajagopal_*       the same two for Rajagopal2016 (../opensim-models, if present)
  so_per_frame      AnalyzeTool StaticOptimization on subject01 0.6-1.8 s, per frame
  so_analyze_tool   the same AnalyzeTool run(), whole (73 frames), least of 3 runs
  so_analyze_tool_with_load   AnalyzeTool(setup) (which loads the model) + run(), least of 3
  so_analyze_tool_cpu         the CPU time (process_time) of run(), least of 3
Exits 3 if opensim is not importable.
"""
import os
import shutil
import sys
import tempfile
import time

try:
    import opensim as osim
except ImportError:
    sys.exit(3)

ref = sys.argv[1]
models = os.path.join(ref, "models")
walk = os.path.join(ref, "subject01_walk1")
osim.Logger.setLevelString("error")


def best(fn, n):
    t = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        t.append(time.perf_counter() - t0)
    return min(t)


gait = os.path.join(models, "gait2392_thelen2003muscle.osim")


def load_build():
    m = osim.Model(gait)
    m.initSystem()


print("load_build %.9g" % best(load_build, 3))


def best_cpu(fn, n):
    t = []
    for _ in range(n):
        c0 = time.process_time()
        fn()
        t.append(time.process_time() - c0)
    return min(t)


print("load_build_cpu %.9g" % best_cpu(load_build, 3))

m = osim.Model(gait)
s = m.initSystem()
muscles = [m.getMuscles().get(i) for i in range(m.getMuscles().getSize())]
coords = [m.getCoordinateSet().get(i) for i in range(m.getCoordinateSet().getSize())]
m.realizePosition(s)


def paths():
    for mu in muscles:
        mu.getLength(s)
        for c in coords:
            mu.computeMomentArm(s, c)


print("paths_one_pose %.9g" % best(paths, 3))

# Rajagopal2016 (80 muscles, 42 wrapping): load + build, and lengths + all moment arms at the
# benchmark's pose (rotational coordinates 0.1 ((c mod 5) - 2) rad, as bench_main.cpp).
raj = os.path.join(ref, "..", "opensim-models", "models", "Rajagopal2016.osim")
if os.path.exists(raj):
    def load_raj():
        mr = osim.Model(raj)
        mr.initSystem()
    print("rajagopal_load_build %.9g" % best(load_raj, 3))
    mr = osim.Model(raj)
    sr = mr.initSystem()
    rc = [mr.getCoordinateSet().get(i) for i in range(mr.getCoordinateSet().getSize())]
    for i, c in enumerate(rc):
        if c.getMotionType() == osim.Coordinate.Rotational and not c.get_locked() and not c.isDependent(sr):
            c.setValue(sr, 0.1 * ((i % 5) - 2), False)
    mr.realizePosition(sr)
    rm = [mr.getMuscles().get(i) for i in range(mr.getMuscles().getSize())]

    def paths_raj():
        for mu in rm:
            mu.getLength(sr)
            for c in rc:
                mu.computeMomentArm(sr, c)
    print("rajagopal_paths_one_pose %.9g" % best(paths_raj, 2))

# Static optimization: the AnalyzeTool from the reference setup, in a scratch folder.
work = tempfile.mkdtemp(prefix="gaitapp_osim_so_")
for f in ["subject01_walk1_so_setup.xml", "subject01_walk1_grf.xml", "subject01_walk1_grf.mot",
          "subject01_walk1_ik.mot", "gait2392_SO_Residual_Actuators.xml"]:
    shutil.copy(os.path.join(walk, f), work)
shutil.copy(os.path.join(models, "subject01_simbody_adjusted.osim"), work)
cwd = os.getcwd()
os.chdir(work)
# Least of 3 runs, each with a new tool (as gaitapp's least of repeated processes: on a shared
# machine the other processes only ever add time; bench/process_bench.cpp).
runs = []
for _ in range(3):
    t_load = time.perf_counter()
    tool = osim.AnalyzeTool("subject01_walk1_so_setup.xml")
    t0 = time.perf_counter()
    c0 = time.process_time()
    tool.run()
    cpu = time.process_time() - c0
    t1 = time.perf_counter()
    runs.append((t1 - t0, t1 - t_load, cpu))
os.chdir(cwd)
shutil.rmtree(work, ignore_errors=True)
elapsed = min(r[0] for r in runs)
print("so_per_frame %.9g" % (elapsed / 73.0))
print("so_analyze_tool %.9g" % elapsed)
print("so_analyze_tool_with_load %.9g" % min(r[1] for r in runs))
print("so_analyze_tool_cpu %.9g" % min(r[2] for r in runs))
