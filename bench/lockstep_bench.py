"""Lock-step benchmark of one scenario, the measuring half of bench_lockstep.py.

One run starts the scenario through :func:`marine_tools.launcher.run_scenario` (multi-process, or
``composed`` where the tree has it) and reads the figures from the node logs, using only what
today's main and this tree both log: the plant's own count (``lock-step: N steps in X s wall from
step 0: Y ms per step``, step 0 to the last step's outputs) and each process's ``CPU time`` at
exit (start-up included: about 0.5-1 s per process, so runs of 60 s or more keep it small); and,
without the start-up, the CPU of each process over the stepping window alone (step 0 to the last
step, from the plant log line's time stamp), sampled from /proc every 50 ms (:class:`ChildCPU`).
Beside them: the 1-minute load average before and after, and the host steal and the whole
machine's busy share over the run (/proc/stat), so a slow phase of this shared VM is visible.

:func:`ab_main` runs the script against a git revision's tree (bench/ab.py) and this tree,
multi-process and composed, interleaved in rounds whose order rotates, and prints each figure's
median with the spread (min-max) and the ratios baseline/new.

``--recorder-apart`` (with ``--composed``): the loop composed, the recorder in its own process on
DDS (:func:`recorder_process`), to weigh where the recorder belongs.

Reading the figures on a shared machine: the composed process does the whole loop on one thread,
so its wall time per step is at least its CPU per step, and when other work keeps both cores busy
the scheduler gives that one always-runnable thread one share (measured: wall 2-3x its CPU at a
load of 12-16), while six processes, each asleep most of the step, are served as they wake, on
both cores; the CPU per step is the figure that depends least on the load.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any, Self

from marine_tools.launcher import executable_command, ros_environment, run_scenario

PLANT_COUNT = re.compile(r"\[([0-9.]+)\] \[[^]]*\]: lock-step: (\d+) steps in ([0-9.]+) s wall from step 0: "
                         r"([0-9.]+) ms per step")
CPU_LINE = re.compile(r"CPU time: ([0-9.]+) s user, ([0-9.]+) s system")


def _cpu_jiffies() -> tuple[int, int, int]:
    """(total, idle + iowait, steal) jiffies of the whole machine."""
    fields = [int(v) for v in Path("/proc/stat").read_text().splitlines()[0].split()[1:]]
    steal = fields[7] if len(fields) > 7 else 0
    return sum(fields[:8]), fields[3] + fields[4], steal


class SamplingThread(ABC):
    """A context manager that runs :meth:`_run` in a daemon thread from enter to exit (``_stop`` tells it to
    end); a subclass samples ``/proc`` every ``period`` s in it (``_tick``: clock ticks per second)."""

    def __init__(self, period: float) -> None:
        self.period = period
        self._tick = os.sysconf("SC_CLK_TCK")
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def __enter__(self) -> Self:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()

    @abstractmethod
    def _run(self) -> None:
        """The sampling loop: until ``_stop`` is set, sample, then wait ``period``."""


class ChildCPU(SamplingThread):
    """Samples the CPU time (utime + stime) of this process's children every ``period`` s in a
    thread, so the CPU of the stepping window (step 0 to the last step, times from the plant's log)
    can be read without the start-up and the shutdown."""

    def __init__(self, period: float = 0.05) -> None:
        self.samples: dict[int, list[tuple[float, float]]] = {}   # pid -> [(wall epoch s, cpu s)]
        self.names: dict[int, str] = {}
        super().__init__(period)

    def _run(self) -> None:
        children = Path(f"/proc/{os.getpid()}/task/{os.getpid()}/children")
        while not self._stop.is_set():
            now = time.time()
            for pid in map(int, children.read_text().split()):
                try:
                    stat = Path(f"/proc/{pid}/stat").read_text()
                    if pid not in self.names:     # once the child runs its node (after exec)
                        cmdline = Path(f"/proc/{pid}/cmdline").read_bytes()
                        if b"--ros-args" not in cmdline:
                            continue
                        self.names[pid] = f"{_process_name(cmdline)}"
                except OSError:
                    continue
                fields = stat.rsplit(")", 1)[1].split()
                self.samples.setdefault(pid, []).append((now, (int(fields[11]) + int(fields[12])) / self._tick))
            self._stop.wait(self.period)

    def window(self, start: float, end: float) -> dict[str, float]:
        """CPU seconds of each child between wall epoch times ``start`` and ``end`` (interpolated)."""
        return {self.names[pid]: _at(series, end) - _at(series, start) for pid, series in self.samples.items()
                if len(series) > 1}


def _at(series: list[tuple[float, float]], t: float) -> float:
    """The CPU time of ``series`` at wall time ``t`` (linear between samples, clamped at the ends)."""
    if t <= series[0][0]:
        return series[0][1]
    for (t0, c0), (t1, c1) in zip(series, series[1:], strict=False):
        if t <= t1:
            return c0 + (c1 - c0) * (t - t0) / max(t1 - t0, 1e-9)
    return series[-1][1]


def _process_name(cmdline: bytes) -> str:
    """A node process's name from its command line: the console script, ``-m`` module or ``-c`` import."""
    argv = [a.decode(errors="replace") for a in cmdline.split(b"\0") if a]
    argv = argv[1:] if argv and Path(argv[0]).name.startswith("python") and "-m" not in argv \
        and "-c" not in argv else argv
    if "-m" in argv:
        return argv[argv.index("-m") + 1].rsplit(".", 1)[-1]
    if "-c" in argv and (found := re.search(r"from (\S+) import", argv[argv.index("-c") + 1])):
        return found.group(1).rsplit(".", 1)[-1]
    return Path(argv[0]).name if argv else "?"


@contextlib.contextmanager
def recorder_process(bag: Path, logs: Path, domain_id: int) -> Iterator[None]:
    """The recorder in its own process (the launcher's command, DDS between it and the run),
    subscribed before the run starts (the run's readiness then waits for it to be matched)."""
    logs.mkdir(parents=True, exist_ok=True)
    log = logs / "recorder.log"
    command = [*executable_command("marine_bags", "recorder"), "--ros-args", "-p", f"output_dir:={bag}",
               "-p", "durability:=transient_local"]
    with log.open("wb") as out:
        proc = subprocess.Popen(command, env=ros_environment(domain_id), stdout=out, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 60.0
        while b"recording" not in log.read_bytes():
            if proc.poll() is not None or time.monotonic() > deadline:
                raise SystemExit(f"the recorder process did not start:\n{log.read_text()}")
            time.sleep(0.1)
        yield
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=30)


def lockstep_run(scenario: str, duration: float, *, record: bool,
                 composed: bool = False, recorder_apart: bool = False) -> dict[str, float]:
    """Figures of one lock-step run: ``wall_ms_per_step`` (plant's count), ``launcher_ms_per_step``
    (start-up included), ``cpu_us_per_step/<process>`` and ``cpu_us_per_step/total`` (start-up
    included), ``load_before``, ``load_after``, ``steal_percent``, ``machine_busy_percent``.
    ``recorder_apart`` (with ``composed``): the recorder runs in its own process, on DDS."""
    extra: dict[str, Any] = {"composed": True} if composed else {}
    load_before = os.getloadavg()[0]
    jiffies_before = _cpu_jiffies()
    domain_id = int(os.environ.get("ROS_DOMAIN_ID", 1 + os.getpid() % 100))
    with tempfile.TemporaryDirectory() as tmp, ChildCPU() as sampler:
        apart = recorder_process(Path(tmp) / "bag", Path(tmp) / "logs", domain_id) if record and recorder_apart \
            else contextlib.nullcontext()
        with apart:
            result = run_scenario(scenario, bag_dir=Path(tmp) / "bag" if record and not recorder_apart else None,
                                  overrides={"plant": {"duration": duration}}, domain_id=domain_id,
                                  log_dir=Path(tmp) / "logs", progress=False, **extra)
        if result.returncode != 0:
            raise SystemExit(f"lock-step run failed: {result.failures}")
        logs = {log.stem.split("__")[-1]: log.read_text() for log in (Path(tmp) / "logs").glob("*.log")}
    total, idle, steal = (after - before for after, before in zip(_cpu_jiffies(), jiffies_before, strict=True))
    counts = [m for text in logs.values() for m in PLANT_COUNT.findall(text)]
    if not counts:
        raise SystemExit("no plant count in the logs")
    stamp, steps_text, wall_text, per_step = counts[-1]
    steps = int(steps_text)
    figures = {"wall_ms_per_step": float(per_step),
               "launcher_ms_per_step": 1e3 * result.wall_time / steps}
    cpu = {name: sum(map(float, found[-1])) for name, text in logs.items() if (found := CPU_LINE.findall(text))}
    for name, seconds in sorted(cpu.items()):
        figures[f"cpu_us_per_step/{name}"] = 1e6 * seconds / steps
    figures["cpu_us_per_step/total"] = 1e6 * sum(cpu.values()) / steps
    # the stepping window alone: the plant logged its count at the last step, X s after step 0
    stepping = sampler.window(float(stamp) - float(wall_text), float(stamp))
    for name, seconds in sorted(stepping.items()):
        figures[f"cpu_us_per_step_stepping/{name}"] = 1e6 * seconds / steps
    figures["cpu_us_per_step_stepping/total"] = 1e6 * sum(stepping.values()) / steps
    figures["load_before"] = load_before
    figures["load_after"] = os.getloadavg()[0]
    figures["steal_percent"] = 100.0 * steal / max(total, 1)
    figures["machine_busy_percent"] = 100.0 * (total - idle - steal) / max(total, 1)
    return figures


def print_run(label: str, figures: dict[str, float]) -> None:
    cpu = ", ".join(f"{k.split('/', 1)[1]} {v:.0f}" for k, v in figures.items()
                    if k.startswith("cpu_us_per_step/") and not k.endswith("/total"))
    stepping = ", ".join(f"{k.split('/', 1)[1]} {v:.0f}" for k, v in figures.items()
                         if k.startswith("cpu_us_per_step_stepping/") and not k.endswith("/total"))
    print(f"{label}: {figures['wall_ms_per_step']:.3f} ms per control step (plant's count), "
          f"{figures['launcher_ms_per_step']:.3f} ms with start-up; CPU us per step (start-up included): "
          f"{cpu}; total {figures['cpu_us_per_step/total']:.0f}; stepping window only: {stepping}; "
          f"total {figures['cpu_us_per_step_stepping/total']:.0f}; load {figures['load_before']:.1f} -> "
          f"{figures['load_after']:.1f}, steal {figures['steal_percent']:.1f} %")


def parser(description: str, default_duration: float) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--duration", type=float, default=default_duration)
    p.add_argument("--no-recorder", action="store_true", help="lock-step without the recorder process")
    p.add_argument("--composed", action="store_true", help="every node in one process (this tree only)")
    p.add_argument("--recorder-apart", action="store_true",
                   help="with --composed: the recorder in its own process, on DDS (not in the composed one)")
    p.add_argument("--lockstep-only", action="store_true", help="skip the in-process figure")
    p.add_argument("--json", action="store_true", help="last stdout line: the figures as one JSON object")
    p.add_argument("--ab", metavar="REV", help="A/B: REV's tree (multi-process) against this tree "
                   "(multi-process and composed), interleaved; e.g. --ab ef4ef2f")
    p.add_argument("--ab-python", default=sys.executable,
                   help="with --ab: the Python of the environment where REV is installed (its node executables)")
    p.add_argument("--pairs", type=int, default=3, help="A/B rounds")
    p.add_argument("--ab-installed", metavar="PY", help="A/B of two installed projects, both sides at once, each "
                   "pinned to its own CPU (bench/ab.py, simultaneous): the project of PY's environment (e.g. the "
                   "compiled wheel of another revision) against this Python's, multi-process then composed")
    p.add_argument("--ab-env", metavar="KEY=VALUE", action="append", default=[],
                   help="with --ab-installed: a variable for the baseline's runs (repeatable)")
    return p


def ab_main(script: Path, args: argparse.Namespace) -> None:
    """Rounds of (REV multi-process, this tree multi-process, this tree composed [, composed with
    the recorder apart]), the order rotating per round; medians, spreads and ratios."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from ab import REPO, measure, revision_tree

    common = ["--duration", str(args.duration), "--lockstep-only"] + (["--no-recorder"] if args.no_recorder else [])
    scenario = [args.scenario] if getattr(args, "scenario", None) else []
    sides: dict[str, tuple[Path, list[str], str]] = {
        f"{args.ab} multi-process": (revision_tree(args.ab), [*scenario, *common], args.ab_python),
        f"{args.ab} composed": (revision_tree(args.ab), [*scenario, *common, "--composed"], args.ab_python),
        "new multi-process": (REPO, [*scenario, *common], sys.executable),
        "new composed": (REPO, [*scenario, *common, "--composed"], sys.executable),
    }
    names = list(sides)
    results: dict[str, list[dict[str, float]]] = {n: [] for n in names}
    for k in range(args.pairs):
        for name in names[k % len(names):] + names[:k % len(names)]:
            tree, side_args, python = sides[name]
            figures = measure(script, side_args, tree, python=python)
            results[name].append(figures)
            print_run(f"round {k + 1} {name}", figures)
            sys.stdout.flush()
    print_ab(results, names[0])


def ab_installed_main(script: Path, args: argparse.Namespace) -> None:
    """Rounds of (baseline multi-process || new multi-process) and (baseline composed || new composed), each pair
    side by side on its own CPUs; per figure the medians and the median of the per-round ratios new / baseline."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from ab import Side, simultaneous

    env = dict(entry.split("=", 1) for entry in args.ab_env)
    baseline, new = Side(args.ab_installed, env), Side(sys.executable)
    common = ["--duration", str(args.duration), "--lockstep-only"] + (["--no-recorder"] if args.no_recorder else [])
    scenario = [args.scenario] if getattr(args, "scenario", None) else []
    print(f"A/B side by side, {args.pairs} rounds: baseline {baseline.python} {env or ''}, new {new.python}")
    for layout, extra in (("multi-process", []), ("composed", ["--composed"])):
        pairs = []
        for k in range(args.pairs):
            pairs.extend(simultaneous(script, [*scenario, *common, *extra], baseline, new, rounds=1,
                                      domain_id=80 + 2 * (k % 10), first_round=k))
            base, side = pairs[-1]
            print(f"  {layout} round {k + 1}: CPU us per step (stepping) baseline "
                  f"{base['cpu_us_per_step_stepping/total']:.0f}, new {side['cpu_us_per_step_stepping/total']:.0f}")
            sys.stdout.flush()
        print(f"{layout}:")
        for key in ("cpu_us_per_step_stepping/total", "wall_ms_per_step"):
            ratios = [n[key] / b[key] for b, n in pairs if b.get(key)]
            print(f"  {key:32s} baseline {statistics.median(b[key] for b, _ in pairs):9.1f}  new "
                  f"{statistics.median(n[key] for _, n in pairs):9.1f}  new/baseline {statistics.median(ratios):.3f} "
                  f"[{min(ratios):.2f}-{max(ratios):.2f}]")


def print_ab(results: dict[str, list[dict[str, float]]], baseline: str) -> None:
    """Per figure: each side's median [min-max] and the median per-round ratio baseline/side."""
    base = results[baseline]
    keys = list(dict.fromkeys(k for runs in results.values() for k in runs[0]))
    print(f"\nA/B, {len(base)} interleaved rounds: median [min-max]; ratio = {baseline} / side (median of rounds)")
    for key in keys:
        cells = []
        for name, runs in results.items():
            values = [r[key] for r in runs if key in r]
            if not values:
                cells.append(f"{name}: -")
                continue
            cell = f"{name}: {statistics.median(values):9.1f} [{min(values):.1f}-{max(values):.1f}]"
            ratios = [b[key] / r[key] for b, r in zip(base, runs, strict=True) if key in b and key in r and r[key]]
            if name != baseline and ratios and not key.startswith(("load", "steal", "machine")):
                cell += f" {statistics.median(ratios):5.2f}x"
            cells.append(cell)
        print(f"  {key:32s} " + " | ".join(cells))


def run_main(script: Path, description: str, scenario: str, default_duration: float,
             in_process: Callable[[float], float] | None, argv: Sequence[str] | None = None) -> None:
    """The bench scripts' ``main``: one lock-step run (and the in-process figure), or --ab."""
    args = parser(description, default_duration).parse_args(argv)
    args.scenario = scenario
    if args.ab:
        ab_main(script, args)
        return
    if args.ab_installed:
        ab_installed_main(script, args)
        return
    figures: dict[str, float] = {}
    if in_process is not None and not args.lockstep_only:
        figures["in_process_us_per_step"] = in_process(args.duration)
        print(f"{scenario} in-process ({args.duration:.0f} s): {figures['in_process_us_per_step']:.1f} us per step")
    figures.update(lockstep_run(scenario, args.duration, record=not args.no_recorder,
                                composed=args.composed, recorder_apart=args.recorder_apart))
    layout = "one composed process" if args.composed else "one process per node"
    layout += " (recorder apart)" if args.recorder_apart else ""
    print_run(f"{scenario} lock-step, {layout}{'' if args.no_recorder else ' + recorder'} "
              f"({args.duration:.0f} s)", figures)
    if args.json:
        print(json.dumps(figures))
