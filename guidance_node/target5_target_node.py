"""``target5_target``: the moving target of seed 001, eq. (45), as a ROS 2 node (node ``target``).

On each valid ``odom`` it samples :class:`marine_vehicles.target5.target.TargetPath` at the
odometry stamp t_k and publishes ``target/odom`` (nav_msgs/Odometry: position in ``map`` ENU,
identity orientation, the ENU velocity as the twist of child frame ``target_link``) stamped t_k,
so a lock-step run stays deterministic.  A real stack replaces this node by anything that
publishes nav_msgs/Odometry on ``target/odom`` (the guidance reads any child frame).
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from functools import partial
from typing import Any

from nav_msgs.msg import Odometry

from marine_msgs_py.conversions import state5_from_odometry
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.target5_messages import target_odometry_from_ned
from marine_msgs_py.topics import ODOM, TARGET_ODOM
from marine_vehicles.target5.target import TARGET_PARAMETERS, TargetPath, TargetSample

__all__ = ["NODE_PARAMETERS", "Target5TargetNode", "main"]

#: Time mode, watchdog, QoS depth and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`).
NODE_PARAMETERS: tuple[ParameterSpec, ...] = SYNC_NODE_PARAMETERS


class Target5TargetNode(SynchronizedNode):
    """Target simulator node; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("target", TARGET_PARAMETERS, **kwargs)
        self.path = TargetPath.from_parameters(self.parameters)
        self.last_sample: TargetSample | None = None
        self._pub = self.create_publisher(Odometry, TARGET_ODOM, self.qos)
        self.add_input("odom", Odometry, ODOM,   # validation + stamp
                       partial(state5_from_odometry, frame_id=self.frames.world,
                               child_frame_id=self.frames.body), self.on_odom)

    def on_odom(self, msg: Odometry) -> None:
        """Publish the target sample at the stamp of a valid odometry message."""
        self.receive("odom", msg)

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> TargetSample:
        """Sample eq. (45) at ``stamp_ns`` and publish it."""
        sample = self.path.at(stamp_ns * 1e-9)
        self.require_finite((*sample.position, *sample.velocity), "target")
        self._pub.publish(target_odometry_from_ned(stamp_ns, sample.position, sample.velocity,
                                                   world_frame=self.frames.world, serialized=True))
        self.last_sample = sample
        return sample


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``target5_target``."""
    sys.exit(run_node(Target5TargetNode, args))


if __name__ == "__main__":
    main()
