#!/usr/bin/env python3
"""Golden muscle lengths and moment arms for the OpenSim models in current gait research.

Development oracle only (OpenSim 4.6 Python bindings). For every model of
../shared/reference/opensim-models/models/ (and the wrapping oracles' models) that OpenSim
loads, writes tests/data/models/<model>_poses.tsv, _lengths.tsv and _moment_arms.tsv in the
layout of tests/data/bundled/ (tools/model/make_golden.py): pose_id -1 (default) and 0..99,
numpy.random.default_rng(seed) with one U(0,1)[ncoord] draw per pose; rotational unlocked
independent coordinates min + (max - min) U, the others at their defaults; coordinates that a
CoordinateCouplerConstraint drives are set to scale * f(q_independent). Lengths are
Muscle.getLength, moment arms Muscle.computeMomentArm (rows with |r| > 1e-6 m). The .osim
files themselves are not copied.

  python3 tools/model/make_models_golden.py [shared_dir] [out_dir] [model.osim ...]

(without model names it makes the files that are missing).
"""
import os
import sys

import numpy as np
import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from make_golden import coordinates, fmt, muscle_paths, set_pose, write_tsv  # noqa: E402

SHARED = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "..", "shared")
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "..", "tests", "data", "models")
REF = os.path.join(SHARED, "reference", "opensim-models")
MODELS = [("oracles/wrapping", "WrapPathCustomJointMomentArmTest.osim"),
          ("oracles/wrapping", "subject_walk_armless_18musc.osim")] + [
    ("models", f) for f in sorted(os.listdir(os.path.join(REF, "models"))) if f.endswith(".osim")]
SEEDS = {name: 46200 + i for i, name in enumerate(sorted(m for _, m in MODELS))}
N_POSES = 100


def couplers(model):
    """(dependent index, independent index, function, scale) of each enforced coupler."""
    names = [c.getName() for c in coordinates(model)]
    out = []
    cs = model.getConstraintSet()
    for i in range(cs.getSize()):
        c = osim.CoordinateCouplerConstraint.safeDownCast(cs.get(i))
        if c is None or not c.isEnforced(model.getWorkingState()):
            continue
        ind = c.getIndependentCoordinateNames()
        out.append((names.index(c.getDependentCoordinateName()), names.index(ind.get(0)),
                    c.getFunction(), osim.PropertyHelper.getValueDouble(c.getPropertyByName("scale_factor"))))
    return out


def poses_for(model, state, seed):
    coords = coordinates(model)
    defaults = [c.getDefaultValue() for c in coords]
    sampled = [c.getMotionType() == osim.Coordinate.Rotational and not c.get_locked()
               and not c.isDependent(state) for c in coords]
    cpl = couplers(model)
    rng = np.random.default_rng(seed)
    out = [(-1, list(defaults))]
    for k in range(N_POSES):
        draw = rng.uniform(0.0, 1.0, len(coords))
        q = list(defaults)
        for i, c in enumerate(coords):
            if sampled[i]:
                q[i] = c.getRangeMin() + (c.getRangeMax() - c.getRangeMin()) * draw[i]
        out.append((k, q))
    for _, q in out:
        for dep, ind, f, scale in cpl:
            v = osim.Vector(1, float(q[ind]))
            q[dep] = scale * f.calcValue(v)
    return out


def main():
    os.makedirs(OUT, exist_ok=True)
    only = set(sys.argv[3:])  # optional model file names to (re)make; default all missing
    for folder, name in MODELS:
        path = os.path.join(REF, folder, name)
        stem = name[:-len(".osim")]
        if (only and name not in only) or (not only and os.path.exists(os.path.join(OUT, stem + "_lengths.tsv"))):
            continue
        try:
            model = osim.Model(path)
            state = model.initSystem()
        except Exception as e:  # a model OpenSim itself cannot load gets no golden data
            print("skip %s: %s" % (name, str(e).splitlines()[0] if str(e) else type(e).__name__))
            continue
        if model.getMuscles().getSize() == 0:
            print("skip %s: no muscles" % name)
            continue
        seed = SEEDS[name]
        pose_list = poses_for(model, state, seed)
        lengths, arms = muscle_paths(model, state, pose_list)
        names = [c.getName() for c in coordinates(model)]
        head = ["OpenSim %s oracle: muscle paths for %s (%s)" % (osim.GetVersionAndDate(), name, folder),
                "numpy.random.default_rng(%d); q_i = min_i + (max_i-min_i)*U(0,1) for rotational unlocked "
                "independent coordinates, coupled ones from their constraint, others at default" % seed,
                "pose_id -1 = model default pose"]
        base = os.path.join(OUT, stem)
        write_tsv(base + "_poses.tsv", head, ["pose_id"] + names, [[p] + q for p, q in pose_list])
        write_tsv(base + "_lengths.tsv", head, ["pose_id", "muscle", "length"], lengths)
        write_tsv(base + "_moment_arms.tsv", head, ["pose_id", "muscle", "coordinate", "moment_arm"], arms)
        print("%s: %d muscles, %d length rows, %d moment-arm rows" % (
            name, model.getMuscles().getSize(), len(lengths), len(arms)))


if __name__ == "__main__":
    main()
