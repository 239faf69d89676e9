"""Seed 002 Case 2, in-process and as six processes in lock-step: sim/wall ratio and wall time per
control step of each, measured in one run (prints figures; not a test).

    python bench/bench_xauv_case2.py [--duration 300] [--no-recorder]

The launcher's figure includes process start-up and DDS discovery (a second or two) and the end
of the run; the plant's own count (from its log) runs from step 0 to the last step's outputs (the
wait for the readers' last acknowledgments is logged apart: with the launcher's Fast DDS profile
about 0.1 s at most, with Fast DDS's 3 s heartbeat up to 3 s).  Each node logs its CPU time at exit;
the figures per control step include start-up (about 0.5 s per process).
"""

from __future__ import annotations

import argparse
import os
import re
import tempfile
import time
from pathlib import Path

from marine_tools.launcher import run_scenario
from marine_tools.xauv_loop import XAUVLoop


def in_process(duration: float) -> tuple[float, float]:
    loop = XAUVLoop.from_file(str(Path(__file__).resolve().parents[1] / "scenarios" / "xauv_case2.yaml"))
    steps = int(round(duration / (loop.plant.config.control_period_ns * 1e-9)))
    start = time.perf_counter()
    for _ in range(steps):
        loop.step(record=False)
    wall = time.perf_counter() - start
    return duration / wall, wall / steps


CPU_LINE = re.compile(r"CPU time: ([0-9.]+) s user, ([0-9.]+) s system")


def lockstep(duration: float, record: bool) -> tuple[float, float, str, dict[str, float]]:
    """(sim/wall, wall s per step, the plant's own count, CPU s per process incl. start-up)."""
    with tempfile.TemporaryDirectory() as tmp:
        result = run_scenario("xauv_case2", bag_dir=Path(tmp) / "bag" if record else None,
                              overrides={"plant": {"duration": duration}}, domain_id=1 + os.getpid() % 100,
                              log_dir=Path(tmp) / "logs", progress=False)
        if result.returncode != 0:
            raise SystemExit(f"lock-step run failed: {result.failures}")
        logs = {log.stem.split("__")[-1]: log.read_text() for log in (Path(tmp) / "logs").glob("*.log")}
    steady = [line.split("lock-step: ", 1)[1] for line in logs["xauv_plant"].splitlines() if "lock-step: " in line]
    cpu = {name: sum(map(float, found[-1])) for name, text in logs.items() if (found := CPU_LINE.findall(text))}
    steps = duration / 0.02
    return duration / result.wall_time, result.wall_time / steps, steady[-1] if steady else "n/a", cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--duration", type=float, default=300.0)
    parser.add_argument("--no-recorder", action="store_true", help="lock-step without the recorder process")
    args = parser.parse_args()
    ratio, per_step = in_process(args.duration)
    print(f"Case 2 in-process ({args.duration:.0f} s): sim/wall {ratio:7.1f}x, "
          f"{per_step * 1e6:7.1f} us per control step "
          "(plant + 5 observers + guidance + 3 laws + allocation + odometry round trip)")
    label = "five loop processes" if args.no_recorder else "five loop processes + recorder"
    ratio, per_step, steady, cpu = lockstep(args.duration, record=not args.no_recorder)
    print(f"Case 2 lock-step, {label} ({args.duration:.0f} s): sim/wall {ratio:6.2f}x, "
          f"{per_step * 1e3:6.2f} ms per control step (start-up included); plant's own count: {steady}")
    steps = args.duration / 0.02
    print("CPU per control step (start-up included), us: " + ", ".join(
        f"{name} {seconds / steps * 1e6:.0f}" for name, seconds in sorted(cpu.items())) +
        f"; total {sum(cpu.values()) / steps * 1e6:.0f}")


if __name__ == "__main__":
    main()
