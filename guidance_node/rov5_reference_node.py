"""``rov5_reference``: the eq. (46) reference generator of seed 004 as a ROS 2 node.

Node name ``guidance``.  On each valid ``odom`` it samples :class:`ROV5Reference` at the odometry
stamp t_k and publishes ``reference`` (nav_msgs/Odometry: desired pose, world velocity and
Euler-angle rates) and ``reference/acceleration`` (geometry_msgs/AccelStamped), both stamped t_k,
through :func:`~marine_msgs_py.conversions.reference_messages_from_ned`.  The odometry content is
only validated (NaN/Inf, frames, quaternion norm): the reference depends on the stamp alone.
Rejected odometry (invalid, repeated or backward stamps) is counted on ``diagnostics`` and gets no
answer; the last published reference stands.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from functools import partial
from typing import Any

from geometry_msgs.msg import AccelStamped
from nav_msgs.msg import Odometry

from guidance_node.rov5_reference import REFERENCE_PARAMETERS, ReferenceSample, ROV5Reference, ROV5ReferenceConfig
from marine_msgs_py.conversions import reference_messages_from_ned, xauv_state_from_odometry
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.sync_node import SYNC_NODE_PARAMETERS, SynchronizedNode
from marine_msgs_py.topics import ODOM, REFERENCE, REFERENCE_ACCELERATION

__all__ = ["NODE_PARAMETERS", "ROV5ReferenceNode", "main"]

#: Time mode, watchdog, QoS depth and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`).
NODE_PARAMETERS: tuple[ParameterSpec, ...] = SYNC_NODE_PARAMETERS


class ROV5ReferenceNode(SynchronizedNode):
    """Reference generator node; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("guidance", REFERENCE_PARAMETERS, **kwargs)
        self.config = ROV5ReferenceConfig.from_parameters(self.parameters)
        self.reference = ROV5Reference(self.config)
        self.last_sample: ReferenceSample | None = None
        self._reference_pub = self.create_publisher(Odometry, REFERENCE, self.qos)
        self._acceleration_pub = self.create_publisher(AccelStamped, REFERENCE_ACCELERATION, self.qos)
        self.add_input("odom", Odometry, ODOM,   # validation only
                       partial(xauv_state_from_odometry, frame_id=self.frames.world,
                               child_frame_id=self.frames.body), self.on_odom)

    def on_odom(self, msg: Odometry) -> None:
        """Publish the reference sample at the stamp of a valid odometry message."""
        self.receive("odom", msg)

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> ReferenceSample:
        """Sample the reference at ``stamp_ns`` and publish it."""
        sample = self.reference.step(stamp_ns)
        self.require_finite((*sample.eta, *sample.eta_dot, *sample.eta_ddot), "reference")
        reference, acceleration = reference_messages_from_ned(stamp_ns, sample.eta, sample.eta_dot, sample.eta_ddot,
                                                             world_frame=self.frames.world, serialized=True)
        self._reference_pub.publish(reference)
        self._acceleration_pub.publish(acceleration)
        self.last_sample = sample
        return sample


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``rov5_reference``."""
    sys.exit(run_node(ROV5ReferenceNode, args))


if __name__ == "__main__":
    main()
