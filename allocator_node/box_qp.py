"""The exact solver of the fin allocation problem of seed 002 eq. (50) (see :mod:`allocator_node.x_rudder`).

For fixed u the problem is a strictly convex quadratic in the four fin angles with box bounds;
:func:`solve_box_qp` solves it exactly with a primal active-set method in plain floats (a few
microseconds, no solver object, so nothing is rebuilt per call).  Pure Python, no rclpy.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = ["MIN_ENERGY_WEIGHT", "allocation_cost", "solve_box_qp"]

#: Smallest weight of delta^T delta used by the solver (the minimal regularisation at xi = 1).
MIN_ENERGY_WEIGHT = 1e-9

_MAX_ITERATIONS = 40
_FINS = (0, 1, 2, 3)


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
    # Tolerance relative to the problem's scale (that of the gradient below: only the iterations need it).
    tol_x = 1e-13 * (1.0 + max(map(abs, lo)) + max(map(abs, hi)))
    fixed = [hi[i] - lo[i] <= tol_x for i in _FINS]
    active = [-1 if f else 0 for f in fixed]
    minor = None    # the antisymmetric matrix of the m_ij, built when _candidate needs it
    if start is None:
        if any(fixed):
            minor = _minor_matrix(m01, m02, m03, m12, m13, m23)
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
    if minor is None:
        minor = _minor_matrix(m01, m02, m03, m12, m13, m23)
    nb_max = max(nb)
    tol_g = 1e-12 * (c + xi * (nb_max + math.sqrt(nb_max) * (abs(tq) + abs(tr))))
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


def _minor_matrix(m01: float, m02: float, m03: float, m12: float, m13: float, m23: float) -> list[list[float]]:
    """The 4x4 antisymmetric matrix of the minors m_ij (i < j given)."""
    return [[0.0, m01, m02, m03], [-m01, 0.0, m12, m13], [-m02, -m12, 0.0, m23], [-m03, -m13, -m23, 0.0]]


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
