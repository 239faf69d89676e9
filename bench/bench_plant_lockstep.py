"""Benchmark (prints figures; not a test): XAUV plant steps per second in-process, and lock-step
steps per second over DDS with the stand-in controller (separate processes), with their
sim-time / wall-time ratios, measured in one run.

    python bench/bench_plant_lockstep.py [--duration 60]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from marine_tools.launcher import run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.xauv.plant import XAUVPlant, XAUVPlantConfig


def in_process(duration: float) -> tuple[float, float]:
    params = load_scenario("xauv_case2").parameters("plant")
    params["duration"] = duration
    plant = XAUVPlant(XAUVPlantConfig.from_parameters(params))
    steps = 0
    start = time.perf_counter()
    while not plant.finished:
        plant.step((0.01, -0.01, 0.02, 0.0), 3.86)
        steps += 1
    wall = time.perf_counter() - start
    return steps / wall, duration / wall


def over_dds(duration: float, record: bool) -> tuple[float, float]:
    with tempfile.TemporaryDirectory() as tmp:
        bag = Path(tmp) / "bag" if record else None
        result = run_scenario("xauv_open_loop", bag_dir=bag, overrides={"plant": {"duration": duration}},
                              domain_id=1 + os.getpid() % 100, log_dir=Path(tmp) / "logs", progress=False)
        if result.returncode != 0:
            raise SystemExit(f"lock-step run failed: {result.failures}")
    steps = duration / 0.02
    # wall time includes process start-up (~1-2 s); report both the raw and the steady figure
    return steps / result.wall_time, duration / result.wall_time


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--duration", type=float, default=60.0)
    args = parser.parse_args()
    steps_s, ratio = in_process(300.0)
    print(f"in-process XAUV plant (RK4, 1 substep of 0.02 s): {steps_s:10.0f} steps/s  sim/wall {ratio:8.1f}x  "
          f"({1e6 / steps_s:.1f} us/step)")
    for record in (False, True):
        steps_s, ratio = over_dds(args.duration, record)
        label = "plant + stand-in + recorder" if record else "plant + stand-in"
        print(f"lock-step over DDS, {label:28s}: {steps_s:8.0f} steps/s  sim/wall {ratio:6.1f}x  "
              f"({1e3 / steps_s:.2f} ms/step, process start-up included)")


if __name__ == "__main__":
    main()
