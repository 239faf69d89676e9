"""The feasibility monitor: sustained actuator saturation, reported the same way for every vehicle.

A component that writes actuator commands (a controller's joint torques or wrench with its limits, an
allocator's fin angles or thrusts) names them in :attr:`~marine_msgs_py.component.Component.actuators`: an
:class:`ActuatorLimits` (which output, the actuators' names, their lower and upper limits, and how to read
the commands from the output's value).  :class:`SaturationMonitor` follows those commands step by step: an
actuator at its limit (within ``tolerance`` of it, relative) for ``sustain_s`` seconds or more is
**saturated**, a demand the vehicle cannot follow.  The node reports it as a diagnostics WARN naming the
actuator, its limit and how long it has been there (so the bag holds it), and the evaluation runs the same
monitor over the recorded commands (``sustained_saturation``, ``longest_saturation_s``).  docs/FAULTS.md,
"Feasibility monitor".  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from marine_msgs_py.errors import ParameterError

__all__ = ["SUSTAIN_S", "ActuatorLimits", "SaturationMonitor", "longest_saturation"]

#: Seconds at a limit from which an actuator counts as saturated (a reaching phase or a step is shorter).
SUSTAIN_S = 1.0


@dataclass(frozen=True)
class ActuatorLimits:
    """The actuators of one output: ``names``, limits ``lower`` <= u <= ``upper`` per actuator, and
    ``commands(value)``: the commands of a value of output ``output``, in the order of ``names``."""

    output: str
    names: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    commands: Callable[[Any], Sequence[float]]

    def __post_init__(self) -> None:
        if not (len(self.names) == len(self.lower) == len(self.upper)) or not self.names:
            msg = f"actuators of '{self.output}': {len(self.names)} names, {len(self.lower)} lower and " \
                  f"{len(self.upper)} upper limits"
            raise ParameterError(msg)
        for name, low, high in zip(self.names, self.lower, self.upper):
            if not low < high:
                msg = f"actuator '{name}' of '{self.output}': lower limit {low} must be below upper {high}"
                raise ParameterError(msg)

    @classmethod
    def symmetric(cls, output: str, names: Sequence[str], limits: Sequence[float],
                  commands: Callable[[Any], Sequence[float]]) -> ActuatorLimits:
        """Limits -u_max <= u <= u_max per actuator."""
        return cls(output, tuple(names), tuple(-abs(u) for u in limits), tuple(abs(u) for u in limits), commands)


class SaturationMonitor:
    """Which actuators have sat at a limit for ``sustain_s`` seconds or more (module docstring)."""

    def __init__(self, limits: ActuatorLimits, *, sustain_s: float = SUSTAIN_S, tolerance: float = 1e-3) -> None:
        if not sustain_s > 0.0 or not 0.0 <= tolerance < 1.0:
            msg = f"saturation monitor: sustain_s {sustain_s} must be > 0 and tolerance {tolerance} in [0, 1)"
            raise ParameterError(msg)
        self.limits = limits
        self.sustain_ns = round(sustain_s * 1e9)
        span = [high - low for low, high in zip(limits.lower, limits.upper)]
        self._low = tuple(low + tolerance * s for low, s in zip(limits.lower, span))
        self._high = tuple(high - tolerance * s for high, s in zip(limits.upper, span))
        self._since: list[int | None] = [None] * len(limits.names)   # stamp each actuator reached its limit
        self.warnings = 0                   # times an actuator became saturated
        self.longest_ns = [0] * len(limits.names)
        self._reported: frozenset[int] = frozenset()
        self._saturated: tuple[int, ...] = ()     # :meth:`saturated` as of the last update
        self._events: list[tuple[str, str]] = []

    def update(self, stamp_ns: int, value: Any) -> None:
        """Follow the commands of one published output value stamped ``stamp_ns``."""
        commands = self.limits.commands(value)
        for i, u in enumerate(commands):
            at_limit = u <= self._low[i] or u >= self._high[i]
            since = self._since[i]
            if not at_limit:
                since = None
            elif since is None:
                since = stamp_ns
            self._since[i] = since
            if since is not None:
                self.longest_ns[i] = max(self.longest_ns[i], stamp_ns - since)
        self._saturated = tuple(i for i, since in enumerate(self._since)
                                if since is not None and stamp_ns - since >= self.sustain_ns)
        saturated = frozenset(self._saturated)
        if saturated == self._reported:
            return
        for i in sorted(saturated - self._reported):
            self.warnings += 1
            self._events.append(("warn", self._describe(i)))
        for i in sorted(self._reported - saturated):
            self._events.append(("info", f"actuator {self.limits.names[i]} off its limit again"))
        self._reported = saturated

    def saturated(self) -> list[int]:
        """Indices of the actuators saturated now (at a limit for ``sustain_s`` or more; found by :meth:`update`,
        the node asks several times a step)."""
        return list(self._saturated)

    def _describe(self, i: int) -> str:
        low, high = self.limits.lower[i], self.limits.upper[i]
        return (f"actuator {self.limits.names[i]} at its limit (range [{low:g}, {high:g}]) for "
                f"{self.sustain_ns * 1e-9:g} s or longer: a demand the vehicle cannot follow")

    def condition(self) -> tuple[str, str] | None:
        """("warn", which actuators are at their limits) while one is saturated; None otherwise (the text
        changes only when the set of saturated actuators does; how long is in :meth:`flags`)."""
        saturated = self.saturated()
        if not saturated:
            return None
        return "warn", "; ".join(self._describe(i) for i in saturated)

    def events(self) -> list[tuple[str, str]]:
        """The changes since the last call (an actuator saturated, or off its limit again)."""
        out, self._events = self._events, []
        return out

    def flags(self) -> dict[str, str]:
        """Diagnostics key-values: the saturated actuators now, the warnings so far, the longest time at a limit."""
        saturated = self.saturated()
        return {"saturated_actuators": ",".join(self.limits.names[i] for i in saturated) or "none",
                "saturation_warnings": str(self.warnings),
                "longest_saturation_s": f"{max(self.longest_ns) * 1e-9:.3f}"}


def longest_saturation(limits: ActuatorLimits, stamps: Sequence[int], values: Sequence[Any], *,
                       sustain_s: float = SUSTAIN_S) -> tuple[dict[str, float], int]:
    """({actuator: longest seconds at a limit}, warnings) of a recorded command series, as the node's monitor
    saw it."""
    monitor = SaturationMonitor(limits, sustain_s=sustain_s)
    for stamp, value in zip(stamps, values):
        monitor.update(stamp, value)
    return {name: ns * 1e-9 for name, ns in zip(limits.names, monitor.longest_ns)}, monitor.warnings
