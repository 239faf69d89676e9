"""The nominal model every arm controller knows (README.md, "Nominal model"): rigid body with masses,
inertias and armature scaled by ``nominal_scale`` (0.8), reduced gravity; no added mass, drag, friction
or disturbance knowledge.  A thin Pinocchio wrapper, the :class:`~controller_nodes.arm_models.JointSpaceModel`
the roles hand to the laws, so the laws never import Pinocchio themselves.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from marine_vehicles.arm6.description import Arm6Description
from marine_vehicles.arm6.model import nominal_model

__all__ = ["NominalArm6"]


class NominalArm6:
    """M_0(q) and n_0(q, qdot) = C_0 qdot + g_0 of the nominal arm, and the arm's torque limits."""

    def __init__(self, description: Arm6Description) -> None:
        self.model = nominal_model(description)
        self.data = self.model.createData()
        self.torque_limit: tuple[float, ...] = tuple(description.torque_limit)

    def mass_and_bias(self, q: np.ndarray, qdot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(M_0(q) symmetric, n_0(q, qdot)): CRBA and the nonlinear effects (Coriolis + gravity)."""
        model, data = self.model, self.data
        mass = pin.crba(model, data, q)   # a copy of data.M
        mass += mass.T                    # 4.x fills M fully, 3.x only its upper triangle
        mass *= 0.5
        return mass, pin.nonLinearEffects(model, data, q, qdot)

    def solve_mass(self, rhs: np.ndarray) -> np.ndarray:
        """M_0^-1 rhs for the M_0 of the last :meth:`mass_and_bias` (Pinocchio's Cholesky of it)."""
        pin.cholesky.decompose(self.model, self.data)
        return np.array(pin.cholesky.solve(self.model, self.data, rhs))
