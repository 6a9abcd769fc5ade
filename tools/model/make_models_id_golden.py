#!/usr/bin/env python3
"""Golden inverse dynamics at random states for the OpenSim models in current gait research
(issue 19, point 3: "inverse dynamics at random states to 1e-9 N m").

Development oracle only (OpenSim 4.6 Python bindings). For every model of
../shared/reference/opensim-models/models/ writes tests/data/models/<model>_id_states.tsv in
the layout of tests/data/bundled/komura2004_29dof86_id_states.tsv (tools/model/make_golden.py):
N_STATES states, numpy.random.default_rng(seed) with per state U(0,1)[nc] -> q (rotations over
their range, translations default +- 0.1 m), U(-3,3)[nc] -> u, U(-20,20)[nc] -> udot; locked
coordinates at their default with u = udot = 0 (OpenSim refuses to set a locked coordinate);
tau from InverseDynamicsSolver with every force's appliesForce off (gravity only), mapped from
mobility to CoordinateSet order. The .osim files themselves are not copied.

  python3 tools/model/make_models_id_golden.py [shared_dir] [out_dir]
"""
import os
import sys

import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from make_golden import coordinates, inverse_dynamics, load, mobility_order, write_tsv  # noqa: E402

SHARED = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "..", "shared")
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "..", "tests", "data", "models")
REF = os.path.join(SHARED, "reference", "opensim-models", "models")
N_STATES = 20


def main():
    os.makedirs(OUT, exist_ok=True)
    for i, name in enumerate(sorted(f for f in os.listdir(REF) if f.endswith(".osim"))):
        seed = 46300 + i
        try:
            model, state = load(os.path.join(REF, name), muscles_off=True)
        except Exception as e:  # a model OpenSim itself cannot load gets no golden data
            print("skip %s: %s" % (name, str(e).splitlines()[0] if str(e) else type(e).__name__))
            continue
        coords = coordinates(model)
        names = [c.getName() for c in coords]
        mob = mobility_order(model, state)
        spec = [{"rotational": c.getMotionType() == osim.Coordinate.Rotational, "min": c.getRangeMin(),
                 "max": c.getRangeMax(), "locked": c.get_locked()} for c in coords]
        defaults = [c.getDefaultValue() for c in coords]
        rows = [[sid] + [float(v) for v in list(q) + list(u) + list(ud) + list(tau)]
                for sid, q, u, ud, tau in inverse_dynamics(model, state, spec, defaults, mob, seed, N_STATES)]
        head = ["OpenSim %s oracle: InverseDynamicsSolver.solve(state, udot) for %s" % (osim.GetVersion(), name),
                "all ForceSet members appliesForce=false before initSystem; gravity only; no external loads",
                "numpy.random.default_rng(%d); per state: U(0,1)[nc] -> q, U(-3,3)[nc] -> u, U(-20,20)[nc] -> udot;"
                " locked coordinates at default, u = udot = 0" % seed,
                "all columns in CoordinateSet order; rad, rad/s, rad/s^2, N*m for rotations; "
                "m, m/s, m/s^2, N for translations"]
        header = ["state_id"] + ["%s_%s" % (p, n) for p in ("q", "u", "udot", "tau") for n in names]
        write_tsv(os.path.join(OUT, name[:-len(".osim")] + "_id_states.tsv"), head, header, rows)
        print("%s: %d states, %d coordinates" % (name, N_STATES, len(coords)))


if __name__ == "__main__":
    main()
