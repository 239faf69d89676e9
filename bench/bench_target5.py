"""Seed 001 timing figures: microseconds per control step of each law, of the guidance and of the
plant, in process; optionally ms per step of a lock-step ROS run (four processes over DDS).

    PYTHONPATH=. python bench/bench_target5.py [--duration 10] [--lockstep 5] [--json]
    PYTHONPATH=. python bench/bench_target5.py --ab ef4ef2f [--pairs 3] [--duration 10] [--lockstep 5]
    PYTHONPATH=. python bench/bench_target5.py --law-ab ef4ef2f [--duration 10]

The in-process figures come from ``marine_tools.target5_loop`` (``LoopResult.step_ns``: wall time of
the law's ``step`` alone, of the target monitor + guidance core, and of one plant control period =
two RK4 substeps of 0.005 s).  The VM's speed drifts (SPEC 10): compare figures of one run.
``--json`` prints the figures as one JSON object on the last line (what ``bench/ab.py`` reads);
``--ab REV`` measures this tree against git revision REV's, interleaved in pairs (``bench/ab.py``).
``--law-ab REV`` is the A/B least disturbed by the VM's load: REV's law module and this tree's law both
run inside this tree's loop on the same inputs at every step; which one goes first alternates per step
and only the first one's time counts (its caches as cold as the loop leaves them); their outputs
must be equal (same floats) or the run stops.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import re
import sys
import tempfile
import time
import timeit
from pathlib import Path
from typing import Any
from unittest import mock

import numpy as np

from marine_tools.launcher import run_scenario
from marine_tools.target5_loop import load_scenario, run_loop

SCENARIOS = {"pntsmc": "target_tracking", "ptsmc": "target_tracking_ptsmc", "tsmc": "target_tracking_tsmc"}
GOAL_US = 100.0


def machine_reference(*, quiet: bool = False) -> float:
    """us of ``a * 2.0 + a`` on 5 numpy floats (SPEC 10 quotes 2.44 us on a slow day): divides out the VM's drift."""
    a = np.ones(5)
    best = min(timeit.repeat(lambda: a * 2.0 + a, number=20000, repeat=5)) / 20000 * 1e6
    if not quiet:
        print(f"machine reference: numpy a * 2.0 + a on 5 floats {best:.2f} us")
    return best


def in_process(duration: float, *, quiet: bool = False) -> dict[str, float]:
    """Median and 90th percentile per step of each core, per method (us)."""
    if not quiet:
        print(f"in process, {duration:g} s of sim time per method (us per step: median / p90)")
    figures: dict[str, float] = {}
    for method, name in SCENARIOS.items():
        result = run_loop(load_scenario(name), duration=duration)
        for core in ("controller", "guidance", "plant"):
            values = result.step_ns[core]
            figures[f"{method}.{core}_us_median"] = float(np.median(values)) / 1e3
            figures[f"{method}.{core}_us_p90"] = float(np.percentile(values, 90)) / 1e3
        if not quiet:
            law = figures[f"{method}.controller_us_median"]
            verdict = "meets" if law < GOAL_US else "misses"
            print(f"  {method:7s} " + "  ".join(
                f"{label} {figures[f'{method}.{core}_us_median']:7.1f} / {figures[f'{method}.{core}_us_p90']:7.1f}"
                for label, core in (("law", "controller"), ("guidance", "guidance"), ("plant", "plant")))
                + f"   ({verdict} the {GOAL_US:g} us law goal)")
    return figures


def lockstep(duration: float, *, quiet: bool = False) -> dict[str, float]:
    """ms per step of a lock-step run of each scenario (plant log line, start-up excluded)."""
    if not quiet:
        print(f"lock-step over DDS, {duration:g} s of sim time, no recorder (plant's own figure from step 0)")
    domain = int(os.environ.get("ROS_DOMAIN_ID", str(1 + os.getpid() % 100)))
    figures: dict[str, float] = {}
    for method, name in SCENARIOS.items():
        with tempfile.TemporaryDirectory() as tmp:
            logs = Path(tmp) / "logs"
            result = run_scenario(name, overrides={"plant": {"duration": duration}}, domain_id=domain,
                                  log_dir=logs, progress=False)
            text = (logs / "plant_sim_node__target5_plant.log").read_text(errors="replace")
        found = re.search(r"([0-9.]+) ms per step", text)
        if found:
            figures[f"{method}.lockstep_ms_per_step"] = float(found.group(1))
        if not quiet:
            figure = f"{float(found.group(1)):.2f} ms/step" if found else "no timing line"
            print(f"  {method:7s} {figure}  (exit {result.returncode}, wall {result.wall_time:.1f} s with start-up)")
    return figures


class _BothLaws:
    """The baseline's law and this tree's law stepped on the same inputs; see ``--law-ab``."""

    def __init__(self, baseline: Any, new: Any) -> None:
        self.laws = {"baseline": baseline, "new": new}
        self.times: dict[str, list[int]] = {"baseline": [], "new": []}
        self._k = 0

    def step(self, stamp_ns: int, **inputs: Any) -> Any:
        first, second = ("baseline", "new") if self._k % 2 == 0 else ("new", "baseline")
        self._k += 1
        t0 = time.perf_counter_ns()
        out = {first: self.laws[first].step(stamp_ns, **inputs)}
        self.times[first].append(time.perf_counter_ns() - t0)
        out[second] = self.laws[second].step(stamp_ns, **inputs)
        if out["baseline"] != out["new"]:
            msg = f"the two laws differ at {stamp_ns} ns: {out['baseline']} vs {out['new']}"
            raise RuntimeError(msg)
        return out["new"]


def _pair_maker(store: list[_BothLaws], baseline_law: Any, core_class: Any) -> Any:
    """A ``core_class`` stand-in that builds this tree's law and pairs it with ``baseline_law``."""
    def make(config: Any) -> _BothLaws:
        store.append(_BothLaws(baseline_law, core_class(config)))
        return store[-1]
    return make


def law_a_b(baseline: str, duration: float) -> None:
    """us per law step of ``baseline``'s law module and this tree's, in one loop (``--law-ab``)."""
    import controller_nodes.target5_laws as laws
    import marine_tools.target5_loop as loop

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from ab import revision_tree

    path = revision_tree(baseline) / "controller_nodes" / "target5_pntsmc.py"
    spec = importlib.util.spec_from_file_location("baseline_target5_pntsmc", path)
    assert spec is not None and spec.loader is not None
    old = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = old
    spec.loader.exec_module(old)
    print(f"law A/B in one loop, {duration:g} s per method: {baseline} vs this tree (us per step, first-stepped only)")
    for method, name in SCENARIOS.items():
        scenario = load_scenario(name)
        entry = laws.law_spec(method)
        old_config = getattr(old, entry.config_class.__name__).from_parameters(scenario.sections["controller"])
        both: list[_BothLaws] = []
        patched = type(entry)(entry.config_class, _pair_maker(both, old.Target5Law(old_config), entry.core_class),
                              entry.description)
        with mock.patch.object(loop, "law_spec", lambda _method, _spec=patched: _spec):   # the loop's law factory
            run_loop(scenario, duration=duration)
        figures = {k: np.asarray(v) / 1e3 for k, v in both[0].times.items()}
        b, n = float(np.median(figures["baseline"])), float(np.median(figures["new"]))
        print(f"  {method:7s} baseline {b:7.1f} (p90 {np.percentile(figures['baseline'], 90):7.1f})  "
              f"new {n:7.1f} (p90 {np.percentile(figures['new'], 90):7.1f})  baseline/new {b / n:5.2f}x  "
              f"({len(figures['new'])} + {len(figures['baseline'])} steps, outputs equal)")


def a_b(baseline: str, pairs: int, passed: list[str]) -> None:
    """This tree against ``baseline``'s, ``pairs`` interleaved runs of this script (``bench/ab.py``)."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from ab import interleaved, print_pairs

    results = interleaved(Path(__file__), passed, baseline=baseline, pairs=pairs)
    print_pairs("seed 001 per-step figures (us in process, ms lock-step)", results, baseline)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=10.0, help="in-process sim seconds per method")
    parser.add_argument("--lockstep", type=float, default=0.0, help="also run lock-step for this many sim seconds")
    parser.add_argument("--json", action="store_true", help="print the figures as one JSON object (last line)")
    parser.add_argument("--ab", metavar="REV", default="", help="A/B against git revision REV (bench/ab.py)")
    parser.add_argument("--pairs", type=int, default=3, help="with --ab: interleaved pairs of runs")
    parser.add_argument("--law-ab", metavar="REV", default="", help="both laws in one loop, per-step interleaved")
    args = parser.parse_args()
    if args.law_ab:
        machine_reference()
        law_a_b(args.law_ab, args.duration)
        return
    if args.ab:
        a_b(args.ab, args.pairs, ["--duration", str(args.duration), "--lockstep", str(args.lockstep)])
        return
    reference = machine_reference(quiet=args.json)
    figures = {"machine_reference_us": reference, **in_process(args.duration, quiet=args.json)}
    if not args.json:
        print(f"(divide by {reference:.2f} / 2.44 = {reference / 2.44:.2f} for SPEC 10's slow-day machine)")
    if args.lockstep > 0.0:
        figures.update(lockstep(args.lockstep, quiet=args.json))
    if args.json:
        print(json.dumps(figures))


if __name__ == "__main__":
    main()
