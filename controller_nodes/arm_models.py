"""The model interface of the joint-space arm laws (:mod:`controller_nodes.joint_space_law` and the laws on it).

A fully actuated serial arm with n joints, M(q) qddot + n(q, qdot) = tau: the laws know a nominal model
of it (the vehicle's roles build it from the vehicle's description and hand it to the law), never the
plant's.  Nothing here knows a particular arm.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np

__all__ = ["JointSpaceModel"]


class JointSpaceModel(Protocol):
    """The nominal joint-space model M_0(q), n_0(q, qdot) = C_0(q, qdot) qdot + g_0(q) and the torque limits."""

    @property
    def torque_limit(self) -> Sequence[float]:
        """|tau_i| limit of every joint (N m)."""

    def mass_and_bias(self, q: np.ndarray, qdot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(M_0(q) symmetric (n, n), n_0(q, qdot) (n,))."""

    def solve_mass(self, rhs: np.ndarray) -> np.ndarray:
        """M_0^-1 rhs for the M_0 of the last :meth:`mass_and_bias`."""
