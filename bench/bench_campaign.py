"""Campaign engine figures (docs/CAMPAIGNS.md): throughput with 1 and with all local workers, and
the engine's overhead per run against the cost of one seed 002 Case 2 run.

    python bench/bench_campaign.py [--runs 8] [--duration 30] [--tasks 200] [--workers N] [--pairs 3]

1. cost of one full Case 2 run (300 s, fttsmc) in process, no engine;
2. ``--runs`` Case 2 runs of ``--duration`` s (the shipped campaign's first runs, all four methods)
   through :func:`evaluate_many` on a LocalCluster of 1 worker and of ``--workers`` (default: one per
   core), both clusters started beforehand (not counted): runs per second and the ratio, in
   ``--pairs`` interleaved pairs (order 1-N, N-1, 1-N, ...; the load of a shared machine drifts
   between two measurements), each pair with the load average, and the median ratio;
3. overhead per run: ``--tasks`` no-op tasks through the same engine on 1 worker (submit, schedule,
   run, return, ``on_result``), per task, and as a share of the full Case 2 run of (1); and, on the
   runs of (2), wall time minus the runs' own time (measured in the worker), per run.

Every figure is wall-clock time on this machine with whatever else runs on it: print ``uptime``
beside them.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

# the repository root on sys.path first, so the script runs from a checkout without an install
from marine_tools.campaign.engine import RunError, evaluate_many, open_client  # noqa: E402
from marine_tools.campaign.runners import run_one  # noqa: E402
from marine_tools.campaign.spec import Run, load_campaign, plan_runs  # noqa: E402

CAMPAIGN = ROOT / "campaigns" / "xauv_case2_disturbance.yaml"


def _shortened(run: Run, duration: float) -> Run:
    """The run with the plant's duration replaced and the error window the whole run."""
    overrides = {k: dict(v) for k, v in run.overrides.items()}
    overrides.setdefault("plant", {})["duration"] = duration
    return dataclasses.replace(run, overrides=overrides, window=None)


def _noop(x: int) -> int:
    return x


def _throughput(client: object, runs: list, workers: int) -> tuple[float, float, float]:
    """(runs per second, mean wall time per run in the worker, engine overhead per run) on ``client``."""
    start = time.perf_counter()
    results = evaluate_many(run_one, runs, scheduler=client)
    wall = time.perf_counter() - start
    failed = [r for r in results if isinstance(r, RunError)]
    if failed:
        raise RuntimeError(f"a benchmark run failed: {failed[0].traceback}")
    inside = sum(r["wall_time"] for r in results if not isinstance(r, RunError))
    return len(runs) / wall, inside / len(runs), (wall * workers - inside) / len(runs)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=8)
    parser.add_argument("--duration", type=float, default=30.0, help="simulated seconds per run in (2)")
    parser.add_argument("--tasks", type=int, default=200)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--pairs", type=int, default=3, help="interleaved (1 worker, N workers) measurements")
    args = parser.parse_args()
    print(f"load average before: {os.getloadavg()}")
    spec = load_campaign(CAMPAIGN)
    full = plan_runs(spec, 1)[0]
    start = time.perf_counter()
    run_one(full)
    case2 = time.perf_counter() - start
    print(f"(1) one full Case 2 run (300 s, fttsmc) in process: {case2:.2f} s")

    runs = [_shortened(r, args.duration) for r in plan_runs(spec, args.runs)]
    ratios, over1s = [], []
    with open_client(None, 1) as one, open_client(None, args.workers) as many:
        for client, n in ((one, 1), (many, args.workers)):
            evaluate_many(_noop, range(n), scheduler=client)          # workers warm: imports done
            evaluate_many(run_one, [_shortened(runs[0], 1.0)] * n, scheduler=client)
        for pair in range(args.pairs):
            order = [(one, 1), (many, args.workers)][:: 1 if pair % 2 == 0 else -1]
            figures = {n: _throughput(client, runs, n) for client, n in order}
            (rate1, inside1, over1), (rate_n, inside_n, over_n) = figures[1], figures[args.workers]
            ratios.append(rate_n / rate1)
            over1s.append(over1)
            print(f"(2) pair {pair}: {args.runs} Case 2 runs of {args.duration:g} s: 1 worker {rate1:.3f} runs/s "
                  f"({inside1:.2f} s per run in the worker), {args.workers} workers {rate_n:.3f} runs/s "
                  f"({inside_n:.2f} s per run); ratio {rate_n / rate1:.2f}; engine overhead per run "
                  f"(wall x workers - time in runs) / runs: 1 worker {over1 * 1e3:.1f} ms, {args.workers} "
                  f"workers {over_n * 1e3:.1f} ms; load {os.getloadavg()[0]:.2f}", flush=True)
        start = time.perf_counter()
        evaluate_many(_noop, range(args.tasks), scheduler=one, on_result=lambda i, r: None)
        per_task = (time.perf_counter() - start) / args.tasks
    over1 = statistics.median(over1s)
    print(f"    median ratio {statistics.median(ratios):.2f} over {args.pairs} pairs")
    print(f"(3) no-op task round trip on 1 worker: {per_task * 1e3:.2f} ms per task = "
          f"{per_task / case2:.3%} of a full Case 2 run (goal < 5 %); "
          f"on the runs of (2): {over1 / case2:.2%} (1 worker, median)")
    print(f"load average after: {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
