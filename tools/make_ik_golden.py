#!/usr/bin/env python3
"""OpenSim 4.6 as an oracle for gaitapp's marker-based inverse kinematics (docs/ik.md).

Runs OpenSim's own InverseKinematicsTool on subject01's walking trial with OpenSim's example
setup file (opensim-models Pipelines/Gait2392_Simbody/subject01_Setup_IK.xml: 32 marker tasks,
4 coordinate tasks, 0.5-2.5 s), the scaled model subject01_simbody_adjusted.osim (39 markers),
and writes OpenSim's outputs unchanged into tests/data/ik/:

  subject01_walk1_ik.mot               coordinates (degrees for rotations), 121 frames
  subject01_ik_marker_errors.sto       total_squared_error, marker_error_RMS, marker_error_max

Usage: python3 tools/make_ik_golden.py [REFERENCE_DIR] [OUT_DIR]
  REFERENCE_DIR defaults to ../shared/reference next to the source folder.
Development oracle only: gaitapp never needs OpenSim.
"""
import os
import shutil
import sys
import tempfile

import opensim

here = os.path.dirname(os.path.abspath(__file__))
ref = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "shared", "reference")
out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "..", "tests", "data", "ik")
pipeline = os.path.join(ref, "opensim-models", "data", "gait2392_pipeline")
model = os.path.join(ref, "opensim46", "models", "subject01_simbody_adjusted.osim")

os.makedirs(out, exist_ok=True)
work = tempfile.mkdtemp(prefix="ik_oracle_")
for f in ("subject01_Setup_IK.xml", "subject01_walk1.trc"):
    shutil.copy(os.path.join(pipeline, f), work)
shutil.copy(model, os.path.join(work, "subject01_simbody.osim"))

os.chdir(work)  # the setup names its files relative to its own folder
# The setup as it is (accuracy 1e-5), then converged further (accuracy 1e-9): OpenSim's
# optimizer stops at its accuracy, and the converged run is what tight tolerances compare to.
for accuracy, suffix in ((None, ""), (1e-9, "_accuracy1e-9")):
    tool = opensim.InverseKinematicsTool("subject01_Setup_IK.xml")
    if accuracy is not None:
        tool.set_accuracy(accuracy)
    tool.run()
    for f in ("subject01_walk1_ik.mot", "subject01_ik_marker_errors.sto"):
        dst = os.path.join(out, f.replace(".", suffix + ".", 1))
        shutil.copy(os.path.join(work, f), dst)
        print("wrote", dst)
print("OpenSim", opensim.GetVersion())
shutil.rmtree(work)
