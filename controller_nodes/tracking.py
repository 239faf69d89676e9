"""Pieces shared by the seed 004 tracking laws (one home each), and the base class of those laws.

Written for any fully actuated vehicle (:class:`~controller_nodes.models.FullyActuatedModel`, n =
len(model.dofs) DOF, a full symmetric M); seed 004 states them for n = 5 with a diagonal M.

* :func:`tracking_error` (eq. (25)), :func:`virtual_input` (eq. (26) and its analytic derivative,
  eq. (28) plus the d(J^-1)/dt term), :func:`linear_virtual_input` (phi = Lambda e1, the surface of
  the SMC and AFSMC baselines) and :func:`inverse_dynamics` (G^-1(-F + alpha_dot + v) of eq. (30)).
  The paper writes alpha = J^T(...); J of eq. (2) is not orthogonal (the 1/cos(theta) yaw entry),
  so J^-1 is used (marine_vehicles/rov5/README.md, deviations).
* :class:`TrackingConfig`: what every law is built from (vehicle model, method, wrench limits and
  the gains of that method); every law's ``step`` returns a
  :class:`TrackingOutput`.
* :class:`TrackingLaw`: the checked step every law shares (NaN/Inf, sizes, pitch singularity,
  stamp order, wrench limits, a new state that would not be finite); a law implements
  :meth:`TrackingLaw.compute` only and names the states it advances (:attr:`TrackingLaw.STATE`).

No rclpy here.
"""

from __future__ import annotations

import abc
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from controller_nodes.models import FullyActuatedModel, Vector, angle_mask, pitch_index
from marine_msgs_py.component import Checkpoint
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import finite_vector, ssa
from marine_msgs_py.stamps import StampOrder

__all__ = [
    "TrackingConfig", "TrackingLaw", "TrackingOutput", "TrackingSample", "inverse_dynamics", "linear_virtual_input",
    "tracking_error", "virtual_input",
]


class TrackingOutput(NamedTuple):
    """One control step of a tracking law."""

    stamp_ns: int
    wrench: Vector     # body wrench, one entry per DOF ((X, Y, Z, M, N) FRD for rov5), clipped to max_wrench
    surface: Vector    # the law's sliding variable: sigma of eq. (29) (BFTSMC), s = nu - alpha (SMC, AFSMC)


def tracking_error(
    model: FullyActuatedModel, eta: Sequence[float], nu: Sequence[float], eta_r: Sequence[float],
    eta_r_dot: Sequence[float],
) -> tuple[Vector, Vector, Vector]:
    """(e1, e1_dot, eta_dot) of eq. (25): e1 = eta - eta_r (angles wrapped by ``ssa``), e1_dot = J nu - eta_r_dot."""
    eta_dot = model.kinematics(eta, nu)
    wrapped = angle_mask(model.dofs)
    e1 = tuple([ssa(eta[i] - eta_r[i]) if wrapped[i] else eta[i] - eta_r[i] for i in range(len(wrapped))])
    e1_dot = tuple([eta_dot[i] - eta_r_dot[i] for i in range(len(wrapped))])
    return e1, e1_dot, eta_dot


def virtual_input(
    model: FullyActuatedModel,
    eta: Sequence[float],
    eta_dot: Sequence[float],
    eta_r_dot: Sequence[float],
    eta_r_ddot: Sequence[float],
    phi: Sequence[float],
    phi_dot: Sequence[float],
) -> tuple[Vector, Vector]:
    """(alpha, alpha_dot) of eq. (26): alpha = J^-1 (eta_r_dot - phi), its derivative analytic.

    alpha_dot = d(J^-1)/dt (eta_r_dot - phi) + J^-1 (eta_r_ddot - phi_dot), with the attitude rates of
    eta_dot = J nu (measured velocities; no acceleration needed).
    """
    n = len(phi)
    w = tuple([eta_r_dot[i] - phi[i] for i in range(n)])
    wd = tuple([eta_r_ddot[i] - phi_dot[i] for i in range(n)])
    alpha = model.body_from_world(eta, w)
    a1 = model.body_from_world_rate(eta, eta_dot, w)
    a2 = model.body_from_world(eta, wd)
    return alpha, tuple([a1[i] + a2[i] for i in range(n)])


def inverse_dynamics(
    model: FullyActuatedModel, eta: Sequence[float], nu: Sequence[float], alpha_dot: Sequence[float], v: Sequence[float]
) -> Vector:
    """G^-1 (-F + alpha_dot + v) = M (alpha_dot + v) + C0 nu + D0 nu + g0 (first part of eq. (30))."""
    n = model.n_vector(eta, nu)
    m = model.inertia_times([alpha_dot[i] + v[i] for i in range(len(n))])
    return tuple([m[i] + n[i] for i in range(len(n))])


class TrackingSample(NamedTuple):
    """The checked inputs of one step (n-vectors); ``h`` is the time since the previous step (None on the first)."""

    h: float | None
    eta: Vector
    nu: Vector
    eta_r: Vector
    eta_r_dot: Vector
    eta_r_ddot: Vector
    disturbance_estimate: Vector


def linear_virtual_input(model: FullyActuatedModel, sample: TrackingSample,
                         lam: Sequence[float]) -> tuple[Vector, Vector]:
    """(s = nu - alpha, alpha_dot) with phi = Lambda e1: the surface s = J^-1 (e1_dot + Lambda e1)."""
    eta, nu = sample.eta, sample.nu
    e1, e1_dot, eta_dot = tracking_error(model, eta, nu, sample.eta_r, sample.eta_r_dot)
    n = len(e1)
    phi = [lam[i] * e1[i] for i in range(n)]
    phi_dot = [lam[i] * e1_dot[i] for i in range(n)]
    alpha, alpha_dot = virtual_input(model, eta, eta_dot, sample.eta_r_dot, sample.eta_r_ddot, phi, phi_dot)
    return tuple([nu[i] - alpha[i] for i in range(n)]), alpha_dot


@dataclass(frozen=True)
class TrackingConfig:
    """Validated controller parameters: vehicle model, method, wrench limits (inf = none) and that method's gains.

    Built by :func:`controller_nodes.tracking_laws.controller_config` from a flat parameter mapping and the model;
    every vector has one entry per DOF of the model (``gains.size``).
    """

    model: FullyActuatedModel
    method: str
    max_wrench: Vector
    gains: Any

    def __post_init__(self) -> None:
        n = len(self.model.dofs)
        if len(self.max_wrench) != n or any(not x > 0.0 for x in self.max_wrench):
            msg = (f"max_wrench = {self.max_wrench} breaks the rule: {n} limits > 0 (inf = none), one per DOF "
                   f"({' '.join(self.model.dofs)})")
            raise ParameterError(msg)
        size = getattr(self.gains, "size", n)
        if size != n:
            msg = (f"the {self.method} gains have {size} entries per vector, the vehicle {n} DOF "
                   f"({' '.join(self.model.dofs)})")
            raise ParameterError(msg)

    @property
    def dofs(self) -> tuple[str, ...]:
        """The model's DOF names."""
        return tuple(self.model.dofs)


class TrackingLaw(abc.ABC):
    """A seed 004 tracking law: one :meth:`step` per odometry sample."""

    #: The attributes :meth:`compute` advances in place (put back when the step is refused).
    STATE: tuple[str, ...] = ()

    def __init__(self, config: TrackingConfig) -> None:
        self.config = config
        self.model = config.model
        self.n = len(config.dofs)
        self._zero: Vector = (0.0,) * self.n
        self._pitch = pitch_index(config.dofs)
        self._stamps = StampOrder("controller")
        self.surface: Vector = self._zero

    @property
    def uses_estimate(self) -> bool:
        """True if the law subtracts the NDO estimate ``disturbance_estimate``."""
        return False

    def step(
        self,
        stamp_ns: int,
        *,
        eta: Sequence[float],
        nu: Sequence[float],
        eta_r: Sequence[float],
        eta_r_dot: Sequence[float],
        eta_r_ddot: Sequence[float],
        disturbance_estimate: Sequence[float] | None = None,
    ) -> TrackingOutput:
        """Body wrench (one entry per DOF; (X, Y, Z, M, N) for rov5) for the sample at ``stamp_ns``.

        Every vector has one entry per DOF; ``disturbance_estimate`` None is zero.  Raises MessageRejected
        (and changes nothing) on NaN/Inf, wrong sizes, a pitch at the singularity of J, a stamp that is
        not after the previous one or a finite sample so far outside any motion that the wrench or the law's
        state would not be finite.
        """
        h = self._stamps.check(stamp_ns)
        n = self.n
        eta = finite_vector("eta", eta, n)
        k = self._pitch
        if k is not None and abs(eta[k]) >= 0.5 * math.pi - 1e-3:
            msg = f"pitch {eta[k]} rad is at the singularity of J (|theta| must be < pi/2)"
            raise MessageRejected(msg)
        estimate = self._zero if disturbance_estimate is None else disturbance_estimate
        sample = TrackingSample(
            h, eta, finite_vector("nu", nu, n), finite_vector("eta_r", eta_r, n),
            finite_vector("eta_r_dot", eta_r_dot, n), finite_vector("eta_r_ddot", eta_r_ddot, n),
            finite_vector("disturbance_estimate", estimate, n),
        )
        checkpoint = Checkpoint(self, self.STATE)
        tau, surface = self.compute(sample)
        checkpoint.keep_if_finite(f"controller wrench or state at {stamp_ns} ns", tau, surface)
        self._stamps.accept(stamp_ns)
        self.surface = surface
        lim = self.config.max_wrench
        wrench = tuple([min(max(tau[i], -lim[i]), lim[i]) for i in range(n)])
        return TrackingOutput(stamp_ns, wrench, surface)

    @abc.abstractmethod
    def compute(self, sample: TrackingSample) -> tuple[Vector, Vector]:
        """(tau before the limits, surface) for the checked ``sample``; advances the law's states over ``sample.h``."""
