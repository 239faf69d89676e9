"""``target5_guidance``: seed 001 LOS errors and prescribed-performance transform as a ROS 2 node.

Node name ``guidance``.  Inputs ``odom`` and ``target/odom`` (nav_msgs/Odometry: our target
node's eq. (45), or any tracker's: pose in ``map``, twist in its child frame).  Per odom stamp t_k
it runs :class:`~guidance_node.target5_target_monitor.TargetMonitor` (jumps and stale targets ->
hold station, then zero thrust) and :class:`~guidance_node.target5_guidance.Target5Guidance`, and
publishes, stamped t_k, ``target_tracking/errors``, ``target_tracking/funnel`` and
``target_tracking/transformed`` (layouts in :mod:`marine_msgs_py.target5_topics`), so a bag holds
the errors and their funnel bounds.

* lock-step: odom and target/odom are synchronised on the exact stamp (the target node answers
  each odom), then the target sample is parsed and offered to the monitor; a rejected sample
  (jump, NaN, wrong frame) is counted and the step still runs on the monitor's estimate (hold
  after a jump), so the run goes on; a target that never arrives stalls the step like any missing
  lock-step input (the plant's lock-step timeout ends the run);
* real-time: odom alone triggers a step; target samples are offered as they arrive and the
  monitor extrapolates the last accepted one to the odom stamp (stale -> hold -> zero thrust).

Flags on ``diagnostics``: ``target_status``, ``target_jumps``, ``funnel_violation_steps``.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from functools import partial
from typing import Any

from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from guidance_node.target5_guidance import GUIDANCE_PARAMETERS, GuidanceOutput, Target5Guidance, Target5GuidanceConfig
from guidance_node.target5_target_monitor import MONITOR_PARAMETERS, TargetMonitor, TargetMonitorConfig
from marine_msgs_py.conversions import ns_from_time, xauv_state_from_odometry
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.sync_node import SYNC_NODE_PARAMETERS, SynchronizedNode
from marine_msgs_py.target5_messages import errors_message, funnel_message, target_from_odometry, transformed_message
from marine_msgs_py.target5_topics import TARGET_ERRORS, TARGET_FUNNEL, TARGET_TRANSFORMED
from marine_msgs_py.topics import ODOM, TARGET_ODOM

__all__ = ["NODE_PARAMETERS", "Target5GuidanceNode", "main"]

#: Time mode, watchdog, QoS depth and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`).
NODE_PARAMETERS: tuple[ParameterSpec, ...] = SYNC_NODE_PARAMETERS


class Target5GuidanceNode(SynchronizedNode):
    """The seed 001 guidance node; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("guidance", (*GUIDANCE_PARAMETERS, *MONITOR_PARAMETERS), **kwargs)
        self.config = Target5GuidanceConfig.from_parameters(self.parameters)
        self.guidance = Target5Guidance(self.config)
        self.monitor = TargetMonitor(TargetMonitorConfig.from_parameters(self.parameters))
        self.last_output: GuidanceOutput | None = None
        self.last_status = -1
        self._errors_pub = self.create_publisher(JointState, TARGET_ERRORS, self.qos)
        self._funnel_pub = self.create_publisher(JointState, TARGET_FUNNEL, self.qos)
        self._transformed_pub = self.create_publisher(JointState, TARGET_TRANSFORMED, self.qos)
        self.add_input("odom", Odometry, ODOM, partial(xauv_state_from_odometry, frame_id=self.frames.world,
                                                       child_frame_id=self.frames.body), self.on_odom)
        if self.mode == "lockstep":   # parsed in on_inputs: a bad sample still completes its step (hold)
            self.add_input("target", Odometry, TARGET_ODOM, lambda msg: msg, self.on_target)
        else:
            self.create_decoded_subscription(Odometry, TARGET_ODOM, self.on_target, self.input_qos)

    def on_odom(self, msg: Odometry) -> None:
        """Vehicle state [x y z theta psi u v w q r] (NED/FRD)."""
        self.receive("odom", msg)

    def on_target(self, msg: Odometry) -> None:
        """A target sample: synchronised with odom (lock-step) or offered to the monitor at once (real-time)."""
        if self.mode == "lockstep":
            self.receive("target", msg)
            return
        try:
            self.monitor.offer(ns_from_time(msg.header.stamp),
                               *target_from_odometry(msg, world_frame=self.frames.world))
        except MessageRejected as exc:
            self._reject_target(str(exc))

    def _reject_target(self, reason: str) -> None:
        self.reject(TARGET_ODOM, reason)
        self.health.flags["target_jumps"] = str(self.monitor.jumps)

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> GuidanceOutput:
        """One guidance step at ``stamp_ns``; publish errors, funnel and transformed errors."""
        if "target" in values:
            try:
                self.monitor.offer(stamp_ns, *target_from_odometry(values["target"], world_frame=self.frames.world))
            except MessageRejected as exc:
                self._reject_target(str(exc))
        tracked = self.monitor.target_at(stamp_ns)
        if tracked is None:
            msg = "no valid target/odom sample yet"
            raise MessageRejected(msg)
        state = values["odom"]
        out = self.guidance.step(stamp_ns, eta=state[0:5], nu=state[5:10], target_position=tracked.position,
                                 target_velocity=tracked.velocity)
        los = out.los
        values7 = (*los.channels, los.x_e, los.y_e, los.z_e)
        rates7 = (*los.channel_rates, los.x_e_dot, los.y_e_dot, los.z_e_dot)
        self.require_finite((*values7, *rates7, *out.eps, *out.eps_dot, *out.zeta, *out.zeta_dot), "guidance output")
        self._errors_pub.publish(errors_message(stamp_ns, values7, rates7, serialized=True))
        self._funnel_pub.publish(funnel_message(stamp_ns, out.lower, out.upper, out.lower_rate, out.upper_rate,
                                                serialized=True))
        self._transformed_pub.publish(transformed_message(stamp_ns, out.eps, out.eps_dot, out.zeta, out.zeta_dot,
                                                          tracked.status, serialized=True))
        if tracked.status != self.last_status:
            self.get_logger().info(f"target status {tracked.status} (0 tracking, 1 holding station, 2 zero thrust) "
                                   f"at {stamp_ns} ns")
            self.last_status = tracked.status
        self.last_output = out
        return out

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
