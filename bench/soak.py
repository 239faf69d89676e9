"""Soak: one long run, and the resident memory and CPU of every process of it (prints figures; not a test).

    python bench/soak.py [SCENARIO] [--steps 100000] [--multi-process] [--no-recorder] [--period 1]
    python bench/soak.py [SCENARIO] --realtime [--minutes 30] [--no-recorder] [--period 1]

Lock-step (default): the scenario for ``--steps`` control steps (its plant's ``duration`` set to steps x
``control_period``), composed in one process unless ``--multi-process``.  ``--realtime``: the plant on a
wall timer for ``--minutes``, one process per node (the composed mode is lock-step only).  Both record a
bag into a temporary folder (deleted at the end) unless ``--no-recorder``.

Every ``--period`` s a thread reads each process the run started (the launcher's descendants, named by
their node executable) from ``/proc``: ``VmRSS`` of ``/proc/<pid>/status`` and utime + stime of
``/proc/<pid>/stat``; the launcher is this process (its ``/clock`` progress node included).  Per process
it prints the RSS one minute after the process started, at the end (the last sample at least
``--period`` before the process's last one, so the shutdown is left out), the peak after the first
minute, the growth end / 1 min in %, the least-squares slope after the first minute (MiB per hour) and
the CPU seconds.  Pass: every process grows at most ``--max-growth`` % (default 5) after its first minute;
exit 1 otherwise.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from lockstep_bench import PLANT_COUNT, SamplingThread, _process_name

from marine_tools.launcher import run_scenario
from marine_tools.scenario import load_scenario

#: RSS is compared with its value this long after a process started (start-up allocations excluded).
WARMUP_S = 60.0


@dataclass
class Series:
    """The samples of one process: (wall s since the soak started, RSS kB, CPU s)."""

    name: str
    samples: list[tuple[float, int, float]] = field(default_factory=list)


def _descendants(pid: int) -> list[int]:
    """Every descendant of ``pid`` (children of each of its threads, recursively)."""
    found: list[int] = []
    todo = [pid]
    while todo:
        parent = todo.pop()
        for task in Path(f"/proc/{parent}/task").glob("*"):
            try:
                kids = [int(k) for k in (task / "children").read_text().split()]
            except OSError:
                continue
            found += kids
            todo += kids
    return found


def _read(pid: int, tick: int) -> tuple[int, float] | None:
    """(VmRSS kB, utime + stime s) of ``pid``; None once it is gone (or a zombie without VmRSS)."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    rss = next((int(line.split()[1]) for line in status.splitlines() if line.startswith("VmRSS:")), None)
    if rss is None:
        return None
    fields = stat.rsplit(")", 1)[1].split()
    return rss, (int(fields[11]) + int(fields[12])) / tick


class Sampler(SamplingThread):
    """Samples this process and its node descendants every ``period`` s in a thread."""

    def __init__(self, period: float) -> None:
        self.series: dict[int, Series] = {os.getpid(): Series("launcher")}
        self._start = time.monotonic()
        super().__init__(period)

    def _run(self) -> None:
        me = os.getpid()
        while not self._stop.is_set():
            now = time.monotonic() - self._start
            for pid in [me, *_descendants(me)]:
                if pid not in self.series:
                    try:
                        cmdline = Path(f"/proc/{pid}/cmdline").read_bytes()
                    except OSError:
                        continue
                    if b"--ros-args" not in cmdline:     # not yet exec'd into its node
                        continue
                    self.series[pid] = Series(_process_name(cmdline))
                sample = _read(pid, self._tick)
                if sample is not None:
                    self.series[pid].samples.append((now, *sample))
            self._stop.wait(self.period)


@dataclass(frozen=True)
class Figures:
    """What the soak reports of one process."""

    name: str
    rss_1min_kb: int
    rss_end_kb: int
    peak_after_1min_kb: int
    slope_mib_per_h: float
    cpu_s: float
    lifetime_s: float

    @property
    def growth_percent(self) -> float:
        return 100.0 * (self.rss_end_kb - self.rss_1min_kb) / self.rss_1min_kb


def figures_of(series: Series, period: float) -> Figures | None:
    """The figures of one process (None if it lived less than a minute and two periods)."""
    samples = series.samples
    if not samples or samples[-1][0] - samples[0][0] < WARMUP_S + 2 * period:
        return None
    born, last = samples[0][0], samples[-1][0]
    after = [s for s in samples if s[0] >= born + WARMUP_S and s[0] <= last - period]
    t = [s[0] for s in after]
    rss = [s[1] for s in after]
    mean_t, mean_r = sum(t) / len(t), sum(rss) / len(rss)
    var_t = sum((x - mean_t) ** 2 for x in t)
    slope = sum((x - mean_t) * (y - mean_r) for x, y in zip(t, rss)) / var_t if var_t else 0.0   # kB/s
    return Figures(name=series.name, rss_1min_kb=rss[0], rss_end_kb=rss[-1], peak_after_1min_kb=max(rss),
                   slope_mib_per_h=slope * 3600.0 / 1024.0, cpu_s=samples[-1][2], lifetime_s=last - born)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", nargs="?", default="xauv_case2")
    p.add_argument("--steps", type=int, default=100_000, help="lock-step: control steps (default 100000)")
    p.add_argument("--realtime", action="store_true", help="a real-time run of --minutes instead")
    p.add_argument("--minutes", type=float, default=30.0, help="real time: wall minutes (default 30)")
    p.add_argument("--multi-process", action="store_true", help="lock-step: one process per node (not composed)")
    p.add_argument("--no-recorder", action="store_true", help="run without the recorder")
    p.add_argument("--period", type=float, default=1.0, help="sampling period (s)")
    p.add_argument("--max-growth", type=float, default=5.0, help="pass: RSS growth after the first minute <= this %%")
    p.add_argument("--domain-id", type=int, default=None)
    args = p.parse_args(argv)

    scenario = load_scenario(args.scenario)
    plant = scenario.spec.role("plant").section
    period_s = float(scenario.resolved(plant)["control_period"])
    duration = 60.0 * args.minutes if args.realtime else args.steps * period_s
    mode = "real time" if args.realtime else ("lock-step, one process per node" if args.multi_process
                                             else "lock-step, composed")
    print(f"soak: {scenario.name}, {mode}, {duration:.0f} s sim ({duration / period_s:.0f} control steps of "
          f"{period_s * 1e3:.0f} ms){'' if args.no_recorder else ', recorded'}; load {os.getloadavg()[0]:.1f}",
          flush=True)
    with tempfile.TemporaryDirectory(prefix="soak-") as tmp, Sampler(args.period) as sampler:
        start = time.monotonic()
        result = run_scenario(scenario, bag_dir=None if args.no_recorder else Path(tmp) / "bag",
                              realtime=args.realtime, composed=not (args.realtime or args.multi_process),
                              overrides={plant: {"duration": duration}}, domain_id=args.domain_id,
                              log_dir=Path(tmp) / "logs", progress=False)
        wall = time.monotonic() - start
        counts = [m for log in Path(tmp, "logs").glob("*.log") for m in PLANT_COUNT.findall(log.read_text())]
        bag = "no recorder" if args.no_recorder else \
            f"bag {sum(f.stat().st_size for f in Path(tmp, 'bag').glob('*')) / 2**20:.1f} MiB"
        if result.returncode != 0:
            print(result.explain(), file=sys.stderr)
    steps = f"{counts[-1][1]} steps (the plant's count)" if counts else f"{duration / period_s:.0f} steps"
    print(f"run: exit {result.returncode}, {steps}, {wall:.0f} s wall, {bag}; "
          f"load {os.getloadavg()[0]:.1f}")
    rows = [f for s in sampler.series.values() if (f := figures_of(s, args.period)) is not None]
    print("| process | RSS at 1 min (MiB) | RSS at end (MiB) | peak after 1 min (MiB) | growth | slope (MiB/h) "
          "| CPU (s) | lifetime (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for f in rows:
        print(f"| {f.name} | {f.rss_1min_kb / 1024:.1f} | {f.rss_end_kb / 1024:.1f} | "
              f"{f.peak_after_1min_kb / 1024:.1f} | {f.growth_percent:+.2f} % | {f.slope_mib_per_h:+.2f} | "
              f"{f.cpu_s:.1f} | {f.lifetime_s:.0f} |")
    failed = [f.name for f in rows if f.growth_percent > args.max_growth]
    ok = result.returncode == 0 and rows and not failed
    print(f"soak: {'PASS' if ok else 'FAIL'} (RSS growth after the first minute <= {args.max_growth:g} %"
          + (f"; grew: {', '.join(failed)}" if failed else "")
          + (f"; the run exited {result.returncode}" if result.returncode else "") + ")")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
