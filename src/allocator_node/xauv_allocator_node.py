"""``xauv_allocator``: the X-rudder allocator as a ROS 2 node (thin wrapper around :class:`XAUVAllocator`).

Subscribes ``wrench/command`` (the controller's demand; FLU, so tau_q = -torque.y and
tau_r = -torque.z in FRD, thrust X_T = force.x), ``odom`` (surge speed u for B(u) of eq. (10) and
the position p) and ``reference`` (the desired position p_d, for |p - p_d| of eq. (51)).  An
exact-stamp :class:`~marine_msgs_py.lockstep.InputSynchronizer` collects one message of each per
stamp; the complete set is allocated and ``actuators/command`` (``fin1``..``fin4`` positions in
rad, ``propeller`` effort = X_T in N, passed through: the plant saturates thrust) is published with
that stamp.  ``reference`` is only required when eq. (51) needs it (method 'optimal' with
xi_max > xi_min); otherwise it is not subscribed.

Rejected inputs (NaN/Inf, wrong frames, repeated or backward stamps) are counted and get no
answer.  ``diagnostics`` carries, besides the counters, the last allocation's weight xi, its
unallocated torque (demand - achieved, as PX4's allocator publishes it), the saturated fins and
the share of steps with a saturated fin.
"""

from __future__ import annotations

import math
import sys
from typing import Any

from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from allocator_node.xauv_allocation import ALLOCATION_PARAMETERS, AllocationResult, XAUVAllocator, XAUVAllocatorConfig
from marine_msgs_py.conversions import (
    frd_from_wrench_stamped, joint_state_from_values, ned_from_reference, ns_from_time, xauv_state_from_odometry,
)
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.lockstep import InputSynchronizer
from marine_msgs_py.node_base import MarineNode, run_node
from marine_msgs_py.parameters import DIAGNOSTICS_PERIOD_PARAMETER, QOS_DEPTH_PARAMETER, ParameterSpec
from marine_msgs_py.qos import lockstep_qos
from marine_msgs_py.timeutil import ns_from_seconds
from marine_msgs_py.topics import ACTUATORS_COMMAND, ODOM, REFERENCE, WRENCH_COMMAND

__all__ = ["NODE_PARAMETERS", "XAUVAllocatorNode", "main"]

NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    QOS_DEPTH_PARAMETER,
    DIAGNOSTICS_PERIOD_PARAMETER,
)


class XAUVAllocatorNode(MarineNode):
    """The XAUV fin allocator node; see the module docstring for the protocol."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("allocator", (*ALLOCATION_PARAMETERS, *NODE_PARAMETERS), **kwargs)
        p = self.parameters
        self.config = XAUVAllocatorConfig.from_parameters(p)
        self.allocator = XAUVAllocator(self.config)
        self._names = self.config.model.description.actuator_names
        self.needs_reference = self.config.method == "optimal" and self.config.xi_max > self.config.xi_min
        required = ("wrench", "odom", "reference") if self.needs_reference else ("wrench", "odom")
        self._sync = InputSynchronizer(required)
        self._diagnostics_period_ns = ns_from_seconds(p["diagnostics_period"])
        self._next_diagnostics_ns = 0
        self._steps = 0
        self._saturated_steps = 0
        self.last_result: AllocationResult | None = None
        qos = lockstep_qos(int(p["qos_depth"]))
        self._pub = self.create_publisher(JointState, ACTUATORS_COMMAND, qos)
        self.create_subscription(WrenchStamped, WRENCH_COMMAND, self.on_wrench, qos)
        self.create_subscription(Odometry, ODOM, self.on_odom, qos)
        if self.needs_reference:
            self.create_subscription(Odometry, REFERENCE, self.on_reference, qos)
        self.health.flags["method"] = self.config.method

    # --- inputs -----------------------------------------------------------------------------
    def on_wrench(self, msg: WrenchStamped) -> None:
        """Demanded wrench: (X_T, tau_q, tau_r) in FRD."""
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            force, torque = frd_from_wrench_stamped(msg)
        except MessageRejected as exc:
            self.reject(WRENCH_COMMAND, str(exc))
            return
        self._add("wrench", WRENCH_COMMAND, stamp_ns, (force[0], torque[1], torque[2]))

    def on_odom(self, msg: Odometry) -> None:
        """Vehicle state: NED position and surge speed."""
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            state = xauv_state_from_odometry(msg)
        except MessageRejected as exc:
            self.reject(ODOM, str(exc))
            return
        self._add("odom", ODOM, stamp_ns, state)

    def on_reference(self, msg: Odometry) -> None:
        """Reference sample (``reference_messages_from_ned`` layout, child frame ``map``): desired NED position."""
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            eta, _ = ned_from_reference(msg)
            position = eta[0:3]
        except MessageRejected as exc:
            self.reject(REFERENCE, str(exc))
            return
        self._add("reference", REFERENCE, stamp_ns, position)

    def _add(self, name: str, topic: str, stamp_ns: int, value: Any) -> None:
        try:
            inputs = self._sync.add(name, stamp_ns, value)
        except MessageRejected as exc:
            self.reject(topic, str(exc))
            return
        self.health.flags["dropped_incomplete_steps"] = str(self._sync.dropped_incomplete)
        if inputs is not None:
            self.step(stamp_ns, inputs)

    # --- one allocation ---------------------------------------------------------------------
    def step(self, stamp_ns: int, inputs: dict[str, Any]) -> None:
        """Allocate the complete input set of ``stamp_ns`` and publish ``actuators/command``."""
        thrust, tau_q, tau_r = inputs["wrench"]
        state = inputs["odom"]
        if "reference" in inputs:
            p_d = inputs["reference"]
            ex, ey, ez = state[0] - p_d[0], state[1] - p_d[1], state[2] - p_d[2]
            error_norm = math.sqrt(ex * ex + ey * ey + ez * ez)
        else:
            error_norm = 0.0
        try:
            result = self.allocator.allocate(stamp_ns, tau_q, tau_r, state[5], error_norm)
        except MessageRejected as exc:
            self.reject(WRENCH_COMMAND, str(exc))
            return
        self.last_result = result
        self._pub.publish(joint_state_from_values(
            stamp_ns, self._names, positions=(*result.fins, 0.0), efforts=(0.0, 0.0, 0.0, 0.0, thrust)))
        self._steps += 1
        if any(result.saturated):
            self._saturated_steps += 1
        if stamp_ns >= self._next_diagnostics_ns:
            self._next_diagnostics_ns = stamp_ns + self._diagnostics_period_ns
            self._report(stamp_ns, result)

    def _report(self, stamp_ns: int, result: AllocationResult) -> None:
        flags = self.health.flags
        flags["xi"] = f"{result.xi:.6g}"
        flags["unallocated_tau_q"] = f"{result.unallocated[0]:.6g}"
        flags["unallocated_tau_r"] = f"{result.unallocated[1]:.6g}"
        flags["saturated_fins"] = ",".join(
            f"{n}:{'low' if s < 0 else 'high'}" for n, s in zip(self._names, result.saturated) if s)
        flags["saturated_step_share"] = f"{self._saturated_steps / self._steps:.4f}"
        self.publish_diagnostics(stamp_ns)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``xauv_allocator``."""
    sys.exit(run_node(XAUVAllocatorNode, args))


if __name__ == "__main__":
    main()
