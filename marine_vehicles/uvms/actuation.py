"""What the UVMS actuators can deliver, in generalized forces, for the laws' saturation safeguards
(:class:`~controller_nodes.multibody_models.ActuatorAuthority`; README.md, "Saturation safeguards").

* ``direct``: the joints' torque limits on theta1, theta2 (each one motor's own effort), inf on the base's
  x, y, theta0 (driven through the thruster allocation);
* ``authority``: per coordinate, the largest |tau_i| the actuators give with every other entry 0, at the worst
  base pitch: min over theta0 of 1 / max_k |(A(theta0)^-1 e_i)_k| / limit_k (a 1-degree grid; 500 N on F_x and
  F_y, 2 R 500 = 300 N m on M0, 20 N m on the joints at the shipped limits);
* ``deliver``: the allocator's own computation (:class:`~allocator_node.thrusters_and_joints.ThrusterJointAllocator`),
  the demand itself on every coordinate no clipped actuator acts on (so no rounding of the round trip reads as
  a refused force).

No rclpy here.
"""

from __future__ import annotations

import math

import numpy as np

from allocator_node.thrusters_and_joints import ThrusterJointAllocator, ThrusterJointAllocatorConfig
from marine_vehicles.uvms.description import UVMSDescription

__all__ = ["UVMSActuatorAuthority"]

_PITCH_GRID = np.radians(np.arange(360.0))


class UVMSActuatorAuthority:
    """The limits of one scenario's actuators (``max_thrust``, ``max_joint_torque``; 0 = none)."""

    def __init__(self, description: UVMSDescription, max_thrust: float, max_joint_torque: float) -> None:
        self.description = description
        self.allocator = ThrusterJointAllocator(ThrusterJointAllocatorConfig.from_parameters(
            {"max_thrust": max_thrust, "max_joint_torque": max_joint_torque}, description))
        limits = self.allocator.config.limits
        self.direct = np.array([math.inf, math.inf, math.inf, limits[3], limits[4]])
        worst = np.zeros(5)
        for theta0 in _PITCH_GRID:
            per_unit = np.abs(np.linalg.inv(description.actuation_matrix(float(theta0)))) / limits[:, None]
            worst = np.maximum(worst, per_unit.max(axis=0))
        self.authority = np.where(worst > 0.0, 1.0 / np.where(worst > 0.0, worst, 1.0), math.inf)

    def deliver(self, q: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """The generalized force the limited efforts deliver at ``q`` for the demand ``tau`` (model order)."""
        result = self.allocator.allocate(theta0=float(q[2]), tau=tau)
        if not any(result.saturated):
            return tau
        acting = np.abs(self.description.actuation_matrix(float(q[2]))[:, np.array(result.saturated)]) > 0.0
        return np.where(acting.any(axis=1), result.delivered, tau)
