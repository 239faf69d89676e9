"""Seed 002 Case 2: in-process wall time per control step, and lock-step as six processes (or
composed in one): the plant's own wall time per step and the CPU per step of each process,
measured in one run (prints figures; not a test).

    python bench/bench_xauv_case2.py [--duration 300] [--no-recorder] [--composed] [--json]
    python bench/bench_xauv_case2.py --ab ef4ef2f --pairs 3 --duration 60

``--ab REV``: the same measuring code against REV's tree (multi-process) and this tree
(multi-process and composed), interleaved rounds, medians with spread and ratios
(bench/lockstep_bench.py, bench/ab.py).  The plant's count runs from step 0 to the last step's
outputs; CPU per step includes each process's start-up (about 0.5-1 s per process).
"""

from __future__ import annotations

import time
from pathlib import Path

from lockstep_bench import run_main

from marine_tools.xauv_loop import XAUVLoop

SCENARIO = "xauv_case2"


def in_process(duration: float) -> float:
    """Wall us per control step of the in-process loop."""
    loop = XAUVLoop.from_file(str(Path(__file__).resolve().parents[1] / "scenarios" / f"{SCENARIO}.yaml"))
    steps = int(round(duration / (loop.plant.config.control_period_ns * 1e-9)))
    start = time.perf_counter()
    for _ in range(steps):
        loop.step(record=False)
    return 1e6 * (time.perf_counter() - start) / steps


if __name__ == "__main__":
    run_main(Path(__file__), __doc__.split("\n\n")[0], SCENARIO, 300.0, in_process)
