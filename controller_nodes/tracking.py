"""Pieces shared by the seed 004 tracking laws (one home each), and the base class of those laws.

* :func:`tracking_error` (eq. (25)), :func:`virtual_input` (eq. (26) and its analytic derivative,
  eq. (28) plus the d(J^-1)/dt term), :func:`linear_virtual_input` (phi = Lambda e1, the surface of
  the SMC and AFSMC baselines) and :func:`inverse_dynamics` (G^-1(-F + alpha_dot + v) of eq. (30)).
  The paper writes alpha = J^T(...); J of eq. (2) is not orthogonal (the 1/cos(theta) yaw entry),
  so J^-1 is used (marine_vehicles/rov5/README.md, deviations).
* :class:`TrackingConfig`: what every law is built from (vehicle model, method, wrench limits and
  the gains of that method); every law's ``step`` returns a
  :class:`TrackingOutput`.
* :class:`TrackingLaw`: the checked step every law shares (NaN/Inf, sizes, pitch singularity,
  stamp order, wrench limits); a law implements :meth:`TrackingLaw.compute` only.

No rclpy here.
"""

from __future__ import annotations

import abc
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from controller_nodes.models import FullyActuatedModel
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import finite_vector, ssa
from marine_msgs_py.stamps import StampOrder
from marine_msgs_py.state5 import Vector5

__all__ = [
    "TrackingConfig", "TrackingLaw", "TrackingSample", "ZERO5", "inverse_dynamics", "linear_virtual_input",
    "tracking_error", "virtual_input",
]

ZERO5: Vector5 = (0.0, 0.0, 0.0, 0.0, 0.0)


class TrackingOutput(NamedTuple):
    """One control step of a tracking law."""

    stamp_ns: int
    wrench: Vector5    # (X, Y, Z, M, N) FRD, clipped to max_wrench
    surface: Vector5   # the law's sliding variable: sigma of eq. (29) (BFTSMC), s = nu - alpha (SMC, AFSMC)


def tracking_error(
    model: FullyActuatedModel, eta: Sequence[float], nu: Sequence[float], eta_r: Sequence[float],
    eta_r_dot: Sequence[float],
) -> tuple[Vector5, Vector5, Vector5]:
    """(e1, e1_dot, eta_dot) of eq. (25): e1 = eta - eta_r (angles wrapped by ``ssa``), e1_dot = J nu - eta_r_dot."""
    eta_dot = model.kinematics(eta, nu)
    e1 = (eta[0] - eta_r[0], eta[1] - eta_r[1], eta[2] - eta_r[2], ssa(eta[3] - eta_r[3]), ssa(eta[4] - eta_r[4]))
    e1_dot = tuple([eta_dot[i] - eta_r_dot[i] for i in range(5)])
    return e1, e1_dot, eta_dot  # type: ignore[return-value]


def virtual_input(
    model: FullyActuatedModel,
    eta: Sequence[float],
    eta_dot: Sequence[float],
    eta_r_dot: Sequence[float],
    eta_r_ddot: Sequence[float],
    phi: Sequence[float],
    phi_dot: Sequence[float],
) -> tuple[Vector5, Vector5]:
    """(alpha, alpha_dot) of eq. (26): alpha = J^-1 (eta_r_dot - phi), its derivative analytic.

    alpha_dot = d(J^-1)/dt (eta_r_dot - phi) + J^-1 (eta_r_ddot - phi_dot), with the attitude rates of
    eta_dot = J nu (measured velocities; no acceleration needed).
    """
    w = tuple([eta_r_dot[i] - phi[i] for i in range(5)])
    wd = tuple([eta_r_ddot[i] - phi_dot[i] for i in range(5)])
    alpha = model.body_from_world(eta, w)
    a1 = model.body_from_world_rate(eta, eta_dot, w)
    a2 = model.body_from_world(eta, wd)
    return alpha, tuple([a1[i] + a2[i] for i in range(5)])  # type: ignore[return-value]


def inverse_dynamics(
    model: FullyActuatedModel, eta: Sequence[float], nu: Sequence[float], alpha_dot: Sequence[float], v: Sequence[float]
) -> Vector5:
    """G^-1 (-F + alpha_dot + v) = M (alpha_dot + v) + C0 nu + D0 nu + g0 (first part of eq. (30))."""
    n = model.n_vector(eta, nu)
    m = model.inertia
    return tuple([m[i] * (alpha_dot[i] + v[i]) + n[i] for i in range(5)])  # type: ignore[return-value]


class TrackingSample(NamedTuple):
    """The checked inputs of one step; ``h`` is the time since the previous step (None on the first)."""

    h: float | None
    eta: Vector5
    nu: Vector5
    eta_r: Vector5
    eta_r_dot: Vector5
    eta_r_ddot: Vector5
    disturbance_estimate: Vector5


def linear_virtual_input(model: FullyActuatedModel, sample: TrackingSample,
                         lam: Sequence[float]) -> tuple[Vector5, Vector5]:
    """(s = nu - alpha, alpha_dot) with phi = Lambda e1: the surface s = J^-1 (e1_dot + Lambda e1)."""
    eta, nu = sample.eta, sample.nu
    e1, e1_dot, eta_dot = tracking_error(model, eta, nu, sample.eta_r, sample.eta_r_dot)
    phi = [lam[i] * e1[i] for i in range(5)]
    phi_dot = [lam[i] * e1_dot[i] for i in range(5)]
    alpha, alpha_dot = virtual_input(model, eta, eta_dot, sample.eta_r_dot, sample.eta_r_ddot, phi, phi_dot)
    return tuple([nu[i] - alpha[i] for i in range(5)]), alpha_dot  # type: ignore[return-value]


@dataclass(frozen=True)
class TrackingConfig:
    """Validated controller parameters: vehicle model, method, wrench limits (inf = none) and that method's gains.

    Built by :func:`controller_nodes.tracking_laws.controller_config` from a flat parameter mapping and the model.
    """

    model: FullyActuatedModel
    method: str
    max_wrench: Vector5
    gains: Any

    def __post_init__(self) -> None:
        if len(self.max_wrench) != 5 or any(not x > 0.0 for x in self.max_wrench):
            msg = f"max_wrench = {self.max_wrench} breaks the rule: five limits > 0 (inf = none)"
            raise ParameterError(msg)


class TrackingLaw(abc.ABC):
    """A seed 004 tracking law: one :meth:`step` per odometry sample."""

    def __init__(self, config: TrackingConfig) -> None:
        self.config = config
        self.model = config.model
        self._stamps = StampOrder("controller")
        self.surface: Vector5 = ZERO5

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
        disturbance_estimate: Sequence[float] = ZERO5,
    ) -> TrackingOutput:
        """Wrench (X, Y, Z, M, N) for the sample at ``stamp_ns``.

        Raises MessageRejected (and changes nothing) on NaN/Inf, wrong sizes or a stamp that is not
        after the previous one.
        """
        h = self._stamps.check(stamp_ns)
        eta = finite_vector("eta", eta, 5)
        if abs(eta[3]) >= 0.5 * math.pi - 1e-3:
            msg = f"pitch {eta[3]} rad is at the singularity of J (|theta| must be < pi/2)"
            raise MessageRejected(msg)
        sample = TrackingSample(
            h, eta, finite_vector("nu", nu, 5), finite_vector("eta_r", eta_r, 5),  # type: ignore[arg-type]
            finite_vector("eta_r_dot", eta_r_dot, 5), finite_vector("eta_r_ddot", eta_r_ddot, 5),  # type: ignore[arg-type]
            finite_vector("disturbance_estimate", disturbance_estimate, 5),  # type: ignore[arg-type]
        )
        self._stamps.accept(stamp_ns)
        tau, self.surface = self.compute(sample)
        lim = self.config.max_wrench
        wrench = tuple([min(max(tau[i], -lim[i]), lim[i]) for i in range(5)])
        return TrackingOutput(stamp_ns, wrench, self.surface)  # type: ignore[arg-type]

    @abc.abstractmethod
    def compute(self, sample: TrackingSample) -> tuple[Vector5, Vector5]:
        """(tau before the limits, surface) for the checked ``sample``; advances the law's states over ``sample.h``."""
