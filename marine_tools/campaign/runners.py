"""One campaign run: base scenario + per-run overrides -> metrics, through the one in-process runner.

Scenarios are read and overridden with the one loader (``marine_tools.scenario``: ``load_scenario``,
``Scenario.with_overrides``, which checks every name against the parameters the started nodes declare).
Every run goes through :func:`marine_tools.runner.run_scenario`; which metrics come out of its record
is the vehicle's registry entry's ``campaign_metrics`` / ``campaign_metric_names``; a vehicle without
them cannot be the vehicle of a campaign.

A metric that is not finite makes the run raise EvaluationError (the engine turns it into the
run's error row): a diverged run is a failure, not a number.
"""

from __future__ import annotations

import difflib
import math
import socket
import time
from collections.abc import Callable, Mapping
from functools import lru_cache
from pathlib import Path
from typing import Any, Protocol

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.registry import get_vehicle, known_vehicles, resolve
from marine_tools import evaluation
from marine_tools.runner import run_scenario
from marine_tools.scenario import Scenario, load_scenario, section_parameters

__all__ = ["base_sections", "campaign_metrics", "campaign_vehicles", "check_parameter", "merged_scenario",
           "run_one", "simulator"]


Window = tuple[float, float | None] | None


class Run(Protocol):
    """What one run of a campaign is to the runner (:class:`marine_tools.campaign.spec.Run`)."""

    @property
    def index(self) -> int: ...
    @property
    def vehicle(self) -> str: ...
    @property
    def scenario(self) -> str: ...
    @property
    def overrides(self) -> Mapping[str, Mapping[str, Any]]: ...
    @property
    def metrics(self) -> tuple[str, ...]: ...
    @property
    def window(self) -> Window: ...


def campaign_vehicles() -> tuple[str, ...]:
    """The registered vehicles a campaign can run (those with ``campaign_metrics``)."""
    return tuple(name for name in known_vehicles() if get_vehicle(name).campaign_metrics)


def campaign_metrics(vehicle: str) -> tuple[str, ...]:
    """The metrics one campaign run of ``vehicle`` yields; ParameterError if campaigns cannot run it."""
    spec = get_vehicle(vehicle)
    if not spec.campaign_metrics:
        msg = f"vehicle '{vehicle}' has no campaign metrics (campaigns run {list(campaign_vehicles())})"
        raise ParameterError(msg)
    return spec.campaign_metric_names


@lru_cache(maxsize=16)
def simulator(vehicle: str) -> Callable[[Scenario, tuple[float, float] | None], dict[str, float]]:
    """One run of a ``vehicle`` scenario in process -> the vehicle's campaign metrics of its record."""
    campaign_metrics(vehicle)
    metrics_of = resolve(get_vehicle(vehicle).campaign_metrics)

    def simulate(scenario: Scenario, window: tuple[float, float] | None) -> dict[str, float]:
        result: dict[str, float] = metrics_of(run_scenario(scenario), window)
        return result
    return simulate


def _closed(window: Window) -> tuple[float, float] | None:
    """A campaign window (end None = to the end of the run) as the (t0, t1) of ``evaluation.window_mask``."""
    if window is None:
        return None
    return (window[0], math.inf if window[1] is None else window[1])


@lru_cache(maxsize=32)
def _base(path: str) -> Scenario:
    return load_scenario(path)


def base_sections(scenario: str | Path) -> dict[str, dict[str, Any]]:
    """The base scenario's flat parameters per section (a fresh copy: callers may change it)."""
    base = _base(str(scenario))
    return {section: base.parameters(section) for section in base.sections if section != "/**"}


def check_parameter(scenario: str | Path, path: str) -> None:
    """ParameterError unless ``section.parameter`` is set by the scenario or declared by its section's node."""
    if "." not in path:
        msg = f"parameter '{path}' must be written 'section.parameter' (e.g. plant.duration)"
        raise ParameterError(msg)
    section, name = path.split(".", 1)
    base = _base(str(scenario))
    declared = section_parameters(base)
    if section not in declared:
        msg = (f"parameter '{path}': scenario {base.path.name} starts no node of section '{section}' "
               f"(its sections: {sorted(declared)})")
        raise ParameterError(msg)
    known = sorted(set(base.parameters(section)) | {s.name for s in declared[section]})
    if name not in known:
        msg = (f"parameter '{path}' is not declared by the '{section}' node of scenario {base.path.name}; "
               f"did you mean {difflib.get_close_matches(name, known, n=3)}?")
        raise ParameterError(msg)


def merged_scenario(run: Run) -> Scenario:
    """The run's scenario: the base with the run's overrides on top (names checked by the loader)."""
    return _base(run.scenario).with_overrides(run.overrides, name=f"{_base(run.scenario).name}_run{run.index}")


def run_one(run: Run) -> dict[str, Any]:
    """Simulate one run -> ``{"metrics": {...}, "wall_time": s, "host": name}`` (runs on a worker).

    Raises whatever the run raises; EvaluationError if a kept metric is not finite."""
    start = time.perf_counter()
    metrics = simulator(run.vehicle)(merged_scenario(run), _closed(run.window))
    kept = {name: metrics[name] for name in run.metrics}
    bad = {name: value for name, value in kept.items() if not math.isfinite(value)}
    if bad:
        msg = f"non-finite metrics {bad}: the run diverged"
        raise evaluation.EvaluationError(msg)
    return {"metrics": kept, "wall_time": time.perf_counter() - start, "host": socket.gethostname()}
