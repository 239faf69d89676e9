"""X-rudder allocation of seed 002 section 3.4: optimal allocation eq. (50)-(51) and the baselines'
pseudo-inverse with clipping.  Pure Python, no rclpy: the node and the in-process runner drive it.

Problem (eq. (50)), for the fin moment matrix B(u) of eq. (10) (rows tau_q, tau_r) of the vehicle's
fin model (:class:`XRudderModel`: the same fin geometry the plant integrates, injected by the vehicle's
roles)::

    min_delta  xi (tau_r - tau_r_d)^2 + xi (tau_q - tau_q_d)^2 + (1 - xi) delta^T delta
    s.t.       |delta_i| <= delta_max,   |delta_i - delta_prev_i| <= rate_max dt

The two bounds intersect into one box ``lo_i <= delta_i <= hi_i`` per fin.  The paper solves it with
SQP; for fixed u it is a strictly convex quadratic in four variables with box bounds, which
:func:`solve_box_qp` solves exactly with a primal active-set method in plain floats (a few
microseconds; no solver object is built, so nothing is rebuilt per call).

Weight, eq. (51) (the extraction lost the minus sign of the exponent; only the negative exponent keeps
xi inside [xi_min, xi_max])::

    xi = xi_min + (xi_max - xi_min) (1 - exp(-varpi sqrt(x_e^2 + y_e^2 + z_e^2)))

Deviations and choices (seed 002 is silent on them):

* The paper requires xi_min > 0; we accept 0 <= xi_min <= xi_max <= 1.  xi = 0 ignores the demand
  (delta = the feasible point closest to zero); xi = 1 makes the problem only positive
  semidefinite.  We then regularise minimally: the weight on delta^T delta is never below
  :data:`MIN_ENERGY_WEIGHT` (1e-9), which changes the cost by at most 1e-9 |delta|^2 (< 2e-9 for
  35 degree fins) and picks, among the least-squares optima, the one of smallest norm.
* Defaults xi_min = 0.5, xi_max = 0.99, varpi = 1.0 1/m.  The unsaturated torque shortfall is
  (1 - xi) / (xi lambda + 1 - xi) with lambda = 4 b^2 u^4 the eigenvalue of B B^T (b = 2.1744):
  at u = 1.2 m/s and zero tracking error this is 2.5 % (an energy saving the torque controllers'
  robust terms absorb), at 3 m error (xi = 0.97) under 0.1 %.
* dt of the rate bound is the difference between consecutive input stamps (the first call uses the
  ``control_period`` parameter); stamps must increase strictly.
* Thrust (ours, ``marine_vehicles/xauv/README.md``): with ``limit_thrust`` the propeller command is
  clipped to the vehicle's max_thrust (6.48 N), so a thruster driver never receives more than it can do; the
  excess is ``unallocated_thrust`` (on diagnostics).  On by default; false passes the law's demand
  through as before (the plant clips identically, so the trajectories are the same either way).
* u = 0 gives B = 0: the optimum is the projection of 0 onto the box.  Demands of one channel only
  (the other 0) are ordinary demands; nothing divides by a demand, so no NaN can arise.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple, Protocol

from allocator_node.box_qp import solve_box_qp
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import all_finite, finite_scalar, named_tuple
from marine_msgs_py.parameters import ParameterSpec, check_positive, resolve_parameters
from marine_msgs_py.stamps import StampOrder
from marine_msgs_py.timeutil import ns_from_seconds

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = [
    "ALLOCATION_PARAMETERS", "AllocationResult", "METHODS", "XRudderAllocator", "XRudderAllocatorConfig",
    "XRudderModel", "adaptive_weight", "fin_box", "pseudo_inverse_allocation",
]

METHODS = ("optimal", "pseudo_inverse")

_FINS = (0, 1, 2, 3)

ALLOCATION_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("method", "optimal",
                  "allocation method: 'optimal' (eq. (50)) or 'pseudo_inverse' (baselines, clipped)",
                  read_only=True),
    ParameterSpec("xi_min", 0.5, "eq. (51): weight of the torque error at zero tracking error", 0.0, 1.0),
    ParameterSpec("xi_max", 0.99, "eq. (51): weight of the torque error at large tracking error", 0.0, 1.0),
    ParameterSpec("varpi", 1.0, "eq. (51): growth rate of xi with the position error norm (1/m)", 0.0, 1e6),
    ParameterSpec("control_period", 0.02, "dt (s) of the fin rate bound on the first call", 1e-4, 10.0, read_only=True),
    ParameterSpec("rate_limit", True, "intersect the fin rate bound rate_max * dt with the angle bound"),
    ParameterSpec("initial_fins", [0.0] * 4, "fin angles (rad) before the first call (rate bound origin)"),
    ParameterSpec("limit_thrust", True,
                  "command thrust within +-max_thrust of the vehicle description (false: pass the demand through)"),
)


class XRudderModel(Protocol):
    """What the allocation needs of a vehicle's four X-rudder fins and propeller."""

    @property
    def max_fin_angle(self) -> float:
        """|delta_i| <= max_fin_angle (rad)."""

    @property
    def max_fin_rate(self) -> float:
        """|delta_i_dot| <= max_fin_rate (rad/s)."""

    @property
    def max_thrust(self) -> float:
        """|X_T| <= max_thrust (N)."""

    def fin_moment_matrix(self, u: float) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """Rows (tau_q, tau_r) of eq. (10) at surge ``u``: the 2 x 4 matrix B(u)."""


def adaptive_weight(position_error_norm: float, xi_min: float, xi_max: float, varpi: float) -> float:
    """xi of eq. (51) for the position error norm sqrt(x_e^2 + y_e^2 + z_e^2) (m)."""
    return xi_min + (xi_max - xi_min) * (1.0 - math.exp(-varpi * position_error_norm))


def fin_box(
    previous: Sequence[float], max_angle: float, max_rate: float, dt: float, *, rate_limit: bool = True,
) -> tuple[list[float], list[float]]:
    """Per-fin bounds (lo, hi): the angle box intersected with the rate box around ``previous``.

    ``previous`` is first clipped into the angle box, so the intersection is never empty.
    """
    low = -max_angle
    if not rate_limit:
        return [low] * len(previous), [max_angle] * len(previous)
    reach = max_rate * dt
    inside = [min(max(p, low), max_angle) for p in previous]
    return [max(low, p - reach) for p in inside], [min(max_angle, p + reach) for p in inside]


def pseudo_inverse_allocation(
    B: Sequence[Sequence[float]], tau_d: Sequence[float], lo: Sequence[float], hi: Sequence[float],
) -> tuple[list[float], list[int]]:
    """Baselines' allocation: delta = B^+ tau_d (Moore-Penrose), then clipped into the box.

    B^+ = B^T (B B^T)^+ with the 2x2 pseudo-inverse taken by eigen-decomposition, so a rank-deficient
    B (u = 0) gives delta = clip(0).  Returns ``(delta, active)`` as :func:`solve_box_qp`.
    """
    bq, br = B[0], B[1]
    a = sum(v * v for v in bq)
    b = sum(p * q for p, q in zip(bq, br))
    d = sum(v * v for v in br)
    # Eigen-decomposition of the symmetric 2x2 [[a, b], [b, d]].
    mean = 0.5 * (a + d)
    rad = math.hypot(0.5 * (a - d), b)
    l1, l2 = mean + rad, mean - rad
    tol = 1e-12 * max(l1, 0.0)
    if b != 0.0 or a != d:
        # Eigenvector of l1: (l1 - d, b) or (b, l1 - a), whichever is better conditioned.
        v1 = (l1 - d, b) if abs(l1 - d) >= abs(l1 - a) else (b, l1 - a)
        norm = math.hypot(v1[0], v1[1])
        v1 = (v1[0] / norm, v1[1] / norm)
    else:
        v1 = (1.0, 0.0)
    v2 = (-v1[1], v1[0])
    tq, tr = float(tau_d[0]), float(tau_d[1])
    y1 = y2 = 0.0
    for lam, v in ((l1, v1), (l2, v2)):
        if lam > tol and lam > 0.0:
            s = (v[0] * tq + v[1] * tr) / lam
            y1 += s * v[0]
            y2 += s * v[1]
    x: list[float] = []
    active: list[int] = []
    for i in range(4):
        raw = bq[i] * y1 + br[i] * y2
        if raw <= lo[i]:
            x.append(lo[i])
            active.append(-1)
        elif raw >= hi[i]:
            x.append(hi[i])
            active.append(1)
        else:
            x.append(raw)
            active.append(0)
    return x, active


@dataclass(frozen=True)
class XRudderAllocatorConfig:
    """Validated allocator parameters; the fin model is the vehicle's (injected), not a copy."""

    model: XRudderModel
    method: str
    xi_min: float
    xi_max: float
    varpi: float
    control_period_ns: int
    rate_limit: bool
    initial_fins: tuple[float, ...]   # 4 angles: the length is a rule of __post_init__
    limit_thrust: bool = True

    def __post_init__(self) -> None:
        """Refuses invalid values naming the rule broken (however the config is built)."""
        if self.method not in METHODS:
            msg = f"parameter 'method' = {self.method!r} breaks the rule method in {METHODS}"
            raise ParameterError(msg)
        if not 0.0 <= self.xi_min <= self.xi_max <= 1.0:
            msg = (f"parameters 'xi_min' = {self.xi_min}, 'xi_max' = {self.xi_max} break the rule "
                   f"0 <= xi_min <= xi_max <= 1")
            raise ParameterError(msg)
        check_positive("varpi", self.varpi)
        check_positive("control_period", self.control_period_ns)
        max_angle = self.model.max_fin_angle
        if len(self.initial_fins) != 4 or any(not abs(f) <= max_angle for f in self.initial_fins):
            msg = (f"parameter 'initial_fins' = {self.initial_fins} breaks the rule: 4 angles with "
                   f"|delta_i| <= max_angle = {max_angle:.6f} rad")
            raise ParameterError(msg)
        check_positive("max_thrust", self.model.max_thrust)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: XRudderModel) -> XRudderAllocatorConfig:
        """Build from a flat parameter mapping for the fins of ``model`` (checked in ``__post_init__``)."""
        p = resolve_parameters(ALLOCATION_PARAMETERS, given)
        check_positive("control_period", p["control_period"])
        initial = p["initial_fins"]
        if len(initial) != 4:
            msg = f"parameter 'initial_fins' = {initial} breaks the rule: 4 angles"
            raise ParameterError(msg)
        return cls(
            model=model,
            method=p["method"],
            xi_min=p["xi_min"],
            xi_max=p["xi_max"],
            varpi=p["varpi"],
            control_period_ns=ns_from_seconds(p["control_period"]),
            rate_limit=p["rate_limit"],
            initial_fins=(initial[0], initial[1], initial[2], initial[3]),
            limit_thrust=p["limit_thrust"],
        )


class AllocationResult(NamedTuple):
    """Output of one :meth:`XRudderAllocator.allocate` call (nothing accumulates across calls; a
    NamedTuple: made once per control step)."""

    stamp_ns: int
    fins: tuple[float, float, float, float]          # rad
    achieved: tuple[float, float]                    # (tau_q, tau_r) = B(u) fins, N m
    unallocated: tuple[float, float]                 # demand - achieved, N m
    saturated: tuple[int, int, int, int]             # -1 / +1 on lower / upper bound, 0 free
    xi: float                                        # weight of eq. (51) used (1.0 for the pseudo-inverse)
    dt: float                                        # s, of the rate bound
    iterations: int                                  # active-set iterations (0: pseudo-inverse)
    thrust: float = 0.0                              # N: the propeller command (clipped with limit_thrust)
    unallocated_thrust: float = 0.0                  # N: thrust demand - thrust command


class XRudderAllocator:
    """Stateful allocator: keeps the previous fins and stamp for the rate bound."""

    def __init__(self, config: XRudderAllocatorConfig) -> None:
        self.config = config
        self._max_angle = config.model.max_fin_angle
        self._max_rate = config.model.max_fin_rate
        initial = config.initial_fins
        self._previous: tuple[float, float, float, float] = (initial[0], initial[1], initial[2], initial[3])
        self._stamps = StampOrder("allocation")

    @property
    def previous_fins(self) -> tuple[float, float, float, float]:
        """Fin angles of the last call (or the initial fins): the origin of the rate bound."""
        return self._previous

    def reset(self, fins: Sequence[float] | None = None) -> None:
        """Forget the stamp and restart from ``fins`` (default: the configured initial fins)."""
        if fins is None:
            initial = self.config.initial_fins
            start = (initial[0], initial[1], initial[2], initial[3])
        else:
            values = [float(f) for f in fins]
            if len(values) != 4 or not all(math.isfinite(f) and abs(f) <= self._max_angle for f in values):
                msg = f"reset fins {fins!r} must be 4 finite angles within +-{self._max_angle:.6f} rad"
                raise ParameterError(msg)
            start = (values[0], values[1], values[2], values[3])
        self._previous = start
        self._stamps.reset()

    def weight(self, position_error_norm: float) -> float:
        """xi of eq. (51) with the configured xi_min, xi_max, varpi."""
        cfg = self.config
        return adaptive_weight(position_error_norm, cfg.xi_min, cfg.xi_max, cfg.varpi)

    def allocate(self, stamp_ns: Any, tau_q_d: Any, tau_r_d: Any, u: Any, position_error_norm: Any, *,
                 thrust_demand: Any = 0.0) -> AllocationResult:
        """Fin angles for the demanded (tau_q_d, tau_r_d) (N m, FRD) at surge speed u (m/s), and the
        propeller command for ``thrust_demand`` X_T (N): clipped to +-max_thrust with ``limit_thrust``,
        the rest reported as ``unallocated_thrust`` (the law keeps its unsaturated demand: the RBFNN
        compensator of eq. (48)-(49) works on it inside the law).

        Raises :class:`MessageRejected` (state unchanged) on NaN/Inf or non-numeric inputs, finite inputs so
        large that the allocation overflows, a negative error norm, or a stamp not later than the previous
        call's.  The inputs are typed Any because
        they are checked here: a compiled build would otherwise reject a non-float with a TypeError
        before the check.
        """
        interval = self._stamps.check(stamp_ns)
        q_d = finite_scalar("allocation input tau_q_d", tau_q_d)
        r_d = finite_scalar("allocation input tau_r_d", tau_r_d)
        speed = finite_scalar("allocation input u", u)
        distance = finite_scalar("allocation input position_error_norm", position_error_norm)
        demand = finite_scalar("allocation input thrust_demand", thrust_demand)
        limit = self.config.model.max_thrust if self.config.limit_thrust else math.inf
        thrust = min(max(demand, -limit), limit)
        if distance < 0.0:
            msg = f"allocation input position_error_norm = {distance} must be >= 0"
            raise MessageRejected(msg)
        dt = self.config.control_period_ns * 1e-9 if interval is None else interval
        lo, hi = fin_box(self._previous, self._max_angle, self._max_rate, dt, rate_limit=self.config.rate_limit)
        B = self.config.model.fin_moment_matrix(speed)
        tau_d = (q_d, r_d)
        if self.config.method == "optimal":
            xi = self.weight(distance)
            x, active, iterations = solve_box_qp(B, tau_d, xi, lo, hi)
        else:
            xi = 1.0
            x, active = pseudo_inverse_allocation(B, tau_d, lo, hi)
            iterations = 0
        fins = (x[0], x[1], x[2], x[3])
        bq, br = B
        achieved_q = bq[0] * x[0] + bq[1] * x[1] + bq[2] * x[2] + bq[3] * x[3]
        achieved_r = br[0] * x[0] + br[1] * x[1] + br[2] * x[2] + br[3] * x[3]
        if not all_finite((*fins, achieved_q, achieved_r)):   # finite inputs that overflow
            msg = (f"allocation of (tau_q_d, tau_r_d) = ({q_d:g}, {r_d:g}) N m at u = {speed:g} m/s overflows: "
                   "demand or speed out of any physical range")
            raise MessageRejected(msg)
        self._previous = fins
        self._stamps.accept(stamp_ns)
        return named_tuple(AllocationResult, stamp_ns, fins, (achieved_q, achieved_r),
                           (q_d - achieved_q, r_d - achieved_r), (active[0], active[1], active[2], active[3]), xi,
                           dt, iterations, thrust, demand - thrust)   # positional: the field order of AllocationResult
