"""Target-tracking guidance core (seed 001): range/bearing LOS errors (eq. (10)-(15)) and the
prescribed-performance error transformation (eq. (16)-(28)).

* :func:`los_errors`: p_e = (x_e, y_e, z_e) = R^T (p_d - p) with R = Rz(psi) Ry(theta) (eq. (10),
  whose first row reads xi_d - xi_B), delta = hypot(x_e, y_e), beta = -atan(z_e / delta),
  alpha = atan2(y_e, x_e) (eq. (11); atan2, not atan, so alpha is right behind the vehicle too),
  Z_e = z_e, and their rates eq. (13)-(15) from the body velocity and the target velocity.
* :class:`PerformanceFunction`: eta_i(t) = (eta_i0 - eta_inf) exp(-a_i t) + eta_inf.
* :class:`ErrorTransform`: f_i of eq. (26) written as f(e) = lo + (hi - lo) / (1 + exp(-2 (p e + v))),
  with v = (1/2) ln((f(0) - lo) / (hi - f(0))); f(0) = L_1 + eps_1 for delta (v_1 as printed) and
  0 for the others, i.e. v_j = (1/2) ln(L_j / H_j) (the printed ln(H_j / L_j) gives f_2(0) = -3.6;
  eq. (27) as printed is the inverse of this reading).  zeta = (f^-1)'(y) / eta_i (eq. (28)).
* :class:`TargetLOSGuidance`: one step per odom stamp, the errors, funnel bounds and transformed
  errors eps_j, eps_dot_j, zeta_j, zeta_dot_j the controller needs.  ``error_transform: none``
  gives TSMC's raw errors (eps = delta - delta~, beta, alpha, Z_e; zeta = 1, eta_dot = 0).
  :meth:`TargetLOSGuidance.without_target`: the output of a step with no target ever accepted (zero
  errors, the funnel bounds, eps = 0, zeta = 1), sent with the zero-thrust status.

Funnel widening (ours; seed 001 assumes every error starts inside its funnel and the actuators can keep
it there): with ``funnel.widening`` (prescribed errors only) an error that reaches the inner band of its
funnel, lower + m (upper - lower) < e / eta < upper - m (upper - lower) with m = ``funnel.widening_margin``,
widens that channel's funnel instead of leaving it: eta_i(t) becomes eta_i(t) + w_i(t) with
w_i(t) = w_k exp(-a_i (t - t_k)), w_k set at t_k so that e / (eta + w) is ``funnel.widening_reset`` times
the band's edge (half-way: on the edge itself the transform's gain zeta made the laws chatter), and
decaying back to the paper's funnel at the channel's own rate a_i.  Only a bound the widening moves away from the error
can be widened (the lower bound of delta, L_1 eta_1 > 0, cannot).  The funnel published is the widened
one; ``widening`` of :class:`GuidanceOutput` is the factor (eta + w) / eta per channel.  While nothing
widens, w = 0.0 and every float is the paper funnel's.

An error outside its (possibly widened) funnel (possible with TSMC, or with the widening off) has no
transformed value: it is clipped to just inside the funnel, flagged in ``violations`` and counted, never
turned into NaN.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from marine_msgs_py.component import Checkpoint
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.mathutils import finite_vector, stamp_ns_of
from marine_msgs_py.parameters import ParameterSpec, check_positive, resolve_parameters

__all__ = [
    "CHANNELS", "GUIDANCE_PARAMETERS", "TRANSFORMS", "ErrorTransform", "FunnelChannel", "FunnelWidening",
    "GuidanceOutput",
    "LosErrors", "PerformanceFunction", "TargetLOSConfig", "TargetLOSGuidance", "los_errors",
]

#: The four tracking-error channels, in the paper's order (i = 1..4).
CHANNELS: tuple[str, ...] = ("delta", "beta", "alpha", "Z_e")

#: ``error_transform`` values: the paper's prescribed-performance transform, or raw errors (TSMC).
TRANSFORMS = ("prescribed", "none")

#: Smallest horizontal range used as a divisor (delta = 0 is the singularity of eq. (11)).
_MIN_RANGE = 1e-9
#: Relative margin inside the funnel to which an error outside it is clipped.
_FUNNEL_MARGIN = 1e-9

GUIDANCE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("error_transform", "prescribed",
                  f"one of {TRANSFORMS}: prescribed performance (PNTSMC, PTSMC) or raw errors (TSMC)"),
    ParameterSpec("funnel.eta_0", [1.0, 1.0, 1.0, 1.0], "eta_i0 per channel delta beta alpha Z_e (Table 1)"),
    ParameterSpec("funnel.eta_inf", [0.2, 0.1, 0.1, 0.1], "eta_i,inf per channel (Table 1)"),
    ParameterSpec("funnel.rate", [0.2, 0.2, 0.2, 0.2], "a_i per channel (1/s; Table 1)"),
    ParameterSpec("transform.upper", [2.0, 0.4, 1.2, 0.2], "H_i per channel (Table 1)"),
    ParameterSpec("transform.lower", [0.01, 4.0, 1.2, 0.2], "L_i per channel (Table 1)"),
    ParameterSpec("transform.slope", [1.0, 1.0, 1.0, 1.0], "p_i of eq. (26) per channel (Table 1)"),
    ParameterSpec("transform.epsilon_1", 0.5, "eps_1 of eq. (24): f_1(0) = L_1 + eps_1 (Table 1)", 0.0, 1e6),
    ParameterSpec("funnel.widening", True, "widen a funnel its error reaches instead of leaving it (ours; "
                  "prescribed errors only)"),
    ParameterSpec("funnel.widening_margin", 0.02, "m: the error widens its funnel at m (upper - lower) inside a "
                  "bound", 1e-6, 0.4),
    ParameterSpec("funnel.widening_reset", 0.5, "a widening puts the error at this share of the band's edge",
                  0.05, 1.0),
)


class LosErrors(NamedTuple):
    """Eq. (10)-(15): body-frame position error, range/bearing errors and their time derivatives."""

    x_e: float
    y_e: float
    z_e: float
    delta: float
    beta: float
    alpha: float
    x_e_dot: float
    y_e_dot: float
    z_e_dot: float
    delta_dot: float
    beta_dot: float
    alpha_dot: float

    @property
    def channels(self) -> tuple[float, float, float, float]:
        """(delta, beta, alpha, Z_e)."""
        return (self.delta, self.beta, self.alpha, self.z_e)

    @property
    def channel_rates(self) -> tuple[float, float, float, float]:
        """Time derivatives of (delta, beta, alpha, Z_e)."""
        return (self.delta_dot, self.beta_dot, self.alpha_dot, self.z_e_dot)


def los_errors(eta: Sequence[float], nu: Sequence[float], target_position: Sequence[float],
               target_velocity: Sequence[float]) -> LosErrors:
    """Errors of eq. (10)-(11) and rates of eq. (13)-(15) (NED/FRD, roll 0)."""
    theta, psi = eta[3], eta[4]
    u, v, w, q, r = nu[0], nu[1], nu[2], nu[3], nu[4]
    ct, st, cp, sp = math.cos(theta), math.sin(theta), math.cos(psi), math.sin(psi)
    dx, dy, dz = target_position[0] - eta[0], target_position[1] - eta[1], target_position[2] - eta[2]
    vx, vy, vz = target_velocity[0], target_velocity[1], target_velocity[2]
    x_e = ct * cp * dx + ct * sp * dy - st * dz                       # eq. (10)
    y_e = -sp * dx + cp * dy
    z_e = st * cp * dx + st * sp * dy + ct * dz
    chi1 = vx * ct * cp + vy * ct * sp - vz * st                       # eq. (14)
    chi2 = -vx * sp + vy * cp
    chi3 = vx * st * cp + vy * st * sp + vz * ct
    tt = st / ct
    x_e_dot = -u - q * z_e + r * y_e + chi1                            # eq. (13)
    y_e_dot = -v - r * (x_e + z_e * tt) + chi2
    z_e_dot = -w + q * x_e + r * y_e * tt + chi3
    delta = math.hypot(x_e, y_e)                                       # eq. (11)
    alpha = math.atan2(y_e, x_e)
    d = max(delta, _MIN_RANGE)
    beta = -math.atan(z_e / d)
    ca, sa = math.cos(alpha), math.sin(alpha)
    rho2 = d * d + z_e * z_e
    delta_dot = (-u * ca - v * sa - q * z_e * ca - r * z_e * tt * sa + chi1 * ca + chi2 * sa)   # eq. (15)
    beta_dot = (-(x_e * d / rho2) * q + z_e * delta_dot / rho2
                - ((-w + r * y_e * tt + chi3) / rho2) * d)
    alpha_dot = (-((z_e * tt * ca + d) / d) * r
                 + (u * sa - v * ca + q * z_e * sa - chi1 * sa + chi2 * ca) / d)
    return LosErrors(x_e, y_e, z_e, delta, beta, alpha, x_e_dot, y_e_dot, z_e_dot, delta_dot, beta_dot, alpha_dot)


@dataclass(frozen=True)
class PerformanceFunction:
    """eta(t) = (eta_0 - eta_inf) exp(-a t) + eta_inf, eta_0 > eta_inf > 0, a > 0 (section 3.1)."""

    eta_0: float
    eta_inf: float
    rate: float

    def value(self, t: float) -> float:
        """eta(t)."""
        return (self.eta_0 - self.eta_inf) * math.exp(-self.rate * t) + self.eta_inf

    def derivative(self, t: float) -> float:
        """eta_dot(t)."""
        return -self.rate * (self.eta_0 - self.eta_inf) * math.exp(-self.rate * t)


@dataclass(frozen=True)
class ErrorTransform:
    """f(e) of eq. (26): strictly increasing from ``lower`` (e -> -inf) to ``upper`` (e -> +inf), f(0) = ``at_zero``."""

    lower: float
    upper: float
    slope: float
    at_zero: float

    @property
    def offset(self) -> float:
        """v of eq. (26): (1/2) ln((f(0) - lower) / (upper - f(0)))."""
        return 0.5 * math.log((self.at_zero - self.lower) / (self.upper - self.at_zero))

    def forward(self, e: float) -> float:
        """f(e), eq. (26)."""
        s = self.slope * e + self.offset
        return (self.upper * math.exp(s) + self.lower * math.exp(-s)) / (math.exp(s) + math.exp(-s))

    def inverse(self, y: float) -> float:
        """f^-1(y) for lower < y < upper, eq. (27)."""
        return (0.5 * math.log((y - self.lower) / (self.upper - y)) - self.offset) / self.slope

    def inverse_slopes(self, y: float) -> tuple[float, float]:
        """First and second derivative of f^-1 at y."""
        a, b = y - self.lower, self.upper - y
        k = 0.5 / self.slope
        return k * (1.0 / a + 1.0 / b), k * (1.0 / (b * b) - 1.0 / (a * a))


@dataclass(frozen=True)
class FunnelChannel:
    """One error channel: performance function, transform, and the bounds lower * eta < e < upper * eta."""

    performance: PerformanceFunction
    transform: ErrorTransform

    def bounds(self, t: float) -> tuple[float, float, float, float]:
        """(lower bound, upper bound, their rates) of eq. (16)-(19) at t."""
        return self.bounds_of(self.performance.value(t), self.performance.derivative(t))

    def bounds_of(self, eta: float, eta_dot: float) -> tuple[float, float, float, float]:
        """(lower bound, upper bound, their rates) of eq. (16)-(19) for the performance value eta and its rate."""
        lo, hi = self.transform.lower, self.transform.upper
        return lo * eta, hi * eta, lo * eta_dot, hi * eta_dot

    def transformed(self, eta: float, eta_dot: float, e: float,
                    e_dot: float) -> tuple[float, float, float, float, bool]:
        """(eps, eps_dot, zeta, zeta_dot, outside) of eq. (27)-(28) for the error e and its rate in the funnel
        of eta (eq. (16)) and its rate."""
        tr = self.transform
        y = e / eta
        margin = _FUNNEL_MARGIN * (tr.upper - tr.lower)
        outside = not tr.lower + margin < y < tr.upper - margin
        if outside:
            y = min(max(y, tr.lower + margin), tr.upper - margin)
        eps = tr.inverse(y)
        slope, curvature = tr.inverse_slopes(y)
        y_dot = (e_dot - y * eta_dot) / eta
        zeta = slope / eta
        zeta_dot = curvature * y_dot / eta - slope * eta_dot / (eta * eta)
        eps_dot = zeta * (e_dot - e * eta_dot / eta)                 # eq. (28)
        return eps, eps_dot, zeta, zeta_dot, outside


def _four(p: Mapping[str, Any], name: str) -> tuple[float, float, float, float]:
    value = p[name]
    if len(value) != 4:
        msg = f"parameter '{name}' has {len(value)} values, expected 4 ({' '.join(CHANNELS)})"
        raise ParameterError(msg)
    return tuple(float(x) for x in value)  # type: ignore[return-value]


@dataclass(frozen=True)
class TargetLOSConfig:
    """Validated guidance parameters (Table 1's prescribed-performance and transformation rows)."""

    error_transform: str
    channels: tuple[FunnelChannel, FunnelChannel, FunnelChannel, FunnelChannel]
    widening: bool = True
    widening_margin: float = 0.02
    widening_reset: float = 0.5

    PARAMETERS = GUIDANCE_PARAMETERS

    def __post_init__(self) -> None:
        """Section 3.1's rules (however the config is built), named by the parameters they come from:
        eta_0 > eta_inf > 0, a > 0, H_i, L_i, p_i > 0, eps_1 > 0 and H_1 > L_1 + eps_1."""
        if self.error_transform not in TRANSFORMS:
            msg = (f"parameter 'error_transform' = {self.error_transform!r} "
                   f"breaks the rule error_transform in {TRANSFORMS}")
            raise ParameterError(msg)
        if len(self.channels) != 4:
            msg = f"guidance config has {len(self.channels)} channels, expected 4 ({' '.join(CHANNELS)})"
            raise ParameterError(msg)
        for i, (name, ch) in enumerate(zip(CHANNELS, self.channels)):
            perf, tr = ch.performance, ch.transform
            check_positive(f"funnel.eta_inf[{name}]", perf.eta_inf)
            if not perf.eta_0 > perf.eta_inf:
                msg = (f"parameter 'funnel.eta_0[{name}]' = {perf.eta_0} breaks the rule eta_0 > eta_inf = "
                       f"{perf.eta_inf}")
                raise ParameterError(msg)
            check_positive(f"funnel.rate[{name}]", perf.rate)
            check_positive(f"transform.slope[{name}]", tr.slope)
            if i == 0:
                check_positive("transform.lower[delta]", tr.lower)
                check_positive("transform.epsilon_1", tr.at_zero - tr.lower)
                if not tr.upper > tr.at_zero:
                    msg = (f"parameter 'transform.upper[delta]' = {tr.upper} breaks the rule H_1 > L_1 + eps_1 = "
                           f"{tr.at_zero} (v_1 of eq. (26) needs it)")
                    raise ParameterError(msg)
            else:
                check_positive(f"transform.upper[{name}]", tr.upper)
                check_positive(f"transform.lower[{name}]", -tr.lower)
                if tr.at_zero != 0.0:
                    msg = f"channel {name}: f(0) = {tr.at_zero}, expected 0 (eq. (26))"
                    raise ParameterError(msg)
        if not 0.0 < self.widening_margin < 0.4:
            msg = f"parameter 'funnel.widening_margin' = {self.widening_margin} breaks the rule 0 < m < 0.4"
            raise ParameterError(msg)
        if not 0.0 < self.widening_reset <= 1.0:
            msg = f"parameter 'funnel.widening_reset' = {self.widening_reset} breaks the rule 0 < reset <= 1"
            raise ParameterError(msg)

    @property
    def safe_distance(self) -> float:
        """delta~ = eta_1,inf (L_1 + eps_1), the range delta converges to (section 3.1; Table 1: 0.102 m)."""
        ch = self.channels[0]
        return ch.performance.eta_inf * ch.transform.at_zero

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> TargetLOSConfig:
        """Build from a flat mapping (checked in ``__post_init__``); ParameterError naming the rule of
        section 3.1 that is broken."""
        p = resolve_parameters(GUIDANCE_PARAMETERS, given)
        eta_0, eta_inf, rate = (_four(p, f"funnel.{k}") for k in ("eta_0", "eta_inf", "rate"))
        upper, lower, slope = (_four(p, f"transform.{k}") for k in ("upper", "lower", "slope"))
        eps_1 = p["transform.epsilon_1"]
        channels = []
        for i in range(4):
            if i == 0:
                transform = ErrorTransform(lower[0], upper[0], slope[0], lower[0] + eps_1)
            else:
                transform = ErrorTransform(-lower[i], upper[i], slope[i], 0.0)
            channels.append(FunnelChannel(PerformanceFunction(eta_0[i], eta_inf[i], rate[i]), transform))
        return cls(error_transform=p["error_transform"], channels=tuple(channels),  # type: ignore[arg-type]
                   widening=bool(p["funnel.widening"]), widening_margin=float(p["funnel.widening_margin"]),
                   widening_reset=float(p["funnel.widening_reset"]))


class GuidanceOutput(NamedTuple):
    """Everything one guidance step computes for the stamp (channels in the order of ``CHANNELS``)."""

    stamp_ns: int
    los: LosErrors
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    lower_rate: tuple[float, ...]
    upper_rate: tuple[float, ...]
    eps: tuple[float, ...]
    eps_dot: tuple[float, ...]
    zeta: tuple[float, ...]
    zeta_dot: tuple[float, ...]
    violations: tuple[bool, ...]
    widening: tuple[float, ...] = (1.0, 1.0, 1.0, 1.0)


class FunnelWidening:
    """The widening w_i(t) = w_k exp(-a_i (t - t_k)) of one channel's funnel (module docstring)."""

    def __init__(self, channel: FunnelChannel, margin: float, reset: float) -> None:
        tr = channel.transform
        width = tr.upper - tr.lower
        self.rate = channel.performance.rate
        self.band = (tr.lower + margin * width, tr.upper - margin * width)   # e / eta stays inside
        self.widen_lower = tr.lower < 0.0          # a larger eta moves the lower bound away from the error
        self.reset = reset                         # a widening puts e / eta at this share of the band's edge
        self.amount = 0.0                          # w_k
        self.since = 0.0                           # t_k
        self.steps = 0                             # steps that widened
        self.peak = 1.0                            # largest (eta + w) / eta

    def at(self, t: float, eta: float, e: float) -> float:
        """w at t for the error e in the funnel of the paper's eta(t): widened when e reaches the band."""
        w = self.amount * math.exp(-self.rate * (t - self.since)) if self.amount else 0.0
        lo, hi = self.band
        if e > hi * (eta + w):
            needed = e / (self.reset * hi) - eta
        elif self.widen_lower and e < lo * (eta + w):
            needed = e / (self.reset * lo) - eta
        else:
            needed = 0.0
        if needed > w:
            self.amount, self.since, w = needed, t, needed
            self.steps += 1
            self.peak = max(self.peak, (eta + w) / eta)
        return w


class TargetLOSGuidance:
    """Per-stamp guidance: :func:`los_errors`, the funnels (widened where an error reaches them) and the
    transform (or raw errors)."""

    def __init__(self, config: TargetLOSConfig) -> None:
        self.config = config
        self.violation_count = 0
        self.widening = (tuple(FunnelWidening(ch, config.widening_margin, config.widening_reset)
                               for ch in config.channels)
                         if config.widening and config.error_transform == "prescribed" else None)

    def step(self, stamp_ns: int, *, eta: Sequence[float], nu: Sequence[float],
             target_position: Sequence[float], target_velocity: Sequence[float]) -> GuidanceOutput:
        """Errors, bounds and transformed errors at ``stamp_ns`` (MessageRejected on NaN/Inf, sizes, or errors
        that would not be finite: nothing counted)."""
        stamp_ns = stamp_ns_of(stamp_ns)
        eta = finite_vector("eta", eta, 5)
        nu = finite_vector("nu", nu, 5)
        target_position = finite_vector("target position", target_position, 3)
        target_velocity = finite_vector("target velocity", target_velocity, 3)
        t = stamp_ns * 1e-9
        los = los_errors(eta, nu, target_position, target_velocity)
        errors, rates = los.channels, los.channel_rates
        channels = self.config.channels
        funnels = [(ch.performance.value(t), ch.performance.derivative(t)) for ch in channels]
        factors: tuple[float, ...] = (1.0, 1.0, 1.0, 1.0)
        checkpoint = Checkpoint(self, ("widening",))       # a refused step widens nothing
        if self.widening is not None:
            added = [wd.at(t, eta_t, e) for wd, (eta_t, _), e in zip(self.widening, funnels, errors)]
            widened = [(eta_t + w, eta_dot - wd.rate * w)
                       for wd, (eta_t, eta_dot), w in zip(self.widening, funnels, added)]
            factors = tuple(eta_w / eta_t for (eta_w, _), (eta_t, _) in zip(widened, funnels))
            funnels = widened
        bounds = [ch.bounds_of(eta_f, eta_f_dot) for ch, (eta_f, eta_f_dot) in zip(channels, funnels)]
        if self.config.error_transform == "prescribed":
            out = [ch.transformed(eta_f, eta_f_dot, e, e_dot)
                   for ch, (eta_f, eta_f_dot), e, e_dot in zip(channels, funnels, errors, rates)]
            eps, eps_dot, zeta, zeta_dot, _ = (tuple(col) for col in zip(*out))
        else:
            eps = (errors[0] - self.config.safe_distance, *errors[1:])
            eps_dot, zeta, zeta_dot = rates, (1.0,) * 4, (0.0,) * 4
        checkpoint.keep_if_finite(f"guidance errors at {stamp_ns} ns", los, eps, eps_dot, zeta, zeta_dot)
        violations = tuple(not lo < e < hi for e, (lo, hi, _, _) in zip(errors, bounds))
        self.violation_count += any(violations)
        return GuidanceOutput(
            stamp_ns=stamp_ns, los=los,
            lower=tuple(b[0] for b in bounds), upper=tuple(b[1] for b in bounds),
            lower_rate=tuple(b[2] for b in bounds), upper_rate=tuple(b[3] for b in bounds),
            eps=tuple(eps), eps_dot=tuple(eps_dot), zeta=tuple(zeta), zeta_dot=tuple(zeta_dot),
            violations=violations, widening=factors,
        )

    def without_target(self, stamp_ns: int) -> GuidanceOutput:
        """The step of ``stamp_ns`` when no target sample was ever accepted: nothing to track, so zero
        errors and rates, eps = 0, zeta = 1, zeta_dot = 0 beside the funnel bounds at t (no violation
        counted); the guidance sends it with the zero-thrust status, on which the controller outputs zero."""
        stamp_ns = stamp_ns_of(stamp_ns)
        t = stamp_ns * 1e-9
        bounds = [ch.bounds(t) for ch in self.config.channels]
        zero4 = (0.0,) * 4
        return GuidanceOutput(
            stamp_ns=stamp_ns, los=LosErrors(*(0.0,) * 12),
            lower=tuple(b[0] for b in bounds), upper=tuple(b[1] for b in bounds),
            lower_rate=tuple(b[2] for b in bounds), upper_rate=tuple(b[3] for b in bounds),
            eps=zero4, eps_dot=zero4, zeta=(1.0,) * 4, zeta_dot=zero4, violations=(False,) * 4,
        )
