"""Tracking laws of seed 004 for the fully actuated 5-DOF vehicle, selectable by ``method``.

* ``ndob_bftsmc``: NDO-based backstepping finite-time SMC, eq. (25)-(31).
* ``bftsmc``: the same law without the disturbance estimate (tau_hat_d = 0).
* ``smc``: conventional first-order SMC on the backstepping error e2 with a linear virtual input.
* ``afsmc``: adaptive fuzzy SMC: the switching term is a fuzzy system whose rule base and membership
  functions are data (parameters ``afsmc.*``) and whose rule consequents adapt online.

Shared pieces (one home each): :func:`tracking_error` (eq. (25)), :func:`virtual_input` (eq. (26)
and its analytic derivative, eq. (28) plus the d(J^-1)/dt term) and :func:`inverse_dynamics`
(G^-1(-F + alpha_dot + v) of eq. (30)).  The paper writes alpha = J^T(...); J of eq. (2) is not
orthogonal (the 1/cos(theta) yaw entry), so J^-1 is used (SPEC 8.2).

e2_dot is not measured (no accelerometer, as for the NDO): under eq. (30) e2_dot = tau_s + G
(tau_d - tau_hat_d), so the law takes s2 = tau_s and leaves the estimation error as the G tau~_d
term of eq. (32).  tau_s of eq. (31) and the integral of eq. (29) are advanced by forward Euler
between stamps.  No rclpy here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

from controller_nodes.rov5_common import StampClock, finite_vector, positive_vector, vector5
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import ssa
from marine_msgs_py.parameters import ParameterSpec, check_positive, resolve_parameters, vehicle_file_parameter
from marine_vehicles.rov5.model import ROV5Description, ROV5Model, Vector5, load_rov5_description

__all__ = [
    "AFSMCGains", "AFSMCLaw", "BFTSMCGains", "BFTSMCLaw", "CONTROLLER_PARAMETERS", "FuzzyRuleBase",
    "METHODS", "ROV5Controller", "ROV5ControllerConfig", "SMCGains", "SMCLaw", "inverse_dynamics",
    "sgn", "tracking_error", "virtual_input",
]

METHODS = ("ndob_bftsmc", "bftsmc", "smc", "afsmc")
_ZERO5: Vector5 = (0.0, 0.0, 0.0, 0.0, 0.0)


# --- shared pieces ------------------------------------------------------------------------------

def sgn(x: float) -> float:
    """Signum with sgn(0) = 0 (eq. (31))."""
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


def tracking_error(
    model: ROV5Model, eta: Sequence[float], nu: Sequence[float], eta_r: Sequence[float], eta_r_dot: Sequence[float]
) -> tuple[Vector5, Vector5, Vector5]:
    """(e1, e1_dot, eta_dot) of eq. (25): e1 = eta - eta_r (angles wrapped by ``ssa``), e1_dot = J nu - eta_r_dot."""
    eta_dot = model.kinematics(eta, nu)
    e1 = (eta[0] - eta_r[0], eta[1] - eta_r[1], eta[2] - eta_r[2], ssa(eta[3] - eta_r[3]), ssa(eta[4] - eta_r[4]))
    e1_dot = tuple(eta_dot[i] - eta_r_dot[i] for i in range(5))
    return e1, e1_dot, eta_dot  # type: ignore[return-value]


def virtual_input(
    model: ROV5Model,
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
    w = tuple(eta_r_dot[i] - phi[i] for i in range(5))
    wd = tuple(eta_r_ddot[i] - phi_dot[i] for i in range(5))
    alpha = model.body_from_world(eta, w)
    a1 = model.body_from_world_rate(eta, eta_dot, w)
    a2 = model.body_from_world(eta, wd)
    return alpha, tuple(a1[i] + a2[i] for i in range(5))  # type: ignore[return-value]


def inverse_dynamics(
    model: ROV5Model, eta: Sequence[float], nu: Sequence[float], alpha_dot: Sequence[float], v: Sequence[float]
) -> Vector5:
    """G^-1 (-F + alpha_dot + v) = M (alpha_dot + v) + C0 nu + D0 nu + g0 (first part of eq. (30))."""
    n = model.n_vector(eta, nu)
    m = model.inertia
    return tuple(m[i] * (alpha_dot[i] + v[i]) + n[i] for i in range(5))  # type: ignore[return-value]


# --- NDOB-BFTSMC / BFTSMC -------------------------------------------------------------------------

def _law_specs(prefix: str, specs: Sequence[tuple[str, Any, str]]) -> tuple[ParameterSpec, ...]:
    return tuple(ParameterSpec(prefix + name, default, text) for name, default, text in specs)


BFTSMC_PARAMETERS = _law_specs("bftsmc.", (
    ("kappa_eta", [2.0, 2.0, 2.0, 1.1, 1.1], "kappa_eta of eq. (26) (m/s, rad/s)"),
    ("mu_eta", 0.05, "mu_eta of eq. (26) (m, rad)"),
    ("lambda", [3.0] * 5, "lambda of eq. (29) (1/s)"),
    ("gamma", [30.0] * 5, "gamma of eq. (29) (1/s)"),
    ("rho", [5.0] * 5, "rho of eq. (31) (m/s^3, rad/s^3)"),
    ("k", [30.0] * 5, "K of eq. (31) (1/s)"),
))


@dataclass(frozen=True)
class BFTSMCGains:
    """Gains of eq. (26)-(31) (seed 004 section 4 defaults); every diagonal must be positive definite."""

    kappa_eta: Vector5
    mu_eta: float
    lam: Vector5
    gamma: Vector5
    rho: Vector5
    k: Vector5

    @classmethod
    def from_resolved(cls, p: Mapping[str, Any]) -> "BFTSMCGains":
        """From resolved ``bftsmc.*`` parameters."""
        return cls(
            kappa_eta=positive_vector(p, "bftsmc.kappa_eta"),
            mu_eta=check_positive("bftsmc.mu_eta", p["bftsmc.mu_eta"]),
            lam=positive_vector(p, "bftsmc.lambda"),
            gamma=positive_vector(p, "bftsmc.gamma"),
            rho=positive_vector(p, "bftsmc.rho"),
            k=positive_vector(p, "bftsmc.k"),
        )


class BFTSMCLaw:
    """Eq. (26)-(31) with states tau_s and the integral of (s2 + lambda s1)."""

    def __init__(self, gains: BFTSMCGains, *, use_estimate: bool) -> None:
        self.gains = gains
        self.use_estimate = use_estimate
        self.tau_s: list[float] = [0.0] * 5
        self.integral: list[float] = [0.0] * 5
        self._rates: tuple[tuple[float, float], ...] | None = None
        self.sigma: Vector5 = _ZERO5

    def step(
        self,
        h: float | None,
        model: ROV5Model,
        eta: Sequence[float],
        nu: Sequence[float],
        ref: tuple[Sequence[float], Sequence[float], Sequence[float]],
        tau_hat_d: Sequence[float],
    ) -> Vector5:
        """Advance the law's states over ``h`` (None on the first sample) and return tau of eq. (30)."""
        g = self.gains
        if h is not None and self._rates is not None:
            for i, (d_int, d_tau) in enumerate(self._rates):
                self.integral[i] += h * d_int
                self.tau_s[i] += h * d_tau
        eta_r, eta_r_dot, eta_r_ddot = ref
        e1, e1_dot, eta_dot = tracking_error(model, eta, nu, eta_r, eta_r_dot)
        mu = g.mu_eta
        th = [math.tanh(e / mu) for e in e1]
        phi = [g.kappa_eta[i] * th[i] for i in range(5)]
        phi_dot = [g.kappa_eta[i] / mu * (1.0 - th[i] * th[i]) * e1_dot[i] for i in range(5)]   # eq. (28)
        alpha, alpha_dot = virtual_input(model, eta, eta_dot, eta_r_dot, eta_r_ddot, phi, phi_dot)
        rates = []
        sigma = []
        for i in range(5):
            s1 = nu[i] - alpha[i]                                   # e2 = nu - alpha
            s2 = self.tau_s[i]                                      # e2_dot under eq. (30)
            inner = s2 + g.lam[i] * s1
            sig = inner + g.gamma[i] * self.integral[i]             # eq. (29)
            d_tau = -g.lam[i] * s2 - g.rho[i] * sgn(sig) - g.gamma[i] * inner - g.k[i] * sig   # eq. (31)
            rates.append((inner, d_tau))
            sigma.append(sig)
        self._rates = tuple(rates)
        self.sigma = tuple(sigma)  # type: ignore[assignment]
        tau = inverse_dynamics(model, eta, nu, alpha_dot, self.tau_s)
        if self.use_estimate:
            return tuple(tau[i] - tau_hat_d[i] for i in range(5))  # type: ignore[return-value]
        return tau


# --- SMC ----------------------------------------------------------------------------------------

SMC_PARAMETERS = _law_specs("smc.", (
    ("lambda", [2.0, 2.0, 2.0, 1.1, 1.1], "slope Lambda of the linear virtual input alpha = J^-1 (eta_r_dot - Lambda e1) (1/s)"),
    ("k", [3.0] * 5, "proportional reaching gain on s = e2 (1/s)"),
    ("rho", [0.1] * 5, "switching gain (m/s^2, rad/s^2): above |M^-1 tau_d| on the reference"),
    ("boundary_layer", 0.0, "boundary-layer width of sat(s/phi) (m/s, rad/s); 0 = pure sgn"),
))


@dataclass(frozen=True)
class SMCGains:
    """Conventional SMC gains (seed 004 prints none; see docs/DEVIATIONS.md)."""

    lam: Vector5
    k: Vector5
    rho: Vector5
    boundary_layer: float

    @classmethod
    def from_resolved(cls, p: Mapping[str, Any]) -> "SMCGains":
        """From resolved ``smc.*`` parameters."""
        width = p["smc.boundary_layer"]
        if width < 0.0:
            msg = f"parameter 'smc.boundary_layer' = {width} breaks the rule boundary_layer >= 0"
            raise ParameterError(msg)
        return cls(positive_vector(p, "smc.lambda"), positive_vector(p, "smc.k"), positive_vector(p, "smc.rho"), width)


def _linear_virtual_input(
    model: ROV5Model, eta: Sequence[float], nu: Sequence[float],
    ref: tuple[Sequence[float], Sequence[float], Sequence[float]], lam: Sequence[float],
) -> tuple[Vector5, Vector5]:
    """(s = nu - alpha, alpha_dot) with phi = Lambda e1: the surface s = J^-1 (e1_dot + Lambda e1)."""
    eta_r, eta_r_dot, eta_r_ddot = ref
    e1, e1_dot, eta_dot = tracking_error(model, eta, nu, eta_r, eta_r_dot)
    phi = [lam[i] * e1[i] for i in range(5)]
    phi_dot = [lam[i] * e1_dot[i] for i in range(5)]
    alpha, alpha_dot = virtual_input(model, eta, eta_dot, eta_r_dot, eta_r_ddot, phi, phi_dot)
    return tuple(nu[i] - alpha[i] for i in range(5)), alpha_dot  # type: ignore[return-value]


class SMCLaw:
    """tau = G^-1 (-F + alpha_dot - K s - rho sgn(s)), s = nu - J^-1 (eta_r_dot - Lambda e1)."""

    def __init__(self, gains: SMCGains) -> None:
        self.gains = gains
        self.sigma: Vector5 = _ZERO5

    def step(self, h: float | None, model: ROV5Model, eta: Sequence[float], nu: Sequence[float],
             ref: tuple[Sequence[float], Sequence[float], Sequence[float]], tau_hat_d: Sequence[float]) -> Vector5:
        """tau for this sample (the law is static; ``h`` and ``tau_hat_d`` are unused)."""
        g = self.gains
        s, alpha_dot = _linear_virtual_input(model, eta, nu, ref, g.lam)
        width = g.boundary_layer
        if width > 0.0:
            switch = [max(-1.0, min(1.0, x / width)) for x in s]
        else:
            switch = [sgn(x) for x in s]
        v = [-g.k[i] * s[i] - g.rho[i] * switch[i] for i in range(5)]
        self.sigma = s
        return inverse_dynamics(model, eta, nu, alpha_dot, v)


# --- AFSMC --------------------------------------------------------------------------------------

AFSMC_PARAMETERS = _law_specs("afsmc.", (
    ("lambda", [2.0, 2.0, 2.0, 1.1, 1.1], "slope Lambda of the linear virtual input (1/s)"),
    ("k", [3.0] * 5, "proportional reaching gain on s = e2 (1/s)"),
    ("input_scale", [0.05] * 5, "s value (m/s, rad/s) that maps to the normalised input 1 of the fuzzy sets"),
    ("input_labels", ["NB", "NS", "ZE", "PS", "PB"], "fuzzy sets of the normalised s, one rule each"),
    ("input_centres", [-1.0, -0.5, 0.0, 0.5, 1.0], "Gaussian membership centres (normalised, increasing)"),
    ("input_widths", [0.25] * 5, "Gaussian membership standard deviations (normalised, > 0)"),
    ("rule_consequents", ["PB", "PS", "ZE", "NS", "NB"],
     "rule j: IF s is input_labels[j] THEN u_f is rule_consequents[j] (an output label)"),
    ("output_labels", ["NB", "NS", "ZE", "PS", "PB"], "output fuzzy singletons"),
    ("output_values", [-1.0, -0.5, 0.0, 0.5, 1.0], "singleton value of each output label, times rho"),
    ("rho", [0.1] * 5, "output scale of the fuzzy switching term (m/s^2, rad/s^2)"),
    ("adaptation_rate", [2.0] * 5, "Gamma of theta_dot = -Gamma (s xi(s) + leakage (theta - theta0)) (1/m)"),
    ("leakage", 0.1, "sigma-modification leakage toward the initial consequents (1/s); >= 0"),
))


@dataclass(frozen=True)
class FuzzyRuleBase:
    """Single-input rule base: Gaussian sets on s / input_scale, singleton consequents (data)."""

    labels: tuple[str, ...]
    centres: tuple[float, ...]
    widths: tuple[float, ...]
    consequents: tuple[float, ...]   # initial singleton of each rule, before the rho scale

    def basis(self, x: float) -> list[float]:
        """Normalised firing strengths xi_j(x) (fuzzy basis functions; they sum to 1)."""
        w = [math.exp(-0.5 * ((x - c) / s) ** 2) for c, s in zip(self.centres, self.widths)]
        total = sum(w)
        if total < 1e-300:   # far outside the grid: the outermost set fires alone
            w = [0.0] * len(w)
            w[0 if x < self.centres[0] else -1] = 1.0
            total = 1.0
        return [wi / total for wi in w]


@dataclass(frozen=True)
class AFSMCGains:
    """AFSMC gains and rule base (seed 004 prints neither; see docs/DEVIATIONS.md)."""

    lam: Vector5
    k: Vector5
    input_scale: Vector5
    rho: Vector5
    adaptation_rate: Vector5
    leakage: float
    rules: FuzzyRuleBase

    @classmethod
    def from_resolved(cls, p: Mapping[str, Any]) -> "AFSMCGains":
        """From resolved ``afsmc.*`` parameters; refuses an inconsistent rule base."""
        labels = tuple(p["afsmc.input_labels"])
        centres = tuple(p["afsmc.input_centres"])
        widths = tuple(p["afsmc.input_widths"])
        consequent_labels = tuple(p["afsmc.rule_consequents"])
        out_labels = tuple(p["afsmc.output_labels"])
        out_values = tuple(p["afsmc.output_values"])
        n = len(labels)
        if n < 2 or len(set(labels)) != n or len(centres) != n or len(widths) != n or len(consequent_labels) != n:
            msg = ("parameters 'afsmc.input_labels/input_centres/input_widths/rule_consequents' break the rule: "
                   f"at least 2 distinct labels and one centre, width and consequent each (got {n}, {len(centres)}, "
                   f"{len(widths)}, {len(consequent_labels)})")
            raise ParameterError(msg)
        if any(b <= a for a, b in zip(centres, centres[1:])):
            msg = f"parameter 'afsmc.input_centres' = {centres} breaks the rule: strictly increasing"
            raise ParameterError(msg)
        for j, w in enumerate(widths):
            check_positive(f"afsmc.input_widths[{j}]", w)
        if len(out_labels) != len(out_values) or len(set(out_labels)) != len(out_labels):
            msg = "parameters 'afsmc.output_labels/output_values' break the rule: distinct labels, one value each"
            raise ParameterError(msg)
        table = dict(zip(out_labels, out_values))
        unknown = [c for c in consequent_labels if c not in table]
        if unknown:
            msg = f"parameter 'afsmc.rule_consequents' names unknown output labels {unknown} (known {out_labels})"
            raise ParameterError(msg)
        leakage = p["afsmc.leakage"]
        if leakage < 0.0:
            msg = f"parameter 'afsmc.leakage' = {leakage} breaks the rule leakage >= 0"
            raise ParameterError(msg)
        return cls(
            lam=positive_vector(p, "afsmc.lambda"),
            k=positive_vector(p, "afsmc.k"),
            input_scale=positive_vector(p, "afsmc.input_scale"),
            rho=positive_vector(p, "afsmc.rho"),
            adaptation_rate=positive_vector(p, "afsmc.adaptation_rate"),
            leakage=leakage,
            rules=FuzzyRuleBase(labels, centres, widths, tuple(table[c] for c in consequent_labels)),
        )


class AFSMCLaw:
    """tau = G^-1 (-F + alpha_dot - K s + u_f), u_f,i = theta_i . xi(s_i / scale_i), consequents theta adapt."""

    def __init__(self, gains: AFSMCGains) -> None:
        self.gains = gains
        self.theta0 = tuple(tuple(g * c for c in gains.rules.consequents) for g in gains.rho)
        self.theta: list[list[float]] = [list(row) for row in self.theta0]
        self._rates: list[list[float]] | None = None
        self.sigma: Vector5 = _ZERO5

    def step(self, h: float | None, model: ROV5Model, eta: Sequence[float], nu: Sequence[float],
             ref: tuple[Sequence[float], Sequence[float], Sequence[float]], tau_hat_d: Sequence[float]) -> Vector5:
        """Advance the consequents over ``h`` (None on the first sample) and return tau."""
        g = self.gains
        if h is not None and self._rates is not None:
            for row, rate in zip(self.theta, self._rates):
                for j, d in enumerate(rate):
                    row[j] += h * d
        s, alpha_dot = _linear_virtual_input(model, eta, nu, ref, g.lam)
        v = []
        rates = []
        for i in range(5):
            xi = g.rules.basis(s[i] / g.input_scale[i])
            theta, theta0 = self.theta[i], self.theta0[i]
            u_f = sum(t * x for t, x in zip(theta, xi))
            v.append(-g.k[i] * s[i] + u_f)
            gam = g.adaptation_rate[i]
            rates.append([-gam * (s[i] * x + g.leakage * (t - t0)) for x, t, t0 in zip(xi, theta, theta0)])
        self._rates = rates
        self.sigma = s
        return inverse_dynamics(model, eta, nu, alpha_dot, v)


# --- the selectable controller ----------------------------------------------------------------------

CONTROLLER_PARAMETERS: tuple[ParameterSpec, ...] = (
    vehicle_file_parameter("rov5.yaml"),
    ParameterSpec("method", "ndob_bftsmc", f"tracking law, one of {', '.join(METHODS)}"),
    ParameterSpec("max_wrench", [0.0] * 5, "|X| |Y| |Z| |M| |N| limits of the demanded wrench (N, N m); 0 = none"),
    *BFTSMC_PARAMETERS,
    *SMC_PARAMETERS,
    *AFSMC_PARAMETERS,
)


@dataclass(frozen=True)
class ROV5ControllerConfig:
    """Validated controller parameters: the method and the gains of that method."""

    description: ROV5Description
    method: str
    max_wrench: Vector5
    gains: BFTSMCGains | SMCGains | AFSMCGains

    PARAMETERS = CONTROLLER_PARAMETERS

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> "ROV5ControllerConfig":
        """Build from a flat parameter mapping; only the selected method's gains are validated."""
        p = resolve_parameters(CONTROLLER_PARAMETERS, given)
        method = p["method"]
        if method not in METHODS:
            msg = f"parameter 'method' = {method!r} breaks the rule: one of {METHODS}"
            raise ParameterError(msg)
        limits = vector5(p, "max_wrench")
        if any(x < 0.0 for x in limits):
            msg = f"parameter 'max_wrench' = {limits} breaks the rule max_wrench >= 0 (0 = no limit)"
            raise ParameterError(msg)
        gains: BFTSMCGains | SMCGains | AFSMCGains
        if method in ("ndob_bftsmc", "bftsmc"):
            gains = BFTSMCGains.from_resolved(p)
        elif method == "smc":
            gains = SMCGains.from_resolved(p)
        else:
            gains = AFSMCGains.from_resolved(p)
        return cls(
            description=load_rov5_description(p["vehicle_file"] or None),
            method=method,
            max_wrench=tuple(math.inf if x == 0.0 else x for x in limits),  # type: ignore[arg-type]
            gains=gains,
        )


class ROV5Controller:
    """One :meth:`step` per odometry sample: checks the inputs, runs the selected law, clips the wrench."""

    def __init__(self, config: ROV5ControllerConfig) -> None:
        self.config = config
        self.model = ROV5Model(config.description)
        self._clock = StampClock()
        gains = config.gains
        self.law: BFTSMCLaw | SMCLaw | AFSMCLaw
        if isinstance(gains, BFTSMCGains):
            self.law = BFTSMCLaw(gains, use_estimate=config.method == "ndob_bftsmc")
        elif isinstance(gains, SMCGains):
            self.law = SMCLaw(gains)
        else:
            self.law = AFSMCLaw(gains)

    @property
    def uses_estimate(self) -> bool:
        """True if the law subtracts the NDO estimate (only ``ndob_bftsmc``)."""
        return self.config.method == "ndob_bftsmc"

    def step(
        self,
        stamp_ns: int,
        eta: Sequence[float],
        nu: Sequence[float],
        *,
        eta_r: Sequence[float],
        eta_r_dot: Sequence[float],
        eta_r_ddot: Sequence[float],
        disturbance_estimate: Sequence[float] = _ZERO5,
    ) -> Vector5:
        """Wrench (X, Y, Z, M, N) for the sample at ``stamp_ns``.

        Raises MessageRejected (and changes nothing) on NaN/Inf, wrong sizes or a stamp that is not
        after the previous one.
        """
        h = self._clock.check(stamp_ns)
        eta = finite_vector("eta", eta)
        if abs(eta[3]) >= 0.5 * math.pi - 1e-3:
            msg = f"pitch {eta[3]} rad is at the singularity of J (|theta| must be < pi/2)"
            raise MessageRejected(msg)
        nu = finite_vector("nu", nu)
        ref = (finite_vector("eta_r", eta_r), finite_vector("eta_r_dot", eta_r_dot),
               finite_vector("eta_r_ddot", eta_r_ddot))
        est = finite_vector("disturbance_estimate", disturbance_estimate)
        self._clock.accept(stamp_ns)
        tau = self.law.step(h, self.model, eta, nu, ref, est)
        lim = self.config.max_wrench
        return tuple(min(max(tau[i], -lim[i]), lim[i]) for i in range(5))  # type: ignore[return-value]
