"""``marine tune VEHICLE``: a GA gain search of any vehicle with a tuning spec, on the campaign engine.

The vehicle's registry entry names its :class:`~marine_tools.campaign.tuning.TuningSpec` (``tuning``);
each individual's genes become parameter overrides of the start scenario, the run goes through the one
in-process runner and the spec's ``cost`` reads its record.  The population is evaluated on the Dask
engine (an embedded LocalCluster of ``--workers`` processes, or ``--scheduler``), ``--serial`` in this
process; the engine keeps the population's order, so the result is the serial search's for one seed.
``out`` receives ``tuned.json`` (genes, fitness, history) and ``tuned.yaml`` (the start scenario with
the tuned gains, runnable as it is).
"""

from __future__ import annotations

import functools
import json
import math
from pathlib import Path
from typing import Any

import yaml

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.registry import get_vehicle, known_vehicles, resolve
from marine_tools.campaign.tuning import GAOutcome, TuningSpec, engine_evaluator, real_coded_ga, serial_map
from marine_tools.runner import run_scenario
from marine_tools.scenario import Scenario, load_scenario

__all__ = ["evaluate_genes", "tune", "tuning_spec"]


def tuning_spec(vehicle: str) -> TuningSpec:
    """The tuning spec of ``vehicle``; ParameterError naming the vehicles that have one otherwise."""
    target = get_vehicle(vehicle).tuning
    if not target:
        msg = (f"vehicle {vehicle!r} has no tuning spec (tunable: "
               f"{[v for v in known_vehicles() if get_vehicle(v).tuning]})")
        raise ParameterError(msg)
    spec: TuningSpec = resolve(target)
    return spec


def evaluate_genes(vehicle: str, scenario: Scenario, method: str, failed: Any, genes: list[float]) -> Any:
    """The fitness of one individual (``failed`` when its run raises): what the engine runs on a worker."""
    spec = tuning_spec(vehicle)
    try:
        record = run_scenario(scenario.with_overrides(spec.overrides(scenario, method, genes)))
    except Exception:  # noqa: BLE001 - a diverged or refused run is a bad individual, not the end of the search
        return failed
    return spec.cost(record)


def tune(vehicle: str, *, method: str | None, scenario: str | None, population: int, generations: int, seed: int,
         workers: int | None, scheduler: str | None, out: Path, serial: bool = False) -> str:
    """Run the search (module docstring); the text of what it found, and where it wrote it."""
    spec = tuning_spec(vehicle)
    method = method or spec.methods()[0]
    if method not in spec.methods():
        msg = f"vehicle {vehicle!r} tunes methods {list(spec.methods())}, not {method!r}"
        raise ParameterError(msg)
    start = load_scenario(scenario or spec.start_scenario(method))
    genes = spec.genes(start, method)
    failed = (math.inf,) * spec.objectives if spec.objectives > 1 else math.inf
    fn = functools.partial(evaluate_genes, vehicle, start, method, failed)
    initial = spec.initial(start, method)
    if serial:
        outcome = real_coded_ga(fn, n_genes=len(genes), population=population, generations=generations, seed=seed,
                                objectives=spec.objectives, evaluate=serial_map, initial=initial)
    else:
        with engine_evaluator(scheduler, workers, failed=failed) as evaluate:
            outcome = real_coded_ga(fn, n_genes=len(genes), population=population, generations=generations,
                                    seed=seed, objectives=spec.objectives, evaluate=evaluate, initial=initial)
    return _write(out, vehicle, start, method, spec, genes, outcome)


def _write(out: Path, vehicle: str, start: Scenario, method: str, spec: TuningSpec,
           genes: list[tuple[str, float, float]], outcome: GAOutcome) -> str:
    out.mkdir(parents=True, exist_ok=True)
    overrides = spec.overrides(start, method, outcome.best_genes)
    tuned = start.with_overrides(overrides, name=f"{start.name}_tuned")
    (out / "tuned.yaml").write_text(tuned.text)
    (out / "tuned.json").write_text(json.dumps({
        "vehicle": vehicle, "scenario": start.name, "method": method, "genes": [g[0] for g in genes],
        "best_genes": outcome.best_genes, "best_fitness": list(outcome.best_fitness), "overrides": overrides,
        "evaluations": outcome.evaluations, "wall_time_s": outcome.wall_time,
        "history": [list(h) for h in outcome.history]}, indent=2) + "\n")
    lines = [f"{vehicle} {method} from {start.name}: best fitness {list(outcome.best_fitness)} after "
             f"{outcome.evaluations} evaluations in {outcome.wall_time:.1f} s",
             yaml.safe_dump(overrides, sort_keys=False).rstrip(),
             f"wrote {out / 'tuned.json'} and {out / 'tuned.yaml'} (marine run {out / 'tuned.yaml'})"]
    return "\n".join(lines)
