"""X-rudder allocation of seed 002 section 3.4: optimal allocation eq. (50)-(51) and the baselines'
pseudo-inverse with clipping.  Pure Python, no rclpy: the node and the in-process runner drive it.

Problem (eq. (50)), for the fin moment matrix B(u) of eq. (10) (rows tau_q, tau_r; read from the
same :class:`~marine_vehicles.xauv.description.FinGeometry` as the plant, through
:meth:`~marine_vehicles.xauv.model.XAUVModel.fin_moment_matrix`)::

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
* u = 0 gives B = 0: the optimum is the projection of 0 onto the box.  Demands of one channel only
  (the other 0) are ordinary demands; nothing divides by a demand, so no NaN can arise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

from marine_vehicles.xauv.description import FinGeometry, load_xauv_description
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import finite_scalar, stamp_ns_of
from marine_msgs_py.parameters import ParameterSpec, check_positive, resolve_parameters, vehicle_file_parameter
from marine_msgs_py.timeutil import ns_from_seconds
from marine_vehicles.xauv.model import XAUVModel

__all__ = [
    "ALLOCATION_PARAMETERS", "AllocationResult", "MIN_ENERGY_WEIGHT", "METHODS", "PARAMETERS",
    "XAUVAllocator", "XAUVAllocatorConfig", "adaptive_weight", "allocation_cost", "fin_box",
    "pseudo_inverse_allocation", "solve_box_qp",
]

METHODS = ("optimal", "pseudo_inverse")

#: Smallest weight of delta^T delta used by the solver (the minimal regularisation at xi = 1).
MIN_ENERGY_WEIGHT = 1e-9

_MAX_ITERATIONS = 40
_FINS = (0, 1, 2, 3)

ALLOCATION_PARAMETERS: tuple[ParameterSpec, ...] = (
    vehicle_file_parameter("xauv.yaml", "fin geometry and limits"),
    ParameterSpec("method", "optimal", "allocation method: 'optimal' (eq. (50)) or 'pseudo_inverse' (baselines, clipped)"),
    ParameterSpec("xi_min", 0.5, "eq. (51): weight of the torque error at zero tracking error", 0.0, 1.0),
    ParameterSpec("xi_max", 0.99, "eq. (51): weight of the torque error at large tracking error", 0.0, 1.0),
    ParameterSpec("varpi", 1.0, "eq. (51): growth rate of xi with the position error norm (1/m)", 0.0, 1e6),
    ParameterSpec("control_period", 0.02, "dt (s) of the fin rate bound on the first call", 1e-4, 10.0),
    ParameterSpec("rate_limit", True, "intersect the fin rate bound rate_max * dt with the angle bound"),
    ParameterSpec("initial_fins", [0.0] * 4, "fin angles (rad) before the first call (rate bound origin)"),
)
PARAMETERS = ALLOCATION_PARAMETERS


def adaptive_weight(position_error_norm: float, xi_min: float, xi_max: float, varpi: float) -> float:
    """xi of eq. (51) for the position error norm sqrt(x_e^2 + y_e^2 + z_e^2) (m)."""
    return xi_min + (xi_max - xi_min) * (1.0 - math.exp(-varpi * position_error_norm))


def fin_box(
    previous: Sequence[float], max_angle: float, max_rate: float, dt: float, *, rate_limit: bool = True,
) -> tuple[list[float], list[float]]:
    """Per-fin bounds (lo, hi): the angle box intersected with the rate box around ``previous``.

    ``previous`` is first clipped into the angle box, so the intersection is never empty.
    """
    lo: list[float] = []
    hi: list[float] = []
    reach = max_rate * dt
    for p in previous:
        p = min(max(p, -max_angle), max_angle)
        if rate_limit:
            lo.append(max(-max_angle, p - reach))
            hi.append(min(max_angle, p + reach))
        else:
            lo.append(-max_angle)
            hi.append(max_angle)
    return lo, hi


def allocation_cost(
    B: Sequence[Sequence[float]], tau_d: Sequence[float], delta: Sequence[float], xi: float,
) -> float:
    """J of eq. (50) (without regularisation) for rows B = (B_q, B_r) and demand (tau_q_d, tau_r_d)."""
    cost = 0.0
    for row, t in zip(B, tau_d):
        e = sum(b * d for b, d in zip(row, delta)) - t
        cost += xi * e * e
    return cost + (1.0 - xi) * sum(d * d for d in delta)


def solve_box_qp(
    B: Sequence[Sequence[float]],
    tau_d: Sequence[float],
    xi: float,
    lo: Sequence[float],
    hi: Sequence[float],
    start: Sequence[float] | None = None,
) -> tuple[list[float], list[int], int]:
    """Exact minimiser of eq. (50) over the box lo <= delta <= hi (4 fins, 2 torque rows B = (B_q, B_r)).

    Returns ``(delta, active, iterations)``: ``active[i]`` is -1 / +1 when fin i ends on its lower /
    upper bound (saturated: angle or rate), 0 when free.

    Method: primal active-set in plain floats.  With the fins of a set A fixed at bounds and F the
    free ones, stationarity c delta_F + xi B_F^T (B delta - tau_d) = 0 (c = 1 - xi) is solved in
    closed form (:func:`_candidate`, a 2x2 adjugate).  A candidate outside the box is cut at the
    first bound it crosses (that fin joins A); at a feasible candidate the multipliers of A are
    checked (KKT) and the most negative one leaves A.  The first guess of A is the set of fins the
    clipped unconstrained optimum saturates (``start`` overrides the first point).  The cost is
    strictly convex (c >= MIN_ENERGY_WEIGHT), so the method ends at the unique optimum; an
    enumeration of all 81 active sets backs it up should it ever stall.
    """
    c = 1.0 - xi
    if c < MIN_ENERGY_WEIGHT:
        c = MIN_ENERGY_WEIGHT
    bq, br = B[0], B[1]
    tq, tr = float(tau_d[0]), float(tau_d[1])
    # Per-solve constants: |b_i|^2 and the 2x2 minors m_ij = bq_i br_j - br_i bq_j (Cauchy-Binet).
    nb = [bq[0] * bq[0] + br[0] * br[0], bq[1] * bq[1] + br[1] * br[1],
          bq[2] * bq[2] + br[2] * br[2], bq[3] * bq[3] + br[3] * br[3]]
    m01 = bq[0] * br[1] - br[0] * bq[1]
    m02 = bq[0] * br[2] - br[0] * bq[2]
    m03 = bq[0] * br[3] - br[0] * bq[3]
    m12 = bq[1] * br[2] - br[1] * bq[2]
    m13 = bq[1] * br[3] - br[1] * bq[3]
    m23 = bq[2] * br[3] - br[2] * bq[3]
    minor = [[0.0, m01, m02, m03], [-m01, 0.0, m12, m13], [-m02, -m12, 0.0, m23], [-m03, -m13, -m23, 0.0]]
    # Tolerances relative to the problem's scale.
    tol_x = 1e-13 * (1.0 + max(map(abs, lo)) + max(map(abs, hi)))
    nb_max = max(nb)
    tol_g = 1e-12 * (c + xi * (nb_max + math.sqrt(nb_max) * (abs(tq) + abs(tr))))
    fixed = [hi[i] - lo[i] <= tol_x for i in _FINS]
    active = [-1 if f else 0 for f in fixed]
    if start is None:
        if any(fixed):
            x = _candidate(bq, br, tq, tr, xi, c, nb, minor, active, lo, hi)
        else:   # all fins free: _candidate unrolled (the common first guess)
            k0, k1, k2, k3 = (br[0] * tq - bq[0] * tr, br[1] * tq - bq[1] * tr,
                              br[2] * tq - bq[2] * tr, br[3] * tq - bq[3] * tr)
            scale = xi / (c * c + c * xi * (nb[0] + nb[1] + nb[2] + nb[3])
                          + xi * xi * (m01 * m01 + m02 * m02 + m03 * m03 + m12 * m12 + m13 * m13 + m23 * m23))
            x = [scale * (c * (bq[0] * tq + br[0] * tr) + xi * (m01 * k1 + m02 * k2 + m03 * k3)),
                 scale * (c * (bq[1] * tq + br[1] * tr) + xi * (-m01 * k0 + m12 * k2 + m13 * k3)),
                 scale * (c * (bq[2] * tq + br[2] * tr) + xi * (-m02 * k0 - m12 * k1 + m23 * k3)),
                 scale * (c * (bq[3] * tq + br[3] * tr) + xi * (-m03 * k0 - m13 * k1 - m23 * k2))]
        clipped = False
        for i in _FINS:
            if active[i]:
                continue
            if x[i] <= lo[i]:
                x[i] = lo[i]
                active[i] = -1
                clipped = True
            elif x[i] >= hi[i]:
                x[i] = hi[i]
                active[i] = 1
                clipped = True
        if not clipped and not any(fixed):
            return x, active, 1   # the unconstrained optimum is inside the box
    else:
        x = [lo[i] if fixed[i] else min(max(float(start[i]), lo[i]), hi[i]) for i in _FINS]
    iterations = 0
    while iterations < _MAX_ITERATIONS:
        iterations += 1
        if active[0] and active[1] and active[2] and active[3]:
            cand = x   # every fin on a bound (common under the rate bound): nothing to solve
        else:
            cand = _candidate(bq, br, tq, tr, xi, c, nb, minor, active, lo, hi)
        # Step toward the candidate, stopping at the first bound crossed.
        alpha = 1.0
        block = -1
        side = 0
        for i in _FINS:
            if active[i]:
                continue
            ci = cand[i]
            if ci > hi[i] + tol_x:
                step = (hi[i] - x[i]) / (ci - x[i])
                if step < alpha:
                    alpha, block, side = step, i, 1
            elif ci < lo[i] - tol_x:
                step = (lo[i] - x[i]) / (ci - x[i])
                if step < alpha:
                    alpha, block, side = step, i, -1
        if block >= 0:
            if alpha < 0.0:
                alpha = 0.0
            for i in _FINS:
                if not active[i]:
                    xi_new = x[i] + alpha * (cand[i] - x[i])
                    x[i] = lo[i] if xi_new < lo[i] else (hi[i] if xi_new > hi[i] else xi_new)
            active[block] = side
            x[block] = hi[block] if side > 0 else lo[block]
            continue
        for i in _FINS:
            ci = cand[i]
            x[i] = lo[i] if ci < lo[i] else (hi[i] if ci > hi[i] else ci)
        # KKT: multipliers of the active bounds, from grad_i = c x_i + xi b_i.(B x - tau_d).
        rq = bq[0] * x[0] + bq[1] * x[1] + bq[2] * x[2] + bq[3] * x[3] - tq
        rr = br[0] * x[0] + br[1] * x[1] + br[2] * x[2] + br[3] * x[3] - tr
        worst = -tol_g
        leave = -1
        for i in _FINS:
            a = active[i]
            if not a or fixed[i]:
                continue
            grad = c * x[i] + xi * (bq[i] * rq + br[i] * rr)
            lam = grad if a < 0 else -grad
            if lam < worst:
                worst, leave = lam, i
        if leave < 0:
            return x, active, iterations
        active[leave] = 0
    x = _enumerate(bq, br, tq, tr, xi, c, nb, minor, lo, hi, tol_x)
    return x, _bound_flags(x, lo, hi), iterations


def _candidate(
    bq: Sequence[float], br: Sequence[float], tq: float, tr: float, xi: float, c: float,
    nb: Sequence[float], minor: Sequence[Sequence[float]], active: Sequence[int],
    lo: Sequence[float], hi: Sequence[float],
) -> list[float]:
    """Minimiser of eq. (50) with the fins of ``active`` fixed at their bounds (no other bound).

    With e = tau_d - B_A delta_A and G = B_F B_F^T, delta_F = xi B_F^T (c I + xi G)^-1 e.  Written
    with the adjugate and Cauchy-Binet, det(c I + xi G) = c^2 + c xi tr G + xi^2 sum_{i<j} m_ij^2 and
    delta_i = xi [c b_i.e + xi sum_j m_ij (b_j x e)] / det, where b_j x e = br_j e_q - bq_j e_r.  It
    stays exact when free columns are (nearly) parallel and c is tiny (xi = 1): no large
    intermediate cancels, unlike the plain 2x2 inverse.  det >= c^2 > 0: no division by zero.
    """
    eq, er = tq, tr
    cand = [0.0, 0.0, 0.0, 0.0]
    free = []
    trace = 0.0
    for i in _FINS:
        a = active[i]
        if a:
            xa = lo[i] if a < 0 else hi[i]
            cand[i] = xa
            eq -= bq[i] * xa
            er -= br[i] * xa
        else:
            free.append(i)
            trace += nb[i]
    cross = [br[0] * eq - bq[0] * er, br[1] * eq - bq[1] * er, br[2] * eq - bq[2] * er, br[3] * eq - bq[3] * er]
    sum_m2 = 0.0
    rows = []
    for i in free:
        row = minor[i]
        rows.append(row)
        for j in free:
            if j > i:
                sum_m2 += row[j] * row[j]
    scale = xi / (c * c + c * xi * trace + xi * xi * sum_m2)
    for i, row in zip(free, rows):
        acc = 0.0
        for j in free:
            acc += row[j] * cross[j]
        cand[i] = scale * (c * (bq[i] * eq + br[i] * er) + xi * acc)
    return cand


def _bound_flags(x: Sequence[float], lo: Sequence[float], hi: Sequence[float]) -> list[int]:
    return [-1 if x[i] <= lo[i] else (1 if x[i] >= hi[i] else 0) for i in range(4)]


def _enumerate(
    bq: Sequence[float], br: Sequence[float], tq: float, tr: float, xi: float, c: float,
    nb: Sequence[float], minor: Sequence[Sequence[float]],
    lo: Sequence[float], hi: Sequence[float], tol_x: float,
) -> list[float]:
    """Best feasible stationary point over all 3^4 active sets (safety net of :func:`solve_box_qp`)."""
    best: list[float] = [min(max(0.0, lo[i]), hi[i]) for i in _FINS]
    best_cost = math.inf
    for code in range(81):
        active = [(code // 3 ** i) % 3 - 1 for i in _FINS]
        x = _candidate(bq, br, tq, tr, xi, c, nb, minor, active, lo, hi)
        if any(x[i] < lo[i] - tol_x or x[i] > hi[i] + tol_x for i in _FINS):
            continue
        x = [min(max(x[i], lo[i]), hi[i]) for i in _FINS]
        cost = allocation_cost((bq, br), (tq, tr), x, xi) + (c - (1.0 - xi)) * sum(v * v for v in x)
        if cost < best_cost:
            best, best_cost = x, cost
    return best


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
class XAUVAllocatorConfig:
    """Validated allocator parameters; the fin geometry is the vehicle description's, not a copy."""

    fins: FinGeometry
    model: XAUVModel
    method: str
    xi_min: float
    xi_max: float
    varpi: float
    control_period_ns: int
    rate_limit: bool
    initial_fins: tuple[float, float, float, float]

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> "XAUVAllocatorConfig":
        """Build from a flat parameter mapping; refuses invalid values naming the rule broken."""
        p = resolve_parameters(ALLOCATION_PARAMETERS, given)
        method = p["method"]
        if method not in METHODS:
            msg = f"parameter 'method' = {method!r} breaks the rule method in {METHODS}"
            raise ParameterError(msg)
        xi_min, xi_max = p["xi_min"], p["xi_max"]
        if not 0.0 <= xi_min <= xi_max <= 1.0:
            msg = (f"parameters 'xi_min' = {xi_min}, 'xi_max' = {xi_max} break the rule "
                   f"0 <= xi_min <= xi_max <= 1")
            raise ParameterError(msg)
        varpi = check_positive("varpi", p["varpi"])
        check_positive("control_period", p["control_period"])
        description = load_xauv_description(p["vehicle_file"] or None)
        fins = description.fins
        initial = p["initial_fins"]
        if len(initial) != 4 or any(abs(f) > fins.max_angle for f in initial):
            msg = (f"parameter 'initial_fins' = {initial} breaks the rule: 4 angles with "
                   f"|delta_i| <= max_angle = {fins.max_angle:.6f} rad")
            raise ParameterError(msg)
        return cls(
            fins=fins,
            model=XAUVModel(description),
            method=method,
            xi_min=xi_min,
            xi_max=xi_max,
            varpi=varpi,
            control_period_ns=ns_from_seconds(p["control_period"]),
            rate_limit=p["rate_limit"],
            initial_fins=(initial[0], initial[1], initial[2], initial[3]),
        )


@dataclass(frozen=True)
class AllocationResult:
    """Output of one :meth:`XAUVAllocator.allocate` call (nothing accumulates across calls)."""

    stamp_ns: int
    fins: tuple[float, float, float, float]          # rad
    achieved: tuple[float, float]                    # (tau_q, tau_r) = B(u) fins, N m
    unallocated: tuple[float, float]                 # demand - achieved, N m
    saturated: tuple[int, int, int, int]             # -1 / +1 on lower / upper bound, 0 free
    xi: float                                        # weight of eq. (51) used (1.0 for the pseudo-inverse)
    dt: float                                        # s, of the rate bound
    iterations: int                                  # active-set iterations (0: pseudo-inverse)


class XAUVAllocator:
    """Stateful allocator: keeps the previous fins and stamp for the rate bound."""

    def __init__(self, config: XAUVAllocatorConfig) -> None:
        self.config = config
        self._max_angle = config.fins.max_angle
        self._max_rate = config.fins.max_rate
        self._previous: tuple[float, float, float, float] = config.initial_fins
        self._stamp_ns: int | None = None

    @property
    def previous_fins(self) -> tuple[float, float, float, float]:
        """Fin angles of the last call (or the initial fins): the origin of the rate bound."""
        return self._previous

    def reset(self, fins: Sequence[float] | None = None) -> None:
        """Forget the stamp and restart from ``fins`` (default: the configured initial fins)."""
        if fins is None:
            start = self.config.initial_fins
        else:
            values = [float(f) for f in fins]
            if len(values) != 4 or not all(math.isfinite(f) and abs(f) <= self._max_angle for f in values):
                msg = f"reset fins {fins!r} must be 4 finite angles within +-{self._max_angle:.6f} rad"
                raise ParameterError(msg)
            start = (values[0], values[1], values[2], values[3])
        self._previous = start
        self._stamp_ns = None

    def weight(self, position_error_norm: float) -> float:
        """xi of eq. (51) with the configured xi_min, xi_max, varpi."""
        cfg = self.config
        return adaptive_weight(position_error_norm, cfg.xi_min, cfg.xi_max, cfg.varpi)

    def allocate(
        self, stamp_ns: int, tau_q_d: float, tau_r_d: float, u: float, position_error_norm: float,
    ) -> AllocationResult:
        """Fin angles for the demanded (tau_q_d, tau_r_d) (N m, FRD) at surge speed u (m/s).

        Raises :class:`MessageRejected` (state unchanged) on NaN/Inf inputs, a negative error norm, or
        a stamp not later than the previous call's.
        """
        stamp_ns = stamp_ns_of(stamp_ns)
        tau_q_d = finite_scalar("allocation input tau_q_d", tau_q_d)
        tau_r_d = finite_scalar("allocation input tau_r_d", tau_r_d)
        u = finite_scalar("allocation input u", u)
        position_error_norm = finite_scalar("allocation input position_error_norm", position_error_norm)
        if position_error_norm < 0.0:
            msg = f"allocation input position_error_norm = {position_error_norm} must be >= 0"
            raise MessageRejected(msg)
        if self._stamp_ns is None:
            dt_ns = self.config.control_period_ns
        else:
            dt_ns = stamp_ns - self._stamp_ns
            if dt_ns <= 0:
                msg = f"allocation stamp {stamp_ns} ns is not later than the previous one ({self._stamp_ns} ns)"
                raise MessageRejected(msg)
        dt = dt_ns * 1e-9
        lo, hi = fin_box(self._previous, self._max_angle, self._max_rate, dt, rate_limit=self.config.rate_limit)
        B = self.config.model.fin_moment_matrix(u)
        tau_d = (tau_q_d, tau_r_d)
        if self.config.method == "optimal":
            xi = self.weight(position_error_norm)
            x, active, iterations = solve_box_qp(B, tau_d, xi, lo, hi)
        else:
            xi = 1.0
            x, active = pseudo_inverse_allocation(B, tau_d, lo, hi)
            iterations = 0
        fins = (x[0], x[1], x[2], x[3])
        bq, br = B
        achieved_q = bq[0] * x[0] + bq[1] * x[1] + bq[2] * x[2] + bq[3] * x[3]
        achieved_r = br[0] * x[0] + br[1] * x[1] + br[2] * x[2] + br[3] * x[3]
        self._previous = fins
        self._stamp_ns = stamp_ns
        return AllocationResult(
            stamp_ns=stamp_ns,
            fins=fins,
            achieved=(achieved_q, achieved_r),
            unallocated=(tau_q_d - achieved_q, tau_r_d - achieved_r),
            saturated=(active[0], active[1], active[2], active[3]),
            xi=xi,
            dt=dt,
            iterations=iterations,
        )
