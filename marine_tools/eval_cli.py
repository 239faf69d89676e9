"""``marine-eval BAG [BAG...]``: SPEC 6 metrics of recorded runs beside the papers' tables (SPEC 9).

Reads each bag through :class:`marine_bags.BagReader` (its columnar fast path: only the topics
needed, no message objects), converts with :mod:`marine_msgs_py.conversions` (the one home of the
ENU/FLU <-> NED/FRD rules; every sample goes through the converters on a light row view), computes
the metrics of :mod:`marine_tools.evaluation` and prints them beside the paper's figures of
:mod:`marine_tools.paper_tables`.  Times are header stamps (sim time), never log times.

What is evaluated is the vehicle's business: the bag names its vehicle (``custom_data
['marine.vehicle']``, else the ``scenario.vehicle`` of the stored scenario; ``--vehicle`` for bags of
other stacks), and :func:`marine_tools.registry.get_vehicle` gives its entry, whose ``evaluate``
returns the error channels, the paper's table figures and the actuator figures (seed 002: Serret-Frenet
x_e, y_e, z_e beside Table 6 / 8 over the paper's window; seed 004: e = eta - eta_r beside Table 1).
The paper column is the entry's label of the scenario's ``controller.method``.  A vehicle whose
bags hold no odometry (the seed 000 arm: joint states) names its own ``bag_report`` in its entry,
and ``marine-eval`` prints that report (``--csv`` / ``--markdown`` rows are odometry runs only).

Sim time: stamps are used as they are when the first odometry stamp is below one hour (our sim-time
runs start at 0), else relative to the first odometry stamp (a run recorded on wall time).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from marine_msgs_py import topics as T
from marine_msgs_py.errors import MarineError
from marine_tools import evaluation as ev
from marine_tools.eval_report import RunResult, format_result, write_csv, write_markdown, write_plots
from marine_tools.registry import get_vehicle, known_vehicles, resolve
from marine_tools.run_data import RunData, load_run, vehicle_of_bag_file

__all__ = ["RunData", "RunResult", "evaluate_bag", "evaluate_run", "format_result", "load_run", "main", "write_plots"]


def evaluate_run(run: RunData, *, window: tuple[float, float] | None = None, band: float = 0.05,
                 tail: float = 10.0) -> RunResult:
    """Metrics of a loaded run: the vehicle entry's channels and figures, then SPEC 6's channel metrics."""
    parts = get_vehicle(run.vehicle).evaluate(run, window=window)
    channels = ev.channel_metrics(run.t, parts.errors, window=parts.window, band=band, tail=tail)
    return RunResult(run=run, window=parts.window, errors=parts.errors, channels=channels, actuators=parts.actuators,
                     limits=parts.limits, paper=parts.paper, paper_label=parts.paper_label)


def evaluate_bag(path: str | Path, **kwargs: Any) -> RunResult:
    """:func:`load_run` then :func:`evaluate_run` (keyword arguments split between them)."""
    eval_keys = {"window", "band", "tail"}
    t0 = time.perf_counter()
    run = load_run(path, **{k: v for k, v in kwargs.items() if k not in eval_keys})
    result = evaluate_run(run, **{k: v for k, v in kwargs.items() if k in eval_keys})
    result.seconds = time.perf_counter() - t0
    return result


# --- command line ----------------------------------------------------------------------------

def _topic_map(items: Sequence[str]) -> dict[str, str]:
    out = {}
    for item in items:
        old, sep, new = item.partition("=")
        if not sep or not old or not new:
            msg = f"--topic-map {item!r}: expected OLD=NEW"
            raise argparse.ArgumentTypeError(msg)
        out[old] = new
    return out


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="marine-eval", description=__doc__.split("\n\n")[0])
    p.add_argument("bags", nargs="+", metavar="BAG", help="rosbag2 MCAP directory or .mcap file")
    p.add_argument("--plots", metavar="DIR", help="write PNG plots into DIR")
    p.add_argument("--window", nargs=2, type=float, metavar=("T0", "T1"),
                   help="steady-state window for MAE/VAR (s); default: the paper's for the bag's scenario")
    p.add_argument("--band", type=float, default=0.05, help="convergence band |e| <= BAND (m or rad; default 0.05)")
    p.add_argument("--tail", type=float, default=10.0, help="steady-state error over the last TAIL s (default 10)")
    p.add_argument("--csv", metavar="F", help="write one CSV row per run")
    p.add_argument("--markdown", metavar="F", help="write a Markdown table, one row per run")
    p.add_argument("--topic-map", nargs="+", default=[], metavar="OLD=NEW", help="rename topics of other stacks")
    p.add_argument("--allow-truncated", action="store_true", help="evaluate the readable part of a truncated bag")
    p.add_argument("--vehicle", choices=known_vehicles(), default=None,
                   help="the vehicle of bags that do not record one (other stacks' bags); default: the bag's")
    p.add_argument("--scenario", help="scenario name to assume (overrides the bag's custom_data)")
    p.add_argument("--frames", nargs=2, default=[T.WORLD_FRAME, T.BODY_FRAME], metavar=("WORLD", "BODY"),
                   help="frame ids of the odometry (ENU world, FLU body; default map base_link)")
    p.add_argument("--path-topic", help="nav_msgs/Path topic to use when there is no 'reference'")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Console script ``marine-eval``."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        topic_map = _topic_map(args.topic_map)
    except argparse.ArgumentTypeError as exc:
        parser.error(str(exc))
    results: list[RunResult] = []
    failed = 0
    for bag in args.bags:
        try:
            spec = vehicle_of_bag_file(bag, args.vehicle, allow_truncated=args.allow_truncated)
            if spec.bag_report:
                print(resolve(spec.bag_report)(bag, plots=args.plots))
                continue
            res = evaluate_bag(bag, topic_map=topic_map, allow_truncated=args.allow_truncated, vehicle=args.vehicle,
                               scenario=args.scenario, frames=tuple(args.frames), path_topic=args.path_topic,
                               window=tuple(args.window) if args.window else None, band=args.band, tail=args.tail,
                               disturbances=bool(args.plots))
        except MarineError as exc:
            print(f"marine-eval: {bag}: {exc}", file=sys.stderr)
            failed += 1
            continue
        results.append(res)
        print(format_result(res))
        if args.plots:
            for p in write_plots(res, args.plots):
                print(f"   wrote {p}")
    if results and args.csv:
        write_csv(results, args.csv)
    if results and args.markdown:
        write_markdown(results, args.markdown)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
