"""Finite-time extended disturbance observers (FTEDO) of seed 002 eq. (17) and Table A1.

Each channel is Levant's second-order robust differentiator wrapped around a known model part
(eq. (17))::

    Z0_dot = F(x) + B U(x) + P0,   P0 = -lambda0 sig^(2/3)(Z0 - X) + Z1
    Z1_dot = P1,                   P1 = -lambda1 sig^(1/2)(Z1 - P0) + Z2
    Z2_dot = -lambda2 sign(Z2 - P1);          Z1 = D_hat, Z2 = D_hat_dot

Channels (Table A1; the surge row is missing from the table and written like the q and r rows):

====  ==================  ======================================================
D     measured X          known part F + B U
====  ==================  ======================================================
D_u   u                   f_u(nu) + g_u X_T
D_q   q                   f_q(nu) + g_q tau_q(u, delta)
D_r   r                   f_r(nu) + g_r tau_r(u, delta)
D_a   theta_b = theta-a   q
D_b   psi_b = psi + b     r / cos(theta)
====  ==================  ======================================================

Option ``kinematic_fin_feedthrough`` (ours, default off; ``marine_vehicles/xauv/README.md``): the known parts of the
kinematic rows also hold the fins' direct effect on alpha_dot and beta_dot (heave and sway lift
g_w tau_w, g_v tau_v through alpha_dot = (u w_dot - w u_dot)/(u^2 + w^2) and beta_dot), so D_alpha
and D_beta are what the fins do not cause.  Fed back into q_d and r_d, the fin part closes a
positive loop tau_q -> D_alpha -> q_d -> tau_q (loop gain about 0.02 rad/s per N m times
I_qq k10 = 37 N m per rad/s, i.e. 0.74 at low frequency), which with the 10 deg/s fin rate limit
sustained a 6 s limit cycle after large transients (Case 1.3, 1.4).

Table A1 writes the kinematic rows on theta_e with known part q - theta_d_dot (and psi_e with
r / cos(theta) - psi_d_dot).  theta_e = theta_b - theta_d, so the observer on theta_b with known
part q is the same observer with theta_d cancelled: the observer node then needs no reference.
D_alpha = theta_b_dot - q and D_beta = psi_b_dot - r / cos(theta) exactly as in eq. (15).  The
psi_b channel takes the innovation Z0 - X through ``ssa``.

Gains (Levant 2003, Int. J. Control 76(9/10), recursive form): for |D_ddot| <= L,
lambda0 = 3 L^(1/3), lambda1 = 1.5 L^(1/2), lambda2 = 1.1 L (factors ``lambda_factors``).
One Lipschitz constant L per channel (``lipschitz.<ch>``), justified in ``marine_vehicles/xauv/README.md``.

Discretisation (dt from consecutive input stamps).  At step k the observer gets x_k and the
actuators the plant applied: fin angles at t_k and the thrust held over [t_{k-1}, t_k].  It first
propagates Z from t_{k-1} to t_k by explicit Euler on the corrections P0, P1 and sign term
computed at t_{k-1}, with the known part integrated by the trapezoid rule between
(nu_{k-1}, delta_{k-1}, X_T) and (nu_k, delta_k, X_T) (the fins move linearly under the rate
limit, so this is exact for them up to the u^2 factor); then it computes the corrections with
x_k and outputs Z1, Z2.  The first call only initialises (Z0 = X, Z1 = Z2 = 0).

So the outputs at t_k depend on nothing measured at t_k: :meth:`FTEDO.predict` gives them,
bit for bit, as soon as step k-1 is done.  In lock-step the observer node publishes them then,
which takes the observer off the critical path of a control step.

In a current (ours, ``current_compensation``, default on; :mod:`controller_nodes.current_observer`): the
known parts of the u, q, r rows are f(nu_r_hat) with nu_r_hat = nu - (0, v_c_hat, w_c_hat, 0, 0), and the
published D is Z1 + f(nu_r_hat) - f(nu) (that difference taken at the previous sample, so the outputs of
t_k still depend on nothing measured then): the disturbance the laws see against their model on the
ground velocity, as before, with the current's model part computed instead of differentiated; nu_r_hat
has the along-body part u_c too (the estimate is the NED current).  The fins stay on the ground surge in the
known parts, as the laws and the allocator have them, so the gain the water speed adds to the fins is part
of Z1 (the laws' tau_d reaches the fins through the allocator's B(u)).  With a water-track sample (the body
velocity through the water nu_r, ``water_velocity``) the current is measured, nu - nu_r, instead of estimated,
and the fins' known parts use the measured u_r, as the allocator then does.  When the current estimate changes,
the change it makes to the known parts at the sample is taken out of Z1 (and P0): bumpless transfer, so
the model and the differentiator never count the same part twice.  While the current estimate is exactly 0
(no current: the dead zone holds it there) the observer is Table A1's, float for float.

The vehicle's model (:class:`~controller_nodes.auv_models.FinnedAUVModel`: f, g, the fin rows of
eq. (10), the inertias) is injected by the vehicle's roles.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from controller_nodes.auv_models import FinnedAUVModel
from controller_nodes.current_observer import CURRENT_OBSERVER_PARAMETERS, CurrentObserver, CurrentObserverConfig
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import (
    MAX_STATE_MAGNITUDE,
    finite_scalar,
    finite_state,
    finite_vector,
    named_tuple,
    ssa,
    stamp_ns_of,
)
from marine_msgs_py.parameters import (
    ParameterSpec,
    check_entries,
    check_positive,
    resolve_parameters,
    vector_parameter,
)
from marine_msgs_py.serret_frenet import MIN_SURGE_FOR_ANGLES
from marine_msgs_py.stamps import StampOrder

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = [
    "FTEDO", "FTEDOChannel", "FTEDOConfig", "FTEDOOutput", "FTEDO_PARAMETERS", "OBSERVER_CHANNELS", "levant_gains",
]

OBSERVER_CHANNELS = ("u", "q", "r", "alpha", "beta")


class FTEDOOutput(NamedTuple):
    """FTEDO estimates at one stamp: accelerations D, the same as forces (inertia D), kinematic D."""

    stamp_ns: int
    d_u: float
    d_q: float
    d_r: float
    force_u: float     # (m - X_udot) D_u, N       -> disturbance/estimate force.x
    moment_q: float    # (I_yy - M_qdot) D_q, N m  -> disturbance/estimate torque.y (FRD)
    moment_r: float    # (I_zz - N_rdot) D_r, N m  -> disturbance/estimate torque.z (FRD)
    d_alpha: float     # -> disturbance/kinematic_estimate x
    d_beta: float      # -> disturbance/kinematic_estimate y
    d_u_dot: float
    d_q_dot: float
    d_r_dot: float
    d_alpha_dot: float
    d_beta_dot: float


FTEDO_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("lambda_factors", [3.0, 1.5, 1.1],
                  "Levant factors (a0, a1, a2): lambda_i = a_i L^((i+1)/3 or 1/2 or 1)"),
    ParameterSpec("kinematic_fin_feedthrough", False,
                  "D_alpha, D_beta exclude the fins' direct effect on alpha_dot, beta_dot "
                  "(ours; false: Table A1 literal)"),
    ParameterSpec("lipschitz.u", 0.05, "L of D_u: bound of |D_u_ddot| (m/s^4)"),
    ParameterSpec("lipschitz.q", 0.05, "L of D_q: bound of |D_q_ddot| (rad/s^4)"),
    ParameterSpec("lipschitz.r", 0.05, "L of D_r: bound of |D_r_ddot| (rad/s^4)"),
    ParameterSpec("lipschitz.alpha", 0.0005, "L of D_alpha: bound of |D_alpha_ddot| (rad/s^3); small on purpose"),
    ParameterSpec("lipschitz.beta", 0.0005, "L of D_beta: bound of |D_beta_ddot| (rad/s^3); small on purpose"),
    *CURRENT_OBSERVER_PARAMETERS,
)


def levant_gains(lipschitz: float, factors: Sequence[float] = (3.0, 1.5, 1.1)) -> tuple[float, float, float]:
    """(lambda0, lambda1, lambda2) = (a0 L^(1/3), a1 L^(1/2), a2 L) for |D_ddot| <= L."""
    return (factors[0] * lipschitz ** (1.0 / 3.0), factors[1] * math.sqrt(lipschitz), factors[2] * lipschitz)


class FTEDOChannel:
    """One scalar FTEDO of eq. (17), discretised as described in the module docstring."""

    __slots__ = ("lambda0", "lambda1", "lambda2", "wrap", "z0", "z1", "z2", "p0", "p1", "started")

    def __init__(self, lambda0: float, lambda1: float, lambda2: float, *, wrap: bool = False) -> None:
        self.lambda0, self.lambda1, self.lambda2 = lambda0, lambda1, lambda2
        self.wrap = wrap
        self.reset()

    def snapshot(self) -> tuple[float, float, float, float, float, bool]:
        """The channel's state, for :meth:`restore`."""
        return (self.z0, self.z1, self.z2, self.p0, self.p1, self.started)

    def restore(self, state: tuple[float, float, float, float, float, bool]) -> None:
        """Back to a :meth:`snapshot`."""
        self.z0, self.z1, self.z2, self.p0, self.p1, self.started = state

    def finite(self) -> bool:
        """Whether every state of the channel is finite (and not far outside any motion: finite_state)."""
        bound = MAX_STATE_MAGNITUDE     # not abs(x) <= bound: also a NaN
        return (abs(self.z0) <= bound and abs(self.z1) <= bound and abs(self.z2) <= bound and abs(self.p0) <= bound
                and abs(self.p1) <= bound)

    def reset(self) -> None:
        """Forget everything: the next :meth:`update` initialises."""
        self.z0 = self.z1 = self.z2 = 0.0
        self.p0 = self.p1 = 0.0
        self.started = False

    def predict(self, dt: float) -> tuple[float, float]:
        """(D_hat, D_hat_dot) after propagating over dt (explicit Euler on Z1, Z2); state untouched."""
        if not self.started:
            return self.z1, self.z2
        s = 1.0 if self.z2 - self.p1 >= 0.0 else -1.0
        return self.z1 + dt * self.p1, self.z2 - dt * self.lambda2 * s

    def update(self, dt: float, known: float, measurement: float) -> tuple[float, float]:
        """Propagate over dt with the known part ``known`` (its mean over the interval), correct
        with ``measurement``; return (D_hat, D_hat_dot)."""
        if not self.started:
            z0 = measurement
            z1, z2 = self.z1, self.z2
            self.started = True
        else:
            z1, z2 = self.predict(dt)
            z0 = self.z0 + dt * (known + self.p0)
            if self.wrap:
                z0 = ssa(z0)
            self.z1, self.z2 = z1, z2
        self.z0 = z0
        e = z0 - measurement
        if self.wrap:
            e = ssa(e)
        p0 = z1 - self.lambda0 * math.copysign(abs(e) ** (2.0 / 3.0), e) if e != 0.0 else z1
        d = z1 - p0
        self.p0 = p0
        self.p1 = z2 - self.lambda1 * math.copysign(math.sqrt(abs(d)), d) if d != 0.0 else z2
        return z1, z2


@dataclass(frozen=True)
class FTEDOConfig:
    """Validated observer parameters: gains per channel and the vehicle model."""

    model: FinnedAUVModel
    lipschitz: tuple[float, ...]   # u, q, r, alpha, beta: the length is a rule of __post_init__
    kinematic_fin_feedthrough: bool
    gains: tuple[tuple[float, float, float], ...]        # (lambda0, lambda1, lambda2) per channel
    current: CurrentObserverConfig | None = None          # None: no current compensation

    def __post_init__(self) -> None:
        """Positive Lipschitz bounds and observer gains, one triple per channel (however the config is built)."""
        check_entries("lipschitz", self.lipschitz, OBSERVER_CHANNELS, "> 0")
        if len(self.gains) != len(OBSERVER_CHANNELS):
            msg = f"observer gains: {len(self.gains)} channels, expected {len(OBSERVER_CHANNELS)}"
            raise ParameterError(msg)
        for ch, g in zip(OBSERVER_CHANNELS, self.gains):
            check_entries(f"gains.{ch}", g, ("lambda0", "lambda1", "lambda2"), "> 0")   # eq. (17): lambda_i > 0

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: FinnedAUVModel) -> FTEDOConfig:
        """Build from a flat parameter mapping for ``model``; refuses non-positive factors and bounds
        (eq. (17): lambda_i > 0)."""
        p = resolve_parameters(FTEDO_PARAMETERS, given)
        factors = vector_parameter(p, "lambda_factors", 3, broadcast=False, rule="> 0")
        lips = tuple(check_positive(f"lipschitz.{ch}", p[f"lipschitz.{ch}"]) for ch in OBSERVER_CHANNELS)
        return cls(
            model=model,
            lipschitz=lips,
            kinematic_fin_feedthrough=p["kinematic_fin_feedthrough"],
            gains=tuple(levant_gains(L, factors) for L in lips),
            current=CurrentObserverConfig.from_parameters(p, model),
        )


class FTEDO:
    """The five FTEDOs of Table A1 driven by odometry and the applied actuators."""

    def __init__(self, config: FTEDOConfig) -> None:
        self.config = config
        self.model = config.model
        self._inertias = config.model.inertias
        rows = config.model.fin_effectiveness_per_u2()
        self._bv, self._bw, self._bq, self._br = rows
        self.channels = tuple(FTEDOChannel(*g, wrap=(ch == "beta"))
                              for ch, g in zip(OBSERVER_CHANNELS, config.gains))
        self.current = None if config.current is None else CurrentObserver(config.current)
        self.reset()

    def reset(self) -> None:
        """Forget the stamps and every observer state."""
        for ch in self.channels:
            ch.reset()
        self._stamps = StampOrder("observer")
        self._prev_known: tuple[float, float, float, float, float] | None = None   # at t_{k-1}, thrust-free
        self._prev_thrust_gain = 0.0
        self._current_offset: tuple[float, float, float] | None = None   # f(nu_r_hat) - f(nu) (u, q, r), t_{k-1}
        if self.current is not None:
            self.current.reset()

    def step(self, stamp_ns: Any, *, state: Sequence[float], fins: Sequence[float], thrust: Any,
             water_velocity: Sequence[float] | None = None) -> FTEDOOutput:
        """Estimates at ``stamp_ns`` from the state and the actuators the plant applied (fins at
        t_k, thrust held over the last period), and the body velocity through the water (u_r, v_r, w_r)
        where a DVL's water track gives it (module docstring).  Raises :class:`MessageRejected` (state
        unchanged) on non-finite inputs or a stamp not later than the previous one (the stamp and the
        thrust are typed Any because they are checked here)."""
        interval = self._stamps.check(stamp_ns)
        state = finite_vector("observer input state", state, 10)
        fins = finite_vector("observer input fins", fins, 4)
        applied_thrust = finite_scalar("observer input thrust", thrust)
        water = None if water_velocity is None else finite_vector("observer input water velocity", water_velocity, 3)
        theta, psi, u, v, w, q, r = state[3], state[4], state[5], state[6], state[7], state[8], state[9]
        dt = 0.0 if interval is None else interval
        current = self.current
        saved_current = None if current is None else current.snapshot()
        offset = None
        transfer = (0.0, 0.0, 0.0)
        if current is not None and (current.step(dt, state, fins) if water is None
                                    else current.measure(state, water)) != (0.0, 0.0, 0.0):
            f_ground = self.model.drift(state[5:10])
            nu_r = current.relative(state[5:10])
            f = self.model.drift(nu_r)
            offset = (f[0] - f_ground[0], f[3] - f_ground[3], f[4] - f_ground[4])
            ub, vb, wb = current.body_before
            nu = state[5:10]
            f_before = self.model.drift((nu[0] - ub, nu[1] - vb, nu[2] - wb, nu[3], nu[4]))
            transfer = (f[0] - f_before[0], f[3] - f_before[3], f[4] - f_before[4])
        else:
            f = self.model.drift(state[5:10])
        gu, _, _, gq, gr = self.model.input_gains
        bq, br = self._bq, self._br
        # the fins on the surge the allocator schedules them on: through the water where measured, else the ground's
        u_fins = u if water is None else water[0]
        u2 = u_fins * u_fins
        tq = u2 * (bq[0] * fins[0] + bq[1] * fins[1] + bq[2] * fins[2] + bq[3] * fins[3])
        tr = u2 * (br[0] * fins[0] + br[1] * fins[1] + br[2] * fins[2] + br[3] * fins[3])
        # known parts at t_k without the thrust (thrust is the same at both ends of the interval)
        u_pos = u if u > MIN_SURGE_FOR_ANGLES else MIN_SURGE_FOR_ANGLES
        known_alpha, known_beta = q, r / math.cos(theta)
        if self.config.kinematic_fin_feedthrough:
            # fins' direct part of alpha_dot and beta_dot: w_dot_fin = g_w tau_w, v_dot_fin = g_v tau_v
            _, gv, gw, _, _ = self.model.input_gains
            bv, bw = self._bv, self._bw
            w_dot = gw * u2 * (bw[0] * fins[0] + bw[1] * fins[1] + bw[2] * fins[2] + bw[3] * fins[3])
            v_dot = gv * u2 * (bv[0] * fins[0] + bv[1] * fins[1] + bv[2] * fins[2] + bv[3] * fins[3])
            h2 = u_pos * u_pos + w * w
            h = math.sqrt(h2)
            vt2 = h2 + v * v
            known_alpha -= u_pos * w_dot / h2
            known_beta += (v_dot * h - v * w * w_dot / h) / vt2
        known = (f[0], f[3] + gq * tq, f[4] + gr * tr, known_alpha, known_beta)
        theta_b = theta - math.atan(w / u_pos)
        psi_b = ssa(psi + math.atan(v / math.sqrt(u_pos * u_pos + w * w)))
        prev = self._prev_known
        if prev is None:
            m_u, m_q, m_r, m_alpha, m_beta = known
        else:
            m_u, m_q, m_r, m_alpha, m_beta = (0.5 * (prev[0] + known[0]), 0.5 * (prev[1] + known[1]),
                                              0.5 * (prev[2] + known[2]), 0.5 * (prev[3] + known[3]),
                                              0.5 * (prev[4] + known[4]))
        ch_u, ch_q, ch_r, ch_alpha, ch_beta = channels = self.channels
        saved = [ch.snapshot() for ch in channels]
        out = (ch_u.update(dt, m_u + gu * applied_thrust, u), ch_q.update(dt, m_q, q), ch_r.update(dt, m_r, r),
               ch_alpha.update(dt, m_alpha, theta_b), ch_beta.update(dt, m_beta, psi_b))
        if not (finite_state(known) and ch_u.finite() and ch_q.finite() and ch_r.finite() and ch_alpha.finite()
                and ch_beta.finite()):
            for ch, state in zip(channels, saved):     # a sample far outside any motion: refused, state kept
                ch.restore(state)
            if current is not None and saved_current is not None:
                current.restore(saved_current)
            msg = f"observer state would not be finite at {stamp_ns} ns (a sample far outside any motion): refused"
            raise MessageRejected(msg)
        if transfer != (0.0, 0.0, 0.0) and dt > 0.0:
            # bumpless transfer: what the new current estimate now explains in the model leaves the
            # differentiators' disturbance state, so the two are never counted twice (README)
            for ch, delta in zip((ch_u, ch_q, ch_r), transfer):
                ch.z1 -= delta
                ch.p0 -= delta
        self._prev_known = known
        self._stamps.accept(stamp_ns)
        result = self._output(stamp_ns, out)
        self._current_offset = offset
        return result

    def predict(self, stamp_ns: Any) -> FTEDOOutput | None:
        """The outputs :meth:`step` will give at ``stamp_ns`` (equal bit for bit, whatever the state
        measured then), or None before the first step or for a stamp not later than the last one."""
        stamp_ns = stamp_ns_of(stamp_ns)
        try:
            dt = self._stamps.check(stamp_ns)
        except MessageRejected:      # not later than the last step
            return None
        if dt is None:               # before the first step
            return None
        return self._output(stamp_ns, [ch.predict(dt) for ch in self.channels])

    def _output(self, stamp_ns: int, channel_outputs: Sequence[tuple[float, float]]) -> FTEDOOutput:
        iu, _, _, iq, ir = self._inertias
        (du, ddu), (dq, ddq), (dr, ddr), (da, dda), (db, ddb) = channel_outputs
        offset = self._current_offset
        if offset is not None:   # the current's model part, against the laws' model on the ground velocity
            du, dq, dr = du + offset[0], dq + offset[1], dr + offset[2]
        return named_tuple(FTEDOOutput, stamp_ns, du, dq, dr, iu * du, iq * dq, ir * dr, da, db, ddu, ddq, ddr, dda,
                           ddb)
