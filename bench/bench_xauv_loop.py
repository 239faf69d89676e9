"""Wall time per control step of the in-process XAUV loop (seed 002), total and per core.

    python bench/bench_xauv_loop.py [scenario] [--duration 60] [--json]
    python bench/bench_xauv_loop.py --ab ef4ef2f [--pairs 6] [--duration 30]

Prints the median and mean wall microseconds and the mean CPU microseconds (process time, less
sensitive to a loaded machine) per control step for the whole loop and, from the chain's own
per-stage count (:class:`marine_tools.chain.StageTimes`), the median of each stage (guidance with
the reference sample, observers, the law, allocation, the plant's integration).  ``--ab REV``
measures git revision REV's code and this tree in interleaved pairs (:mod:`loop_bench`); only
APIs that exist in both are used (``XAUVLoop.from_file``, ``XAUVLoop.step``, ``StageTimes``).
The machine's load matters: compare only within one run.
"""

from __future__ import annotations

import argparse
import inspect
import statistics
import sys
import time
from pathlib import Path

from loop_bench import add_arguments, compare, report


def measure(scenario: str, duration: float) -> dict[str, float]:
    """Figures of one measurement: whole-loop median/mean wall and mean CPU us per step, per-stage medians
    (those only where the tree has the chain: not before the vehicle plug-in work, e.g. 6fabfcd)."""
    from marine_tools.xauv_loop import XAUVLoop

    loop = XAUVLoop.from_file(scenario)
    steps = int(round(duration / (loop.plant.config.control_period_ns * 1e-9)))
    clock = time.perf_counter_ns
    per_step = []
    cpu = time.process_time_ns()
    for _ in range(steps):
        t0 = clock()
        loop.step(record=False)
        per_step.append(clock() - t0)
    cpu = time.process_time_ns() - cpu
    figures = {"us_per_step_median": statistics.median(per_step) * 1e-3,
               "us_per_step_mean": statistics.fmean(per_step) * 1e-3,
               "cpu_us_per_step": cpu / steps * 1e-3}
    if "times" not in inspect.signature(XAUVLoop.from_file).parameters:
        return figures
    from marine_tools.chain import StageTimes
    times = StageTimes()
    loop = XAUVLoop.from_file(scenario, times=times)
    for _ in range(steps):
        loop.step(record=False)
    for stage, values in times.per_stage.items():
        figures[f"stage_us_median_{stage}"] = statistics.median(values) * 1e-3
    return figures


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="xauv_case2", help="scenario name or file (default xauv_case2)")
    parser.add_argument("--duration", type=float, default=60.0, help="simulated seconds per measurement")
    add_arguments(parser)
    argv = sys.argv[1:] if argv is None else argv
    args = parser.parse_args(argv)
    if args.ab:
        compare(Path(__file__).resolve(), argv, args, f"in-process XAUV loop, {args.scenario}, {args.duration:g} s")
        return
    report(f"in-process XAUV loop, {args.scenario}, {args.duration:g} s (us; stage figures: the chain's own count, "
           "the odometry round trip in the whole-loop figure only)", measure(args.scenario, args.duration),
           as_json=args.json)


if __name__ == "__main__":
    main()
