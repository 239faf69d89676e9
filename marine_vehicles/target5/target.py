"""The moving target of seed 001, eq. (45), as a pure function of time.

    xi_d = 5 cos(pi t / 10) - 3,  eta_d = 5 sin(pi t / 10) + 2,  zeta_d = -0.05 t + 100

generalised to a circle of any centre, radius, rate and phase plus a constant drift velocity, so
other target paths (a straight line: radius 0) run through the same code.  NED, metres, seconds.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters

__all__ = ["TARGET_PARAMETERS", "TargetPath", "TargetSample"]

TARGET_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("target.centre", [-3.0, 2.0, 100.0], "circle centre (x, y) and depth z at t = 0 (m, NED; eq. (45))"),
    ParameterSpec("target.radius", 5.0, "circle radius (m; eq. (45): 5)", 0.0, 1e4),
    ParameterSpec("target.angular_rate", math.pi / 10.0, "circle rate (rad/s; eq. (45): pi/10)", -100.0, 100.0),
    ParameterSpec("target.phase", 0.0, "circle phase at t = 0 (rad)", -10.0 * math.pi, 10.0 * math.pi),
    ParameterSpec("target.drift", [0.0, 0.0, -0.05], "constant drift velocity (m/s, NED; eq. (45): dz/dt = -0.05)"),
)


@dataclass(frozen=True)
class TargetSample:
    """Target position and velocity (NED, m and m/s) at one time."""

    position: tuple[float, float, float]
    velocity: tuple[float, float, float]


@dataclass(frozen=True)
class TargetPath:
    """p_d(t) = centre + radius (cos(w t + phi), sin(w t + phi), 0) + drift t (eq. (45) by default)."""

    centre: tuple[float, float, float]
    radius: float
    angular_rate: float
    phase: float
    drift: tuple[float, float, float]

    PARAMETERS = TARGET_PARAMETERS

    def __post_init__(self) -> None:
        """Three finite NED components for centre and drift, a finite radius >= 0, finite rate and phase
        (however the path is built)."""
        for name, vector in (("target.centre", self.centre), ("target.drift", self.drift)):
            if len(vector) != 3:
                msg = f"parameter '{name}' has {len(vector)} values, expected 3 (x y z NED)"
                raise ParameterError(msg)
            for axis, value in zip("xyz", vector):
                if not math.isfinite(value):
                    msg = f"parameter '{name}[{axis}]' = {value} breaks the rule: finite"
                    raise ParameterError(msg)
        if not (math.isfinite(self.radius) and self.radius >= 0.0):
            msg = f"parameter 'target.radius' = {self.radius} breaks the rule target.radius >= 0"
            raise ParameterError(msg)
        for name, value in (("target.angular_rate", self.angular_rate), ("target.phase", self.phase)):
            if not math.isfinite(value):
                msg = f"parameter '{name}' = {value} breaks the rule: finite"
                raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> TargetPath:
        """Build from a flat parameter mapping (``target.*`` names; checked in ``__post_init__``)."""
        p = resolve_parameters(TARGET_PARAMETERS, given)
        return cls(centre=tuple(p["target.centre"]), radius=p["target.radius"],
                   angular_rate=p["target.angular_rate"], phase=p["target.phase"],
                   drift=tuple(p["target.drift"]))

    def at(self, t: float) -> TargetSample:
        """Position and velocity at time t (s)."""
        a = self.angular_rate * t + self.phase
        c, s = math.cos(a), math.sin(a)
        rw = self.radius * self.angular_rate
        cx, cy, cz = self.centre
        dx, dy, dz = self.drift
        return TargetSample(
            position=(cx + self.radius * c + dx * t, cy + self.radius * s + dy * t, cz + dz * t),
            velocity=(-rw * s + dx, rw * c + dy, dz),
        )
