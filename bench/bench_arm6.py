"""Benchmark of the seed 000 arm cores (prints figures; no assertions).

    python bench/bench_arm6.py [--steps 2000] [--case arm6_ee_track] [--no-case] [--json]
    python bench/bench_arm6.py --ab REV [--pairs 3] [--no-case]   # A/B against a git revision (653a752 or later)

Prints the median wall time of: one plant step (1 ms = one RK4 step, four dynamics evaluations)
for the exact and the fast (augmented-inertia) added-mass variants (and, less sensitive to the other
work on this VM, their lowest CPU time per step over blocks of 10), one controller step per law,
one reference (IK) step of the helix, and the in-process wall time of a 10 s case (the one runner, with
the stage times of :class:`marine_tools.chain.StageTimes`) against the seed's MATLAB figure (76.5 s for
10 s with FT-PP-SMC-IS; marine_vehicles/arm6/README.md).  Goals: exact plant step < 150 us, controller
step < 100 us.  The VM's speed drifts: the calibration line
(numpy ``a * 2.0 + a`` on 5 floats) says how fast the machine was during the run; ``--ab REV``
runs this script with ``--json`` on REV's code tree and on this one, interleaved (bench/ab.py), and
prints each figure's baseline/new ratio.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
import timeit
from pathlib import Path

import numpy as np

from marine_tools.chain import StageTimes
from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.arm6.plant import Arm6Plant, Arm6PlantConfig
from marine_vehicles.arm6.reference import Arm6Reference, Arm6ReferenceConfig
from marine_vehicles.arm6.roles import LAWS as ARM6_LAWS
from marine_vehicles.arm6.roles import make_law

MATLAB_SECONDS_PER_10S = {"ftppsmc_is": 76.5, "nftsmc": 74.9, "aftsmc": 71.4}


def _median_us(samples: list[int]) -> float:
    return float(np.median(samples)) * 1e-3


def bench_plant(added_mass: str, steps: int) -> tuple[float, float]:
    """(median wall time of one step, lowest CPU time per step over blocks of 10 steps), us.

    The second figure is what the code costs when this shared VM lets it run: CPU time leaves
    out the time the process waits for a core, and the best block leaves out the load spikes."""
    plant = Arm6Plant(Arm6PlantConfig.from_parameters(
        {"added_mass": added_mass, "duration": 1e3, "initial_position": [0.3, 0.8, -0.5, 0.4, 0.9, 0.2],
         "initial_velocity": [0.5, -0.5, 0.8, 1.0, -1.0, 1.0]}))
    torque = np.array([20.0, 60.0, 10.0, 1.0, 1.0, 0.5])
    times = []
    for _ in range(steps):
        t0 = time.perf_counter_ns()
        plant.step(torque)
        times.append(time.perf_counter_ns() - t0)
    best = math.inf
    for _ in range(max(1, steps // 10)):
        c0 = time.process_time_ns()
        for _ in range(10):
            plant.step(torque)
        best = min(best, (time.process_time_ns() - c0) / 10)
    return _median_us(times), best * 1e-3


def bench_law(method: str, steps: int) -> float:
    law = make_law(method, {})
    rng = np.random.default_rng(1)
    q = rng.uniform(-1.0, 1.0, 6)
    zero = [0.0] * 6
    times = []
    for k in range(steps):
        qk = (q + 0.01 * np.sin(0.01 * k)).tolist()
        t0 = time.perf_counter_ns()
        law.step(k * 1_000_000, position=qk, velocity=zero, reference_position=zero, reference_velocity=zero,
                 reference_acceleration=zero)
        times.append(time.perf_counter_ns() - t0)
    return _median_us(times)


def bench_ik(steps: int) -> float:
    reference = Arm6Reference(Arm6ReferenceConfig.from_parameters({"trajectory": "ee_helix"}))
    times = []
    for k in range(steps):
        t0 = time.perf_counter_ns()
        reference.step(k * 1_000_000)
        times.append(time.perf_counter_ns() - t0)
    return _median_us(times)


def measure(args: argparse.Namespace) -> dict[str, float]:
    """Every figure of the run (us per step; s and x for the 10 s cases)."""
    a = np.ones(5)
    figures = {"calibration_us": min(timeit.repeat(lambda: a * 2.0 + a, number=10000, repeat=5)) / 10000 * 1e6}
    for added_mass in ("exact", "augmented"):
        figures[f"plant_{added_mass}_us"], figures[f"plant_{added_mass}_best_cpu_us"] = bench_plant(added_mass,
                                                                                                    args.steps)
    for method in ARM6_LAWS:
        figures[f"controller_{method}_us"] = bench_law(method, args.steps)
    figures["reference_ik_us"] = bench_ik(args.steps)
    if not args.no_case:
        for suffix in ("", *[m for m in args.methods.split(",") if m]):
            name = args.case + suffix
            start, cpu_start = time.perf_counter(), time.process_time()
            record = run_scenario(name, duration=10.0, times=StageTimes())
            wall, cpu = time.perf_counter() - start, time.process_time() - cpu_start
            figures[f"case_{name}_wall_s"] = wall
            figures[f"case_{name}_cpu_s"] = cpu
            for stage, samples in record.stage_ns.items():
                figures[f"case_{name}_{stage}_us"] = float(np.median(samples)) * 1e-3
    return figures


def report(figures: dict[str, float], args: argparse.Namespace) -> None:
    """The figures as the human-readable table."""
    print(f"calibration: numpy a * 2.0 + a (5 floats) {figures['calibration_us']:.2f} us")
    variants = (("exact", "exact added mass", " (goal < 150 us)"), ("augmented", "augmented (fast)", ""))
    for added_mass, label, goal in variants:
        print(f"plant step, {label:<19}: {figures[f'plant_{added_mass}_us']:8.1f} us median wall{goal}; "
              f"best CPU per step over blocks of 10: {figures[f'plant_{added_mass}_best_cpu_us']:.1f} us")
    for method in ARM6_LAWS:
        print(f"controller step, {method:<14}: {figures[f'controller_{method}_us']:8.1f} us (goal < 100 us)")
    print(f"reference step, helix IK       : {figures['reference_ik_us']:8.1f} us")
    if not args.no_case:
        for suffix in ("", *[m for m in args.methods.split(",") if m]):
            name = args.case + suffix
            method = load_scenario(name).parameters("controller").get("method", "ftppsmc_is")
            wall, cpu = figures[f"case_{name}_wall_s"], figures[f"case_{name}_cpu_s"]
            print(f"10 s case {name:<22}: {wall:6.1f} s wall, {cpu:6.1f} s CPU in process "
                  f"(sim/wall {10.0 / wall:.2f}x; MATLAB {MATLAB_SECONDS_PER_10S[method]} s); "
                  f"median per step: plant {figures[f'case_{name}_plant_us']:.0f} us, "
                  f"reference {figures[f'case_{name}_guidance_us']:.0f} us, "
                  f"controller {figures[f'case_{name}_controller_us']:.0f} us")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000, help="samples per micro-benchmark")
    parser.add_argument("--case", default="arm6_ee_track", help="scenario of the 10 s case (its three methods)")
    parser.add_argument("--no-case", action="store_true", help="skip the 10 s cases")
    parser.add_argument("--methods", default="_nftsmc,_aftsmc", help="suffixes of the baseline cases to run too")
    parser.add_argument("--json", action="store_true", help="print the figures as one JSON line (for bench/ab.py)")
    parser.add_argument("--ab", metavar="REV", help="A/B: this tree against git revision REV, interleaved")
    parser.add_argument("--pairs", type=int, default=3, help="interleaved pairs of the A/B run")
    args = parser.parse_args()
    if args.ab:
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        from ab import interleaved, print_pairs

        forwarded = ["--steps", str(args.steps), "--case", args.case, "--methods", args.methods]
        forwarded += ["--no-case"] if args.no_case else []
        pairs = interleaved(Path(__file__), forwarded, baseline=args.ab, pairs=args.pairs)
        print_pairs("bench_arm6", pairs, args.ab)
        return 0
    figures = measure(args)
    if args.json:
        print(json.dumps(figures))
    else:
        report(figures, args)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
