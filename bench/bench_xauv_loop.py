"""Wall time per control step of the in-process XAUV loop (seed 002), total and per core.

    PYTHONPATH=src python bench/bench_xauv_loop.py [scenario.yaml] [--duration 60]

Prints the median and mean microseconds per control step for the whole loop and for each stage
(odometry round trip, reference, observers, guidance, FTTSMC, allocation, plant), and the
sim-time / wall-time ratio.  The machine's load matters: run it on an idle machine.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from marine_msgs_py.timeutil import seconds_from_ns
from marine_tools.xauv_loop import XAUVLoop, state_through_odometry

STAGES = ("odometry", "reference", "observer", "guidance", "controller", "allocator", "plant")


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

    loop = XAUVLoop.from_file(args.scenario)
    clock = time.perf_counter
    acc = {s: [] for s in STAGES}
    p = loop.plant
    for _ in range(steps):
        t_ns = p.time_ns
        c0 = clock()
        state = state_through_odometry(t_ns, p.state)
        c1 = clock()
        ref = loop.reference.sample(seconds_from_ns(t_ns))
        c2 = clock()
        obs = loop.observer.step(t_ns, state, p.fins, p.thrust)
        c3 = clock()
        gd = loop.guidance.step(t_ns, state, ref, obs.d_alpha, obs.d_beta)
        c4 = clock()
        ctrl = loop.controller.step(t_ns, state, (gd.u_d, gd.q_d, gd.r_d), (gd.u_d_dot, gd.q_d_dot, gd.r_d_dot),
                                    (obs.force_u, obs.moment_q, obs.moment_r))
        c5 = clock()
        alloc = loop.allocator.allocate(t_ns, ctrl.tau_q, ctrl.tau_r, state[5], gd.errors.position_error_norm)
        c6 = clock()
        p.step(alloc.fins, ctrl.thrust)
        c7 = clock()
        for name, a, b in zip(STAGES, (c0, c1, c2, c3, c4, c5, c6), (c1, c2, c3, c4, c5, c6, c7)):
            acc[name].append(b - a)
    print("median us per stage: " + ", ".join(f"{s} {statistics.median(v) * 1e6:.1f}" for s, v in acc.items()))


if __name__ == "__main__":
    main()
