"""Base class of every node that runs on a synchronised set of inputs (imports rclpy: nodes only).

The guidance, observer, controller and allocator nodes all do the same thing per message:

1. read the stamp and parse the message into what the core takes (a ``parse`` function that
   raises :class:`~marine_msgs_py.errors.MessageRejected`);
2. reject stamps from the future (more than ``max_stamp_lead`` ahead of the node's clock in
   real-time mode, of the last complete step in lock-step mode, and there also more than
   :data:`LOCKSTEP_LEAD_PERIODS` step periods ahead, which could only stall the run);
3. add the value to an exact-stamp :class:`~marine_msgs_py.lockstep.InputSynchronizer`;
4. when the set of a stamp is complete, call the core (:meth:`SynchronizedNode.on_inputs`) and
   publish, stamped with that stamp; a MessageRejected from the core is counted, any other
   exception is logged and counted (``core_exceptions``), and the node keeps its last valid output;
5. publish ``diagnostics`` every ``diagnostics_period`` sim seconds.

A *lag-one* input (``add_input(..., lag_one=True, initial=...)``) is one whose value at stamp t_k
is the message stamped t_k-1, the previous step's stamp (e.g. the wrench the plant applied over the
last period): a complete set of the same-stamp inputs waits until that message is there (lock-step;
``initial`` at the first step); in real-time mode the latest one stamped before t_k is held.
Lag-one messages older than the last step or repeated are rejected.

A *soft* input (:meth:`~SynchronizedNode.add_soft_input`) may be late or absent (a target tracker of
another stack): it never completes a set; its samples go through a :class:`SoftFeed` and each step
gets a :class:`~marine_msgs_py.channel.SoftSamples` of those that arrived for it.  In lock-step a
complete set whose soft samples are there (stamped after the previous step and not after its own) runs
at once; otherwise it waits up to the input's grace (wall seconds; a newer complete set ends the wait
at once), then goes on without (``late``), and later steps do not wait (the source is ``silent``, logged
once) until a sample arrives again (logged).  A soft sample is decoded when its step takes it; one its
parser rejects, or stamped at or before the last step taken, or twice, is counted and still releases
the waiting step.  In real time the other inputs alone make a step, which gets every soft sample that
arrived since the previous one.  Soft inputs are not watched by the real-time watchdog.

In lock-step mode with ``use_sim_time`` the node clock is set to the stamp of each complete input
set (step k's stamp is the ``/clock`` the plant published with step k's outputs, docs/PIPELINE.md)
instead of by a ``/clock`` subscription: one DDS delivery per node and step less.

:class:`SynchronizedNode` writes that once.  A subclass declares its inputs with
:meth:`~SynchronizedNode.add_input` and implements :meth:`~SynchronizedNode.on_inputs` (and,
optionally, :meth:`~SynchronizedNode.report` and :meth:`~SynchronizedNode.publish_safe_output`).

Real-time mode (``mode: realtime``) adds a watchdog: when any input has been silent for
``input_timeout`` wall seconds, the node reports the stale inputs (flag ``stale_inputs``, ERROR
level, diagnostics at once on entering and on leaving) and publishes its safe output
(:meth:`publish_safe_output`: zero thrust, fins neutral for the controller and the allocator)
stamped with the newest stamp it has seen, each time a newer one arrives, until every input is
fresh again.

No output ever carries a stamp older than the node's previous output: a complete input set whose
stamp is not after the last output (a backlog worked through after a safe output) is dropped, and
in real time with ``use_sim_time`` so is a set older than ``max_input_age`` on the node's clock
(late under load: flag ``dropped_stale_sets``).  Subscriptions request
:func:`~marine_msgs_py.qos.input_qos` (volatile by
default, so rclpy's default publishers reach them); publishers offer
:func:`~marine_msgs_py.qos.output_qos`.  Frame ids are the parameters ``world_frame`` and
``body_frame`` (:class:`~marine_msgs_py.topics.FrameIds`, ``self.frames``).  In lock-step the node
reports its readiness until its first step (:meth:`MarineNode.start_readiness_reports`).
"""

from __future__ import annotations

import abc
import math
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.clock import Clock, ClockType

from marine_msgs_py.channel import SoftSamples, expected_at
from marine_msgs_py.conversions import ns_from_time
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.lockstep import InputSynchronizer
from marine_msgs_py.node_base import MarineNode
from marine_msgs_py.parameters import (
    SYNC_NODE_PARAMETERS,
    ParameterSpec,
    check_mode,
)
from marine_msgs_py.qos import input_qos_from_parameters, output_qos
from marine_msgs_py.stamps import time_base_hint
from marine_msgs_py.timeutil import ns_from_seconds
from marine_msgs_py.topics import ODOM, FrameIds

__all__ = ["LOCKSTEP_LEAD_PERIODS", "SoftFeed", "SynchronizedNode"]

#: Lock-step: how many step periods an input stamp may lie ahead of the last complete step (an output published
#: ahead of its step is one period ahead of its reader's next step, two of its last).
LOCKSTEP_LEAD_PERIODS = 3


@dataclass(frozen=True)
class _Input:
    topic: str
    parse: Callable[[Any], Any]
    lag_one: bool = False
    initial: Any = None


#: Complete same-stamp sets (and lag-one messages per input) kept while a lag-one input is missing.
MAX_WAITING_STEPS = 64
#: Samples of a soft input kept ahead of the current step (a source running ahead by more: oldest dropped).
MAX_PENDING_SAMPLES = 64


class SoftFeed:
    """The samples of one soft input and the live / silent state of its source (no rclpy in here).

    Lock-step (``lockstep=True``): samples by stamp; a step takes every sample stamped after the
    previous step and not after its own, oldest first (later ones wait for their step).  The source is
    *live* at the start and again after any sample arrives: a step with no sample may wait for one (the
    node's grace timer calls :meth:`expire`); *silent* after an expiry: steps take what is there at once
    and one with nothing is counted (:attr:`late_steps`).  A sample stamped at or before the last step
    taken, or twice for one stamp, is rejected (MessageRejected) but still shows the source is alive.
    Real time: samples in arrival order; a step takes every one that arrived since the previous step.
    """

    def __init__(self, *, grace_s: float, lockstep: bool = True, every_ns: int = 0, latency_ns: int = 0) -> None:
        self.grace_s = grace_s
        self.lockstep = lockstep
        self.every_ns = every_ns          # a schedule (Port.every_ns, latency_ns): only its steps expect a sample
        self.latency_ns = latency_ns
        self._samples: dict[int, Any] = {}
        self._arrived: list[tuple[int, Any]] = []
        self._last_step_ns: int | None = None
        self.silent = False
        self.late_steps = 0

    def add(self, stamp_ns: int, sample: Any) -> bool:
        """Store the sample of ``stamp_ns``; True if it ends a silent spell.  MessageRejected (after the
        liveness update) if, in lock-step, its stamp is not after the last step taken or arrived twice."""
        revived = self.silent
        self.silent = False
        if not self.lockstep:
            self._arrived.append((stamp_ns, sample))
            if len(self._arrived) > MAX_PENDING_SAMPLES:
                del self._arrived[0]
            return revived
        if self._last_step_ns is not None and stamp_ns <= self._last_step_ns - self.latency_ns:
            msg = (f"sample stamped {stamp_ns} ns came after its step: the node is at {self._last_step_ns} ns "
                   "(late or repeated)")
            raise MessageRejected(msg)
        if stamp_ns in self._samples:
            msg = f"sample stamped {stamp_ns} ns arrived twice"
            raise MessageRejected(msg)
        self._samples[stamp_ns] = sample
        if len(self._samples) > MAX_PENDING_SAMPLES:
            del self._samples[min(self._samples)]
        return revived

    def ready(self, stamp_ns: int) -> bool:
        """True if the step of ``stamp_ns`` may run now: a sample for it is here, the source is silent, or the
        step is not one of its schedule (always in real time)."""
        if not self.lockstep or self.silent or not self.expects(stamp_ns):
            return True
        return any(s <= stamp_ns for s in self._samples)

    def expects(self, stamp_ns: int) -> bool:
        """Whether the step of ``stamp_ns`` is one a sample comes for (every step without a schedule)."""
        return expected_at(stamp_ns, self.every_ns, self.latency_ns)

    def expire(self) -> None:
        """The grace of the waiting step ran out: the source is silent until its next sample."""
        self.silent = True

    def take(self, stamp_ns: int) -> list[tuple[int, Any]]:
        """(stamp, sample) of the step ``stamp_ns``, oldest first (lock-step: stamped after the previous step
        and not after this one; none: the step goes on without, counted in :attr:`late_steps`)."""
        if not self.lockstep:
            taken, self._arrived = self._arrived, []
            return taken
        stamps = sorted(s for s in self._samples if s <= stamp_ns)
        self._last_step_ns = stamp_ns
        if not stamps and self.expects(stamp_ns):
            self.late_steps += 1
        return [(s, self._samples.pop(s)) for s in stamps]


@dataclass
class _SoftInput:
    topic: str
    parse: Callable[[Any], Any]
    feed: SoftFeed
    timer: Any = None              # lock-step grace timer (wall clock), cancelled while no step waits


class SynchronizedNode(MarineNode, metaclass=abc.ABCMeta):
    """Parse -> synchronise per stamp -> core -> publish, with rejection counts, diagnostics and watchdog."""

    #: Where a MessageRejected of the core is counted (the state input, as the cores reject states).
    CORE_SOURCE = ODOM

    def __init__(self, node_name: str, specs: Sequence[ParameterSpec], **kwargs: Any) -> None:
        super().__init__(node_name, (*specs, *SYNC_NODE_PARAMETERS), **kwargs)
        p = self.parameters
        self.mode: str = check_mode(p["mode"])
        self.qos = output_qos(int(p["qos_depth"]))        # what the publishers offer
        self.input_qos = input_qos_from_parameters(p)      # what the subscriptions request
        self.frames = FrameIds.from_parameters(p)
        self.input_timeout = float(p["input_timeout"])
        self._max_input_age_ns = ns_from_seconds(p["max_input_age"])
        self.dropped_stale_sets = 0
        self._dropping = False            # the last complete set was dropped as stale (WARN while so)
        self._max_lead_ns = ns_from_seconds(p["max_stamp_lead"])
        self._diagnostics_period_ns = ns_from_seconds(p["diagnostics_period"])
        self._next_diagnostics_ns = 0
        self._inputs: dict[str, _Input] = {}
        self._sync: InputSynchronizer | None = None
        self._waiting: dict[int, dict[str, Any]] = {}     # complete sets waiting for a lag-one input
        self._lagged: dict[str, dict[int, Any]] = {}      # lag-one messages by input and stamp
        self._soft: dict[str, _SoftInput] = {}
        self.soft_wait_ns: int | None = None               # lock-step: the step waiting for a soft input
        self.last_step_ns: int | None = None               # stamp of the last step the core took
        self._period_ns = 0                                 # between the last two steps (0: fewer than two)
        self._started_wall = time.monotonic()
        self.last_input_wall: dict[str, float] = {}
        self.newest_stamp_ns: int | None = None
        self.last_output_ns: int | None = None
        self.stale_inputs: tuple[str, ...] = ()
        self.safe_outputs = 0
        self.core_exceptions = 0
        # lock-step: a complete input set of stamp t_k is step k, whose /clock the plant published
        # with it, so the node clock follows the completed stamps, not a /clock subscription
        self._clock_follows_steps = self.mode == "lockstep" and self.clock_from_received_stamps()
        if self.mode == "realtime":
            # a wall (steady) clock: with use_sim_time the node clock stops when the plant does
            self.create_timer(min(0.1, self.input_timeout / 5.0), self.check_inputs,
                              clock=Clock(clock_type=ClockType.STEADY_TIME))
        else:
            self.start_readiness_reports()

    # --- for subclasses ---------------------------------------------------------------------
    def add_input(self, name: str, msg_type: Any, topic: str, parse: Callable[[Any], Any],
                  callback: Callable[[Any], None] | None = None, *, lag_one: bool = False,
                  initial: Any = None) -> None:
        """Require input ``name`` from ``topic``; ``parse(msg)`` gives the core's value or raises MessageRejected.

        ``callback`` is the node's public callback (which calls :meth:`receive`), so tests can call it.
        ``lag_one``: the value at step t_k is the message stamped t_k-1 (``initial`` at the first step).
        """
        self._inputs[name] = _Input(topic, parse, lag_one, initial)
        if lag_one:
            self._lagged[name] = {}
        self._sync = InputSynchronizer(tuple(n for n, spec in self._inputs.items() if not spec.lag_one))
        self.require_publisher(self.create_decoded_subscription(
            msg_type, topic, callback or partial(self.receive, name), self.input_qos))

    def add_soft_input(self, name: str, msg_type: Any, topic: str, parse: Callable[[Any], Any],
                       callback: Callable[[Any], None] | None = None, *, grace_s: float, every_ns: int = 0,
                       latency_ns: int = 0) -> Any:
        """Take the soft input ``name`` from ``topic`` (module docstring): its value at a step is a
        :class:`~marine_msgs_py.channel.SoftSamples` of the samples ``parse`` accepted.  ``grace_s``: how long a
        lock-step step waits for its sample (wall seconds); ``every_ns``, ``latency_ns``: its schedule
        (:class:`~marine_msgs_py.channel.Port`).  Returns the subscription (the caller decides
        whether readiness waits for its publisher)."""
        lockstep = self.mode == "lockstep"
        soft = _SoftInput(topic, parse, SoftFeed(grace_s=grace_s, lockstep=lockstep, every_ns=every_ns,
                                                 latency_ns=latency_ns))
        if lockstep:
            soft.timer = self.create_timer(grace_s, partial(self.on_grace_expired, name),
                                           clock=Clock(clock_type=ClockType.STEADY_TIME))
            soft.timer.cancel()
        self._soft[name] = soft
        return self.create_decoded_subscription(msg_type, topic, callback or partial(self.receive_soft, name),
                                                self.input_qos)

    @abc.abstractmethod
    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> Any:
        """Run the core on the complete input set of ``stamp_ns`` and publish; return what was published.

        Raise MessageRejected (nothing published, the core's state untouched) when the core refuses.
        """

    def report(self, output: Any) -> None:
        """Put the last output into ``self.health.flags`` before a diagnostics message (default: nothing)."""

    def publish_safe_output(self, stamp_ns: int) -> bool:
        """Publish the safe output stamped ``stamp_ns`` (real-time watchdog); return False if the node has none."""
        return False

    @staticmethod
    def require_finite(values: Iterable[float], what: str) -> None:
        """Raise MessageRejected unless every value is finite (no output ever carries a NaN)."""
        for v in values:
            if not math.isfinite(v):
                msg = f"{what} is not finite ({v}): not published"
                raise MessageRejected(msg)

    # --- inputs -----------------------------------------------------------------------------
    def receive(self, name: str, msg: Any) -> None:
        """Parse, check and synchronise one message of input ``name``; run the core when its set is complete."""
        spec = self._inputs[name]
        assert self._sync is not None
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            value = spec.parse(msg)
            self._check_lead(stamp_ns)
            if spec.lag_one:
                self._store_lagged(name, stamp_ns, value)
                inputs = None
            else:
                inputs = self._sync.add(name, stamp_ns, value)
        except MessageRejected as exc:
            self.reject(spec.topic, str(exc))
            return
        self.last_input_wall[name] = time.monotonic()
        if self.newest_stamp_ns is None or stamp_ns > self.newest_stamp_ns:
            self.newest_stamp_ns = stamp_ns
        self.health.flags["dropped_incomplete_steps"] = str(self._sync.dropped_incomplete)
        if inputs is not None:
            self._waiting[stamp_ns] = inputs
            if len(self._waiting) > MAX_WAITING_STEPS:
                oldest = min(self._waiting)
                del self._waiting[oldest]
                self.reject(spec.topic, f"step {oldest} ns dropped: its lag-one inputs never arrived")
        self._advance()

    # --- soft inputs ------------------------------------------------------------------------
    def receive_soft(self, name: str, msg: Any) -> None:
        """One sample of the soft input ``name``: stored for its step (decoded then), releasing a step
        that waits for it; a repeated, late or unstamped sample is counted but shows the source is alive."""
        soft = self._soft[name]
        was_silent = soft.feed.silent
        try:
            soft.feed.add(ns_from_time(msg.header.stamp), msg)
        except MessageRejected as exc:
            self.reject(soft.topic, str(exc))
        if was_silent and not soft.feed.silent:
            self.get_logger().info(f"{soft.topic} arrives again: steps wait for it again")
        if self.soft_wait_ns is not None:
            self._advance()

    def on_grace_expired(self, name: str) -> None:
        """The grace of the soft input ``name`` ran out (its wall timer): the waiting step goes on without."""
        soft = self._soft[name]
        soft.timer.cancel()
        stamp_ns = self.soft_wait_ns
        if stamp_ns is None:
            return
        if not soft.feed.ready(stamp_ns):
            self._expire_soft(soft, stamp_ns)
        self._advance()

    def _expire_soft(self, soft: _SoftInput, stamp_ns: int) -> None:
        if not soft.feed.silent:
            self.get_logger().warning(
                f"no {soft.topic} for step {stamp_ns} ns within {soft.feed.grace_s:g} s: going on without it; "
                "steps no longer wait for it until it arrives again")
        soft.feed.expire()

    def _soft_ready(self, stamp_ns: int) -> bool:
        """Whether the complete set of ``stamp_ns`` may run as far as the soft inputs go (lock-step: their
        samples are there, the sources are silent, or a newer set waits); else start the graces."""
        if not self._soft or self.mode != "lockstep":
            return True
        missing = [soft for soft in self._soft.values() if not soft.feed.ready(stamp_ns)]
        stale = self.last_output_ns is not None and stamp_ns <= self.last_output_ns
        if missing and not stale and max(self._waiting) > stamp_ns:    # a newer step: this one goes on first
            for soft in missing:
                self._expire_soft(soft, stamp_ns)
            missing = []
        if not missing or stale:
            if self.soft_wait_ns is not None:
                self.soft_wait_ns = None
                for soft in self._soft.values():
                    soft.timer.cancel()
            return True
        if self.soft_wait_ns != stamp_ns:
            self.soft_wait_ns = stamp_ns
            for soft in missing:
                soft.timer.reset()
        return False

    def _take_soft(self, stamp_ns: int) -> dict[str, SoftSamples]:
        """Every soft input's samples of the step ``stamp_ns``, decoded (a rejected one is counted)."""
        out: dict[str, SoftSamples] = {}
        lockstep = self.mode == "lockstep"
        for name, soft in self._soft.items():
            taken = soft.feed.take(stamp_ns)
            samples = []
            for stamp, msg in taken:
                try:
                    samples.append((stamp, soft.parse(msg)))
                except MessageRejected as exc:
                    self.reject(soft.topic, str(exc))
            late = lockstep and not taken and soft.feed.expects(stamp_ns)
            out[name] = SoftSamples(tuple(samples), late=late, silent=lockstep and soft.feed.silent)
        return out

    # --- lag-one inputs ---------------------------------------------------------------------
    def _store_lagged(self, name: str, stamp_ns: int, value: Any) -> None:
        stored = self._lagged[name]
        if self.last_step_ns is not None and stamp_ns < self.last_step_ns:
            msg = f"{name} stamped {stamp_ns} ns is stale: the node is at {self.last_step_ns} ns"
            raise MessageRejected(msg)
        if stamp_ns in stored:
            msg = f"{name} stamped {stamp_ns} ns arrived twice"
            raise MessageRejected(msg)
        stored[stamp_ns] = value
        if len(stored) > MAX_WAITING_STEPS:
            del stored[min(stored)]

    def _held_values(self, stamp_ns: int) -> dict[str, Any] | None:
        """The lag-one values of step ``stamp_ns``, or None while one has not arrived."""
        held: dict[str, Any] = {}
        last = self.last_step_ns
        for name, stored in self._lagged.items():
            if last is None:
                held[name] = self._inputs[name].initial
            elif self.mode == "lockstep":
                if last not in stored:
                    return None
                held[name] = stored[last]
            else:
                earlier = [s for s in stored if s < stamp_ns]
                if not earlier:
                    return None
                held[name] = stored[max(earlier)]
        return held

    def _advance(self) -> None:
        """Run the core on every waiting set, in stamp order, as far as the lag-one inputs allow."""
        while self._waiting:
            stamp_ns = min(self._waiting)
            held = self._held_values(stamp_ns)
            if held is None or not self._soft_ready(stamp_ns):
                return
            inputs = self._waiting.pop(stamp_ns)
            inputs.update(held)
            if self._clock_follows_steps:
                self.set_sim_time(stamp_ns)
                self.stop_readiness_reports()
            if self._is_stale(stamp_ns):
                continue
            if self._soft:
                inputs.update(self._take_soft(stamp_ns))
            self._run_core(stamp_ns, inputs)

    def _is_stale(self, stamp_ns: int) -> bool:
        """Drop (and count) a complete set not after the last output, or, in real time with
        ``use_sim_time`` (the node's clock and the stamps both the plant's time), older than
        ``max_input_age`` on the node's clock: no output may go backwards or go out late."""
        late = False
        if self.last_output_ns is not None and stamp_ns <= self.last_output_ns:
            late = True
        elif self.mode == "realtime" and self.ros_clock().ros_time_is_active:
            now_ns = self.get_clock().now().nanoseconds
            late = now_ns > 0 and stamp_ns < now_ns - self._max_input_age_ns
            if late and time_base_hint(stamp_ns, now_ns):
                self.get_logger().warning(f"input set stamped {stamp_ns} ns dropped as stale at {now_ns} ns"
                                          f"{time_base_hint(stamp_ns, now_ns)}", throttle_duration_sec=5.0)
        if late:
            self.dropped_stale_sets += 1
            self.health.flags["dropped_stale_sets"] = str(self.dropped_stale_sets)
        if late != self._dropping:        # starting or stopping to drop is a change of health
            self._dropping = late
            self.publish_health_if_changed(self.diagnostics_stamp_ns())
        return late

    def _forget_lagged_before(self, stamp_ns: int) -> None:
        for stored in self._lagged.values():
            older = [s for s in stored if s < stamp_ns]
            if self.mode == "realtime" and older:
                older.remove(max(older))          # still the held one until a newer arrives
            for s in older:
                del stored[s]

    def _check_lead(self, stamp_ns: int) -> None:
        """MessageRejected for a stamp from the future: real time, more than ``max_stamp_lead`` ahead of the
        node's clock; lock-step, ahead of the last complete step (sim time 0 before the first) by more than
        ``max_stamp_lead`` or, once two steps have run, by more than :data:`LOCKSTEP_LEAD_PERIODS` of their
        period (a stamp further ahead would complete a step the plant has not reached and make every real
        input until then stale: the run would stall)."""
        lead_ns = self._max_lead_ns
        if self.mode == "realtime":
            now_ns = self.get_clock().now().nanoseconds
            reference = now_ns if now_ns > 0 else None      # sim time not received yet: no check
        else:
            last = self._sync.last_completed_ns if self._sync is not None else None
            reference = 0 if last is None else last
            if last is not None and self._period_ns:
                lead_ns = min(lead_ns, LOCKSTEP_LEAD_PERIODS * self._period_ns)
        if reference is not None and stamp_ns > reference + lead_ns:
            msg = (f"stamp {stamp_ns} ns lies in the future: more than {lead_ns * 1e-9:g} s after {reference} ns"
                   f"{time_base_hint(stamp_ns, reference)}")
            raise MessageRejected(msg)

    def _run_core(self, stamp_ns: int, inputs: Mapping[str, Any]) -> None:
        try:
            output = self.on_inputs(stamp_ns, inputs)
        except MessageRejected as exc:
            self.reject(self.CORE_SOURCE, str(exc))
            return
        except Exception as exc:  # noqa: BLE001 - no exception may end a node
            self.core_exceptions += 1
            self.health.flags["core_exceptions"] = str(self.core_exceptions)
            self.get_logger().error(f"core raised {type(exc).__name__} at {stamp_ns} ns: {exc} "
                                    "(step skipped, last output stands)", throttle_duration_sec=1.0)
            return
        self.last_output_ns = stamp_ns
        if self.last_step_ns is not None:
            self._period_ns = stamp_ns - self.last_step_ns
        self.last_step_ns = stamp_ns
        self._forget_lagged_before(stamp_ns)
        if stamp_ns >= self._next_diagnostics_ns:
            self._next_diagnostics_ns = stamp_ns + self._diagnostics_period_ns
            self.report(output)
            self.publish_health(stamp_ns)

    def publish_health(self, stamp_ns: int) -> None:
        """Diagnostics with the level of :meth:`health_level`."""
        self.publish_diagnostics(stamp_ns)

    def health_level(self) -> tuple[bytes, str]:
        """ERROR while inputs are stale (real-time); WARN while complete sets are dropped as stale;
        else the counters' level."""
        if self.stale_inputs:
            return DiagnosticStatus.ERROR, f"stale inputs {list(self.stale_inputs)}: safe output"
        level, text = super().health_level()
        if level == DiagnosticStatus.OK and self._dropping:
            return DiagnosticStatus.WARN, f"dropping stale input sets ({self.dropped_stale_sets} so far)"
        return level, text

    def health_state(self) -> tuple[Any, ...]:
        return (*super().health_state(), self.stale_inputs)

    def diagnostics_stamp_ns(self) -> int:
        """The node's last output stamp or newest input stamp, if later than its clock (no diagnostics
        stamp goes backwards from the outputs')."""
        stamps = [s for s in (self.last_output_ns, self.newest_stamp_ns) if s is not None]
        return max([super().diagnostics_stamp_ns(), *stamps])

    # --- real-time watchdog -----------------------------------------------------------------
    def check_inputs(self) -> None:
        """Watchdog tick (real-time): safe output while any input is older than ``input_timeout``."""
        now = time.monotonic()
        stale = tuple(n for n in self._inputs
                      if now - self.last_input_wall.get(n, self._started_wall) > self.input_timeout)
        if stale and not self.stale_inputs:
            self.get_logger().error(f"inputs {list(stale)} silent for more than {self.input_timeout} s: safe output")
        elif not stale and self.stale_inputs:
            self.get_logger().info("every input is fresh again: leaving the safe output")
        self.stale_inputs = stale
        self.health.flags["stale_inputs"] = ",".join(stale)
        stamp = self.newest_stamp_ns
        if stale and stamp is not None and (self.last_output_ns is None or stamp > self.last_output_ns) \
                and self.publish_safe_output(stamp):
            self.last_output_ns = stamp
            self.safe_outputs += 1
            self.health.flags["safe_outputs"] = str(self.safe_outputs)
            self.publish_health(stamp)
        else:   # entering or leaving the safe output is reported at once, a new safe output or not
            self.publish_health_if_changed(self.diagnostics_stamp_ns())
