"""``uvms_reference``: the seed 003 reference generator (:class:`UVMSReference`) as a ROS 2 node.

Node name ``guidance``.  On each valid ``joint_states`` it samples the reference at that stamp t_k and
publishes ``joint_reference`` (sensor_msgs/JointState of the five coordinates: q_d in ``position``,
q_d_dot in ``velocity``, q_d_ddot in ``effort``, SPEC 3), stamped t_k.  The joint states are only
validated (names, counts, NaN/Inf): the reference depends on the stamp alone.  Rejected inputs
(invalid, repeated or backward stamps) are counted on ``diagnostics`` and get no answer.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from typing import Any

from sensor_msgs.msg import JointState

from guidance_node.uvms_reference import REFERENCE_PARAMETERS, UVMSReference, UVMSReferenceConfig, UVMSReferenceSample
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.topics import JOINT_REFERENCE, JOINT_STATES
from marine_msgs_py.uvms_messages import coordinate_states_from_message, reference_message

__all__ = ["NODE_PARAMETERS", "UVMSReferenceNode", "main"]

#: Time mode, watchdog, QoS depth, frames and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`).
NODE_PARAMETERS: tuple[ParameterSpec, ...] = SYNC_NODE_PARAMETERS


class UVMSReferenceNode(SynchronizedNode):
    """Reference generator node; see the module docstring."""

    CORE_SOURCE = JOINT_STATES

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("guidance", REFERENCE_PARAMETERS, **kwargs)
        self.config = UVMSReferenceConfig.from_parameters(self.parameters)
        self.reference = UVMSReference(self.config)
        self.last_sample: UVMSReferenceSample | None = None
        self._reference_pub = self.create_publisher(JointState, JOINT_REFERENCE, self.qos)
        self.add_input("joint_states", JointState, JOINT_STATES, coordinate_states_from_message,
                       self.on_joint_states)

    def on_joint_states(self, msg: JointState) -> None:
        """Publish the reference at the stamp of a valid ``joint_states`` message."""
        self.receive("joint_states", msg)

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> UVMSReferenceSample:
        """Sample the reference at ``stamp_ns`` and publish it."""
        sample = self.reference.step(stamp_ns)
        self.require_finite((*sample.position, *sample.velocity, *sample.acceleration), "joint reference")
        self._reference_pub.publish(reference_message(stamp_ns, sample.position, sample.velocity,
                                                      sample.acceleration, serialized=True))
        self.last_sample = sample
        return sample


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``uvms_reference``."""
    sys.exit(run_node(UVMSReferenceNode, args))


if __name__ == "__main__":
    main()
