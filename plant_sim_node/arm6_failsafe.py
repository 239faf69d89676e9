"""Real-time fail-safe of the arm plant (no rclpy): hold the last position with a joint-space PD.

Zero torque would let the arm fall (its weight exceeds its buoyancy, SPEC 8.4), so when the
commands stop the plant node holds the position it had when they stopped::

    tau = clip(Kp (q_hold - q) - Kd qdot, -f tau_max, f tau_max)

with q_hold - q wrapped, Kp = ``fail_safe.kp``, Kd = ``fail_safe.kd`` (per joint) and f =
``fail_safe.torque_fraction`` of the arm's torque limits.  The defaults hold the resting arm
against its reduced-gravity load (at most about 60 N m on joint 2) within a few centiradians.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters

__all__ = ["ARM6_FAIL_SAFE_PARAMETERS", "HoldPositionConfig", "HoldPositionPD"]

ARM6_FAIL_SAFE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("fail_safe.kp", [2000.0, 3000.0, 1500.0, 200.0, 200.0, 100.0],
                  "real-time fail-safe PD: Kp per joint (N m/rad)"),
    ParameterSpec("fail_safe.kd", [200.0, 300.0, 150.0, 10.0, 10.0, 5.0],
                  "real-time fail-safe PD: Kd per joint (N m s/rad)"),
    ParameterSpec("fail_safe.torque_fraction", 0.5,
                  "real-time fail-safe: fraction of the torque limits the PD may use", 0.0, 1.0),
)


@dataclass(frozen=True)
class HoldPositionConfig:
    """Validated fail-safe gains."""

    kp: np.ndarray
    kd: np.ndarray
    torque_fraction: float

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> HoldPositionConfig:
        """Build from a flat mapping; ParameterError names the rule broken."""
        p = resolve_parameters(ARM6_FAIL_SAFE_PARAMETERS, given)
        gains = {}
        for name in ("fail_safe.kp", "fail_safe.kd"):
            values = np.array(p[name], dtype=float)
            if values.shape != (6,) or np.any(values < 0.0):
                msg = f"parameter '{name}' = {list(p[name])} breaks the rule 6 values >= 0"
                raise ParameterError(msg)
            gains[name] = values
        return cls(gains["fail_safe.kp"], gains["fail_safe.kd"], p["fail_safe.torque_fraction"])


class HoldPositionPD:
    """tau = clip(Kp ssa(q_hold - q) - Kd qdot, +-f tau_max)."""

    def __init__(self, config: HoldPositionConfig, torque_limit: np.ndarray) -> None:
        self.config = config
        self.limit = config.torque_fraction * np.asarray(torque_limit, dtype=float)

    def torque(self, q_hold: np.ndarray, q: np.ndarray, qdot: np.ndarray) -> np.ndarray:
        """The holding torque (N m)."""
        error = (q_hold - q + np.pi) % (2.0 * np.pi) - np.pi
        return np.clip(self.config.kp * error - self.config.kd * qdot, -self.limit, self.limit)
