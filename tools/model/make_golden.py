#!/usr/bin/env python3
"""Golden data for the bundled model, from OpenSim 4.6 (development oracle only).

    python3 tools/model/make_golden.py [model.osim]

Loads models/osim/komura2004_29dof86.osim, checks initSystem(), prints mass, COM and
counts, and writes tests/data/bundled/:
  komura2004_29dof86_poses.tsv, _lengths.tsv, _moment_arms.tsv   muscle paths at the
      default pose (pose_id -1) and N_POSES random poses, in the layout of the
      opensim46 reference muscle_paths/ files
  komura2004_29dof86_id_states.tsv   InverseDynamicsSolver at N_STATES random states,
      layout of the reference inverse_dynamics/ file (CoordinateSet order)
  model_facts.json   mass, default COM, names, mobility order, self-checks
Cross-checks against the gait2392 reference data run when it is present.
"""
import json
import os
import sys

import numpy as np
import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
MODEL = os.path.join(ROOT, "models", "osim", "komura2004_29dof86.osim")
OUT = os.path.join(ROOT, "tests", "data", "bundled")
PREFIX = "komura2004_29dof86"
REF = "/work/shared/reference/opensim46"
REF_MODEL = os.path.join(REF, "models", "gait2392_thelen2003muscle.osim")

SEED_PATHS, N_POSES = 29001, 100
SEED_ID, N_STATES = 29003, 100
MA_THRESHOLD = 1e-6


def fmt(v):
    return repr(float(v))


def load(path, muscles_off=False):
    """Model and initial state; muscles disabled before initSystem when asked."""
    model = osim.Model(path)
    if muscles_off:
        forces = model.getForceSet()
        for i in range(forces.getSize()):
            forces.get(i).set_appliesForce(False)
    state = model.initSystem()
    return model, state


def coordinates(model):
    cs = model.getCoordinateSet()
    return [cs.get(i) for i in range(cs.getSize())]


def is_sampled(coord, state):
    """Rotational, unlocked, independent coordinates are sampled over their range."""
    return (coord.getMotionType() == osim.Coordinate.Rotational
            and not coord.get_locked() and not coord.isDependent(state))


def mobility_order(model, state):
    """Index in State.getU() of each coordinate (CoordinateSet order)."""
    coords = coordinates(model)
    order = []
    for c in coords:
        s = osim.State(state)
        for other in coords:
            other.setSpeedValue(s, 0.0)
        c.setSpeedValue(s, 1.0)
        u = s.getU()
        hits = [i for i in range(u.size()) if u.get(i) != 0.0]
        assert len(hits) == 1, (c.getName(), hits)
        order.append(hits[0])
    assert sorted(order) == list(range(len(coords)))
    return order


def set_pose(model, state, q, u=None):
    for i, c in enumerate(coordinates(model)):
        c.setValue(state, float(q[i]), False)
    for i, c in enumerate(coordinates(model)):
        c.setSpeedValue(state, 0.0 if u is None else float(u[i]))


def random_poses(coords, defaults, seed, n):
    """Poses as in the reference README: one U(0,1)[nc] draw per pose."""
    rng = np.random.default_rng(seed)
    poses = []
    for _ in range(n):
        draw = rng.uniform(0.0, 1.0, len(coords))
        q = list(defaults)
        for i, c in enumerate(coords):
            if c["sampled"]:
                q[i] = c["min"] + (c["max"] - c["min"]) * draw[i]
        poses.append(q)
    return poses


def muscle_paths(model, state, pose_list):
    """(pose_id, q) list -> length rows and moment-arm rows."""
    muscles = model.getMuscles()
    coords = coordinates(model)
    lengths, arms = [], []
    for pose_id, q in pose_list:
        set_pose(model, state, q)
        model.realizePosition(state)
        for k in range(muscles.getSize()):
            m = muscles.get(k)
            lengths.append((pose_id, m.getName(), m.getLength(state)))
            for c in coords:
                r = m.computeMomentArm(state, c)
                if abs(r) > MA_THRESHOLD:
                    arms.append((pose_id, m.getName(), c.getName(), r))
    return lengths, arms


def fd_moment_arm_check(model, state, poses, h=1e-6):
    """max |computeMomentArm + dL/dq| (central difference) over a few poses."""
    muscles, coords = model.getMuscles(), coordinates(model)
    worst = 0.0
    for q in poses:
        for j, c in enumerate(coords):
            if c.getMotionType() != osim.Coordinate.Rotational:
                continue
            lp, lm = [], []
            for sign, store in ((1.0, lp), (-1.0, lm)):
                qq = list(q)
                qq[j] += sign * h
                set_pose(model, state, qq)
                model.realizePosition(state)
                store.extend(muscles.get(k).getLength(state) for k in range(muscles.getSize()))
            set_pose(model, state, q)
            model.realizePosition(state)
            for k in range(muscles.getSize()):
                r = muscles.get(k).computeMomentArm(state, c)
                worst = max(worst, abs(r + (lp[k] - lm[k]) / (2 * h)))
    return worst


def inverse_dynamics(model, state, coords, defaults, mob, seed, n):
    """Random (q, u, udot) -> tau rows, all in CoordinateSet order."""
    rng = np.random.default_rng(seed)
    nc = len(coords)
    solver = osim.InverseDynamicsSolver(model)
    rows = []
    for sid in range(n):
        draw = rng.uniform(0.0, 1.0, nc)
        u = rng.uniform(-3.0, 3.0, nc)
        udot = rng.uniform(-20.0, 20.0, nc)
        q = [0.0] * nc
        for i, c in enumerate(coords):
            if c.get("locked"):  # OpenSim refuses to set a locked coordinate
                q[i], u[i], udot[i] = defaults[i], 0.0, 0.0
            elif c["rotational"]:
                q[i] = c["min"] + (c["max"] - c["min"]) * draw[i]
            else:
                q[i] = defaults[i] + (draw[i] - 0.5) * 0.2
        tau = solve_id(model, state, solver, mob, q, u, udot)
        rows.append((sid, q, list(u), list(udot), tau))
    return rows


def solve_id(model, state, solver, mob, q, u, udot):
    """InverseDynamicsSolver with udot/tau mapped between CoordinateSet and mobility order."""
    set_pose(model, state, q, u)
    model.realizeVelocity(state)
    udot_mob = osim.Vector(len(q), 0.0)
    for i, slot in enumerate(mob):
        udot_mob.set(slot, float(udot[i]))
    tau_mob = solver.solve(state, udot_mob)
    return [tau_mob.get(slot) for slot in mob]


def write_tsv(path, comments, header, rows):
    with open(path, "w") as f:
        for line in comments:
            f.write("# " + line + "\n")
        f.write("\t".join(header) + "\n")
        for row in rows:
            f.write("\t".join(v if isinstance(v, str) else fmt(v) if isinstance(v, float) else str(v)
                              for v in row) + "\n")


def read_tsv(path):
    with open(path) as f:
        lines = [l.rstrip("\n").split("\t") for l in f if not l.startswith("#")]
    return lines[0], lines[1:]


def gait2392_checks(model, state, names, mob):
    """Compare with the gait2392 reference data: same lower limb, same composite HAT."""
    if not os.path.exists(REF_MODEL):
        print("reference data absent: gait2392 cross-checks skipped")
        return {}
    checks = {}
    g, gs = load(REF_MODEL)
    gc = g.calcMassCenterPosition(gs)
    checks["gait2392_total_mass_kg"] = g.getTotalMass(gs)
    checks["gait2392_default_com_m"] = [gc.get(i) for i in range(3)]
    # Muscle lengths at the reference poses (arms at 0) equal gait2392's lengths.
    hdr, poses = read_tsv(os.path.join(REF, "muscle_paths", "gait2392_thelen2003muscle_poses.tsv"))
    _, ref_len = read_tsv(os.path.join(REF, "muscle_paths", "gait2392_thelen2003muscle_lengths.tsv"))
    ref = {(int(r[0]), r[1]): float(r[2]) for r in ref_len}
    pose_list = []
    for p in poses[:51]:
        values = dict(zip(hdr[1:], map(float, p[1:])))
        pose_list.append((int(p[0]), [values.get(n, 0.0) for n in names]))
    lengths, _ = muscle_paths(model, state, pose_list)
    checks["gait2392_length_max_abs_diff_m"] = max(abs(l - ref[(pid, m)]) for pid, m, l in lengths)
    checks["gait2392_length_poses_compared"] = len(pose_list)
    # ID with the arms locked at the default pose (q = u = udot = 0) equals gait2392's.
    mid, sid = load(MODEL, muscles_off=True)
    solver = osim.InverseDynamicsSolver(mid)
    hdr, states = read_tsv(os.path.join(REF, "inverse_dynamics", "gait2392_thelen2003muscle_id_states.tsv"))
    worst = 0.0
    for row in states[:50]:
        v = dict(zip(hdr, row))
        get = lambda p: [float(v.get(p + n, 0.0)) for n in names]
        tau = solve_id(mid, sid, solver, mob, get("q_"), get("u_"), get("udot_"))
        for i, n in enumerate(names):
            if "tau_" + n in v:
                worst = max(worst, abs(tau[i] - float(v["tau_" + n])))
    checks["gait2392_id_arms_locked_max_abs_diff"] = worst
    checks["gait2392_id_states_compared"] = 50
    return checks


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else MODEL
    model, state = load(path)
    coord_objs = coordinates(model)
    names = [c.getName() for c in coord_objs]
    coords = [{"name": c.getName(), "min": c.getRangeMin(), "max": c.getRangeMax(),
               "rotational": c.getMotionType() == osim.Coordinate.Rotational,
               "sampled": is_sampled(c, state)} for c in coord_objs]
    defaults = [c.getDefaultValue() for c in coord_objs]
    muscles = [model.getMuscles().get(k).getName() for k in range(model.getMuscles().getSize())]
    mob = mobility_order(model, state)
    mob_names = [None] * len(names)
    for i, slot in enumerate(mob):
        mob_names[slot] = names[i]

    # Facts: mass, default COM, counts.
    set_pose(model, state, defaults)
    model.realizePosition(state)
    com = model.calcMassCenterPosition(state)
    bodies = model.getBodySet()
    facts = {
        "model": os.path.basename(path),
        "opensim_version": osim.GetVersion(),
        "total_mass_kg": model.getTotalMass(state),
        "default_com_m": [com.get(i) for i in range(3)],
        "n_coordinates": len(names),
        "n_unlocked_coordinates": sum(not c.get_locked() for c in coord_objs),
        "n_muscles": len(muscles),
        "bodies": [{"name": bodies.get(i).getName(), "mass_kg": bodies.get(i).getMass()}
                   for i in range(bodies.getSize())],
        "coordinates_coordinateset_order": names,
        "coordinates_mobility_order": mob_names,
        "mobility_index_of_coordinate": dict(zip(names, mob)),
        "muscles": muscles,
    }
    print("initSystem OK: mass %.10g kg, COM %s, %d coordinates (%d unlocked), %d muscles"
          % (facts["total_mass_kg"], facts["default_com_m"], len(names),
             facts["n_unlocked_coordinates"], len(muscles)))

    # Muscle paths at the default pose and random poses.
    os.makedirs(OUT, exist_ok=True)
    poses = random_poses(coords, defaults, SEED_PATHS, N_POSES)
    pose_list = [(-1, defaults)] + list(enumerate(poses))
    lengths, arms = muscle_paths(model, state, pose_list)
    head = ["OpenSim %s oracle: muscle paths for %s" % (osim.GetVersion(), os.path.basename(path)),
            "numpy.random.default_rng(%d); q_i = min_i + (max_i-min_i)*U(0,1) for rotational "
            "unlocked independent coordinates, others at default" % SEED_PATHS,
            "pose_id -1 = model default pose"]
    base = os.path.join(OUT, PREFIX)
    write_tsv(base + "_poses.tsv", head, ["pose_id"] + names,
              [[pid] + [float(v) for v in q] for pid, q in pose_list])
    write_tsv(base + "_lengths.tsv", head, ["pose_id", "muscle", "length"], lengths)
    write_tsv(base + "_moment_arms.tsv", head, ["pose_id", "muscle", "coordinate", "moment_arm"], arms)

    # Self-check: moment arm = -dL/dq by central differences at 3 poses.
    facts["checks"] = {"fd_moment_arm_max_abs_err_m": fd_moment_arm_check(model, state, poses[:3]),
                       "fd_poses": 3}

    # Inverse dynamics at random states, muscles disabled.
    mid, sid = load(path, muscles_off=True)
    rows = inverse_dynamics(mid, sid, coords, defaults, mob, SEED_ID, N_STATES)
    head = ["OpenSim %s oracle: InverseDynamicsSolver.solve(state, udot) for %s"
            % (osim.GetVersion(), os.path.basename(path)),
            "all ForceSet members appliesForce=false before initSystem; gravity only; no external loads",
            "numpy.random.default_rng(%d); per state: U(0,1)[nc] -> q, U(-3,3)[nc] -> u, "
            "U(-20,20)[nc] -> udot" % SEED_ID,
            "all columns in CoordinateSet order; rad, rad/s, rad/s^2, N*m for rotations; "
            "m, m/s, m/s^2, N for translations"]
    header = ["state_id"] + ["%s_%s" % (p, n) for p in ("q", "u", "udot", "tau") for n in names]
    write_tsv(base + "_id_states.tsv", head, header,
              [[sid_] + [float(v) for v in q + u + ud + tau] for sid_, q, u, ud, tau in rows])

    # Cross-checks against gait2392 (reference data, when present).
    facts["checks"].update(gait2392_checks(model, state, names, mob))
    if "gait2392_default_com_m" in facts["checks"]:
        d = np.array(facts["default_com_m"]) - np.array(facts["checks"]["gait2392_default_com_m"])
        facts["checks"]["com_shift_vs_gait2392_m"] = float(np.linalg.norm(d))
        facts["checks"]["mass_diff_vs_gait2392_kg"] = (facts["total_mass_kg"]
                                                       - facts["checks"]["gait2392_total_mass_kg"])
    with open(os.path.join(OUT, "model_facts.json"), "w") as f:
        json.dump(facts, f, indent=1)
        f.write("\n")
    for k, v in facts["checks"].items():
        print("  %-40s %s" % (k, v))
    print("rows: %d lengths, %d moment arms, %d ID states" % (len(lengths), len(arms), len(rows)))


if __name__ == "__main__":
    main()
