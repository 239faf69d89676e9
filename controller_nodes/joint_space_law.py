"""What the joint-space arm laws share: the step inputs and their checks, the output, the torque limits and
the nominal model (:class:`~controller_nodes.arm_models.JointSpaceModel`, injected) in :class:`JointSpaceLaw`.

Every law's ``step(stamp_ns, *, position, velocity, reference_position, reference_velocity,
reference_acceleration)`` validates its inputs here (six finite values each, a stamp later than the
previous one: MessageRejected otherwise, nothing changed) and returns a :class:`JointControlOutput`.
The torque it returns is already clipped to the arm's limits (actuator limits on the command itself);
``demanded`` keeps the unclipped value.  The laws: :mod:`controller_nodes.ftppsmc_is`,
:mod:`controller_nodes.nftsmc`, :mod:`controller_nodes.aftsmc`.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple, Protocol

import numpy as np

from controller_nodes.arm_models import JointSpaceModel
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import finite_vector, stamp_ns_of

__all__ = ["JointControlOutput", "JointLaw", "JointSpaceLaw", "StepClock", "StepInputs", "check_inputs",
           "check_six", "six"]


class JointControlOutput(NamedTuple):
    """One control step of a joint-space law (joint1..joint6).  ``lower`` / ``upper`` / ``auxiliary`` are
    None for the laws without a funnel or an anti-windup state (the baselines)."""

    stamp_ns: int
    torque: tuple[float, ...]              # N m, clipped to the torque limits (what is published)
    demanded: tuple[float, ...]            # before clipping
    surface: tuple[float, ...]             # sliding variable s per joint
    lower: tuple[float, ...] | None        # funnel: e = q - q_d must stay above -lower (rad)
    upper: tuple[float, ...] | None        # funnel: e must stay below upper (rad)
    auxiliary: tuple[float, ...] | None    # anti-windup state zeta


class JointLaw(Protocol):
    """A joint-space law: joint torques from the joint state and the joint reference."""

    #: True if its outputs carry the funnel and the anti-windup state.
    has_funnel: bool

    def step(self, stamp_ns: int, *, position: Sequence[float], velocity: Sequence[float],
             reference_position: Sequence[float], reference_velocity: Sequence[float],
             reference_acceleration: Sequence[float]) -> JointControlOutput:
        """q, qdot (rad, rad/s) and q_d, qdot_d, qddot_d, six values each."""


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


class JointSpaceLaw:
    """What every joint-space law holds: the nominal model, the torque limits and the stamp clock;
    :meth:`computed_torque` is the baselines' output stage."""

    has_funnel = False

    def __init__(self, model: JointSpaceModel) -> None:
        self.nominal = model
        self.limit = np.asarray(model.torque_limit, dtype=float)
        self.limits = tuple(self.limit.tolist())
        self.clock = StepClock()

    def clip(self, demanded: Sequence[float]) -> list[float]:
        """``demanded`` clipped to the torque limits, element by element."""
        return [min(max(d, -lim), lim) for d, lim in zip(demanded, self.limits)]

    def computed_torque(self, stamp_ns: int, x: StepInputs, error_acceleration: Sequence[float],
                        surface: Sequence[float], law: str) -> JointControlOutput:
        """tau = M0 (qddot_d + e_ddot) + n0 clipped; MessageRejected (nothing committed) if not finite."""
        mass, bias = self.nominal.mass_and_bias(x.q, x.qdot)
        demanded = (mass.dot(x.qddot_d + error_acceleration) + bias).tolist()
        if not all(map(math.isfinite, demanded)):
            msg = f"{law} produced a non-finite torque at {stamp_ns} ns: step rejected"
            raise MessageRejected(msg)
        self.clock.commit(stamp_ns)
        return JointControlOutput(stamp_ns, tuple(self.clip(demanded)), tuple(demanded), tuple(surface),
                                  None, None, None)
