"""pytest suite of the Python module (run by ctest: python.pytest)."""
import math
import os
import subprocess

import numpy as np
import pytest

import gaitapp

SOURCE = os.environ.get("GAITAPP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BUNDLED = os.path.join(SOURCE, "models", "osim", "komura2004_29dof86.osim")
SHARED = os.path.join(os.environ.get("GAITAPP_SHARED_DIR", os.path.join(SOURCE, "..", "shared")), "reference", "opensim46")
# Under GAITAPP_REQUIRE_SHARED=1 (.ci/run) a missing ../shared fails instead of skipping.
need_shared = pytest.mark.skipif(not os.path.isdir(SHARED) and os.environ.get("GAITAPP_REQUIRE_SHARED") != "1",
                                 reason="../shared/reference is absent (not part of the project)")


@pytest.fixture(scope="module")
def model():
    return gaitapp.Model(BUNDLED)


def test_version_matches_the_executable():
    exe = os.environ.get("GAITAPP_EXE")
    if not exe:
        pytest.skip("GAITAPP_EXE not set")
    out = subprocess.run([exe, "--version"], capture_output=True, text=True).stdout.strip()
    assert out == f"gaitapp {gaitapp.__version__} (git {gaitapp.git_revision})"


def test_model_names(model):
    assert len(model.coordinates) == 29
    assert len(model.muscles) == 86
    assert "glut_med1_r" in model.muscles
    assert model.bodies[0] == "ground"
    assert abs(model.mass - 75.1646) < 1e-3
    assert model.default_coordinates.shape == (29,)


def test_moment_arms_are_minus_dl_dq(model):
    rng = np.random.default_rng(1)
    q = np.tile(model.default_coordinates, (4, 1))
    k = model.coordinate("knee_angle_r")
    q[:, k] = rng.uniform(-1.5, 0, 4)
    lengths = model.muscle_lengths(q)
    arms = model.moment_arms(q)
    assert lengths.shape == (4, 86) and arms.shape == (4, 86, 29)
    h = 1e-6
    qp, qm = q.copy(), q.copy()
    qp[:, k] += h
    qm[:, k] -= h
    numeric = -(model.muscle_lengths(qp) - model.muscle_lengths(qm)) / (2 * h)
    assert np.max(np.abs(numeric - arms[:, :, k])) < 1e-7
    # a single pose as a 1-D array, and a list
    assert model.muscle_lengths(list(q[0])).shape == (1, 86)


def test_bad_poses_and_files_raise_value_errors(model):
    with pytest.raises(ValueError, match="29 coordinates"):
        model.muscle_lengths(np.zeros((2, 3)))
    with pytest.raises(gaitapp.InputError):
        gaitapp.Model("/nonexistent/model.osim")


def _swing(tmp_path, model):
    path = tmp_path / "swing.mot"
    t = np.linspace(0, 0.3, 31)
    q = np.tile(model.default_coordinates, (31, 1))
    q[:, model.coordinate("pelvis_ty")] = 0.95
    q[:, model.coordinate("knee_angle_r")] = -0.5 + 0.3 * np.sin(6 * t)
    with open(path, "w") as f:
        f.write(f"Coordinates\nversion=1\nnRows=31\nnColumns={q.shape[1] + 1}\ninDegrees=no\nendheader\n")
        f.write("\t".join(["time"] + model.coordinates) + "\n")
        for i in range(31):
            f.write("\t".join(repr(float(v)) for v in [t[i]] + list(q[i])) + "\n")
    return str(path)


def test_inverse_dynamics_of_a_knee_swing(tmp_path, model):
    r = gaitapp.inverse_dynamics(model, _swing(tmp_path, model))
    assert r.tau.shape == (31, 29)
    knee = r["knee_angle_r"]
    assert np.ptp(knee) > 0.1 and np.all(np.isfinite(r.tau))
    assert np.max(np.abs(r["hip_flexion_l"] - r["hip_flexion_l"][0])) < np.ptp(knee)  # the other leg is still


@need_shared
def test_static_optimization_of_subject01_matches_opensim():
    d = os.path.join(SHARED, "subject01_walk1")
    m = gaitapp.Model(os.path.join(SHARED, "models", "subject01_simbody_adjusted.osim"))
    so = gaitapp.static_optimization(m, os.path.join(d, "subject01_walk1_ik.mot"),
                                     external_loads=os.path.join(d, "subject01_walk1_grf.xml"),
                                     actuators=os.path.join(d, "gait2392_SO_Residual_Actuators.xml"),
                                     lowpass=6, start=0.6, end=1.2)
    ref = gaitapp.Storage.read(os.path.join(d, "subject01_walk1_StaticOptimization_activation.sto"))
    assert so.infeasible == []
    n = min(len(so.time), len(ref.time))
    assert n >= 36
    j = so.muscles.index("glut_med1_r")
    ours = so.activation[:, j]
    theirs = np.interp(so.time, ref.time, ref["glut_med1_r"])
    assert np.max(np.abs(ours - theirs)) < 0.01
    assert so["glut_med1_r"].shape == so.time.shape


@need_shared
def test_static_optimization_tendon_option():
    d = os.path.join(SHARED, "subject01_walk1")
    m = gaitapp.Model(os.path.join(SHARED, "models", "subject01_simbody_adjusted.osim"))
    args = dict(external_loads=os.path.join(d, "subject01_walk1_grf.xml"),
                actuators=os.path.join(d, "gait2392_SO_Residual_Actuators.xml"), lowpass=6, start=0.6, end=0.7)
    rigid = gaitapp.static_optimization(m, os.path.join(d, "subject01_walk1_ik.mot"), **args)
    # gait2392's Thelen muscles have no compliant tendon here: the option adds their passive force.
    compliant = gaitapp.static_optimization(m, os.path.join(d, "subject01_walk1_ik.mot"), tendon="compliant", **args)
    assert compliant.activation.shape == rigid.activation.shape
    assert np.max(np.abs(compliant.activation - rigid.activation)) > 1e-6
    with pytest.raises(ValueError, match="tendon"):
        gaitapp.static_optimization(m, os.path.join(d, "subject01_walk1_ik.mot"), tendon="elastic", **args)


def test_run_study_reads_typed_results(tmp_path):
    if not os.environ.get("GAITAPP_EXE"):
        pytest.skip("GAITAPP_EXE not set")
    study = os.path.join(SOURCE, "examples", "normal_gait", "study.xml")
    r = gaitapp.run_study(study, out=str(tmp_path / "normal"), threads=1)
    assert r.summary["schema_version"] == 2  # 2: each gait has its issue-17 `metrics` block
    assert r.summary["normal"]["metrics"]["cycle_time_s"] > 0
    assert r.summary["gaitapp_version"] == gaitapp.__version__
    assert r.pathological is None
    f = r.normal.muscle_forces
    assert f.data.shape[1] == 86 and len(f.time) > 10
    assert np.all(f.data >= 0)
    assert r.normal.motion.header.get("gaitapp_version", "").startswith(gaitapp.__version__)


def test_run_study_bad_file_raises_input_error(tmp_path):
    if not os.environ.get("GAITAPP_EXE"):
        pytest.skip("GAITAPP_EXE not set")
    bad = tmp_path / "bad.xml"
    bad.write_text("<GaitStudy><nonsense/></GaitStudy>")
    with pytest.raises(gaitapp.InputError, match="bad.xml"):
        gaitapp.run_study(str(bad), out=str(tmp_path / "o"))
