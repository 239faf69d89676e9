"""Counters of rejected inputs and health flags, reported on ``diagnostics`` (no rclpy)."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

__all__ = ["HealthCounters"]


@dataclass
class HealthCounters:
    """What a node has rejected or noticed since start, by input and kind."""

    rejected: Counter = field(default_factory=Counter)
    flags: dict[str, str] = field(default_factory=dict)
    last_reason: str = ""

    def reject(self, source: str, reason: str) -> None:
        """Count one rejected message from ``source`` with its reason."""
        self.rejected[source] += 1
        self.last_reason = f"{source}: {reason}"

    @property
    def total_rejected(self) -> int:
        """Rejected messages over all inputs."""
        return sum(self.rejected.values())

    def key_values(self) -> list[tuple[str, str]]:
        """Flat (key, value) pairs for a DiagnosticStatus."""
        pairs = [(f"rejected/{k}", str(v)) for k, v in sorted(self.rejected.items())]
        pairs += sorted(self.flags.items())
        if self.last_reason:
            pairs.append(("last_rejection", self.last_reason))
        return pairs
