"""The stand-in controller: an open-loop constant actuator command, for tests and the open-loop demo.

It answers every state with the same fin angles and propeller thrust (``fins``, ``thrust``), which is
all lock-step asks of a controller; its safe output is fins neutral and zero thrust.  The fin angles are
checked against the vehicle's fin angle limit, which its roles pass in.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters

__all__ = ["STANDIN_PARAMETERS", "StandinConfig", "StandinController"]

#: The constant command.
STANDIN_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("thrust", 3.86, "propeller thrust command (N; the plant saturates it)", -1e3, 1e3),
    ParameterSpec("fins", [0.0, 0.0, 0.0, 0.0], "fin angle commands fin1..fin4 (rad)"),
)


@dataclass(frozen=True)
class StandinConfig:
    """The validated constant command: four fin angles within the limit, a thrust."""

    fins: tuple[float, float, float, float]
    thrust: float

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], max_fin_angle: float) -> StandinConfig:
        """Build from a flat parameter mapping; every fin within +-``max_fin_angle`` (rad)."""
        p = resolve_parameters(STANDIN_PARAMETERS, given)
        fins = p["fins"]
        if len(fins) != 4:
            msg = f"parameter 'fins' = {list(fins)} must hold 4 angles"
            raise ParameterError(msg)
        for i, angle in enumerate(fins):
            if not (math.isfinite(angle) and abs(angle) <= max_fin_angle):
                msg = f"parameter 'fins' = {list(fins)}: fins[{i}] breaks the rule |fin| <= {max_fin_angle:.6g} rad"
                raise ParameterError(msg)
        return cls((fins[0], fins[1], fins[2], fins[3]), float(p["thrust"]))


class StandinController:
    """Answers each step with the configured command: (fin1, fin2, fin3, fin4, thrust)."""

    def __init__(self, config: StandinConfig) -> None:
        self.config = config
        self.command: tuple[float, float, float, float, float] = (*config.fins, config.thrust)

    def step(self, stamp_ns: int) -> tuple[float, float, float, float, float]:
        """The constant command (the stamp only orders the answers)."""
        return self.command

    @staticmethod
    def safe_command() -> tuple[float, float, float, float, float]:
        """Fins neutral, zero thrust."""
        return (0.0, 0.0, 0.0, 0.0, 0.0)
