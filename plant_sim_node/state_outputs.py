"""What the 5-DOF wrench-driven plant nodes (seed 004 ``rov5_plant``, seed 001 ``target5_plant``) publish
for each step k: ``odom`` of the state, ``disturbance/truth`` (the plant's external disturbance) and,
when a current is configured, ``current/truth``.  A non-finite state ends the run: never on the wire."""

from __future__ import annotations

import math
from typing import Any

from marine_msgs_py.channels import wrench_message_from_5
from marine_msgs_py.conversions import odometry_from_state5

__all__ = ["publish_state_outputs"]


def publish_state_outputs(node: Any, stamp_ns: int) -> None:
    """Publish step ``stamp_ns``'s outputs of ``node`` (its ``plant``, ``frames`` and publishers)."""
    plant = node.plant
    state = plant.state
    if not all(math.isfinite(x) for x in state):
        node.get_logger().fatal(f"plant state became non-finite at {stamp_ns} ns: aborting the run")
        node.finish(1)
        return
    frames = node.frames
    node._odom_pub.publish(odometry_from_state5(stamp_ns, state, frame_id=frames.world,
                                                    child_frame_id=frames.body, serialized=True))
    node._truth_pub.publish(wrench_message_from_5(stamp_ns, plant.external_disturbance(), frame_id=frames.body,
                                                  serialized=True))
    node._current_io.publish(stamp_ns, plant.current_velocity())
