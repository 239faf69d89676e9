"""Fair tuning of the seed 002 baselines (Table 7) on Case 2: one criterion for the three laws (README.md,
"Baselines").  ``TUNING`` is the vehicle's :class:`~marine_tools.campaign.tuning.TuningSpec`: ``marine tune
xauv --method ismc --scenario xauv_case2_ismc`` runs the GA of :func:`marine_tools.campaign.tuning.real_coded_ga`
on it.

Criterion: minimise J = MAE(x_e) + MAE(y_e) + MAE(z_e) over 50-300 s of the baseline's Case 2 scenario, among
the gains whose run is *feasible*: it completes, |p - p_d| stays below 1 m over 50-300 s, and it uses no more
actuator than the proposed method on the same case: fin energy (sum of delta^T delta over the control steps
times the step) and peak applied |X_T| over the whole run no larger than the proposed method's
(``xauv_case2`` run as long as the tuned run; 0.13654 rad^2 s and 5.5546 N over 300 s).  The fitness is
(violation, J), compared lexicographically: an infeasible point ranks after every feasible one, by its
relative constraint violation; a run that fails is (inf, inf).

Genes (one per coordinate of :data:`SEARCH_SPACES`, each in [0, 1]): a gain is its start value (the
scenario's) times 4^(2 g - 1), i.e. x 1/4 .. x 4, log-uniform; a listed coordinate (a switch, a gain that may
be 0) takes the listed value (start value included) of gene bin g.  Ties between gains of one tie group
(the fuzzy ranges follow the nominal gains) are kept.  The scenario's own gains are the first individual
(:meth:`BaselineTuning.initial`), so the result is never worse than them.
"""

from __future__ import annotations

import functools
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from marine_msgs_py.errors import ParameterError
from marine_tools.record import RunRecord
from marine_vehicles.xauv.evaluation import actuators, control_steps, tracking_errors
from marine_vehicles.xauv.roles import law_spec

__all__ = [
    "BASELINE_SCENARIOS", "MAX_POSITION_ERROR", "PROPOSED", "SEARCH_SPACES", "TUNING", "WINDOW", "BaselineTuning",
    "actuator_budget", "decode_genes", "run_metrics", "start_genes", "start_parameters",
]

PROPOSED = "xauv_case2"
BASELINE_SCENARIOS = {"ismc": "xauv_case2_ismc", "fuzzy_pid": "xauv_case2_fpid",
                      "backstepping": "xauv_case2_backstepping"}
WINDOW = (50.0, 300.0)
MAX_POSITION_ERROR = 1.0


# --- search spaces: coordinate -> how to read and write it in the controller section -------------

#: (name, get(params), put(params, value), listed values or None for a gain)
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


def start_parameters(method: str, controller: dict[str, Any]) -> dict[str, Any]:
    """The law's gains of a controller section (its values, else the defaults; lists copied) and ``method``."""
    out: dict[str, Any] = {}
    for s in law_spec(method).parameters:
        if s.name == "rules_file":
            continue
        v = controller.get(s.name, s.default)
        out[s.name] = list(v) if isinstance(v, (list, tuple)) else v
    out["method"] = method
    return out


def _levels(coord: Coordinate, start: Any) -> list[Any]:
    """A listed coordinate's values, the start value included, in a fixed order."""
    listed = list(coord[3] or ())
    return listed if start in listed else [start, *listed]


def decode_genes(method: str, start: dict[str, Any], genes: Sequence[float]) -> dict[str, Any]:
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


def start_genes(method: str, start: dict[str, Any]) -> list[float]:
    """The genes that decode to ``start`` itself."""
    out = []
    for coord in SEARCH_SPACES[method]:
        if coord[3] is None:
            out.append(0.5)
        else:
            levels = _levels(coord, coord[1](dict(start)))
            out.append((levels.index(coord[1](dict(start))) + 0.5) / len(levels))
    return out


# --- the criterion -----------------------------------------------------------------------------------

def run_metrics(record: RunRecord) -> dict[str, Any]:
    """The criterion's terms of one run: MAE, VAR and max |p - p_d| over :data:`WINDOW` (when its errors are
    finite), fin energy sum(delta^T delta) dt and propulsion energy sum |X_T u| dt over the control steps
    (dt their median step), peak |X_T| (N)."""
    t, err = tracking_errors(record)
    out: dict[str, Any] = {"completed": True}
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    mask = (t >= WINDOW[0]) & (t <= WINDOW[1])
    if mask.any() and np.all(np.isfinite(err)):
        out["mae"] = np.abs(err[mask]).mean(axis=0).tolist()
        out["var"] = err[mask].var(axis=0).tolist()
        out["max_position_error"] = float(np.linalg.norm(err[mask], axis=1).max())
    _, fins, _, thrust = actuators(record)
    _, (state,) = control_steps(record).aligned("odom")
    u = state[:, 5]
    out["fin_energy"] = float((fins ** 2).sum() * dt) if len(t) else math.inf
    out["propulsion_energy"] = float(np.abs(thrust * u).sum() * dt) if len(t) else math.inf
    out["peak_thrust"] = float(np.abs(thrust).max()) if len(t) else math.inf
    return out


@functools.cache
def actuator_budget(duration_ns: int) -> dict[str, float]:
    """The proposed method's fin energy and peak thrust on Case 2 run for ``duration_ns`` (one run per
    process and duration)."""
    from marine_tools.runner import run_scenario
    m = run_metrics(run_scenario(PROPOSED, duration=duration_ns / 1e9))
    return {"fin_energy": m["fin_energy"], "peak_thrust": m["peak_thrust"]}


def violation_and_cost(metrics: dict[str, Any], budget: dict[str, float]) -> tuple[float, float]:
    """(relative constraint violation, J) of a run's metrics against the proposed method's budget."""
    if "mae" not in metrics:
        return (math.inf, math.inf)
    cost = float(sum(metrics["mae"]))
    violation = 0.0
    if metrics["max_position_error"] >= MAX_POSITION_ERROR:
        violation += metrics["max_position_error"] / MAX_POSITION_ERROR
    for name in ("fin_energy", "peak_thrust"):
        excess = metrics[name] / budget[name] - 1.0
        if excess > 1e-9:
            violation += excess
    return (violation, cost)


@dataclass(frozen=True)
class BaselineTuning:
    """The :class:`~marine_tools.campaign.tuning.TuningSpec` of the seed 002 baselines (module docstring)."""

    objectives: int = 2

    def methods(self) -> tuple[str, ...]:
        return tuple(SEARCH_SPACES)

    def start_scenario(self, method: str) -> str:
        """The baseline's Case 2 scenario."""
        return BASELINE_SCENARIOS[method]

    def _start(self, scenario: Any, method: str) -> dict[str, Any]:
        if method not in SEARCH_SPACES:
            msg = f"xauv tunes the baselines {list(SEARCH_SPACES)}, not {method!r}"
            raise ParameterError(msg)
        controller = scenario.parameters("controller")
        if str(controller.get("method", "fttsmc")) != method:
            msg = (f"scenario {scenario.name} runs controller method {controller.get('method', 'fttsmc')!r}: "
                   f"tune {method} from its scenario {BASELINE_SCENARIOS[method]} (--scenario)")
            raise ParameterError(msg)
        return start_parameters(method, controller)

    def genes(self, scenario: Any, method: str) -> list[tuple[str, float, float]]:
        start = self._start(scenario, method)
        out = []
        for coord in SEARCH_SPACES[method]:
            name, get, _, listed = coord
            if listed is None:
                value = float(get(start))
                out.append((name, value / 4.0, value * 4.0))
            else:
                levels = [float(v) for v in _levels(coord, get(start))]
                out.append((name, min(levels), max(levels)))
        return out

    def overrides(self, scenario: Any, method: str, genes: Sequence[float]) -> dict[str, dict[str, Any]]:
        p = decode_genes(method, self._start(scenario, method), genes)
        p.pop("method")
        return {"controller": p}

    def initial(self, scenario: Any, method: str) -> list[list[float]]:
        return [start_genes(method, self._start(scenario, method))]

    def cost(self, record: Any) -> tuple[float, float]:
        return violation_and_cost(run_metrics(record), actuator_budget(record.final_ns))


TUNING = BaselineTuning()
