#!/usr/bin/env python3
"""OpenSim 4.6 running subject01's whole chain from setup files (development tool only).

Usage: opensim_chain.py WORK_DIR [RUNS]
WORK_DIR holds the setup files and inputs that bench/chain_bench.cpp copied there (the same
ones gaitapp runs): subject01_Setup_IK.xml (markers -> subject01_walk1_ik.mot), then
subject01_walk1_id_setup.xml and subject01_walk1_so_setup.xml, which read that .mot. Each tool
is constructed from its setup file (so it loads its model) and run, as `opensim-cmd run-tool`
does. The chain runs RUNS times (default 1); prints one line per tool and one for the chain:
`name wall_seconds cpu_seconds` (chain_ik, chain_id, chain_so, chain_total), each the least of
the runs (wall and CPU separately), as bench/chain_bench.cpp takes gaitapp's. Exits 3 if opensim
is not importable.
"""
import os
import sys
import time

try:
    import opensim as osim
except ImportError:
    sys.exit(3)

os.chdir(sys.argv[1])  # setups name their files relative to their folder
osim.Logger.setLevelString("error")
tools = [("chain_ik", osim.InverseKinematicsTool, "subject01_Setup_IK.xml"),
         ("chain_id", osim.InverseDynamicsTool, "subject01_walk1_id_setup.xml"),
         ("chain_so", osim.AnalyzeTool, "subject01_walk1_so_setup.xml")]
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 1
best = {}
for _ in range(runs):
    wall_total = cpu_total = 0.0
    for name, Tool, setup in tools:
        w0, c0 = time.perf_counter(), time.process_time()
        Tool(setup).run()
        wall, cpu = time.perf_counter() - w0, time.process_time() - c0
        wall_total += wall
        cpu_total += cpu
        prev = best.get(name, (wall, cpu))
        best[name] = (min(prev[0], wall), min(prev[1], cpu))
    prev = best.get("chain_total", (wall_total, cpu_total))
    best["chain_total"] = (min(prev[0], wall_total), min(prev[1], cpu_total))
for name in ["chain_ik", "chain_id", "chain_so", "chain_total"]:
    print("%s %.9g %.9g" % (name, best[name][0], best[name][1]), flush=True)
