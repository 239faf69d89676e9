"""Campaign files (docs/CAMPAIGNS.md): which scenarios, what varies and how, what to keep -> the list of runs.

A campaign is a YAML mapping with exactly these keys (anything else is refused, by name)::

    name: xauv_case2_disturbance        # required
    description: "..."
    vehicle: xauv                        # required: a registered vehicle with a campaign_run
    seed: 2026                           # seeds every random draw (default 0)
    draws: 200                           # random draws (default 1); every draw runs every grid point and method
    methods:                             # required: method -> base scenario (name, or file relative to this one)
      fttsmc: xauv_case2
      ismc: {scenario: xauv_case2_ismc, set: {controller.phi: [0.005, 0.04, 0.005]}}
    set:                                 # fixed values for every run: section.parameter -> value
      plant.duration: 300.0
    grid:                                # variables taking each listed value (cartesian product)
      step: [0.02, 0.01]
    random:                              # variables drawn per draw: uniform [lo, hi], normal [mean, std],
      amplitude: {uniform: [0.5, 2.0]}   #   integers [lo, hi] (both included) or choice [values]
    apply:                               # section.parameter <- expression of the variables:
      plant.integration_step: step       #   a variable; a list of variables and numbers;
      plant.disturbance.u.coefficient: {scale: amplitude}   # {scale: x}: base value times x (element-wise);
      plant.initial_state: {add: [dx, 0, 0, 0, 0, 0, 0, 0, 0, 0]}   # {add: x}: base value plus x
    metrics: [mae_x, mae_y]              # columns kept (default: all the vehicle's metrics)
    window: [50.0, null]                 # error metrics over t0 <= t <= t1 (null: the end; default the whole run)
    objective: mae_y                     # minimised: "best so far", worst cases, ranking (default: first metric)
    success: {max_position_error: {below: 1.0}}   # a run succeeds if it finished and every bound holds

Runs are numbered draw-major, then grid point, then method (``index = (draw * G + g) * M + m``), so
the first N runs (``--runs N``) cover every method on the first draws.  Draw ``d`` of variable ``v``
comes from ``numpy.random.default_rng([seed, d, crc32(v)])``: a run's parameters depend only on the
campaign file and its index, not on the number of workers, on ``--runs`` or on the other variables.
"""

from __future__ import annotations

import itertools
import json
import math
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.untrusted import load_untrusted_yaml, plain_name, read_untrusted_text
from marine_tools.campaign import runners
from marine_tools.scenario import find_scenario, load_scenario

__all__ = ["CampaignSpec", "Distribution", "Run", "load_campaign", "parse_campaign", "plan_runs"]

KEYS = ("name", "description", "vehicle", "seed", "draws", "methods", "set", "grid", "random", "apply",
        "metrics", "window", "objective", "success")
DISTRIBUTIONS = ("uniform", "normal", "integers", "choice")
OPERATORS = ("scale", "add")
BOUNDS = ("below", "above")
#: Most runs of one campaign (the run list and the result table are held in memory).
MAX_RUNS = 1_000_000


def _fail(source: str, text: str) -> None:
    msg = f"campaign {source}: {text}"
    raise ParameterError(msg)


@dataclass(frozen=True)
class Distribution:
    """One random variable: ``kind`` in :data:`DISTRIBUTIONS` and its arguments."""

    kind: str
    args: tuple[Any, ...]

    def draw(self, rng: np.random.Generator) -> Any:
        """One value (a Python scalar) from ``rng``."""
        if self.kind == "uniform":
            return float(rng.uniform(*self.args))
        if self.kind == "normal":
            return float(rng.normal(*self.args))
        if self.kind == "integers":
            return int(rng.integers(self.args[0], self.args[1], endpoint=True))
        return self.args[int(rng.integers(len(self.args)))]


@dataclass(frozen=True)
class Run:
    """One run: what the worker needs (vehicle, scenario, overrides) and what the row records."""

    index: int
    draw: int
    method: str
    variables: Mapping[str, Any]                       # grid and random variables of this run
    vehicle: str
    scenario: str                                      # base scenario file
    overrides: Mapping[str, Mapping[str, Any]]         # section -> {parameter: value}
    window: tuple[float, float | None] | None
    metrics: tuple[str, ...]


@dataclass(frozen=True)
class CampaignSpec:
    """A validated campaign file."""

    name: str
    description: str
    vehicle: str
    seed: int
    draws: int
    methods: Mapping[str, tuple[Path, Mapping[str, Any]]]   # method -> (scenario file, its own `set`)
    fixed: Mapping[str, Any]
    grid: Mapping[str, tuple[Any, ...]]
    random: Mapping[str, Distribution]
    apply: Mapping[str, Any]
    metrics: tuple[str, ...]
    window: tuple[float, float | None] | None
    objective: str
    success: Mapping[str, tuple[str, float]]
    source: str = "<mapping>"
    raw: Mapping[str, Any] = field(default_factory=dict, compare=False)

    @property
    def grid_points(self) -> list[dict[str, Any]]:
        """Every combination of the grid variables, in file order (one empty point without a grid)."""
        names = list(self.grid)
        return [dict(zip(names, values)) for values in itertools.product(*self.grid.values())]

    @property
    def total_runs(self) -> int:
        """draws x grid points x methods."""
        return self.draws * len(self.grid_points) * len(self.methods)

    @property
    def variables(self) -> tuple[str, ...]:
        """Grid then random variable names (the parameter columns of the result table)."""
        return (*self.grid, *self.random)

    def fingerprint(self) -> str:
        """Canonical JSON of the file's content: a resumed campaign must have the same one."""
        return json.dumps(self.raw, sort_keys=True, default=str)


def _parse_methods(value: Any, vehicle: str, base_dir: Path, source: str) -> dict[str, tuple[Path, Mapping[str, Any]]]:
    if not isinstance(value, Mapping) or not value:
        _fail(source, "'methods' must map each method name to a scenario (name or file)")
    methods: dict[str, tuple[Path, Mapping[str, Any]]] = {}
    for method, body in value.items():
        plain_name(str(method), f"campaign {source}: method")   # names the files of its failing runs
        own: Mapping[str, Any] = {}
        if isinstance(body, Mapping):
            extra = sorted(set(body) - {"scenario", "set"})
            if extra or "scenario" not in body:
                _fail(source, f"method '{method}' takes 'scenario' and optionally 'set', got {sorted(body)}")
            own = dict(body.get("set") or {})
            body = body["scenario"]
        if not isinstance(body, str):
            _fail(source, f"method '{method}': scenario {body!r} must be a name or a file")
        local = base_dir / body
        methods[str(method)] = (local.resolve() if local.is_file() else find_scenario(body), own)
        named = load_scenario(methods[str(method)][0]).vehicle
        if named != vehicle:
            _fail(source, f"method '{method}': scenario {body} is for vehicle '{named}', the campaign for '{vehicle}'")
    return methods


def _parse_distribution(name: str, value: Any, source: str) -> Distribution:
    if not isinstance(value, Mapping) or len(value) != 1 or next(iter(value)) not in DISTRIBUTIONS:
        _fail(source, f"random variable '{name}' = {value!r} must be one of "
              f"{{{', '.join(f'{k}: [...]' for k in DISTRIBUTIONS)}}}")
    kind, args = next(iter(value.items()))
    if not isinstance(args, list) or not args:
        _fail(source, f"random variable '{name}': {kind} takes a non-empty list, got {args!r}")
    if kind == "choice":
        return Distribution(kind, tuple(args))
    if len(args) != 2 or not all(isinstance(a, (int, float)) and not isinstance(a, bool) for a in args):
        _fail(source, f"random variable '{name}': {kind} takes two numbers, got {args!r}")
    lo, hi = args
    if kind == "normal" and not hi >= 0:
        _fail(source, f"random variable '{name}': normal standard deviation {hi} must be >= 0")
    if kind in ("uniform", "integers") and not hi >= lo:
        _fail(source, f"random variable '{name}': {kind} [{lo}, {hi}] needs lo <= hi")
    if kind == "integers" and not (isinstance(lo, int) and isinstance(hi, int)):
        _fail(source, f"random variable '{name}': integers takes two integers, got {args!r}")
    return Distribution(kind, (lo, hi))


def _names_in(expr: Any) -> list[str]:
    """Variable names an ``apply`` expression refers to."""
    if isinstance(expr, str):
        return [expr]
    if isinstance(expr, list):
        return [x for x in expr if isinstance(x, str)]
    if isinstance(expr, Mapping):
        return [n for v in expr.values() for n in _names_in(v)]
    return []


def _check_apply(apply: Mapping[str, Any], variables: Sequence[str], source: str) -> None:
    for path, expr in apply.items():
        if isinstance(expr, Mapping) and (len(expr) != 1 or next(iter(expr)) not in OPERATORS):
            _fail(source, f"apply '{path}': {expr!r} must be a variable, a list, or one of "
                  f"{{scale: ...}}, {{add: ...}}")
        for name in _names_in(expr):
            if name not in variables:
                _fail(source, f"apply '{path}' uses '{name}', which is neither a grid nor a random variable "
                      f"(known {list(variables)})")
    used = {n for expr in apply.values() for n in _names_in(expr)}
    for name in variables:
        if name not in used:
            _fail(source, f"variable '{name}' is defined but no 'apply' entry uses it")


def parse_campaign(tree: Any, *, source: str = "<mapping>", base_dir: Path | None = None) -> CampaignSpec:
    """Validate a campaign mapping (see the module docstring); ParameterError names the broken rule."""
    if not isinstance(tree, Mapping):
        _fail(source, "not a mapping")
    unknown = sorted(set(tree) - set(KEYS))
    if unknown:
        _fail(source, f"unknown keys {unknown} (known: {', '.join(KEYS)})")
    for key in ("name", "vehicle", "methods"):
        if key not in tree:
            _fail(source, f"'{key}' is missing")
    plain_name(str(tree["name"]), f"campaign {source}: name")   # names its default output folder
    vehicle = str(tree["vehicle"])
    if vehicle not in runners.campaign_vehicles():
        _fail(source, f"vehicle '{vehicle}' is not one of {sorted(runners.campaign_vehicles())} "
                      "(registered vehicles with a campaign runner)")
    seed, draws = tree.get("seed", 0), tree.get("draws", 1)
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        _fail(source, f"seed = {seed!r} must be an integer >= 0")
    if not isinstance(draws, int) or isinstance(draws, bool) or draws < 1:
        _fail(source, f"draws = {draws!r} must be an integer >= 1")
    methods = _parse_methods(tree["methods"], vehicle, base_dir or Path.cwd(), source)
    sections: dict[str, Mapping[str, Any]] = {"set": tree.get("set") or {}, "grid": tree.get("grid") or {},
                                              "random": tree.get("random") or {}, "apply": tree.get("apply") or {}}
    for key, value in sections.items():
        if not isinstance(value, Mapping):
            _fail(source, f"'{key}' must be a mapping")
    grid: dict[str, tuple[Any, ...]] = {}
    for name, values in sections["grid"].items():
        if not isinstance(values, list) or not values:
            _fail(source, f"grid variable '{name}' must list at least one value")
        grid[str(name)] = tuple(values)
    total = draws * len(methods) * math.prod(len(values) for values in grid.values())
    if total > MAX_RUNS:   # checked before anything lists the runs
        _fail(source, f"{total} runs (draws x grid points x methods), more than a campaign may have ({MAX_RUNS})")
    random = {str(n): _parse_distribution(str(n), v, source) for n, v in sections["random"].items()}
    clash = sorted(set(grid) & set(random))
    if clash:
        _fail(source, f"variables {clash} are both grid and random")
    variables = (*grid, *random)
    for name in variables:
        if "." in name:
            _fail(source, f"variable '{name}' must not contain '.' (parameters are set through 'apply')")
    _check_apply(sections["apply"], variables, source)
    known_metrics = runners.campaign_metrics(vehicle)
    metrics = tuple(tree.get("metrics") or known_metrics)
    bad = [m for m in metrics if m not in known_metrics]
    if bad:
        _fail(source, f"unknown metrics {bad} for vehicle '{vehicle}' (known {list(known_metrics)})")
    window = tree.get("window")
    if window is not None:
        if (not isinstance(window, list) or len(window) != 2 or not isinstance(window[0], (int, float))
                or not (window[1] is None or (isinstance(window[1], (int, float)) and window[1] >= window[0]))):
            _fail(source, f"window = {window!r} must be [t0, t1] with t1 >= t0 (or t1 null: to the end)")
        window = (float(window[0]), None if window[1] is None else float(window[1]))
    objective = str(tree.get("objective", metrics[0]))
    if objective not in metrics:
        _fail(source, f"objective '{objective}' is not among the kept metrics {list(metrics)}")
    success: dict[str, tuple[str, float]] = {}
    for metric, bound in (tree.get("success") or {}).items():
        if metric not in metrics:
            _fail(source, f"success metric '{metric}' is not among the kept metrics {list(metrics)}")
        if (not isinstance(bound, Mapping) or len(bound) != 1 or next(iter(bound)) not in BOUNDS
                or not isinstance(next(iter(bound.values())), (int, float))):
            _fail(source, f"success '{metric}': {bound!r} must be {{below: number}} or {{above: number}}")
        op, value = next(iter(bound.items()))
        success[metric] = (op, float(value))
    spec = CampaignSpec(
        name=str(tree["name"]), description=str(tree.get("description", "")), vehicle=vehicle, seed=seed,
        draws=draws, methods=methods, fixed=dict(sections["set"]), grid=grid, random=random,
        apply=dict(sections["apply"]), metrics=metrics, window=window, objective=objective, success=success,
        source=source, raw=dict(tree),
    )
    for method, (scenario, own) in methods.items():   # every parameter path must exist for the vehicle
        for path in (*spec.fixed, *own, *spec.apply):
            try:
                runners.check_parameter(scenario, path)
            except ParameterError as exc:
                _fail(source, f"method '{method}': {exc}")
    return spec


def load_campaign(path: str | Path, *, extra_set: Mapping[str, Any] | None = None,
                  window: list[float | None] | None = None) -> CampaignSpec:
    """Read and validate a campaign file; ``extra_set`` adds to (and wins over) its ``set``, ``window``
    ([t0, t1], t1 None: to the end) replaces its ``window``; both are part of the campaign's identity."""
    p = Path(path)
    if not p.is_file():
        msg = f"campaign file '{path}' does not exist"
        raise ParameterError(msg)
    tree = load_untrusted_yaml(read_untrusted_text(p, f"campaign {p}"), f"campaign {p}")
    if extra_set and isinstance(tree, Mapping):
        tree = {**tree, "set": {**(tree.get("set") or {}), **extra_set}}
    if window is not None and isinstance(tree, Mapping):
        tree = {**tree, "window": list(window)}
    return parse_campaign(tree, source=str(p), base_dir=p.resolve().parent)


def _draw_variables(spec: CampaignSpec, draw: int) -> dict[str, Any]:
    return {name: dist.draw(np.random.default_rng([spec.seed, draw, zlib.crc32(name.encode())]))
            for name, dist in spec.random.items()}


def _operand(expr: Any, values: Mapping[str, Any]) -> Any:
    if isinstance(expr, str):
        return values[expr]
    if isinstance(expr, list):
        return [values[x] if isinstance(x, str) else x for x in expr]
    return expr


def _combine(op: str, base: Any, operand: Any, path: str) -> Any:
    def one(b: Any, x: Any) -> float:
        return float(b) * float(x) if op == "scale" else float(b) + float(x)

    if isinstance(base, (list, tuple)):
        if isinstance(operand, list):
            if len(operand) != len(base):
                msg = f"apply '{path}': {op} has {len(operand)} values for a base of {len(base)}"
                raise ParameterError(msg)
            return [one(b, x) for b, x in zip(base, operand)]
        return [one(b, operand) for b in base]
    if isinstance(operand, list):
        msg = f"apply '{path}': {op} with a list on the scalar base {base!r}"
        raise ParameterError(msg)
    return one(base, operand)


def _overrides(spec: CampaignSpec, method: str, values: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    scenario, own = spec.methods[method]
    base = runners.base_sections(scenario)
    out: dict[str, dict[str, Any]] = {}

    def put(path: str, value: Any) -> None:
        section, name = path.split(".", 1)
        out.setdefault(section, {})[name] = value

    for path, value in (*spec.fixed.items(), *own.items()):
        put(path, value)
    for path, expr in spec.apply.items():
        if isinstance(expr, Mapping):
            op, arg = next(iter(expr.items()))
            section, name = path.split(".", 1)
            current = out.get(section, {}).get(name, base.get(section, {}).get(name))
            if current is None:
                msg = f"apply '{path}': {op} needs a base value, and scenario {scenario.name} sets none"
                raise ParameterError(msg)
            put(path, _combine(op, current, _operand(arg, values), path))
        else:
            put(path, _operand(expr, values))
    return out


def plan_runs(spec: CampaignSpec, runs: int | None = None) -> list[Run]:
    """The campaign's first ``runs`` runs (all of them for None), in index order."""
    total = spec.total_runs if runs is None else min(runs, spec.total_runs)
    points, methods = spec.grid_points, list(spec.methods)
    out: list[Run] = []
    for index in range(total):
        draw, rest = divmod(index, len(points) * len(methods))
        point, m = divmod(rest, len(methods))
        values = {**points[point], **_draw_variables(spec, draw)}
        method = methods[m]
        out.append(Run(index=index, draw=draw, method=method, variables=values, vehicle=spec.vehicle,
                       scenario=str(spec.methods[method][0]), overrides=_overrides(spec, method, values),
                       window=spec.window, metrics=spec.metrics))
    return out
