"""Tool-frame kinematics of the seed 000 arm on Pinocchio: forward kinematics, damped-least-squares
inverse kinematics (angles wrapped, joint limits respected) and the joint rates / accelerations of
a desired tool twist and acceleration.  The reference generator wraps this (seed 000 section 4's
end-effector case); Pinocchio stays inside ``marine_vehicles.arm6``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from scipy.linalg.lapack import dposv  # type: ignore[import-untyped]

from marine_vehicles.arm6.description import Arm6Description
from marine_vehicles.arm6.model import TOOL_FRAME, build_model

__all__ = ["Arm6Kinematics", "IKResult", "quaternion_from_rotation", "rotation_from_rpy"]

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
_LOCAL = pin.ReferenceFrame.LOCAL


class IKResult(NamedTuple):
    """One IK solve: the joint angles, whether the pose was reached, the residual (log6 norm)."""

    q: np.ndarray
    converged: bool
    residual: float
    iterations: int


def rotation_from_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return np.array(pin.rpy.rpyToMatrix(roll, pitch, yaw))


def quaternion_from_rotation(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation matrix, w >= 0."""
    quat = pin.Quaternion(rotation)
    x, y, z, w = quat.x, quat.y, quat.z, quat.w
    if w < 0.0:
        x, y, z, w = -x, -y, -z, -w
    return (x, y, z, w)


def _spd_solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """x of a x = b for a symmetric positive definite 6x6 a (LAPACK dposv: a fraction of
    ``numpy.linalg.solve``'s per-call cost on small systems)."""
    _, x, info = dposv(a, b)
    if info != 0:
        msg = f"J J^T + lambda^2 I is not positive definite (LAPACK info {info}): raise ik.damping"
        raise np.linalg.LinAlgError(msg)
    return x


class Arm6Kinematics:
    """Forward and inverse kinematics of the tool frame (base frame: z up, joint-1 axis)."""

    def __init__(self, description: Arm6Description) -> None:
        self.model = build_model(description)
        self.data = self.model.createData()
        self.tool = self.model.getFrameId(TOOL_FRAME)
        self._damping_matrices: dict[float, np.ndarray] = {}

    def tool_pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(position (3,), rotation (3, 3)) of the tool frame in the base frame."""
        pin.framesForwardKinematics(self.model, self.data, q)
        pose = self.data.oMf[self.tool]
        return np.array(pose.translation), np.array(pose.rotation)

    def solve(self, position: np.ndarray, rotation: np.ndarray, seed: np.ndarray, *, lower: np.ndarray,
              upper: np.ndarray, damping: float, tolerance: float, max_iterations: int) -> IKResult:
        """Damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 e, e = log6(T(q)^-1 T_d) (LOCAL),
        q wrapped to [-pi, pi) and clipped to [lower, upper] after each iteration."""
        model, data, tool = self.model, self.data, self.tool
        target = pin.SE3(rotation, position)
        q = np.array(seed, dtype=float)
        damping2 = self._damping_matrix(damping)
        residual = math.inf
        for iteration in range(max_iterations + 1):
            pin.framesForwardKinematics(model, data, q)
            error = pin.log6(data.oMf[tool].actInv(target)).vector
            residual = math.sqrt(error.dot(error))       # numpy.linalg.norm's own formula for a vector
            if residual < tolerance:
                return IKResult(q, True, residual, iteration)
            if iteration == max_iterations:
                break
            jac = pin.computeFrameJacobian(model, data, q, tool, _LOCAL)
            q = q + jac.T @ _spd_solve(jac @ jac.T + damping2, error)
            q = (q + math.pi) % (2.0 * math.pi) - math.pi
            np.minimum(np.maximum(q, lower, out=q), upper, out=q)     # numpy.clip, without its wrapper
        return IKResult(q, False, residual, max_iterations)

    def _damping_matrix(self, damping: float) -> np.ndarray:
        """lambda^2 I (6x6), made once per damping value (read-only: callers add it, never write it)."""
        matrix = self._damping_matrices.get(damping)
        if matrix is None:
            matrix = damping * damping * np.eye(6)
            matrix.flags.writeable = False
            self._damping_matrices[damping] = matrix
        return matrix

    def rates(self, q: np.ndarray, linear_velocity: np.ndarray, angular_velocity: np.ndarray,
              linear_acceleration: np.ndarray, angular_acceleration: np.ndarray,
              damping: float) -> tuple[np.ndarray, np.ndarray]:
        """(qdot, qddot) giving the tool twist and acceleration (world-aligned, at the tool origin):
        qdot = J^+ V, qddot = J^+ (A - Jdot qdot), J^+ the damped pseudo-inverse."""
        model, data = self.model, self.data
        damping2 = self._damping_matrix(damping)
        pin.computeJointJacobians(model, data, q)
        jac = pin.getFrameJacobian(model, data, self.tool, _LWA)
        solve = _spd_solve(jac @ jac.T + damping2, np.concatenate((linear_velocity, angular_velocity)))
        qdot = jac.T @ solve
        pin.computeJointJacobiansTimeVariation(model, data, q, qdot)
        djac = pin.getFrameJacobianTimeVariation(model, data, self.tool, _LWA)
        rhs = np.concatenate((linear_acceleration, angular_acceleration)) - djac @ qdot
        qddot = jac.T @ _spd_solve(jac @ jac.T + damping2, rhs)
        return qdot, qddot
