"""Wall time per control step of the in-process seed 004 loop (the 5-DOF vehicle), total and per core.

    python bench/bench_rov5_loop.py [scenario] [--duration 10] [--repeats 5] [--json]
    python bench/bench_rov5_loop.py --ab ef4ef2f [--pairs 6]

Runs ``marine_tools.rov5_loop.run_loop`` ``--repeats`` times for ``--duration`` simulated seconds
and prints the median over the runs of the mean wall and CPU (process time, less sensitive to a
loaded machine) microseconds per control step (the whole loop as a user runs it, recording
included), and each stage's median from the chain's own per-stage
count (``LoopResult.step_ns``: reference, observer, controller, the plant's integration).
``--ab REV`` measures git revision REV's code and this tree in interleaved pairs (:mod:`loop_bench`);
only APIs that exist in both are used (``load_scenario``, ``run_loop``, ``LoopResult``).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

from loop_bench import add_arguments, compare, report


def measure(scenario: str, duration: float, repeats: int) -> dict[str, float]:
    """Figures: median over ``repeats`` runs of the wall and CPU us per step; per-stage medians."""
    from marine_tools.rov5_loop import load_scenario, run_loop

    loaded = load_scenario(scenario)
    per_step, cpu_per_step = [], []
    stage_ns: dict[str, list[int]] = {}
    for _ in range(repeats):
        t0, c0 = time.perf_counter_ns(), time.process_time_ns()
        result = run_loop(loaded, duration=duration)
        per_step.append((time.perf_counter_ns() - t0) / len(result.t))
        cpu_per_step.append((time.process_time_ns() - c0) / len(result.t))
        for stage, values in result.step_ns.items():
            stage_ns.setdefault(stage, []).extend(int(v) for v in values)
    figures = {"us_per_step_median": statistics.median(per_step) * 1e-3,
               "cpu_us_per_step_median": statistics.median(cpu_per_step) * 1e-3}
    for stage, samples in stage_ns.items():
        figures[f"stage_us_median_{stage}"] = statistics.median(samples) * 1e-3
    return figures


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="rov5_ndob", help="scenario name or file (default rov5_ndob)")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated seconds per run")
    parser.add_argument("--repeats", type=int, default=5, help="runs per measurement")
    add_arguments(parser)
    argv = sys.argv[1:] if argv is None else argv
    args = parser.parse_args(argv)
    if args.ab:
        compare(Path(__file__).resolve(), argv, args,
                f"in-process seed 004 loop, {args.scenario}, {args.repeats} x {args.duration:g} s")
        return
    report(f"in-process seed 004 loop, {args.scenario}, {args.repeats} x {args.duration:g} s (us per control step)",
           measure(args.scenario, args.duration, args.repeats), as_json=args.json)


if __name__ == "__main__":
    main()
