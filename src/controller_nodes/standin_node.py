"""``standin_controller``: an open-loop stand-in for the control stack, for tests and the demo.

For every ``odom`` it answers with the configured fin angles and thrust on
``actuators/command``, stamped with the odometry stamp, which is all lock-step asks of a
controller.  Invalid odometry is rejected and counted, and gets no answer.
"""

from __future__ import annotations

import sys
from typing import Any

from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from marine_msgs_py.conversions import joint_state_from_values, ns_from_time, xauv_state_from_odometry
from marine_msgs_py.description import load_xauv_description
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.lockstep import StampOrder
from marine_msgs_py.node_base import MarineNode, run_node
from marine_msgs_py.parameters import QOS_DEPTH_PARAMETER, ParameterSpec
from marine_msgs_py.qos import lockstep_qos
from marine_msgs_py.topics import ACTUATORS_COMMAND, ODOM

__all__ = ["STANDIN_PARAMETERS", "StandinControllerNode", "main"]

STANDIN_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("thrust", 3.86, "propeller thrust command (N)"),
    ParameterSpec("fins", [0.0, 0.0, 0.0, 0.0], "fin angle commands fin1..fin4 (rad)"),
    ParameterSpec("vehicle_file", "", "vehicle description YAML; empty: the shipped xauv.yaml"),
    QOS_DEPTH_PARAMETER,
)


class StandinControllerNode(MarineNode):
    """Answers each odometry with a constant actuator command."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("controller", STANDIN_PARAMETERS, **kwargs)
        p = self.parameters
        description = load_xauv_description(p["vehicle_file"] or None)
        fins = p["fins"]
        if len(fins) != 4:
            msg = f"parameter 'fins' = {list(fins)} must hold 4 angles"
            raise ParameterError(msg)
        self._names = description.actuator_names
        self._positions = (*fins, 0.0)
        self._efforts = (0.0, 0.0, 0.0, 0.0, float(p["thrust"]))
        self._order = StampOrder()
        qos = lockstep_qos(int(p["qos_depth"]))
        self._pub = self.create_publisher(JointState, ACTUATORS_COMMAND, qos)
        self.create_subscription(Odometry, ODOM, self.on_odom, qos)

    def on_odom(self, msg: Odometry) -> None:
        """Validate the odometry and answer with the constant command at its stamp."""
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            xauv_state_from_odometry(msg)
            self._order.check(stamp_ns, "odometry")
        except MessageRejected as exc:
            self.reject(ODOM, str(exc))
            return
        self._pub.publish(joint_state_from_values(
            stamp_ns, self._names, positions=self._positions, efforts=self._efforts))


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``standin_controller``."""
    sys.exit(run_node(StandinControllerNode, args))


if __name__ == "__main__":
    main()
