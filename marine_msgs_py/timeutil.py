"""Integer-nanosecond sim time, so stamps never drift (docs/CONVENTIONS.md)."""

from __future__ import annotations

from marine_msgs_py.errors import MessageRejected

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = ["NS_PER_S", "ns_from_seconds", "sec_nanosec_from_ns", "seconds_from_ns"]

NS_PER_S = 1_000_000_000


def ns_from_seconds(seconds: float) -> int:
    """Seconds -> integer nanoseconds, rounded to the nearest nanosecond."""
    return int(round(seconds * NS_PER_S))


def sec_nanosec_from_ns(ns: int) -> tuple[int, int]:
    """Integer nanoseconds -> (sec, nanosec) of a ROS stamp; MessageRejected if negative."""
    if ns < 0:
        msg = f"stamp {ns} ns is negative"
        raise MessageRejected(msg)
    return ns // NS_PER_S, ns % NS_PER_S


def seconds_from_ns(ns: int) -> float:
    """Integer nanoseconds -> seconds."""
    return ns / NS_PER_S
