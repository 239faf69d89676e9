"""``marine campaign CAMPAIGN.yaml [--runs N] [--out DIR] [--scheduler ADDRESS] [--workers N]``.

Runs a campaign (``marine_tools.campaign.spec``) over the in-process runners on Dask: an embedded
LocalCluster of ``--workers`` processes (default one per core), or the running cluster at
``--scheduler tcp://HOST:PORT``.  Rows go to ``OUT/results.csv`` as runs finish (default OUT:
``out/campaigns/<name>``); started again with the same OUT it runs only the missing indices.
Prints a progress line (runs done, rate, ETA, best objective so far), then writes and prints
``OUT/summary.txt`` (success rates, percentiles, ranking, failing runs), ``OUT/failing/*.yaml`` (one
re-runnable scenario per failing run) and the plots ``OUT/distributions.png``, ``OUT/worst_cases.png``.

``--set section.parameter=VALUE`` (repeatable, VALUE in YAML) adds to the campaign's ``set``, e.g.
``--set plant.duration=60`` for a quick, shortened campaign; ``--window T0 T1`` replaces the file's
error window (T1 ``end``: to the end); both are part of the campaign's identity.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

from marine_msgs_py.errors import ParameterError
from marine_tools.campaign import report
from marine_tools.campaign.engine import RunError, evaluate_many
from marine_tools.campaign.results import ResultTable, columns_for, is_number, read_rows
from marine_tools.campaign.runners import run_one
from marine_tools.campaign.spec import CampaignSpec, Run, plan_runs

__all__ = ["CampaignOutcome", "parse_window", "run_campaign"]


def _duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    m, s = divmod(round(seconds), 60)
    h, m = divmod(m, 60)
    return f"{h}h{m:02d}m" if h else f"{m}m{s:02d}s"


class Progress:
    """One status line: runs done, rate, ETA and the best objective so far (rewritten in place on a tty)."""

    def __init__(self, spec: CampaignSpec, total: int, resumed: int, stream: TextIO) -> None:
        self.spec, self.total, self.done, self.errors = spec, total, resumed, 0
        self.new = 0
        self.best: tuple[float, int, str] | None = None
        self.stream = stream
        self.start = self.last_print = time.monotonic()
        self.tty = stream.isatty()

    def update(self, row: dict[str, Any]) -> None:
        self.done += 1
        self.new += 1
        self.errors += bool(row["error"])
        self.consider(row)
        now = time.monotonic()
        if self.tty or now - self.last_print >= 5.0 or self.done == self.total:
            self.last_print = now
            self.show()

    def consider(self, row: dict[str, Any]) -> None:
        """Keep ``row`` as the best so far if it succeeded with a lower objective."""
        value: Any = row.get(self.spec.objective)
        if row["success"] and is_number(value) and (self.best is None or value < self.best[0]):
            self.best = (float(value), int(row["run"]), str(row["method"]))

    def show(self) -> None:
        elapsed = time.monotonic() - self.start
        rate = self.new / elapsed if elapsed > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else math.inf
        best = (f"best {self.spec.objective} {self.best[0]:.4g} (run {self.best[1]} {self.best[2]})"
                if self.best else "best -")
        line = (f"runs {self.done}/{self.total}, {rate:.2f}/s, ETA {_duration(eta)}, {best}, "
                f"errors {self.errors}")
        self.stream.write(("\r" + line + "\x1b[K") if self.tty else line + "\n")
        self.stream.flush()


class CampaignOutcome:
    """What a call of :func:`run_campaign` did: the runs it executed now, the table's rows."""

    def __init__(self, executed: list[int], rows: list[dict[str, Any]], out: Path) -> None:
        self.executed, self.rows, self.out = executed, rows, out


def _row(spec: CampaignSpec, run: Run, result: dict[str, Any] | RunError) -> dict[str, Any]:
    row: dict[str, Any] = {"run": run.index, "draw": run.draw, "method": run.method, **run.variables}
    if isinstance(result, RunError):
        row.update(success=False, error=result.error)
        return row
    metrics = result["metrics"]
    ok = all((metrics[m] < b) if op == "below" else (metrics[m] > b) for m, (op, b) in spec.success.items())
    row.update(metrics, success=ok, error="", wall_time=result["wall_time"], host=result["host"])
    return row


def run_campaign(spec: CampaignSpec, *, out: Path, runs: int | None = None, scheduler: str | None = None,
                 workers: int | None = None, plots: bool = True, retry_errors: bool = False,
                 stream: TextIO = sys.stderr) -> CampaignOutcome:
    """Run the campaign's first ``runs`` runs that ``out`` does not hold yet (with ``retry_errors``, also
    those whose row is an error: a crash that was not the run's own fault); write summary and plots."""
    plan = plan_runs(spec, runs)
    table = ResultTable(out, columns=columns_for(spec.variables, spec.metrics), fingerprint=spec.fingerprint())
    finished = table.finished - (table.errored if retry_errors else set())
    todo = [r for r in plan if r.index not in finished]
    resumed = len(plan) - len(todo)
    if resumed:
        stream.write(f"resuming {out}: {resumed} of {len(plan)} runs already done, {len(todo)} to run\n")
    progress = Progress(spec, len(plan), resumed, stream)
    wanted, pending = {r.index for r in plan}, {r.index for r in todo}
    for row in read_rows(table.path):             # the best so far includes the resumed rows
        if row["run"] in wanted and row["run"] not in pending:
            progress.consider(row)
    executed: list[int] = []

    def on_result(i: int, result: dict[str, Any] | RunError) -> None:
        row = _row(spec, todo[i], result)
        table.append(row)
        executed.append(todo[i].index)
        progress.update(row)

    try:
        if todo:
            evaluate_many(run_one, todo, scheduler=scheduler, workers=workers, on_result=on_result)
    finally:
        table.close()
    if progress.tty:
        stream.write("\n")
    rows = [r for r in read_rows(table.path) if r["run"] in wanted]
    summary = report.format_summary(rows, spec)
    (out / "summary.txt").write_text(summary + "\n")
    report.write_failing_scenarios(rows, {r.index: r for r in plan}, spec, out)
    if plots and rows:
        report.plot_campaign(rows, spec, out)
    return CampaignOutcome(executed, rows, out)


def parse_window(items: Sequence[str] | None) -> list[float | None] | None:
    if items is None:
        return None
    try:
        return [float(items[0]), None if items[1] == "end" else float(items[1])]
    except ValueError:
        msg = f"--window {' '.join(items)} must read T0 T1 (seconds; T1 'end': to the end)"
        raise ParameterError(msg) from None
