"""Integer-nanosecond sim time, so stamps never drift (SPEC 4)."""

from __future__ import annotations

__all__ = ["NS_PER_S", "ns_from_seconds", "seconds_from_ns"]

NS_PER_S = 1_000_000_000


def ns_from_seconds(seconds: float) -> int:
    """Seconds -> integer nanoseconds, rounded to the nearest nanosecond."""
    return int(round(seconds * NS_PER_S))


def seconds_from_ns(ns: int) -> float:
    """Integer nanoseconds -> seconds."""
    return ns / NS_PER_S
