"""Base node of every plant: the time protocol of docs/CONVENTIONS.md written once (lock-step and real-time).

A plant node owns the simulation clock.  :class:`LockstepPlantNode` owns everything that is the
same for every vehicle:

* ``/clock`` and the diagnostics cadence (every ``diagnostics_period`` sim seconds);
* lock-step (``mode: lockstep``, default): wait until every node named in ``start_after_nodes``
  (the launcher names the scenario's own nodes) has reported ready on ``diagnostics`` (status
  ``<node>/start``: its inputs matched by their publishers, its outputs by their subscribers) and
  the command has a matched publisher -- without names, until ``min_subscribers`` subscriptions of
  ``odom`` (:attr:`~LockstepPlantNode.PRIMARY_OUTPUT`: ``joint_states`` for the arm) and
  ``min_subscribers_per_output`` of every other output are matched -- publish step k, accept only
  the command stamped t_k (:class:`CommandGate`), integrate to t_k+1, repeat; abort with exit code
  3 when no valid command arrives within
  ``lockstep_timeout`` wall seconds; after the last step flush every output and finish with 0;
* real-time (``mode: realtime``): with names in ``start_after_nodes`` (the launcher names the recorder),
  step 0 waits for the same gate as in lock-step, at most ``realtime_start_timeout`` wall seconds, then
  starts anyway with a WARN (the wait is logged and reported as the flag ``start_wait_s``); then
  a wall timer steps the core with the latest valid command held;
  commands from the future or with repeated / backward stamps are rejected; a command whose stamp
  is more than ``command_timeout`` behind the plant's clock is not held (flag ``stale_commands``);
  after ``command_timeout`` wall seconds without a valid command, or once the held command's
  stamp is ``command_timeout`` behind the plant's clock, the plant enters fail-safe (the
  subclass's fail-safe command), reported as the ``fail_safe`` flag and an ERROR diagnostics level
  at once (and again at once when it leaves it).

A subclass builds its core and publishers (with :meth:`create_output_publisher`, so they are
flushed at the end), then calls :meth:`start_protocol`, and implements the hooks:
:meth:`parse_command` (message -> command, raising MessageRejected), :meth:`hold_command`,
:meth:`hold_fail_safe`, :meth:`step_core`, :meth:`publish_outputs`; it sets ``self.plant`` to its
core, a :class:`~plant_sim_node.sim_clock.SimClock`, whose time and end the protocol follows.
"""

from __future__ import annotations

import abc
import time
from collections.abc import Sequence
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.clock import Clock as WallClock
from rclpy.clock import ClockType
from rclpy.duration import Duration
from rclpy.publisher import Publisher
from rclpy.qos import QoSProfile
from rosgraph_msgs.msg import Clock

from marine_msgs_py.conversions import clock_from_ns, ns_from_time
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.lockstep import CommandGate, StepBarrier
from marine_msgs_py.node_base import READINESS_KEY, MarineNode, readiness_status_name
from marine_msgs_py.parameters import (
    LOCKSTEP_PLANT_PARAMETERS,
    ParameterSpec,
    check_mode,
)
from marine_msgs_py.qos import input_qos_from_parameters, output_qos
from marine_msgs_py.stamps import StampOrder, time_base_hint
from marine_msgs_py.timeutil import ns_from_seconds
from marine_msgs_py.topics import CLOCK, DIAGNOSTICS, ODOM, FrameIds
from plant_sim_node.sim_clock import SimClock

__all__ = ["LockstepPlantNode"]



class LockstepPlantNode(MarineNode, metaclass=abc.ABCMeta):
    """Clock, command gate, subscriber wait, lock-step timeout and real-time fail-safe of a plant."""

    #: The subclass's plant core (set before :meth:`start_protocol`).
    plant: SimClock

    #: What the fail-safe command does, for the log line (subclasses override).
    FAIL_SAFE_TEXT = "zero command"
    #: How a command is named in rejection reasons.
    COMMAND_LABEL = "command"
    #: The output every loop node subscribes (lock-step waits for ``min_subscribers`` of it).
    PRIMARY_OUTPUT = ODOM

    def __init__(self, node_name: str, specs: Sequence[ParameterSpec], *, barrier: StepBarrier | None = None,
                 **kwargs: Any) -> None:
        super().__init__(node_name, (*specs, *LOCKSTEP_PLANT_PARAMETERS), **kwargs)
        #: the fleet's one clock (None: a plant alone); see :meth:`_step_done`
        self.barrier = barrier
        if barrier is not None:
            barrier.join(self)
        p = self.parameters
        self.mode: str = check_mode(p["mode"])
        self.qos = output_qos(int(p["qos_depth"]))        # what the publishers offer
        self.input_qos = input_qos_from_parameters(p)      # what the command subscription requests
        self.frames = FrameIds.from_parameters(p)
        self._gate = CommandGate()
        self._stamp_order = StampOrder(self.COMMAND_LABEL)
        self._awaiting_since = 0.0
        self._started_wall: float | None = None
        self._last_command_wall: float | None = None
        self._held_stamp_ns: int | None = None
        self.stale_commands = 0
        self.fail_safe = False
        self._next_diagnostics_ns = 0
        self._diagnostics_period_ns = ns_from_seconds(p["diagnostics_period"])
        self._outputs: list[Publisher] = []
        self._clock_pub = self.create_output_publisher(Clock, CLOCK)
        self._command_topic = ""
        self._after_end = 0

    # --- for subclasses ---------------------------------------------------------------------
    def create_output_publisher(self, msg_type: Any, topic: str) -> Publisher:
        """A lock-step-QoS publisher that is flushed (all acked) before the run finishes."""
        pub = self.create_publisher(msg_type, topic, self.qos)
        self._outputs.append(pub)
        return pub

    def start_protocol(self, command_type: Any, command_topic: str, control_period_ns: int) -> None:
        """Subscribe the command and start the lock-step or real-time machinery (call last in __init__)."""
        self._command_topic = command_topic
        self._control_period_ns = control_period_ns
        self._command_sub = self.require_publisher(
            self.create_decoded_subscription(command_type, command_topic, self.on_command, self.input_qos))
        p = self.parameters
        if self.mode == "lockstep":
            self._min_subscribers = int(p["min_subscribers"])
            self._min_per_output = int(p["min_subscribers_per_output"])
            self._gate_log_wall = time.monotonic()
            self._follow_readiness(tuple(n for n in p["start_after_nodes"] if n))
            self._lockstep_timeout = float(p["lockstep_timeout"])
            wall = WallClock(clock_type=ClockType.STEADY_TIME)   # the plant owns sim time; its timers are wall time
            self._start_timer = self.create_timer(0.01, self._start_when_subscribed, clock=wall)
            self.create_timer(0.1, self._check_lockstep_timeout, clock=wall)
        else:
            self._command_timeout = float(p["command_timeout"])
            self._command_timeout_ns = ns_from_seconds(self._command_timeout)
            self._follow_readiness(tuple(n for n in p["start_after_nodes"] if n))
            if self.start_after_nodes:
                self._await_realtime_start(float(p["realtime_start_timeout"]))
            else:
                self._start_realtime()

    def _follow_readiness(self, nodes: tuple[str, ...]) -> None:
        """Step 0 waits for the readiness of ``nodes`` (none: it does not): follow their statuses on
        ``/diagnostics`` (:meth:`on_readiness`); its own readiness is every one of them discovered."""
        self.start_after_nodes = nodes
        self.start_peers = nodes
        self.nodes_ready: dict[str, bool] = {}
        self._ready_report_wall: dict[str, float] = {}   # when each node's latest "ready" came
        self._all_ready_wall: float | None = None        # when every named node was first ready
        #: readiness status name -> node (its namespace's nodes only: /diagnostics carries every vehicle's)
        self._awaited_statuses = {readiness_status_name(self.get_namespace(), n): n for n in nodes}
        self._readiness_sub = self.create_subscription(
            DiagnosticArray, DIAGNOSTICS, self.on_readiness, QoSProfile(depth=100)) if nodes else None

    @property
    def sim_time_ns(self) -> int:
        """Sim time of the core's current state (integer ns)."""
        return self.plant.time_ns

    @property
    def sim_finished(self) -> bool:
        """True once the core has reached the scenario duration."""
        return self.plant.finished

    @abc.abstractmethod
    def parse_command(self, msg: Any) -> Any:
        """Validated command of a message; raise MessageRejected (nothing changes) if invalid."""

    @abc.abstractmethod
    def hold_command(self, command: Any) -> None:
        """Make ``command`` the one held over the next step(s)."""

    @abc.abstractmethod
    def hold_fail_safe(self) -> None:
        """Hold the fail-safe command (real-time mode, no valid command within the timeout)."""

    @abc.abstractmethod
    def step_core(self) -> None:
        """Advance the core one control period with the held command."""

    @abc.abstractmethod
    def publish_outputs(self, stamp_ns: int) -> None:
        """Publish the vehicle outputs of the current step (``/clock`` is already out)."""

    # --- publishing -------------------------------------------------------------------------
    def publish_step(self) -> None:
        """Publish the outputs, ``/clock`` and (at the diagnostics cadence) the health of this step.

        The outputs go first: the loop nodes compute from them, and a ``/clock`` sample queued ahead
        of ``odom`` would only delay every node's step (they stamp from their inputs, not the clock).
        """
        t_ns = self.sim_time_ns
        self.publish_outputs(t_ns)
        if self.barrier is None or self.barrier.owns_clock(self):
            self._clock_pub.publish(clock_from_ns(t_ns, serialized=True))
        if t_ns >= self._next_diagnostics_ns:
            self._next_diagnostics_ns = t_ns + self._diagnostics_period_ns
            self.publish_diagnostics(t_ns)

    # --- diagnostics ------------------------------------------------------------------------
    def health_level(self) -> tuple[bytes, str]:
        """ERROR in fail-safe, else the counters' level."""
        if self.fail_safe:
            return DiagnosticStatus.ERROR, "fail-safe: no valid command"
        return super().health_level()

    def health_state(self) -> tuple[Any, ...]:
        return (*super().health_state(), self.fail_safe)

    def diagnostics_stamp_ns(self) -> int:
        """The plant's sim time (it owns the clock)."""
        return self.sim_time_ns

    # --- lock-step --------------------------------------------------------------------------
    def on_readiness(self, msg: DiagnosticArray) -> None:
        """Note the readiness statuses of the nodes step 0 waits for."""
        now = time.monotonic()
        for status in msg.status:
            node = self._awaited_statuses.get(status.name)
            if node is not None:
                values = {kv.key: kv.value for kv in status.values}
                ready = values.get(READINESS_KEY) == "true"
                self.nodes_ready[node] = ready
                if ready:
                    self._ready_report_wall[node] = now
                else:
                    self._all_ready_wall = None
        if self._all_ready_wall is None and all(self.nodes_ready.get(n, False) for n in self.start_after_nodes):
            self._all_ready_wall = now

    def start_gate_open(self) -> tuple[bool, str]:
        """(open, what step 0 still waits for): the named nodes' readiness and the plant's own
        (command matched, outputs matched by every subscriber the graph knows); without names, the
        DDS-matched subscriber counts."""
        if self.start_after_nodes:
            waiting = [n for n in self.start_after_nodes if not self.nodes_ready.get(n, False)]
            if waiting:
                return False, f"nodes {waiting} not ready"
            # a node judged its readiness from what it had discovered; one that was ready before the
            # last of the others came up must say so again, now that every endpoint exists
            assert self._all_ready_wall is not None
            again = [n for n in self.start_after_nodes if self._ready_report_wall[n] <= self._all_ready_wall]
            if again:
                return False, f"nodes {again} to confirm their readiness now that every named node is up"
            return self.readiness()
        # matched counts from DDS itself (not the ROS graph; composed, plus the in-process ones), so step 0
        # reaches every reader
        for pub in self._outputs:
            primary = pub.topic_name.endswith("/" + self.PRIMARY_OUTPUT)
            needed = self._min_subscribers if primary else self._min_per_output
            if (matched := self.matched_subscription_count(pub)) < needed:
                return False, f"{pub.topic_name}: {matched} of {needed} subscribers matched"
        return True, ""

    def _start_when_subscribed(self) -> None:
        is_open, text = self.start_gate_open()
        if not is_open:
            if time.monotonic() - self._gate_log_wall > 5.0:
                self._gate_log_wall = time.monotonic()
                self.get_logger().info(f"lock-step: step 0 waits: {text}")
            return
        self._start_timer.cancel()
        if self._readiness_sub is not None:
            self.destroy_subscription(self._readiness_sub)
            self._readiness_sub = None
        self._step_done()

    def _step_done(self) -> None:
        """Step 0 may go out, or the command of the current step is integrated: go on to the next step, or,
        in a fleet, once every plant is there, release them all (:class:`~marine_msgs_py.lockstep.StepBarrier`)."""
        if self.barrier is None:
            self._next_step()
        elif self.barrier.arrive(self):
            for plant in self.barrier.members:
                plant._next_step()

    def _next_step(self) -> None:
        """Publish the next step and await its command, or, after the last step, finish the run."""
        if self._started_wall is None:
            self._started_wall = time.monotonic()
            self._publish_and_await()
        elif self.sim_finished:
            self.publish_step()
            self._flush_and_finish()
        else:
            self._publish_and_await()

    def _publish_and_await(self) -> None:
        self.publish_step()
        self._gate.await_stamp(self.sim_time_ns)
        self._awaiting_since = time.monotonic()

    def _check_lockstep_timeout(self) -> None:
        if self._gate.awaited_ns is None or self._lockstep_timeout <= 0.0:
            return
        waited = time.monotonic() - self._awaiting_since
        if waited > self._lockstep_timeout:
            self.get_logger().error(
                f"lock-step: no valid '{self._command_topic}' stamped {self._gate.awaited_ns} ns "
                f"within {self._lockstep_timeout} s: aborting the run")
            self.finish(3)

    # --- commands ---------------------------------------------------------------------------
    def on_command(self, msg: Any) -> None:
        """Validate a command; in lock-step, step the plant when it is the awaited one.

        After the last step the run is over: the controller's answer to the final ``odom`` is
        expected and only counted (flag ``commands_after_end``), not rejected.
        """
        if self.sim_finished:
            self._after_end += 1
            self.health.flags["commands_after_end"] = str(self._after_end)
            return
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            command = self.parse_command(msg)
            if self.mode == "lockstep":
                self._gate.accept(stamp_ns)
            else:
                if stamp_ns > self.sim_time_ns:
                    text = (f"command stamped {stamp_ns} ns lies in the future (plant at {self.sim_time_ns} ns)"
                            f"{time_base_hint(stamp_ns, self.sim_time_ns)}")
                    raise MessageRejected(text)
                self._stamp_order.admit(stamp_ns)
        except MessageRejected as exc:
            self.reject(self._command_topic, str(exc))
            return
        if self.mode == "realtime" and self.sim_time_ns - stamp_ns > self._command_timeout_ns:
            self.stale_commands += 1      # valid but too old to apply: not held, the timeout runs on
            self.health.flags["stale_commands"] = str(self.stale_commands)
            return
        self.hold_command(command)
        self._held_stamp_ns = stamp_ns
        self._last_command_wall = time.monotonic()
        if self.mode == "lockstep":
            self.step_core()
            self._step_done()

    def _flush_and_finish(self) -> None:
        """Log the lock-step timing (step 0 to the last step's outputs), wait until every reader
        has acknowledged those outputs (at most 2 s per topic), end the run."""
        last_step_wall = time.monotonic()
        unacknowledged = [pub.topic_name for pub in self._outputs if not pub.wait_for_all_acked(Duration(seconds=2.0))]
        flush = time.monotonic() - last_step_wall
        if self.mode == "lockstep" and self._started_wall is not None:
            wall = last_step_wall - self._started_wall
            steps = self.sim_time_ns // self._control_period_ns
            self.get_logger().info(
                f"lock-step: {steps} steps in {wall:.3f} s wall from step 0: "
                f"{1e3 * wall / max(steps, 1):.3f} ms per step, sim/wall {self.sim_time_ns * 1e-9 / wall:.2f}x")
        if unacknowledged:
            self.get_logger().warning(f"last outputs on {unacknowledged} not acknowledged by every reader "
                                      f"within 2 s each (a reader may lack them)")
        else:
            self.get_logger().info(f"every reader acknowledged the last outputs ({flush:.3f} s)")
        self.finish(0)

    # --- real-time --------------------------------------------------------------------------
    def _await_realtime_start(self, timeout_s: float) -> None:
        """Try the start gate of the followed ``start_after_nodes`` (the launcher names the recorder) every
        10 ms, for at most ``timeout_s`` wall seconds (:meth:`_start_realtime_when_ready`)."""
        self._start_deadline = (time.monotonic(), timeout_s)
        self._start_timer = self.create_timer(0.01, self._start_realtime_when_ready,
                                              clock=WallClock(clock_type=ClockType.STEADY_TIME))

    def _start_realtime_when_ready(self) -> None:
        """Start once the gate of step 0 is open (:meth:`start_gate_open`: the named nodes ready and
        confirmed, the command and every output matched), or at the deadline anyway with a WARN; the
        wait goes to the log and to the diagnostics (flags ``start_wait_s``, ``start_gate``)."""
        is_open, text = self.start_gate_open()
        since, timeout_s = self._start_deadline
        waited = time.monotonic() - since
        if not is_open and waited < timeout_s:
            return
        self._start_timer.cancel()
        self.destroy_subscription(self._readiness_sub)
        self._readiness_sub = None
        self.health.flags["start_wait_s"] = f"{waited:.3f}"
        if is_open:
            self.get_logger().info(f"real-time: step 0 after {waited:.3f} s waiting for "
                                   f"{list(self.start_after_nodes)}: ready, every endpoint matched")
        else:
            self.health.flags["start_gate"] = f"timed out: {text}"
            self.get_logger().warning(f"real-time: step 0 after {waited:.3f} s without the start gate open ({text}): "
                                      f"starting anyway, a recorder may miss the first steps")
        self._start_realtime()

    def _start_realtime(self) -> None:
        """Publish step 0 and start the wall timer of the real-time steps."""
        self.create_timer(self._control_period_ns * 1e-9, self.on_realtime_tick,
                          clock=WallClock(clock_type=ClockType.STEADY_TIME))
        self.publish_step()

    def on_realtime_tick(self) -> None:
        """Real-time step: zero-order hold of the latest command, fail-safe after the timeout (by
        arrival on the wall clock, by stamp age on the plant's clock); diagnostics at once when the
        fail-safe is entered or left."""
        now = time.monotonic()
        stale = (self._last_command_wall is None or now - self._last_command_wall > self._command_timeout
                 or self._held_stamp_ns is None or self.sim_time_ns - self._held_stamp_ns > self._command_timeout_ns)
        if stale and not self.fail_safe:
            self.get_logger().error(
                f"no valid {self.COMMAND_LABEL} within the timeout: fail-safe ({self.FAIL_SAFE_TEXT})")
            self.health.flags["fail_safe"] = "true"
        elif not stale and self.fail_safe:
            self.get_logger().info(f"valid {self.COMMAND_LABEL}s again: leaving fail-safe")
            self.health.flags["fail_safe"] = "false"
        self.fail_safe = stale
        if stale:
            self.hold_fail_safe()
        self.step_core()
        self.publish_step()
        self.publish_health_if_changed(self.sim_time_ns)
        if self.sim_finished:
            self._flush_and_finish()
