"""FT-PP-SMC-IS of seed 000 (fixed-time prescribed-performance SMC with input saturation), a joint-space
law on an injected nominal model (:class:`~controller_nodes.arm_models.JointSpaceModel`).  The paper lost
its equations; this is the reconstruction marine_vehicles/arm6/README.md writes out (eq. (10)-(16)),
with its numbers as the defaults.  Per joint, e = q - q_d (wrapped):

* PPF (paper's prescribed performance function): rho(t) = (rho0 - rho_inf)(1 - t/T)^kappa
  (1 + kappa t/T) + rho_inf for t < T, rho_inf after (zero slope at 0 and T for kappa >= 2);
  rho0 = max(|e(0)| / r0, rho_inf).  Leading side rho, overshoot side rho_inf + delta (rho - rho_inf),
  the leading side the one e(0) starts on (sign(e(0)), the paper's switching term).  Funnel:
  -b_L(t) < e < b_U(t).
* Unconstrained mapping with conservatism c: z = 1/2 [ln(1 + e / (c b_L)) - ln(1 - e / (c b_U))],
  e clipped to (1 - ``error_clip``) of c b first; z_dot = G e_dot + r(t, e), G = dz/de.
* BHP fixed-time surface s = z_dot + psi(z), psi = sig(alpha |z|^p + beta |z|^q)^k for |z| >= phi
  and the non-singular patch l1 z + l2 z|z| + l3 z^3 below phi (value, slope and curvature match).
* Reaching law s_dot = -k1 sig^r1(s) - k2 sig^r2(s) + k_zeta zeta; equivalent control on the
  nominal model tau_eq = M0 (qddot_d + e_ddot) + n0 with e_ddot from s_dot; robust term
  -D_bar tanh(s / (G0 phi_q)), G0 = G at e = 0.
* Sampled-loop safeguard (README eq. (15a), ours): per joint b = h G (M0^-1)_jj, what one period of a
  robust-torque change does to s; where b D_bar / (G0 phi_q) >= ``robust.implicit_above`` (2: the explicit
  sampled loop's stability limit) the robust term is evaluated implicitly (:func:`implicit_robust`), below
  it explicitly as above.
* Fixed-time anti-windup auxiliary system zeta_dot = -a1 sig^r1(zeta) - a2 sig^r2(zeta) - chi zeta
  + Delta_s, Delta_s = G0 M0^-1 (sat(tau) - tau), zeta clipped to +-``auxiliary.limit``;
  ``auxiliary.enabled: false`` removes it (zeta stays 0).

Discretisation: t from the first stamp, dt from consecutive stamps; zeta advances by one explicit
Euler step of dt with the Delta_s of the previous step before the current torque is computed.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from controller_nodes.arm_models import JointSpaceModel
from controller_nodes.joint_space_law import JointControlOutput, JointSpaceLaw, check_inputs, check_six
from marine_msgs_py.component import require_finite_state
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import sig, ssa
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters

__all__ = ["BHPSurface", "FTPPSMCConfig", "FTPPSMCIS", "FTPPSMC_PARAMETERS", "funnel", "implicit_robust", "mapping",
           "ppf", "ppf_shape"]

_P = "ftppsmc."
FTPPSMC_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec(_P + "ppf.rho_inf", [0.01] * 6, "rho_inf per joint (rad)"),
    ParameterSpec(_P + "ppf.settling_time", 2.0, "T of the PPF (s)", 1e-3, 1e4),
    ParameterSpec(_P + "ppf.kappa", 3.0, "kappa of the PPF (>= 2: zero slope at 0 and T)", 2.0, 20.0),
    ParameterSpec(_P + "ppf.delta", 0.1, "overshoot side = rho_inf + delta (rho - rho_inf)", 0.0, 1.0),
    ParameterSpec(_P + "ppf.initial_ratio", 0.63, "rho0 = |e(0)| / initial_ratio (at least rho_inf)", 1e-3, 1.0),
    ParameterSpec(_P + "ppf.conservatism", 0.9, "c: the mapping works inside c times the funnel", 1e-3, 1.0),
    ParameterSpec(_P + "error_clip", 1e-3, "e is clipped to (1 - error_clip) c b before the mapping", 1e-9, 0.5),
    ParameterSpec(_P + "surface.alpha", 4.0, "alpha of psi", 0.0, 1e4),
    ParameterSpec(_P + "surface.beta", 2.0, "beta of psi", 0.0, 1e4),
    ParameterSpec(_P + "surface.p", 0.75, "p of psi (k p < 1)", 1e-3, 10.0),
    ParameterSpec(_P + "surface.q", 2.0, "q of psi (k q > 1)", 1e-3, 10.0),
    ParameterSpec(_P + "surface.k", 0.8, "k of psi", 1e-3, 10.0),
    ParameterSpec(_P + "surface.phi", 0.05, "|z| below which the non-singular patch replaces psi", 1e-6, 10.0),
    ParameterSpec(_P + "reaching.k1", 6.0, "k1 of -k1 sig^r1(s)", 0.0, 1e5),
    ParameterSpec(_P + "reaching.r1", 0.6, "r1 in (0, 1)", 1e-3, 0.999),
    ParameterSpec(_P + "reaching.k2", 2.0, "k2 of -k2 sig^r2(s)", 0.0, 1e5),
    ParameterSpec(_P + "reaching.r2", 1.4, "r2 > 1", 1.001, 10.0),
    ParameterSpec(_P + "reaching.k_zeta", 2.0, "gain of + k_zeta zeta in the reaching law", 0.0, 1e5),
    ParameterSpec(_P + "robust.d_bar", [30.0, 40.0, 25.0, 8.0, 8.0, 4.0], "D_bar per joint (N m)"),
    ParameterSpec(_P + "robust.phi_q", [0.01, 0.01, 0.02, 0.08, 0.08, 0.08], "boundary layer phi_q per joint (rad/s)"),
    ParameterSpec(_P + "robust.implicit_above", 2.0,
                  "explicit loop gain h G (M0^-1)_jj D_bar / (G0 phi_q) from which the robust term is evaluated "
                  "implicitly (2: the explicit sampled loop's stability limit; 0: always)", 0.0, 1e9),
    ParameterSpec(_P + "auxiliary.enabled", True, "run the anti-windup auxiliary system (false: zeta = 0)"),
    ParameterSpec(_P + "auxiliary.k1", 5.0, "a1 of -a1 sig^r1(zeta)", 0.0, 1e5),
    ParameterSpec(_P + "auxiliary.r1", 0.6, "r1 in (0, 1)", 1e-3, 0.999),
    ParameterSpec(_P + "auxiliary.k2", 2.0, "a2 of -a2 sig^r2(zeta)", 0.0, 1e5),
    ParameterSpec(_P + "auxiliary.r2", 1.4, "r2 > 1", 1.001, 10.0),
    ParameterSpec(_P + "auxiliary.chi", 1.0, "chi of -chi zeta", 0.0, 1e5),
    ParameterSpec(_P + "auxiliary.limit", 20.0, "|zeta| clip", 1e-6, 1e6),
)


def ppf_shape(t: float, settling_time: float, kappa: float) -> tuple[float, float, float]:
    """(h, h', h'') of the PPF's joint-independent shape h(t) = (1 - t/T)^kappa (1 + kappa t/T)
    (0 from T on): rho = (rho0 - rho_inf) h + rho_inf."""
    if t >= settling_time:
        return 0.0, 0.0, 0.0
    tau = t / settling_time
    one = 1.0 - tau
    gain = kappa * (kappa + 1.0) / settling_time
    return (one ** kappa * (1.0 + kappa * tau), -gain * tau * one ** (kappa - 1.0),
            -gain / settling_time * (one ** (kappa - 1.0) - (kappa - 1.0) * tau * one ** (kappa - 2.0)))


def ppf(t: float, rho0: float, rho_inf: float, settling_time: float, kappa: float) -> tuple[float, float, float]:
    """(rho, rho_dot, rho_ddot) of the PPF at time t for one joint."""
    h, dh, ddh = ppf_shape(t, settling_time, kappa)
    span = rho0 - rho_inf
    return span * h + rho_inf, span * dh, span * ddh


def funnel(rho: float, rho_dot: float, rho_ddot: float, rho_inf: float, delta: float,
           side: float) -> tuple[float, float, float, float, float, float]:
    """(b_L, b_L', b_L'', b_U, b_U', b_U'') of one joint: leading side rho on the side e(0) starts
    (``side`` +1: e(0) >= 0, the upper bound leads), overshoot side rho_inf + delta (rho - rho_inf)."""
    over = (rho_inf + delta * (rho - rho_inf), delta * rho_dot, delta * rho_ddot)
    lead = (rho, rho_dot, rho_ddot)
    return (*over, *lead) if side > 0.0 else (*lead, *over)


def mapping(e: float, beta_lower: float, beta_upper: float) -> float:
    """z = 1/2 [ln(1 + e / beta_L) - ln(1 - e / beta_U)] (beta = c b)."""
    return 0.5 * (math.log1p(e / beta_lower) - math.log1p(-e / beta_upper))


def implicit_robust(s: float, previous: float, d_bar: float, width: float, sensitivity: float) -> float:
    """The robust torque tau = D_bar tanh(s' / width) evaluated at the sliding variable it leaves at the end of
    the period, s' = s - sensitivity (tau - previous) (README eq. (15a), the implicit-Euler discretisation of
    Acary and Brogliato 2010): the root of width w + sensitivity D_bar tanh(w) = s + sensitivity previous,
    tau = D_bar tanh(w), by Newton's method kept inside the bracket that |tanh| <= 1 gives (bisection when a
    step leaves it).  sensitivity = 0 gives the explicit D_bar tanh(s / width)."""
    target = s + sensitivity * previous
    reach = sensitivity * d_bar
    lo, hi = (target - reach) / width, (target + reach) / width
    w = min(max(target / (width + reach), lo), hi)
    for _ in range(100):
        t = math.tanh(w)
        g = width * w + reach * t - target
        if g > 0.0:
            hi = w
        else:
            lo = w
        step = g / (width + reach * (1.0 - t * t))
        nxt = w - step
        if not lo <= nxt <= hi:
            nxt = 0.5 * (lo + hi)
        if abs(nxt - w) <= 1e-14 * (1.0 + abs(w)) or nxt in (lo, hi):
            w = nxt
            break
        w = nxt
    return d_bar * math.tanh(w)


class BHPSurface:
    """psi(z) = sig(alpha |z|^p + beta |z|^q)^k for |z| >= phi, l1 z + l2 z|z| + l3 z^3 below."""

    def __init__(self, alpha: float, beta: float, p: float, q: float, k: float, phi: float) -> None:
        self.alpha, self.beta, self.p, self.q, self.k, self.phi = alpha, beta, p, q, k, phi
        f, df, ddf = self._outer(phi)
        system = np.array([[phi, phi ** 2, phi ** 3], [1.0, 2.0 * phi, 3.0 * phi ** 2], [0.0, 2.0, 6.0 * phi]])
        self.l1, self.l2, self.l3 = (float(x) for x in np.linalg.solve(system, [f, df, ddf]))

    def _outer(self, x: float) -> tuple[float, float, float]:
        """f, f', f'' of f(x) = (alpha x^p + beta x^q)^k at x > 0."""
        a, b, p, q, k = self.alpha, self.beta, self.p, self.q, self.k
        g = a * x ** p + b * x ** q
        dg = a * p * x ** (p - 1.0) + b * q * x ** (q - 1.0)
        ddg = a * p * (p - 1.0) * x ** (p - 2.0) + b * q * (q - 1.0) * x ** (q - 2.0)
        return g ** k, k * g ** (k - 1.0) * dg, k * (k - 1.0) * g ** (k - 2.0) * dg * dg + k * g ** (k - 1.0) * ddg

    def value_and_slope(self, z: float) -> tuple[float, float]:
        """(psi(z), psi'(z))."""
        az = abs(z)
        if az < self.phi:
            value = self.l1 * z + self.l2 * z * az + self.l3 * z * z * z
            return value, self.l1 + 2.0 * self.l2 * az + 3.0 * self.l3 * z * z
        a, b, p, q, k = self.alpha, self.beta, self.p, self.q, self.k
        g = a * az ** p + b * az ** q
        dg = a * p * az ** (p - 1.0) + b * q * az ** (q - 1.0)
        return math.copysign(g ** k, z), k * g ** (k - 1.0) * dg


@dataclass(frozen=True)
class FTPPSMCConfig:
    """Validated FT-PP-SMC-IS gains (the starting values of the reconstruction by default)."""

    rho_inf: tuple[float, ...]
    settling_time: float
    kappa: float
    delta: float
    initial_ratio: float
    conservatism: float
    error_clip: float
    surface: tuple[float, float, float, float, float, float]   # alpha, beta, p, q, k, phi
    reaching: tuple[float, float, float, float, float]         # k1, r1, k2, r2, k_zeta
    d_bar: tuple[float, ...]
    phi_q: tuple[float, ...]
    implicit_above: float
    auxiliary_enabled: bool
    auxiliary: tuple[float, float, float, float, float, float]  # a1, r1, a2, r2, chi, limit

    PARAMETERS = FTPPSMC_PARAMETERS

    def __post_init__(self) -> None:
        """Refuses gains that break the law's rules (however the config is built)."""
        check_six(_P + "ppf.rho_inf", self.rho_inf, "> 0")
        check_six(_P + "robust.d_bar", self.d_bar, ">= 0")
        check_six(_P + "robust.phi_q", self.phi_q, "> 0")
        alpha, beta, sp, sq, sk, phi = self.surface
        if alpha <= 0.0 or beta <= 0.0 or phi <= 0.0:
            msg = (f"parameters '{_P}surface.alpha/beta/phi' = {alpha}/{beta}/{phi} break the rule "
                   "alpha, beta, phi > 0")
            raise ParameterError(msg)
        if not sk * sp < 1.0 < sk * sq:
            msg = f"parameters '{_P}surface.p/q/k' = {sp}/{sq}/{sk} break the fixed-time rule k p < 1 < k q"
            raise ParameterError(msg)
        for section, (_, r1, _, r2, *_) in (("reaching", self.reaching), ("auxiliary", self.auxiliary)):
            if not 0.0 < r1 < 1.0 < r2:
                msg = f"parameters '{_P}{section}.r1/r2' = {r1}/{r2} break the rule 0 < r1 < 1 < r2"
                raise ParameterError(msg)
        if not (math.isfinite(self.implicit_above) and self.implicit_above >= 0.0):
            msg = f"parameter '{_P}robust.implicit_above' = {self.implicit_above} breaks the rule finite and >= 0"
            raise ParameterError(msg)
        if not (0.0 < self.conservatism <= 1.0 and 0.0 <= self.delta <= 1.0 and self.settling_time > 0.0
                and self.kappa >= 2.0):
            msg = (f"parameters '{_P}ppf.*' (conservatism {self.conservatism}, delta {self.delta}, settling_time "
                   f"{self.settling_time}, kappa {self.kappa}) break 0 < c <= 1, 0 <= delta <= 1, T > 0, kappa >= 2")
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> FTPPSMCConfig:
        """Build from a flat mapping (checked in ``__post_init__``)."""
        p = resolve_parameters(FTPPSMC_PARAMETERS, given)

        def five_or_six(prefix: str, names: tuple[str, ...]) -> Any:
            return tuple(p[_P + prefix + n] for n in names)

        return cls(
            rho_inf=tuple(p[_P + "ppf.rho_inf"]),
            settling_time=p[_P + "ppf.settling_time"], kappa=p[_P + "ppf.kappa"], delta=p[_P + "ppf.delta"],
            initial_ratio=p[_P + "ppf.initial_ratio"], conservatism=p[_P + "ppf.conservatism"],
            error_clip=p[_P + "error_clip"],
            surface=five_or_six("surface.", ("alpha", "beta", "p", "q", "k", "phi")),
            reaching=five_or_six("reaching.", ("k1", "r1", "k2", "r2", "k_zeta")),
            d_bar=tuple(p[_P + "robust.d_bar"]), phi_q=tuple(p[_P + "robust.phi_q"]),
            implicit_above=p[_P + "robust.implicit_above"],
            auxiliary_enabled=p[_P + "auxiliary.enabled"],
            auxiliary=five_or_six("auxiliary.", ("k1", "r1", "k2", "r2", "chi", "limit")),
        )


class FTPPSMCIS(JointSpaceLaw):
    """The FT-PP-SMC-IS law on the nominal ``model``; see the module docstring."""

    has_funnel = True

    def __init__(self, config: FTPPSMCConfig, model: JointSpaceModel) -> None:
        super().__init__(model)
        self.config = config
        self.surface = BHPSurface(*config.surface)
        self.rho0: tuple[float, ...] | None = None
        self.side: tuple[float, ...] | None = None
        self.zeta: tuple[float, ...] = (0.0,) * 6
        self._delta_s: tuple[float, ...] = (0.0,) * 6
        self._robust: tuple[float, ...] = (0.0,) * 6

    def bounds(self, t: float) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """(b_L(t), b_U(t)) per joint (after the first step fixed rho0 and the side)."""
        if self.rho0 is None or self.side is None:
            msg = "the funnel is defined by the first step"
            raise RuntimeError(msg)
        c = self.config
        rows = [funnel(*ppf(t, r0, ri, c.settling_time, c.kappa), ri, c.delta, sd)
                for r0, ri, sd in zip(self.rho0, c.rho_inf, self.side)]
        return tuple(r[0] for r in rows), tuple(r[3] for r in rows)

    def step(self, stamp_ns: int, *, position: Sequence[float], velocity: Sequence[float],
             reference_position: Sequence[float], reference_velocity: Sequence[float],
             reference_acceleration: Sequence[float]) -> JointControlOutput:
        """One control step at ``stamp_ns``; MessageRejected (state unchanged) on bad inputs.

        The per-joint arithmetic runs on plain floats (six joints: numpy's per-call overhead would
        cost several times the arithmetic); only M0 and n0 are matrices.  The PPF's shape is
        joint-independent: computed once per step.
        """
        c = self.config
        t, dt = self.clock.peek(stamp_ns)
        x = check_inputs(position, velocity, reference_position, reference_velocity, reference_acceleration)
        e_all = [ssa(a - b) for a, b in zip(x.q.tolist(), x.q_d.tolist())]
        edot_all = [a - b for a, b in zip(x.qdot.tolist(), x.qdot_d.tolist())]
        rho_inf = c.rho_inf
        rho0 = self.rho0 if self.rho0 is not None else tuple(
            max(abs(e) / c.initial_ratio, ri) for e, ri in zip(e_all, rho_inf))
        side = self.side if self.side is not None else tuple(1.0 if e >= 0.0 else -1.0 for e in e_all)
        zeta = self.zeta
        if c.auxiliary_enabled and dt > 0.0:
            a1, r1, a2, r2, chi, limit = c.auxiliary
            zeta = tuple(min(max(zj + dt * (-a1 * sig(zj, r1) - a2 * sig(zj, r2) - chi * zj + ds), -limit), limit)
                         for zj, ds in zip(zeta, self._delta_s))
        k1, r1, k2, r2, k_zeta = c.reaching
        cc, keep, surface, delta = c.conservatism, 1.0 - c.error_clip, self.surface, c.delta
        h, dh, ddh = ppf_shape(t, c.settling_time, c.kappa)
        lower, upper, s_all, gain0_all, gain_all, eddot_all = [], [], [], [], [], []
        robust_all: list[float] = []
        for j in range(6):
            span = rho0[j] - rho_inf[j]
            b_l, db_l, ddb_l, b_u, db_u, ddb_u = funnel(span * h + rho_inf[j], span * dh, span * ddh, rho_inf[j],
                                                        delta, side[j])
            beta_l, dbeta_l, ddbeta_l = cc * b_l, cc * db_l, cc * ddb_l
            beta_u, dbeta_u, ddbeta_u = cc * b_u, cc * db_u, cc * ddb_u
            e, edot = min(max(e_all[j], -keep * beta_l), keep * beta_u), edot_all[j]
            u_l, u_u = beta_l + e, beta_u - e
            z = mapping(e, beta_l, beta_u)
            inv_l, inv_u = 1.0 / u_l, 1.0 / u_u
            gain = 0.5 * (inv_l + inv_u)
            rate_l, rate_u = dbeta_l / beta_l, dbeta_u / beta_u
            r = 0.5 * (dbeta_l * inv_l - rate_l - dbeta_u * inv_u + rate_u)
            du_l, du_u = (dbeta_l + edot) * inv_l * inv_l, (dbeta_u - edot) * inv_u * inv_u
            dgain = -0.5 * (du_l + du_u)
            dr = 0.5 * (ddbeta_l * inv_l - dbeta_l * du_l - ddbeta_l / beta_l + rate_l * rate_l
                        - ddbeta_u * inv_u + dbeta_u * du_u + ddbeta_u / beta_u - rate_u * rate_u)
            zdot = gain * edot + r
            psi, dpsi = surface.value_and_slope(z)
            s = zdot + psi
            sdot = -k1 * sig(s, r1) - k2 * sig(s, r2) + k_zeta * zeta[j]
            eddot_all.append((sdot - dgain * edot - dr - dpsi * zdot) / gain)
            gain0 = 0.5 * (1.0 / beta_l + 1.0 / beta_u)
            gain0_all.append(gain0)
            s_all.append(s)
            lower.append(b_l)
            upper.append(b_u)
            gain_all.append(gain)
        mass, bias = self.nominal.mass_and_bias(x.q, x.qdot)
        inverse_diagonal = np.diag(np.linalg.inv(mass)).tolist() if dt > 0.0 else [0.0] * 6
        for j in range(6):
            width = gain0_all[j] * c.phi_q[j]
            sensitivity = dt * gain_all[j] * inverse_diagonal[j]
            if sensitivity * c.d_bar[j] >= c.implicit_above * width and sensitivity > 0.0:
                robust_all.append(implicit_robust(s_all[j], self._robust[j], c.d_bar[j], width, sensitivity))
            else:
                robust_all.append(c.d_bar[j] * math.tanh(s_all[j] / width))
        acceleration = [a + b for a, b in zip(x.qddot_d.tolist(), eddot_all)]
        demanded = [d - rb for d, rb in zip((mass @ acceleration + bias).tolist(), robust_all)]
        if not (all(map(math.isfinite, demanded)) and all(map(math.isfinite, zeta))):
            msg = f"FT-PP-SMC-IS produced a non-finite torque at {stamp_ns} ns (e = {e_all}): step rejected"
            raise MessageRejected(msg)
        torque = self.clip(demanded)
        if torque != demanded:
            clipped = np.array(torque) - demanded
            delta_s = tuple(g * m for g, m in zip(gain0_all, self.nominal.solve_mass(clipped).tolist()))
        else:
            delta_s = (0.0,) * 6
        require_finite_state(f"FT-PP-SMC-IS anti-windup input at {stamp_ns} ns", delta_s)
        self.clock.commit(stamp_ns)
        self.rho0, self.side, self.zeta, self._delta_s, self._robust = rho0, side, zeta, delta_s, tuple(robust_all)
        return JointControlOutput(stamp_ns, tuple(torque), tuple(demanded), tuple(s_all), tuple(lower),
                                 tuple(upper), zeta)
