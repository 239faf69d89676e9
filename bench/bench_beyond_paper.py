"""Issue 18 figures (in process): the XAUV stack and the seed 004 laws beyond the paper cases.

    python bench/bench_beyond_paper.py table      # acceptance table: 3 situations x current x observers
    python bench/bench_beyond_paper.py currents [xauv|rov5]   # every XAUV / seed 004 law in 0.2-0.5 m/s cross-currents
    python bench/bench_beyond_paper.py observer 0.3   # Case 2 MAE and FTEDO error in one current

Situations (XAUV, shipped Case 2 gains unchanged):

* ``case2``: seed 002 Case 2 as shipped (scenarios/xauv_case2.yaml and its baselines);
* ``helix``: radius 30 m, 1.5 m/s along the circle, descending 0.05 m/s, started on the path;
* ``slow_line``: a straight line north at 1.0 m/s (= the paper's u_d_min), the vehicle 5 m ahead,
  ``speed_bounds: relative_to_path``.

A cross-current is east (perpendicular to the mean direction of Case 2 and the line; on the helix it
turns through every relative direction).  "Without observers" = the observer node is not started, the
law's ``use_disturbance_estimate`` and the guidance's ``use_kinematic_estimate`` are false.  MAE of
(x_e, y_e, z_e) over ``WINDOW``; peaks over the whole run: applied fin angle, the law's thrust demand
X_T and the applied thrust (the plant's limit is 6.48 N).  Prints figures only; no assertion.
"""

from __future__ import annotations

import math
import sys
import time
from typing import Any

import numpy as np

from guidance_node.xauv_reference import helix
from marine_msgs_py.errors import MessageRejected
from marine_tools import rov5_loop
from marine_tools.scenario import load_scenario as load_scenario_file
from marine_tools.xauv_loop import XAUVLoop, load_scenario
from marine_vehicles.xauv.plant import HeldCommand, derivative

DURATION = 300.0
WINDOW = (50.0, 300.0)
OBSERVER = "controller_nodes/xauv_observer"
METHODS = {"fttsmc": "xauv_case2", "ismc": "xauv_case2_ismc", "backstepping": "xauv_case2_backstepping",
           "fuzzy_pid": "xauv_case2_fpid"}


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


def run_xauv(method: str, where: str, current: float, observers: bool) -> dict[str, Any]:
    """One in-process run; returns its figures (or the failure)."""
    sections = load_scenario(METHODS[method])
    for section, values in situation(where).items():
        sections.setdefault(section, {}).update(values)
    sections["plant"]["current.velocity"] = [0.0, current, 0.0]
    if not observers:
        sections["scenario"]["executables"] = [e for e in sections["scenario"]["executables"] if e != OBSERVER]
        sections["guidance"]["use_kinematic_estimate"] = False
        if method != "fuzzy_pid":
            sections["controller"]["use_disturbance_estimate"] = False
    loop = XAUVLoop(sections)
    try:
        rec = loop.run(DURATION).arrays()
    except (MessageRejected, OverflowError, ValueError) as exc:   # a diverged run: report it, keep going
        return {"failed": f"{type(exc).__name__}: {exc}"[:80]}
    t, e = rec["t"], rec["errors"]
    mask = (t >= WINDOW[0]) & (t <= WINDOW[1])
    mae = np.abs(e[mask, :3]).mean(axis=0)
    return {"mae": mae, "observer_error": observer_error(loop, rec) if observers else None,
            "fin": math.degrees(float(np.abs(rec["fins"]).max())),
            "demand": float(np.abs(rec["control"][:, 0]).max()), "thrust": float(np.abs(rec["thrust"]).max()),
            "final": float(np.abs(e[-1, :3]).max())}


def observer_error(loop: XAUVLoop, rec: dict[str, np.ndarray], start: float = 20.0) -> np.ndarray:
    """max |D_hat - D_eff| of (D_u, D_q, D_r) after ``start`` s.  D_eff is what the FTEDOs estimate, in
    a current too: nu_dot - f(nu) - g tau on the ground velocity, with the fins applied at t_k and the
    thrust held over the period before (nu_dot from the plant's own derivative)."""
    model, params = loop.plant.model, loop.plant.params
    g = model.input_gains
    worst = np.zeros(3)
    for k in np.nonzero(rec["t"] >= start)[0]:
        x, fins, thrust = rec["state"][k], tuple(rec["fins"][k]), float(rec["thrust"][k])
        held = HeldCommand(float(rec["t"][k]), fins, (0.0,) * 4, 0.0, thrust)
        x_dot = derivative(0.0, x, held, params)
        f = model.drift(x[5:10])
        _, _, tq, tr = model.fin_forces(x[5], fins)
        d_eff = (x_dot[5] - f[0] - g[0] * thrust, x_dot[8] - f[3] - g[3] * tq, x_dot[9] - f[4] - g[4] * tr)
        worst = np.maximum(worst, np.abs(np.asarray(rec["estimate"][k, :3]) - d_eff))
    return worst


def _row(label: str, r: dict[str, Any]) -> str:
    if "failed" in r:
        return f"| {label} | failed: {r['failed']} | | | | | |"
    m = r["mae"]
    return (f"| {label} | {m[0]:.2e} | {m[1]:.2e} | {m[2]:.2e} | {r['fin']:.1f} | "
            f"{r['demand']:.1f} / {r['thrust']:.2f} |")


def table(best_baseline: str) -> None:
    """The acceptance table of issue 18."""
    print("| method, situation, current, observers | MAE x_e (m) | MAE y_e (m) | MAE z_e (m) | peak fin (deg) "
          "| peak X_T demand / applied (N) |")
    print("|---|---|---|---|---|---|")
    for where in ("case2", "helix", "slow_line"):
        for method in ("fttsmc", best_baseline):
            for current in (0.0, 0.3):
                for observers in (True, False):
                    wall = time.perf_counter()
                    r = run_xauv(method, where, current, observers)
                    label = f"{method}, {where}, {current:.1f} m/s, {'FTEDO' if observers else 'none'}"
                    print(_row(label, r), flush=True)
                    print(f"<!-- {time.perf_counter() - wall:.1f} s wall -->", file=sys.stderr)


def currents(which: str = "both") -> None:
    """Every XAUV law (Case 2 path, with its observers) and every seed 004 law in cross-currents
    (``which``: 'xauv', 'rov5' or 'both')."""
    if which in ("xauv", "both"):
        xauv_currents()
    if which in ("rov5", "both"):
        rov5_currents()


def xauv_currents() -> None:
    """The XAUV half of :func:`currents`."""
    print("| XAUV law (Case 2 path) | current (m/s, east) | MAE x_e | MAE y_e | MAE z_e | peak fin (deg) "
          "| peak X_T demand / applied (N) | FTEDO max error D_u D_q D_r after 20 s |")
    print("|---|---|---|---|---|---|---|---|")
    for method in METHODS:
        for current in (0.0, 0.2, 0.3, 0.5):
            r = run_xauv(method, "case2", current, True)
            if "failed" in r:
                print(f"| {method} | {current:.1f} | failed: {r['failed']} | | | | |", flush=True)
                continue
            m, o = r["mae"], r["observer_error"]
            print(f"| {method} | {current:.1f} | {m[0]:.2e} | {m[1]:.2e} | {m[2]:.2e} | {r['fin']:.1f} | "
                  f"{r['demand']:.1f} / {r['thrust']:.2f} | {o[0]:.2e} {o[1]:.2e} {o[2]:.2e} |", flush=True)


def rov5_currents() -> None:
    """The seed 004 half of :func:`currents`."""
    print("| seed 004 law (eq. (46), 60 s) | current (m/s, east) | RMSE x y z (m) | RMSE theta psi (rad) "
          "| peak X, Y, Z magnitude (N) "
          "| max NDO error after 5 s (N) |")
    print("|---|---|---|---|---|---|")
    for name in ("rov5_ndob", "rov5_bftsmc", "rov5_smc", "rov5_afsmc"):
        for current in (0.0, 0.2, 0.3, 0.5):
            sc = load_scenario_file(name).with_overrides({"plant": {"current.velocity": [0.0, current, 0.0]}})
            res = rov5_loop.run_loop(sc, duration=60.0)
            late = res.t >= 5.0
            rmse = np.sqrt(np.mean(res.error[late] ** 2, axis=0))
            peak = np.abs(res.wrench).max(axis=0)
            ndo = (f"{np.abs(res.estimate[late] - res.truth[late]).max():.3g}"
                   if rov5_loop.uses_observer(sc) else "no NDO")
            print(f"| {name} | {current:.1f} | {rmse[0]:.2e} {rmse[1]:.2e} {rmse[2]:.2e} | "
                  f"{rmse[3]:.2e} {rmse[4]:.2e} | "
                  f"{peak[0]:.0f} {peak[1]:.0f} {peak[2]:.0f} | {ndo} |", flush=True)


def main(argv: list[str]) -> int:
    what = argv[1] if len(argv) > 1 else "table"
    if what == "observer":    # quick check of the FTEDO error on Case 2 (no current: should be small)
        r = run_xauv("fttsmc", "case2", float(argv[2]) if len(argv) > 2 else 0.0, True)
        print(r["mae"], r["observer_error"])
    elif what == "table":
        table(argv[2] if len(argv) > 2 else "ismc")
    elif what == "currents":
        currents(argv[2] if len(argv) > 2 else "both")
    else:
        print(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
