"""Fair tuning of the seed 002 baselines (Table 7) on Case 2: one criterion, two searches, all three laws.

Criterion (docs/DEVIATIONS.md "Seed 002 baselines"): minimise J = MAE(x_e) + MAE(y_e) + MAE(z_e) over
50-300 s of the baseline's Case 2 scenario (in process), among the gains whose run is *feasible*:
it completes, |p - p_d| stays below 1 m over 50-300 s, and it uses no more actuator than the
proposed method on the same case: fin energy int delta^T delta dt and peak applied |X_T| over the
whole run no larger than the proposed method's (``scenarios/xauv_case2.yaml``).  An infeasible
point is ranked after every feasible one, by its relative constraint violation.

Coordinates: a per-axis gain, a gain shared by the axes, or a switch (:data:`SEARCH_SPACES`); ties
between gains of one tie group (e.g. the fuzzy ranges that follow the nominal gains) are kept.
Every run goes through the campaign engine (``marine_tools.campaign``: an embedded Dask
LocalCluster of ``--jobs`` workers, or ``--scheduler tcp://HOST:PORT``).

* ``--search coordinate`` (the shipped gains came from it): coordinate descent from the scenario's
  gains; each coordinate is tried at a few candidate values (x 1/4, 1/2, 2, 4 of the current value
  for gains, the listed set for switches and gains that may be 0), the best kept; ``--sweeps``
  passes over all coordinates.
* ``--search ga``: the DEAP real-coded GA of :func:`marine_tools.campaign.tuning.real_coded_ga`, one
  gene per coordinate: a gain is its start value times 4^(2 g - 1) (x 1/4 .. x 4, log-uniform), a
  listed coordinate takes the listed value (start value included) of gene bin g; fitness
  (violation, J), lexicographic; the scenario's gains are the first individual, so the result is
  never worse than them.  ``--population``, ``--generations``, ``--seed``.

``python -m marine_tools.xauv_tune_baselines ismc fuzzy_pid backstepping --search ga --jobs 2
--out campaigns/xauv_baseline_gains_ga.json`` prints each evaluation and writes the best gains,
their metrics and the scenario gains' metrics as JSON (the scenario files are not changed).
"""

from __future__ import annotations

import argparse
import functools
import json
import math
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from marine_tools.campaign.tuning import Evaluate, engine_evaluator, real_coded_ga
from marine_tools.scenario import find_scenario
from marine_tools.xauv_loop import XAUVLoop, load_scenario

__all__ = ["Evaluation", "SEARCH_SPACES", "actuator_budget", "decode_genes", "evaluate", "ga_search", "main",
           "run_metrics", "search", "start_genes"]

PROPOSED = "xauv_case2"
BASELINE_SCENARIOS = {"ismc": "xauv_case2_ismc", "fuzzy_pid": "xauv_case2_fpid",
                      "backstepping": "xauv_case2_backstepping"}
WINDOW = (50.0, 300.0)
MAX_POSITION_ERROR = 1.0
GAIN_FACTORS = (0.25, 0.5, 2.0, 4.0)


def run_metrics(scenario: str | Path, controller: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Run a scenario (controller section overridden by ``controller``) and measure the criterion's terms."""
    loop = XAUVLoop.from_file(scenario, controller=dict(controller or {}))
    try:
        rec = loop.run()
        completed = True
    except Exception as exc:  # noqa: BLE001 - a diverging run is a result, not a crash of the search
        rec = loop.record
        completed = False
        reason = f"{type(exc).__name__}: {exc}"
    a = rec.arrays()
    t = a["t"]
    out: dict[str, Any] = {"completed": completed}
    if not completed:
        out["reason"] = reason
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    mask = (t >= WINDOW[0]) & (t <= WINDOW[1])
    err = a["errors"][:, :3] if len(t) else np.zeros((0, 3))
    if completed and mask.any() and np.all(np.isfinite(err)):
        out["mae"] = np.abs(err[mask]).mean(axis=0).tolist()
        out["var"] = err[mask].var(axis=0).tolist()
        out["max_position_error"] = float(np.linalg.norm(err[mask], axis=1).max())
    fins, thrust, u = a["fins"], a["thrust"], a["state"][:, 5] if len(t) else np.zeros(0)
    out["fin_energy"] = float((fins ** 2).sum() * dt) if len(t) else math.inf
    out["propulsion_energy"] = float(np.abs(thrust * u).sum() * dt) if len(t) else math.inf
    out["peak_thrust"] = float(np.abs(thrust).max()) if len(t) else math.inf
    return out


@dataclass(frozen=True)
class Evaluation:
    """One point of the search: gains, measured terms, feasibility and rank key."""

    params: dict[str, Any]
    metrics: dict[str, Any]
    J: float
    violation: float

    @property
    def feasible(self) -> bool:
        """All constraints hold."""
        return self.violation == 0.0

    def key(self) -> tuple[float, float]:
        """Sort key: feasible points by J, then infeasible ones by violation."""
        return (0.0, self.J) if self.feasible else (1.0, self.violation)


def evaluate(scenario: str | Path, params: Mapping[str, Any], budget: Mapping[str, float]) -> Evaluation:
    """Run and score one gain set against the proposed method's actuator budget."""
    m = run_metrics(scenario, params)
    if "mae" not in m:
        return Evaluation(dict(params), m, math.inf, math.inf)
    J = float(sum(m["mae"]))
    violation = 0.0
    if m["max_position_error"] >= MAX_POSITION_ERROR:
        violation += m["max_position_error"] / MAX_POSITION_ERROR
    for name in ("fin_energy", "peak_thrust"):
        excess = m[name] / budget[name] - 1.0
        if excess > 1e-9:
            violation += excess
    return Evaluation(dict(params), m, J, violation)


# --- search spaces: coordinate -> how to read and write it in the controller section -------------

Coordinate = tuple[str, Callable[[dict[str, Any]], Any], Callable[[dict[str, Any], Any], None], Sequence[Any] | None]


def _axis(name: str, i: int, ties: Sequence[tuple[str, float]] = ()) -> Coordinate:
    def get(p: dict[str, Any]) -> Any:
        return p[name][i]

    def put(p: dict[str, Any], v: Any) -> None:
        p[name] = list(p[name])
        p[name][i] = v
        for tied, ratio in ties:
            p[tied] = list(p[tied])
            p[tied][i] = ratio * v
    return (f"{name}[{'uqr'[i]}]", get, put, None)


def _shared(name: str, candidates: Sequence[Any] | None = None) -> Coordinate:
    def get(p: dict[str, Any]) -> Any:
        v = p[name]
        return v[0] if isinstance(v, list) else v

    def put(p: dict[str, Any], v: Any) -> None:
        p[name] = [v, v, v] if isinstance(p[name], list) else v
    return (name, get, put, candidates)


def _per_axis(name: str, ties: Sequence[tuple[str, float]] = ()) -> list[Coordinate]:
    return [_axis(name, i, ties) for i in range(3)]


SEARCH_SPACES: dict[str, list[Coordinate]] = {
    "ismc": [*_per_axis("k"), *_per_axis("lambda"), *_per_axis("phi"), _shared("gamma"), _shared("rho_max"),
             _shared("use_disturbance_estimate", (True, False))],
    "backstepping": [*_per_axis("k"), _shared("eta", (0.0, 0.005, 0.02, 0.05)), _shared("epsilon"),
                     _shared("use_disturbance_estimate", (True, False))],
    "fuzzy_pid": [*_per_axis("kp0", (("kp_range", 0.5),)), *_per_axis("ki0", (("ki_range", 0.5),)),
                  _shared("kd0", (0.0, 0.02, 0.05, 0.1, 0.2)), _shared("e_scale"), _shared("ec_scale")],
}


def _start(method: str, scenario: Path) -> dict[str, Any]:
    from controller_nodes.xauv_laws import law_spec
    spec = law_spec(method)
    given = load_scenario(scenario).get("controller", {})
    out: dict[str, Any] = {}
    for s in spec.parameters:
        if s.name in ("vehicle_file", "rules_file"):
            continue
        v = given.get(s.name, s.default)
        out[s.name] = list(v) if isinstance(v, (list, tuple)) else v
    out["method"] = method
    return out


def _candidates(coord: Coordinate, current: Any) -> list[Any]:
    listed = coord[3]
    if listed is not None:
        return [v for v in listed if v != current]
    return [current * f for f in GAIN_FACTORS]


def actuator_budget(run: Evaluate, log: Callable[[str], None]) -> dict[str, float]:
    """The proposed method's fin energy and peak thrust on Case 2 (one run through ``run``)."""
    proposed = run(run_metrics, [find_scenario(PROPOSED)])[0]
    budget = {"fin_energy": proposed["fin_energy"], "peak_thrust": proposed["peak_thrust"]}
    log(f"# budget from {PROPOSED}: {json.dumps(budget)}; proposed MAE {proposed['mae']}")
    return budget


def _log_evaluation(log: Callable[[str], None], label: str, ev: Evaluation) -> None:
    log(f"{label} J={ev.J:.6f} viol={ev.violation:.4f} finE={ev.metrics.get('fin_energy', math.nan):.4f} "
        f"peakT={ev.metrics.get('peak_thrust', math.nan):.3f}")


def search(method: str, *, sweeps: int, budget: Mapping[str, float], run: Evaluate,
           log: Callable[[str], None]) -> Evaluation:
    """Coordinate descent of :data:`SEARCH_SPACES` [method] under the criterion of the module docstring;
    ``run(fn, items)`` evaluates (the campaign engine, or a serial map)."""
    scenario = find_scenario(BASELINE_SCENARIOS[method])
    score = functools.partial(evaluate, scenario, budget=dict(budget))
    best = run(score, [_start(method, scenario)])[0]
    log(f"{method} start J={best.J:.6f} viol={best.violation:.4f} {json.dumps(best.metrics)}")
    for sweep in range(sweeps):
        for coord in SEARCH_SPACES[method]:
            name, get, put, _ = coord
            trials = []
            for v in _candidates(coord, get(best.params)):
                p = json.loads(json.dumps(best.params))
                put(p, v)
                trials.append(p)
            for ev in run(score, trials):
                _log_evaluation(log, f"{method} sweep {sweep} {name}={get(ev.params)}", ev)
                if ev.key() < best.key():
                    best = ev
            log(f"{method} after {name}: {get(best.params)} J={best.J:.6f} viol={best.violation:.4f}")
    log(f"{method} BEST J={best.J:.6f} feasible={best.feasible} {json.dumps(best.params)} {json.dumps(best.metrics)}")
    return best


# --- population search ---------------------------------------------------------------------------

def _levels(coord: Coordinate, start: Any) -> list[Any]:
    """A listed coordinate's values, the start value included, in a fixed order."""
    listed = list(coord[3] or ())
    return listed if start in listed else [start, *listed]


def decode_genes(method: str, start: Mapping[str, Any], genes: Sequence[float]) -> dict[str, Any]:
    """Genes in [0, 1] (one per coordinate of :data:`SEARCH_SPACES` [method]) -> gains (module docstring)."""
    coords = SEARCH_SPACES[method]
    if len(genes) != len(coords):
        msg = f"{method} takes {len(coords)} genes ({[c[0] for c in coords]}), got {len(genes)}"
        raise ValueError(msg)
    base = json.loads(json.dumps(dict(start)))
    p = json.loads(json.dumps(base))
    for coord, g in zip(coords, genes):
        _, get, put, listed = coord
        g = min(max(float(g), 0.0), 1.0)
        if listed is None:
            put(p, get(base) * 4.0 ** (2.0 * g - 1.0))
        else:
            levels = _levels(coord, get(base))
            put(p, levels[min(int(g * len(levels)), len(levels) - 1)])
    return p


def start_genes(method: str, start: Mapping[str, Any]) -> list[float]:
    """The genes that decode to ``start`` itself."""
    out = []
    for coord in SEARCH_SPACES[method]:
        if coord[3] is None:
            out.append(0.5)
        else:
            levels = _levels(coord, coord[1](dict(start)))
            out.append((levels.index(coord[1](dict(start))) + 0.5) / len(levels))
    return out


def _score_genes(genes: list[float], *, method: str, scenario: str, start: dict[str, Any],
                 budget: dict[str, float]) -> Evaluation:
    return evaluate(scenario, decode_genes(method, start, genes), budget)


def ga_search(method: str, *, population: int, generations: int, seed: int, budget: Mapping[str, float],
              run: Evaluate, log: Callable[[str], None]) -> tuple[Evaluation, Evaluation, int]:
    """The GA of the module docstring -> (best, the scenario gains' evaluation, evaluations)."""
    scenario = find_scenario(BASELINE_SCENARIOS[method])
    start = _start(method, scenario)
    score = functools.partial(_score_genes, method=method, scenario=str(scenario), start=start,
                              budget=dict(budget))
    seen: dict[tuple[float, ...], Evaluation] = {}

    def fitness(fn: Callable[[Any], Any], items: list[Any]) -> list[tuple[float, float]]:
        out = []
        for genes, ev in zip(items, run(fn, items)):
            seen[tuple(genes)] = ev
            _log_evaluation(log, f"{method} ga {len(seen)}", ev)
            out.append((ev.violation, ev.J))
        return out

    first = start_genes(method, start)
    outcome = real_coded_ga(score, n_genes=len(first), population=population, generations=generations, seed=seed,
                            objectives=2, evaluate=fitness, initial=[first],
                            on_generation=lambda gen, o: log(f"{method} ga generation {gen}: best (violation, J) "
                                                             f"{o.best_fitness}, {o.evaluations} evaluations"))
    best, shipped = seen[tuple(outcome.best_genes)], seen[tuple(first)]
    log(f"{method} GA BEST J={best.J:.6f} feasible={best.feasible} {json.dumps(best.params)} "
        f"{json.dumps(best.metrics)}")
    return best, shipped, outcome.evaluations


def main(argv: list[str] | None = None) -> int:
    """Tune the named baselines and print (and with ``--out`` write) their best gains."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("methods", nargs="+", choices=sorted(SEARCH_SPACES))
    parser.add_argument("--search", choices=("coordinate", "ga"), default="coordinate")
    parser.add_argument("--sweeps", type=int, default=2, help="coordinate search: passes over the coordinates")
    parser.add_argument("--population", type=int, default=8, help="ga: individuals")
    parser.add_argument("--generations", type=int, default=3, help="ga: generations after the first")
    parser.add_argument("--seed", type=int, default=2002, help="ga: seed of DEAP's random draws")
    parser.add_argument("--jobs", type=int, default=None, help="engine: local workers (default one per core)")
    parser.add_argument("--scheduler", default=None, help="engine: address of a running Dask scheduler")
    parser.add_argument("--out", type=Path, default=None, help="JSON file for the best gains and their metrics")
    args = parser.parse_args(argv)
    found: dict[str, Any] = {}

    def log(text: str) -> None:
        print(text, flush=True)

    with engine_evaluator(args.scheduler, args.jobs) as run:
        budget = actuator_budget(run, log)
        found["budget"] = budget
        for method in args.methods:
            if args.search == "coordinate":
                best = search(method, sweeps=args.sweeps, budget=budget, run=run, log=log)
                found[method] = {"best": asdict(best), "feasible": best.feasible}
                continue
            best, shipped, n = ga_search(method, population=args.population, generations=args.generations,
                                         seed=args.seed, budget=budget, run=run, log=log)
            found[method] = {"best": asdict(best), "feasible": best.feasible, "scenario_gains": asdict(shipped),
                             "evaluations": n}
    if args.out is not None:
        found["command"] = "python -m marine_tools.xauv_tune_baselines " + " ".join(
            argv if argv is not None else sys.argv[1:])
        args.out.write_text(json.dumps(found, indent=1) + "\n")
        log(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
