"""Reference generator core for seed 004: eta_r(t) of eq. (46) with analytic derivatives.

Each channel i of eta_r = [x, y, z, theta, psi] is
``offset_i + a_i sin(w_i t + phi_i) + b_i cos(v_i t + chi_i) + r_i t``; eq. (46) is the default:
x = sin(0.02 t), y = cos(0.01 t), z = sin(0.01 t) + 2 cos(0.01 t),
theta = -0.1 cos(0.01 t) + 0.2 sin(0.01 t), psi = 0.1 cos(0.01 t) - 0.1 sin(0.01 t).
The phases phi, chi and the rates r (a straight transit, a steady climb or turn) are beyond the paper (off
its script: README.md, "Off the paper's script"); they default to 0, and a zero phase or rate is not
computed at all, so eq. (46) is sampled float for float as before.  The pitch channel has no rate
(|theta_r| must stay below pi/2).
Velocity and acceleration are the exact derivatives (no differencing).  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, NamedTuple

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.parameters import ParameterSpec, check_entries, resolve_parameters, vector_parameter
from marine_msgs_py.state5 import Vector5

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = ["REFERENCE_PARAMETERS", "ROV5Reference", "ROV5ReferenceConfig", "ReferenceSample"]

REFERENCE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("offset", [0.0] * 5, "constant term per channel [x y z theta psi] (m, rad)"),
    ParameterSpec("sin_amplitude", [1.0, 0.0, 1.0, 0.2, -0.1], "amplitude of sin(w t) per channel"),
    ParameterSpec("sin_frequency", [0.02, 0.01, 0.01, 0.01, 0.01], "w per channel (rad/s)"),
    ParameterSpec("cos_amplitude", [0.0, 1.0, 2.0, -0.1, 0.1], "amplitude of cos(v t) per channel"),
    ParameterSpec("cos_frequency", [0.01, 0.01, 0.01, 0.01, 0.01], "v per channel (rad/s)"),
    ParameterSpec("sin_phase", [0.0] * 5, "phase phi of sin(w t + phi) per channel (rad; beyond the paper)"),
    ParameterSpec("cos_phase", [0.0] * 5, "phase chi of cos(v t + chi) per channel (rad; beyond the paper)"),
    ParameterSpec("rate", [0.0] * 5, "linear term r t per channel (m/s, rad/s; beyond the paper; pitch: 0)"),
)

_FIELDS = ("offset", "sin_amplitude", "sin_frequency", "cos_amplitude", "cos_frequency", "sin_phase",
           "cos_phase", "rate")


class ReferenceSample(NamedTuple):
    """eta_r, eta_r_dot, eta_r_ddot at one stamp (world NED, rad; a NamedTuple: made once per step)."""

    stamp_ns: int
    eta: Vector5
    eta_dot: Vector5
    eta_ddot: Vector5


@dataclass(frozen=True)
class ROV5ReferenceConfig:
    """Validated reference parameters (one 5-vector per term)."""

    offset: tuple[float, ...]   # 5 values each: the lengths are rules of __post_init__
    sin_amplitude: tuple[float, ...]
    sin_frequency: tuple[float, ...]
    cos_amplitude: tuple[float, ...]
    cos_frequency: tuple[float, ...]
    sin_phase: tuple[float, ...] = (0.0,) * 5
    cos_phase: tuple[float, ...] = (0.0,) * 5
    rate: tuple[float, ...] = (0.0,) * 5

    def __post_init__(self) -> None:
        """Refuses a reference whose pitch can reach pi/2 (however the config is built)."""
        for name in _FIELDS:
            check_entries(name, getattr(self, name), 5, "finite")
        pitch_bound = abs(self.offset[3]) + abs(self.sin_amplitude[3]) + abs(self.cos_amplitude[3])
        if pitch_bound >= 0.5 * math.pi - 1e-3:
            msg = (f"parameters 'offset/sin_amplitude/cos_amplitude' allow |theta_r| up to {pitch_bound:.4f}, "
                   "breaking the rule |theta_r| < pi/2 (J of eq. (2) is singular)")
            raise ParameterError(msg)
        if self.rate[3] != 0.0:
            msg = (f"parameter 'rate' = {list(self.rate)} has a pitch rate {self.rate[3]}, breaking the rule "
                   "rate[theta] = 0 (|theta_r| < pi/2: J of eq. (2) is singular)")
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> ROV5ReferenceConfig:
        """Build from a flat parameter mapping (checked in ``__post_init__``)."""
        p = resolve_parameters(REFERENCE_PARAMETERS, given)
        return cls(*(vector_parameter(p, name, ("x", "y", "z", "theta", "psi"), broadcast=False) for name in _FIELDS))


class ROV5Reference:
    """Samples eta_r(t) and its first two derivatives at integer-nanosecond stamps."""

    def __init__(self, config: ROV5ReferenceConfig) -> None:
        self.config = config

    def step(self, stamp_ns: Any) -> ReferenceSample:
        """The reference at ``stamp_ns`` (any non-negative stamp; the generator keeps no state; typed
        Any because it is checked here, as in XAUVAllocator.allocate)."""
        if not isinstance(stamp_ns, int) or stamp_ns < 0:
            msg = f"stamp {stamp_ns!r} must be a non-negative integer of nanoseconds"
            raise MessageRejected(msg)
        c = self.config
        t = stamp_ns * 1e-9
        eta, vel, acc = [], [], []
        for i in range(5):
            a, w, b, v = c.sin_amplitude[i], c.sin_frequency[i], c.cos_amplitude[i], c.cos_frequency[i]
            phi, chi, r = c.sin_phase[i], c.cos_phase[i], c.rate[i]
            wt = w * t if phi == 0.0 else w * t + phi        # a zero phase is not added: eq. (46) float for float
            vt = v * t if chi == 0.0 else v * t + chi
            sw, cw, sv, cv = math.sin(wt), math.cos(wt), math.sin(vt), math.cos(vt)
            if r == 0.0:
                eta.append(c.offset[i] + a * sw + b * cv)
                vel.append(a * w * cw - b * v * sv)
            else:
                eta.append(c.offset[i] + a * sw + b * cv + r * t)
                vel.append(a * w * cw - b * v * sv + r)
            acc.append(-a * w * w * sw - b * v * v * cv)
        return ReferenceSample(stamp_ns, tuple(eta), tuple(vel), tuple(acc))  # type: ignore[arg-type]
