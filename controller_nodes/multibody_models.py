"""The model interface of the multibody laws (:mod:`controller_nodes.multibody_law`): a vehicle-manipulator's
nominal model in generalized coordinates.

A law of this family computes a commanded acceleration a per generalized coordinate and asks the model
for the generalized force that produces it, tau = M0(q) a + C0(q, q_dot) q_dot + g0(q) - Q0(q, q_dot)
(rigid body, gravity and the hydrodynamic forces of the nominal model, in one inverse-dynamics call).
Gains are given per coordinate in the vehicle's parameter order (seed 003: the paper's
[theta0, theta1, theta2, x, y]), which need not be the model's; the model converts.  The vehicle's roles
(``marine_vehicles/<name>/roles.py``) build the model and hand it to the law.  Nothing here knows a
particular vehicle.  The actuators' limits reach a law as :class:`ActuatorAuthority` (the saturation
safeguards of :mod:`controller_nodes.multibody_governor` and :mod:`controller_nodes.multibody_law`).  No rclpy
here.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np

__all__ = ["ActuatorAuthority", "MultibodyModel"]


class MultibodyModel(Protocol):
    """A nominal multibody model with ``nv`` generalized coordinates (q = v-coordinates)."""

    @property
    def nv(self) -> int:
        """Number of generalized coordinates (and velocities)."""

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q), symmetric (nv x nv)."""

    def inverse_dynamics(self, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
        """tau = M(q) a + C(q, v) v + g(q) - Q_hydro(q, v): the generalized force of acceleration ``a``."""

    def from_parameter_order(self, values: Sequence[float] | np.ndarray) -> np.ndarray:
        """A per-coordinate vector given in the parameter order, in the model's coordinate order."""

    def to_parameter_order(self, values: Sequence[float] | np.ndarray) -> np.ndarray:
        """A model-order vector in the parameter order (to name an entry the way the parameters do)."""


class ActuatorAuthority(Protocol):
    """What the actuators can deliver, in generalized forces (model order)."""

    @property
    def direct(self) -> np.ndarray:
        """Per coordinate, the limit of a generalized force that is one actuator's own effort (a joint motor's
        torque), inf for a coordinate driven through an allocation (the base's thrusters)."""

    @property
    def authority(self) -> np.ndarray:
        """Per coordinate, the largest |tau_i| the actuators deliver with every other entry 0, at the worst
        configuration (N, N m)."""

    def deliver(self, q: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """The generalized force the actuators deliver at ``q`` for the demand ``tau`` (allocation, limits)."""
