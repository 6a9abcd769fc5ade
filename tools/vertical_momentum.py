#!/usr/bin/env python3
"""Vertical (ground y) angular momentum about the whole-body COG, per body group, and the hip
rotation moments and free moments, for a gaitapp gait folder and for subject01's measured walk
(issue 18: why the weakened gaits need hip rotation reserves). Development diagnostic (OpenSim
4.6 Python bindings as the oracle of body kinematics); nothing at run time depends on it.

    python3 tools/vertical_momentum.py GAIT_DIR [--subject01] [--every N]

GAIT_DIR is a gaitapp gait folder (motion.mot, joint_torques.sto, com.sto). With --subject01
the same table is printed for subject01_walk1 (../shared/reference/opensim46; its ID result
for the hip rotation moments and its grf.mot for the free moments).
"""
import os
import sys

import numpy as np
import opensim as osim

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
MODEL = os.path.join(ROOT, "models", "osim", "komura2004_29dof86.osim")
REF = os.path.join(ROOT, "..", "shared", "reference", "opensim46")
GROUPS = {"pelvis": ["pelvis"], "trunk": ["torso"], "head": ["head"],
          "arm_r": ["humerus_r", "ulna_r", "radius_r", "hand_r"],
          "arm_l": ["humerus_l", "ulna_l", "radius_l", "hand_l"],
          "leg_r": ["femur_r", "tibia_r", "patella_r", "talus_r", "calcn_r", "toes_r"],
          "leg_l": ["femur_l", "tibia_l", "patella_l", "talus_l", "calcn_l", "toes_l"]}


def read_sto(path):
    lines = open(path).read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.strip() == "endheader")
    labels = lines[i + 1].split("\t")
    data = np.array([[float(x) for x in l.split()] for l in lines[i + 2:] if l.strip()])
    deg = any(l.strip().lower() == "indegrees=yes" for l in lines[:i])
    return labels, data, deg


def body_momenta(model_path, motion_path):
    """t, per-group L_y (about the whole-body COG) and the total, from q and the spline's u."""
    model = osim.Model(model_path)
    state = model.initSystem()
    table = osim.TimeSeriesTable(motion_path)
    labels, data, deg = read_sto(motion_path)
    t = data[:, 0]
    coords = model.getCoordinateSet()
    names = [coords.get(i).getName() for i in range(coords.getSize())]
    col = {n: labels.index(n) for n in names if n in labels}
    q = np.zeros((len(t), len(names)))
    for j, n in enumerate(names):
        if n not in col:
            continue
        v = data[:, col[n]]
        if deg and coords.get(j).getMotionType() == 1:
            v = np.radians(v)
        q[:, j] = v
    u = np.gradient(q, t, axis=0)
    bodies = {b.getName(): b for b in model.getBodySet()}
    out = {g: np.zeros(len(t)) for g in GROUPS}
    total = np.zeros(len(t))
    for k in range(len(t)):
        for j in range(len(names)):
            coords.get(j).setValue(state, q[k, j], False)
            coords.get(j).setSpeedValue(state, u[k, j])
        model.assemble(state) if False else None
        model.realizeVelocity(state)
        c = model.calcMassCenterPosition(state).to_numpy()
        vc = model.calcMassCenterVelocity(state).to_numpy()
        for g, members in GROUPS.items():
            for bn in members:
                b = bodies.get(bn)
                if b is None:
                    continue
                m = b.getMass()
                r = b.findStationLocationInGround(state, b.getMassCenter()).to_numpy()
                v = b.findStationVelocityInGround(state, b.getMassCenter()).to_numpy()
                w = b.getAngularVelocityInGround(state).to_numpy()
                R = b.getTransformInGround(state).R()
                Rm = np.array([[R.get(i, j) for j in range(3)] for i in range(3)])
                In = b.getInertia()
                mom = In.getMoments().to_numpy()
                prod = In.getProducts().to_numpy()
                I = np.array([[mom[0], prod[0], prod[1]], [prod[0], mom[1], prod[2]], [prod[1], prod[2], mom[2]]])
                # inertia about the body's mass centre (OpenSim's is about the COM already)
                Ig = Rm @ I @ Rm.T
                L = Ig @ w + m * np.cross(r - c, v - vc)
                out[g][k] += L[1]
                total[k] += L[1]
    return t, out, total


def events(fy, t, thr=20.0):
    on = fy > thr
    ic = [t[k] for k in range(1, len(t)) if on[k] and not on[k - 1]]
    to = [t[k] for k in range(1, len(t)) if not on[k] and on[k - 1]]
    return ic, to


def summarize(name, t, groups, total, hip_r, hip_l, free):
    print(f"## {name}")
    print(f"L_y total: min {total.min():.3f} max {total.max():.3f} p2p {np.ptp(total):.3f} kg m^2/s;"
          f" largest 10 ms change {np.max(np.abs(np.diff(total)) / np.diff(t)) * 0.01:.3f}")
    for g, v in groups.items():
        print(f"  {g:7s} min {v.min():7.3f} max {v.max():7.3f} p2p {np.ptp(v):6.3f}")
    print(f"hip rotation moment r: {hip_r.min():.1f}..{hip_r.max():.1f} N m, l: {hip_l.min():.1f}..{hip_l.max():.1f}")
    print(f"free moment (sum): {free.min():.1f}..{free.max():.1f} N m")


def gait(folder, every):
    t, groups, total = body_momenta(MODEL, os.path.join(folder, "motion.mot"))
    jl, jd, _ = read_sto(os.path.join(folder, "joint_torques.sto"))
    cl, cd, _ = read_sto(os.path.join(folder, "com.sto"))
    hip_r = jd[:, jl.index("hip_rotation_r_moment")]
    hip_l = jd[:, jl.index("hip_rotation_l_moment")]
    free = cd[:, cl.index("grf_r_free_moment")] + cd[:, cl.index("grf_l_free_moment")]
    ic_r, to_r = events(cd[:, cl.index("grf_r_fy")], cd[:, 0])
    ic_l, to_l = events(cd[:, cl.index("grf_l_fy")], cd[:, 0])
    summarize(folder, t, groups, total, hip_r, hip_l, free)
    print(f"events: IC r {ic_r} TO r {to_r} IC l {ic_l} TO l {to_l}")
    print("t " + " ".join(f"{g:>7s}" for g in groups) + "   total  hip_r  hip_l   free")
    for k in range(0, len(t), every):
        print(f"{t[k]:.2f} " + " ".join(f"{groups[g][k]:7.3f}" for g in groups) +
              f" {total[k]:7.3f} {hip_r[k]:6.1f} {hip_l[k]:6.1f} {free[k]:6.1f}")


def subject01(every):
    d = os.path.join(REF, "subject01_walk1")
    model = os.path.join(REF, "models", "subject01_simbody_adjusted.osim")
    t, groups, total = body_momenta(model, os.path.join(d, "subject01_walk1_ik.mot"))
    il, idd, _ = read_sto(os.path.join(d, "subject01_walk1_InverseDynamics.sto"))
    hip_r = np.interp(t, idd[:, 0], idd[:, il.index("hip_rotation_r_moment")])
    hip_l = np.interp(t, idd[:, 0], idd[:, il.index("hip_rotation_l_moment")])
    gl, gd, _ = read_sto(os.path.join(d, "subject01_walk1_grf.mot"))
    ty = [l for l in gl if l.endswith("torque_y")]
    free = np.interp(t, gd[:, 0], sum(gd[:, gl.index(l)] for l in ty))
    summarize("subject01_walk1", t, groups, total, hip_r, hip_l, free)
    print("t " + " ".join(f"{g:>7s}" for g in groups) + "   total  hip_r  hip_l   free")
    for k in range(0, len(t), every):
        print(f"{t[k]:.2f} " + " ".join(f"{groups[g][k]:7.3f}" for g in groups) +
              f" {total[k]:7.3f} {hip_r[k]:6.1f} {hip_l[k]:6.1f} {free[k]:6.1f}")


def main():
    args = sys.argv[1:]
    every = 2
    if "--every" in args:
        i = args.index("--every")
        every = int(args[i + 1])
        del args[i:i + 2]
    if "--subject01" in args:
        args.remove("--subject01")
        subject01(every)
    for folder in args:
        gait(folder, every)


if __name__ == "__main__":
    main()
