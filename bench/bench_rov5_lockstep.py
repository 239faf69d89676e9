"""Seed 004 (the 5-DOF vehicle, rov5_ndob): lock-step as four processes (plant, reference,
observer, controller) plus the recorder, or composed in one: the plant's own wall time per
control step and the CPU per step of each process (prints figures; not a test).

    python bench/bench_rov5_lockstep.py [--duration 60] [--no-recorder] [--composed] [--json]
    python bench/bench_rov5_lockstep.py --ab ef4ef2f --pairs 3 --duration 30

``--ab REV`` as in bench_xauv_case2.py (bench/lockstep_bench.py).
"""

from __future__ import annotations

from pathlib import Path

from lockstep_bench import run_main

SCENARIO = "rov5_ndob"

if __name__ == "__main__":
    run_main(Path(__file__), __doc__.split("\n\n")[0], SCENARIO, 60.0, None)
