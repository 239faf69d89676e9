"""``standin_controller``: an open-loop stand-in for the control stack, for tests and the demo.

For every ``odom`` it answers with the configured fin angles and thrust on
``actuators/command``, stamped with the odometry stamp, which is all lock-step asks of a
controller.  Invalid odometry is rejected and counted, and gets no answer.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Mapping
from functools import partial
from typing import Any

from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from marine_msgs_py.conversions import joint_state_from_values, state5_from_odometry
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import ParameterSpec, vehicle_file_parameter
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.topics import ACTUATORS_COMMAND, ODOM
from marine_vehicles.xauv.description import load_xauv_description

__all__ = ["STANDIN_PARAMETERS", "StandinControllerNode", "main"]

#: The constant command (time mode, watchdog, QoS depth and diagnostics cadence come from ``sync_node``).
STANDIN_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("thrust", 3.86, "propeller thrust command (N; the plant saturates it)", -1e3, 1e3),
    ParameterSpec("fins", [0.0, 0.0, 0.0, 0.0], "fin angle commands fin1..fin4 (rad)"),
    vehicle_file_parameter("xauv.yaml"),
)


class StandinControllerNode(SynchronizedNode):
    """Answers each odometry with a constant actuator command."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("controller", STANDIN_PARAMETERS, **kwargs)
        p = self.parameters
        description = load_xauv_description(p["vehicle_file"] or None)
        fins = p["fins"]
        if len(fins) != 4:
            msg = f"parameter 'fins' = {list(fins)} must hold 4 angles"
            raise ParameterError(msg)
        limit = description.fins.max_angle
        for i, angle in enumerate(fins):
            if not (math.isfinite(angle) and abs(angle) <= limit):
                msg = f"parameter 'fins' = {list(fins)}: fins[{i}] breaks the rule |fin| <= {limit:.6g} rad"
                raise ParameterError(msg)
        self._names = description.actuator_names
        self._positions = (*fins, 0.0)
        self._efforts = (0.0, 0.0, 0.0, 0.0, float(p["thrust"]))
        self._pub = self.create_publisher(JointState, ACTUATORS_COMMAND, self.qos)
        self.add_input("odom", Odometry, ODOM, partial(state5_from_odometry, frame_id=self.frames.world,
                                                       child_frame_id=self.frames.body), self.on_odom)

    def on_odom(self, msg: Odometry) -> None:
        """Validate the odometry and answer with the constant command at its stamp."""
        self.receive("odom", msg)

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> None:
        """The constant command, stamped ``stamp_ns``."""
        self._pub.publish(joint_state_from_values(
            stamp_ns, self._names, positions=self._positions, efforts=self._efforts, serialized=True))

    def publish_safe_output(self, stamp_ns: int) -> bool:
        """Fins neutral, zero thrust."""
        self._pub.publish(joint_state_from_values(stamp_ns, self._names, positions=(0.0,) * 5, efforts=(0.0,) * 5,
                                                  serialized=True))
        return True


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``standin_controller``."""
    sys.exit(run_node(StandinControllerNode, args))


if __name__ == "__main__":
    main()
