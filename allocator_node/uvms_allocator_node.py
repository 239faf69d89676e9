"""``uvms_allocator``: the seed 003 thruster allocation (:class:`UVMSAllocator`) as a ROS 2 node.

Node name ``allocator``.  Per stamp t_k, on ``joint_states`` (for the base pitch theta0) and
``generalized_force/command`` (the controller's [F_x, F_y, M0, tau1, tau2] in ``effort``) synchronised
on the exact stamp, it publishes ``actuators/command`` (JointState ``thruster1..3`` (N), ``joint1``,
``joint2`` (N m) in ``effort``: thrusts = B^-1 R(theta0)^T tau_base, joint torques passed through, each
clipped to its limit on the command itself) and ``allocator/unallocated`` (the generalized force the
limits refused, demanded - delivered), both stamped t_k (:mod:`marine_msgs_py.uvms_topics`).  The
diagnostics flags count the steps with a clipped effort (``saturated_commands``) and show the last
unallocated force.

Rejected inputs (NaN/Inf, wrong names or counts, repeated, backward or future stamps, a non-finite
allocation) are counted on ``diagnostics`` and get no answer.  Real-time watchdog: zero efforts
stamped with the newest stamp seen while an input is silent.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from typing import Any

from sensor_msgs.msg import JointState

from allocator_node.uvms_allocation import ALLOCATOR_PARAMETERS, AllocationResult, UVMSAllocator, UVMSAllocatorConfig
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.topics import ACTUATORS_COMMAND, JOINT_STATES
from marine_msgs_py.uvms_messages import (
    actuator_efforts_message,
    coordinate_efforts_from_message,
    coordinate_efforts_message,
    coordinate_states_from_message,
)
from marine_msgs_py.uvms_topics import GENERALIZED_FORCE, UNALLOCATED

__all__ = ["NODE_PARAMETERS", "UVMSAllocatorNode", "main"]

#: Time mode, watchdog, QoS depth, frames and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`).
NODE_PARAMETERS: tuple[ParameterSpec, ...] = SYNC_NODE_PARAMETERS


class UVMSAllocatorNode(SynchronizedNode):
    """The seed 003 allocator node; see the module docstring."""

    CORE_SOURCE = GENERALIZED_FORCE

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("allocator", ALLOCATOR_PARAMETERS, **kwargs)
        self.config = UVMSAllocatorConfig.from_parameters(self.parameters)
        self.allocator = UVMSAllocator(self.config)
        self.saturated_commands = 0
        self.last_result: AllocationResult | None = None
        self._pub = self.create_publisher(JointState, ACTUATORS_COMMAND, self.qos)
        self._unallocated_pub = self.create_publisher(JointState, UNALLOCATED, self.qos)
        self.add_input("joint_states", JointState, JOINT_STATES, coordinate_states_from_message, self.on_joint_states)
        self.add_input("force", JointState, GENERALIZED_FORCE, coordinate_efforts_from_message, self.on_force)

    def on_joint_states(self, msg: JointState) -> None:
        """Measured (q, q_dot): theta0 = q[2]."""
        self.receive("joint_states", msg)

    def on_force(self, msg: JointState) -> None:
        """The generalized force demanded."""
        self.receive("force", msg)

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> AllocationResult:
        """Allocate the force of ``stamp_ns`` at that step's pitch; publish the efforts and the remainder."""
        q, _ = values["joint_states"]
        result = self.allocator.allocate(theta0=q[2], tau=values["force"])
        self._pub.publish(actuator_efforts_message(stamp_ns, result.efforts, serialized=True))
        self._unallocated_pub.publish(coordinate_efforts_message(stamp_ns, result.unallocated, serialized=True))
        if any(result.saturated):
            self.saturated_commands += 1
        self.last_result = result
        return result

    def report(self, output: AllocationResult) -> None:
        self.health.flags["saturated_commands"] = str(self.saturated_commands)
        self.health.flags["unallocated"] = " ".join(f"{x:.6g}" for x in output.unallocated)

    def publish_safe_output(self, stamp_ns: int) -> bool:
        """Zero thrust and zero joint torque (real-time watchdog)."""
        self._pub.publish(actuator_efforts_message(stamp_ns, (0.0,) * 5, serialized=True))
        return True


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``uvms_allocator``."""
    sys.exit(run_node(UVMSAllocatorNode, args))


if __name__ == "__main__":
    main()
