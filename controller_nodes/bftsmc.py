"""NDO-based backstepping finite-time SMC of seed 004, eq. (25)-(31): methods ``ndob_bftsmc`` and ``bftsmc``.

``bftsmc`` is the same law without the disturbance estimate (tau_hat_d = 0).  Written for any fully actuated
vehicle (n DOF, full M; :mod:`controller_nodes.tracking`): every gain vector has one entry per DOF.

e2_dot is not measured (no accelerometer, as for the NDO): under eq. (30) e2_dot = tau_s + G
(tau_d - tau_hat_d), so the law takes s2 = tau_s and leaves the estimation error as the G tau~_d
term of eq. (32).  tau_s of eq. (31) and the integral of eq. (29) are advanced by forward Euler
between stamps.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from controller_nodes.models import DOFS5, Vector, per_dof
from controller_nodes.tracking import (
    TrackingConfig,
    TrackingLaw,
    TrackingSample,
    inverse_dynamics,
    tracking_error,
    virtual_input,
)
from marine_msgs_py.mathutils import sign
from marine_msgs_py.parameters import ParameterSpec, check_entries, check_positive, vector_parameter

__all__ = ["BFTSMCGains", "BFTSMCLaw", "BFTSMC_PARAMETERS", "bftsmc_parameters"]


def bftsmc_parameters(dofs: Sequence[str]) -> tuple[ParameterSpec, ...]:
    """The ``bftsmc.*`` parameters for a vehicle of DOFs ``dofs``: one value per DOF (or one for all), the seed 004
    section 4 gains by default (kappa_eta 2 on the translations, 1.1 on the angles)."""
    n = len(dofs)
    return (
        ParameterSpec("bftsmc.kappa_eta", per_dof(dofs, 2.0, 1.1), "kappa_eta of eq. (26) (m/s, rad/s)"),
        ParameterSpec("bftsmc.mu_eta", 0.05, "mu_eta of eq. (26) (m, rad)"),
        ParameterSpec("bftsmc.lambda", [3.0] * n, "lambda of eq. (29) (1/s)"),
        ParameterSpec("bftsmc.gamma", [30.0] * n, "gamma of eq. (29) (1/s)"),
        ParameterSpec("bftsmc.rho", [5.0] * n, "rho of eq. (31) (m/s^3, rad/s^3)"),
        ParameterSpec("bftsmc.k", [30.0] * n, "K of eq. (31) (1/s)"),
    )


#: The parameters of the 5-DOF vehicles (rov5).
BFTSMC_PARAMETERS: tuple[ParameterSpec, ...] = bftsmc_parameters(DOFS5)


@dataclass(frozen=True)
class BFTSMCGains:
    """Gains of eq. (26)-(31) (seed 004 section 4 defaults), one entry per DOF; every diagonal must be positive
    definite."""

    kappa_eta: Vector
    mu_eta: float
    lam: Vector
    gamma: Vector
    rho: Vector
    k: Vector

    PARAMETERS = BFTSMC_PARAMETERS

    def __post_init__(self) -> None:
        """Every gain positive, every vector of one length (however the gains are built)."""
        for field, name in _FIELDS:
            check_entries(name, getattr(self, field), self.size, "> 0")
        check_positive("bftsmc.mu_eta", self.mu_eta)

    @property
    def size(self) -> int:
        """Entries per gain vector (the DOF count)."""
        return len(self.kappa_eta)

    @staticmethod
    def parameters(dofs: Sequence[str]) -> tuple[ParameterSpec, ...]:
        """The parameters for a vehicle of DOFs ``dofs`` (:func:`bftsmc_parameters`)."""
        return bftsmc_parameters(dofs)

    @classmethod
    def from_resolved(cls, p: Mapping[str, Any], dofs: Sequence[str]) -> BFTSMCGains:
        """From resolved ``bftsmc.*`` parameters for a vehicle of DOFs ``dofs`` (lengths checked here, naming the
        DOFs; the rules in ``__post_init__``)."""
        vectors = {field: vector_parameter(p, name, tuple(dofs)) for field, name in _FIELDS}
        return cls(mu_eta=p["bftsmc.mu_eta"], **vectors)


#: (field, parameter) of the gain vectors.
_FIELDS = (("kappa_eta", "bftsmc.kappa_eta"), ("lam", "bftsmc.lambda"), ("gamma", "bftsmc.gamma"),
           ("rho", "bftsmc.rho"), ("k", "bftsmc.k"))


class BFTSMCLaw(TrackingLaw):
    """Eq. (26)-(31) with states tau_s and the integral of (s2 + lambda s1); ``surface`` is sigma of eq. (29)."""

    STATE = ("tau_s", "integral", "_rates")

    def __init__(self, config: TrackingConfig) -> None:
        super().__init__(config)
        self.gains: BFTSMCGains = config.gains
        self.tau_s: list[float] = [0.0] * self.n
        self.integral: list[float] = [0.0] * self.n
        self._rates: tuple[tuple[float, float], ...] | None = None

    @property
    def uses_estimate(self) -> bool:
        """True for ``ndob_bftsmc`` (tau = ... - tau_hat_d, eq. (30)); ``bftsmc`` ignores the estimate."""
        return self.config.method == "ndob_bftsmc"

    def compute(self, sample: TrackingSample) -> tuple[Vector, Vector]:
        """Advance tau_s and the integral over ``sample.h`` (not on the first sample); tau of eq. (30)."""
        g = self.gains
        h = sample.h
        if h is not None and self._rates is not None:
            for i, (d_int, d_tau) in enumerate(self._rates):
                self.integral[i] += h * d_int
                self.tau_s[i] += h * d_tau
        eta, nu = sample.eta, sample.nu
        e1, e1_dot, eta_dot = tracking_error(self.model, eta, nu, sample.eta_r, sample.eta_r_dot)
        mu = g.mu_eta
        th = [math.tanh(e / mu) for e in e1]
        n = self.n
        phi = [g.kappa_eta[i] * th[i] for i in range(n)]
        phi_dot = [g.kappa_eta[i] / mu * (1.0 - th[i] * th[i]) * e1_dot[i] for i in range(n)]   # eq. (28)
        alpha, alpha_dot = virtual_input(self.model, eta, eta_dot, sample.eta_r_dot, sample.eta_r_ddot, phi, phi_dot)
        rates = []
        sigma = []
        for i in range(n):
            s1 = nu[i] - alpha[i]                                   # e2 = nu - alpha
            s2 = self.tau_s[i]                                      # e2_dot under eq. (30)
            inner = s2 + g.lam[i] * s1
            sig = inner + g.gamma[i] * self.integral[i]             # eq. (29)
            d_tau = -g.lam[i] * s2 - g.rho[i] * sign(sig) - g.gamma[i] * inner - g.k[i] * sig   # eq. (31)
            rates.append((inner, d_tau))
            sigma.append(sig)
        self._rates = tuple(rates)
        tau = inverse_dynamics(self.model, eta, nu, alpha_dot, self.tau_s)
        if self.uses_estimate:
            est = sample.disturbance_estimate
            tau = tuple([tau[i] - est[i] for i in range(n)])
        return tau, tuple(sigma)

