"""Tuning on the campaign engine (docs/CAMPAIGNS.md): a DEAP population evaluated through :func:`evaluate_many`.

Two pieces, used by the seed 003 GA (``marine_tools.uvms_tuning``) and the seed 002 baselines' gain
search (``marine_tools.xauv_tune_baselines``):

* :func:`engine_evaluator` -- an ``evaluate(fn, items) -> list`` over one Dask client kept open for
  the whole search (an embedded LocalCluster, or a running cluster by address), so each generation
  pays no cluster start-up; results come back in submission order, so a search is repeatable
  whatever the number of workers; a call that raises gets the ``failed`` fitness and is logged.
* :func:`real_coded_ga` -- the GA: genes in [0, 1], tournament selection (3), SBX crossover
  (p 0.9, eta 15), polynomial mutation (eta 20, one gene in n on average), elitism (the
  generation's best survives).  A fitness is a float or a tuple compared lexicographically, lower
  first (e.g. (constraint violation, cost): every feasible point ranks by cost, before any infeasible
  one).  DEAP's operators draw from Python's ``random``, seeded once per search and saved around each
  evaluation, so what the evaluator draws cannot change the search.
"""

from __future__ import annotations

import copy
import math
import random
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Protocol

from marine_tools.campaign.engine import RunError, evaluate_many, open_client

__all__ = ["Evaluate", "GAOutcome", "TuningSpec", "engine_evaluator", "real_coded_ga", "serial_map"]

#: ``evaluate(fn, items) -> [fn(item) for item in items]`` (in order), however it is computed.
Evaluate = Callable[[Callable[[Any], Any], list[Any]], list[Any]]


class TuningSpec(Protocol):
    """What ``marine tune`` needs of a vehicle (its registry entry's ``tuning``, ``module:attribute``).

    A search tunes the gains of one ``method`` starting from a scenario: genes in [0, 1] (the GA's
    space), which the spec decodes into parameter overrides of the scenario; the cost of a run is read
    from its record (a float, or a tuple compared lexicographically, lower first).  Everything must be
    picklable (the campaign engine ships it to its workers).
    """

    objectives: int

    def methods(self) -> tuple[str, ...]:
        """The controller methods this spec can tune."""

    def start_scenario(self, method: str) -> str:
        """The scenario a search of ``method`` starts from when none is named."""

    def genes(self, scenario: Any, method: str) -> list[tuple[str, float, float]]:
        """(name, low, high) of every gene of ``method`` for ``scenario`` (names and bounds for the report)."""

    def overrides(self, scenario: Any, method: str, genes: Sequence[float]) -> dict[str, dict[str, Any]]:
        """``{section: {parameter: value}}`` that ``genes`` (each in [0, 1]) set on ``scenario``."""

    def initial(self, scenario: Any, method: str) -> list[list[float]]:
        """Individuals that start the population (the scenario's own gains, encoded); may be empty."""

    def cost(self, record: Any) -> Any:
        """The fitness of one run's record (lower is better); a run that failed is never passed here."""


def serial_map(fn: Callable[[Any], Any], items: list[Any]) -> list[Any]:
    """The evaluator without an engine: ``[fn(x) for x in items]`` in this process."""
    return [fn(x) for x in items]


@contextmanager
def engine_evaluator(scheduler: Any = None, workers: int | None = None, *, failed: Any = math.inf,
                     log: Callable[[str], None] | None = None) -> Iterator[Evaluate]:
    """An :data:`Evaluate` on one open Dask client (see :func:`marine_tools.campaign.engine.open_client`);
    a call that raises gives ``failed`` in its place (and a ``log`` line with the error)."""
    with open_client(scheduler, workers) as client:
        def evaluate(fn: Callable[[Any], Any], items: list[Any]) -> list[Any]:
            out = []
            for item, result in zip(items, evaluate_many(fn, items, scheduler=client)):
                if isinstance(result, RunError):
                    if log is not None:
                        log(f"evaluation of {item!r} raised {result.error}; fitness {failed!r}")
                    result = failed
                out.append(result)
            return out
        yield evaluate


@dataclass
class GAOutcome:
    """What :func:`real_coded_ga` found: the best genes and fitness, the best after each generation."""

    best_genes: list[float]
    best_fitness: tuple[float, ...]
    evaluations: int
    wall_time: float
    history: list[tuple[float, ...]] = field(default_factory=list)


def _fitness_class(n: int) -> Any:
    from deap import base, creator
    name = f"LexicographicMin{n}"
    if not hasattr(creator, name):
        creator.create(name, base.Fitness, weights=(-1.0,) * n)
        creator.create(f"Individual{n}", list, fitness=getattr(creator, name))
    return getattr(creator, f"Individual{n}")


def _as_tuple(value: Any) -> tuple[float, ...]:
    return tuple(float(v) for v in value) if isinstance(value, (tuple, list)) else (float(value),)


def real_coded_ga(fn: Callable[[list[float]], Any], *, n_genes: int, population: int, generations: int, seed: int,
                  objectives: int = 1, evaluate: Evaluate = serial_map, initial: Sequence[Sequence[float]] = (),
                  on_generation: Callable[[int, GAOutcome], None] | None = None) -> GAOutcome:
    """Minimise ``fn(genes)`` (a float, or a tuple of ``objectives`` floats compared lexicographically)
    over genes in [0, 1]^n_genes; ``initial`` individuals start the population, random ones fill it.
    ``on_generation(gen, outcome so far)`` is called after each generation is evaluated."""
    from deap import tools

    if population < 2 or generations < 0 or n_genes < 1 or len(initial) > population:
        msg = (f"GA population {population} (>= 2, >= {len(initial)} initial), generations {generations} (>= 0) "
               f"and n_genes {n_genes} (>= 1) break their rules")
        raise ValueError(msg)
    individual = _fitness_class(objectives)
    random.seed(seed)
    started = time.perf_counter()
    pop = [individual(random.random() for _ in range(n_genes)) for _ in range(population - len(initial))]
    pop = [individual(min(max(float(g), 0.0), 1.0) for g in genes) for genes in initial] + pop
    outcome = GAOutcome(best_genes=[], best_fitness=(math.inf,) * objectives, evaluations=0, wall_time=0.0)
    for gen in range(generations + 1):
        fresh = [ind for ind in pop if not ind.fitness.valid]
        state = random.getstate()        # the evaluator (a Dask client's retries, say) may draw from
        values_of = evaluate(fn, [list(ind) for ind in fresh])      # ``random`` too: the GA's stream
        random.setstate(state)           # must not depend on it
        for ind, value in zip(fresh, values_of):
            values = _as_tuple(value)
            if len(values) != objectives:
                msg = f"fitness {values} of {list(ind)} has {len(values)} values, not {objectives}"
                raise ValueError(msg)
            ind.fitness.values = values
        outcome.evaluations += len(fresh)
        leader = min(pop, key=lambda ind: ind.fitness.values)
        if leader.fitness.values < outcome.best_fitness:
            outcome.best_genes, outcome.best_fitness = list(leader), tuple(leader.fitness.values)
        outcome.history.append(outcome.best_fitness)
        outcome.wall_time = time.perf_counter() - started
        if on_generation is not None:
            on_generation(gen, outcome)
        if gen == generations:
            break
        offspring = [copy.deepcopy(ind) for ind in tools.selTournament(pop, population - 1, tournsize=3)]
        for a, b in zip(offspring[::2], offspring[1::2]):
            if random.random() < 0.9:
                tools.cxSimulatedBinaryBounded(a, b, eta=15.0, low=0.0, up=1.0)
                del a.fitness.values, b.fitness.values
        for ind in offspring:
            before = list(ind)
            tools.mutPolynomialBounded(ind, eta=20.0, low=0.0, up=1.0, indpb=1.0 / n_genes)
            if list(ind) != before and ind.fitness.valid:
                del ind.fitness.values
        pop = [copy.deepcopy(leader), *offspring]
    return outcome
