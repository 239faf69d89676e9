"""``arm6_plant``: the seed 000 6-DOF underwater arm as a ROS 2 node (wraps :class:`Arm6Plant`).

Node name ``plant``.  Publishes ``/clock``, ``joint_states`` (sensor_msgs/JointState: position,
velocity, and in ``effort`` the torque applied over the last step), ``disturbance/truth``
(JointState, ``effort`` = d(t_k) per joint, N m), ``ee_pose`` (geometry_msgs/PoseStamped of the tool
frame in ``base_frame``, default ``arm_base``) and ``diagnostics``; subscribes ``joint_commands``
(JointState, torques in ``effort``).  The time protocol (lock-step by default, real-time with fail-safe) is the one of
:mod:`plant_sim_node.lockstep_plant`; lock-step waits for ``min_subscribers`` readers of
``joint_states``.

* Commands: the six joints by name (any order), finite; wrong names or counts, NaN/Inf, stale or
  backward stamps are rejected and counted on ``diagnostics``.  Torques beyond the limits are
  clipped; the count of steps with a clipped command is the flag ``saturated_steps``.
* Real-time fail-safe: zero torque would drop the arm (weight > buoyancy), so the plant holds the
  position it had when the commands stopped with the joint-space PD of
  :mod:`plant_sim_node.arm6_failsafe` (``fail_safe.kp``, ``fail_safe.kd``, at most
  ``fail_safe.torque_fraction`` of the limits), reported as the ``fail_safe`` flag (ERROR level).
"""

from __future__ import annotations

import math
import sys
from typing import Any

import numpy as np
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import JointState

from marine_msgs_py.arm6_messages import (
    joint_command_from_message,
    joint_effort_message,
    joint_states_message,
    pose_message,
)
from marine_msgs_py.arm6_topics import BASE_FRAME_PARAMETER, EE_POSE, base_frame_of
from marine_msgs_py.node_base import run_node
from marine_msgs_py.topics import DISTURBANCE_TRUTH, JOINT_COMMANDS, JOINT_STATES
from marine_vehicles.arm6.plant import ARM6_PLANT_PARAMETERS, Arm6Plant, Arm6PlantConfig
from plant_sim_node.arm6_failsafe import ARM6_FAIL_SAFE_PARAMETERS, HoldPositionConfig, HoldPositionPD
from plant_sim_node.lockstep_plant import LockstepPlantNode

__all__ = ["Arm6PlantNode", "NODE_PARAMETERS", "main"]

#: The core's parameters, the fail-safe PD gains and the frame of ``ee_pose``.
NODE_PARAMETERS = (*ARM6_PLANT_PARAMETERS, *ARM6_FAIL_SAFE_PARAMETERS, BASE_FRAME_PARAMETER)


class Arm6PlantNode(LockstepPlantNode):
    """The seed 000 arm plant node; see the module docstring."""

    FAIL_SAFE_TEXT = "hold the last position (joint-space PD at limited torque)"
    COMMAND_LABEL = "joint command"
    PRIMARY_OUTPUT = JOINT_STATES
    plant: Arm6Plant

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("plant", NODE_PARAMETERS, **kwargs)
        self.config = Arm6PlantConfig.from_parameters(self.parameters)
        self.base_frame = base_frame_of(self.parameters)
        self.plant = Arm6Plant(self.config)
        self.hold = HoldPositionPD(HoldPositionConfig.from_parameters(self.parameters), self.plant.torque_limit)
        self.command = np.zeros(6)
        self.hold_position: np.ndarray | None = None
        self._states_pub = self.create_output_publisher(JointState, JOINT_STATES)
        self._truth_pub = self.create_output_publisher(JointState, DISTURBANCE_TRUTH)
        self._pose_pub = self.create_output_publisher(PoseStamped, EE_POSE)
        self.start_protocol(JointState, JOINT_COMMANDS, self.config.control_period_ns)

    # --- hooks of LockstepPlantNode ---------------------------------------------------------
    def parse_command(self, msg: JointState) -> tuple[float, ...]:
        """Joint torques of a ``joint_commands`` message (names, counts, NaN/Inf checked)."""
        return joint_command_from_message(msg)

    def hold_command(self, command: tuple[float, ...]) -> None:
        self.command = np.array(command)
        self.hold_position = None

    def hold_fail_safe(self) -> None:
        if self.hold_position is None:
            self.hold_position = self.plant.position.copy()
            self.health.flags["fail_safe_hold_position"] = " ".join(f"{x:.6g}" for x in self.hold_position)

    def step_core(self) -> None:
        plant = self.plant
        if self.fail_safe and self.hold_position is not None:
            self.command = self.hold.torque(self.hold_position, plant.position, plant.velocity)
        plant.step(self.command)
        flags = self.health.flags
        flags["applied_torque"] = " ".join(f"{x:.6g}" for x in plant.applied_torque)
        flags["saturated_steps"] = str(plant.saturated_steps)

    def publish_outputs(self, stamp_ns: int) -> None:
        """``joint_states``, ``disturbance/truth`` and ``ee_pose`` of the current step."""
        plant = self.plant
        if not all(math.isfinite(x) for x in plant.state):   # never put NaN on the wire
            self.get_logger().fatal(f"plant state became non-finite at {stamp_ns} ns: aborting the run")
            self.finish(1)
            return
        self._states_pub.publish(joint_states_message(stamp_ns, plant.position.tolist(), plant.velocity.tolist(),
                                                      plant.applied_torque.tolist(), serialized=True))
        self._truth_pub.publish(joint_effort_message(stamp_ns, plant.disturbance().tolist(), serialized=True))
        position, orientation = plant.tool_pose()
        self._pose_pub.publish(pose_message(stamp_ns, position, orientation, frame_id=self.base_frame))


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``arm6_plant``."""
    sys.exit(run_node(Arm6PlantNode, args))


if __name__ == "__main__":
    main()
