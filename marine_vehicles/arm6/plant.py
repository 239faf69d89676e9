"""Plant core of the seed 000 arm (README.md "Model"): ``derivative(t, x, u, params)`` stepped by the shared
RK4 (:func:`plant_sim_node.integration.rk4_integrate`), and the real-time fail-safe that holds it.

State layout (named, :data:`STATE_NAMES`): x = [q1..q6, qdot1..qdot6] (rad, rad/s); input u = the
saturated joint torque command (N m), held over the control period (zero-order hold).  The joint
torque that drives the arm is u - tau_f(qdot) + d(t) (README.md eq. (6)): Stribeck + viscous friction
tau_f = (Fc + (Fs - Fc) exp(-(qdot / v_s)^2)) tanh(qdot / v_t) + Fv qdot and the disturbance
d_i(t) = A_i (sin(t + 0.5 (i - 1)) + 0.3 sin 5t).  Angles are wrapped to [-pi, pi) after each
control period (joint limits +-pi).

Real-time fail-safe (:class:`HoldPositionPD`): zero torque would let the arm fall (its weight exceeds its
buoyancy), so when the commands stop the plant holds the position it had when they stopped::

    tau = clip(Kp (q_hold - q) - Kd qdot, -f tau_max, f tau_max)

with q_hold - q wrapped, Kp = ``fail_safe.kp``, Kd = ``fail_safe.kd`` (per joint) and f =
``fail_safe.torque_fraction`` of the arm's torque limits.  The defaults hold the resting arm against its
reduced-gravity load (at most about 60 N m on joint 2) within a few centiradians.  No rclpy here: the
plant component (roles.py) drives both.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters, vector_parameter, vehicle_file_parameter
from marine_msgs_py.timeutil import ns_from_seconds
from marine_vehicles.arm6.description import Arm6Description, load_arm6_description
from marine_vehicles.arm6.kinematics import Arm6Kinematics, quaternion_from_rotation
from marine_vehicles.arm6.model import ADDED_MASS_MODES, Arm6Dynamics
from plant_sim_node.integration import rk4_integrate
from plant_sim_node.sim_clock import SimClock, substeps_per_period

__all__ = [
    "ARM6_FAIL_SAFE_PARAMETERS", "ARM6_PLANT_PARAMETERS", "Arm6Plant", "Arm6PlantConfig", "Arm6PlantParams",
    "HoldPositionConfig", "HoldPositionPD", "POSITION", "STATE_NAMES", "VELOCITY", "derivative", "disturbance_torque",
    "friction_torque", "joint_torque",
]

#: Named state layout: positions then velocities.
STATE_NAMES: tuple[str, ...] = (*(f"q{i}" for i in range(1, 7)), *(f"qdot{i}" for i in range(1, 7)))
POSITION = slice(0, 6)
VELOCITY = slice(6, 12)
_MAX_STEP_NS = 1_000_000          # RK4 step <= 1 ms (README.md, "Model")
_PI, _TWO_PI = math.pi, 2.0 * math.pi

ARM6_PLANT_PARAMETERS: tuple[ParameterSpec, ...] = (
    vehicle_file_parameter("marine_vehicles/arm6/arm6.yaml"),
    ParameterSpec("control_period", 0.001, "control period (s): the torque is held over it (1 kHz)",
                  1e-4, 1.0),
    ParameterSpec("integration_step", 0.001, "RK4 step (s), <= 1 ms; must divide the control period",
                  1e-5, 0.001),
    ParameterSpec("duration", 3.0, "simulated time (s) after which the run ends", 0.0, 1e6),
    ParameterSpec("initial_position", [0.0] * 6, "q(0) joint1..joint6 (rad)"),
    ParameterSpec("initial_velocity", [0.0] * 6, "qdot(0) joint1..joint6 (rad/s)"),
    ParameterSpec("added_mass", "exact", "'exact' (M = CRBA + sum J^T A J, reference) or 'augmented' (fast variant)"),
    ParameterSpec("drag", True, "Morison drag on"),
    ParameterSpec("friction", True, "Stribeck + viscous joint friction on"),
    ParameterSpec("disturbance", True, "time-varying joint disturbance d(t) on"),
)


@dataclass(frozen=True)
class Arm6PlantParams:
    """What ``derivative`` needs: the dynamics and the joint-space coefficients (as float tuples:
    the friction and disturbance of six joints cost a third in plain floats of what numpy's
    per-call overhead costs)."""

    dynamics: Arm6Dynamics
    stribeck_velocity: float
    tanh_velocity: float
    harmonic_ratio: float
    harmonic_frequency: float
    #: per joint (Fc, Fs - Fc, Fv), zeros when friction is off
    friction_terms: tuple[tuple[float, float, float], ...]
    #: per joint (A, phase), zero amplitudes when the disturbance is off
    disturbance_terms: tuple[tuple[float, float], ...]

    @classmethod
    def build(cls, description: Arm6Description, *, added_mass: str = "exact", drag: bool = True,
              friction: bool = True, disturbance: bool = True) -> Arm6PlantParams:
        """Precompute the coefficients of ``description``."""
        d = description
        on, off = (1.0 if friction else 0.0), (1.0 if disturbance else 0.0)
        return cls(
            dynamics=Arm6Dynamics(d, added_mass=added_mass, drag=drag),  # type: ignore[arg-type]
            stribeck_velocity=d.stribeck_velocity,
            tanh_velocity=d.tanh_velocity,
            harmonic_ratio=d.disturbance_harmonic_ratio,
            harmonic_frequency=d.disturbance_harmonic_frequency,
            friction_terms=tuple((on * fc, on * ((d.static_ratio - 1.0) * fc), on * fv)
                                 for fc, fv in zip(d.coulomb, d.viscous)),
            disturbance_terms=tuple((off * a, d.disturbance_phase_step * i)
                                    for i, a in enumerate(d.disturbance_amplitude)),
        )


def _friction(qdot: Sequence[float], p: Arm6PlantParams) -> list[float]:
    vs, vt, exp, tanh = p.stribeck_velocity, p.tanh_velocity, math.exp, math.tanh
    return [(fc + fsc * exp(-(w / vs) * (w / vs))) * tanh(w / vt) + fv * w
            for (fc, fsc, fv), w in zip(p.friction_terms, qdot)]


def _disturbance(t: float, p: Arm6PlantParams) -> list[float]:
    harmonic, sin = p.harmonic_ratio * math.sin(p.harmonic_frequency * t), math.sin
    return [a * (sin(t + phase) + harmonic) for a, phase in p.disturbance_terms]


def friction_torque(qdot: Sequence[float], params: Arm6PlantParams) -> np.ndarray:
    """tau_f = (Fc + (Fs - Fc) exp(-(qdot / v_s)^2)) tanh(qdot / v_t) + Fv qdot (README.md eq. (7)); zeros when off."""
    return np.array(_friction(qdot, params))


def disturbance_torque(t: float, params: Arm6PlantParams) -> np.ndarray:
    """d_i(t) = A_i (sin(t + 0.5 (i - 1)) + 0.3 sin 5t) (README.md eq. (8)), N m; zeros when off."""
    return np.array(_disturbance(t, params))


def joint_torque(t: float, qdot: Sequence[float], u: Sequence[float], params: Arm6PlantParams) -> np.ndarray:
    """The torque that drives the joints: u - tau_f(qdot) + d(t) (terms switched off are 0).

    The plant's inner loop (four calls per step): the formulas of :func:`friction_torque` and
    :func:`disturbance_torque` fused into one loop over the joints, the same floats in the same order
    (composing the two lists costs about 7 % of an exact plant step; ``tests/vehicles/arm6/test_fast_path.py``
    checks the fused loop against the two formulas one after the other)."""
    p = params
    vs, vt, exp, tanh, sin = p.stribeck_velocity, p.tanh_velocity, math.exp, math.tanh, math.sin
    harmonic = p.harmonic_ratio * sin(p.harmonic_frequency * t)
    return np.array([c - ((fc + fsc * exp(-(w / vs) * (w / vs))) * tanh(w / vt) + fv * w)
                     + a * (sin(t + phase) + harmonic)
                     for c, w, (fc, fsc, fv), (a, phase) in zip(u, qdot, p.friction_terms, p.disturbance_terms)])


def derivative(t: float, x: Sequence[float], u: Sequence[float], params: Arm6PlantParams) -> tuple[float, ...]:
    """x_dot = [qdot, q_ddot] for the saturated torque command ``u`` held at time ``t``."""
    qdot = x[VELOCITY]
    state = np.array(x)
    qddot = params.dynamics.acceleration(state[POSITION], state[VELOCITY], joint_torque(t, qdot, u, params))
    return (*qdot, *qddot.tolist())


_JOINT_LABELS = tuple(f"joint{i}" for i in range(1, 7))


@dataclass(frozen=True)
class Arm6PlantConfig:
    """Validated plant parameters."""

    description: Arm6Description
    control_period_ns: int
    substeps: int
    duration_ns: int
    initial_state: tuple[float, ...]
    added_mass: str
    drag: bool
    friction: bool
    disturbance: bool

    PARAMETERS = ARM6_PLANT_PARAMETERS

    def __post_init__(self) -> None:
        """Refuses a plant that breaks its rules (however the config is built)."""
        if self.added_mass not in ADDED_MASS_MODES:
            msg = f"parameter 'added_mass' = {self.added_mass!r} breaks the rule added_mass in {ADDED_MASS_MODES}"
            raise ParameterError(msg)
        if not (self.control_period_ns > 0 and self.substeps >= 1 and self.duration_ns >= 0):
            msg = (f"control period {self.control_period_ns} ns / {self.substeps} substeps / duration "
                   f"{self.duration_ns} ns break the rule period > 0, substeps >= 1, duration >= 0")
            raise ParameterError(msg)
        if self.control_period_ns > _MAX_STEP_NS * self.substeps:
            msg = (f"parameter 'integration_step' = {self.control_period_ns / self.substeps * 1e-9} s breaks the rule "
                   "RK4 step <= 1 ms")
            raise ParameterError(msg)
        state = np.asarray(self.initial_state, dtype=float)
        if state.shape != (12,) or not np.all(np.isfinite(state)):
            msg = (f"parameters 'initial_position' / 'initial_velocity' = {state.tolist()} break the rule "
                   "6 finite values each")
            raise ParameterError(msg)
        if np.any(np.abs(state[POSITION]) > self.description.joint_limit):
            msg = (f"parameter 'initial_position' = {state[POSITION].tolist()} breaks the rule "
                   f"|q| <= {self.description.joint_limit}")
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> Arm6PlantConfig:
        """Build from a flat parameter mapping (checked in ``__post_init__``)."""
        p = resolve_parameters(ARM6_PLANT_PARAMETERS, given)
        period_ns, substeps = substeps_per_period(p["control_period"], p["integration_step"])
        q0, v0 = (np.array(vector_parameter(p, name, _JOINT_LABELS, broadcast=False))
                  for name in ("initial_position", "initial_velocity"))
        return cls(description=load_arm6_description(p["vehicle_file"] or None), control_period_ns=period_ns,
                   substeps=substeps, duration_ns=ns_from_seconds(p["duration"]),
                   initial_state=(*q0.tolist(), *v0.tolist()), added_mass=p["added_mass"], drag=p["drag"],
                   friction=p["friction"], disturbance=p["disturbance"])


class Arm6Plant(SimClock):
    """The true arm; :meth:`step` clips the command to the torque limits and integrates one period."""

    def __init__(self, config: Arm6PlantConfig) -> None:
        super().__init__(config.control_period_ns, config.duration_ns)
        self.config = config
        self.params = Arm6PlantParams.build(config.description, added_mass=config.added_mass, drag=config.drag,
                                            friction=config.friction, disturbance=config.disturbance)
        self.torque_limit = np.asarray(config.description.torque_limit, dtype=float)
        self._limits = tuple(self.torque_limit.tolist())
        self._substep = config.control_period_ns * 1e-9 / config.substeps     # RK4 step (s)
        self.state: tuple[float, ...] = config.initial_state
        self.applied_torque = np.zeros(6)
        self.saturated_steps = 0
        self.kinematics = Arm6Kinematics(config.description)

    # --- outputs ----------------------------------------------------------------------------
    @property
    def position(self) -> np.ndarray:
        """q (rad)."""
        return np.array(self.state[POSITION])

    @property
    def velocity(self) -> np.ndarray:
        """qdot (rad/s)."""
        return np.array(self.state[VELOCITY])

    def disturbance(self) -> np.ndarray:
        """d(t) at the current time (zeros when off), N m."""
        if not self.config.disturbance:
            return np.zeros(6)
        return disturbance_torque(self.time, self.params)

    def tool_pose(self) -> tuple[tuple[float, float, float], tuple[float, float, float, float]]:
        """Tool-frame position (m) and quaternion (x, y, z, w) in the arm base frame."""
        position, rotation = self.kinematics.tool_pose(self.position)
        x, y, z = position.tolist()
        return (x, y, z), quaternion_from_rotation(rotation)

    # --- stepping ---------------------------------------------------------------------------
    def step(self, command: Sequence[float] | np.ndarray) -> None:
        """Advance one control period holding ``command`` (N m), clipped to the torque limits."""
        values = command.tolist() if isinstance(command, np.ndarray) else tuple(command)
        tau = finite_vector("joint torque command", values, 6)
        applied = [min(max(c, -lim), lim) for c, lim in zip(tau, self._limits)]
        if applied != list(tau):
            self.saturated_steps += 1
        x = rk4_integrate(derivative, self.time, self.state, applied, self.params, step=self._substep,
                          steps=self.config.substeps)
        q = [(qi + _PI) % _TWO_PI - _PI for qi in x[POSITION]]
        self.state = (*q, *x[VELOCITY])
        self.applied_torque = np.array(applied)
        self.advance()


# --- real-time fail-safe (module docstring) -------------------------------------------------------
ARM6_FAIL_SAFE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("fail_safe.kp", [2000.0, 3000.0, 1500.0, 200.0, 200.0, 100.0],
                  "real-time fail-safe PD: Kp per joint (N m/rad)"),
    ParameterSpec("fail_safe.kd", [200.0, 300.0, 150.0, 10.0, 10.0, 5.0],
                  "real-time fail-safe PD: Kd per joint (N m s/rad)"),
    ParameterSpec("fail_safe.torque_fraction", 0.5,
                  "real-time fail-safe: fraction of the torque limits the PD may use", 0.0, 1.0),
)


@dataclass(frozen=True)
class HoldPositionConfig:
    """Validated fail-safe gains."""

    kp: np.ndarray
    kd: np.ndarray
    torque_fraction: float

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> HoldPositionConfig:
        """Build from a flat mapping; ParameterError names the rule broken."""
        p = resolve_parameters(ARM6_FAIL_SAFE_PARAMETERS, given)
        gains = {}
        for name in ("fail_safe.kp", "fail_safe.kd"):
            values = np.array(p[name], dtype=float)
            if values.shape != (6,) or np.any(values < 0.0):
                msg = f"parameter '{name}' = {list(p[name])} breaks the rule 6 values >= 0"
                raise ParameterError(msg)
            gains[name] = values
        return cls(gains["fail_safe.kp"], gains["fail_safe.kd"], p["fail_safe.torque_fraction"])


class HoldPositionPD:
    """tau = clip(Kp ssa(q_hold - q) - Kd qdot, +-f tau_max)."""

    def __init__(self, config: HoldPositionConfig, torque_limit: np.ndarray) -> None:
        self.config = config
        self.limit = config.torque_fraction * np.asarray(torque_limit, dtype=float)

    def torque(self, q_hold: np.ndarray, q: np.ndarray, qdot: np.ndarray) -> np.ndarray:
        """The holding torque (N m)."""
        error = (q_hold - q + np.pi) % (2.0 * np.pi) - np.pi
        return np.clip(self.config.kp * error - self.config.kd * qdot, -self.limit, self.limit)
