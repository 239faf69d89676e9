"""Off the paper's script: the steady current at which each path-following law loses its path, with the
current compensation of the observer (:mod:`controller_nodes.current_observer`) off and on, and with the
current measured by a DVL's water track (marine_vehicles/xauv/README.md, "Off the paper's script"); and the
feasible-draw rates of the shipped off-script campaigns.

    python bench/bench_off_script.py loss [--duration 100] [--step 0.1] [--top 0.8]
    python bench/bench_off_script.py rates CAMPAIGN.yaml RESULTS.csv [CAMPAIGN.yaml RESULTS.csv ...]

``loss``: per law and direction a scan of steady current speeds step, 2 step, .. top (m/s); the speed printed
is the first at which the path is lost (the run stops with an error, or |p - p_d| >= LOST m somewhere from
WINDOW_START s on), "> top" if none.  XAUV laws: seed 002 Case 2 (its path runs north, so a head current is
toward the south, a following one toward the north, a beam one toward the east), each on its shipped
scenario shortened to ``--duration`` s, the vehicle started as the scenario starts it but moving with the
water (nu_0 = (1, 0, 0) + the current).  "off" is ``observer.current_compensation`` false: the code path of
the laws before the compensation, float for float (the fuzzy PID ignores the estimate: "on" only); "water
track" is "on" with the plant's ``water_track`` read by the observer and the allocator.  The
described REMUS twin (fossen6, FTLOS guidance and the velocity-tracking law ``los_velocity``, no observer) on
its lawnmower, whose first leg runs north, is scanned for its whole 170 s with its law on the ground velocity
and on the water track (the shipped setting); its path is lost when the error is still >= LOST m over the last
SETTLED s or reaches half the leg spacing (its turns' overshoot, bounded by its yaw authority, is not a loss).

``rates``: per method, the runs, the feasible draws (metric ``feasible``; for a run that ended in an error,
judged from its scenario) and the share of those that passed.
Prints figures only; no assertion.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from typing import Any

import numpy as np

from marine_msgs_py import topics as T
from marine_tools.campaign.results import read_rows
from marine_tools.campaign.runners import merged_scenario
from marine_tools.campaign.spec import load_campaign, plan_runs
from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.xauv.evaluation import tracking_errors

LOST = 0.5                 # m
WINDOW_START = 50.0        # s: the error window is WINDOW_START .. end (Case 2's steady-state window starts at 50 s)
DIRECTIONS = {"head": (-1.0, 0.0, 0.0), "beam": (0.0, 1.0, 0.0), "following": (1.0, 0.0, 0.0)}
XAUV = {"fttsmc": "xauv_case2", "ismc": "xauv_case2_ismc", "backstepping": "xauv_case2_backstepping",
        "fuzzy_pid": "xauv_case2_fpid"}
REMUS = "remus100_twin_lawnmower"
SETTLED = 20.0             # s: the REMUS twin's last 20 s, the end of its last leg
LEG_SPACING = 10.0         # m: between the lawnmower's legs


def xauv_lost(scenario: str, current: Sequence[float], compensation: bool, duration: float,
              water_track: bool = False) -> bool:
    """True if the XAUV run of ``scenario`` in ``current`` (NED, m/s) loses the path (module docstring)."""
    base = load_scenario(scenario)
    start = list(base.resolved("plant")["initial_state"])
    start[5:8] = [1.0 + current[0], current[1], current[2]]
    try:
        record = run_scenario(base, duration=duration, overrides={
            "plant": {"current.velocity": list(current), "initial_state": start, "water_track": water_track},
            "observer": {"current_compensation": compensation, "water_velocity_input": water_track},
            "allocator": {"water_velocity_input": water_track}})
        t, e = tracking_errors(record)
    except Exception:  # noqa: BLE001 - a diverged run is a lost path, not the end of the scan
        return True
    late = t >= WINDOW_START
    return bool(np.linalg.norm(e[late], axis=1).max() >= LOST)


def remus_lost(current: Sequence[float], water_track: bool) -> bool:
    """True if the REMUS twin loses its lawnmower in ``current``: |p - p_d| >= LOST m over the last SETTLED s
    (the end of the last leg) or >= LEG_SPACING / 2 anywhere from WINDOW_START on (it drifted toward a
    neighbouring leg).  ``water_track``: the plant's water track read by the law (the shipped scenario's
    setting), else the law on the ground velocity."""
    base = load_scenario(REMUS)
    start = list(base.resolved("plant")["initial_state"])
    start[6:9] = [start[6] + current[0], current[1], current[2]]
    try:
        record = run_scenario(base, overrides={
            "plant": {"current.velocity": list(current), "initial_state": start, "water_track": water_track},
            "controller": {"water_velocity_input": water_track}})
        t, (state, reference) = record.aligned(T.ODOM, T.REFERENCE)
    except Exception:  # noqa: BLE001 - as above
        return True
    error = np.linalg.norm(state[:, 0:3] - reference[:, 0, 0:3], axis=1)
    late, end = t >= WINDOW_START, t >= t[-1] - SETTLED
    return bool(error[end].max() >= LOST or error[late].max() >= LEG_SPACING / 2)


def scan(lost: Any, step: float, top: float) -> str:
    """The first speed of step, 2 step, .. top at which ``lost(speed)`` holds, or "> top"."""
    for i in range(1, int(round(top / step)) + 1):
        speed = round(i * step, 6)
        if lost(speed):
            return f"{speed:g}"
    return f"> {top:g}"


def loss_table(duration: float, step: float, top: float) -> None:
    """The loss speeds per law, direction and compensation (module docstring)."""
    print("| law (path) | compensation | head (m/s) | beam (m/s) | following (m/s) |")
    print("|---|---|---|---|---|")
    modes = {"off": (False, False), "on": (True, False), "water track": (True, True)}
    for law, scenario in XAUV.items():
        for mode, (compensation, water) in modes.items():
            if law == "fuzzy_pid" and mode == "off":   # it ignores the estimate
                continue
            cells = [scan(lambda s, d=d, n=scenario, on=compensation, w=water:
                          xauv_lost(n, [s * c for c in d], on, duration, w), step, top)
                     for d in DIRECTIONS.values()]
            print(f"| {law} (Case 2, {duration:g} s) | {mode} | " + " | ".join(cells) + " |", flush=True)
    for mode, water in (("none (ground velocity)", False), ("water track", True)):
        cells = [scan(lambda s, d=d, w=water: remus_lost([s * c for c in d], w), step, top)
                 for d in DIRECTIONS.values()]
        print(f"| los_velocity (fossen6 REMUS twin, lawnmower 170 s) | {mode} | " + " | ".join(cells) + " |",
              flush=True)


def feasible_of(spec: Any, rows: Sequence[dict[str, str]]) -> dict[int, bool]:
    """Run index -> feasible: the row's metric, or for an error row (no metrics) its situation judged from the
    campaign's scenario of that run by the campaign's vehicle (``marine_vehicles.<vehicle>.situation``'s
    ``situation_feasible``)."""
    runs = {run.index: run for run in plan_runs(spec)}
    out = {}
    for row in rows:
        index = int(row["run"])
        if row["feasible"] not in (None, ""):
            out[index] = float(row["feasible"]) == 1.0
            continue
        situation_feasible = importlib.import_module(f"marine_vehicles.{spec.vehicle}.situation").situation_feasible
        scenario = merged_scenario(runs[index])
        plant = scenario.resolved("plant")
        steps = int(round(plant["duration"] / plant["control_period"]))
        out[index] = situation_feasible(plant, scenario.resolved("guidance"),
                                        [k * plant["control_period"] for k in range(steps + 1)])
    return out


def rates(files: Sequence[str]) -> None:
    """Per method of each (campaign file, results.csv) pair: runs, feasible draws, passes among them."""
    print("| campaign | method | runs | feasible | passed of the feasible | passed of the infeasible |")
    print("|---|---|---|---|---|---|")
    for campaign, results in zip(files[0::2], files[1::2]):
        spec = load_campaign(campaign)
        rows = read_rows(results)
        feasible = feasible_of(spec, rows)
        for method in spec.methods:
            mine = [r for r in rows if r["method"] == method]
            ok = [r for r in mine if feasible[int(r["run"])]]
            bad = [r for r in mine if not feasible[int(r["run"])]]
            passed = sum(bool(r["success"]) for r in ok)
            share = f"{100.0 * passed / len(ok):.1f} %" if ok else "-"
            print(f"| {spec.name} | {method} | {len(mine)} | {len(ok)} | {passed} ({share}) | "
                  f"{sum(bool(r['success']) for r in bad)} of {len(bad)} |")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("what", choices=("loss", "rates"))
    parser.add_argument("files", nargs="*", help="rates: pairs of a campaign file and its results.csv")
    parser.add_argument("--duration", type=float, default=100.0, help="XAUV run length (s)")
    parser.add_argument("--step", type=float, default=0.1, help="current speed step (m/s)")
    parser.add_argument("--top", type=float, default=0.8, help="largest current speed scanned (m/s)")
    args = parser.parse_args(argv)
    if args.what == "loss":
        loss_table(args.duration, args.step, args.top)
    else:
        rates(args.files)
    return 0


if __name__ == "__main__":
    sys.exit(main())
