"""One campaign run: base scenario + per-run overrides -> metrics, through the in-process runners.

Everything vehicle-specific is the table :data:`VEHICLES` (one :class:`VehicleRunner` per vehicle:
how to read a scenario into ``{section: {parameter: value}}``, which parameters each section
declares, how to simulate and which metrics come out).  When the vehicle registry of
``marine_tools`` arrives, each entry is re-pointed at it and nothing else changes.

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
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Mapping

import numpy as np

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec
from marine_tools import evaluation

if TYPE_CHECKING:
    from marine_tools.campaign.spec import Run

__all__ = ["VEHICLES", "VehicleRunner", "base_sections", "check_parameter", "merged_sections", "run_one"]

Sections = dict[str, dict[str, Any]]
Window = tuple[float, float | None] | None


@dataclass(frozen=True)
class VehicleRunner:
    """What the campaign needs of a vehicle."""

    load: Callable[[Path], Sections]                        # scenario file -> flat sections
    declared: Callable[[], Mapping[str, tuple[ParameterSpec, ...]]]   # section -> declared parameters
    simulate: Callable[[Sections, Window], dict[str, float]]
    metrics: tuple[str, ...]


def _mask(t: np.ndarray, window: Window) -> np.ndarray:
    if window is None:
        return np.ones(t.shape, dtype=bool)
    return evaluation.window_mask(t, (window[0], math.inf if window[1] is None else window[1]))


# --- seed 002 XAUV ---------------------------------------------------------------------------

def _xauv_load(path: Path) -> Sections:
    from marine_tools.xauv_loop import load_scenario
    return load_scenario(path)


def _xauv_declared() -> Mapping[str, tuple[ParameterSpec, ...]]:
    from marine_vehicles.xauv.plant import PLANT_PARAMETERS
    return {"plant": PLANT_PARAMETERS}


def _xauv_simulate(sections: Sections, window: Window) -> dict[str, float]:
    from marine_tools.xauv_loop import XAUVLoop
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

def _rov5_load(path: Path) -> Sections:
    from marine_tools.rov5_loop import load_scenario
    scenario = load_scenario(path)
    return {name: dict(values) for name, values in scenario.sections.items()}


def _rov5_declared() -> Mapping[str, tuple[ParameterSpec, ...]]:
    from controller_nodes.ndo import NDOConfig
    from controller_nodes.rov5_smc import ROV5ControllerConfig
    from guidance_node.rov5_reference import ROV5ReferenceConfig
    from marine_vehicles.rov5.plant import ROV5PlantConfig
    return {"plant": ROV5PlantConfig.PARAMETERS, "guidance": ROV5ReferenceConfig.PARAMETERS,
            "observer": NDOConfig.PARAMETERS, "controller": ROV5ControllerConfig.PARAMETERS}


ROV5_CHANNELS = ("x", "y", "z", "theta", "psi")


def _rov5_simulate(sections: Sections, window: Window) -> dict[str, float]:
    from marine_tools.rov5_loop import ROV5Scenario, run_loop
    meta = sections.get("scenario", {})
    scenario = ROV5Scenario(str(meta.get("name", "")), str(meta.get("description", "")),
                            tuple(meta.get("executables", ())), sections)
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
    "xauv": VehicleRunner(_xauv_load, _xauv_declared, _xauv_simulate, (
        "mae_x", "mae_y", "mae_z", "mae_sum", "max_position_error", "final_position_error", "fin_energy",
        "peak_thrust", "max_fin")),
    "rov5": VehicleRunner(_rov5_load, _rov5_declared, _rov5_simulate, (
        *(f"rmse_{c}" for c in ROV5_CHANNELS), *(f"iae_{c}" for c in ROV5_CHANNELS), "rmse_position",
        "rmse_attitude", "peak_force", "peak_moment")),
}


@lru_cache(maxsize=32)
def _cached_sections(vehicle: str, path: str) -> Sections:
    return VEHICLES[vehicle].load(Path(path))


def base_sections(vehicle: str, scenario: str | Path) -> Sections:
    """The base scenario's flat sections (a fresh copy: callers may change it)."""
    return {k: dict(v) for k, v in _cached_sections(vehicle, str(scenario)).items()}


def check_parameter(vehicle: str, scenario: str | Path, path: str) -> None:
    """ParameterError unless ``section.parameter`` is set by the scenario or declared by its section's core."""
    if "." not in path:
        msg = f"parameter '{path}' must be written 'section.parameter' (e.g. plant.duration)"
        raise ParameterError(msg)
    section, name = path.split(".", 1)
    base = base_sections(vehicle, scenario)
    declared = VEHICLES[vehicle].declared().get(section, ())
    if name in base.get(section, {}) or any(spec.name == name for spec in declared):
        return
    known = sorted(set(base.get(section, {})) | {s.name for s in declared})
    hint = (f"did you mean {difflib.get_close_matches(name, known, n=3)}?" if known
            else f"the scenario has no section '{section}' (it has {sorted(base)})")
    msg = (f"parameter '{path}' is neither set by scenario {Path(scenario).name} nor declared by its "
           f"'{section}' section; {hint}")
    raise ParameterError(msg)


def merged_sections(run: Run) -> Sections:
    """The run's scenario: base sections with the run's overrides on top."""
    sections = base_sections(run.vehicle, run.scenario)
    for section, values in run.overrides.items():
        sections.setdefault(section, {}).update(values)
    return sections


def run_one(run: Run) -> dict[str, Any]:
    """Simulate one run -> ``{"metrics": {...}, "wall_time": s, "host": name}`` (runs on a worker).

    Raises whatever the run raises; EvaluationError if a kept metric is not finite."""
    start = time.perf_counter()
    metrics = VEHICLES[run.vehicle].simulate(merged_sections(run), run.window)
    kept = {name: metrics[name] for name in run.metrics}
    bad = {name: value for name, value in kept.items() if not math.isfinite(value)}
    if bad:
        msg = f"non-finite metrics {bad}: the run diverged"
        raise evaluation.EvaluationError(msg)
    return {"metrics": kept, "wall_time": time.perf_counter() - start, "host": socket.gethostname()}

