"""``rov5_plant``: the fully actuated 5-DOF vehicle of seed 004 as a ROS 2 node (wraps :class:`ROV5Plant`).

Node name ``plant``.  Publishes ``/clock``, ``odom`` (pose in ``map`` ENU, twist in ``base_link``
FLU; roll and roll rate 0), ``wrench/applied``, ``disturbance/truth`` and ``diagnostics``;
subscribes ``wrench/command``.  The time protocol (lock-step by default, real-time with fail-safe) is the one
of :mod:`plant_sim_node.lockstep_plant`, shared with the XAUV plant.

* ``wrench/command`` (WrenchStamped, ``base_link`` FLU) is read as the 5-DOF wrench
  (X, Y, Z, M, N) in FRD.  The vehicle has no roll DOF: the roll moment K (``torque.x``) is
  ignored, whatever its value (it must still be finite); the count of commands that carried a
  non-zero K is the diagnostics flag ``ignored_roll_moment``.  The plant clips the wrench to its
  ``max_wrench``.
* ``wrench/applied`` (WrenchStamped, ``base_link`` FLU, K = 0, stamped t_k): the clipped wrench the
  plant holds from t_k to t_k+1, published when it integrates that step (before ``odom`` of t_k+1).
  The NDO reads it as its lag-one input, so it sees the saturation; the count of steps whose
  command was clipped is the diagnostics flag ``saturated_steps``.
* ``disturbance/truth`` (WrenchStamped, FLU, stamped t_k) is what the plant applies from outside:
  the external disturbance tau_ex(t_k) of eq. (45), K = 0.  It is *not* the NDO's target, the
  lumped tau_d = tau_ex - Delta C nu - Delta D nu - Delta g of eq. (9b), which depends on the
  state; evaluation computes that from ``odom`` and the plant's uncertainty parameters
  (``ROV5Plant.lumped_disturbance`` is the formula).
* Real-time fail-safe: zero wrench.
"""

from __future__ import annotations

import sys
from typing import Any

from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry

from marine_msgs_py.node_base import run_node
from marine_msgs_py.rov5_messages import wrench5_from_message, wrench_message_from_5
from marine_msgs_py.topics import DISTURBANCE_TRUTH, ODOM, WRENCH_APPLIED, WRENCH_COMMAND
from marine_vehicles.rov5.model import Vector5
from marine_vehicles.rov5.plant import PLANT_PARAMETERS, ROV5Plant, ROV5PlantConfig
from plant_sim_node.current_io import CurrentTopics
from plant_sim_node.lockstep_plant import LockstepPlantNode
from plant_sim_node.state_outputs import publish_state_outputs

__all__ = ["ROV5PlantNode", "main"]

_ZERO5: Vector5 = (0.0, 0.0, 0.0, 0.0, 0.0)


class ROV5PlantNode(LockstepPlantNode):
    """The seed 004 plant node; see the module docstring."""

    plant: ROV5Plant

    FAIL_SAFE_TEXT = "zero wrench"
    COMMAND_LABEL = "wrench command"

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("plant", PLANT_PARAMETERS, **kwargs)
        self.config = ROV5PlantConfig.from_parameters(self.parameters)
        self.plant = ROV5Plant(self.config)
        self.command: Vector5 = _ZERO5
        self.ignored_roll_moments = 0
        self.saturated_steps = 0
        self._odom_pub = self.create_output_publisher(Odometry, ODOM)
        self._applied_pub = self.create_output_publisher(WrenchStamped, WRENCH_APPLIED)
        self._truth_pub = self.create_output_publisher(WrenchStamped, DISTURBANCE_TRUTH)
        self._current_io = CurrentTopics(self, self.plant.current)
        self.start_protocol(WrenchStamped, WRENCH_COMMAND, self.config.control_period_ns)

    # --- hooks of LockstepPlantNode ---------------------------------------------------------
    def parse_command(self, msg: WrenchStamped) -> Vector5:
        """(X, Y, Z, M, N) FRD of a ``wrench/command``; NaN/Inf and frames other than base_link rejected."""
        tau = wrench5_from_message(msg, frame_id=self.frames.body)
        if msg.wrench.torque.x != 0.0:
            self.ignored_roll_moments += 1
            self.health.flags["ignored_roll_moment"] = str(self.ignored_roll_moments)
        return tau

    def hold_command(self, command: Vector5) -> None:
        self.command = command

    def hold_fail_safe(self) -> None:
        self.command = _ZERO5

    def step_core(self) -> None:
        """Integrate one period holding the command; publish the wrench applied over it (``wrench/applied``)."""
        stamp_ns = self.plant.time_ns
        self.plant.step(self.command)
        applied = self.plant.applied_wrench
        self._applied_pub.publish(wrench_message_from_5(stamp_ns, applied, frame_id=self.frames.body, serialized=True))
        if applied != tuple(self.command):
            self.saturated_steps += 1
        self.health.flags["saturated_steps"] = str(self.saturated_steps)

    def publish_outputs(self, stamp_ns: int) -> None:
        """``odom`` of the current state and ``disturbance/truth`` = tau_ex(t_k) of eq. (45)."""
        publish_state_outputs(self, stamp_ns)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``rov5_plant``."""
    sys.exit(run_node(ROV5PlantNode, args))


if __name__ == "__main__":
    main()
