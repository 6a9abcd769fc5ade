#!/usr/bin/env python3
"""Sets gaitapp's generated gaits beside subject01's measured walk (docs/results.md).

Usage: tools/compare_subject01.py BUILD_DIR REFERENCE_DIR STUDY_OUT_DIR
Runs `gaitapp centroidal` and `gaitapp so` on subject01 (gait2392-style model, ik.mot with a
6 Hz low-pass, its GRF and residual actuators), then prints the frontal angular momentum
peak-to-peak and the gluteus medius force integral per second of walking, for subject01
(0.6-1.8 s, OpenSim's setup interval) and for the normal and pathological gaits in
STUDY_OUT_DIR. Then it compares curves through one gait cycle (right heel strike to right
heel strike, 0-100 %, 101 points; subject01's cycle from its right vertical ground force):
right hip/knee/ankle angles, pelvis list, right gluteus medius force, frontal angular
momentum. For each curve it prints subject01's and gaitapp's range, the Pearson correlation r
and the RMS difference, and writes all curves to STUDY_OUT_DIR/subject01_cycle_curves.tsv.
"""
import os
import subprocess
import sys
import tempfile

import numpy as np

build, ref, study = sys.argv[1:4]
exe = os.path.join(build, "app", "gaitapp")
walk = os.path.join(ref, "subject01_walk1")
model = os.path.join(ref, "models", "subject01_simbody_adjusted.osim")
tmp = tempfile.mkdtemp(prefix="gaitapp_s01_")
common = ["--model", model, "--coordinates", os.path.join(walk, "subject01_walk1_ik.mot"), "--lowpass", "6",
          "--start", "0.55", "--end", "1.95"]
subprocess.run([exe, "centroidal", *common, "--out", os.path.join(tmp, "centroidal.sto")], check=True,
               stdout=subprocess.DEVNULL)
subprocess.run([exe, "so", *common, "--external-loads", os.path.join(walk, "subject01_walk1_grf.xml"),
                "--actuators", os.path.join(walk, "gait2392_SO_Residual_Actuators.xml"), "--out", tmp], check=True,
               stdout=subprocess.DEVNULL)


def load(path):
    lines = open(path).read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.strip() == "endheader") + 1
    head = lines[start].split()
    return head, np.array([[float(x) for x in line.split()] for line in lines[start + 1:] if line.strip()])


GMED = [f"glut_med{i}_{s}" for s in "rl" for i in (1, 2, 3)]


def report(label, forces, momentum, lx="L_x", window=None):
    hf, df = load(forces)
    hm, dm = load(momentum)
    if window:
        df = df[(df[:, 0] >= window[0] - 1e-9) & (df[:, 0] <= window[1] + 1e-9)]
        dm = dm[(dm[:, 0] >= window[0] - 1e-9) & (dm[:, 0] <= window[1] + 1e-9)]
    g = sum(df[:, hf.index(n)] for n in GMED)
    t = df[:, 0]
    per_s = np.trapezoid(g, t) / (t[-1] - t[0])
    l = dm[:, hm.index(lx)]
    print(f"{label:28s} GMED {per_s:7.1f} N s per s (peak {g.max():6.0f} N)   frontal L p-p {l.max() - l.min():6.2f} kg m^2/s")


report("subject01 (measured walk)", os.path.join(tmp, "subject01_StaticOptimization_force.sto"),
       os.path.join(tmp, "centroidal.sto"), window=(0.6, 1.8))
for gait in ("normal", "pathological"):
    d = os.path.join(study, gait)
    if os.path.isdir(d):
        report(f"gaitapp {gait}", os.path.join(d, "muscle_forces.sto"), os.path.join(d, "angular_momentum.sto"))


# ---- Curves through one gait cycle ------------------------------------------------------------


def column(path, name):
    h, d = load(path)
    return d[:, 0], d[:, h.index(name)]


def heel_strikes(t, fy, threshold=20.0):
    """Times where the vertical force rises through the threshold (linear interpolation)."""
    i = np.where((fy[:-1] < threshold) & (fy[1:] >= threshold))[0]
    return t[i] + (threshold - fy[i]) * (t[i + 1] - t[i]) / (fy[i + 1] - fy[i])


def normalize(t, y, t0, t1, periodic):
    """y on 101 points from t0 to t1; a periodic signal (one generated cycle) wraps around."""
    s = np.linspace(0, 1, 101)
    tt = t0 + s * (t1 - t0)
    if periodic:
        period = t[-1] - t[0] + (t[1] - t[0])
        tt = t[0] + np.mod(tt - t[0], period)
        return np.interp(tt, np.append(t, t[0] + period), np.append(y, y[0]))
    return np.interp(tt, t, y)


def cycle_curves(label, motion, forces, momentum, grf, grf_col, t_window=None, periodic=False):
    tg, fy = column(grf, grf_col)
    hs = heel_strikes(tg, fy)
    if t_window:
        hs = hs[(hs >= t_window[0]) & (hs <= t_window[1])]
    if periodic:  # one generated cycle: start at its right heel strike, end one period later
        t0 = hs[0]
        t1 = t0 + (tg[-1] - tg[0] + (tg[1] - tg[0]))
    else:
        t0, t1 = hs[0], hs[1]
    out = {}
    for name in ("hip_flexion_r", "knee_angle_r", "ankle_angle_r", "pelvis_list"):
        t, y = column(motion, name)
        out[name + " (deg)"] = normalize(t, y, t0, t1, periodic)
    hf, df = load(forces)
    g = sum(df[:, hf.index(f"glut_med{i}_r")] for i in (1, 2, 3))
    out["glut_med_r force (N)"] = normalize(df[:, 0], g, t0, t1, periodic)
    t, y = column(momentum, "L_x")
    out["frontal L (kg m^2/s)"] = normalize(t, y, t0, t1, periodic)
    print(f"{label}: cycle {t0:.3f}-{t1:.3f} s ({t1 - t0:.3f} s)")
    return out


s01 = cycle_curves("subject01", os.path.join(walk, "subject01_walk1_ik.mot"),
                   os.path.join(tmp, "subject01_StaticOptimization_force.sto"), os.path.join(tmp, "centroidal.sto"),
                   os.path.join(walk, "subject01_walk1_grf.mot"), "ground_force_vy", t_window=(0.55, 1.95))
gaits = {}
for gait in ("normal", "pathological"):
    d = os.path.join(study, gait)
    if os.path.isdir(d):
        gaits[gait] = cycle_curves(f"gaitapp {gait}", os.path.join(d, "motion.mot"), os.path.join(d, "muscle_forces.sto"),
                                   os.path.join(d, "angular_momentum.sto"), os.path.join(d, "com.sto"), "grf_r_fy",
                                   periodic=True)
print(f"\n{'curve':26s} {'subject01 range':>18s} " + " ".join(f"{g + ' range':>18s} {'r':>5s} {'RMS':>7s}" for g in gaits))
for name, ref in s01.items():
    row = f"{name:26s} {ref.min():8.1f} {ref.max():8.1f} "
    for g, c in gaits.items():
        y = c[name]
        r = np.corrcoef(ref, y)[0, 1]
        row += f"{y.min():8.1f} {y.max():8.1f}  {r:5.2f} {np.sqrt(np.mean((y - ref) ** 2)):7.2f} "
    print(row)
tsv = os.path.join(study, "subject01_cycle_curves.tsv")
with open(tsv, "w") as f:
    cols = [("subject01", n) for n in s01] + [(g, n) for g in gaits for n in gaits[g]]
    f.write("percent\t" + "\t".join(f"{g}:{n}" for g, n in cols) + "\n")
    for k in range(101):
        f.write(f"{k}\t" + "\t".join(f"{(s01 if g == 'subject01' else gaits[g])[n][k]:.6g}" for g, n in cols) + "\n")
print(f"\nwrote {tsv}")
