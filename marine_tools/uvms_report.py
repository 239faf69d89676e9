"""MS-ISMC against SMC side by side on the UVMS cases (seed 003), in process, with PNG plots.

    python -m marine_tools.uvms_report [--plots DIR] [--pairs uvms_setpoint:uvms_setpoint_smc ...]

Per pair of scenarios (MS-ISMC, SMC) it prints settling time (2 %) and steady error per coordinate in
the paper's order, peak efforts, saturated time, control total variation and the GA cost J.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence
from pathlib import Path

from marine_tools.uvms_evaluation import evaluate, format_metrics, plot_result
from marine_tools.uvms_loop import load_scenario, run_loop

__all__ = ["main"]

DEFAULT_PAIRS = ("uvms_setpoint:uvms_setpoint_smc", "uvms_track:uvms_track_smc")


def main(argv: Sequence[str] | None = None) -> int:
    """Console entry."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", nargs="*", default=list(DEFAULT_PAIRS), help="MSISMC_SCENARIO:SMC_SCENARIO")
    parser.add_argument(
        "--extra",
        nargs="*",
        default=["uvms_setpoint_paper_gains", "uvms_track_paper_speed"],
        help="further scenarios to report alone",
    )
    parser.add_argument("--plots", type=Path, default=None, help="directory for the PNG plots")
    args = parser.parse_args(argv)
    names = [n for pair in args.pairs for n in pair.split(":")] + list(args.extra)
    for name in names:
        started = time.perf_counter()
        result = run_loop(load_scenario(name))
        wall = time.perf_counter() - started
        print(format_metrics(result, evaluate(result)))
        print(f"(wall {wall:.1f} s)\n")
        if args.plots is not None:
            plot_result(result, args.plots / name)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
