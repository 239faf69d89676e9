"""Pieces shared by the multibody laws (seed 003's MS-ISMC and SMC): the law parameters every one has,
the gain-vector rule (parameter order in, model order out), the law output, the input checks, the config
rules (:func:`check_law_gains`) and the step every law shares (:class:`MultibodyLaw`: stamp order, input
checks, e = q_d - q, the nominal inverse dynamics of the law's commanded acceleration).

The model is the vehicle's nominal model (:class:`~controller_nodes.multibody_models.MultibodyModel`,
injected: seed 003's is the plant's model at 85 % of the true masses, inertias, volumes and Cd); the
laws use it only through ``inverse_dynamics`` (M0 a + C0 q_dot + g0 + D0 + B0 in one call).  No rclpy here.
"""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np

from controller_nodes.multibody_models import MultibodyModel
from marine_msgs_py.arrays import finite_array
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, check_entries
from marine_msgs_py.stamps import StampOrder

__all__ = [
    "LAW_PARAMETERS",
    "MultibodyLaw",
    "MultibodyLawInputs",
    "MultibodyLawOutput",
    "check_inputs",
    "check_law_gains",
    "ordered_gains",
]

#: What every multibody law declares besides its gains.
LAW_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("control_period", 0.001, "control period dt (s), for the rule dt rho / phi <= 0.5", 1e-6, 1.0),
)


class MultibodyLawOutput(NamedTuple):
    """Generalized force demand (model order; seed 003: F_x, F_y world, M0, tau1, tau2) and the sliding surfaces."""

    tau: np.ndarray
    surface: np.ndarray  # s per coordinate, model order


class MultibodyLawInputs(NamedTuple):
    """Checked inputs of one step (model order)."""

    position: np.ndarray
    velocity: np.ndarray
    reference_position: np.ndarray
    reference_velocity: np.ndarray
    reference_acceleration: np.ndarray


def ordered_gains(p: Mapping[str, Any], prefix: str, names: Sequence[str], model: MultibodyModel
                  ) -> dict[str, np.ndarray]:
    """Gain vectors ``prefix.name`` given in the parameter order (1 value broadcast), in model order."""
    n = model.nv
    out = {}
    for name in names:
        value = tuple(p[f"{prefix}.{name}"])
        if len(value) == 1:
            value = value * n
        if len(value) != n:
            msg = (f"parameter '{prefix}.{name}' has {len(value)} values, expected 1 or {n} "
                   "(one per coordinate, in the vehicle's parameter order)")
            raise ParameterError(msg)
        out[name] = model.from_parameter_order(value)
    return out


def check_law_gains(prefix: str, gains: Mapping[str, np.ndarray], *, control_period: float, rate: tuple[str, str],
                    model: MultibodyModel) -> None:
    """Every gain a positive vector (model order inside, named in the parameter order), and the discrete
    reaching rule dt gain / width <= 0.5 per coordinate for ``rate`` = (gain, width) (seed 003's tanh
    boundary layer sampled at dt)."""
    for name, value in gains.items():
        check_entries(f"{prefix}.{name}", tuple(model.to_parameter_order(value).tolist()), model.nv, "> 0")
    gain, width = rate
    worst = float(np.max(control_period * gains[gain] / gains[width]))
    if not worst <= 0.5:
        msg = (f"parameters '{prefix}.{gain}/{prefix}.{width}' break the rule control_period * {prefix}.{gain} / "
               f"{prefix}.{width} <= 0.5 (worst {worst:.3g}; shorten dt or widen the boundary layer)")
        raise ParameterError(msg)


def check_inputs(
    size: int,
    position: Sequence[float] | np.ndarray,
    velocity: Sequence[float] | np.ndarray,
    reference_position: Sequence[float] | np.ndarray,
    reference_velocity: Sequence[float] | np.ndarray,
    reference_acceleration: Sequence[float] | np.ndarray,
) -> MultibodyLawInputs:
    """Every input as a finite vector of ``size`` entries (MessageRejected otherwise)."""
    return MultibodyLawInputs(
        *(
            finite_array(n, v, size)
            for n, v in (
                ("position", position),
                ("velocity", velocity),
                ("reference position", reference_position),
                ("reference velocity", reference_velocity),
                ("reference acceleration", reference_acceleration),
            )
        )
    )


class MultibodyLaw(abc.ABC):
    """The step every multibody law shares: a law gives the commanded acceleration and its surfaces.

    ``config`` has the nominal ``model``.  ``step`` checks the stamp order and the inputs (MessageRejected,
    state unchanged), forms e = q_d - q and e_dot, asks :meth:`acceleration` for (a, s), returns
    tau = M0 a + C0 q_dot + g0 + D0 + B0 (one nominal inverse-dynamics call) and only then lets the law
    keep its new state (:meth:`accept`).
    """

    def __init__(self, config: Any) -> None:
        self.config = config
        self._clock = StampOrder("controller")

    @abc.abstractmethod
    def acceleration(self, h: float | None, reference_acceleration: np.ndarray, e: np.ndarray, e_dot: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """(commanded acceleration, sliding surfaces) for step length ``h`` (None at the first step)."""

    @abc.abstractmethod
    def accept(self) -> None:
        """Keep the state :meth:`acceleration` computed (called once the step has succeeded)."""

    def step(
        self,
        stamp_ns: int,
        *,
        position: Sequence[float] | np.ndarray,
        velocity: Sequence[float] | np.ndarray,
        reference_position: Sequence[float] | np.ndarray,
        reference_velocity: Sequence[float] | np.ndarray,
        reference_acceleration: Sequence[float] | np.ndarray,
    ) -> MultibodyLawOutput:
        """Generalized force for the state and reference at ``stamp_ns`` (all model order)."""
        h = self._clock.check(stamp_ns)
        model = self.config.model
        x = check_inputs(model.nv, position, velocity, reference_position, reference_velocity, reference_acceleration)
        e = x.reference_position - x.position
        e_dot = x.reference_velocity - x.velocity
        a, s = self.acceleration(h, x.reference_acceleration, e, e_dot)
        tau = model.inverse_dynamics(x.position, x.velocity, a)
        self._clock.accept(stamp_ns)
        self.accept()
        return MultibodyLawOutput(tau, s)
