"""Lock-step target feed of the seed 001 guidance: which ``target/odom`` sample each step uses, and
whether the step may wait for it.  No rclpy here (the node owns the wall timer).

In lock-step the target node answers each ``odom`` with the sample of the same stamp, so a step
normally runs on exactly the sample of its stamp and the run is deterministic.  A step takes every
sample stamped after the previous step and not after its own (an outside tracker's stamps need not
match the odom stamps), oldest first; later ones wait for their step.  A target that never
arrives (a target node that died or hangs, an outside tracker that stops publishing, none started)
must not stall the loop as a missing lock-step input would:

* *live* (the start, and again after any sample arrives): a step with no such sample waits for one
  up to ``target.lockstep_grace`` wall seconds (the node's timer calls :meth:`expire`);
* *silent* (a grace expired): steps run at once, without waiting, on what the
  :class:`~guidance_node.target5_target_monitor.TargetMonitor` holds -- the last accepted sample
  extrapolated, then, after its sim-time timeouts, hold station and zero thrust -- and each such
  step is counted (:attr:`TargetFeed.late_steps`).

A sample stamped at or before the last step taken, or twice for one stamp, is rejected
(MessageRejected, counted by the node) but still shows the target is alive again.
"""

from __future__ import annotations

from typing import Any

from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.parameters import ParameterSpec

__all__ = ["FEED_PARAMETERS", "TargetFeed"]

FEED_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("target.lockstep_grace", 2.0,
                  "lock-step: wall seconds a step waits for its target/odom sample before it goes on with the "
                  "held target (keep it below the plant's lockstep_timeout)", 1e-3, 600.0),
    ParameterSpec("target.source_node", "target",
                  "lock-step: the node that publishes target/odom; when it is one of start_peers (it runs in "
                  "this scenario) readiness waits for its publisher"),
)

#: Samples kept ahead of the current step (a target running ahead by more is dropped, oldest first).
MAX_PENDING_SAMPLES = 64


class TargetFeed:
    """Target samples by stamp and the live/silent state of the source; see the module docstring."""

    def __init__(self, *, grace_s: float) -> None:
        self.grace_s = grace_s
        self._samples: dict[int, Any] = {}
        self._last_step_ns: int | None = None
        self.silent = False
        self.late_steps = 0

    def add(self, stamp_ns: int, sample: Any) -> bool:
        """Store the sample of ``stamp_ns``; returns True if it ends a silent spell.

        MessageRejected (after the liveness update) if the stamp is not after the last step taken or
        arrived twice."""
        revived = self.silent
        self.silent = False
        if self._last_step_ns is not None and stamp_ns <= self._last_step_ns:
            msg = (f"target/odom stamped {stamp_ns} ns came after its step: the guidance is at "
                   f"{self._last_step_ns} ns (late or repeated)")
            raise MessageRejected(msg)
        if stamp_ns in self._samples:
            msg = f"target/odom stamped {stamp_ns} ns arrived twice"
            raise MessageRejected(msg)
        self._samples[stamp_ns] = sample
        if len(self._samples) > MAX_PENDING_SAMPLES:
            del self._samples[min(self._samples)]
        return revived

    def ready(self, stamp_ns: int) -> bool:
        """True if the step of ``stamp_ns`` may run now: a sample for it is here, or the source is silent."""
        return self.silent or any(s <= stamp_ns for s in self._samples)

    def expire(self) -> None:
        """The grace of the waiting step ran out: the source is silent until its next sample."""
        self.silent = True

    def take(self, stamp_ns: int) -> list[Any]:
        """The samples of the step ``stamp_ns`` (stamped after the previous step and not after this one),
        oldest first; none: the step goes on without one (counted in :attr:`late_steps`)."""
        stamps = sorted(s for s in self._samples if s <= stamp_ns)
        self._last_step_ns = stamp_ns
        if not stamps:
            self.late_steps += 1
        return [self._samples.pop(s) for s in stamps]
