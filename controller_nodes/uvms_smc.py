"""Conventional SMC baseline of seed 003 (Tables 3 and 5), in the form of SPEC 8.5.

Per coordinate, e = q_d - q, s = e_dot + lambda e, s_dot = -K tanh(s / phi):
u = M0 (q_d_ddot + lambda e_dot + K tanh(s / phi)) + C0 q_dot + g0 + D0 + B0.
Gains are given in the paper's order.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from controller_nodes.uvms_common import COMMON_PARAMETERS, UVMSLawCore, check_law_gains, nominal_model, paper_gains
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters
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
    """Validated SMC gains (model order inside) and the nominal model; checked in ``__post_init__``."""

    model: UVMSModel
    control_period: float
    lam: np.ndarray
    k: np.ndarray
    phi: np.ndarray

    PARAMETERS = SMC_PARAMETERS

    def __post_init__(self) -> None:
        """Positive gains and dt K / phi <= 0.5, however the config is built."""
        check_law_gains("smc", {"lambda": self.lam, "k": self.k, "phi": self.phi},
                        control_period=self.control_period, rate=("k", "phi"))

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> SMCConfig:
        """From a flat parameter mapping (ParameterError naming the broken rule)."""
        p = resolve_parameters(SMC_PARAMETERS, given)
        g = paper_gains(p, "smc", ("lambda", "k", "phi"))
        return cls(model=nominal_model(p), control_period=p["control_period"], lam=g["lambda"], k=g["k"],
                   phi=g["phi"])


class SMC(UVMSLawCore):
    """Stateless apart from the stamp check."""

    config: SMCConfig

    def acceleration(self, h: float | None, reference_acceleration: np.ndarray, e: np.ndarray, e_dot: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """a = q_d_ddot + lambda e_dot + K tanh(s / phi), s = e_dot + lambda e."""
        c = self.config
        s = e_dot + c.lam * e
        return reference_acceleration + c.lam * e_dot + c.k * np.tanh(s / c.phi), s

    def accept(self) -> None:
        """Nothing to keep: the SMC has no state besides the stamp."""
