"""``arm6_reference``: the seed 000 arm reference generator (:class:`Arm6Reference`) as a ROS 2 node.

Node name ``guidance``.  On each valid ``joint_states`` it samples the reference at that stamp t_k
and publishes ``joint_reference`` (JointState: q_d in ``position``, qdot_d in ``velocity``, qddot_d
in ``effort``, SPEC 3) and ``ee_pose/desired`` (PoseStamped in ``base_frame``, default
``arm_base``), both stamped t_k.
The joint states are only validated (names, counts, NaN/Inf): the reference depends on the stamp
alone.  An end-effector target the IK does not reach is reported (flag ``unreachable_targets``,
a WARN line) and the last reached joint reference is held.  Rejected inputs (invalid, repeated or
backward stamps) are counted on ``diagnostics`` and get no answer.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from typing import Any

from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import JointState

from guidance_node.arm6_reference import (
    ARM6_REFERENCE_PARAMETERS,
    Arm6Reference,
    Arm6ReferenceConfig,
    Arm6ReferenceSample,
)
from marine_msgs_py.arm6_messages import joint_reference_message, joint_states_from_message, pose_message
from marine_msgs_py.arm6_topics import BASE_FRAME_PARAMETER, EE_POSE_DESIRED, base_frame_of
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.topics import JOINT_REFERENCE, JOINT_STATES

__all__ = ["Arm6ReferenceNode", "NODE_PARAMETERS", "main"]

#: Time mode, watchdog, QoS depth, diagnostics cadence, frames (owned by :mod:`marine_msgs_py.sync_node`)
#: and the frame of ``ee_pose/desired``.
NODE_PARAMETERS: tuple[ParameterSpec, ...] = (*SYNC_NODE_PARAMETERS, BASE_FRAME_PARAMETER)


class Arm6ReferenceNode(SynchronizedNode):
    """Reference generator node; see the module docstring."""

    CORE_SOURCE = JOINT_STATES

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("guidance", (*ARM6_REFERENCE_PARAMETERS, BASE_FRAME_PARAMETER), **kwargs)
        self.config = Arm6ReferenceConfig.from_parameters(self.parameters)
        self.base_frame = base_frame_of(self.parameters)
        self.reference = Arm6Reference(self.config)
        self.last_sample: Arm6ReferenceSample | None = None
        self._reference_pub = self.create_publisher(JointState, JOINT_REFERENCE, self.qos)
        self._pose_pub = self.create_publisher(PoseStamped, EE_POSE_DESIRED, self.qos)
        self.add_input("joint_states", JointState, JOINT_STATES, joint_states_from_message, self.on_joint_states)
        self.health.flags["unreachable_targets"] = "0"

    def on_joint_states(self, msg: JointState) -> None:
        """Publish the reference at the stamp of a valid ``joint_states`` message."""
        self.receive("joint_states", msg)

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> Arm6ReferenceSample:
        """Sample the reference at ``stamp_ns`` and publish it."""
        sample = self.reference.step(stamp_ns)
        self.require_finite((*sample.position, *sample.velocity, *sample.acceleration), "joint reference")
        if not sample.reachable:
            self.health.flags["unreachable_targets"] = str(self.reference.unreachable_count)
            self.get_logger().warning(f"end-effector target at {stamp_ns} ns not reached by the IK (residual "
                                      f"{sample.ik_residual:.3g}): holding the last joint reference",
                                      throttle_duration_sec=1.0)
        self._reference_pub.publish(joint_reference_message(stamp_ns, sample.position, sample.velocity,
                                                            sample.acceleration, serialized=True))
        self._pose_pub.publish(pose_message(stamp_ns, sample.ee_position, sample.ee_orientation,
                                           frame_id=self.base_frame))
        self.last_sample = sample
        return sample


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``arm6_reference``."""
    sys.exit(run_node(Arm6ReferenceNode, args))


if __name__ == "__main__":
    main()
