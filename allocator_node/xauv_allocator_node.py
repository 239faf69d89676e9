"""``xauv_allocator``: the X-rudder allocator as a ROS 2 node (thin wrapper around :class:`XAUVAllocator`).

Subscribes ``wrench/command`` (the controller's demand; FLU, so tau_q = -torque.y and
tau_r = -torque.z in FRD, thrust X_T = force.x), ``odom`` (surge speed u for B(u) of eq. (10) and
the position p) and ``reference`` (the desired position p_d, for |p - p_d| of eq. (51)).  An
exact-stamp :class:`~marine_msgs_py.lockstep.InputSynchronizer` collects one message of each per
stamp; the complete set is allocated and ``actuators/command`` (``fin1``..``fin4`` positions in
rad, ``propeller`` effort = X_T in N, passed through unless ``limit_thrust`` clips it to the
propeller limit) is published with
that stamp.  ``reference`` is only required when eq. (51) needs it (method 'optimal' with
xi_max > xi_min); otherwise it is not subscribed.

Rejected inputs (NaN/Inf, wrong frames, repeated, backward or future stamps) are counted and get
no answer.  In real-time mode an input silent for ``input_timeout`` makes the node command the fins
neutral and zero thrust (see :mod:`marine_msgs_py.sync_node`).  ``diagnostics`` carries, besides
the counters, the last allocation's weight xi, its unallocated torque (demand - achieved, as PX4's
allocator publishes it) and thrust (with ``limit_thrust``), the saturated fins and the share of steps
with a saturated fin.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Mapping
from functools import partial
from typing import Any

from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from allocator_node.xauv_allocation import ALLOCATION_PARAMETERS, AllocationResult, XAUVAllocator, XAUVAllocatorConfig
from marine_msgs_py.conversions import (
    frd_from_wrench_stamped,
    joint_state_from_values,
    ned_from_reference,
    state5_from_odometry,
)
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.topics import ACTUATORS_COMMAND, ODOM, REFERENCE, WRENCH_COMMAND

__all__ = ["NODE_PARAMETERS", "XAUVAllocatorNode", "main"]

#: Time mode, watchdog, QoS depth and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`).
NODE_PARAMETERS: tuple[ParameterSpec, ...] = SYNC_NODE_PARAMETERS


def _demand(msg: WrenchStamped, body_frame: str) -> tuple[float, float, float]:
    force, torque = frd_from_wrench_stamped(msg, frame_id=body_frame)
    return (force[0], torque[1], torque[2])


def _desired_position(msg: Odometry, world_frame: str) -> tuple[float, ...]:
    eta, _ = ned_from_reference(msg, world_frame=world_frame)
    return eta[0:3]


class XAUVAllocatorNode(SynchronizedNode):
    """The XAUV fin allocator node; see the module docstring for the protocol."""

    CORE_SOURCE = WRENCH_COMMAND

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("allocator", ALLOCATION_PARAMETERS, **kwargs)
        self.config = XAUVAllocatorConfig.from_parameters(self.parameters)
        self.allocator = XAUVAllocator(self.config)
        self._names = self.config.model.description.actuator_names
        self.needs_reference = self.config.method == "optimal" and self.config.xi_max > self.config.xi_min
        self._steps = 0
        self._saturated_steps = 0
        self.last_result: AllocationResult | None = None
        self._pub = self.create_publisher(JointState, ACTUATORS_COMMAND, self.qos)
        world, body = self.frames.world, self.frames.body
        self.add_input("wrench", WrenchStamped, WRENCH_COMMAND, partial(_demand, body_frame=body), self.on_wrench)
        self.add_input("odom", Odometry, ODOM,
                       partial(state5_from_odometry, frame_id=world, child_frame_id=body), self.on_odom)
        if self.needs_reference:
            self.add_input("reference", Odometry, REFERENCE, partial(_desired_position, world_frame=world),
                           self.on_reference)
        self.health.flags["method"] = self.config.method

    # --- inputs -----------------------------------------------------------------------------
    def on_wrench(self, msg: WrenchStamped) -> None:
        """Demanded wrench: (X_T, tau_q, tau_r) in FRD."""
        self.receive("wrench", msg)

    def on_odom(self, msg: Odometry) -> None:
        """Vehicle state: NED position and surge speed."""
        self.receive("odom", msg)

    def on_reference(self, msg: Odometry) -> None:
        """Reference sample (``reference_messages_from_ned`` layout, child frame ``map``): desired NED position."""
        self.receive("reference", msg)

    # --- one allocation ---------------------------------------------------------------------
    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> AllocationResult:
        """Allocate the complete input set of ``stamp_ns`` and publish ``actuators/command``."""
        thrust, tau_q, tau_r = values["wrench"]
        state = values["odom"]
        if "reference" in values:
            p_d = values["reference"]
            ex, ey, ez = state[0] - p_d[0], state[1] - p_d[1], state[2] - p_d[2]
            error_norm = math.sqrt(ex * ex + ey * ey + ez * ez)
        else:
            error_norm = 0.0
        result = self.allocator.allocate(stamp_ns, tau_q, tau_r, state[5], error_norm, thrust_demand=thrust)
        self.require_finite(result.fins, "fin command")
        self.last_result = result
        self._pub.publish(joint_state_from_values(
            stamp_ns, self._names, positions=(*result.fins, 0.0), efforts=(0.0, 0.0, 0.0, 0.0, result.thrust),
            serialized=True))
        self._steps += 1
        if any(result.saturated):
            self._saturated_steps += 1
        return result

    def report(self, output: AllocationResult) -> None:
        flags = self.health.flags
        flags["xi"] = f"{output.xi:.6g}"
        flags["unallocated_tau_q"] = f"{output.unallocated[0]:.6g}"
        flags["unallocated_tau_r"] = f"{output.unallocated[1]:.6g}"
        if self.config.limit_thrust:   # without the limit the thrust passes through: nothing is left over
            flags["unallocated_thrust"] = f"{output.unallocated_thrust:.6g}"
        flags["saturated_fins"] = ",".join(
            f"{n}:{'low' if s < 0 else 'high'}" for n, s in zip(self._names, output.saturated) if s)
        flags["saturated_step_share"] = f"{self._saturated_steps / self._steps:.4f}"

    def publish_safe_output(self, stamp_ns: int) -> bool:
        """Fins neutral, zero thrust."""
        self._pub.publish(joint_state_from_values(
            stamp_ns, self._names, positions=(0.0,) * 5, efforts=(0.0,) * 5, serialized=True))
        return True


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``xauv_allocator``."""
    sys.exit(run_node(XAUVAllocatorNode, args))


if __name__ == "__main__":
    main()
