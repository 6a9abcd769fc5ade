#!/usr/bin/env python3
"""OpenSim 4.6 baseline timings for gaitapp's benchmark (development tool only).

Usage: opensim_baseline.py REFERENCE_DIR
Prints one line per measurement: `name seconds` (best of a few runs), for
  load_build        Model(gait2392) + initSystem()
  paths_one_pose    getLength + computeMomentArm (all muscles x all coordinates) at one pose
  so_per_frame      AnalyzeTool StaticOptimization on subject01 0.6-1.8 s, per frame
  so_analyze_tool   the same AnalyzeTool run(), whole (73 frames)
  so_analyze_tool_with_load   AnalyzeTool(setup) (which loads the model) + run()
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

# Static optimization: the AnalyzeTool from the reference setup, in a scratch folder.
work = tempfile.mkdtemp(prefix="gaitapp_osim_so_")
for f in ["subject01_walk1_so_setup.xml", "subject01_walk1_grf.xml", "subject01_walk1_grf.mot",
          "subject01_walk1_ik.mot", "gait2392_SO_Residual_Actuators.xml"]:
    shutil.copy(os.path.join(walk, f), work)
shutil.copy(os.path.join(models, "subject01_simbody_adjusted.osim"), work)
cwd = os.getcwd()
os.chdir(work)
t_load = time.perf_counter()
tool = osim.AnalyzeTool("subject01_walk1_so_setup.xml")
t0 = time.perf_counter()
tool.run()
elapsed = time.perf_counter() - t0
with_load = time.perf_counter() - t_load
os.chdir(cwd)
shutil.rmtree(work, ignore_errors=True)
print("so_per_frame %.9g" % (elapsed / 73.0))
print("so_analyze_tool %.9g" % elapsed)
print("so_analyze_tool_with_load %.9g" % with_load)
