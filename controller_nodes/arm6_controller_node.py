"""``arm6_controller``: the seed 000 arm laws as a ROS 2 node (node ``controller``).

A thin wrapper around the law that parameter ``method`` picks from
:data:`controller_nodes.arm6_laws.ARM6_LAWS` (``ftppsmc_is``, ``nftsmc``, ``aftsmc``); the law's own
parameters are declared after ``method`` is read.  Per stamp t_k, on ``joint_states`` (q, qdot) and
``joint_reference`` (q_d, qdot_d, qddot_d in ``effort``) synchronised on the exact stamp, it runs one
law step and publishes ``joint_commands`` (JointState, torques in ``effort``, already clipped to the
limits) stamped t_k; FT-PP-SMC-IS also publishes ``controller/funnel`` (-b_L in ``position``, b_U
in ``effort``) and ``controller/auxiliary`` (s in ``position``, zeta in ``effort``), so a bag holds
them (:mod:`marine_msgs_py.arm6_topics`).

Rejected inputs (NaN/Inf, wrong joint names or counts, repeated, backward or future stamps, a
rejected law step) are counted on ``diagnostics`` and get no answer; the law's state is untouched.
The node has no safe output of its own in real time: zero torque would drop the arm, so it stays
silent and the plant's fail-safe holds the position.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from typing import Any

from sensor_msgs.msg import JointState

from controller_nodes.arm6_laws import ARM6_LAWS, law_spec
from controller_nodes.contracts import Arm6ControlOutput, Arm6Law
from controller_nodes.joint_space_controller_node import JointSpaceControllerNode
from marine_msgs_py.arm6_messages import (
    funnel_message,
    joint_command_message,
    joint_effort_message,
    joint_reference_from_message,
    joint_states_from_message,
)
from marine_msgs_py.arm6_topics import AUXILIARY, FUNNEL
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.topics import JOINT_COMMANDS

__all__ = ["Arm6ControllerNode", "NODE_PARAMETERS", "main"]

#: ``method``, then the time mode, watchdog, QoS depth and diagnostics cadence.
NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("method", "ftppsmc_is", f"arm law, one of {tuple(ARM6_LAWS)} (its gains are declared after it)"),
    *SYNC_NODE_PARAMETERS,
)


class Arm6ControllerNode(JointSpaceControllerNode):
    """The seed 000 controller node; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(NODE_PARAMETERS[0], law_spec, joint_states_from_message, joint_reference_from_message,
                         **kwargs)
        self.law: Arm6Law
        self.last_output: Arm6ControlOutput | None = None
        self.clipped_commands = 0
        self._pub = self.create_publisher(JointState, JOINT_COMMANDS, self.qos)
        self._funnel_pub = self.create_publisher(JointState, FUNNEL, self.qos)
        self._auxiliary_pub = self.create_publisher(JointState, AUXILIARY, self.qos)

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> Arm6ControlOutput:
        """Law step for ``stamp_ns``; publish the command (and the funnel and auxiliary state, if the law has them)."""
        out: Arm6ControlOutput = self.law_step(stamp_ns, values)
        self.require_finite(out.torque, f"joint torque at {stamp_ns} ns")
        self._pub.publish(joint_command_message(stamp_ns, out.torque, serialized=True))
        if out.lower is not None and out.upper is not None:
            self._funnel_pub.publish(funnel_message(stamp_ns, out.lower, out.upper, serialized=True))
        if out.auxiliary is not None:
            self._auxiliary_pub.publish(joint_effort_message(stamp_ns, out.auxiliary, position=out.surface,
                                                             serialized=True))
        if out.torque != out.demanded:
            self.clipped_commands += 1
        self.last_output = out
        return out

    def report(self, output: Arm6ControlOutput) -> None:
        """Diagnostics flags of the last output."""
        self.health.flags["torque"] = " ".join(f"{x:.6g}" for x in output.torque)
        self.health.flags["clipped_commands"] = str(self.clipped_commands)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``arm6_controller``."""
    sys.exit(run_node(Arm6ControllerNode, args))


if __name__ == "__main__":
    main()
