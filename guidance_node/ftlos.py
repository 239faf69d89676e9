"""Guidance core of seed 002 section 3.2: FTLOS eq. (22) and the finite-time kinematic law eq. (20).

Inputs per control step (stamp t_k, integer ns): the 5-DOF state (from ``odom``), the reference
sample (from :mod:`guidance_node.path_reference`, same stamp) and the kinematic disturbance
estimates D_alpha_hat, D_beta_hat (``disturbance/kinematic_estimate``, same stamp).  Output:
the virtual commands (u_d, q_d, r_d) of eq. (20) and their time derivatives, which the dynamics
laws (31), (41), (45) need and which the paper never defines.

Law, with e_theta = theta_e - theta_FTLOS, e_psi = ssa(psi_e - psi_FTLOS) (signs restored, NED;
``marine_vehicles/xauv/README.md``, deviations)::

    theta_FTLOS = +atan((z_e + sig^r4(z_e)) / Delta_z)                               (22)
    psi_FTLOS   = -atan((y_e + sig^r5(y_e)) / Delta_y)
    u_d = (U_p - k1 x_e - k2 sig^r1(x_e)) cos(beta) cos(alpha) / (cos(psi_e) cos(theta_e))   (20)
    q_d = -D_alpha + cs2 U_p + theta_FTLOS_dot - k3 e_theta - k4 sig^r2(e_theta)
          + eps z_e v_t (sin theta_e - sin theta_FTLOS) / e_theta
    r_d = cos(theta) (-D_beta + cs1 U_p + psi_FTLOS_dot - k5 e_psi - k6 sig^r3(e_psi)
          - eps y_e v_t cos(theta_e) (sin psi_e - sin psi_FTLOS) / e_psi)

``eps`` (parameter ``position_weight``) is our redesign: V1 of eq. (23) with its position part
weighted, V1 = eps/2 (x_e^2 + y_e^2 + z_e^2) + 1/2 e_theta^2 + 1/2 e_psi^2.  The proof of
Proposition 1 goes through unchanged (every position term of eq. (24)-(29) gets the factor eps,
the x_e cross-curvature terms still cancel), and the cross terms that close the position loop
through the angle loop are scaled by eps.  eps = 1 is the paper's law read literally.
theta_FTLOS_dot and psi_FTLOS_dot are analytic (chain rule with the exact z_e_dot, y_e_dot of
:func:`marine_msgs_py.serret_frenet.tracking_errors`).  Classical LOS (``los_law = 'los'``, for the
baselines) drops the sig terms of eq. (22).

Speed bounds (ours, ``marine_vehicles/xauv/README.md``): with ``speed_bounds = 'relative_to_path'`` (the
default) u_d is clipped to [lo, max(lo, min(u_d_max, speed_ratio_max u_p))] with lo = min(u_d_min,
max(u_d_floor, speed_ratio_min u_p)): the absolute clip [u_d_min, u_d_max] (the fins' u^2 authority), lowered
on a path too slow for it, so a vehicle ahead of a path at or below u_d_min can still fall back; on paths
faster than u_d_min / speed_ratio_min (all the paper cases) it is the absolute clip itself.  u_p = U_p cos(beta)
cos(alpha) / (cos(psi_e) cos(theta_e)) is the surge eq. (20) asks to hold the path speed U_p: the ratios bound
the speed along the path, so a vehicle crabbing across a current (its surge well below its speed over ground)
can still fall back.  ``'absolute'`` keeps [u_d_min, u_d_max] on every path.

Command derivatives (the paper never defines them): each command c_k goes through a first-order lag
y_k = y_{k-1} + (1 - exp(-dt/T)) (c_k - y_{k-1}) and the derivative sent is (y_k - y_{k-1}) / dt,
the exact derivative of the lagged command's linear interpolation (a raw backward difference
made the fins chatter).  T = ``command_filter_time_constant``.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import all_finite, finite_scalar, finite_vector, named_tuple, require_finite, sig, ssa
from marine_msgs_py.parameters import (
    ParameterSpec,
    check_in_open_unit_interval,
    check_positive,
    resolve_parameters,
)
from marine_msgs_py.serret_frenet import PathSample, TrackingErrors, tracking_errors
from marine_msgs_py.stamps import StampOrder

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = [
    "FTLOSGuidance", "FTLOSGuidanceConfig", "GUIDANCE_PARAMETERS", "LOS_LAWS", "SPEED_BOUNDS", "GuidanceOutput",
    "sin_difference_quotient",
]

LOS_LAWS = ("ftlos", "los")

#: How u_d is bounded: 'relative_to_path' (default; the absolute clip, lowered on slow paths so a vehicle
#: ahead can fall back, :meth:`FTLOSGuidance.relative_speed_bounds`) or 'absolute' [u_d_min, u_d_max].
SPEED_BOUNDS = ("absolute", "relative_to_path")

#: |z_e|, |y_e| floor (m) inside d/dz of sig^r(z) = r |z|^(r-1), which is infinite at 0.
SIG_DERIVATIVE_FLOOR = 1e-6

GUIDANCE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("los_law", "ftlos", "'ftlos' (eq. (22)) or classical 'los' (baselines)", read_only=True),
    ParameterSpec("k1", 0.05, "eq. (20) surge: linear gain on x_e (Table 4)"),
    ParameterSpec("k2", 0.105, "eq. (20) surge: gain on sig^r1(x_e) (Table 4)"),
    ParameterSpec("k3", 0.1225, "eq. (20) pitch: linear gain on theta_e - theta_FTLOS (Table 4)"),
    ParameterSpec("k4", 0.0228, "eq. (20) pitch: gain on sig^r2 (Table 4)"),
    ParameterSpec("k5", 0.0168, "eq. (20) yaw: linear gain on psi_e - psi_FTLOS (Table 4)"),
    ParameterSpec("k6", 0.031, "eq. (20) yaw: gain on sig^r3 (Table 4)"),
    ParameterSpec("r1", 0.95, "eq. (20) exponent of x_e (Table 4)"),
    ParameterSpec("r2", 0.95, "eq. (20) exponent of the pitch error (Table 4)"),
    ParameterSpec("r3", 0.95, "eq. (20) exponent of the yaw error (Table 4)"),
    ParameterSpec("r4", 0.98, "eq. (22) exponent of z_e (Table 4)"),
    ParameterSpec("r5", 0.98, "eq. (22) exponent of y_e (Table 4)"),
    ParameterSpec("delta_y", 9.702, "eq. (22) look-ahead Delta_y (m) (Table 4)"),
    ParameterSpec("delta_z", 5.267, "eq. (22) look-ahead Delta_z (m) (Table 4)"),
    ParameterSpec("xi1", 10.0, "eq. (27) Young constant xi_1 of the proof (rule k3 - 1/(2 xi1) > 0)"),
    ParameterSpec("xi2", 60.0, "eq. (27) Young constant xi_2 of the proof (rule k5 - 1/(2 xi2) > 0)"),
    ParameterSpec("position_weight", 0.01, "eps: weight of the position part of V1 (redesign; 1 = paper literal)",
                  0.0, 1.0),
    ParameterSpec("command_filter_time_constant", 0.05, "T (s) of the lag giving u_d_dot, q_d_dot, r_d_dot",
                  0.0, 100.0),
    ParameterSpec("u_d_min", 1.0, "lower clip of u_d (m/s): keeps alpha, beta and the fins' u^2 authority defined"),
    ParameterSpec("u_d_max", 2.0, "upper clip of u_d (m/s): the speed the 6.48 N thrust can hold"),
    ParameterSpec("speed_bounds", "relative_to_path",
                  "u_d bounds: 'relative_to_path' (u_d_min lowered on slow paths) or 'absolute' [u_d_min, u_d_max]"),
    ParameterSpec("speed_ratio_min", 0.85,
                  "relative_to_path: the lower clip is at most this multiple of the surge that holds U_p (a vehicle "
                  "ahead falls back)",
                  0.0, 1.0),
    ParameterSpec("speed_ratio_max", 1.6,
                  "relative_to_path: upper bound of u_d as a multiple of the surge that holds U_p", 1.0, 100.0),
    ParameterSpec("u_d_floor", 0.5,
                  "relative_to_path: absolute lower bound of u_d (m/s): the fins' u^2 authority floor", 0.0, 100.0),
    ParameterSpec("use_kinematic_estimate", True,
                  "feed D_alpha_hat, D_beta_hat into q_d, r_d (0 when false: no observer needed)"),
    ParameterSpec("heading_cosine_floor", 0.1, "floor of cos(psi_e) cos(theta_e) in the u_d denominator", 0.0, 1.0),
)


def sin_difference_quotient(a: float, b: float) -> float:
    """(sin a - sin b) / (a - b), continuous at a = b where it equals cos a (note after eq. (20))."""
    h = 0.5 * (a - b)
    if abs(h) < 1e-8:
        return math.cos(0.5 * (a + b)) * (1.0 - h * h / 6.0)
    return math.cos(0.5 * (a + b)) * math.sin(h) / h


@dataclass(frozen=True)
class FTLOSGuidanceConfig:
    """Validated guidance gains (Table 4) and our documented additions."""

    los_law: str
    k1: float
    k2: float
    k3: float
    k4: float
    k5: float
    k6: float
    r1: float
    r2: float
    r3: float
    r4: float
    r5: float
    delta_y: float
    delta_z: float
    xi1: float
    xi2: float
    position_weight: float
    command_filter_time_constant: float
    u_d_min: float
    u_d_max: float
    speed_bounds: str
    speed_ratio_min: float
    speed_ratio_max: float
    u_d_floor: float
    use_kinematic_estimate: bool
    heading_cosine_floor: float

    def __post_init__(self) -> None:
        """Refuses gains that break the paper's conditions (however the config is built)."""
        if self.los_law not in LOS_LAWS:
            msg = f"parameter 'los_law' = {self.los_law!r} breaks the rule los_law in {LOS_LAWS}"
            raise ParameterError(msg)
        for k in ("k1", "k2", "k3", "k4", "k5", "k6"):
            check_positive(k, getattr(self, k))                 # eq. (20): k_i > 0
        for r in ("r1", "r2", "r3", "r4", "r5"):
            check_in_open_unit_interval(r, getattr(self, r))    # eq. (20), (22): 0 < r_i < 1
        check_positive("delta_y", self.delta_y)    # eq. (22): Delta_y > 0
        check_positive("delta_z", self.delta_z)    # eq. (22): Delta_z > 0
        check_positive("xi1", self.xi1)
        check_positive("xi2", self.xi2)
        if not self.k3 - 1.0 / (2.0 * self.xi1) > 0.0:
            msg = (f"parameters 'k3' = {self.k3}, 'xi1' = {self.xi1} break the rule k3 - 1/(2 xi1) > 0 "
                   f"(eq. (28))")
            raise ParameterError(msg)
        if not self.k5 - 1.0 / (2.0 * self.xi2) > 0.0:
            msg = (f"parameters 'k5' = {self.k5}, 'xi2' = {self.xi2} break the rule k5 - 1/(2 xi2) > 0 "
                   f"(eq. (28))")
            raise ParameterError(msg)
        if not 0.0 < self.position_weight <= 1.0:
            msg = (f"parameter 'position_weight' = {self.position_weight} breaks the rule "
                   f"0 < position_weight <= 1 (V1 must stay positive definite)")
            raise ParameterError(msg)
        if not 0.0 < self.u_d_min < self.u_d_max:
            msg = (f"parameters 'u_d_min' = {self.u_d_min}, 'u_d_max' = {self.u_d_max} break the rule "
                   f"0 < u_d_min < u_d_max")
            raise ParameterError(msg)
        if self.speed_bounds not in SPEED_BOUNDS:
            msg = (f"parameter 'speed_bounds' = {self.speed_bounds!r} breaks the rule speed_bounds in "
                   f"{SPEED_BOUNDS}")
            raise ParameterError(msg)
        if not 0.0 < self.u_d_floor < self.u_d_max:
            msg = (f"parameters 'u_d_floor' = {self.u_d_floor}, 'u_d_max' = {self.u_d_max} break the rule "
                   f"0 < u_d_floor < u_d_max")
            raise ParameterError(msg)
        check_positive("speed_ratio_min", self.speed_ratio_min)
        check_positive("heading_cosine_floor", self.heading_cosine_floor)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> FTLOSGuidanceConfig:
        """Build from a flat parameter mapping (checked in ``__post_init__``)."""
        p = resolve_parameters(GUIDANCE_PARAMETERS, given)
        return cls(**{name.replace(".", "_"): p[name] for name in (s.name for s in GUIDANCE_PARAMETERS)})


class GuidanceOutput(NamedTuple):
    """One guidance step: commands of eq. (20), their derivatives, the LOS angles, the errors."""

    stamp_ns: int
    u_d: float
    q_d: float
    r_d: float
    u_d_dot: float
    q_d_dot: float
    r_d_dot: float
    theta_los: float
    psi_los: float
    errors: TrackingErrors


class FTLOSGuidance:
    """FTLOS guidance and finite-time kinematic law; keeps only the command filter state."""

    def __init__(self, config: FTLOSGuidanceConfig) -> None:
        self.config = config
        self.reset()

    def reset(self) -> None:
        """Forget the last stamp and the command filter state."""
        self._stamps = StampOrder("guidance")
        self._lagged: tuple[float, float, float] | None = None
        self._filter_gain = (math.nan, 1.0)   # (dt, 1 - exp(-dt / T)) of the last interval (T fixed)

    def relative_speed_bounds(self, path_surge: float) -> tuple[float, float]:
        """u_d bounds of ``speed_bounds = 'relative_to_path'`` for u_p (m/s), the surge that holds the path
        speed (module docstring): lower min(u_d_min, max(u_d_floor, speed_ratio_min u_p)) (the absolute clip,
        lowered where it would keep a vehicle ahead from falling back, never below the fin-authority floor),
        upper min(u_d_max, speed_ratio_max u_p) (upper >= lower)."""
        c = self.config
        lo = min(c.u_d_min, max(c.u_d_floor, c.speed_ratio_min * path_surge))
        hi = min(c.u_d_max, c.speed_ratio_max * path_surge)
        return lo, max(lo, hi)

    def _los(self, e: float, e_dot: float, r: float, delta: float) -> tuple[float, float]:
        """atan(g(e)/delta) and its time derivative; g = e + sig^r(e) (FTLOS) or e (LOS)."""
        if self.config.los_law == "ftlos":
            g = e + sig(e, r)
            a = abs(e) if abs(e) > SIG_DERIVATIVE_FLOOR else SIG_DERIVATIVE_FLOOR
            dg = 1.0 + r * a ** (r - 1.0)
        else:
            g = e
            dg = 1.0
        ratio = g / delta
        return math.atan(ratio), dg / delta / (1.0 + ratio * ratio) * e_dot

    def step(self, stamp_ns: Any, state: Sequence[float], ref: Any, d_alpha: Any, d_beta: Any) -> GuidanceOutput:
        """Commands (u_d, q_d, r_d) of eq. (20) and derivatives at ``stamp_ns`` for the reference
        sample ``ref`` (a PathSample) and the kinematic estimates D_alpha, D_beta.

        Raises :class:`MessageRejected` (state unchanged) on non-finite inputs or a stamp not later
        than the previous one.  The scalar inputs are typed Any because they are checked here.
        """
        interval = self._stamps.check(stamp_ns)
        state = finite_vector("guidance state", state, 10)
        if not isinstance(ref, PathSample):
            msg = f"guidance reference {ref!r} is not a PathSample"
            raise MessageRejected(msg)
        require_finite(ref, "guidance reference")
        alpha_estimate = finite_scalar("kinematic disturbance estimate D_alpha", d_alpha)
        beta_estimate = finite_scalar("kinematic disturbance estimate D_beta", d_beta)
        if not self.config.use_kinematic_estimate:
            alpha_estimate = beta_estimate = 0.0
        c = self.config
        e = tracking_errors(state, ref)
        theta_los, theta_los_dot = self._los(e.z_e, e.z_e_dot, c.r4, c.delta_z)
        psi_los, psi_los_dot = self._los(e.y_e, e.y_e_dot, c.r5, c.delta_y)
        psi_los, psi_los_dot = -psi_los, -psi_los_dot
        e_th = e.theta_e - theta_los
        e_ps = ssa(e.psi_e - psi_los)
        eps = c.position_weight
        # eq. (20), surge
        cos_theta_e = math.cos(e.theta_e)
        denom = math.cos(e.psi_e) * cos_theta_e
        if denom < c.heading_cosine_floor:
            denom = c.heading_cosine_floor
        cos_beta, cos_alpha = math.cos(e.beta), math.cos(e.alpha)
        u_d = (e.U_p - c.k1 * e.x_e - c.k2 * sig(e.x_e, c.r1)) * cos_beta * cos_alpha / denom
        if c.speed_bounds == "absolute":
            lo, hi = c.u_d_min, c.u_d_max
        else:   # the surge that holds the path speed U_p in this crab and heading error (module docstring)
            lo, hi = self.relative_speed_bounds(e.U_p * cos_beta * cos_alpha / denom)
        if u_d < lo:
            u_d = lo
        elif u_d > hi:
            u_d = hi
        # eq. (20), pitch
        q_d = (-alpha_estimate + e.cs2 * e.U_p + theta_los_dot - c.k3 * e_th - c.k4 * sig(e_th, c.r2)
               + eps * e.z_e * e.v_t * sin_difference_quotient(e.theta_e, theta_los))
        # eq. (20), yaw
        r_d = math.cos(state[3]) * (
            -beta_estimate + e.cs1 * e.U_p + psi_los_dot - c.k5 * e_ps - c.k6 * sig(e_ps, c.r3)
            - eps * e.y_e * e.v_t * cos_theta_e * sin_difference_quotient(e.psi_e, psi_los))
        # command derivatives through the first-order lag
        if self._lagged is None or interval is None:
            lagged = (u_d, q_d, r_d)
            rates = (0.0, 0.0, 0.0)
        else:
            dt = interval
            last_dt, gain = self._filter_gain
            if dt != last_dt:   # the same gain for every interval of the same length
                T = c.command_filter_time_constant
                gain = 1.0 - math.exp(-dt / T) if T > 0.0 else 1.0
                self._filter_gain = (dt, gain)
            y0, y1, y2 = self._lagged
            lagged = (y0 + gain * (u_d - y0), y1 + gain * (q_d - y1), y2 + gain * (r_d - y2))
            rates = ((lagged[0] - y0) / dt, (lagged[1] - y1) / dt, (lagged[2] - y2) / dt)
        if not all_finite((*lagged, *rates, theta_los, psi_los, theta_los_dot, psi_los_dot, e.theta_d, e.psi_d,
                           e.theta_d_dot, e.psi_d_dot)):   # finite inputs far outside any motion: refused
            msg = f"guidance commands would not be finite at {stamp_ns} ns (a sample far outside any motion): refused"
            raise MessageRejected(msg)
        self._lagged = lagged
        self._stamps.accept(stamp_ns)
        return named_tuple(GuidanceOutput, stamp_ns, u_d, q_d, r_d, rates[0], rates[1], rates[2],
                           e.theta_d + theta_los, e.psi_d + psi_los, e)
