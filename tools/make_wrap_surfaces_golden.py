#!/usr/bin/env python3
"""Golden lengths and moment arms over OpenSim 4.6's WrapEllipsoid, WrapTorus, WrapSphere and
WrapCylinder, from the wrapping oracle test_wrapAllVis.osim (issue 19 point 1; not yet used by
a C++ test: gaitapp does not wrap over ellipsoids and tori yet, docs/wrapping.md).

Development oracle only (OpenSim 4.6 Python bindings); output in tests/data/wrapping/.

  python3 tools/make_wrap_surfaces_golden.py [test_wrapAllVis.osim] [out_dir]

As distributed, every wrap object of test_wrapAllVis.osim has <active>false</active> (it is
OpenSim's visualization test): vas_int_r's length there equals its straight-line length at
every knee angle. Each variant here activates one wrap object, keeps only its PathWrap on
vas_int_r, and (for the ellipsoid, sphere and cylinder, which the straight path never reaches
where the file puts them) moves the object to where the path crosses it for part of the knee
range; the torus stays where it is. Per variant, 100 seeded random knee angles
(U[range]), written: knee_angle_r, getLength, the straight-line length (no wrap),
computeMomentArm about knee_angle_r; and a 2001-point sweep of the range, not written, for
measures of OpenSim's smoothness (largest second difference of the length), printed.
"""
import os
import sys

import numpy as np
import opensim as osim

MODEL = sys.argv[1] if len(sys.argv) > 1 else \
    "/work/shared/reference/opensim-models/oracles/wrapping/test_wrapAllVis.osim"
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "wrapping")
# (variant, wrap object, new translation in its body (None: the file's), seed)
VARIANTS = [("ellipsoid", "KnExt_at_fem_ellpsoid_r", (0.08, -0.5, 0.0), 19101),
            ("torus", "KnExt_at_fem_torus_r", None, 19102),
            ("sphere", "KnExt_at_fem_sphere_r", (0.1, -0.45, -0.02), 19103),
            ("cylinder", "KnExt_at_fem_r", (0.1, -0.45, -0.02), 19104)]
MUSCLE, COORD = "vas_int_r", "knee_angle_r"
N_RANDOM, N_SWEEP = 100, 2001


def r(x):
    return repr(float(x))


def variant(wrap, translation):
    """The model with only `wrap` active and on the muscle's path (None: no wrap at all)."""
    m = osim.Model(MODEL)
    sets = [m.getGround().getWrapObjectSet()] + [m.getBodySet().get(b).getWrapObjectSet()
                                                 for b in range(m.getBodySet().getSize())]
    for ws in sets:
        for i in range(ws.getSize()):
            w = ws.get(i)
            w.set_active(w.getName() == wrap)
            if w.getName() == wrap and translation is not None:
                w.set_translation(osim.Vec3(*translation))
    pw = m.getMuscles().get(MUSCLE).updGeometryPath().updWrapSet()
    i = 0
    while i < pw.getSize():
        if pw.get(i).getWrapObjectName() != wrap:
            pw.remove(i)
        else:
            i += 1
    s = m.initSystem()
    return m, s, m.getMuscles().get(MUSCLE), m.getCoordinateSet().get(COORD)


def main():
    os.makedirs(OUT, exist_ok=True)
    straight = variant(None, None)
    for name, wrap, translation, seed in VARIANTS:
        m, s, mus, c = variant(wrap, translation)
        qs = np.concatenate([np.random.default_rng(seed).uniform(c.getRangeMin(), c.getRangeMax(), N_RANDOM),
                             np.linspace(c.getRangeMin(), c.getRangeMax(), N_SWEEP)])
        rows = []  # random rows are written; the sweep only measures
        for k, q in enumerate(qs):
            c.setValue(s, q)
            m.realizePosition(s)
            straight[3].setValue(straight[1], q)
            straight[0].realizePosition(straight[1])
            rows.append(("random" if k < N_RANDOM else "sweep", q, mus.getLength(s),
                         straight[2].getLength(straight[1]), mus.computeMomentArm(s, c)))
        path = os.path.join(OUT, f"test_wrapAllVis_{name}.tsv")
        with open(path, "w") as f:
            f.write(f"# OpenSim {osim.GetVersion()}, {os.path.basename(MODEL)}: {MUSCLE} over {wrap} only, active,"
                    f" translation {translation if translation is not None else 'as in the file'}\n")
            f.write("kind\tknee_angle_r\tlength\tstraight_length\tmoment_arm\n")
            for kind, q, length, lstraight, ma in rows[:N_RANDOM]:
                f.write(f"{kind}\t{r(q)}\t{r(length)}\t{r(lstraight)}\t{r(ma)}\n")
        sweep = np.array([row[2] for row in rows[N_RANDOM:]])
        wrapped = np.array([abs(row[2] - row[3]) > 1e-12 for row in rows[N_RANDOM:]])
        d2 = np.abs(np.diff(sweep, 2))
        h = qs[N_RANDOM + 1] - qs[N_RANDOM]
        print(f"{name}: wraps at {wrapped.sum()} of {N_SWEEP} sweep angles; length - straight up to "
              f"{max(row[2] - row[3] for row in rows):.4g} m; largest |second difference| {d2.max():.3g} m"
              f" (h = {h:.3g} rad; median {np.median(d2):.3g})")


if __name__ == "__main__":
    main()
