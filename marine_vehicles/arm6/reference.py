"""Reference generator of the seed 000 arm (the two cases of seed 000 section 4, README.md "Scenarios").

Two trajectories, chosen by ``trajectory``:

* ``joint_step``: q_d = ``step.target`` from t = 0 (``arm6_step``: all joints 0 -> 0.8 rad),
  qdot_d = qddot_d = 0;
* ``ee_helix``: the end-effector helix x = cx + R cos(wt), y = cy + R sin(wt),
  z = cz + A_z sin(w t / 2), tool orientation fixed (``helix.rpy``; default tool z pointing down),
  joint references by damped-least-squares IK on Pinocchio (warm-started from the previous
  solution, angles wrapped, clipped to ``joint_lower`` / ``joint_upper``), qdot_d = J^+ V_d and
  qddot_d = J^+ (A_d - Jdot qdot_d).  A target the IK does not reach within ``ik.tolerance`` is
  reported (``reachable`` False, ``unreachable_count``) and the last reached joint reference is
  held with zero rate and acceleration.

Every sample also carries the desired tool pose (FK of q_d in ``joint_step``, the helix point in
``ee_helix``) for the ``ee_pose/desired`` topic.  It needs the arm's kinematics (Pinocchio), so it lives
with the arm; the reference role (roles.py) wraps it.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import stamp_ns_of
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters, vehicle_file_parameter
from marine_vehicles.arm6.description import load_arm6_description
from marine_vehicles.arm6.kinematics import Arm6Kinematics, quaternion_from_rotation, rotation_from_rpy

__all__ = ["ARM6_REFERENCE_PARAMETERS", "Arm6Reference", "Arm6ReferenceConfig", "Arm6ReferenceSample"]

_PI = math.pi
MODES = ("joint_step", "ee_helix")

ARM6_REFERENCE_PARAMETERS: tuple[ParameterSpec, ...] = (
    vehicle_file_parameter("marine_vehicles/arm6/arm6.yaml"),
    ParameterSpec("trajectory", "joint_step", f"reference trajectory, one of {MODES}"),
    ParameterSpec("step.target", [0.8] * 6, "joint_step: q_d joint1..joint6 (rad)"),
    ParameterSpec("helix.centre", [0.75, 0.0, -0.20], "ee_helix: (cx, cy, cz) in the arm base frame (m)"),
    ParameterSpec("helix.radius", 0.15, "ee_helix: R (m)", 0.0, 2.0),
    ParameterSpec("helix.z_amplitude", 0.10, "ee_helix: A_z (m)", 0.0, 2.0),
    ParameterSpec("helix.omega", 2.0 * _PI / 5.0, "ee_helix: w (rad/s)", 0.0, 100.0),
    ParameterSpec("helix.rpy", [_PI, 0.0, 0.0], "ee_helix: tool orientation roll, pitch, yaw (rad); default: z down"),
    ParameterSpec("ik.seed", [0.0, 0.3, 1.8, 0.0, 0.6, 0.0], "ee_helix: IK start at t = 0 (picks the elbow-up branch)"),
    ParameterSpec("ik.damping", 1e-3, "DLS damping lambda", 0.0, 10.0),
    ParameterSpec("ik.tolerance", 1e-9, "IK residual |log6| below which the target is reached", 1e-14, 1.0),
    ParameterSpec("ik.max_iterations", 50, "IK iterations per sample", 1, 10000),
    ParameterSpec("joint_lower", [-_PI] * 6, "lower joint limits (rad), within [-pi, pi]"),
    ParameterSpec("joint_upper", [_PI] * 6, "upper joint limits (rad), within [-pi, pi]"),
)


class Arm6ReferenceSample(NamedTuple):
    """One reference sample at a stamp."""

    position: tuple[float, ...]
    velocity: tuple[float, ...]
    acceleration: tuple[float, ...]
    ee_position: tuple[float, float, float]
    ee_orientation: tuple[float, float, float, float]   # quaternion (x, y, z, w)
    reachable: bool
    ik_residual: float


def _vector(p: Mapping[str, Any], name: str, size: int) -> np.ndarray:
    value = p[name]
    if len(value) != size:
        msg = f"parameter '{name}' has {len(value)} values, expected {size}"
        raise ParameterError(msg)
    return np.array(value, dtype=float)


@dataclass(frozen=True)
class Arm6ReferenceConfig:
    """Validated reference parameters."""

    vehicle_file: str
    trajectory: str
    target: np.ndarray
    centre: np.ndarray
    radius: float
    z_amplitude: float
    omega: float
    rotation: np.ndarray
    seed: np.ndarray
    damping: float
    tolerance: float
    max_iterations: int
    lower: np.ndarray
    upper: np.ndarray

    PARAMETERS = ARM6_REFERENCE_PARAMETERS

    def __post_init__(self) -> None:
        """Refuses a reference that breaks its rules (however the config is built)."""
        if self.trajectory not in MODES:
            msg = f"parameter 'trajectory' = {self.trajectory!r} breaks the rule trajectory in {MODES}"
            raise ParameterError(msg)
        for name, value, size in (("step.target", self.target, 6), ("helix.centre", self.centre, 3),
                                  ("ik.seed", self.seed, 6), ("joint_lower", self.lower, 6),
                                  ("joint_upper", self.upper, 6)):
            array = np.asarray(value, dtype=float)
            if array.shape != (size,) or not np.all(np.isfinite(array)):
                msg = f"parameter '{name}' = {array.tolist()} breaks the rule {size} finite values"
                raise ParameterError(msg)
        lower, upper = np.asarray(self.lower, dtype=float), np.asarray(self.upper, dtype=float)
        if np.any(lower >= upper) or np.any(lower < -_PI) or np.any(upper > _PI):
            msg = (f"parameters 'joint_lower' {lower.tolist()} / 'joint_upper' {upper.tolist()} break "
                   "-pi <= lower < upper <= pi")
            raise ParameterError(msg)
        target = np.asarray(self.target, dtype=float)
        if np.any(target < lower) or np.any(target > upper):
            msg = f"parameter 'step.target' = {target.tolist()} lies outside the joint limits"
            raise ParameterError(msg)
        rotation = np.asarray(self.rotation, dtype=float)
        if rotation.shape != (3, 3) or not np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-9):
            msg = "the tool rotation (parameter 'helix.rpy') is not a 3x3 rotation matrix"
            raise ParameterError(msg)
        ranges = (("helix.radius", self.radius, 0.0), ("helix.z_amplitude", self.z_amplitude, 0.0),
                  ("helix.omega", self.omega, 0.0), ("ik.damping", self.damping, 0.0))
        for name, number, least in ranges:
            if not (math.isfinite(number) and number >= least):
                msg = f"parameter '{name}' = {number} breaks the rule finite and >= {least}"
                raise ParameterError(msg)
        if not (self.tolerance > 0.0 and self.max_iterations >= 1):
            msg = (f"parameters 'ik.tolerance' / 'ik.max_iterations' = {self.tolerance} / {self.max_iterations} "
                   "break the rule tolerance > 0, max_iterations >= 1")
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> Arm6ReferenceConfig:
        """Build from a flat parameter mapping (checked in ``__post_init__``)."""
        p = resolve_parameters(ARM6_REFERENCE_PARAMETERS, given)
        return cls(vehicle_file=p["vehicle_file"], trajectory=p["trajectory"], target=_vector(p, "step.target", 6),
                   centre=_vector(p, "helix.centre", 3), radius=p["helix.radius"], z_amplitude=p["helix.z_amplitude"],
                   omega=p["helix.omega"], rotation=rotation_from_rpy(*_vector(p, "helix.rpy", 3)),
                   seed=_vector(p, "ik.seed", 6), damping=p["ik.damping"], tolerance=p["ik.tolerance"],
                   max_iterations=int(p["ik.max_iterations"]), lower=_vector(p, "joint_lower", 6),
                   upper=_vector(p, "joint_upper", 6))


class Arm6Reference:
    """Samples the reference at a stamp; see the module docstring."""

    def __init__(self, config: Arm6ReferenceConfig) -> None:
        self.config = config
        self.kinematics = Arm6Kinematics(load_arm6_description(config.vehicle_file or None))
        self._last_q = config.seed.copy()
        self._last_stamp: int | None = None
        self.unreachable_count = 0
        self._quaternion = quaternion_from_rotation(config.rotation)

    def helix(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Desired tool position, velocity and acceleration of the helix at time t."""
        c = self.config
        w, r, az = c.omega, c.radius, c.z_amplitude
        cw, sw = math.cos(w * t), math.sin(w * t)
        ch, sh = math.cos(0.5 * w * t), math.sin(0.5 * w * t)
        position = c.centre + np.array([r * cw, r * sw, az * sh])
        velocity = np.array([-r * w * sw, r * w * cw, 0.5 * az * w * ch])
        acceleration = np.array([-r * w * w * cw, -r * w * w * sw, -0.25 * az * w * w * sh])
        return position, velocity, acceleration

    def step(self, stamp_ns: int) -> Arm6ReferenceSample:
        """The reference at ``stamp_ns``; MessageRejected for a stamp not after the previous one."""
        stamp = stamp_ns_of(stamp_ns)
        if self._last_stamp is not None and stamp <= self._last_stamp:
            msg = f"reference stamp {stamp} ns is not after {self._last_stamp} ns"
            raise MessageRejected(msg)
        self._last_stamp = stamp
        t = stamp * 1e-9
        c = self.config
        if c.trajectory == "joint_step":
            position, rotation = self.kinematics.tool_pose(c.target)
            zero = (0.0,) * 6
            return Arm6ReferenceSample(tuple(c.target.tolist()), zero, zero, tuple(position.tolist()),
                                       quaternion_from_rotation(rotation), True, 0.0)
        return self._helix_sample(t)

    def _helix_sample(self, t: float) -> Arm6ReferenceSample:
        c = self.config
        position, velocity, acceleration = self.helix(t)
        result = self.kinematics.solve(position, c.rotation, self._last_q, lower=c.lower, upper=c.upper,
                                       damping=c.damping, tolerance=c.tolerance, max_iterations=c.max_iterations)
        ee = tuple(position.tolist())
        if not result.converged:
            self.unreachable_count += 1
            zero = (0.0,) * 6
            return Arm6ReferenceSample(tuple(self._last_q.tolist()), zero, zero, ee, self._quaternion, False,
                                       result.residual)
        self._last_q = result.q
        zero3 = np.zeros(3)
        qdot, qddot = self.kinematics.rates(result.q, velocity, zero3, acceleration, zero3, c.damping * 1e-3)
        return Arm6ReferenceSample(tuple(result.q.tolist()), tuple(qdot.tolist()), tuple(qddot.tolist()), ee,
                                   self._quaternion, True, result.residual)
