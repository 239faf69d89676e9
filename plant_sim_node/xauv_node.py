"""``xauv_plant``: the XAUV plant as a ROS 2 node (thin wrapper around :class:`XAUVPlant`).

Publishes ``/clock``, ``odom``, ``actuators/applied``, ``disturbance/truth`` and ``diagnostics``;
subscribes ``actuators/command``.  Lock-step (default): step k is published, the command stamped
t_k is awaited, then the plant integrates to t_k+1.  Real-time: a wall timer steps the plant
with the latest command held, and a command older than ``command_timeout`` puts the plant in
fail-safe (zero thrust, fins commanded neutral).
"""

from __future__ import annotations

import sys
from typing import Any

from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from marine_msgs_py.conversions import (
    joint_state_from_values,
    joint_values_from_message,
    odometry_from_state5,
    wrench_stamped_from_frd,
)
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import LOCKSTEP_PLANT_PARAMETERS, ParameterSpec
from marine_msgs_py.topics import ACTUATORS_APPLIED, ACTUATORS_COMMAND, DISTURBANCE_TRUTH, ODOM
from marine_vehicles.xauv.plant import PLANT_PARAMETERS, XAUVPlant, XAUVPlantConfig
from plant_sim_node.current_io import CurrentTopics
from plant_sim_node.lockstep_plant import LockstepPlantNode

__all__ = ["NODE_PARAMETERS", "XAUVPlantNode", "main", "parse_actuator_command"]

#: The protocol parameters (mode, timeouts, QoS depth, ...), owned by ``lockstep_plant``.
NODE_PARAMETERS: tuple[ParameterSpec, ...] = LOCKSTEP_PLANT_PARAMETERS


def parse_actuator_command(
    msg: JointState, fin_names: tuple[str, ...], propeller_name: str
) -> tuple[dict[int, float], float | None]:
    """({fin index: angle}, thrust or None) of an ``actuators/command``; partial commands allowed."""
    names = (*fin_names, propeller_name)
    positions = joint_values_from_message(msg, "position", names) if msg.position else {}
    efforts = joint_values_from_message(msg, "effort", names) if msg.effort else {}
    if not msg.position and not msg.effort:
        if msg.name:
            text = f"actuator command names {list(msg.name)} but carries no position or effort"
            raise MessageRejected(text)
        raise MessageRejected("actuator command is empty")
    fins = {i: positions[n] for i, n in enumerate(fin_names) if n in positions}
    thrust = efforts.get(propeller_name)
    if not fins and thrust is None:
        raise MessageRejected("actuator command sets no fin position and no propeller effort")
    return fins, thrust


class XAUVPlantNode(LockstepPlantNode):
    """The XAUV plant node; see the module docstring and :mod:`plant_sim_node.lockstep_plant`."""

    plant: XAUVPlant

    FAIL_SAFE_TEXT = "zero thrust, fins neutral"
    COMMAND_LABEL = "actuator command"

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("plant", PLANT_PARAMETERS, **kwargs)
        self.config = XAUVPlantConfig.from_parameters(self.parameters)
        self.plant = XAUVPlant(self.config)
        description = self.config.description
        self._fin_names = description.fins.names
        self._propeller = description.propeller_name
        self._actuator_names = description.actuator_names
        self._fin_command = list(self.config.initial_fins)
        self._thrust_command = 0.0
        self._previous_fins = self.plant.fins
        self._odom_pub = self.create_output_publisher(Odometry, ODOM)
        self._applied_pub = self.create_output_publisher(JointState, ACTUATORS_APPLIED)
        self._truth_pub = self.create_output_publisher(WrenchStamped, DISTURBANCE_TRUTH)
        self._current_io = CurrentTopics(self, self.plant.current)
        self.start_protocol(JointState, ACTUATORS_COMMAND, self.config.control_period_ns)

    # --- hooks of LockstepPlantNode ---------------------------------------------------------
    def parse_command(self, msg: JointState) -> tuple[dict[int, float], float | None]:
        return parse_actuator_command(msg, self._fin_names, self._propeller)

    def hold_command(self, command: tuple[dict[int, float], float | None]) -> None:
        fins, thrust = command
        for i, angle in fins.items():
            self._fin_command[i] = angle
        if thrust is not None:
            self._thrust_command = thrust

    def hold_fail_safe(self) -> None:
        self._fin_command = [0.0, 0.0, 0.0, 0.0]
        self._thrust_command = 0.0

    def step_core(self) -> None:
        self._previous_fins = self.plant.fins
        self.plant.step(self._fin_command, self._thrust_command)

    def publish_outputs(self, stamp_ns: int) -> None:
        """``odom``, ``actuators/applied`` (fin positions and rates, thrust) and ``disturbance/truth``."""
        plant = self.plant
        frames = self.frames
        self._odom_pub.publish(odometry_from_state5(stamp_ns, plant.state, frame_id=frames.world,
                                                        child_frame_id=frames.body, serialized=True))
        period = self.config.control_period_ns * 1e-9
        rates = [(a - b) / period for a, b in zip(plant.fins, self._previous_fins)]
        self._applied_pub.publish(joint_state_from_values(
            stamp_ns, self._actuator_names,
            positions=(*plant.fins, 0.0), velocities=(*rates, 0.0), efforts=(0.0, 0.0, 0.0, 0.0, plant.thrust),
            serialized=True,
        ))
        d = plant.disturbance_forces()
        self._truth_pub.publish(wrench_stamped_from_frd(stamp_ns, d[0:3], (0.0, d[3], d[4]), frame_id=frames.body,
                                                        serialized=True))
        self._current_io.publish(stamp_ns, plant.current_velocity())


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``xauv_plant``."""
    sys.exit(run_node(XAUVPlantNode, args))


if __name__ == "__main__":
    main()
