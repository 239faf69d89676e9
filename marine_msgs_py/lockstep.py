"""The lock-step time protocol (docs/CONVENTIONS.md), written once (no rclpy: nodes wrap it).

* The plant owns the clock.  For step k it publishes ``/clock`` and its outputs stamped t_k,
  then waits for the command stamped t_k (:class:`CommandGate`), then integrates to t_k+1.
* Every other node runs on message arrival: an :class:`InputSynchronizer` collects one message
  per required input with the same stamp and hands the complete set to the core.
* Several plants of one fleet share one clock (:class:`StepBarrier`): step k+1 goes out from every plant
  only once every plant has integrated step k.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from marine_msgs_py.errors import MessageRejected

__all__ = ["CommandGate", "InputSynchronizer", "StepBarrier"]


class InputSynchronizer:
    """Exact-stamp synchronizer: one value per required input, all with the same stamp.

    ``add`` returns the complete ``{input: value}`` set as soon as the last input of a stamp
    arrives, else None.  Stamps at or before the last completed one are rejected; incomplete
    older sets are dropped when a later stamp completes (their count is kept).
    """

    def __init__(self, required: Iterable[str], *, max_pending: int = 64) -> None:
        self.required: tuple[str, ...] = tuple(required)
        if not self.required:
            msg = "InputSynchronizer needs at least one required input"
            raise ValueError(msg)
        self._pending: dict[int, dict[str, Any]] = {}
        self._max_pending = max_pending
        self.last_completed_ns: int | None = None
        self.dropped_incomplete = 0

    def add(self, name: str, stamp_ns: int, value: Any) -> dict[str, Any] | None:
        """Store ``value`` of input ``name`` at ``stamp_ns``; return the set if now complete."""
        if name not in self.required:
            msg = f"input '{name}' is not one of {self.required}"
            raise MessageRejected(msg)
        if self.last_completed_ns is not None and stamp_ns <= self.last_completed_ns:
            msg = (f"{name} stamp {stamp_ns} ns is not after the last completed step "
                   f"{self.last_completed_ns} ns (stale or repeated)")
            raise MessageRejected(msg)
        slot = self._pending.setdefault(stamp_ns, {})
        if name in slot:
            msg = f"{name} stamp {stamp_ns} ns arrived twice"
            raise MessageRejected(msg)
        slot[name] = value
        if len(slot) == len(self.required):
            del self._pending[stamp_ns]
            for old in [s for s in self._pending if s < stamp_ns]:
                del self._pending[old]
                self.dropped_incomplete += 1
            self.last_completed_ns = stamp_ns
            return slot
        if len(self._pending) > self._max_pending:
            oldest = min(self._pending)
            del self._pending[oldest]
            self.dropped_incomplete += 1
        return None

    def reset(self) -> None:
        """Drop everything pending and forget the last completed stamp."""
        self._pending.clear()
        self.last_completed_ns = None


class CommandGate:
    """The plant's side of lock-step: accept only the command stamped with the awaited step."""

    def __init__(self) -> None:
        self.awaited_ns: int | None = None

    def await_stamp(self, stamp_ns: int) -> None:
        """The plant has published step ``stamp_ns`` and now waits for its command."""
        self.awaited_ns = stamp_ns

    def accept(self, stamp_ns: int) -> None:
        """Raise MessageRejected unless ``stamp_ns`` is the awaited step; then stop waiting."""
        if self.awaited_ns is None:
            msg = f"command stamped {stamp_ns} ns arrived while no step is awaited"
            raise MessageRejected(msg)
        if stamp_ns != self.awaited_ns:
            kind = "stale" if stamp_ns < self.awaited_ns else "from the future"
            msg = f"command stamped {stamp_ns} ns is {kind}: awaiting {self.awaited_ns} ns"
            raise MessageRejected(msg)
        self.awaited_ns = None


class StepBarrier:
    """The one clock of several plants in one process (docs/FLEETS.md, "One clock").

    Each plant calls :meth:`arrive` once it is ready for step 0, and again once it has integrated its step;
    the call of the last plant to arrive returns True, and that caller releases every plant (each then
    publishes its next step).  The first member owns ``/clock``.
    """

    def __init__(self) -> None:
        self.members: list[Any] = []
        self._arrived: set[int] = set()

    def join(self, member: Any) -> None:
        """Add a plant (before the run starts)."""
        self.members.append(member)

    def owns_clock(self, member: Any) -> bool:
        """Whether ``member`` publishes ``/clock`` (the first one joined)."""
        return bool(self.members) and self.members[0] is member

    def arrive(self, member: Any) -> bool:
        """Note that ``member`` is done with the current step; True when it is the last one (then reset)."""
        if all(m is not member for m in self.members):
            msg = "StepBarrier.arrive: not a member"
            raise ValueError(msg)
        self._arrived.add(id(member))
        if len(self._arrived) < len(self.members):
            return False
        self._arrived.clear()
        return True
