"""``uvms_plant``: the seed 003 planar vehicle-manipulator as a ROS 2 node (wraps :class:`UVMSPlant`).

Node name ``plant``.  Publishes ``/clock``, ``joint_states`` (sensor_msgs/JointState: q and q_dot of the
five coordinates ``base_x``, ``base_y``, ``base_pitch``, ``joint1``, ``joint2``, model order), ``odom``
(the base in ``map``'s x-z plane, SPEC 8.5: position (x, 0, y), a rotation of theta0 about map's -y
axis; twist in ``base_link``), ``disturbance/truth`` (JointState, ``effort`` = d(t_k) on every
coordinate), ``actuators/applied`` (JointState ``thruster1..3``, ``joint1``, ``joint2``: the limited
efforts held from t_k to t_k+1, stamped t_k, published when that step is integrated) and
``diagnostics``; subscribes ``actuators/command`` (the same names, efforts in ``effort``).  Topics:
:mod:`marine_msgs_py.uvms_topics`.  The time protocol (lock-step by default, real-time with fail-safe)
is the one of :mod:`plant_sim_node.lockstep_plant`; lock-step waits for ``min_subscribers`` readers
of ``joint_states``.

* Commands: the five actuators by name (any order), finite; wrong names or counts, NaN/Inf, stale or
  backward stamps are rejected and counted on ``diagnostics``.  Efforts beyond the limits are clipped
  on the command itself; the count of steps with a clipped command is the flag ``saturated_steps``.
* Real-time fail-safe: zero thrust and zero joint torque (the physical variant is ballasted neutral).
"""

from __future__ import annotations

import math
import sys
from typing import Any

import numpy as np
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from marine_msgs_py.node_base import run_node
from marine_msgs_py.topics import ACTUATORS_APPLIED, ACTUATORS_COMMAND, DISTURBANCE_TRUTH, JOINT_STATES, ODOM
from marine_msgs_py.uvms_messages import (
    actuator_efforts_from_message,
    actuator_efforts_message,
    coordinate_efforts_message,
    coordinate_states_message,
    odometry_message,
)
from marine_vehicles.uvms.plant import PLANT_PARAMETERS, UVMSPlant, UVMSPlantConfig
from plant_sim_node.lockstep_plant import LockstepPlantNode

__all__ = ["NODE_PARAMETERS", "UVMSPlantNode", "main"]

#: The core's parameters (the time protocol's are added by :class:`LockstepPlantNode`).
NODE_PARAMETERS = PLANT_PARAMETERS

_ZERO5 = (0.0,) * 5


class UVMSPlantNode(LockstepPlantNode):
    """The seed 003 plant node; see the module docstring."""

    FAIL_SAFE_TEXT = "zero thrust, zero joint torque"
    COMMAND_LABEL = "actuator command"
    PRIMARY_OUTPUT = JOINT_STATES
    plant: UVMSPlant

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("plant", NODE_PARAMETERS, **kwargs)
        self.config = UVMSPlantConfig.from_parameters(self.parameters)
        self.plant = UVMSPlant(self.config)
        self.command: tuple[float, ...] = _ZERO5
        self._states_pub = self.create_output_publisher(JointState, JOINT_STATES)
        self._odom_pub = self.create_output_publisher(Odometry, ODOM)
        self._truth_pub = self.create_output_publisher(JointState, DISTURBANCE_TRUTH)
        self._applied_pub = self.create_output_publisher(JointState, ACTUATORS_APPLIED)
        self.health.flags["variant"] = self.config.variant
        self.start_protocol(JointState, ACTUATORS_COMMAND, self.config.control_period_ns)

    # --- hooks of LockstepPlantNode ---------------------------------------------------------
    def parse_command(self, msg: JointState) -> tuple[float, ...]:
        """Efforts of an ``actuators/command`` message (names, counts, NaN/Inf checked)."""
        return actuator_efforts_from_message(msg)

    def hold_command(self, command: tuple[float, ...]) -> None:
        self.command = command

    def hold_fail_safe(self) -> None:
        self.command = _ZERO5

    def step_core(self) -> None:
        """Integrate one period holding the command; publish the efforts applied over it (``actuators/applied``)."""
        stamp_ns = self.plant.time_ns
        self.plant.step(self.command)
        self._applied_pub.publish(actuator_efforts_message(stamp_ns, self.plant.applied, serialized=True))
        flags = self.health.flags
        flags["saturated_steps"] = str(self.plant.saturated_steps)

    def publish_outputs(self, stamp_ns: int) -> None:
        """``joint_states``, ``odom`` and ``disturbance/truth`` of the current step."""
        x = self.plant.state
        if not all(math.isfinite(v) for v in x):   # never put NaN on the wire
            self.get_logger().fatal(f"plant state became non-finite at {stamp_ns} ns: aborting the run")
            self.finish(1)
            return
        self._states_pub.publish(coordinate_states_message(stamp_ns, x[0:5], x[5:10], serialized=True))
        self._odom_pub.publish(odometry_message(stamp_ns, x[0:5], x[5:10], world_frame=self.frames.world,
                                                body_frame=self.frames.body))
        self._truth_pub.publish(coordinate_efforts_message(stamp_ns, np.full(5, self.plant.disturbance()),
                                                           serialized=True))


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``uvms_plant``."""
    sys.exit(run_node(UVMSPlantNode, args))


if __name__ == "__main__":
    main()
