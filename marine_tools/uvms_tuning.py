"""GA gain tuning of the UVMS laws (seed 003 section 4, SPEC 8.5 and 8.6) with DEAP.

Cost (SPEC 8.5): J = int (e^T eta e + u^T gamma u) dt, eta = 1e3 I, gamma = 1e-6 I, over a horizon
>= 10 s of the scenario (15 % mismatch, disturbance and actuator limits as in the scenario); a run
that diverges costs 1e9 (1 + the fraction of the horizon it did not reach).  With ``steady_weight``
w > 0 (ours, not SPEC's; 0 = SPEC's cost) the GA minimises J + J_s, the steady-error term
J_s = w int_{t_s}^{T} sum_i (e_i / b_i)^2 dt from t_s = ``steady_from`` x horizon, b_i the 2 % settling band of
:func:`marine_tools.uvms_evaluation.settling_bands`: J is dominated by the 3 m position transient (about
12 000 whatever the gains), so without J_s the GA ranks the transient and ignores a steady joint error
(0.47 rad over the last 5 s costs about 1 100); with J_s an error at the band's edge on one coordinate
over the window costs w x 5 s.  Both laws are tuned with the same cost and budget.

Genes (each in [0, 1], decoded log-uniformly between the bounds of :data:`GENES`), one set per
group of :data:`GROUPS` (base pitch; joint 1; joint 2; x and y: 80 evaluations cannot tune 25 free gains):

* MS-ISMC: Kd = 1 (s, rho and phi scale together with Kd, so Kd is not a free gain), Kp = 2 zeta
  omega and Ki = omega^2 (surface dynamics e_ddot + 2 zeta omega e_dot + omega^2 e = 0), rho, and
  the boundary-layer rate rho / phi, bounded by 0.5 / dt (the rule dt rho / phi <= 0.5);
* SMC: lambda, K, and the rate K / phi with the same bound.
rho and K share their bounds, so the two laws get the same reaching authority and one budget.

The GA is :func:`marine_tools.campaign.tuning.real_coded_ga` (DEAP); its population is evaluated
through ``evaluate(fn, items) -> list``: on the command line the campaign engine
(:func:`~marine_tools.campaign.tuning.engine_evaluator`: an embedded Dask LocalCluster of
``--workers`` processes, or the cluster at ``--scheduler tcp://HOST:PORT``), ``--serial`` in this
process.  ``fn`` is :func:`uvms_cost` bound with ``functools.partial`` (picklable), items are gene
lists.  The engine keeps the population's order, so the tuned gains are the serial GA's for the
same seed (``tests/test_uvms_loop.py``).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import functools
import json
import math
import shlex
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from marine_msgs_py.errors import ParameterError
from marine_tools.campaign.tuning import Evaluate, GAOutcome, engine_evaluator, real_coded_ga, serial_map
from marine_tools.uvms_evaluation import settling_bands
from marine_tools.uvms_loop import UVMSResult, UVMSScenario, load_scenario, run_loop
from marine_vehicles.uvms.description import PAPER_COORDINATE_NAMES, paper_from_model

__all__ = ["GENES", "GAResult", "decode_genes", "main", "run_ga", "serial_map", "steady_error_cost", "uvms_cost"]

DIVERGED_COST = 1e9

#: Per method: (gene name, low, high); every gene is decoded log-uniformly. ``rate`` highs are
#: replaced by 0.5 / dt of the scenario.  The surface bandwidths omega and lambda share their bounds;
#: their high is 100 1/s, not 20: in the boundary layer the SMC's steady error is at least
#: Delta / (rate lambda), Delta the acceleration its tanh must supply against the mismatch and the
#: disturbance (58 rad/s^2 on joint 2), so at rate <= 250 1/s and lambda <= 20 joint 2 cannot enter its
#: 2 % band (0.0117 rad against 0.0105 rad, measured).
GENES: dict[str, tuple[tuple[str, float, float], ...]] = {
    "msismc": (("omega", 0.5, 100.0), ("zeta", 0.4, 2.0), ("rho", 0.5, 200.0), ("rate", 5.0, 500.0)),
    "smc": (("lambda", 0.5, 100.0), ("k", 0.5, 200.0), ("rate", 5.0, 500.0)),
}
GROUPS = (("base", (0,)), ("joint1", (1,)), ("joint2", (2,)), ("positions", (3, 4)))  # paper-order indices


def _bounds(method: str, control_period: float) -> list[tuple[str, float, float]]:
    if method not in GENES:
        msg = f"parameter 'method' = {method!r} breaks the rule method in {tuple(GENES)}"
        raise ParameterError(msg)
    out = []
    for group, _ in GROUPS:
        for name, low, high in GENES[method]:
            if name == "rate":
                high = min(high, 0.5 / control_period)
            out.append((f"{group}.{name}", low, high))
    return out


def decode_genes(genes: Sequence[float], *, method: str, control_period: float) -> dict[str, list[float]]:
    """Genes in [0, 1] -> the law's gain parameters (paper order), e.g. ``{'msismc.kp': [...], ...}``."""
    bounds = _bounds(method, control_period)
    if len(genes) != len(bounds):
        msg = f"{method} takes {len(bounds)} genes ({[b[0] for b in bounds]}), got {len(genes)}"
        raise ParameterError(msg)
    values: dict[str, float] = {}
    for g, (name, low, high) in zip(genes, bounds):
        u = min(max(float(g), 0.0), 1.0)
        values[name] = math.exp(math.log(low) + u * (math.log(high) - math.log(low)))
    gains: dict[str, list[float]] = {}
    keys = ("kp", "ki", "kd", "rho", "phi") if method == "msismc" else ("lambda", "k", "phi")
    for key in keys:
        gains[f"{method}.{key}"] = [0.0] * 5
    for group, indices in GROUPS:
        v = {name.split(".")[1]: x for name, x in values.items() if name.startswith(group + ".")}
        if method == "msismc":
            per = {
                "kp": 2.0 * v["zeta"] * v["omega"],
                "ki": v["omega"] ** 2,
                "kd": 1.0,
                "rho": v["rho"],
                "phi": v["rho"] / v["rate"],
            }
        else:
            per = {"lambda": v["lambda"], "k": v["k"], "phi": v["k"] / v["rate"]}
        for key, x in per.items():
            for i in indices:
                gains[f"{method}.{key}"][i] = x
    return gains


@functools.lru_cache(maxsize=8)
def _scenario(name: str) -> UVMSScenario:
    return load_scenario(name)


def steady_error_cost(result: UVMSResult, *, weight: float, start: float) -> float:
    """J_s = weight sum_k dt sum_i (e_i(t_k) / b_i)^2 over the steps with t_k >= ``start`` (rectangle rule at
    the control period, like J), b_i the 2 % settling bands of the run (paper order)."""
    if weight == 0.0 or len(result.t) < 2:
        return 0.0
    bands = settling_bands(result)
    e = paper_from_model(result.error[:-1][result.t[:-1] >= start]) / bands
    return weight * float(result.t[1] - result.t[0]) * float(np.sum(e * e))


def uvms_cost(gains_vector: Sequence[float], *, method: str, scenario: str, horizon: float = 10.0,
              steady_weight: float = 0.0, steady_from: float = 0.5) -> float:
    """GA cost of genes ``gains_vector`` (in [0, 1], see :func:`decode_genes`) for ``method`` on ``scenario``
    (name or path) over ``horizon`` seconds: SPEC 8.5's J, plus :func:`steady_error_cost` from
    ``steady_from`` x horizon when ``steady_weight`` > 0.  Top-level and picklable for campaign engines."""
    base = _scenario(str(scenario))
    period = float(base.sections["plant"].get("control_period", 0.001))
    gains = decode_genes(gains_vector, method=method, control_period=period)
    controller = {k: v for k, v in base.sections["controller"].items() if k not in gains}
    s = UVMSScenario(
        base.name, base.description, {**base.sections, "controller": {**controller, "method": method, **gains}}
    )
    result = run_loop(s, duration=horizon, record=steady_weight > 0.0)
    if result.diverged:
        return DIVERGED_COST * (1.0 + max(0.0, 1.0 - float(result.t[-1]) / horizon))
    return result.cost + steady_error_cost(result, weight=steady_weight, start=steady_from * horizon)


@dataclass
class GAResult:
    """Outcome of one GA run."""

    method: str
    scenario: str
    seed: int
    population: int
    generations: int
    horizon: float
    best_genes: list[float]
    best_cost: float
    gains: dict[str, list[float]]
    evaluations: int
    wall_time: float
    history: list[float] = field(default_factory=list)  # best cost after each generation
    steady_weight: float = 0.0  # w of the steady-error term (0: SPEC's cost alone)
    steady_from: float = 0.5  # its window starts at this fraction of the horizon
    initial: list[list[float]] = field(default_factory=list)  # genes that started the population


def run_ga(
    *,
    method: str,
    scenario: str,
    population: int = 16,
    generations: int = 8,
    seed: int = 3,
    horizon: float = 10.0,
    evaluate: Evaluate = serial_map,
    log: Callable[[str], None] | None = None,
    checkpoint: Path | None = None,
    steady_weight: float = 0.0,
    steady_from: float = 0.5,
    initial: Sequence[Sequence[float]] = (),
) -> GAResult:
    """The real-coded GA of :func:`marine_tools.campaign.tuning.real_coded_ga` on :func:`uvms_cost`.

    ``evaluate``: the population's evaluator (serial, or :func:`~marine_tools.campaign.tuning.engine_evaluator`
    on the campaign engine: the same result, the order of the population is kept).  ``checkpoint``: a
    JSON file rewritten after every generation with the result so far, so a run stopped early still
    yields its best gains (``--from-checkpoint``).  ``steady_weight``, ``steady_from``: see :func:`uvms_cost`;
    ``initial``: genes that start the population (e.g. an earlier round's best), random ones fill it."""
    period = float(_scenario(str(scenario)).sections["plant"].get("control_period", 0.001))
    n_genes = len(_bounds(method, period))
    fn = functools.partial(uvms_cost, method=method, scenario=scenario, horizon=horizon, steady_weight=steady_weight,
                           steady_from=steady_from)

    def result(gen: int, outcome: GAOutcome) -> GAResult:
        return GAResult(
            method=method,
            scenario=str(scenario),
            seed=seed,
            population=population,
            generations=gen,
            horizon=horizon,
            best_genes=outcome.best_genes,
            best_cost=outcome.best_fitness[0],
            gains=decode_genes(outcome.best_genes, method=method, control_period=period),
            evaluations=outcome.evaluations,
            wall_time=outcome.wall_time,
            history=[h[0] for h in outcome.history],
            steady_weight=steady_weight,
            steady_from=steady_from,
            initial=[list(map(float, g)) for g in initial],
        )

    def on_generation(gen: int, outcome: GAOutcome) -> None:
        if checkpoint is not None:
            checkpoint.write_text(json.dumps(dataclasses.asdict(result(gen, outcome)), indent=1))
        if log is not None:
            log(f"{method} gen {gen}: best J = {outcome.best_fitness[0]:.6g} ({outcome.evaluations} evaluations, "
                f"{outcome.wall_time:.0f} s)")

    outcome = real_coded_ga(fn, n_genes=n_genes, population=population, generations=generations, seed=seed,
                            evaluate=evaluate, initial=initial, on_generation=on_generation)
    return result(generations, outcome)


def write_gains(path: Path, result: GAResult, command: str) -> None:
    """Replace the law's gains in scenario file ``path`` and record seed, cost and command line in comments."""
    tree = yaml.safe_load(path.read_text())
    controller = tree["controller"]["ros__parameters"]
    controller["method"] = result.method
    law = controller.setdefault(result.method, {})
    law.update({k.split(".", 1)[1]: [float(f"{x:.6g}") for x in v] for k, v in result.gains.items()})
    header = [
        line
        for line in path.read_text().splitlines()
        if line.startswith("#") and not line.startswith(("# GA", "# gains in the paper"))
    ]
    bounds = ", ".join(
        f"{n} [{lo:g}, {hi:g}]"
        for n, lo, hi in _bounds(result.method, float(tree["plant"]["ros__parameters"].get("control_period", 0.001)))
    )
    ga = [
        f"# GA-tuned ({result.method}): DEAP, population {result.population} x {result.generations} generations, "
        f"seed {result.seed}, horizon {result.horizon:g} s, {result.evaluations} evaluations, "
        f"wall {result.wall_time:.0f} s; best cost = {result.best_cost:.6g}",
        "# GA cost: SPEC 8.5 J (eta 1e3, gamma 1e-6)"
        + (f" + steady-error term, weight {result.steady_weight:g} on (e_i / 2 % band)^2 from "
           f"{result.steady_from:g} x horizon" if result.steady_weight > 0.0 else ""),
        f"# GA bounds (log-uniform genes per group {'/'.join(g for g, _ in GROUPS)}): {bounds}",
        f"# GA command: {command}",
        f"# GA genes: {[round(g, 6) for g in result.best_genes]}",
        *([f"# GA initial individuals (earlier rounds' best): {[[round(g, 6) for g in x] for x in result.initial]}"]
          if result.initial else []),
        f"# gains in the paper's order {list(PAPER_COORDINATE_NAMES)}",
    ]
    path.write_text("\n".join(header + ga) + "\n" + yaml.safe_dump(tree, sort_keys=False, default_flow_style=None))


def _checkpoint_genes(path: Path, method: str) -> list[float]:
    result = GAResult(**json.loads(path.read_text()))
    if result.method != method:
        msg = f"checkpoint {path} tuned {result.method!r}, not {method!r}"
        raise ParameterError(msg)
    return result.best_genes


def main(argv: Sequence[str] | None = None) -> int:
    """Console entry: tune one law on one scenario and optionally write the gains into scenario files."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--method", required=True, choices=sorted(GENES))
    parser.add_argument("--scenario", required=True, help="scenario the cost runs (name or path)")
    parser.add_argument("--population", type=int, default=16)
    parser.add_argument("--generations", type=int, default=8)
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--horizon", type=float, default=10.0)
    parser.add_argument("--steady-weight", type=float, default=0.0,
                        help="w of the steady-error term (ours; 0 = SPEC 8.5's cost alone)")
    parser.add_argument("--steady-from", type=float, default=0.5,
                        help="the steady-error window starts at this fraction of the horizon")
    parser.add_argument("--workers", type=int, default=None,
                        help="engine: local worker processes (default one per core); with --scheduler: to wait for")
    parser.add_argument("--scheduler", default=None, help="engine: address of a running Dask scheduler, tcp://HOST:PORT")
    parser.add_argument("--serial", action="store_true", help="evaluate in this process, without the engine")
    parser.add_argument("--write", type=Path, nargs="*", default=[], help="scenario files to receive the tuned gains")
    parser.add_argument("--checkpoint", type=Path, default=None, help="JSON file rewritten after every generation")
    parser.add_argument("--initial", type=Path, nargs="*", default=[],
                        help="checkpoints (of the same method) whose best genes start the population")
    parser.add_argument(
        "--from-checkpoint",
        type=Path,
        default=None,
        help="do not run: write the gains of this checkpoint (a run stopped early) into --write",
    )
    args = parser.parse_args(argv)
    if args.from_checkpoint is not None:
        result = GAResult(**json.loads(args.from_checkpoint.read_text()))
        command = (
            f"python -m marine_tools.uvms_tuning --method {result.method} --scenario {result.scenario} "
            f"--population {result.population} --generations {result.generations} --seed {result.seed} "
            f"--horizon {result.horizon:g} --steady-weight {result.steady_weight:g} "
            f"--steady-from {result.steady_from:g} (stopped after generation {result.generations})"
        )
        for path in args.write:
            write_gains(path, result, command)
            print(f"wrote {path}")
        return 0
    if args.horizon < 10.0:
        parser.error("SPEC 8.5: the horizon must be >= 10 s")
    if not (args.steady_weight >= 0.0 and 0.0 <= args.steady_from < 1.0):
        parser.error("--steady-weight must be >= 0 and --steady-from in [0, 1)")
    with contextlib.ExitStack() as stack:
        evaluate = serial_map if args.serial else stack.enter_context(
            engine_evaluator(args.scheduler, args.workers, failed=2.0 * DIVERGED_COST, log=print))
        result = run_ga(
            method=args.method,
            scenario=args.scenario,
            population=args.population,
            generations=args.generations,
            seed=args.seed,
            horizon=args.horizon,
            evaluate=evaluate,
            log=lambda text: print(text, flush=True),
            checkpoint=args.checkpoint,
            steady_weight=args.steady_weight,
            steady_from=args.steady_from,
            initial=[_checkpoint_genes(path, args.method) for path in args.initial],
        )
    print(f"best J = {result.best_cost:.6g}; gains {result.gains}; wall {result.wall_time:.1f} s")
    command = "python -m marine_tools.uvms_tuning " + " ".join(
        shlex.quote(a) for a in (argv if argv is not None else sys.argv[1:])
    )
    for path in args.write:
        write_gains(path, result, command)
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
