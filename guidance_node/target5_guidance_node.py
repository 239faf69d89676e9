"""``target5_guidance``: seed 001 LOS errors and prescribed-performance transform as a ROS 2 node.

Node name ``guidance``.  Inputs ``odom`` and ``target/odom`` (nav_msgs/Odometry: our target
node's eq. (45), or any tracker's: pose in ``map``, twist in its child frame).  Per odom stamp t_k
it runs :class:`~guidance_node.target5_target_monitor.TargetMonitor` (jumps and stale targets ->
hold station, then zero thrust) and :class:`~guidance_node.target5_guidance.Target5Guidance`, and
publishes, stamped t_k, ``target_tracking/errors``, ``target_tracking/funnel`` and
``target_tracking/transformed`` (layouts in :mod:`marine_msgs_py.target5_topics`), so a bag holds
the errors and their funnel bounds.

* lock-step: odom drives the step; the target samples go through a
  :class:`~guidance_node.target5_target_feed.TargetFeed`.  A step whose target sample is there runs at
  once on it (our target node answers each odom with the sample of its stamp: deterministic, the same
  numbers as the in-process loop); otherwise the step waits for it up to ``target.lockstep_grace``
  wall seconds, then goes on with the monitor's held target (last sample extrapolated; after
  ``target.stale_after`` sim seconds hold station, after ``target.fail_safe_after`` zero thrust), and
  later steps run without waiting until a target sample arrives again.  A rejected sample (jump, NaN,
  wrong frame, late) is counted and the step still runs on the monitor's estimate (hold after a jump);
* real-time: odom alone triggers a step; target samples are offered as they arrive and the
  monitor extrapolates the last accepted one to the odom stamp (stale -> hold -> zero thrust).

With no target sample ever accepted a step publishes :meth:`Target5Guidance.without_target` (zero
errors) with the zero-thrust status instead of nothing, so the controller commands zero wrench.
Each change of the target condition is logged (INFO tracking, WARN late or holding station, ERROR
zero thrust) and sent on ``diagnostics`` at once (level WARN / ERROR while it lasts).

Flags on ``diagnostics``: ``target_status``, ``target_jumps``, ``funnel_violation_steps``, and once a
step went on without its target sample ``late_target_steps`` and ``target_silent``.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from functools import partial
from typing import Any

from diagnostic_msgs.msg import DiagnosticStatus
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from sensor_msgs.msg import JointState

from guidance_node.target5_guidance import GUIDANCE_PARAMETERS, GuidanceOutput, Target5Guidance, Target5GuidanceConfig
from guidance_node.target5_target_feed import FEED_PARAMETERS, TargetFeed
from guidance_node.target5_target_monitor import MONITOR_PARAMETERS, TargetMonitor, TargetMonitorConfig
from marine_msgs_py.conversions import ns_from_time, state5_from_odometry
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.target5_messages import errors_message, funnel_message, target_from_odometry, transformed_message
from marine_msgs_py.target5_topics import (
    TARGET_ERRORS,
    TARGET_FUNNEL,
    TARGET_HOLD,
    TARGET_TRACKING,
    TARGET_TRANSFORMED,
    TARGET_ZERO_THRUST,
)
from marine_msgs_py.topics import ODOM, TARGET_ODOM

__all__ = ["NODE_PARAMETERS", "Target5GuidanceNode", "main"]

#: Time mode, watchdog, QoS depth and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`),
#: and the lock-step target feed's grace.
NODE_PARAMETERS: tuple[ParameterSpec, ...] = (*SYNC_NODE_PARAMETERS, *FEED_PARAMETERS)

_STATUS_TEXT = {TARGET_TRACKING: "tracking", TARGET_HOLD: "holding station", TARGET_ZERO_THRUST: "zero thrust"}


class Target5GuidanceNode(SynchronizedNode):
    """The seed 001 guidance node; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("guidance", (*GUIDANCE_PARAMETERS, *MONITOR_PARAMETERS, *FEED_PARAMETERS), **kwargs)
        self.config = Target5GuidanceConfig.from_parameters(self.parameters)
        self.guidance = Target5Guidance(self.config)
        self.monitor = TargetMonitor(TargetMonitorConfig.from_parameters(self.parameters))
        self.feed = TargetFeed(grace_s=float(self.parameters["target.lockstep_grace"]))
        self.last_output: GuidanceOutput | None = None
        self.last_status = -1
        self.target_late = False          # the last step went on without its target sample (lock-step)
        self._parked: tuple[int, Odometry] | None = None    # the odom of a step waiting for its target
        self._errors_pub = self.create_publisher(JointState, TARGET_ERRORS, self.qos)
        self._funnel_pub = self.create_publisher(JointState, TARGET_FUNNEL, self.qos)
        self._transformed_pub = self.create_publisher(JointState, TARGET_TRANSFORMED, self.qos)
        self.add_input("odom", Odometry, ODOM, partial(state5_from_odometry, frame_id=self.frames.world,
                                                       child_frame_id=self.frames.body), self.on_odom)
        target_sub = self.create_decoded_subscription(Odometry, TARGET_ODOM, self.on_target, self.input_qos)
        if self.mode == "lockstep":
            if self.parameters["target.source_node"] in self.start_peers:
                self.require_publisher(target_sub)      # our target node runs: step 0 waits for its match
            self._grace_timer = self.create_timer(self.feed.grace_s, self.on_grace_expired,
                                                  clock=Clock(clock_type=ClockType.STEADY_TIME))
            self._grace_timer.cancel()

    def on_odom(self, msg: Odometry) -> None:
        """Vehicle state [x y z theta psi u v w q r] (NED/FRD); in lock-step the step waits for its target."""
        if self.mode != "lockstep":
            self.receive("odom", msg)
            return
        if self._parked is not None:          # a newer step while one waits: the waiting one goes on first
            self.on_grace_expired()
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
        except MessageRejected:
            stamp_ns = None                   # receive() rejects it
        if stamp_ns is None or self.feed.ready(stamp_ns) or (self.last_step_ns is not None
                                                               and stamp_ns <= self.last_step_ns):
            self.receive("odom", msg)
            return
        self._parked = (stamp_ns, msg)
        self._grace_timer.reset()

    def on_target(self, msg: Odometry) -> None:
        """A target sample: to the lock-step feed (releasing a step that waits for it) or, in real time,
        offered to the monitor at once."""
        if self.mode != "lockstep":
            try:
                self.monitor.offer(ns_from_time(msg.header.stamp),
                                   *target_from_odometry(msg, world_frame=self.frames.world))
            except MessageRejected as exc:
                self._reject_target(str(exc))
            return
        was_silent = self.feed.silent
        try:
            self.feed.add(ns_from_time(msg.header.stamp), msg)
        except MessageRejected as exc:
            self._reject_target(str(exc))
        if was_silent and not self.feed.silent:
            self.get_logger().info("target/odom arrives again: steps wait for their target sample again")
            self.health.flags["target_silent"] = "false"
        if self._parked is not None and self.feed.ready(self._parked[0]):
            self._release()

    def on_grace_expired(self) -> None:
        """The waiting step's target did not come within ``target.lockstep_grace``: it goes on without it."""
        if self._parked is None:
            self._grace_timer.cancel()
            return
        if not self.feed.silent:
            self.get_logger().warning(
                f"no target/odom for step {self._parked[0]} ns within {self.feed.grace_s:g} s: going on with the "
                "held target; steps no longer wait for it until it arrives again")
            self.health.flags["target_silent"] = "true"
        self.feed.expire()
        self._release()

    def _release(self) -> None:
        assert self._parked is not None
        self._grace_timer.cancel()
        _, msg = self._parked
        self._parked = None
        self.receive("odom", msg)

    def _reject_target(self, reason: str) -> None:
        self.reject(TARGET_ODOM, reason)
        self.health.flags["target_jumps"] = str(self.monitor.jumps)

    def _offer(self, msg: Odometry) -> None:
        try:
            self.monitor.offer(ns_from_time(msg.header.stamp),
                               *target_from_odometry(msg, world_frame=self.frames.world))
        except MessageRejected as exc:
            self._reject_target(str(exc))

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> GuidanceOutput:
        """One guidance step at ``stamp_ns``; publish errors, funnel and transformed errors."""
        late = False
        if self.mode == "lockstep":
            samples = self.feed.take(stamp_ns)
            for sample in samples:
                self._offer(sample)
            late = not samples
            if late:
                self.health.flags["late_target_steps"] = str(self.feed.late_steps)
        tracked = self.monitor.target_at(stamp_ns)
        state = values["odom"]
        if tracked is None:
            out, status = self.guidance.without_target(stamp_ns), TARGET_ZERO_THRUST
        else:
            out = self.guidance.step(stamp_ns, eta=state[0:5], nu=state[5:10], target_position=tracked.position,
                                     target_velocity=tracked.velocity)
            status = tracked.status
        los = out.los
        values7 = (*los.channels, los.x_e, los.y_e, los.z_e)
        rates7 = (*los.channel_rates, los.x_e_dot, los.y_e_dot, los.z_e_dot)
        self.require_finite((*values7, *rates7, *out.eps, *out.eps_dot, *out.zeta, *out.zeta_dot), "guidance output")
        self._errors_pub.publish(errors_message(stamp_ns, values7, rates7, serialized=True))
        self._funnel_pub.publish(funnel_message(stamp_ns, out.lower, out.upper, out.lower_rate, out.upper_rate,
                                                serialized=True))
        self._transformed_pub.publish(transformed_message(stamp_ns, out.eps, out.eps_dot, out.zeta, out.zeta_dot,
                                                          status, serialized=True))
        self._note_condition(stamp_ns, late, status)
        self.last_output = out
        return out

    def _note_condition(self, stamp_ns: int, late: bool, status: int) -> None:
        """Log each change of (late, status) at its level; diagnostics at once when it leaves or enters
        anything but on-time tracking."""
        was_nominal = not self.target_late and self.last_status in (-1, TARGET_TRACKING)
        changed = (late, status) != (self.target_late, self.last_status)
        if status != self.last_status:
            text = (f"target status {status} ({_STATUS_TEXT[status]}; 0 tracking, 1 holding station, "
                    f"2 zero thrust) at {stamp_ns} ns")
            if status == TARGET_ZERO_THRUST:      # one call site per severity (rclpy's logger requires it)
                self.get_logger().error(text)
            elif status == TARGET_HOLD:
                self.get_logger().warning(text)
            else:
                self.get_logger().info(text)
        self.target_late, self.last_status = late, status
        if changed and not (was_nominal and not late and status == TARGET_TRACKING):
            self.health.flags["target_status"] = str(status)
            self.publish_health_if_changed(stamp_ns)

    def health_level(self) -> tuple[bytes, str]:
        """As the base, but ERROR in zero thrust and WARN while the target is late or held."""
        level, text = super().health_level()
        if level == DiagnosticStatus.ERROR:
            return level, text
        if self.last_status == TARGET_ZERO_THRUST:
            return DiagnosticStatus.ERROR, "no valid target for too long: zero thrust"
        if self.last_status == TARGET_HOLD:
            return DiagnosticStatus.WARN, "target lost or jumped: holding station"
        if self.target_late:
            return DiagnosticStatus.WARN, f"target/odom late: held target ({self.feed.late_steps} late steps)"
        return level, text

    def health_state(self) -> tuple[Any, ...]:
        return (*super().health_state(), self.target_late, self.last_status)

    def report(self, output: GuidanceOutput) -> None:
        flags = self.health.flags
        flags["target_status"] = str(self.last_status)
        flags["target_jumps"] = str(self.monitor.jumps)
        flags["funnel_violation_steps"] = str(self.guidance.violation_count)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``target5_guidance``."""
    sys.exit(run_node(Target5GuidanceNode, args))


if __name__ == "__main__":
    main()
