"""One campaign run: base scenario + per-run overrides -> metrics, through the in-process runners.

Scenarios are read and overridden with the one loader (``marine_tools.scenario``: ``load_scenario``,
``Scenario.with_overrides``, which checks every name against the parameters the started nodes declare
in the vehicle registry).  What stays vehicle-specific is the table :data:`VEHICLES`: how to simulate
a scenario in process and which metrics come out (one :class:`VehicleRunner` per vehicle).

Metrics (errors over the campaign's ``window``, effort over the whole run):

- ``xauv`` (seed 002, :class:`marine_tools.xauv_loop.XAUVLoop`): ``mae_x mae_y mae_z`` (m, tracking
  errors x_e y_e z_e), ``mae_sum``, ``max_position_error`` (max |p - p_d|), ``final_position_error``,
  ``fin_energy`` (int delta^T delta dt, rad^2 s), ``peak_thrust`` (N), ``max_fin`` (deg).
- ``rov5`` (seed 004, :func:`marine_tools.rov5_loop.run_loop`): ``rmse_x .. rmse_psi`` and
  ``iae_x .. iae_psi`` of e1 = eta - eta_r (m, rad), ``rmse_position`` = |(rmse_x, rmse_y, rmse_z)|,
  ``rmse_attitude`` = |(rmse_theta, rmse_psi)|, ``peak_force`` (max |X|, |Y|, |Z|, N) and
  ``peak_moment`` (max |M|, |N|, N m) of the demanded wrench.

A metric that is not finite makes the run raise EvaluationError (the engine turns it into the
run's error row): a diverged run is a failure, not a number.
"""

from __future__ import annotations

import difflib
import math
import socket
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from marine_msgs_py.errors import ParameterError
from marine_tools import evaluation
from marine_tools.scenario import Scenario, load_scenario, section_parameters

if TYPE_CHECKING:
    from marine_tools.campaign.spec import Run

__all__ = ["VEHICLES", "VehicleRunner", "base_sections", "check_parameter", "merged_scenario", "run_one"]

Window = tuple[float, float | None] | None


@dataclass(frozen=True)
class VehicleRunner:
    """What the campaign needs of a vehicle beyond the registry: an in-process run and its metrics."""

    simulate: Callable[[Scenario, Window], dict[str, float]]
    metrics: tuple[str, ...]


def _mask(t: np.ndarray, window: Window) -> np.ndarray:
    if window is None:
        return np.ones(t.shape, dtype=bool)
    return evaluation.window_mask(t, (window[0], math.inf if window[1] is None else window[1]))


# --- seed 002 XAUV ---------------------------------------------------------------------------

def _xauv_simulate(scenario: Scenario, window: Window) -> dict[str, float]:
    from marine_tools.xauv_loop import XAUVLoop
    sections = {section: scenario.parameters(section) for section in scenario.sections if section != "/**"}
    a = XAUVLoop(sections).run().arrays()
    t, e = a["t"], a["errors"][:, :3]
    mask = _mask(t, window)
    mae = evaluation.mae(t[mask], e[mask])
    distance = np.linalg.norm(e, axis=1)
    return {
        "mae_x": float(mae[0]), "mae_y": float(mae[1]), "mae_z": float(mae[2]), "mae_sum": float(mae.sum()),
        "max_position_error": float(distance[mask].max()), "final_position_error": float(distance[-1]),
        "fin_energy": evaluation.fin_energy(t, a["fins"]), "peak_thrust": float(np.abs(a["thrust"]).max()),
        "max_fin": math.degrees(float(np.abs(a["fins"]).max())),
    }


# --- seed 004 five-DOF vehicle ---------------------------------------------------------------

ROV5_CHANNELS = ("x", "y", "z", "theta", "psi")


def _rov5_simulate(scenario: Scenario, window: Window) -> dict[str, float]:
    from marine_tools.rov5_loop import run_loop
    result = run_loop(scenario)
    t, e = result.t, result.error
    mask = _mask(t, window)
    rmse = evaluation.rmse(t[mask], e[mask])
    iae = evaluation.iae(t[mask], e[mask])
    out = {f"rmse_{c}": float(v) for c, v in zip(ROV5_CHANNELS, rmse)}
    out.update({f"iae_{c}": float(v) for c, v in zip(ROV5_CHANNELS, iae)})
    out["rmse_position"] = float(np.linalg.norm(rmse[:3]))
    out["rmse_attitude"] = float(np.linalg.norm(rmse[3:]))
    out["peak_force"] = float(np.abs(result.wrench[:, :3]).max())
    out["peak_moment"] = float(np.abs(result.wrench[:, 3:]).max())
    return out


VEHICLES: dict[str, VehicleRunner] = {
    "xauv": VehicleRunner(_xauv_simulate, (
        "mae_x", "mae_y", "mae_z", "mae_sum", "max_position_error", "final_position_error", "fin_energy",
        "peak_thrust", "max_fin")),
    "rov5": VehicleRunner(_rov5_simulate, (
        *(f"rmse_{c}" for c in ROV5_CHANNELS), *(f"iae_{c}" for c in ROV5_CHANNELS), "rmse_position",
        "rmse_attitude", "peak_force", "peak_moment")),
}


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
    metrics = VEHICLES[run.vehicle].simulate(merged_scenario(run), run.window)
    kept = {name: metrics[name] for name in run.metrics}
    bad = {name: value for name, value in kept.items() if not math.isfinite(value)}
    if bad:
        msg = f"non-finite metrics {bad}: the run diverged"
        raise evaluation.EvaluationError(msg)
    return {"metrics": kept, "wall_time": time.perf_counter() - start, "host": socket.gethostname()}
