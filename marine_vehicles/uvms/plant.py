"""Plant core of the UVMS (seed 003 eq. (7); README.md, "Model"): ``derivative(t, x, u, params)`` stepped by
:func:`plant_sim_node.integration.rk4_integrate` (the one fixed-step RK4).

State x (model order, :data:`STATE_NAMES`): [x, y, theta0, theta1, theta2, and their rates].
Input u: actuator efforts [thruster1, thruster2, thruster3 (N), joint1, joint2 (N m)], limited on
the command itself and held over the control period (zero-order hold).  The disturbance (our reading of
the OCR), d(t) = A sin(w (t - t0)) on every generalized coordinate, enters eq. (7) as printed:
M q_ddot = tau + Q_hydro - C q_dot - g - d(t).  Time is an integer count of nanoseconds.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from marine_msgs_py.arrays import finite_array
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import (
    ParameterSpec,
    check_entries,
    resolve_parameters,
    vector_parameter,
    vehicle_file_parameter,
)
from marine_msgs_py.timeutil import ns_from_seconds
from marine_vehicles.uvms.description import COORDINATE_NAMES, UVMSDescription, load_uvms_description, model_from_paper
from marine_vehicles.uvms.model import UVMSModel, check_variant
from plant_sim_node.integration import rk4_integrate
from plant_sim_node.sim_clock import SimClock, check_step_timing, substeps_per_period

__all__ = [
    "PLANT_PARAMETERS",
    "STATE_NAMES",
    "UVMSDisturbance",
    "UVMSPlant",
    "UVMSPlantConfig",
    "UVMSPlantParams",
    "derivative",
]

#: Names of the state vector entries, model order.
STATE_NAMES = (*COORDINATE_NAMES, *(f"{n}_dot" for n in COORDINATE_NAMES))
POSITION = slice(0, 5)
VELOCITY = slice(5, 10)

PLANT_PARAMETERS: tuple[ParameterSpec, ...] = (
    vehicle_file_parameter("uvms.yaml"),
    ParameterSpec("variant", "physical", "'physical' (buoyancy, drag, neutral ballast) or 'replica' (gravity only)"),
    ParameterSpec("control_period", 0.001, "control period (s): the command is held over it", 1e-5, 1.0),
    ParameterSpec("integration_step", 0.001, "RK4 step (s); must divide the control period", 1e-6, 1.0),
    ParameterSpec("duration", 10.0, "simulated time (s)", 0.0, 1e6),
    ParameterSpec(
        "initial_position",
        [math.pi / 6, math.pi / 4, math.pi / 6, 0.05, 0.05],
        "paper order [theta0 theta1 theta2 (rad) x y (m)] (the seed 003 set-point case)",
    ),
    ParameterSpec("initial_velocity", [0.0] * 5, "paper order rates (rad/s, m/s)"),
    ParameterSpec("max_thrust", 500.0, "|T_i| limit per thruster (N); 0 = no limit", 0.0, 1e9),
    ParameterSpec("max_joint_torque", 20.0, "|tau_i| limit per joint (N m); 0 = no limit", 0.0, 1e9),
    ParameterSpec("disturbance.amplitude", 0.5, "A of d(t) = A sin(w (t - t0)) on every coordinate (N, N m)"),
    ParameterSpec("disturbance.frequency", math.pi / 20.0, "w of d(t) (rad/s)", 0.0, 1e6),
    ParameterSpec("disturbance.delay", 20.0, "t0 of d(t) (s)", -1e6, 1e6),
)


@dataclass(frozen=True)
class UVMSDisturbance:
    """d(t) = A sin(w (t - t0)) on every generalized coordinate (our reading of the OCR's
    "0.5 sin(pi (t - 20)/20)"; README.md, "Uncertainty and disturbance")."""

    amplitude: float
    frequency: float
    delay: float

    def at(self, t: float) -> float:
        """d(t), the same on all five coordinates."""
        return self.amplitude * math.sin(self.frequency * (t - self.delay))


@dataclass(frozen=True)
class UVMSPlantParams:
    """What :func:`derivative` needs: the true model and the disturbance."""

    model: UVMSModel
    disturbance: UVMSDisturbance


def derivative(t: float, x: Sequence[float], u: Sequence[float], params: UVMSPlantParams) -> list[float]:
    """x_dot of eq. (7) for actuator efforts ``u`` (already limited), plain floats."""
    v = list(x[VELOCITY])
    model = params.model
    tau = model.description.generalized_force(float(x[2]), u) - params.disturbance.at(t)
    return [*v, *model.forward_dynamics(np.array(x[POSITION], dtype=float), np.array(v), tau).tolist()]


#: The paper's order of the initial-state parameters (model_from_paper maps it to the model's).
_PAPER_LABELS = ("theta0", "theta1", "theta2", "x", "y")


@dataclass(frozen=True)
class UVMSPlantConfig:
    """Validated plant parameters (limits 0 = unlimited, stored as inf); checked in ``__post_init__``."""

    description: UVMSDescription
    variant: str
    control_period_ns: int
    substeps: int
    duration_ns: int
    initial_state: np.ndarray  # model order, 10 values
    limits: np.ndarray  # actuator order, 5 values
    disturbance: UVMSDisturbance

    PARAMETERS = PLANT_PARAMETERS

    def __post_init__(self) -> None:
        """Refuses a config that breaks the plant's rules, however it is built."""
        check_variant(self.variant)
        check_step_timing(self.control_period_ns, self.substeps, self.duration_ns)
        if np.shape(self.initial_state) != (10,) or not np.all(np.isfinite(self.initial_state)):
            msg = f"parameters 'initial_position' / 'initial_velocity' = {self.initial_state} must be 10 finite values"
            raise ParameterError(msg)
        check_entries("limits", tuple(self.limits), self.description.actuator_names, "> 0")
        d = self.disturbance
        if not all(math.isfinite(x) for x in (d.amplitude, d.frequency, d.delay)):
            msg = f"parameters 'disturbance.*' = {d} must be finite"
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> UVMSPlantConfig:
        """From a flat parameter mapping (ParameterError naming the broken rule; checked in ``__post_init__``)."""
        p = resolve_parameters(PLANT_PARAMETERS, given)
        period_ns, substeps = substeps_per_period(p["control_period"], p["integration_step"])
        thrust = p["max_thrust"] or math.inf
        joint = p["max_joint_torque"] or math.inf
        state = np.concatenate([model_from_paper(np.array(vector_parameter(p, name, _PAPER_LABELS, broadcast=False)))
                                for name in ("initial_position", "initial_velocity")])
        return cls(
            description=load_uvms_description(p["vehicle_file"] or None),
            variant=p["variant"],
            control_period_ns=period_ns,
            substeps=substeps,
            duration_ns=ns_from_seconds(p["duration"]),
            initial_state=state,
            limits=np.array([thrust] * 3 + [joint] * 2),
            disturbance=UVMSDisturbance(p["disturbance.amplitude"], p["disturbance.frequency"], p["disturbance.delay"]),
        )


class UVMSPlant(SimClock):
    """The true plant: clips the command, holds it over one control period, RK4 substeps."""

    def __init__(self, config: UVMSPlantConfig) -> None:
        super().__init__(config.control_period_ns, config.duration_ns)
        self.config = config
        self.params = UVMSPlantParams(UVMSModel(config.description, variant=config.variant), config.disturbance)
        self.state = config.initial_state.copy()
        self.applied = np.zeros(5)
        self.saturated_steps = 0
        self._h = config.control_period_ns * 1e-9 / config.substeps

    def disturbance(self) -> float:
        """d(t_k), the same on every generalized coordinate (N, N m)."""
        return self.params.disturbance.at(self.time)

    def limit(self, command: Sequence[float] | np.ndarray) -> np.ndarray:
        """The command clipped to the actuator limits (MessageRejected on NaN/Inf or a wrong size)."""
        u = finite_array("actuator command", command, 5)
        return np.clip(u, -self.config.limits, self.config.limits)

    def step(self, command: Sequence[float] | np.ndarray) -> np.ndarray:
        """Apply ``command`` (limited) over [t_k, t_k+1); return the new state (model order)."""
        u = finite_array("actuator command", command, 5)
        applied = np.clip(u, -self.config.limits, self.config.limits)
        if np.any(applied != u):
            self.saturated_steps += 1
        x = rk4_integrate(derivative, self.time, self.state.tolist(), applied.tolist(), self.params, step=self._h,
                          steps=self.config.substeps)
        self.state = np.array(x)
        self.applied = applied
        self.advance()
        return self.state
