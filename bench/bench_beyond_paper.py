"""Beyond the paper cases, in process: the XAUV stack and the seed 004 laws in situations and ocean currents
the papers never ran (marine_vehicles/xauv/README.md and marine_vehicles/rov5/README.md, "Beyond the paper
cases"; the current model: docs/DEVIATIONS.md, "Ocean current").

    python bench/bench_beyond_paper.py table [ismc] [--duration 300]   # 3 situations x law x current x observers
    python bench/bench_beyond_paper.py currents [xauv|rov5|both]        # every law in 0-0.5 m/s cross-currents
    python bench/bench_beyond_paper.py observer [0.3]                   # Case 2 MAE and FTEDO error in one current

Situations (XAUV, shipped Case 2 gains unchanged):

* ``case2``: seed 002 Case 2 as shipped (scenarios/xauv/xauv_case2.yaml and its baselines);
* ``helix``: radius 30 m, 1.5 m/s along the circle, descending 0.05 m/s, started on the path;
* ``slow_line``: a straight line north at 1.0 m/s (= the paper's u_d_min), the vehicle 5 m ahead,
  ``speed_bounds: relative_to_path``.

A cross-current is east (perpendicular to the mean direction of Case 2 and the line; on the helix it
turns through every relative direction).  "Without observers" = the observer node is not started, the
law's ``use_disturbance_estimate`` and the guidance's ``use_kinematic_estimate`` are false.  MAE of
(x_e, y_e, z_e) over ``WINDOW`` (clipped to the run); peaks over the whole run: applied fin angle, the law's
thrust demand X_T and the applied thrust (the plant's limit is 6.48 N).  Every run goes through the one
in-process runner (:func:`marine_tools.runner.run_scenario`) and reads its record as the evaluation does.
``--duration S`` shortens every run (default: the scenarios' 300 s XAUV and 60 s seed 004 runs).
Prints figures only; no assertion.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Mapping
from typing import Any

import numpy as np

from guidance_node.path_reference import helix
from marine_msgs_py import topics as T
from marine_tools import evaluation as ev
from marine_tools.runner import run_scenario
from marine_tools.scenario import Scenario, load_scenario, scenario_from_tree
from marine_vehicles.rov5.report import ndo_error
from marine_vehicles.xauv.evaluation import control_steps, tracking_errors
from marine_vehicles.xauv.plant import HeldCommand, XAUVPlant, XAUVPlantConfig, derivative

WINDOW = (50.0, 300.0)
OBSERVER = "controller_nodes/xauv_observer"
METHODS = {"fttsmc": "xauv_case2", "ismc": "xauv_case2_ismc", "backstepping": "xauv_case2_backstepping",
           "fuzzy_pid": "xauv_case2_fpid"}
ROV5 = ("rov5_ndob", "rov5_bftsmc", "rov5_smc", "rov5_afsmc")


def situation(name: str) -> dict[str, dict[str, Any]]:
    """Section overrides of a situation (on top of a Case 2 scenario file)."""
    if name == "case2":
        return {}
    if name == "helix":
        return {"guidance": helix((0.0, 0.0, 10.0), 30.0, 1.5, 0.05),
                "plant": {"initial_state": [30.0, 0.0, 10.0, 0.0, 0.5 * math.pi, 1.5, 0.0, 0.0, 0.0, 0.0]}}
    if name == "slow_line":
        return {"guidance": {"reference.type": "parametric", "reference.origin": [0.0, 10.0, 10.0],
                             "reference.velocity": [1.0, 0.0, 0.0], "reference.amplitude": [0.0, 0.0, 0.0],
                             "reference.frequency": [0.0, 0.0, 0.0], "speed_bounds": "relative_to_path"},
                "plant": {"initial_state": [5.0, 10.0, 10.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]}}
    raise ValueError(name)


def without_observer(scenario: Scenario, method: str) -> Scenario:
    """The scenario without the observer node: its section and executable gone, both estimate switches off."""
    sections = {s: dict(body) for s, body in scenario.sections.items() if s != "observer"}
    sections["scenario"]["executables"] = [e for e in scenario.executables if e != OBSERVER]
    sections["guidance"]["use_kinematic_estimate"] = False
    if method != "fuzzy_pid":     # model-free: it has no switch and reads no estimate it could do without
        sections["controller"]["use_disturbance_estimate"] = False
    return scenario_from_tree({s: {"ros__parameters": body} for s, body in sections.items()}, path=scenario.path)


def xauv_scenario(method: str, where: str, current: float, observers: bool, duration: float | None) -> Scenario:
    """The Case 2 scenario of ``method`` in situation ``where`` with an east current (m/s)."""
    overrides: dict[str, dict[str, Any]] = {s: dict(v) for s, v in situation(where).items()}
    overrides.setdefault("plant", {})["current.velocity"] = [0.0, current, 0.0]
    if duration is not None:
        overrides["plant"]["duration"] = duration
    scenario = load_scenario(METHODS[method]).with_overrides(overrides)
    return scenario if observers else without_observer(scenario, method)


def run_xauv(method: str, where: str, current: float, observers: bool, duration: float | None = None) -> dict[str, Any]:
    """One in-process run; its figures (or the failure: a diverged run raises, and the table goes on)."""
    scenario = xauv_scenario(method, where, current, observers, duration)
    try:
        record = run_scenario(scenario)
        t, e = tracking_errors(record)
    except Exception as exc:  # noqa: BLE001 - a diverged run is a row of the table, not the end of the study
        return {"failed": f"{type(exc).__name__}: {exc}"[:80]}
    window = (WINDOW[0], min(WINDOW[1], float(t[-1]))) if t[-1] > WINDOW[0] else None
    mae = ev.mae(t, e, window)
    steps = control_steps(record)
    applied = steps.array(T.ACTUATORS_APPLIED)
    demand = steps.array(T.WRENCH_COMMAND)
    return {"mae": mae, "window": window,
            "observer_error": observer_error(scenario, record) if observers else None,
            "fin": math.degrees(float(np.abs(applied[:, 0:4]).max())),
            "demand": float(np.abs(demand[:, 0]).max()), "thrust": float(np.abs(applied[:, 8]).max()),
            "final": float(np.abs(e[-1]).max())}


def observer_error(scenario: Scenario, record: Any, start: float = 20.0) -> np.ndarray:
    """max |D_hat - D_eff| of (D_u, D_q, D_r) after ``start`` s.  D_eff is what the FTEDOs estimate, in
    a current too: nu_dot - f(nu) - g tau on the ground velocity, with the fins applied at t_k and the
    thrust held over the period before (nu_dot from the plant's own derivative); the estimate's forces
    are divided by the inertias (docs/CONVENTIONS.md, "Frames and units")."""
    plant = XAUVPlant(XAUVPlantConfig.from_parameters(scenario.parameters("plant")))
    model, params = plant.model, plant.params
    g, inertia = model.input_gains, model.inertias
    t, (state, applied, estimate) = control_steps(record).aligned(T.ODOM, T.ACTUATORS_APPLIED, T.DISTURBANCE_ESTIMATE)
    worst = np.zeros(3)
    for k in np.nonzero(t >= start)[0]:
        x, fins, thrust = tuple(state[k]), tuple(applied[k, 0:4]), float(applied[k, 8])
        held = HeldCommand(float(t[k]), fins, (0.0,) * 4, 0.0, thrust)
        x_dot = derivative(0.0, x, held, params)
        f = model.drift(x[5:10])
        _, _, tq, tr = model.fin_forces(x[5], fins)
        d_eff = (x_dot[5] - f[0] - g[0] * thrust, x_dot[8] - f[3] - g[3] * tq, x_dot[9] - f[4] - g[4] * tr)
        d_hat = (estimate[k, 0] / inertia[0], estimate[k, 3] / inertia[3], estimate[k, 4] / inertia[4])
        worst = np.maximum(worst, np.abs(np.asarray(d_hat) - d_eff))
    return worst


def _window(r: Mapping[str, Any]) -> str:
    w = r["window"]
    return "whole run" if w is None else f"{w[0]:g}-{w[1]:g} s"


def _row(label: str, r: Mapping[str, Any]) -> str:
    if "failed" in r:
        return f"| {label} | failed: {r['failed']} | | | | | |"
    m = r["mae"]
    return (f"| {label} | {m[0]:.2e} | {m[1]:.2e} | {m[2]:.2e} | {r['fin']:.1f} | "
            f"{r['demand']:.1f} / {r['thrust']:.2f} | {_window(r)} |")


def table(best_baseline: str, duration: float | None) -> None:
    """Three situations x {fttsmc, the best baseline} x {no current, 0.3 m/s} x {with, without observers}."""
    print("| method, situation, current, observers | MAE x_e (m) | MAE y_e (m) | MAE z_e (m) | peak fin (deg) "
          "| peak X_T demand / applied (N) | MAE window |")
    print("|---|---|---|---|---|---|---|")
    for where in ("case2", "helix", "slow_line"):
        for method in ("fttsmc", best_baseline):
            for current in (0.0, 0.3):
                for observers in (True, False):
                    wall = time.perf_counter()
                    r = run_xauv(method, where, current, observers, duration)
                    label = f"{method}, {where}, {current:.1f} m/s, {'FTEDO' if observers else 'none'}"
                    print(_row(label, r), flush=True)
                    print(f"<!-- {time.perf_counter() - wall:.1f} s wall -->", file=sys.stderr)


def xauv_currents(duration: float | None) -> None:
    """Every XAUV law (Case 2 path, with its observers) in east cross-currents of 0-0.5 m/s."""
    print("| XAUV law (Case 2 path) | current (m/s, east) | MAE x_e | MAE y_e | MAE z_e | peak fin (deg) "
          "| peak X_T demand / applied (N) | FTEDO max error D_u D_q D_r after 20 s |")
    print("|---|---|---|---|---|---|---|---|")
    for method in METHODS:
        for current in (0.0, 0.2, 0.3, 0.5):
            r = run_xauv(method, "case2", current, True, duration)
            if "failed" in r:
                print(f"| {method} | {current:.1f} | failed: {r['failed']} | | | | |", flush=True)
                continue
            m, o = r["mae"], r["observer_error"]
            print(f"| {method} | {current:.1f} | {m[0]:.2e} | {m[1]:.2e} | {m[2]:.2e} | {r['fin']:.1f} | "
                  f"{r['demand']:.1f} / {r['thrust']:.2f} | {o[0]:.2e} {o[1]:.2e} {o[2]:.2e} |", flush=True)


def rov5_currents(duration: float | None) -> None:
    """Every seed 004 law (eq. (46)) in east cross-currents of 0-0.5 m/s, 60 s (or ``duration``)."""
    length = 60.0 if duration is None else duration
    print(f"| seed 004 law (eq. (46), {length:g} s) | current (m/s, east) | RMSE x y z (m) after 5 s "
          "| RMSE theta psi (rad) after 5 s | peak X, Y, Z magnitude (N) | max NDO error after 5 s (N) |")
    print("|---|---|---|---|---|---|")
    for name in ROV5:
        for current in (0.0, 0.2, 0.3, 0.5):
            scenario = load_scenario(name).with_overrides(
                {"plant": {"current.velocity": [0.0, current, 0.0], "duration": length}})
            record = run_scenario(scenario)
            t, (state, reference) = record.aligned(T.ODOM, T.REFERENCE)
            e = state[:, 0:5] - reference[:, 0, :]
            e[:, 3:] = ev.wrap_angle(e[:, 3:])
            late = t >= 5.0
            rmse = np.sqrt(np.mean(e[late] ** 2, axis=0))
            peak = np.abs(record.array(T.WRENCH_COMMAND)).max(axis=0)
            if record.has(T.DISTURBANCE_ESTIMATE):
                td, estimate, truth = ndo_error(record)
                ndo = f"{np.abs(estimate[td >= 5.0] - truth[td >= 5.0]).max():.3g}"
            else:
                ndo = "no NDO"
            print(f"| {name} | {current:.1f} | {rmse[0]:.2e} {rmse[1]:.2e} {rmse[2]:.2e} | "
                  f"{rmse[3]:.2e} {rmse[4]:.2e} | {peak[0]:.0f} {peak[1]:.0f} {peak[2]:.0f} | {ndo} |", flush=True)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("what", nargs="?", default="table", choices=("table", "currents", "observer"))
    parser.add_argument("arg", nargs="?", default=None,
                        help="table: the baseline (default ismc); currents: xauv, rov5 or both; observer: m/s")
    parser.add_argument("--duration", type=float, default=None, help="every run's length (s)")
    args = parser.parse_args(argv)
    if args.what == "observer":    # quick check of the FTEDO error on Case 2 (no current: should be small)
        r = run_xauv("fttsmc", "case2", float(args.arg or 0.0), True, args.duration)
        print(r.get("failed") or f"MAE {r['mae']} over {_window(r)}; FTEDO max error {r['observer_error']}")
    elif args.what == "table":
        table(args.arg or "ismc", args.duration)
    else:
        which = args.arg or "both"
        if which in ("xauv", "both"):
            xauv_currents(args.duration)
        if which in ("rov5", "both"):
            rov5_currents(args.duration)
    return 0


if __name__ == "__main__":
    sys.exit(main())
