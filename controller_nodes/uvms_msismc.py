"""MS-ISMC of seed 003 (eq. (18)-(32), Remark 1) in the dimensionally consistent form of SPEC 8.5.

Per coordinate, e = q_d - q, PID surface s = Kp e + Ki int e + Kd e_dot (eq. (18)).  Demanding
s_dot = -rho tanh(s / phi) (the reaching law with the tanh of Remark 1) gives
u = M0 (q_d_ddot + Kd^-1 (Kp e_dot + Ki e) + Kd^-1 rho tanh(s / phi)) + C0 q_dot + g0 + D0 + B0,
the equivalent control of eq. (26)-(31) plus a reaching term.  The printed reaching law (37) is
a bound built from uncertainty magnitudes the paper never gives; rho replaces it (SPEC 8.5).
int e is advanced by the step length between stamps (rectangle rule with the current error).
With ``msismc.conditional_integration`` (our anti-windup, not in the paper) a coordinate's integral is
frozen while its surface is outside the boundary layer (|s| > phi): under actuator saturation the
literal law winds int e up during the transient, saturates tanh(s / phi) and then holds a steady
error e = -rho / Ki until s unwinds (measured: 0.11 m for 20 s).  Gains are given in the paper's
order.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from controller_nodes.uvms_common import COMMON_PARAMETERS, UVMSLawCore, check_law_gains, nominal_model, paper_gains
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters
from marine_vehicles.uvms.model import UVMSModel

__all__ = ["MSISMC", "MSISMCConfig", "MSISMC_PARAMETERS"]

_GAINS = ("kp", "ki", "kd", "rho", "phi")

MSISMC_PARAMETERS: tuple[ParameterSpec, ...] = (
    *COMMON_PARAMETERS,
    ParameterSpec("msismc.kp", [24.0] * 5, "Kp of eq. (18), paper order (surface units per m or rad)"),
    ParameterSpec("msismc.ki", [144.0] * 5, "Ki of eq. (18), paper order (per m s or rad s)"),
    ParameterSpec("msismc.kd", [1.0] * 5, "Kd of eq. (18), paper order (per m/s or rad/s)"),
    ParameterSpec("msismc.rho", [5.0] * 5, "reaching gain rho, paper order (surface units per s)"),
    ParameterSpec("msismc.phi", [0.05] * 5, "boundary layer phi of tanh(s / phi), paper order (surface units)"),
    ParameterSpec(
        "msismc.conditional_integration",
        False,
        "anti-windup (ours): freeze int e of a coordinate while |s| > phi; false = the paper's law",
    ),
)


@dataclass(frozen=True)
class MSISMCConfig:
    """Validated MS-ISMC gains (model order inside) and the nominal model; checked in ``__post_init__``."""

    model: UVMSModel
    control_period: float
    kp: np.ndarray
    ki: np.ndarray
    kd: np.ndarray
    rho: np.ndarray
    phi: np.ndarray
    conditional_integration: bool

    PARAMETERS = MSISMC_PARAMETERS

    def __post_init__(self) -> None:
        """Positive gains and dt rho / phi <= 0.5, however the config is built."""
        check_law_gains("msismc", {k: getattr(self, k) for k in _GAINS}, control_period=self.control_period,
                        rate=("rho", "phi"))

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> MSISMCConfig:
        """From a flat parameter mapping (ParameterError naming the broken rule)."""
        p = resolve_parameters(MSISMC_PARAMETERS, given)
        return cls(model=nominal_model(p), control_period=p["control_period"],
                   conditional_integration=p["msismc.conditional_integration"], **paper_gains(p, "msismc", _GAINS))


class MSISMC(UVMSLawCore):
    """One step per control sample; state: int e (and the last stamp)."""

    config: MSISMCConfig

    def __init__(self, config: MSISMCConfig) -> None:
        super().__init__(config)
        self.integral = np.zeros(5)
        self._next_integral = self.integral

    def acceleration(self, h: float | None, reference_acceleration: np.ndarray, e: np.ndarray, e_dot: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """a = q_d_ddot + Kd^-1 (Kp e_dot + Ki e + rho tanh(s / phi)), s of eq. (18)."""
        c = self.config
        integral = self.integral + (h * e if h is not None else 0.0)
        s = c.kp * e + c.ki * integral + c.kd * e_dot
        if c.conditional_integration:
            outside = np.abs(s) > c.phi
            if outside.any():
                integral = np.where(outside, self.integral, integral)
                s = c.kp * e + c.ki * integral + c.kd * e_dot
        self._next_integral = integral
        return reference_acceleration + (c.kp * e_dot + c.ki * e + c.rho * np.tanh(s / c.phi)) / c.kd, s

    def accept(self) -> None:
        """Keep int e of the step just taken."""
        self.integral = self._next_integral
