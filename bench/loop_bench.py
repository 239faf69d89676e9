"""Shared command line of the in-process loop benchmarks (``bench_xauv_loop.py``, ``bench_rov5_loop.py``).

Each script measures its loop and hands its figures (a flat ``{name: number}`` mapping) to
:func:`report`: printed as a table, or with ``--json`` as one JSON object on the last stdout line
(what :mod:`ab` reads).  With ``--ab REV`` the script instead runs itself against git revision
``REV``'s code tree and this tree in interleaved pairs (:func:`ab.interleaved`), all children at
the same ``nice`` level, and prints both sides, the median ratio and its spread over the pairs.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
from collections.abc import Mapping
from pathlib import Path

__all__ = ["add_arguments", "compare", "report"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``--json``, ``--ab REV``, ``--pairs N``, ``--nice N``."""
    parser.add_argument("--json", action="store_true", help="print the figures as one JSON object (last line)")
    parser.add_argument("--ab", metavar="REV", default=None,
                        help="A/B: run this script on git revision REV's code (or, REV 'pure', on this tree "
                             "without the compiled build) and on this tree, interleaved")
    parser.add_argument("--pairs", type=int, default=6, help="A/B pairs (default 6)")
    parser.add_argument("--nice", type=int, default=5, help="A/B: niceness of every measuring child (default 5)")


def report(title: str, figures: Mapping[str, float], *, as_json: bool) -> None:
    """Print ``figures``: a table under ``title``, or (``as_json``) one JSON line."""
    if as_json:
        print(json.dumps(dict(figures)))
        return
    print(title)
    for key, value in figures.items():
        print(f"  {key:40s} {value:12.4g}")


def compare(script: Path, argv: list[str], args: argparse.Namespace, title: str) -> None:
    """The A/B mode: ``script`` (without the A/B options) on ``args.ab`` and this tree, interleaved."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from ab import interleaved, print_pairs

    own = {"--ab": 1, "--pairs": 1, "--nice": 1, "--json": 0}
    child_args: list[str] = []
    skip = 0
    for arg in argv:
        if skip:
            skip -= 1
            continue
        name = arg.split("=", 1)[0]
        if name in own:
            skip = own[name] if "=" not in arg else 0
            continue
        child_args.append(arg)
    os.nice(args.nice)   # inherited by every child: both sides at the same niceness
    pairs = interleaved(script, child_args, baseline=args.ab, pairs=args.pairs)
    from marine_msgs_py import accelerated
    print_pairs(f"{title}; this tree: {accelerated.status()}", pairs, args.ab)
    print("  spread of baseline/new over the pairs (min .. max):")
    for key in pairs[0][0]:
        ratios = [b[key] / n[key] for b, n in pairs if key in n and n[key]]
        if ratios:
            print(f"    {key:38s} {min(ratios):6.2f}x .. {max(ratios):6.2f}x (median {statistics.median(ratios):.2f}x)")
