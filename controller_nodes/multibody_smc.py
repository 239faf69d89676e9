"""Conventional SMC on the generalized coordinates of a multibody model: seed 003's baseline (its Tables 3
and 5; the law as marine_vehicles/uvms/README.md, "Laws", writes it).  Not the 5-DOF tracking SMC of
seed 004 (:mod:`controller_nodes.tracking_smc`).

Per coordinate, e = q_d - q, s = e_dot + lambda e, s_dot = -K tanh(s / phi):
u = M0 (q_d_ddot + lambda e_dot + K tanh(s / phi)) + C0 q_dot + g0 + D0 + B0.
The saturation safeguards are the shared ones (:mod:`controller_nodes.multibody_law`; the SMC has no integral
to wind up).  Gains are given per coordinate in the vehicle's parameter order; the nominal model is injected
(:class:`~controller_nodes.multibody_models.MultibodyModel`).  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from controller_nodes.multibody_law import LAW_PARAMETERS, MultibodyLaw, Safeguards, check_law_gains, ordered_gains
from controller_nodes.multibody_models import ActuatorAuthority, MultibodyModel
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters

__all__ = ["MULTIBODY_SMC_PARAMETERS", "MultibodySMC", "MultibodySMCConfig"]

MULTIBODY_SMC_PARAMETERS: tuple[ParameterSpec, ...] = (
    *LAW_PARAMETERS,
    ParameterSpec("smc.lambda", [5.0] * 5, "surface slope lambda, parameter order (1/s)"),
    ParameterSpec("smc.k", [5.0] * 5, "reaching gain K, parameter order (m/s^2, rad/s^2)"),
    ParameterSpec("smc.phi", [0.05] * 5, "boundary layer phi of tanh(s / phi), parameter order (m/s, rad/s)"),
)


@dataclass(frozen=True)
class MultibodySMCConfig:
    """Validated SMC gains (model order inside) and the nominal model; checked in ``__post_init__``."""

    model: MultibodyModel
    control_period: float
    lam: np.ndarray
    k: np.ndarray
    phi: np.ndarray
    safeguards: Safeguards

    PARAMETERS = MULTIBODY_SMC_PARAMETERS

    def __post_init__(self) -> None:
        """Positive gains and dt K / phi <= 0.5, however the config is built."""
        check_law_gains("smc", {"lambda": self.lam, "k": self.k, "phi": self.phi},
                        control_period=self.control_period, rate=("k", "phi"), model=self.model)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: MultibodyModel,
                        limits: ActuatorAuthority | None = None) -> MultibodySMCConfig:
        """From a flat parameter mapping, the nominal model and the actuators' limits (None: unknown, no
        safeguard acts; ParameterError naming the broken rule)."""
        p = resolve_parameters(MULTIBODY_SMC_PARAMETERS, given)
        g = ordered_gains(p, "smc", ("lambda", "k", "phi"), model)
        return cls(model=model, control_period=p["control_period"], lam=g["lambda"], k=g["k"], phi=g["phi"],
                   safeguards=Safeguards.from_parameters(p, limits))


class MultibodySMC(MultibodyLaw):
    """Stateless apart from the stamp check."""

    config: MultibodySMCConfig

    def acceleration(self, h: float | None, reference_acceleration: np.ndarray, e: np.ndarray, e_dot: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """a = q_d_ddot + lambda e_dot + K tanh(s / phi), s = e_dot + lambda e."""
        c = self.config
        s = e_dot + c.lam * e
        return reference_acceleration + c.lam * e_dot + c.k * np.tanh(s / c.phi), s

    def accept(self) -> None:
        """Nothing to keep: the SMC has no state besides the stamp."""
