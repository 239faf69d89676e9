"""Pieces shared by the UVMS laws (seed 003): the nominal model every law knows, the common
parameters, the gain-vector rule (paper order in, model order out), the law output, the input checks,
the config rules (:func:`check_law_gains`) and the step every law shares (:class:`UVMSLawCore`: stamp
order, input checks, e = q_d - q, the nominal inverse dynamics of the law's commanded acceleration).

The nominal model is the plant's model at ``nominal_scale`` (0.85: 85 % of the true masses,
inertias, volumes and Cd, SPEC 8.5) of the same variant; the laws use it only through
``inverse_dynamics`` (M0 a + C0 q_dot + g0 + D0 + B0 in one RNEA call).  No rclpy here.
"""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np

from marine_msgs_py.arrays import finite_array
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, check_entries, vehicle_file_parameter
from marine_msgs_py.stamps import StampOrder
from marine_vehicles.uvms.description import load_uvms_description, model_from_paper, paper_from_model
from marine_vehicles.uvms.model import UVMSModel

__all__ = [
    "COMMON_PARAMETERS",
    "UVMSLawCore",
    "UVMSLawInputs",
    "UVMSLawOutput",
    "check_inputs",
    "check_law_gains",
    "nominal_model",
    "paper_gains",
]

COMMON_PARAMETERS: tuple[ParameterSpec, ...] = (
    vehicle_file_parameter("uvms.yaml"),
    ParameterSpec("variant", "physical", "plant variant the nominal model mirrors ('physical' or 'replica')"),
    ParameterSpec(
        "nominal_scale", 0.85, "nominal masses, inertias, volumes, Cd / true ones (SPEC 8.5: 0.85)", 0.01, 10.0
    ),
    ParameterSpec("control_period", 0.001, "control period dt (s), for the rule dt rho / phi <= 0.5", 1e-6, 1.0),
)


class UVMSLawOutput(NamedTuple):
    """Generalized force demand (model order: F_x, F_y world, M0, tau1, tau2) and the sliding surfaces."""

    tau: np.ndarray
    surface: np.ndarray  # s per coordinate, model order


class UVMSLawInputs(NamedTuple):
    """Checked inputs of one step (model order)."""

    position: np.ndarray
    velocity: np.ndarray
    reference_position: np.ndarray
    reference_velocity: np.ndarray
    reference_acceleration: np.ndarray


def nominal_model(p: Mapping[str, Any]) -> UVMSModel:
    """The controllers' nominal model from resolved common parameters."""
    return UVMSModel(load_uvms_description(p["vehicle_file"] or None), variant=p["variant"], scale=p["nominal_scale"])


def paper_gains(p: Mapping[str, Any], prefix: str, names: Sequence[str]) -> dict[str, np.ndarray]:
    """Gain vectors ``prefix.name`` given in the paper's order (1 value broadcast), in model order."""
    out = {}
    for name in names:
        value = tuple(p[f"{prefix}.{name}"])
        if len(value) == 1:
            value = value * 5
        if len(value) != 5:
            msg = (f"parameter '{prefix}.{name}' has {len(value)} values, expected 1 or 5 "
                   "(paper order theta0 theta1 theta2 x y)")
            raise ParameterError(msg)
        out[name] = model_from_paper(value)
    return out


def check_law_gains(prefix: str, gains: Mapping[str, np.ndarray], *, control_period: float, rate: tuple[str, str]
                    ) -> None:
    """Every gain a positive 5-vector (model order inside, named in the paper's order), and the discrete
    reaching rule dt gain / width <= 0.5 per coordinate for ``rate`` = (gain, width) (SPEC 8.5)."""
    for name, value in gains.items():
        check_entries(f"{prefix}.{name}", tuple(paper_from_model(value).tolist()), 5, "> 0")  # [i]: paper order
    gain, width = rate
    worst = float(np.max(control_period * gains[gain] / gains[width]))
    if not worst <= 0.5:
        msg = (f"parameters '{prefix}.{gain}/{prefix}.{width}' break the rule control_period * {prefix}.{gain} / "
               f"{prefix}.{width} <= 0.5 (worst {worst:.3g}; shorten dt or widen the boundary layer)")
        raise ParameterError(msg)


def check_inputs(
    position: Sequence[float] | np.ndarray,
    velocity: Sequence[float] | np.ndarray,
    reference_position: Sequence[float] | np.ndarray,
    reference_velocity: Sequence[float] | np.ndarray,
    reference_acceleration: Sequence[float] | np.ndarray,
) -> UVMSLawInputs:
    """Every input as a finite 5-vector (MessageRejected otherwise)."""
    return UVMSLawInputs(
        *(
            finite_array(n, v, 5)
            for n, v in (
                ("position", position),
                ("velocity", velocity),
                ("reference position", reference_position),
                ("reference velocity", reference_velocity),
                ("reference acceleration", reference_acceleration),
            )
        )
    )


class UVMSLawCore(abc.ABC):
    """The step every UVMS law shares: a law gives the commanded acceleration and its surfaces.

    ``step`` checks the stamp order and the inputs (MessageRejected, state unchanged), forms
    e = q_d - q and e_dot, asks :meth:`acceleration` for (a, s), returns tau = M0 a + C0 q_dot + g0 + D0 + B0
    (one nominal RNEA call) and only then lets the law keep its new state (:meth:`accept`).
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
    ) -> UVMSLawOutput:
        """Generalized force for the state and reference at ``stamp_ns`` (all model order)."""
        h = self._clock.check(stamp_ns)
        x = check_inputs(position, velocity, reference_position, reference_velocity, reference_acceleration)
        e = x.reference_position - x.position
        e_dot = x.reference_velocity - x.velocity
        a, s = self.acceleration(h, x.reference_acceleration, e, e_dot)
        tau = self.config.model.inverse_dynamics(x.position, x.velocity, a)
        self._clock.accept(stamp_ns)
        self.accept()
        return UVMSLawOutput(tau, s)
