"""gaitapp from Python (docs/python.md).

    import gaitapp
    m = gaitapp.Model("subject01_simbody_adjusted.osim")
    lengths, arms = m.muscle_lengths(poses), m.moment_arms(poses)   # numpy in and out
    so = gaitapp.static_optimization(m, "ik.mot", external_loads="grf.xml", lowpass=6)
    study = gaitapp.run_study("examples/gmed_weakness/study.xml", out="out/gmed")

Arrays are numpy float64; coordinates are in the model's CoordinateSet order (Model.coordinates),
in rad or m. Bad input raises gaitapp.InputError (a ValueError) naming file, line and element.
"""
import json
import os
import shutil
import subprocess
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from . import _gaitapp
from ._gaitapp import InputError, NumericalError, read_storage  # noqa: F401

__version__ = _gaitapp.__version__
git_revision = _gaitapp.git_revision


class Model(_gaitapp.Model):
    """An OpenSim 4 model: names (coordinates, muscles, bodies, markers), mass, default pose."""

    def muscle_lengths(self, poses) -> np.ndarray:
        """Musculotendon lengths (m), shape (n, nmuscle), at poses of shape (n, ncoord) or (ncoord,)."""
        return self._geometry(poses)[0]

    def moment_arms(self, poses) -> np.ndarray:
        """Moment arms r = -dL/dq (m or -), shape (n, nmuscle, ncoord), OpenSim's definition."""
        return self._geometry(poses)[1]

    def coordinate(self, name: str) -> int:
        """Column of a coordinate in pose arrays."""
        return self.coordinates.index(name)

    def muscle(self, name: str) -> int:
        return self.muscles.index(name)


_FAR = 1e300


@dataclass
class InverseDynamics:
    time: np.ndarray          # (n,)
    q: np.ndarray             # (n, ncoord) the kinematics used, rad or m
    tau: np.ndarray           # (n, ncoord) generalized forces, N m or N
    coordinates: List[str]

    def __getitem__(self, coordinate: str) -> np.ndarray:
        return self.tau[:, self.coordinates.index(coordinate)]


def inverse_dynamics(model: Model, coordinates: str, external_loads: str = "", lowpass: float = -1,
                     start: float = -_FAR, end: float = _FAR) -> InverseDynamics:
    """OpenSim InverseDynamicsTool's answer for a coordinates file (.mot/.sto, degrees per its
    header), optional ExternalLoads XML and low-pass cut-off (Hz)."""
    d = model._inverse_dynamics(coordinates, external_loads or "", lowpass, start, end)
    return InverseDynamics(d["time"], d["q"], d["tau"], list(model.coordinates))


@dataclass
class StaticOptimization:
    time: np.ndarray          # (n,)
    muscles: List[str]
    actuators: List[str]
    activation: np.ndarray    # (n, nmuscle + nactuator): activations, then controls
    force: np.ndarray         # (n, nmuscle + nactuator): N (muscles), N or N m (actuators)
    tau: np.ndarray           # (n, ncoord) the inverse-dynamics torques met
    infeasible: List[str] = field(default_factory=list)

    def __getitem__(self, name: str) -> np.ndarray:
        """Force of a muscle or actuator over time."""
        return self.force[:, (self.muscles + self.actuators).index(name)]


def static_optimization(model: Model, coordinates: str, external_loads: str = "", actuators: str = "",
                        lowpass: float = -1, start: float = -_FAR, end: float = _FAR,
                        activation_exponent: float = 2, tendon: str = "rigid") -> StaticOptimization:
    """OpenSim's StaticOptimization over a motion: muscle activations and forces per frame.
    tendon="compliant": compliant-tendon muscles in fiber-tendon equilibrium (gaitapp so --tendon)."""
    d = model._static_optimization(coordinates, external_loads or "", actuators or "", lowpass, start, end,
                                   activation_exponent, tendon)
    return StaticOptimization(d["time"], list(d["muscles"]), list(d["actuators"]), d["activation"], d["force"],
                              d["tau"], list(d["infeasible"]))


@dataclass
class Storage:
    """An OpenSim .sto/.mot: time and one column per label."""
    name: str
    time: np.ndarray
    labels: List[str]
    data: np.ndarray
    header: Dict[str, str]

    def __getitem__(self, label: str) -> np.ndarray:
        return self.data[:, self.labels.index(label)]

    @staticmethod
    def read(path: str) -> "Storage":
        d = read_storage(path)
        return Storage(d["name"], d["time"], list(d["labels"]), d["data"], dict(d["header"]))


@dataclass
class Gait:
    """One simulated gait of a study (normal/ or pathological/)."""
    folder: str
    motion: Storage           # motion.mot: coordinates (degrees per its header)
    muscle_forces: Storage    # muscle_forces.sto, N
    joint_torques: Storage    # joint_torques.sto, N m


@dataclass
class StudyResult:
    folder: str
    summary: dict             # summary.json (schema_version, gaitapp_version, normal, optimization, ...)
    normal: Gait
    pathological: Optional[Gait]


def _gaitapp_exe() -> str:
    exe = os.environ.get("GAITAPP_EXE") or shutil.which("gaitapp")
    if not exe:
        raise FileNotFoundError("the gaitapp executable was not found (set GAITAPP_EXE or put it on PATH)")
    return exe


def _gait(folder: str) -> Optional[Gait]:
    if not os.path.isdir(folder):
        return None
    return Gait(folder, Storage.read(os.path.join(folder, "motion.mot")),
                Storage.read(os.path.join(folder, "muscle_forces.sto")),
                Storage.read(os.path.join(folder, "joint_torques.sto")))


def read_study(folder: str) -> StudyResult:
    """The results of a study run (its output folder) as typed objects."""
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    return StudyResult(folder, summary, _gait(os.path.join(folder, "normal")), _gait(os.path.join(folder, "pathological")))


def run_study(study: str, out: str, threads: int = 0, report: bool = False) -> StudyResult:
    """Runs `gaitapp STUDY.xml --out OUT` and reads its results. Raises InputError (exit
    status 2) or RuntimeError with gaitapp's one-line message."""
    args = [_gaitapp_exe(), study, "--out", out]
    if threads:
        args += ["--threads", str(threads)]
    if not report:
        args.append("--no-report")
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode == 2:
        raise InputError(p.stderr.strip())
    if p.returncode != 0:
        raise RuntimeError(f"gaitapp exited with status {p.returncode}: {p.stderr.strip()}")
    return read_study(out)
