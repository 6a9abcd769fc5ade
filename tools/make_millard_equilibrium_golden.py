#!/usr/bin/env python3
"""Golden data for the compliant-tendon equilibrium of Millard2012EquilibriumMuscle
(static optimization with --tendon compliant; docs/static_optimization.md).

Development oracle only (OpenSim 4.6 Python bindings); the output is committed as
tests/data/muscles/millard_equilibrium_golden.tsv so that the C++ test needs nothing outside
the repository.

  python3 tools/make_millard_equilibrium_golden.py [Rajagopal2016.osim] [out.tsv]

For eight compliant-tendon muscles of Rajagopal2016 it copies the muscle (its parameters and
curves) onto a one-slider model whose path runs from the ground origin to the slider body's
origin, so that lMT = q and vMT = qdot = 0. At 40 seeded random (lMT, a) per muscle it calls
OpenSim's computeFiberEquilibrium(s, false) (static equilibrium: fiber velocity 0) and records
lMT, a, OpenSim's fiber length, and at that fiber length its getTendonForce and the
static fiber force along the tendon from its curves and pennation model. The test checks our forces at OpenSim's fiber length (independent of
OpenSim's solver tolerance) and our root against OpenSim's.
"""
import math
import os
import sys

import numpy as np
import opensim as osim

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_muscle_golden import MILLARD_PARAMS, base_params, millard_curve_params, prop, r, write_params  # noqa: E402

MODEL = sys.argv[1] if len(sys.argv) > 1 else \
    "/work/shared/reference/opensim-models/models/Rajagopal2016.osim"
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "muscles",
    "millard_equilibrium_golden.tsv")
MUSCLES = ["soleus_r", "gasmed_r", "vasint_r", "recfem_r", "tibant_r", "semimem_r", "bflh_r", "perlong_r"]
NSAMPLES = 40
SEED = 19005


def slider_model(orig):
    """A model with one slider body and a copy of `orig` from the ground origin to the body."""
    model = osim.Model()
    body = osim.Body("b", 1.0, osim.Vec3(0), osim.Inertia(1.0))
    model.addBody(body)
    joint = osim.SliderJoint("slider", model.getGround(), body)
    joint.updCoordinate().setRangeMin(0.0)
    joint.updCoordinate().setRangeMax(2.0)
    model.addJoint(joint)
    m = osim.Millard2012EquilibriumMuscle(orig.getName(), orig.getMaxIsometricForce(),
                                          orig.getOptimalFiberLength(), orig.getTendonSlackLength(),
                                          orig.getPennationAngleAtOptimalFiberLength())
    m.setMaxContractionVelocity(orig.getMaxContractionVelocity())
    m.set_fiber_damping(orig.get_fiber_damping())
    m.set_maximum_pennation_angle(orig.get_maximum_pennation_angle())
    m.set_minimum_activation(orig.get_minimum_activation())
    m.set_ignore_tendon_compliance(False)
    m.set_ActiveForceLengthCurve(orig.get_ActiveForceLengthCurve())
    m.set_ForceVelocityCurve(orig.get_ForceVelocityCurve())
    m.set_FiberForceLengthCurve(orig.get_FiberForceLengthCurve())
    m.set_TendonForceLengthCurve(orig.get_TendonForceLengthCurve())
    m.addNewPathPoint("origin", model.getGround(), osim.Vec3(0))
    m.addNewPathPoint("insertion", body, osim.Vec3(0))
    model.addForce(m)
    return model, m, joint.getCoordinate()


def main():
    src = osim.Model(MODEL)
    src.initSystem()
    rng = np.random.default_rng(SEED)
    with open(OUT, "w") as f:
        f.write("# Millard2012EquilibriumMuscle fiber-tendon equilibrium from OpenSim %s, %s\n"
                % (osim.GetVersion(), os.path.basename(MODEL)))
        f.write("# rows: param muscle key value | eq muscle lMT activation fiberLength tendonForce"
                " staticFiberForceAlongTendon (OpenSim computeFiberEquilibrium(s, false), vMT = 0)\n")
        for name in MUSCLES:
            orig = osim.Millard2012EquilibriumMuscle.safeDownCast(src.getMuscles().get(name))
            assert not orig.get_ignore_tendon_compliance(), name
            write_params(f, name, base_params(orig) + [(p, prop(orig, p)) for p in MILLARD_PARAMS]
                         + millard_curve_params(orig))
            model, m, coord = slider_model(orig)
            s = model.initSystem()
            l0, lts = orig.getOptimalFiberLength(), orig.getTendonSlackLength()
            ca = np.cos(orig.getPennationAngleAtOptimalFiberLength())
            for _ in range(NSAMPLES):
                lmt = rng.uniform(lts + 0.6 * l0 * ca, 1.04 * lts + 1.4 * l0 * ca)
                a = rng.uniform(0.02, 1.0)
                coord.setValue(s, lmt)
                coord.setSpeedValue(s, 0.0)
                m.setActivation(s, a)
                model.realizeVelocity(s)
                m.computeFiberEquilibrium(s, False)
                model.realizeDynamics(s)
                assert abs(m.getLength(s) - lmt) < 1e-14
                # The static fiber force along the tendon (fiber velocity 0) from OpenSim's own
                # curves and pennation model: getFiberForceAlongTendon would include the small
                # fiber velocity OpenSim's state derivative takes at its (tolerance-limited) root.
                lm = m.getFiberLength(s)
                ln = lm / l0
                static = orig.getMaxIsometricForce() * math.cos(m.getPennationModel().calcPennationAngle(lm)) * (
                    a * m.getActiveForceLengthCurve().calcValue(ln) * m.getForceVelocityCurve().calcValue(0.0)
                    + m.getFiberForceLengthCurve().calcValue(ln))
                f.write(f"eq\t{name}\t{r(lmt)}\t{r(a)}\t{r(lm)}\t{r(m.getTendonForce(s))}\t{r(static)}\n")


if __name__ == "__main__":
    main()
