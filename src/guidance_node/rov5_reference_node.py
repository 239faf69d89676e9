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
from typing import Any

from geometry_msgs.msg import AccelStamped
from nav_msgs.msg import Odometry

from guidance_node.rov5_reference import REFERENCE_PARAMETERS, ROV5Reference, ROV5ReferenceConfig, ReferenceSample
from marine_msgs_py.conversions import ns_from_time, reference_messages_from_ned, xauv_state_from_odometry
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.lockstep import StampOrder
from marine_msgs_py.node_base import MarineNode, run_node
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.qos import lockstep_qos
from marine_msgs_py.timeutil import ns_from_seconds
from marine_msgs_py.topics import ODOM, REFERENCE, REFERENCE_ACCELERATION

__all__ = ["NODE_PARAMETERS", "ROV5ReferenceNode", "main"]

NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("qos_depth", 10, "history depth of the lock-step topics", 1, 10000),
    ParameterSpec("diagnostics_period", 1.0, "sim seconds between diagnostics messages", 1e-3, 3600.0),
)


class ROV5ReferenceNode(MarineNode):
    """Reference generator node; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("guidance", (*REFERENCE_PARAMETERS, *NODE_PARAMETERS), **kwargs)
        p = self.parameters
        self.config = ROV5ReferenceConfig.from_parameters(p)
        self.reference = ROV5Reference(self.config)
        self.last_sample: ReferenceSample | None = None
        self._order = StampOrder()
        self._diagnostics_period_ns = ns_from_seconds(p["diagnostics_period"])
        self._next_diagnostics_ns = 0
        qos = lockstep_qos(int(p["qos_depth"]))
        self._reference_pub = self.create_publisher(Odometry, REFERENCE, qos)
        self._acceleration_pub = self.create_publisher(AccelStamped, REFERENCE_ACCELERATION, qos)
        self.create_subscription(Odometry, ODOM, self.on_odom, qos)

    def on_odom(self, msg: Odometry) -> None:
        """Publish the reference sample at the stamp of a valid odometry message."""
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            xauv_state_from_odometry(msg)           # validation only
            self._order.check(stamp_ns, "odometry")
            sample = self.reference.step(stamp_ns)
        except MessageRejected as exc:
            self.reject(ODOM, str(exc))
            return
        reference, acceleration = reference_messages_from_ned(stamp_ns, sample.eta, sample.eta_dot, sample.eta_ddot)
        self._reference_pub.publish(reference)
        self._acceleration_pub.publish(acceleration)
        self.last_sample = sample
        if stamp_ns >= self._next_diagnostics_ns:
            self._next_diagnostics_ns = stamp_ns + self._diagnostics_period_ns
            self.publish_diagnostics(stamp_ns)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``rov5_reference``."""
    sys.exit(run_node(ROV5ReferenceNode, args))


if __name__ == "__main__":
    main()
