"""MS-ISMC, the multi-surface integral sliding mode control of seed 003 (eq. (18)-(32), Remark 1), in a
dimensionally consistent form (marine_vehicles/uvms/README.md, "Laws").

Per coordinate, e = q_d - q, PID surface s = Kp e + Ki int e + Kd e_dot (eq. (18)).  Demanding
s_dot = -rho tanh(s / phi) (the reaching law with the tanh of Remark 1) gives
u = M0 (q_d_ddot + Kd^-1 (Kp e_dot + Ki e) + Kd^-1 rho tanh(s / phi)) + C0 q_dot + g0 + D0 + B0,
the equivalent control of eq. (26)-(31) plus a reaching term.  The printed reaching law (37) is
a bound built from uncertainty magnitudes the paper never gives; a constant rho replaces it.
int e is advanced by the step length between stamps (rectangle rule with the current error).
With ``msismc.conditional_integration`` (our anti-windup, not in the paper) a coordinate's integral is
frozen while its surface is outside the boundary layer (|s| > phi): under actuator saturation the
literal law winds int e up during the transient, saturates tanh(s / phi) and then holds a steady
error e = -rho / Ki until s unwinds (measured on seed 003's set point: 0.11 m for 20 s).  With
``msismc.saturation_anti_windup`` (ours, on by default; needs the actuators' limits) a coordinate's integral is
also frozen while the force the limits refused at the last step, r_i (:attr:`MultibodyLaw.refused`), pushes
the way the error does (r_i e_i > 0): under saturation int e stops growing against the limit.  The law's other
saturation safeguards are the shared ones (:mod:`controller_nodes.multibody_law`).  Gains are given
per coordinate in the vehicle's parameter order; the nominal model is injected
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

__all__ = ["MSISMC", "MSISMCConfig", "MSISMC_PARAMETERS"]

_GAINS = ("kp", "ki", "kd", "rho", "phi")

MSISMC_PARAMETERS: tuple[ParameterSpec, ...] = (
    *LAW_PARAMETERS,
    ParameterSpec("msismc.kp", [24.0] * 5, "Kp of eq. (18), parameter order (surface units per m or rad)"),
    ParameterSpec("msismc.ki", [144.0] * 5, "Ki of eq. (18), parameter order (per m s or rad s)"),
    ParameterSpec("msismc.kd", [1.0] * 5, "Kd of eq. (18), parameter order (per m/s or rad/s)"),
    ParameterSpec("msismc.rho", [5.0] * 5, "reaching gain rho, parameter order (surface units per s)"),
    ParameterSpec("msismc.phi", [0.05] * 5, "boundary layer phi of tanh(s / phi), parameter order (surface units)"),
    ParameterSpec(
        "msismc.conditional_integration",
        False,
        "anti-windup (ours): freeze int e of a coordinate while |s| > phi; false = the paper's law",
    ),
    ParameterSpec(
        "msismc.saturation_anti_windup",
        True,
        "safeguard (ours): freeze int e of a coordinate while the limits refuse its force the way e pushes; "
        "false = the paper's law",
    ),
)


@dataclass(frozen=True)
class MSISMCConfig:
    """Validated MS-ISMC gains (model order inside) and the nominal model; checked in ``__post_init__``."""

    model: MultibodyModel
    control_period: float
    kp: np.ndarray
    ki: np.ndarray
    kd: np.ndarray
    rho: np.ndarray
    phi: np.ndarray
    conditional_integration: bool
    saturation_anti_windup: bool
    safeguards: Safeguards

    PARAMETERS = MSISMC_PARAMETERS

    def __post_init__(self) -> None:
        """Positive gains and dt rho / phi <= 0.5, however the config is built."""
        check_law_gains("msismc", {k: getattr(self, k) for k in _GAINS}, control_period=self.control_period,
                        rate=("rho", "phi"), model=self.model)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: MultibodyModel,
                        limits: ActuatorAuthority | None = None) -> MSISMCConfig:
        """From a flat parameter mapping, the nominal model and the actuators' limits (None: unknown, no
        safeguard acts; ParameterError naming the broken rule)."""
        p = resolve_parameters(MSISMC_PARAMETERS, given)
        return cls(model=model, control_period=p["control_period"],
                   conditional_integration=p["msismc.conditional_integration"],
                   saturation_anti_windup=p["msismc.saturation_anti_windup"],
                   safeguards=Safeguards.from_parameters(p, limits),
                   **ordered_gains(p, "msismc", _GAINS, model))


class MSISMC(MultibodyLaw):
    """One step per control sample; state: int e (and the last stamp)."""

    config: MSISMCConfig

    def __init__(self, config: MSISMCConfig) -> None:
        super().__init__(config)
        self.integral = np.zeros(config.model.nv)
        self._next_integral = self.integral

    def acceleration(self, h: float | None, reference_acceleration: np.ndarray, e: np.ndarray, e_dot: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """a = q_d_ddot + Kd^-1 (Kp e_dot + Ki e + rho tanh(s / phi)), s of eq. (18)."""
        c = self.config
        integral = self.integral + (h * e if h is not None else 0.0)
        if c.saturation_anti_windup:
            integral = np.where(self.refused * e > 0.0, self.integral, integral)
        s = c.kp * e + c.ki * integral + c.kd * e_dot
        if c.conditional_integration:
            outside = np.abs(s) > c.phi
            if outside.any():
                integral = np.where(outside, self.integral, integral)
                s = c.kp * e + c.ki * integral + c.kd * e_dot
        self._next_integral = integral
        return reference_acceleration + (c.kp * e_dot + c.ki * e + c.rho * np.tanh(s / c.phi)) / c.kd, s

    def pending(self) -> np.ndarray:
        """int e of the step being taken."""
        return self._next_integral

    def accept(self) -> None:
        """Keep int e of the step just taken."""
        self.integral = self._next_integral
