"""Seed 001 timing figures: microseconds per control step of each law, of the guidance and of the
plant, in process; optionally ms per step of a lock-step ROS run (four processes over DDS).

    PYTHONPATH=. python bench/bench_target5.py [--duration 10] [--lockstep 5]

The in-process figures come from ``marine_tools.target5_loop`` (``LoopResult.step_ns``: wall time of
the law's ``step`` alone, of the target monitor + guidance core, and of one plant control period =
two RK4 substeps of 0.005 s).  The VM's speed drifts (SPEC 10): compare figures of one run.
"""

from __future__ import annotations

import argparse
import os
import re
import tempfile
import timeit
from pathlib import Path

import numpy as np

from marine_tools.launcher import run_scenario
from marine_tools.target5_loop import load_scenario, run_loop

SCENARIOS = {"pntsmc": "target_tracking", "ptsmc": "target_tracking_ptsmc", "tsmc": "target_tracking_tsmc"}
GOAL_US = 100.0


def machine_reference() -> float:
    """us of ``a * 2.0 + a`` on 5 numpy floats (SPEC 10 quotes 2.44 us on a slow day): divides out the VM's drift."""
    a = np.ones(5)
    best = min(timeit.repeat(lambda: a * 2.0 + a, number=20000, repeat=5)) / 20000 * 1e6
    print(f"machine reference: numpy a * 2.0 + a on 5 floats {best:.2f} us")
    return best


def in_process(duration: float) -> None:
    """Median and 90th percentile per step of each core, per method."""
    print(f"in process, {duration:g} s of sim time per method (us per step: median / p90)")
    for method, name in SCENARIOS.items():
        result = run_loop(load_scenario(name), duration=duration)
        figures = {k: (float(np.median(v)) / 1e3, float(np.percentile(v, 90)) / 1e3) for k, v in result.step_ns.items()}
        law = figures["controller"][0]
        verdict = "meets" if law < GOAL_US else "misses"
        print(f"  {method:7s} law {figures['controller'][0]:7.1f} / {figures['controller'][1]:7.1f}  "
              f"guidance {figures['guidance'][0]:7.1f} / {figures['guidance'][1]:7.1f}  "
              f"plant {figures['plant'][0]:7.1f} / {figures['plant'][1]:7.1f}   "
              f"({verdict} the {GOAL_US:g} us law goal)")


def lockstep(duration: float) -> None:
    """ms per step of a lock-step run of each scenario (plant log line, start-up excluded)."""
    print(f"lock-step over DDS, {duration:g} s of sim time, no recorder (plant's own figure from step 0)")
    for method, name in SCENARIOS.items():
        with tempfile.TemporaryDirectory() as tmp:
            logs = Path(tmp) / "logs"
            result = run_scenario(name, overrides={"plant": {"duration": duration}}, domain_id=1 + os.getpid() % 100,
                                  log_dir=logs, progress=False)
            text = (logs / "plant_sim_node__target5_plant.log").read_text(errors="replace")
        found = re.search(r"([0-9.]+) ms per step", text)
        figure = f"{float(found.group(1)):.2f} ms/step" if found else "no timing line"
        print(f"  {method:7s} {figure}  (exit {result.returncode}, wall {result.wall_time:.1f} s with start-up)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=10.0, help="in-process sim seconds per method")
    parser.add_argument("--lockstep", type=float, default=0.0, help="also run lock-step for this many sim seconds")
    args = parser.parse_args()
    reference = machine_reference()
    in_process(args.duration)
    print(f"(divide by {reference:.2f} / 2.44 = {reference / 2.44:.2f} for SPEC 10's slow-day machine)")
    if args.lockstep > 0.0:
        lockstep(args.lockstep)


if __name__ == "__main__":
    main()
