"""The model interfaces the laws and observers of this package are written against.

A law stated for a class of vehicles takes the vehicle's model as an object with these methods; the
vehicle's roles (``marine_vehicles/<name>/roles.py``) build the model from its description and hand it
to the law and to the observer, so both use the same one.  Nothing here knows a particular vehicle.

* :class:`FullyActuatedModel`: any fully actuated vehicle of n DOF, M nu_dot + N(eta, nu) = tau with a
  full symmetric positive definite M (the vector form of the 6-DOF equations of motion of [F]; seed 004
  eq. (1)-(8) for n = 5); the seed 004 laws and NDO (``tracking*.py``, ``bftsmc.py``, ``afsmc.py``,
  ``ndo.py``) and the PID baseline (``pid_feedforward.py``) use only its methods.
* :class:`DiagonalModel5`: the 5-DOF diagonal-inertia interface the seed 001 laws read (``pntsmc.py``).
* The DOF helpers every law and observer of the fully actuated family shares (one home each): which
  DOFs are angles (:func:`angle_mask`), where the pitch singularity of an Euler-angle J is
  (:func:`pitch_index`), per-DOF defaults of the gain vectors (:func:`per_dof`), M as a matrix from
  ``inertia_times`` (:func:`inertia_matrix`) and the names of the wrench components (:func:`wrench_names`).

No rclpy here.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from typing import Protocol

from marine_msgs_py.state5 import STATE_NAMES, Vector5

__all__ = [
    "ANGLE_DOFS", "DOFS5", "DiagonalModel5", "FullyActuatedModel", "Vector", "angle_mask", "inertia_matrix",
    "per_dof", "pitch_index", "wrench_names",
]

#: An n-vector (eta, nu, a wrench, a gain per DOF) as a tuple of floats.
Vector = tuple[float, ...]

#: The DOF names that are Euler angles (roll, pitch, yaw, rad): their errors are wrapped by ``ssa``.
ANGLE_DOFS: tuple[str, ...] = ("phi", "theta", "psi")

#: The DOFs of the 5-DOF vehicles of seed 001, 002 and 004: eta = [x, y, z, theta, psi] (docs/CONVENTIONS.md).
DOFS5: tuple[str, ...] = STATE_NAMES[:5]

#: SNAME's name of the force or moment along each DOF (docs/CONVENTIONS.md).
WRENCH_OF_DOF: dict[str, str] = {"x": "X", "y": "Y", "z": "Z", "phi": "K", "theta": "M", "psi": "N"}


def wrench_names(dofs: Sequence[str]) -> tuple[str, ...]:
    """The wrench components (X, Y, Z, K, M, N) that go with the DOFs ``dofs`` (eta's names)."""
    return tuple(WRENCH_OF_DOF[d] for d in dofs)


class FullyActuatedModel(Protocol):
    """A fully actuated vehicle of n = len(dofs) DOF: M nu_dot + C(nu) nu + D(nu) nu + g(eta) = tau,
    eta_dot = J(eta) nu (seed 004 eq. (1)-(8) for eta = [x, y, z, theta, psi]; [F]'s vector form for
    eta = [x, y, z, phi, theta, psi] Euler ZYX, nu = [u, v, w, p, q, r]).  M is symmetric positive definite,
    not necessarily diagonal; every vector is a tuple of n floats in the order of ``dofs`` (eta) and of the
    body axes that go with them (nu, tau)."""

    @property
    def dofs(self) -> tuple[str, ...]:
        """Names of the components of eta, e.g. ("x", "y", "z", "theta", "psi"); angles are named as in
        :data:`ANGLE_DOFS`."""

    def inertia_times(self, v: Sequence[float]) -> Vector:
        """M v (M including added mass)."""

    def inverse_inertia_times(self, v: Sequence[float]) -> Vector:
        """M^-1 v."""

    def n_vector(self, eta: Sequence[float], nu: Sequence[float]) -> Vector:
        """N(eta, nu) = C(nu) nu + D(nu) nu + g(eta) (seed 004 eq. (13)); N(eta, 0) = g(eta)."""

    def drift(self, eta: Sequence[float], nu: Sequence[float]) -> Vector:
        """F = -M^-1 N(eta, nu) (seed 004 eq. (9b))."""

    def kinematics(self, eta: Sequence[float], nu: Sequence[float]) -> Vector:
        """eta_dot = J(eta) nu (seed 004 eq. (1a))."""

    def body_from_world(self, eta: Sequence[float], vec: Sequence[float]) -> Vector:
        """J(eta)^-1 vec."""

    def body_from_world_rate(self, eta: Sequence[float], eta_dot: Sequence[float], vec: Sequence[float]) -> Vector:
        """(d/dt J(eta)^-1) vec at the attitude rates of ``eta_dot``."""


class DiagonalModel5(Protocol):
    """A 5-DOF vehicle with a diagonal inertia, eta = [x, y, z, theta, psi] (NED), nu = [u, v, w, q, r] (FRD)
    (seed 001 eq. (8)-(9)): what the seed 001 laws read of the nominal model."""

    @property
    def inertia(self) -> Vector5:
        """Diagonal of M (kg, kg m^2)."""

    @property
    def inverse_inertia(self) -> Vector5:
        """Diagonal of M^-1."""

    def drift(self, eta: Sequence[float], nu: Sequence[float]) -> Vector5:
        """F = -M^-1 (C nu + D nu + g)."""


@lru_cache(maxsize=64)
def angle_mask(dofs: tuple[str, ...]) -> tuple[bool, ...]:
    """True for the DOFs that are angles (:data:`ANGLE_DOFS`): their tracking errors are wrapped to [-pi, pi)."""
    return tuple(d in ANGLE_DOFS for d in dofs)


@lru_cache(maxsize=64)
def pitch_index(dofs: tuple[str, ...]) -> int | None:
    """Index of the pitch angle theta in eta (where an Euler-angle J(eta) is singular at +-pi/2), None if the
    vehicle has no pitch DOF (a planar vehicle)."""
    return dofs.index("theta") if "theta" in dofs else None


def per_dof(dofs: Sequence[str], linear: float, angular: float) -> list[float]:
    """A gain vector's default: ``linear`` on the translations, ``angular`` on the angles (the seed 004
    defaults (2, 2, 2, 1.1, 1.1) are ``per_dof(DOFS5, 2.0, 1.1)``)."""
    return [angular if d in ANGLE_DOFS else linear for d in dofs]


def inertia_matrix(model: FullyActuatedModel) -> tuple[Vector, ...]:
    """M as rows, from ``inertia_times`` of the unit vectors (column j = M e_j): exact, for a diagonal M
    m_i * 1.0 = m_i and exact zeros off the diagonal."""
    n = len(model.dofs)
    columns = [model.inertia_times([1.0 if k == j else 0.0 for k in range(n)]) for j in range(n)]
    return tuple(tuple(columns[j][i] for j in range(n)) for i in range(n))
