"""Conventional SMC baseline of seed 003 (Tables 3 and 5), in the form of SPEC 8.5.

Per coordinate, e = q_d - q, s = e_dot + lambda e, s_dot = -K tanh(s / phi):
u = M0 (q_d_ddot + lambda e_dot + K tanh(s / phi)) + C0 q_dot + g0 + D0 + B0.
Gains are given in the paper's order.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from controller_nodes.uvms_common import (
    COMMON_PARAMETERS,
    UVMSLawOutput,
    check_inputs,
    check_rate,
    nominal_model,
    paper_gain,
)
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters
from marine_msgs_py.stamps import StampOrder
from marine_vehicles.uvms.model import UVMSModel

__all__ = ["SMC", "SMCConfig", "SMC_PARAMETERS"]

SMC_PARAMETERS: tuple[ParameterSpec, ...] = (
    *COMMON_PARAMETERS,
    ParameterSpec("smc.lambda", [5.0] * 5, "surface slope lambda, paper order (1/s)"),
    ParameterSpec("smc.k", [5.0] * 5, "reaching gain K, paper order (m/s^2, rad/s^2)"),
    ParameterSpec("smc.phi", [0.05] * 5, "boundary layer phi of tanh(s / phi), paper order (m/s, rad/s)"),
)


@dataclass(frozen=True)
class SMCConfig:
    """Validated SMC gains (model order inside) and the nominal model."""

    model: UVMSModel
    lam: np.ndarray
    k: np.ndarray
    phi: np.ndarray

    PARAMETERS = SMC_PARAMETERS

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> SMCConfig:
        """From a flat parameter mapping (ParameterError naming the broken rule)."""
        p = resolve_parameters(SMC_PARAMETERS, given)
        lam, k, phi = (paper_gain(p, f"smc.{n}") for n in ("lambda", "k", "phi"))
        check_rate("smc.k/smc.phi", p["control_period"], k, phi)
        return cls(model=nominal_model(p), lam=lam, k=k, phi=phi)


class SMC:
    """Stateless apart from the stamp check."""

    def __init__(self, config: SMCConfig) -> None:
        self.config = config
        self._clock = StampOrder("controller")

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
        self._clock.check(stamp_ns)
        x = check_inputs(position, velocity, reference_position, reference_velocity, reference_acceleration)
        c = self.config
        e = x.reference_position - x.position
        e_dot = x.reference_velocity - x.velocity
        s = e_dot + c.lam * e
        a = x.reference_acceleration + c.lam * e_dot + c.k * np.tanh(s / c.phi)
        tau = c.model.inverse_dynamics(x.position, x.velocity, a)
        self._clock.accept(stamp_ns)
        return UVMSLawOutput(tau, s)
