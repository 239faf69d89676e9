"""Pieces shared by the UVMS laws (seed 003): the nominal model every law knows, the common
parameters, the gain-vector rule (paper order in, model order out), the law output, the input checks.

The nominal model is the plant's model at ``nominal_scale`` (0.85: 85 % of the true masses,
inertias, volumes and Cd, SPEC 8.5) of the same variant; the laws use it only through
``inverse_dynamics`` (M0 a + C0 q_dot + g0 + D0 + B0 in one RNEA call).  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np

from marine_msgs_py.arrays import finite_array
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, check_positive, vehicle_file_parameter
from marine_vehicles.uvms.description import load_uvms_description, model_from_paper
from marine_vehicles.uvms.model import UVMSModel

__all__ = [
    "COMMON_PARAMETERS",
    "UVMSLawInputs",
    "UVMSLawOutput",
    "check_inputs",
    "check_rate",
    "nominal_model",
    "paper_gain",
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


def paper_gain(p: Mapping[str, Any], name: str) -> np.ndarray:
    """A positive gain vector given in the paper's order (1 value broadcast), returned in model order."""
    value = tuple(p[name])
    if len(value) == 1:
        value = value * 5
    if len(value) != 5:
        msg = f"parameter '{name}' has {len(value)} values, expected 1 or 5 (paper order theta0 theta1 theta2 x y)"
        raise ParameterError(msg)
    for i, x in enumerate(value):
        check_positive(f"{name}[{i}]", x)
    return model_from_paper(value)


def check_rate(name: str, dt: float, gain: np.ndarray, width: np.ndarray) -> None:
    """The discrete reaching rule dt gain / width <= 0.5 per coordinate (SPEC 8.5)."""
    worst = float(np.max(dt * gain / width))
    if worst > 0.5:
        msg = (
            f"parameters '{name}' break the rule control_period * {name.split('/')[0]} / "
            f"{name.split('/')[1]} <= 0.5 (worst {worst:.3g}; shorten dt or widen the boundary layer)"
        )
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
