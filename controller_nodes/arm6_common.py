"""What the three seed 000 arm laws share: the step inputs and their checks, the output, the
torque limits and the nominal model (SPEC 8.4) in :class:`NominalLaw`.

Every law's ``step(stamp_ns, *, position, velocity, reference_position, reference_velocity,
reference_acceleration)`` validates its inputs here (six finite values each, a stamp later than
the previous one: MessageRejected otherwise, nothing changed) and returns a
:class:`~controller_nodes.contracts.Arm6ControlOutput`.
The torque it returns is already clipped to the arm's limits (actuator limits on the command
itself); ``demanded`` keeps the unclipped value.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np

from controller_nodes.contracts import Arm6ControlOutput
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import finite_vector, stamp_ns_of
from marine_vehicles.arm6.description import Arm6Description, load_arm6_description
from marine_vehicles.arm6.nominal import NominalArm6

__all__ = ["NominalLaw", "StepInputs", "StepClock", "check_inputs", "check_six", "six", "torque_limits"]


class StepInputs(NamedTuple):
    """Validated step inputs as arrays."""

    q: np.ndarray
    qdot: np.ndarray
    q_d: np.ndarray
    qdot_d: np.ndarray
    qddot_d: np.ndarray


_FLOAT = {float}
_INPUT_NAMES = ("joint position", "joint velocity", "reference position", "reference velocity",
                "reference acceleration")


def check_inputs(position: Sequence[float], velocity: Sequence[float], reference_position: Sequence[float],
                 reference_velocity: Sequence[float], reference_acceleration: Sequence[float]) -> StepInputs:
    """Six finite values each (MessageRejected naming the input otherwise).

    The common case (five lists or tuples of six finite Python floats) is checked in one pass and
    converted by one ``np.array``; anything else goes through ``finite_vector`` per input.
    """
    groups = (position, velocity, reference_position, reference_velocity, reference_acceleration)
    flat: list[float] = []
    for values in groups:
        if type(values) not in (list, tuple) or len(values) != 6:
            break
        flat.extend(values)
    else:
        if set(map(type, flat)) == _FLOAT and all(map(math.isfinite, flat)):
            return StepInputs(*np.array(flat).reshape(5, 6))
    return StepInputs(*(np.array(finite_vector(name, tuple(values), 6)) for name, values in zip(_INPUT_NAMES, groups)))


class StepClock:
    """Stamps of one law: t since the first step and dt since the previous one (0 on the first)."""

    def __init__(self) -> None:
        self.first_ns: int | None = None
        self.last_ns: int | None = None

    def peek(self, stamp_ns: int) -> tuple[float, float]:
        """(t, dt) of ``stamp_ns`` without committing; MessageRejected unless it is later than the last."""
        stamp = stamp_ns_of(stamp_ns)
        if self.last_ns is not None and stamp <= self.last_ns:
            msg = f"law step stamp {stamp} ns is not after the previous {self.last_ns} ns"
            raise MessageRejected(msg)
        first = stamp if self.first_ns is None else self.first_ns
        dt = 0.0 if self.last_ns is None else (stamp - self.last_ns) * 1e-9
        return (stamp - first) * 1e-9, dt

    def commit(self, stamp_ns: int) -> None:
        """The step of ``stamp_ns`` went through."""
        if self.first_ns is None:
            self.first_ns = stamp_ns
        self.last_ns = stamp_ns


def six(p: Mapping[str, Any], name: str) -> np.ndarray:
    """Parameter ``name`` as 6 floats (ParameterError otherwise)."""
    value = p[name]
    if len(value) != 6:
        msg = f"parameter '{name}' has {len(value)} values, expected 6 (joint1..joint6)"
        raise ParameterError(msg)
    return np.array(value, dtype=float)


def check_six(name: str, values: Any, rule: str) -> None:
    """ParameterError unless ``values`` are 6 numbers that all satisfy ``rule`` ("> 0" or ">= 0")."""
    array = np.asarray(values, dtype=float)
    ok = array.shape == (6,) and bool(np.all(array > 0.0) if rule == "> 0" else np.all(array >= 0.0))
    if not ok:
        msg = f"parameter '{name}' = {array.tolist()} breaks the rule 6 values {rule}"
        raise ParameterError(msg)


def torque_limits(description: Arm6Description) -> np.ndarray:
    """The arm's joint torque limits (N m)."""
    return np.asarray(description.torque_limit, dtype=float)


class NominalLaw:
    """What every arm law holds: the nominal model of its vehicle file, the torque limits and the
    stamp clock; :meth:`computed_torque` is the baselines' output stage."""

    def __init__(self, vehicle_file: str) -> None:
        description = load_arm6_description(vehicle_file or None)
        self.nominal = NominalArm6(description)
        self.limit = torque_limits(description)
        self.limits = tuple(self.limit.tolist())
        self.clock = StepClock()

    def clip(self, demanded: Sequence[float]) -> list[float]:
        """``demanded`` clipped to the torque limits, element by element."""
        return [min(max(d, -lim), lim) for d, lim in zip(demanded, self.limits)]

    def computed_torque(self, stamp_ns: int, x: StepInputs, error_acceleration: Sequence[float],
                        surface: Sequence[float], law: str) -> Arm6ControlOutput:
        """tau = M0 (qddot_d + e_ddot) + n0 clipped; MessageRejected (nothing committed) if not finite."""
        mass, bias = self.nominal.mass_and_bias(x.q, x.qdot)
        demanded = (mass.dot(x.qddot_d + error_acceleration) + bias).tolist()
        if not all(map(math.isfinite, demanded)):
            msg = f"{law} produced a non-finite torque at {stamp_ns} ns: step rejected"
            raise MessageRejected(msg)
        self.clock.commit(stamp_ns)
        return Arm6ControlOutput(stamp_ns, tuple(self.clip(demanded)), tuple(demanded), tuple(surface),
                                 None, None, None)
