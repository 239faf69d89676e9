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

__all__ = ["MSISMC", "MSISMCConfig", "MSISMC_PARAMETERS"]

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
    """Validated MS-ISMC gains (model order inside) and the nominal model."""

    model: UVMSModel
    kp: np.ndarray
    ki: np.ndarray
    kd: np.ndarray
    rho: np.ndarray
    phi: np.ndarray
    conditional_integration: bool

    PARAMETERS = MSISMC_PARAMETERS

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> MSISMCConfig:
        """From a flat parameter mapping (ParameterError naming the broken rule)."""
        p = resolve_parameters(MSISMC_PARAMETERS, given)
        gains = {k: paper_gain(p, f"msismc.{k}") for k in ("kp", "ki", "kd", "rho", "phi")}
        check_rate("msismc.rho/msismc.phi", p["control_period"], gains["rho"], gains["phi"])
        return cls(model=nominal_model(p), conditional_integration=p["msismc.conditional_integration"], **gains)


class MSISMC:
    """One step per control sample; state: int e and the last stamp."""

    def __init__(self, config: MSISMCConfig) -> None:
        self.config = config
        self.integral = np.zeros(5)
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
        h = self._clock.check(stamp_ns)
        x = check_inputs(position, velocity, reference_position, reference_velocity, reference_acceleration)
        c = self.config
        e = x.reference_position - x.position
        e_dot = x.reference_velocity - x.velocity
        integral = self.integral + (h * e if h is not None else 0.0)
        s = c.kp * e + c.ki * integral + c.kd * e_dot
        if c.conditional_integration:
            outside = np.abs(s) > c.phi
            if outside.any():
                integral = np.where(outside, self.integral, integral)
                s = c.kp * e + c.ki * integral + c.kd * e_dot
        a = x.reference_acceleration + (c.kp * e_dot + c.ki * e + c.rho * np.tanh(s / c.phi)) / c.kd
        tau = c.model.inverse_dynamics(x.position, x.velocity, a)
        self._clock.accept(stamp_ns)
        self.integral = integral
        return UVMSLawOutput(tau, s)
