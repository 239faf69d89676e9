"""The model interfaces the laws and observers of this package are written against.

A law stated for a class of vehicles takes the vehicle's model as an object with these methods; the
vehicle's roles (``marine_vehicles/<name>/roles.py``) build the model from its description and hand it
to the law and to the observer, so both use the same one.  Nothing here knows a particular vehicle.
No rclpy here.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from marine_msgs_py.state5 import Vector5

__all__ = ["FullyActuatedModel"]


class FullyActuatedModel(Protocol):
    """A 5-DOF vehicle with a diagonal inertia, eta = [x, y, z, theta, psi] (NED), nu = [u, v, w, q, r] (FRD):
    M nu_dot + C(nu) nu + D(nu) nu + g(eta) = tau, eta_dot = J(eta) nu (seed 004 eq. (1)-(8))."""

    @property
    def inertia(self) -> Vector5:
        """Diagonal of M (kg, kg m^2)."""

    @property
    def inverse_inertia(self) -> Vector5:
        """Diagonal of M^-1."""

    def n_vector(self, eta: Sequence[float], nu: Sequence[float]) -> Vector5:
        """N(eta, nu) = C(nu) nu + D(nu) nu + g(eta) (seed 004 eq. (13))."""

    def drift(self, eta: Sequence[float], nu: Sequence[float]) -> Vector5:
        """F = -M^-1 N(eta, nu) (seed 004 eq. (9b))."""

    def kinematics(self, eta: Sequence[float], nu: Sequence[float]) -> Vector5:
        """eta_dot = J(eta) nu (seed 004 eq. (1a))."""

    def body_from_world(self, eta: Sequence[float], vec: Sequence[float]) -> Vector5:
        """J(eta)^-1 vec."""

    def body_from_world_rate(self, eta: Sequence[float], eta_dot: Sequence[float], vec: Sequence[float]) -> Vector5:
        """(d/dt J(eta)^-1) vec at the attitude rates of ``eta_dot``."""
