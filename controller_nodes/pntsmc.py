"""The seed 001 dynamics laws: PNTSMC (eq. (29)-(43)), PTSMC (no RBF) and TSMC (raw errors), and their registry.

Written for an underactuated 5-DOF vehicle (no sway actuator) tracking a target through the range/bearing
LOS errors (delta, beta, alpha, Z_e) and their prescribed-performance transform (the guidance of
:mod:`guidance_node.target_los`), against the nominal model it is given (:class:`~controller_nodes.models.
DiagonalModel5`: only ``drift`` and ``inverse_inertia`` are used).

Channels (eq. (29)): eps_dot_j = g_j nu_k + Y_j pairs (delta, u), (beta, q), (alpha, r), (Z_e, w) with

    g_delta = -zeta_1 cos(alpha),                     g_beta = -zeta_2 x_e delta / (delta^2 + z_e^2),
    g_alpha = -zeta_3 (1 + z_e tan(theta) cos(alpha) / delta),   g_Z = -zeta_4.

Surface eq. (32) and law eq. (33)/(39), sign-preserving powers (p, q odd, 1 < p/q < 2)::

    S_j = eps_j + k_j^-1 sig(eps_dot_j)^(p/q)
    T_k = -(g_j g_k)^-1 ((k q / p) sig(eps_dot_j)^(2 - p/q) + C S_j + kappa sgn(S_j) + f_j + g_j f_k)
          + Delta_hat_k

with g_k = 1 / m_kk and f_k = -M0^-1 (C0 nu + D0 nu + G)_k of the nominal model (eq. (8)-(9)) and
f_j = g_j_dot nu_k, the first column of eq. (30) (``g_dot`` here, from the rates the guidance
publishes).  Y_dot_j is left uncompensated, as printed.  The RBF estimate (eq. (37)-(38)),
Delta_hat_k = W_k^T h(x), x = [u v w q r], h_n(x) = exp(-|x - c_n|^2 / (2 b_k^2)), centres
c_n = (l_n, l_n, l_n, l_n, l_n) with l = linspace(start_k, stop_k, neurons) (seed 001 Table 1, read as
five-dimensional centres with equal components), is adapted by eq. (43) as printed::

    W_dot_k = -(1/gamma_k) (p / (k q)) |eps_dot_j|^(p/q - 1) g_j g_k S_j h(x)

integrated by an explicit Euler step over the stamp difference (W(0) = 0).  PTSMC: the same law,
Delta_hat = 0.  TSMC: PTSMC on raw errors (the guidance's ``error_transform: none``: zeta = 1,
eta_dot = 0), which the law checks.  The output is clipped to +-max_wrench (6000 N, N m).

Pitch envelope (ours; seed 001 leaves the pitch unregulated, and eq. (1) and eq. (13) are singular at
theta = +-90 deg): :class:`PitchEnvelope` bounds the pitch torque of eq. (33)'s beta channel so that
theta stays within +-theta_max.  With the nominal pitch dynamics q_dot = f_q + T_q / m_qq (eq. (8)) and
the braking acceleration a_b = braking * max_wrench / m_qq, the pitch rate is kept below the rate from
which a_b still stops the vehicle at the limit::

    q_max(theta) = sig(theta_max - theta)^(1/2) sqrt(2 a_b),  q_min(theta) = -sig(theta_max + theta)^(1/2) sqrt(2 a_b)
    gain (q_min - q) <= q_dot <= gain (q_max - q)   ->   T_q clipped to m_qq (gain (q_min|max - q) - f_q)

Inside the envelope the law's torque passes unchanged (the same float); :attr:`PNTSMCLaw.envelope_steps`
counts the steps it bounded, :attr:`PNTSMCLaw.envelope_active` tells whether the last one was.

Sampled-gain limit (ours; ``sampled_gain.*``): at the control period dt the surface's rate term
C sig(eps_dot)^(p/q) / k feeds eps_dot back with the one-step loop gain

    lambda_j = dt C_j (p / (k_j q)) |eps_dot_j|^(p/q - 1)

(nominally eps_dot_{n+1} - eps_dot_n = -lambda_j (eps_dot_n - ...)); above 2 the sampled loop oscillates, and
with the actuator limit the oscillation is a limit cycle: the command flips between +-max_wrench on successive
steps (alpha, k = 0.01, C = 10: lambda > 2 once |eps_dot| > 0.042).  Once a channel's clipped command flips
from one limit to the other while its lambda_j > 2, that channel's rate term continues beyond the knee
|eps_dot| = e* where lambda_j = ``sampled_gain.limit`` (1: one-step) with the slope limit / (dt C) instead
of its power law (continuous at the knee), until |eps_dot| is back below the knee; the surface S_j the RBF
adapts on and the published surfaces stay the paper's.  Without such a flip nothing changes, float for float
(the paper scenarios never flip).  :attr:`PNTSMCLaw.chatter_events` counts the flips that engaged it,
:attr:`PNTSMCLaw.limited_steps` the steps it acted on.

Conditional integration of eq. (43) (ours; ``rbf.conditional_integration``, PNTSMC): on a step after one on
which the pitch envelope bounded T_q, the Euler increment dt W_dot_k is dropped for each channel k whose last
command was clipped (at +-max_wrench, or for beta by the envelope) and whose estimate it would push further into
that bound (W_dot_k = coefficient_k h with h > 0: Delta_hat_k moves with the sign of coefficient_k and adds to the
demand); increments that shrink the estimate out of the bound pass.  It stops the estimates learning the
envelope as uncertainty (they wound up to 10^4 N m against it); while the envelope is inactive nothing changes,
float for float (the paper scenarios never reach it).  :attr:`PNTSMCLaw.held_steps` counts the steps it held a
channel.

:data:`PNTSMC_LAWS` is the registry keyed by the controller's ``method``; :func:`controller_step` is one
step as the controller takes it (a zero wrench while the guidance reports zero thrust).  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar, NamedTuple

import numpy as np

from controller_nodes.law_table import LawSpec
from controller_nodes.models import DiagonalModel5
from marine_msgs_py.arrays import exp_of
from marine_msgs_py.component import Checkpoint
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import finite_vector, sig, sign
from marine_msgs_py.parameters import (
    ParameterSpec,
    check_entries,
    check_positive,
    choose,
    resolve_parameters,
)
from marine_msgs_py.stamps import StampOrder

__all__ = [
    "CHANNELS", "LAW_PARAMETERS", "PNTSMCConfig", "PNTSMCLaw", "PNTSMCLawConfig", "PNTSMCOutput",
    "PNTSMC_LAWS", "PTSMCConfig", "PitchEnvelope", "RBFNetwork", "RBF_PARAMETERS", "TSMCConfig",
    "VELOCITY_OF_CHANNEL",
    "channel_gains", "controller_step", "law_spec", "make_law",
]

#: The four tracking-error channels, in the paper's order (i = 1..4).
CHANNELS: tuple[str, ...] = ("delta", "beta", "alpha", "Z_e")

#: Index in nu = [u v w q r] of the velocity each channel (delta, beta, alpha, Z_e) drives.
VELOCITY_OF_CHANNEL = (0, 3, 4, 2)
#: |g_j| below this is replaced by +-this before dividing (alpha or x_e near +-pi/2 / 0; the output saturates).
_GAIN_FLOOR = 1e-9

LAW_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("max_wrench", 6000.0, "|T_u| |T_w| (N) and |T_q| |T_r| (N m) limit of the command", 1e-6, 1e9),
    ParameterSpec("smc.k", [0.01, 0.1, 0.01, 0.1], "k_j of eq. (32) per channel delta beta alpha Z_e (Table 1)"),
    ParameterSpec("smc.p", [5.0, 5.0, 5.0, 5.0], "p_j of eq. (32), positive odd integers (Table 1)"),
    ParameterSpec("smc.q", [3.0, 3.0, 3.0, 3.0], "q_j of eq. (32), positive odd integers, 1 < p/q < 2 (Table 1)"),
    ParameterSpec("smc.c", [1.0, 10.0, 10.0, 10.0], "C_i of eq. (33) (Table 1)"),
    ParameterSpec("smc.kappa", [0.5, 0.5, 0.005, 0.001], "kappa_i of eq. (33) (Table 1)"),
    ParameterSpec("pitch_envelope.enabled", True, "bound the pitch torque so |theta| <= pitch_envelope.limit (ours)"),
    ParameterSpec("pitch_envelope.limit", 45.0, "deg: the vehicle's safe pitch range +-limit (ours; eq. (1) and "
                  "eq. (13) are singular at 90 deg)", 1.0, 89.0),
    ParameterSpec("pitch_envelope.braking", 0.5, "share of max_wrench / m_qq the envelope brakes the pitch with",
                  1e-3, 1.0),
    ParameterSpec("pitch_envelope.gain", 30.0, "1/s: rate at which the pitch rate is pulled back to its bound",
                  1e-3, 1e3),
    ParameterSpec("sampled_gain.enabled", True, "limit a channel's one-step loop gain once its command chatters "
                  "between the limits (ours)"),
    ParameterSpec("sampled_gain.limit", 1.0, "the one-step loop gain dt C (p/(k q)) |eps_dot|^(p/q-1) a chattering "
                  "channel is held to (ours; the sampled loop oscillates above 2)", 1e-3, 2.0),
)

RBF_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("rbf.neurons", 100, "hidden neurons per channel (Table 1: linspace(.., .., 100))", 1, 10000),
    ParameterSpec("rbf.centre_start", [0.0, -0.5, -0.1, -0.5], "first centre component per channel (Table 1 c_i)"),
    ParameterSpec("rbf.centre_stop", [1.8, 0.7, 0.7, 1.6], "last centre component per channel (Table 1 c_i)"),
    ParameterSpec("rbf.width", [0.5, 1.5, 0.4, 1.0], "b_i per channel (Table 1)"),
    ParameterSpec("rbf.gamma", [0.7, 0.01, 0.8, 0.08], "gamma_i of eq. (41)/(43) per channel (Table 1)"),
    ParameterSpec("rbf.conditional_integration", True, "while the pitch envelope bounds the pitch torque, no "
                  "channel's RBF weights move in the direction that drives its clipped command further into its "
                  "bound (eq. (43); ours: anti-windup)"),
)


class PNTSMCOutput(NamedTuple):
    """One control step (channels in the order delta, beta, alpha, Z_e)."""

    stamp_ns: int
    wrench: tuple[float, float, float, float]     # (X, Z, M, N) = (T_u, T_w, T_q, T_r) FRD, clipped
    demand: tuple[float, float, float, float]     # the same before clipping
    surfaces: tuple[float, float, float, float]   # S_1..S_4 of eq. (32)
    estimate: tuple[float, float, float, float]   # RBF Delta_hat (u, q, r, w) of eq. (38); 0 without RBF
    saturated: bool


def _four(p: Mapping[str, Any], name: str) -> tuple[float, float, float, float]:
    value = p[name]
    if len(value) != 4:
        msg = f"parameter '{name}' has {len(value)} values, expected 4 ({' '.join(CHANNELS)})"
        raise ParameterError(msg)
    return tuple(float(x) for x in value)  # type: ignore[return-value]


def _odd_integer(name: str, value: float) -> int:
    if value != int(value) or int(value) <= 0 or int(value) % 2 == 0:
        msg = f"parameter '{name}' = {value} breaks the rule: p and q are positive odd integers (eq. (32))"
        raise ParameterError(msg)
    return int(value)


@dataclass(frozen=True)
class RBFNetwork:
    """Table 1's RBF rows: per channel ``neurons`` centres on the diagonal of the 5-D input space."""

    levels: np.ndarray   # (4, neurons) centre components l_n
    width: tuple[float, float, float, float]
    gamma: tuple[float, float, float, float]

    def __post_init__(self) -> None:
        """b_i > 0, gamma_i > 0, one row of rising centre levels per channel (however the network is built)."""
        check_entries("rbf.width", self.width, CHANNELS, "> 0")
        check_entries("rbf.gamma", self.gamma, CHANNELS, "> 0")
        if self.levels.ndim != 2 or self.levels.shape[0] != 4 or self.levels.shape[1] < 1:
            msg = f"RBF centre levels have shape {self.levels.shape}, expected (4, neurons)"
            raise ParameterError(msg)
        for i, name in enumerate(CHANNELS):
            start, stop = self.levels[i, 0], self.levels[i, -1]
            if not stop >= start:
                msg = f"parameter 'rbf.centre_stop[{name}]' = {stop} breaks the rule stop >= start = {start}"
                raise ParameterError(msg)

    @classmethod
    def from_resolved(cls, p: Mapping[str, Any]) -> RBFNetwork:
        """From resolved ``rbf.*`` parameters (checked in ``__post_init__``)."""
        start, stop = _four(p, "rbf.centre_start"), _four(p, "rbf.centre_stop")
        levels = np.array([np.linspace(a, b, int(p["rbf.neurons"])) for a, b in zip(start, stop)])
        return cls(levels=levels, width=_four(p, "rbf.width"), gamma=_four(p, "rbf.gamma"))

    def activations(self, nu: Sequence[float]) -> np.ndarray:
        """h(x) of eq. (37) per channel, (4, neurons), x = nu."""
        return _Activations(self)(nu)


class _Activations:
    """h(x) with the constants of |x - l 1|^2 = sum x^2 - 2 l sum x + 5 l^2 computed once.

    ``into`` writes h into a caller's (4, neurons) buffer: five in-place array operations, no allocation.
    """

    def __init__(self, rbf: RBFNetwork) -> None:
        lv = rbf.levels
        self._minus_2l = -2.0 * lv
        self._five_l2 = 5.0 * lv * lv
        self._scale = (-0.5 / np.square(np.asarray(rbf.width)))[:, None]

    def into(self, nu: Sequence[float], out: np.ndarray) -> np.ndarray:
        """h(nu) written into ``out`` (returned)."""
        s1 = nu[0] * nu[0] + nu[1] * nu[1] + nu[2] * nu[2] + nu[3] * nu[3] + nu[4] * nu[4]
        s2 = nu[0] + nu[1] + nu[2] + nu[3] + nu[4]
        np.multiply(self._minus_2l, s2, out)          # positional out: the cheapest ufunc call
        np.add(out, self._five_l2, out)
        np.add(out, s1, out)
        np.multiply(out, self._scale, out)
        return exp_of(out, out)

    def __call__(self, nu: Sequence[float]) -> np.ndarray:
        return self.into(nu, np.empty_like(self._minus_2l))


@dataclass(frozen=True)
class PitchEnvelope:
    """Pitch-torque bounds keeping |theta| <= ``limit`` (module docstring; ours, not in seed 001)."""

    limit: float      # rad
    braking: float    # rad/s^2, a_b
    gain: float       # 1/s

    def __post_init__(self) -> None:
        """0 < limit < pi/2, braking > 0, gain > 0 (however the envelope is built)."""
        if not 0.0 < self.limit < 0.5 * math.pi:
            msg = f"parameter 'pitch_envelope.limit' = {math.degrees(self.limit):g} deg breaks the rule 0 < limit < 90"
            raise ParameterError(msg)
        check_positive("pitch_envelope.braking", self.braking)
        check_positive("pitch_envelope.gain", self.gain)

    def rate_bounds(self, theta: float) -> tuple[float, float]:
        """(q_min, q_max): the pitch rates from which the braking acceleration still stops at -+limit."""
        room_up, room_down = self.limit - theta, self.limit + theta
        two_a = 2.0 * self.braking
        q_max = math.copysign(math.sqrt(two_a * abs(room_up)), room_up)
        q_min = -math.copysign(math.sqrt(two_a * abs(room_down)), room_down)
        return q_min, q_max

    def torque_bounds(self, theta: float, q: float, drift_q: float, inverse_inertia_q: float) -> tuple[float, float]:
        """(T_min, T_max) of the pitch torque: gain (q_min - q) <= f_q + T_q / m_qq <= gain (q_max - q)."""
        q_min, q_max = self.rate_bounds(theta)
        return ((self.gain * (q_min - q) - drift_q) / inverse_inertia_q,
                (self.gain * (q_max - q) - drift_q) / inverse_inertia_q)


@dataclass(frozen=True)
class PNTSMCLawConfig:
    """Validated gains of one method (Table 1) and the nominal model.  Subclasses fix ``METHOD`` and their
    ``PARAMETERS``."""

    METHOD: ClassVar[str] = ""
    USES_RBF: ClassVar[bool] = False
    RAW_ERRORS: ClassVar[bool] = False
    PARAMETERS: ClassVar[tuple[ParameterSpec, ...]] = LAW_PARAMETERS

    model: DiagonalModel5
    max_wrench: float
    k: tuple[float, ...]
    p: tuple[int, ...]
    q: tuple[int, ...]
    c: tuple[float, ...]
    kappa: tuple[float, ...]
    rbf: RBFNetwork | None
    envelope: PitchEnvelope | None = None
    sampled_gain: float = 0.0      # the one-step loop gain a chattering channel is held to; 0 = off
    conditional_integration: bool = False   # eq. (43) held in a clip's growth direction while the envelope acts

    def __post_init__(self) -> None:
        """Table 1's rules (however the config is built): k, C, kappa > 0, p and q positive odd integers
        with 1 < p/q < 2 (eq. (32)), a positive wrench limit, an RBF network exactly when the method uses one."""
        check_positive("max_wrench", self.max_wrench)
        for name, values in (("smc.k", self.k), ("smc.c", self.c), ("smc.kappa", self.kappa)):
            check_entries(name, values, CHANNELS, "> 0")
        if len(self.p) != 4 or len(self.q) != 4:
            msg = f"parameters 'smc.p' and 'smc.q' need 4 values each ({' '.join(CHANNELS)})"
            raise ParameterError(msg)
        pp = tuple(_odd_integer(f"smc.p[{name}]", v) for name, v in zip(CHANNELS, self.p))
        qq = tuple(_odd_integer(f"smc.q[{name}]", v) for name, v in zip(CHANNELS, self.q))
        object.__setattr__(self, "p", pp)          # integers from here on (a YAML 5.0 is the odd integer 5)
        object.__setattr__(self, "q", qq)
        for i, name in enumerate(CHANNELS):
            p, q = pp[i], qq[i]
            if not 1.0 < p / q < 2.0:
                msg = (f"parameters 'smc.p[{name}]' / 'smc.q[{name}]' = {p}/{q} "
                       "break the rule 1 < p/q < 2 (eq. (32))")
                raise ParameterError(msg)
        if (self.rbf is not None) != self.USES_RBF:
            msg = f"method '{self.METHOD}' {'needs' if self.USES_RBF else 'takes no'} RBF network"
            raise ParameterError(msg)

    @property
    def method(self) -> str:
        """The registry name of this law."""
        return self.METHOD

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: DiagonalModel5) -> PNTSMCLawConfig:
        """Build from a flat mapping for the nominal ``model`` (checked in ``__post_init__``); ParameterError
        naming the paper's rule that is broken."""
        p = resolve_parameters(cls.PARAMETERS, given)
        envelope = None
        if p["pitch_envelope.enabled"]:
            braking = p["pitch_envelope.braking"] * p["max_wrench"] * model.inverse_inertia[3]
            envelope = PitchEnvelope(math.radians(p["pitch_envelope.limit"]), braking, p["pitch_envelope.gain"])
        return cls(model=model, max_wrench=p["max_wrench"],
                   k=_four(p, "smc.k"), p=_four(p, "smc.p"), q=_four(p, "smc.q"),  # type: ignore[arg-type]
                   c=_four(p, "smc.c"), kappa=_four(p, "smc.kappa"),
                   rbf=RBFNetwork.from_resolved(p) if cls.USES_RBF else None, envelope=envelope,
                   sampled_gain=float(p["sampled_gain.limit"]) if p["sampled_gain.enabled"] else 0.0,
                   conditional_integration=bool(cls.USES_RBF and p["rbf.conditional_integration"]))


@dataclass(frozen=True)
class PNTSMCConfig(PNTSMCLawConfig):
    """PNTSMC: prescribed performance + NTSM + RBF (the proposed method)."""

    METHOD: ClassVar[str] = "pntsmc"
    USES_RBF: ClassVar[bool] = True
    PARAMETERS: ClassVar[tuple[ParameterSpec, ...]] = (*LAW_PARAMETERS, *RBF_PARAMETERS)


@dataclass(frozen=True)
class PTSMCConfig(PNTSMCLawConfig):
    """PTSMC: prescribed performance + NTSM, no RBF."""

    METHOD: ClassVar[str] = "ptsmc"


@dataclass(frozen=True)
class TSMCConfig(PNTSMCLawConfig):
    """TSMC: NTSM on raw errors, no RBF."""

    METHOD: ClassVar[str] = "tsmc"
    RAW_ERRORS: ClassVar[bool] = True


def channel_gains(*, theta: float, q: float, los: Sequence[float], los_rate: Sequence[float],
                  zeta: Sequence[float], zeta_dot: Sequence[float]) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """(g_j, g_j_dot) of eq. (29)-(30) for j = delta, beta, alpha, Z_e.

    ``los`` = (delta, beta, alpha, Z_e, x_e, y_e, z_e) and ``los_rate`` their time derivatives
    (the ``target_tracking/errors`` layout); theta_dot = q (eq. (1)).
    """
    delta, _, alpha, _, x_e, _, z_e = los
    delta_dot, _, alpha_dot, _, x_e_dot, _, z_e_dot = los_rate
    d = max(delta, 1e-9)
    ca, sa = math.cos(alpha), math.sin(alpha)
    tt, sec2 = math.tan(theta), 1.0 / (math.cos(theta) ** 2)
    rho2 = d * d + z_e * z_e
    z1, z2, z3, z4 = zeta
    z1d, z2d, z3d, z4d = zeta_dot
    ratio = x_e * d / rho2
    ratio_dot = (((x_e_dot * d + x_e * delta_dot) * rho2 - x_e * d * (2.0 * d * delta_dot + 2.0 * z_e * z_e_dot))
                 / (rho2 * rho2))
    m = z_e * tt * ca / d
    m_dot = (((z_e_dot * tt * ca + z_e * q * sec2 * ca - z_e * tt * sa * alpha_dot) * d - z_e * tt * ca * delta_dot)
             / (d * d))
    g = (-z1 * ca, -z2 * ratio, -z3 * (1.0 + m), -z4)
    g_dot = (-z1d * ca + z1 * sa * alpha_dot, -z2d * ratio - z2 * ratio_dot, -z3d * (1.0 + m) - z3 * m_dot, -z4d)
    return g, g_dot


#: Sizes of ``step``'s vector inputs, in its keyword order.
_INPUT_SIZES = (5, 5, 7, 7, 4, 4, 4, 4)
_INPUT_NAMES = ("eta", "nu", "LOS errors", "LOS error rates", "eps", "eps_dot", "zeta", "zeta_dot")


def _plain_finite(vectors: tuple[Sequence[float], ...]) -> bool:
    """True if every vector has its size and holds only finite Python floats (the common case, checked in
    one pass; anything else goes through :func:`finite_vector`, which names what is wrong)."""
    try:
        if tuple(map(len, vectors)) != _INPUT_SIZES:
            return False
    except TypeError:
        return False
    flat = [v for vector in vectors for v in vector]
    return set(map(type, flat)) == {float} and all(map(math.isfinite, flat))


#: What a step of the RBF laws advances in place (put back when the step is refused).
_RBF_STATE = ("weights", "_h")


class PNTSMCLaw:
    """One of the three laws (the config's ``METHOD``); ``step`` per stamp, state = the RBF weights.

    Per-step cost (under 100 us): the channel constants are precomputed, the inputs are checked
    in one pass, and the RBF network works in preallocated (4, neurons) arrays updated in place (h, the
    weights and one scratch array), with the same floating-point operations in the same order as the
    plain formulas in the module docstring.
    """

    def __init__(self, config: PNTSMCLawConfig) -> None:
        self.config = config
        self.model = config.model
        self._stamps = StampOrder("controller")
        exps = [p / q for p, q in zip(config.p, config.q)]
        self._power = tuple(exps)                                       # p/q
        self._reach_gain = tuple(k / r for k, r in zip(config.k, exps))   # k q / p
        # per channel: velocity index, p/q, 2 - p/q, p/q - 1, k, (p/q) / k, C, kappa, -1/gamma
        rbf = config.rbf
        minus_inv_gamma = (0.0,) * 4 if rbf is None else tuple(-1.0 / g for g in rbf.gamma)
        self._channels = tuple(
            (VELOCITY_OF_CHANNEL[j], r, 2.0 - r, r - 1.0, config.k[j], r / config.k[j], self._reach_gain[j],
             config.c[j], config.kappa[j], minus_inv_gamma[j])
            for j, r in enumerate(exps))
        self._activations = None if rbf is None else _Activations(rbf)
        self.weights = None if rbf is None else np.zeros_like(rbf.levels)
        self._h = None if rbf is None else np.zeros_like(rbf.levels)          # h(x) of the last step
        self._scratch = None if rbf is None else np.zeros_like(rbf.levels)
        self._rate_coefficient = np.zeros((4, 1))     # W_dot_k = coefficient_k h(x) of the last step, eq. (43)
        self._rate_pending = False
        self.envelope_steps = 0                       # steps whose pitch torque the envelope bounded
        self.envelope_active = False                  # the last step's pitch torque was bounded
        self.limited = [False, False, False, False]   # per channel: its sampled loop gain is being limited
        self.limited_steps = 0                        # steps on which some channel's gain was limited
        self.chatter_events = 0                       # times a channel's command flipped between its limits
        self._last_wrench = [0.0, 0.0, 0.0, 0.0]      # the last clipped command per channel
        self.blocked = [0, 0, 0, 0]                   # per channel: +1/-1 the last command was clipped at its upper/
        #                                               lower bound (actuator limit, or the envelope for beta), 0 not
        self.held_steps = 0                           # steps on which conditional integration held some channel

    def _hold_blocked_growth(self, increment: np.ndarray) -> bool:
        """Conditional integration of eq. (43) (ours): zero the weight increment of each channel whose last
        command was clipped and whose estimate the increment would push further into that bound (W_dot_k =
        coefficient_k h with h > 0: the estimate moves with the sign of coefficient_k; Delta_hat_k adds to the
        demand, eq. (39)).  Moves that shrink the estimate out of the bound pass.  True if it held a channel."""
        held = False
        for j in range(4):
            if self.blocked[j] != 0 and self.blocked[j] * self._rate_coefficient[j, 0] > 0.0:
                increment[j, :] = 0.0
                held = True
        return held

    def step(self, stamp_ns: int, *, eta: Sequence[float], nu: Sequence[float], los: Sequence[float],
             los_rate: Sequence[float], eps: Sequence[float], eps_dot: Sequence[float], zeta: Sequence[float],
             zeta_dot: Sequence[float]) -> PNTSMCOutput:
        """The command at ``stamp_ns``; MessageRejected (state unchanged) on NaN/Inf, sizes, stale stamps,
        errors of the wrong kind for the method (raw for TSMC, transformed otherwise) or a finite sample so far
        outside any motion that the demand or the weights would not be finite."""
        dt = self._stamps.check(stamp_ns)
        vectors = (eta, nu, los, los_rate, eps, eps_dot, zeta, zeta_dot)
        if not _plain_finite(vectors):
            eta, nu, los, los_rate, eps, eps_dot, zeta, zeta_dot = (
                finite_vector(name, v, n) for name, v, n in zip(_INPUT_NAMES, vectors, _INPUT_SIZES))
        cfg = self.config
        raw = (zeta[0] == 1.0 and zeta[1] == 1.0 and zeta[2] == 1.0 and zeta[3] == 1.0 and zeta_dot[0] == 0.0
               and zeta_dot[1] == 0.0 and zeta_dot[2] == 0.0 and zeta_dot[3] == 0.0)
        if raw != cfg.RAW_ERRORS:
            want = "raw errors (guidance error_transform: none)" if cfg.RAW_ERRORS else "prescribed-performance errors"
            msg = f"method '{cfg.METHOD}' needs {want}; the guidance sent the other kind"
            raise MessageRejected(msg)
        h = self._h
        checkpoint = Checkpoint(self, _RBF_STATE if h is not None else ())
        held = False                                       # conditional integration held a channel this step
        if h is not None:
            weights, scratch = self.weights, self._scratch
            assert weights is not None and scratch is not None and self._activations is not None
            if self._rate_pending and dt is not None:      # explicit Euler step of eq. (43): W += dt W_dot
                np.multiply(h, self._rate_coefficient, scratch)
                np.multiply(scratch, dt, scratch)
                if cfg.conditional_integration and self.envelope_active:
                    held = self._hold_blocked_growth(scratch)
                np.add(weights, scratch, weights)
            self._activations.into(nu, h)
            np.multiply(weights, h, scratch)
            estimate = tuple(np.add.reduce(scratch, 1).tolist())      # = scratch.sum(axis=1), without its wrapper
        else:
            estimate = (0.0, 0.0, 0.0, 0.0)
        g, g_dot = channel_gains(theta=eta[3], q=nu[3], los=los, los_rate=los_rate, zeta=zeta, zeta_dot=zeta_dot)
        f = self.model.drift(eta, nu)
        minv = self.model.inverse_inertia
        demand, surfaces, coefficient = [0.0] * 4, [0.0] * 4, [0.0] * 4
        limited = list(self.limited) if cfg.sampled_gain > 0.0 and dt is not None else None   # kept if accepted
        any_limited = False
        gains = [0.0] * 4
        for j, (kk, r, r_reach, r_rate, k, r_over_k, reach, c, kappa, minus_inv_gamma) in enumerate(self._channels):
            ed = eps_dot[j]
            s = eps[j] + sig(ed, r) / k
            gj = g[j] if abs(g[j]) >= _GAIN_FLOOR else math.copysign(_GAIN_FLOOR, g[j])
            gg = gj * minv[kk]
            knee = 0.0
            if limited is not None:
                gains[j] = dt * c * r_over_k * abs(ed) ** r_rate if dt is not None else 0.0     # lambda_j
            if limited is not None and limited[j]:
                assert dt is not None
                knee = (cfg.sampled_gain / (dt * c * r_over_k)) ** (1.0 / r_rate)   # lambda_j(knee) = limit
                if abs(ed) <= knee:
                    knee = 0.0
                    limited[j] = False            # the sampled loop is within its one-step gain again
            if knee > 0.0:
                assert dt is not None
                any_limited = True                # the surface's rate term continues with the slope limit / (dt C)
                s_lim = eps[j] + math.copysign(knee ** r / k + cfg.sampled_gain / (dt * c) * (abs(ed) - knee), ed)
                inner = (reach * sig(ed, r_reach) + c * s_lim + kappa * sign(s_lim) + g_dot[j] * nu[kk]
                         + gj * f[kk])
            else:
                inner = (reach * sig(ed, r_reach) + c * s + kappa * sign(s) + g_dot[j] * nu[kk] + gj * f[kk])
            demand[j] = -inner / gg + estimate[j]
            surfaces[j] = s
            coefficient[j] = minus_inv_gamma * (r_over_k * abs(ed) ** r_rate * gg * s)
        envelope, bounded = cfg.envelope, False
        unbounded_q = demand[1]
        if envelope is not None:
            t_min, t_max = envelope.torque_bounds(eta[3], nu[3], f[3], minv[3])
            bounded = not t_min <= demand[1] <= t_max
            if bounded:
                demand[1] = min(max(demand[1], t_min), t_max)
        checkpoint.keep_if_finite(f"controller demand or RBF weights at {stamp_ns} ns", demand, coefficient, estimate)
        lim = cfg.max_wrench
        tu, tq, tr, tw = (min(max(x, -lim), lim) for x in demand)
        wrench = (tu, tw, tq, tr)
        if cfg.conditional_integration:
            for j, (asked, got) in enumerate(((demand[0], tu), (unbounded_q, tq), (demand[2], tr), (demand[3], tw))):
                self.blocked[j] = 1 if asked > got else (-1 if asked < got else 0)
        if h is not None:
            self._rate_coefficient[:, 0] = coefficient
            self._rate_pending = True
        if limited is not None:
            self.limited = limited
        if cfg.sampled_gain > 0.0:
            last = self._last_wrench
            for j, now in enumerate((tu, tq, tr, tw)):
                if abs(now) == lim and last[j] == -now and not self.limited[j] and gains[j] > 2.0:
                    self.limited[j] = True        # a flip between the limits that the loop gain explains
                    self.chatter_events += 1
                last[j] = now
        self._stamps.accept(stamp_ns)
        self.held_steps += held
        self.limited_steps += any_limited
        self.envelope_active = bounded
        self.envelope_steps += bounded
        ordered = (demand[0], demand[3], demand[1], demand[2])
        return PNTSMCOutput(stamp_ns=stamp_ns, wrench=wrench, demand=ordered,
                                    surfaces=(surfaces[0], surfaces[1], surfaces[2], surfaces[3]),
                                    estimate=estimate, saturated=wrench != ordered)


#: ``method`` -> law.
PNTSMC_LAWS: dict[str, LawSpec] = {
    "pntsmc": LawSpec(PNTSMCConfig, PNTSMCLaw, "prescribed-performance NTSMC + RBF, eq. (29)-(43) (proposed)"),
    "ptsmc": LawSpec(PTSMCConfig, PNTSMCLaw, "prescribed-performance NTSMC without RBF (baseline)"),
    "tsmc": LawSpec(TSMCConfig, PNTSMCLaw, "NTSMC on raw errors (baseline)"),
}


def law_spec(method: str) -> LawSpec:
    """Registry entry of ``method``; ParameterError naming the known methods otherwise."""
    return choose("method", method, PNTSMC_LAWS)


def make_law(method: str, parameters: Mapping[str, Any], model: DiagonalModel5) -> PNTSMCLaw:
    """A fresh core of ``method`` configured from the flat ``parameters`` mapping, on the nominal ``model``."""
    spec = law_spec(method)
    return spec.core_class(spec.config_class.from_parameters(parameters, model))


_ZERO4 = (0.0, 0.0, 0.0, 0.0)


def controller_step(law: PNTSMCLaw, stamp_ns: int, *, zero_thrust: bool, **inputs: Any) -> PNTSMCOutput:
    """One controller step: the law's output, or a zero wrench (law not stepped) while ``zero_thrust`` (the
    guidance has had no valid target for too long)."""
    if zero_thrust:
        return PNTSMCOutput(stamp_ns=stamp_ns, wrench=_ZERO4, demand=_ZERO4, surfaces=_ZERO4, estimate=_ZERO4,
                            saturated=False)
    return law.step(stamp_ns, **inputs)
