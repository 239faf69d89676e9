"""Any scenario in lock-step: six processes (one per node) or composed in one, the plant's own wall time
per step and the CPU per step of each process, and the in-process figure, measured in one run (prints
figures; not a test).

    python bench/bench_lockstep.py [SCENARIO] [--duration 60] [--no-recorder] [--composed] [--json]
    python bench/bench_lockstep.py xauv_case2 --ab REV --ab-python /path/to/venv/bin/python --pairs 3

``--ab REV``: the same measuring code against REV's tree (its nodes: ``--ab-python`` is the Python of
an environment where REV is installed) and this tree (multi-process and composed), interleaved rounds,
medians with spread and ratios (bench/lockstep_bench.py, bench/ab.py).  The plant's count runs from
step 0 to the last step's outputs; CPU per step includes each process's start-up (about 0.5-1 s per
process).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from lockstep_bench import run_main


def in_process(scenario: str, duration: float) -> float:
    """Wall us per control step of the one in-process runner (nothing recorded)."""
    from marine_tools.runner import InProcessRun
    from marine_tools.scenario import load_scenario

    loaded = load_scenario(scenario)
    loaded = loaded.with_overrides({loaded.spec.role("plant").section: {"duration": duration}})
    run = InProcessRun(loaded, record=False)
    steps = 0
    start = time.perf_counter()
    while run.step():
        steps += 1
    return 1e6 * (time.perf_counter() - start) / max(steps, 1)


if __name__ == "__main__":
    argv = sys.argv[1:]
    name = argv.pop(0) if argv and not argv[0].startswith("-") else "xauv_case2"
    run_main(Path(__file__), __doc__.split("\n\n")[0], name, 60.0, lambda d: in_process(name, d), argv)
