"""Target monitor of the target-tracking guidance (seed 001): which target the errors are computed against.

The target comes from a target tracker (in the seed 001 runs our target node's eq. (45), or a real
stack's tracker).  Samples go through :meth:`TargetMonitor.offer`; a sample with a repeated or backward
stamp, or one farther than ``target.max_jump`` from where the last accepted sample predicts the target
(p + v dt), is rejected (MessageRejected, counted by the node) and not used.  At each odom stamp
:meth:`TargetMonitor.target_at` gives the target to track and a status:

* tracking (0): the last accepted sample extrapolated with its velocity to the odom stamp;
* holding station (1): after a jump, or when the last accepted sample is older than
  ``target.stale_after`` sim seconds: the target is held still at its last accepted position
  (velocity 0), so the vehicle stops chasing a target it no longer sees and keeps station at the
  safe distance from where it last was;
* zero thrust (2): no accepted sample for longer than ``target.fail_safe_after``: the controller
  outputs a zero wrench.

A later consistent sample (within ``max_jump`` of the prediction) clears the hold.  The status codes
:data:`TARGET_TRACKING`, :data:`TARGET_HOLD`, :data:`TARGET_ZERO_THRUST` are what the guidance sends
beside its errors.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.parameters import ParameterSpec, check_positive, resolve_parameters
from marine_msgs_py.stamps import StampOrder
from marine_msgs_py.timeutil import ns_from_seconds

__all__ = [
    "MONITOR_PARAMETERS", "STATUS_TEXT", "TARGET_HOLD", "TARGET_STATUS_CODES", "TARGET_TRACKING",
    "TARGET_ZERO_THRUST", "TargetEstimate", "TargetMonitor", "TargetMonitorConfig",
]

#: Target status codes: tracking, holding station, zero thrust.
TARGET_TRACKING, TARGET_HOLD, TARGET_ZERO_THRUST = 0, 1, 2
TARGET_STATUS_CODES: tuple[int, ...] = (TARGET_TRACKING, TARGET_HOLD, TARGET_ZERO_THRUST)
#: What each status means (log lines).
STATUS_TEXT: dict[int, str] = {TARGET_TRACKING: "tracking", TARGET_HOLD: "holding station",
                               TARGET_ZERO_THRUST: "zero thrust"}

MONITOR_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("target.max_jump", 1.0, "m: a target sample this far from its prediction is a jump (rejected, hold)",
                  1e-6, 1e6),
    ParameterSpec("target.stale_after", 0.5, "sim s without an accepted target sample before holding station",
                  1e-6, 1e6),
    ParameterSpec("target.fail_safe_after", 2.0, "sim s without an accepted target sample before zero thrust",
                  1e-6, 1e6),
)


@dataclass(frozen=True)
class TargetMonitorConfig:
    """Validated monitor parameters."""

    max_jump: float
    stale_after_ns: int
    fail_safe_after_ns: int

    PARAMETERS = MONITOR_PARAMETERS

    def __post_init__(self) -> None:
        """max_jump > 0, stale_after > 0 and fail_safe_after >= stale_after (however the config is built)."""
        check_positive("target.max_jump", self.max_jump)
        check_positive("target.stale_after", self.stale_after_ns)
        if self.fail_safe_after_ns < self.stale_after_ns:
            msg = (f"parameter 'target.fail_safe_after' = {self.fail_safe_after_ns * 1e-9:g} breaks the rule "
                   f"fail_safe_after >= stale_after = {self.stale_after_ns * 1e-9:g}")
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> TargetMonitorConfig:
        """Build from a flat mapping (checked in ``__post_init__``)."""
        p = resolve_parameters(MONITOR_PARAMETERS, given)
        return cls(p["target.max_jump"], ns_from_seconds(p["target.stale_after"]),
                   ns_from_seconds(p["target.fail_safe_after"]))


class TargetEstimate(NamedTuple):
    """The target to track at one stamp (NED) and its status code."""

    position: tuple[float, float, float]
    velocity: tuple[float, float, float]
    status: int


class TargetMonitor:
    """Accepts, rejects and extrapolates target samples; see the module docstring."""

    #: What an accepted sample changes (a step refused after its samples were offered puts it back).
    STATE = ("_order", "_stamp", "_position", "_velocity", "_jumped", "jumps")

    def __init__(self, config: TargetMonitorConfig) -> None:
        self.config = config
        self._order = StampOrder("target")
        self._stamp: int | None = None
        self._position: tuple[float, ...] = (0.0, 0.0, 0.0)
        self._velocity: tuple[float, ...] = (0.0, 0.0, 0.0)
        self._jumped = False
        self.jumps = 0

    def _predicted(self, stamp_ns: int) -> tuple[float, ...]:
        dt = (stamp_ns - self._stamp) * 1e-9 if self._stamp is not None else 0.0
        return tuple(p + v * dt for p, v in zip(self._position, self._velocity))

    def offer(self, stamp_ns: int, position: Sequence[float], velocity: Sequence[float]) -> None:
        """Accept a target sample, or raise MessageRejected (repeated/backward stamp, NaN, jump)."""
        self._order.check(stamp_ns)
        position = finite_vector("target position", position, 3)
        velocity = finite_vector("target velocity", velocity, 3)
        if self._stamp is not None:
            miss = math.dist(position, self._predicted(stamp_ns))
            if miss > self.config.max_jump:
                self._jumped = True
                self.jumps += 1
                msg = (f"target jumped {miss:.3g} m from its prediction "
                       f"(max_jump {self.config.max_jump:g} m): holding station")
                raise MessageRejected(msg)
        self._order.accept(stamp_ns)
        self._stamp, self._position, self._velocity, self._jumped = stamp_ns, position, velocity, False

    def target_at(self, stamp_ns: int) -> TargetEstimate | None:
        """The target to track at ``stamp_ns`` (None before any accepted sample)."""
        if self._stamp is None:
            return None
        age = stamp_ns - self._stamp
        if age > self.config.fail_safe_after_ns:
            return TargetEstimate(self._position, (0.0, 0.0, 0.0), TARGET_ZERO_THRUST)  # type: ignore[arg-type]
        if self._jumped or age > self.config.stale_after_ns:
            return TargetEstimate(self._position, (0.0, 0.0, 0.0), TARGET_HOLD)  # type: ignore[arg-type]
        return TargetEstimate(self._predicted(stamp_ns), self._velocity, TARGET_TRACKING)  # type: ignore[arg-type]
