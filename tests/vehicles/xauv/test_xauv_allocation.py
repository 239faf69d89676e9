"""Unit tests of the XAUV fin allocation core (seed 002 eq. (50)-(51)); no rclpy."""

from __future__ import annotations

import math
import random

import numpy as np
import pytest
from hypothesis import given, seed, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.optimize import minimize

from allocator_node.box_qp import MIN_ENERGY_WEIGHT, _candidate, _enumerate, allocation_cost, solve_box_qp
from allocator_node.x_rudder import (
    XRudderAllocator,
    XRudderAllocatorConfig,
    adaptive_weight,
    fin_box,
    pseudo_inverse_allocation,
)
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.model import XAUVModel

MODEL = XAUVModel(load_xauv_description())
CONFIG = XRudderAllocatorConfig.from_parameters({}, MODEL)
MAX_ANGLE = MODEL.max_fin_angle
MAX_RATE = MODEL.max_fin_rate
PERIOD_NS = CONFIG.control_period_ns


def regularised_cost(B, tau, x, xi):
    """The cost the solver minimises: eq. (50) with the energy weight floored at MIN_ENERGY_WEIGHT."""
    c = max(1.0 - xi, MIN_ENERGY_WEIGHT)
    return allocation_cost(B, tau, x, xi) + (c - (1.0 - xi)) * float(np.dot(x, x))


def slsqp(B, tau, xi, lo, hi):
    Bn, t = np.asarray(B, dtype=float), np.asarray(tau, dtype=float)
    c = max(1.0 - xi, MIN_ENERGY_WEIGHT)

    def cost(d):
        e = Bn @ d - t
        return xi * e @ e + c * d @ d

    def jac(d):
        return 2.0 * xi * Bn.T @ (Bn @ d - t) + 2.0 * c * d

    x0 = np.clip(np.zeros(4), lo, hi)
    res = minimize(cost, x0, jac=jac, bounds=list(zip(lo, hi)), method="SLSQP",
                   options={"ftol": 1e-15, "maxiter": 500})
    return res.x, cost(res.x)


def assert_in_box(x, lo, hi):
    for xi_, lo_, hi_ in zip(x, lo, hi):
        assert lo_ <= xi_ <= hi_


def assert_kkt(B, tau, xi, lo, hi, x, tol=1e-9):
    """First-order optimality of a box QP: projected gradient vanishes."""
    Bn, t = np.asarray(B), np.asarray(tau)
    c = max(1.0 - xi, MIN_ENERGY_WEIGHT)
    g = xi * Bn.T @ (Bn @ np.asarray(x) - t) + c * np.asarray(x)
    scale = 1.0 + np.abs(Bn).max() * (np.abs(Bn).max() + np.abs(t).max())
    for i in range(4):
        if hi[i] - lo[i] <= 1e-13:
            continue
        if x[i] <= lo[i]:
            assert g[i] >= -tol * scale
        elif x[i] >= hi[i]:
            assert g[i] <= tol * scale
        else:
            assert abs(g[i]) <= tol * scale


# --- geometry: one home --------------------------------------------------------------------

def test_moment_matrix_is_the_plants():
    description = load_xauv_description()
    assert CONFIG.model is MODEL and MODEL.description.fins == description.fins
    rows = description.fins.effectiveness_per_u2()
    B = MODEL.fin_moment_matrix(1.5)
    assert_allclose(B[0], [2.25 * v for v in rows[2]])
    assert_allclose(B[1], [2.25 * v for v in rows[3]])
    # the sign table (README.md, "Fins"): tau_q (+b, -b, -b, +b), tau_r (+b, +b, -b, -b) with b = 2.1744.
    assert_allclose(np.sign(rows[2]), [1, -1, -1, 1])
    assert_allclose(np.sign(rows[3]), [1, 1, -1, -1])
    assert_allclose(abs(rows[2][0]), 2.1744, rtol=2e-3)


# --- eq. (51) ------------------------------------------------------------------------------

def test_adaptive_weight_eq51():
    assert adaptive_weight(0.0, 0.3, 0.9, 2.0) == pytest.approx(0.3)
    assert adaptive_weight(1e6, 0.3, 0.9, 2.0) == pytest.approx(0.9)
    e = 0.7
    assert adaptive_weight(e, 0.3, 0.9, 2.0) == pytest.approx(0.3 + 0.6 * (1.0 - math.exp(-1.4)))
    values = [adaptive_weight(e, 0.3, 0.9, 2.0) for e in np.linspace(0, 5, 50)]
    assert all(b >= a for a, b in zip(values, values[1:]))


# --- exactness -----------------------------------------------------------------------------

def test_unsaturated_closed_form():
    """Inside the box the optimum is (xi B^T B + (1 - xi) I)^-1 xi B^T tau_d."""
    u, xi = 1.3, 0.7
    B = np.asarray(MODEL.fin_moment_matrix(u))
    tau = np.array([0.8, -0.5])
    expected = np.linalg.solve(xi * B.T @ B + (1.0 - xi) * np.eye(4), xi * B.T @ tau)
    lo, hi = [-MAX_ANGLE] * 4, [MAX_ANGLE] * 4
    x, active, _ = solve_box_qp(B.tolist(), tau, xi, lo, hi)
    assert_allclose(x, expected, rtol=1e-12, atol=1e-15)
    assert active == [0, 0, 0, 0]
    # The X geometry: the minimum-energy solution is antisymmetric in opposite fins.
    assert_allclose(x[0], -x[2], atol=1e-15)
    assert_allclose(x[1], -x[3], atol=1e-15)


def test_hand_computed_saturated_case():
    """Symmetric pitch demand, all fins saturated at the angle limit."""
    u = 1.5
    B = MODEL.fin_moment_matrix(u)
    lo, hi = [-MAX_ANGLE] * 4, [MAX_ANGLE] * 4
    x, active, _ = solve_box_qp(B, (100.0, 0.0), 0.9, lo, hi)
    assert_allclose(x, [MAX_ANGLE, -MAX_ANGLE, -MAX_ANGLE, MAX_ANGLE], rtol=0, atol=1e-15)
    assert active == [1, -1, -1, 1]


def test_matches_slsqp_on_random_cases():
    rng = random.Random(20220913)
    worst = 0.0
    for _ in range(2500):
        u = rng.choice([0.0, rng.uniform(0.0, 0.3), rng.uniform(0.3, 2.5)])
        B = MODEL.fin_moment_matrix(u)
        tau = [rng.uniform(-8.0, 8.0), rng.uniform(-8.0, 8.0)]
        k = rng.random()
        if k < 0.15:
            tau[0] = 0.0
        elif k < 0.3:
            tau[1] = 0.0
        xi = rng.choice([0.0, 1.0, rng.random(), rng.uniform(0.5, 0.99)])
        prev = [rng.uniform(-MAX_ANGLE, MAX_ANGLE) for _ in range(4)]
        dt = rng.choice([0.02, 0.2, 1.0, 10.0])
        lo, hi = fin_box(prev, MAX_ANGLE, MAX_RATE, dt)
        x, _, _ = solve_box_qp(B, tau, xi, lo, hi)
        assert all(math.isfinite(v) for v in x)
        assert_in_box(x, lo, hi)
        _, ref = slsqp(B, tau, xi, lo, hi)
        ours = regularised_cost(B, tau, x, xi)
        assert ours <= ref + 1e-6 * (1.0 + abs(ref))
        worst = max(worst, ours - ref)
    assert worst < 1e-9


def test_warm_start_and_enumeration_agree():
    rng = random.Random(7)
    for _ in range(300):
        B = MODEL.fin_moment_matrix(rng.uniform(0.0, 2.5))
        tau = (rng.gauss(0.0, 4.0), rng.gauss(0.0, 4.0))
        xi = rng.choice([1.0, rng.random()])
        prev = [rng.uniform(-MAX_ANGLE, MAX_ANGLE) for _ in range(4)]
        lo, hi = fin_box(prev, MAX_ANGLE, MAX_RATE, rng.choice([0.02, 1.0, 10.0]))
        x0, _, _ = solve_box_qp(B, tau, xi, lo, hi)
        x1, _, _ = solve_box_qp(B, tau, xi, lo, hi, start=prev)
        c = max(1.0 - xi, MIN_ENERGY_WEIGHT)
        nb = [B[0][i] ** 2 + B[1][i] ** 2 for i in range(4)]
        minor = [[B[0][i] * B[1][j] - B[1][i] * B[0][j] for j in range(4)] for i in range(4)]
        x2 = _enumerate(B[0], B[1], tau[0], tau[1], xi, c, nb, minor, lo, hi, 1e-13)
        j0, j1, j2 = (regularised_cost(B, tau, x, xi) for x in (x0, x1, x2))
        assert j0 == pytest.approx(j2, rel=1e-12, abs=1e-12)
        assert j1 == pytest.approx(j2, rel=1e-12, abs=1e-12)
        assert_kkt(B, tau, xi, lo, hi, x0)


def test_candidate_exact_with_parallel_free_columns_at_xi_one():
    """Fins 2 and 4 have parallel columns: the free pair must still fit the demand exactly."""
    B = MODEL.fin_moment_matrix(1.86)
    active = [-1, 0, 1, 0]
    lo, hi = [0.3556, -0.5, -0.37, -0.5], [0.53, 0.5, -0.198, 0.5]
    c = MIN_ENERGY_WEIGHT
    nb = [B[0][i] ** 2 + B[1][i] ** 2 for i in range(4)]
    minor = [[B[0][i] * B[1][j] - B[1][i] * B[0][j] for j in range(4)] for i in range(4)]
    x = _candidate(B[0], B[1], -3.7, -1.7, 1.0, c, nb, minor, active, lo, hi)
    # Stationarity in the free directions: b_i . (B x - tau) ~ 0 up to c x_i.
    r = np.asarray(B) @ np.asarray(x) - np.array([-3.7, -1.7])
    for i in (1, 3):
        g = c * x[i] + (B[0][i] * r[0] + B[1][i] * r[1])
        assert abs(g) < 1e-10
    # The 1e-9 energy weight picks (nearly) the minimum-norm split; B's rounding (the columns are
    # parallel only to 1e-16) is amplified by 1/c, so only roughly.
    assert x[1] == pytest.approx(-x[3], rel=1e-3)


# --- special inputs ------------------------------------------------------------------------

@pytest.mark.parametrize("method", ["optimal", "pseudo_inverse"])
def test_zero_speed_gives_closest_feasible_point_to_zero(method):
    alloc = XRudderAllocator(XRudderAllocatorConfig.from_parameters(
        {"method": method, "initial_fins": [0.5, -0.5, 0.001, 0.0]}, MODEL))
    res = alloc.allocate(0, 3.0, -2.0, 0.0, 1.0)
    reach = MAX_RATE * PERIOD_NS * 1e-9
    assert_allclose(res.fins, [0.5 - reach, -0.5 + reach, 0.0, 0.0], atol=1e-15)
    assert res.achieved == (0.0, 0.0)
    assert res.unallocated == (3.0, -2.0)
    assert res.saturated[:2] == (-1, 1)


@pytest.mark.parametrize("method", ["optimal", "pseudo_inverse"])
@pytest.mark.parametrize("demand", [(0.4, 0.0), (0.0, -0.4), (0.0, 0.0), (0.4, 0.3)])
def test_partial_demands_are_met_without_nan(method, demand):
    alloc = XRudderAllocator(XRudderAllocatorConfig.from_parameters(
        {"method": method, "xi_min": 1.0, "xi_max": 1.0, "rate_limit": False}, MODEL))
    res = alloc.allocate(0, demand[0], demand[1], 1.5, 0.0)
    assert all(math.isfinite(v) for v in (*res.fins, *res.achieved, *res.unallocated))
    assert_allclose(res.achieved, demand, atol=1e-9)
    assert_allclose(res.unallocated, (0.0, 0.0), atol=1e-9)


@pytest.mark.parametrize("method", ["optimal", "pseudo_inverse"])
def test_infeasible_demand_saturates(method):
    alloc = XRudderAllocator(XRudderAllocatorConfig.from_parameters({"method": method, "rate_limit": False}, MODEL))
    res = alloc.allocate(0, 0.0, 500.0, 1.2, 50.0)
    assert all(math.isfinite(v) for v in res.fins)
    assert all(abs(f) <= MAX_ANGLE for f in res.fins)
    assert_allclose(res.fins, [MAX_ANGLE, MAX_ANGLE, -MAX_ANGLE, -MAX_ANGLE], atol=1e-12)
    assert res.unallocated[1] > 400.0
    assert res.unallocated[1] == pytest.approx(500.0 - res.achieved[1])


def test_optimal_beats_clipped_pseudo_inverse_when_saturated():
    """The baselines' allocator is suboptimal in eq. (50)'s cost once the box is active."""
    rng = random.Random(3)
    worse = 0
    for _ in range(200):
        B = MODEL.fin_moment_matrix(rng.uniform(0.8, 2.0))
        tau = (rng.gauss(0.0, 6.0), rng.gauss(0.0, 6.0))
        prev = [rng.uniform(-0.3, 0.3) for _ in range(4)]
        lo, hi = fin_box(prev, MAX_ANGLE, MAX_RATE, 0.02)
        x_opt, _, _ = solve_box_qp(B, tau, 1.0, lo, hi)
        x_pinv, _ = pseudo_inverse_allocation(B, tau, lo, hi)
        j_opt, j_pinv = allocation_cost(B, tau, x_opt, 1.0), allocation_cost(B, tau, x_pinv, 1.0)
        assert j_opt <= j_pinv + 1e-9
        worse += j_pinv > 1.01 * j_opt
    assert worse > 20


def test_pseudo_inverse_matches_numpy():
    rng = np.random.default_rng(5)
    big = [1e12] * 4
    for k in range(200):
        B = rng.normal(size=(2, 4))
        if k % 4 == 0:
            B[1] = -3.0 * B[0]
        if k % 17 == 0:
            B[:] = 0.0
        tau = rng.normal(size=2)
        x, _ = pseudo_inverse_allocation(B.tolist(), tau.tolist(), [-v for v in big], big)
        assert_allclose(x, np.linalg.pinv(B) @ tau, atol=1e-11)


# --- bounds and rate limits (hypothesis) ---------------------------------------------------

finite = st.floats(min_value=-50.0, max_value=50.0, allow_nan=False)


@seed(1297)
@settings(max_examples=150, deadline=None, derandomize=True)
@given(
    demands=st.lists(st.tuples(finite, finite, st.floats(0.0, 3.0), st.floats(0.0, 20.0),
                               st.integers(1, 10 ** 9)), min_size=1, max_size=8),
    method=st.sampled_from(["optimal", "pseudo_inverse"]),
    xi=st.tuples(st.floats(0.0, 1.0), st.floats(0.0, 1.0)),
)
def test_bounds_and_rates_always_hold(demands, method, xi):
    xi_min, xi_max = sorted(xi)
    alloc = XRudderAllocator(XRudderAllocatorConfig.from_parameters(
        {"method": method, "xi_min": xi_min, "xi_max": xi_max}, MODEL))
    stamp = 0
    previous = alloc.previous_fins
    first = True
    for tq, tr, u, err, step_ns in demands:
        stamp += step_ns
        res = alloc.allocate(stamp, tq, tr, u, err)
        dt = PERIOD_NS * 1e-9 if first else step_ns * 1e-9
        first = False
        assert res.dt == pytest.approx(dt)
        for f, p in zip(res.fins, previous):
            assert math.isfinite(f)
            assert abs(f) <= MAX_ANGLE
            assert abs(f - p) <= MAX_RATE * dt * (1.0 + 1e-12) + 1e-15
        assert xi_min - 1e-12 <= res.xi <= xi_max + 1e-12 or method == "pseudo_inverse"
        assert_allclose(np.add(res.achieved, res.unallocated), (tq, tr), atol=1e-9)
        previous = res.fins


# --- stepping, state, rejection ------------------------------------------------------------

def test_rate_dt_from_stamps_and_reset():
    alloc = XRudderAllocator(CONFIG)
    r0 = alloc.allocate(1_000_000_000, 0.0, 5.0, 1.5, 10.0)
    assert r0.dt == pytest.approx(PERIOD_NS * 1e-9)
    assert max(abs(f) for f in r0.fins) == pytest.approx(MAX_RATE * PERIOD_NS * 1e-9)
    r1 = alloc.allocate(1_100_000_000, 0.0, 5.0, 1.5, 10.0)
    assert r1.dt == pytest.approx(0.1)
    assert max(abs(a - b) for a, b in zip(r1.fins, r0.fins)) == pytest.approx(MAX_RATE * 0.1)
    assert alloc.previous_fins == r1.fins
    alloc.reset()
    assert alloc.previous_fins == (0.0, 0.0, 0.0, 0.0)
    r2 = alloc.allocate(0, 0.0, 5.0, 1.5, 10.0)   # after reset an earlier stamp is fine
    assert r2.fins == r0.fins
    alloc.reset([0.1, 0.1, 0.1, 0.1])
    assert alloc.previous_fins == (0.1, 0.1, 0.1, 0.1)
    with pytest.raises(ParameterError):
        alloc.reset([1.0, 0.0, 0.0, 0.0])


@pytest.mark.parametrize("bad", [
    (math.nan, 0.0, 1.0, 0.0), (0.0, math.inf, 1.0, 0.0), (0.0, 0.0, -math.inf, 0.0),
    (0.0, 0.0, 1.0, math.nan), (0.0, 0.0, 1.0, -1.0),
])
def test_rejects_non_finite_inputs_and_keeps_state(bad):
    alloc = XRudderAllocator(CONFIG)
    good = alloc.allocate(10, 1.0, 1.0, 1.5, 1.0)
    with pytest.raises(MessageRejected):
        alloc.allocate(20, *bad)
    assert alloc.previous_fins == good.fins
    again = alloc.allocate(20, 1.0, 1.0, 1.5, 1.0)
    assert again.dt == pytest.approx(10e-9)


@pytest.mark.parametrize("stamp", [5, 10])
def test_rejects_out_of_order_and_repeated_stamps(stamp):
    alloc = XRudderAllocator(CONFIG)
    alloc.allocate(10, 1.0, 1.0, 1.5, 1.0)
    with pytest.raises(MessageRejected, match="not later"):
        alloc.allocate(stamp, 1.0, 1.0, 1.5, 1.0)


# --- parameters ----------------------------------------------------------------------------

@pytest.mark.parametrize(("given", "rule"), [
    ({"method": "sqp"}, "method in"),
    ({"xi_min": 0.8, "xi_max": 0.5}, "xi_min <= xi_max"),
    ({"xi_min": -0.1}, ">= 0"),
    ({"xi_max": 1.5}, "<= 1"),
    ({"varpi": 0.0}, "varpi > 0"),
    ({"varpi": -1.0}, ">= 0"),
    ({"control_period": 0.0}, ">= 0.0001"),
    ({"initial_fins": [0.0, 0.0, 0.0]}, "4 angles"),
    ({"initial_fins": [0.0, 0.0, 0.0, 0.7]}, "max_angle"),
    ({"xi_min": math.nan}, "finite"),
    ({"rate_limit": 1}, "bool"),
])
def test_invalid_parameters_are_refused_naming_the_rule(given, rule):
    with pytest.raises(ParameterError, match=rule):
        XRudderAllocatorConfig.from_parameters(given, MODEL)


def test_default_config():
    assert CONFIG.method == "optimal"
    assert 0.0 <= CONFIG.xi_min <= CONFIG.xi_max <= 1.0
    assert CONFIG.varpi > 0.0
    assert CONFIG.initial_fins == (0.0, 0.0, 0.0, 0.0)
