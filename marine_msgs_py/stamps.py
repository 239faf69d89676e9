"""The stamp-order rule of every core and node input, written once (no rclpy).

A stamp is an integer number of nanoseconds >= 0, and each one must be later than the last
accepted one: a repeated or backward stamp is a :class:`~marine_msgs_py.errors.MessageRejected`
that leaves the caller's state unchanged.  :class:`StampOrder` checks that and gives the step
length in seconds, ``(t_k - t_k-1) * 1e-9`` (the one formula of every fixed-step core here).
"""

from __future__ import annotations

from typing import Any

from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.mathutils import stamp_ns_of

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = ["WALL_TIME_FROM_NS", "StampOrder", "time_base_hint"]

#: Stamps from here on (2001-09-09) are read as wall time; a simulation's clock starts at 0 and never gets there.
WALL_TIME_FROM_NS = 1_000_000_000 * 1_000_000_000


def time_base_hint(stamp_ns: int, clock_ns: int) -> str:
    """The fix, when a stamp and the clock it is judged by are on different time bases (one wall time, the
    other a simulation's ``/clock``); "" when both are on the same one."""
    if stamp_ns >= WALL_TIME_FROM_NS > clock_ns:
        return ("; it looks like wall time while this run's clock is the plant's /clock (sim time): run the "
                "publishing node with use_sim_time:=true and stamp with its clock, or copy the input's stamp")
    if clock_ns >= WALL_TIME_FROM_NS > stamp_ns:
        return "; it looks like sim time while this node runs on wall time: start it with use_sim_time:=true"
    return ""


class StampOrder:
    """Integer-ns stamps that must strictly increase; ``what`` names the input in the error messages.

    A core calls :meth:`check` before it computes and :meth:`accept` once the step has been taken
    (so a step refused for another reason does not consume the stamp); a node input that needs no
    step length calls :meth:`admit`.
    """

    def __init__(self, what: str = "") -> None:
        self.what = what
        self.last_ns: int | None = None

    def check(self, stamp_ns: Any) -> float | None:
        """Seconds since the last accepted stamp (None before the first); accepts nothing.

        MessageRejected if ``stamp_ns`` is not an integer >= 0 or not later than the last accepted one.
        """
        stamp = stamp_ns_of(stamp_ns)    # an int: compared and subtracted natively when compiled
        last = self.last_ns
        if last is None:
            return None
        if stamp <= last:
            kind = "repeats it" if stamp == last else "goes backwards"
            prefix = f"{self.what} " if self.what else ""
            msg = f"{prefix}stamp {stamp} ns is not later than the previous one ({last} ns): it {kind}"
            raise MessageRejected(msg)
        return (stamp - last) * 1e-9

    def accept(self, stamp_ns: int) -> None:
        """Record ``stamp_ns`` as the last accepted stamp (after every other check of the step passed)."""
        self.last_ns = stamp_ns

    def admit(self, stamp_ns: Any) -> None:
        """:meth:`check` and :meth:`accept` in one (an input whose only rule is the order)."""
        self.check(stamp_ns)
        self.accept(stamp_ns)

    def reset(self) -> None:
        """Forget the last stamp (a restart)."""
        self.last_ns = None
