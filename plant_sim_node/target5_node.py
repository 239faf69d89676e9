"""``target5_plant``: the seed 001 underactuated vehicle as a ROS 2 node (wraps
:class:`marine_vehicles.target5.plant.Target5Plant`).

Node name ``plant``.  Publishes ``/clock``, ``odom`` (pose in ``map`` ENU, twist in ``base_link``
FLU), ``disturbance/truth`` (tau_ex(t_k) of eq. (46), all five DOF, stamped t_k), ``wrench/applied``
(the saturated (X, Z, M, N) held over [t_k, t_k+1), stamped t_k) and ``diagnostics``; subscribes
``wrench/command``.  The time protocol (lock-step by default, real-time with a zero-wrench
fail-safe) is :mod:`plant_sim_node.lockstep_plant`'s.

A command with a non-zero sway force Y is rejected (the vehicle has no sway actuator, T_v = 0)
and counted (flag ``sway_demands``); a non-zero roll moment K is rejected too.  Saturated steps
are counted (``saturated_steps``); the peak |pitch| so far is the flag ``peak_pitch_deg``.
"""

from __future__ import annotations

import math
import sys
from typing import Any

from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry

from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.target5_messages import SwayDemand, wrench4_from_message, wrench_message_from_4
from marine_msgs_py.topics import DISTURBANCE_TRUTH, ODOM, WRENCH_APPLIED, WRENCH_COMMAND
from marine_vehicles.target5.plant import PLANT_PARAMETERS, Target5Plant, Target5PlantConfig
from plant_sim_node.current_io import CurrentTopics
from plant_sim_node.lockstep_plant import LockstepPlantNode
from plant_sim_node.state_outputs import publish_state_outputs

__all__ = ["NODE_PARAMETERS", "Target5PlantNode", "main"]

#: The node adds no parameters of its own to the core's and the protocol's.
NODE_PARAMETERS: tuple[ParameterSpec, ...] = ()

_ZERO4 = (0.0, 0.0, 0.0, 0.0)


class Target5PlantNode(LockstepPlantNode):
    """The seed 001 plant node; see the module docstring."""

    plant: Target5Plant

    FAIL_SAFE_TEXT = "zero wrench"
    COMMAND_LABEL = "wrench command"

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("plant", PLANT_PARAMETERS, **kwargs)
        self.config = Target5PlantConfig.from_parameters(self.parameters)
        self.plant = Target5Plant(self.config)
        self.command: tuple[float, ...] = _ZERO4
        self.sway_demands = 0
        self.saturated_steps = 0
        self.peak_pitch = abs(self.plant.state[3])
        self._odom_pub = self.create_output_publisher(Odometry, ODOM)
        self._truth_pub = self.create_output_publisher(WrenchStamped, DISTURBANCE_TRUTH)
        self._current_io = CurrentTopics(self, self.plant.current)
        self._applied_pub = self.create_output_publisher(WrenchStamped, WRENCH_APPLIED)
        self.start_protocol(WrenchStamped, WRENCH_COMMAND, self.config.control_period_ns)

    # --- hooks of LockstepPlantNode ---------------------------------------------------------
    def parse_command(self, msg: WrenchStamped) -> tuple[float, float, float, float]:
        """(X, Z, M, N) FRD of a ``wrench/command``; NaN/Inf, wrong frames, sway or roll demands rejected."""
        try:
            return wrench4_from_message(msg, frame_id=self.frames.body)
        except SwayDemand:
            self.sway_demands += 1
            self.health.flags["sway_demands"] = str(self.sway_demands)
            raise

    def hold_command(self, command: tuple[float, ...]) -> None:
        self.command = command

    def hold_fail_safe(self) -> None:
        self.command = _ZERO4

    def step_core(self) -> None:
        stamp_ns = self.plant.time_ns
        self.plant.step(self.command)
        applied = self.plant.applied_wrench
        if applied != tuple(self.command):
            self.saturated_steps += 1
        self.peak_pitch = max(self.peak_pitch, abs(self.plant.state[3]))
        flags = self.health.flags
        flags["applied_wrench"] = " ".join(f"{x:.6g}" for x in applied)
        flags["saturated_steps"] = str(self.saturated_steps)
        flags["peak_pitch_deg"] = f"{math.degrees(self.peak_pitch):.2f}"
        self._applied_pub.publish(wrench_message_from_4(stamp_ns, applied, frame_id=self.frames.body, serialized=True))

    def publish_outputs(self, stamp_ns: int) -> None:
        """``odom`` of the current state and ``disturbance/truth`` = tau_ex(t_k) of eq. (46)."""
        publish_state_outputs(self, stamp_ns)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``target5_plant``."""
    sys.exit(run_node(Target5PlantNode, args))


if __name__ == "__main__":
    main()
