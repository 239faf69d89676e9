"""Wall time per control step of the in-process XAUV loop (seed 002), total and per core.

    python bench/bench_xauv_loop.py [scenario.yaml] [--duration 60]

Prints the median and mean microseconds per control step for the whole loop and, from the chain's
own per-stage count (:class:`marine_tools.chain.StageTimes`), for each stage (guidance with the
reference sample, observers, the law, allocation, the plant's integration), and the sim-time /
wall-time ratio.  The machine's load matters: run it on an idle machine.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from marine_tools.chain import StageTimes
from marine_tools.xauv_loop import XAUVLoop


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?",
                        default=str(Path(__file__).resolve().parents[1] / "scenarios/xauv_case2.yaml"))
    parser.add_argument("--duration", type=float, default=60.0)
    args = parser.parse_args()

    loop = XAUVLoop.from_file(args.scenario)
    steps = int(round(args.duration / (loop.plant.config.control_period_ns * 1e-9)))
    wall = time.perf_counter()
    per_step = []
    for _ in range(steps):
        t0 = time.perf_counter()
        loop.step(record=False)
        per_step.append(time.perf_counter() - t0)
    wall = time.perf_counter() - wall
    print(f"{Path(args.scenario).stem}: {steps} steps, whole loop median {statistics.median(per_step) * 1e6:.1f} us, "
          f"mean {statistics.fmean(per_step) * 1e6:.1f} us per control step, sim/wall {args.duration / wall:.0f}")

    times = StageTimes()
    loop = XAUVLoop.from_file(args.scenario, times=times)
    for _ in range(steps):
        loop.step(record=False)
    print("median us per stage (the chain's own count; the plant's outputs include the odometry round trip "
          "in the whole-loop figure only): "
          + ", ".join(f"{s} {statistics.median(v) * 1e-3:.1f}" for s, v in times.per_stage.items()))

if __name__ == "__main__":
    main()
