"""Time per solve of the XAUV fin allocation (seed 002 eq. (50)): exact active-set, SLSQP, pseudo-inverse.

    python bench/bench_allocation.py [--cases 5000] [--seed 1297] [--repeats 3]

All methods (and daqp, when installed, as an outside reference) solve the same seeded cases in one run
(speeds near 1.2-2 m/s, torque demands with a share of saturation, fins near the rate-limited box of a
0.02 s control period); the script prints the median and p99 per solve in microseconds (methods
interleaved case by case, best of ``--repeats`` per case, so a loaded machine slows all alike), the
speed ratios, and how far each method's cost lies above the exact optimum.
"""

from __future__ import annotations

import argparse
import random
import statistics
import time

import numpy as np
from scipy.optimize import minimize

try:
    import daqp
except ImportError:  # optional reference
    daqp = None

from allocator_node.box_qp import MIN_ENERGY_WEIGHT, allocation_cost, solve_box_qp
from allocator_node.x_rudder import fin_box, pseudo_inverse_allocation
from marine_vehicles.xauv.roles import model_of

_EMPTY_A = np.zeros((0, 4))
_SENSE = np.zeros(4, dtype=np.int32)


def make_cases(count: int, seed: int) -> list[tuple]:
    model = model_of({})          # the shipped xauv.yaml: fin rows, angle and rate limits
    rng = random.Random(seed)
    cases = []
    for _ in range(count):
        u = rng.uniform(0.8, 2.0)
        B = model.fin_moment_matrix(u)
        tau = (rng.gauss(0.0, 3.0), rng.gauss(0.0, 3.0))
        xi = rng.uniform(0.5, 0.99)
        prev = [rng.uniform(-0.3, 0.3) for _ in range(4)]
        dt = rng.choice([0.02, 0.1, 1.0])
        lo, hi = fin_box(prev, model.max_fin_angle, model.max_fin_rate, dt)
        cases.append((B, tau, xi, lo, hi))
    return cases


def slsqp_solve(B, tau, xi, lo, hi):
    Bn, t = np.asarray(B), np.asarray(tau)
    c = max(1.0 - xi, MIN_ENERGY_WEIGHT)

    def cost(d):
        e = Bn @ d - t
        return xi * (e @ e) + c * (d @ d)

    def jac(d):
        return 2.0 * xi * (Bn.T @ (Bn @ d - t)) + 2.0 * c * d

    res = minimize(cost, np.clip(np.zeros(4), lo, hi), jac=jac, bounds=list(zip(lo, hi)), method="SLSQP")
    return list(res.x)


def daqp_solve(B, tau, xi, lo, hi):
    """daqp (a C active-set solver, as an outside reference) on the same problem, H and f built with numpy per call."""
    Bn, t = np.asarray(B), np.asarray(tau)
    c = max(1.0 - xi, MIN_ENERGY_WEIGHT)
    H = 2.0 * (xi * (Bn.T @ Bn) + c * np.eye(4))
    f = -2.0 * xi * (Bn.T @ t)
    x, _, _, _ = daqp.solve(H, f, _EMPTY_A, np.asarray(hi), np.asarray(lo), _SENSE)
    return list(x)


def time_methods(methods, cases, repeats):
    """Time every method on every case, interleaved case by case so machine load hits all alike.

    Each (method, case) keeps the fastest of ``repeats`` solves.
    """
    clock = time.perf_counter_ns
    times = {name: [] for name, _ in methods}
    outputs = {name: [] for name, _ in methods}
    for case in cases:
        for name, solve in methods:
            best = None
            for _ in range(repeats):
                t0 = clock()
                x = solve(*case)
                dt = clock() - t0
                best = dt if best is None or dt < best else best
            times[name].append(best)
            outputs[name].append(x)
    results = []
    for name, _ in methods:
        ts = sorted(times[name])
        results.append({
            "name": name,
            "median": ts[len(ts) // 2] / 1e3,
            "p99": ts[min(len(ts) - 1, int(0.99 * len(ts)))] / 1e3,
            "outputs": outputs[name],
        })
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=5000)
    parser.add_argument("--seed", type=int, default=1297)
    parser.add_argument("--repeats", type=int, default=3, help="solves per case and method; the fastest counts")
    args = parser.parse_args()
    cases = make_cases(args.cases, args.seed)
    # Warm up imports and caches once per method.
    for case in cases[:50]:
        solve_box_qp(*case)
        slsqp_solve(*case)
        pseudo_inverse_allocation(case[0], case[1], case[3], case[4])
        if daqp is not None:
            daqp_solve(*case)
    methods = [
        ("exact active-set", lambda B, t, xi, lo, hi: solve_box_qp(B, t, xi, lo, hi)[0]),
        ("scipy SLSQP", slsqp_solve),
        ("pseudo-inverse + clip", lambda B, t, xi, lo, hi: pseudo_inverse_allocation(B, t, lo, hi)[0]),
    ]
    if daqp is not None:
        methods.append(("daqp (numpy setup)", daqp_solve))
    results = time_methods(methods, cases, args.repeats)
    exact = results[0]
    optimum = [allocation_cost(c[0], c[1], x, c[2]) for c, x in zip(cases, exact["outputs"])]
    saturated = sum(1 for c, x in zip(cases, exact["outputs"])
                    if any(v <= lo or v >= hi for v, lo, hi in zip(x, c[3], c[4])))
    print(f"{len(cases)} cases (seed {args.seed}), {saturated} with a fin on a bound")
    print(f"{'method':<24}{'median us':>12}{'p99 us':>12}{'cost excess: median':>22}{'max':>12}{'>1 %':>8}")
    for r in results:
        excess = [allocation_cost(c[0], c[1], x, c[2]) - j for c, x, j in zip(cases, r["outputs"], optimum)]
        over = sum(1 for e, j in zip(excess, optimum) if e > 0.01 * abs(j))
        print(f"{r['name']:<24}{r['median']:>12.2f}{r['p99']:>12.2f}"
              f"{statistics.median(excess):>22.2e}{max(excess):>12.2e}{over:>8d}")
    print(f"ratio SLSQP / exact (median): {results[1]['median'] / exact['median']:.1f}x; "
          f"exact / pseudo-inverse: {exact['median'] / results[2]['median']:.1f}x")


if __name__ == "__main__":
    main()
