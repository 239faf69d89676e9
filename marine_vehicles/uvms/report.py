"""Seed 003 report: MS-ISMC against SMC on the set point and the track, and the paper's gain tables beside ours
(README.md, "Results").

Per run (paper column of the registry entry, or any other run given): settling time (2 %) and steady
error per coordinate in the paper's order, peak efforts, saturated time, control total variation and the
GA cost J (:mod:`marine_vehicles.uvms.evaluation`), then one table of every run.  Seed 003 prints no
table of results, only curves and its GA-tuned gains (Tables 2-5): those are printed beside the gains of
our runs of the same law and case (ours are GA-tuned too, under actuator limits and the 15 % mismatch).
The plots of every run (coordinates against the reference, efforts with their limits, sliding surfaces)
go under ``out``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

from marine_tools.plots import write_figures
from marine_tools.record import RunRecord
from marine_vehicles.uvms.description import PAPER_COORDINATE_NAMES
from marine_vehicles.uvms.evaluation import PAPER_GAINS, UVMSMetrics, UVMSRun, figures, format_metrics, metrics, run_of

__all__ = ["TABLE_RUNS", "report"]

#: Which paper column each gain table is set beside (law and case).
TABLE_RUNS: Mapping[str, str] = {"Table 2": "MS-ISMC, set point", "Table 3": "SMC, set point",
                                 "Table 4": "MS-ISMC, track (1/4 speed)", "Table 5": "SMC, track (1/4 speed)"}


def _cells(values: tuple[float, ...], fmt: str) -> str:
    return " ".join("-" if not math.isfinite(x) else format(x, fmt) for x in values)


def _table(runs: Mapping[str, tuple[UVMSRun, UVMSMetrics]]) -> list[str]:
    lines = ["", "| run | law | settling 2 % (s) | steady abs e (rad, m) | peak T1 T2 T3 (N) / tau1 tau2 (N m) "
             "| saturated (s) | total variation (limit/s) | J |", "|---|---|---|---|---|---|---|---|"]
    for label, (run, m) in runs.items():
        peaks = f"{_cells(m.peak_effort[:3], '.0f')} / {_cells(m.peak_effort[3:], '.3g')}"
        lines.append(f"| {label} ({run.scenario}, {run.t[-1]:g} s) | {run.method} | {_cells(m.settling_time, '.2f')} "
                     f"| {_cells(m.steady_error, '.1e')} | {peaks} | {m.saturated_time:.2f} "
                     f"| {_cells(m.total_variation, '.2g')} | {m.cost:.6g}{' (diverged)' if m.diverged else ''} |")
    lines.append(f"(paper order {' '.join(PAPER_COORDINATE_NAMES)}; '-': never settles; steady error = mean abs "
                 "error over the last 1 s; J = the GA cost of seed 003 section 4, eta = 1e3 I, gamma = 1e-6 I)")
    return lines


def _gains(records: Mapping[str, RunRecord]) -> list[str]:
    lines = ["", "Seed 003 Tables 2-5 (GA-tuned gains as printed, our reading of the OCR) beside the gains of our runs "
             f"(paper order {' '.join(PAPER_COORDINATE_NAMES)})"]
    for table, (law, case, gains) in PAPER_GAINS.items():
        column = TABLE_RUNS[table]
        record = records.get(column)
        lines.append(f"{table} ({law}, {case}) beside {column}"
                     + ("" if record is not None else " (not run)"))
        controller = record.sections.get("controller", {}) if record is not None else {}
        ours_law = str(controller.get("method", law))
        for gain, paper in gains.items():
            ours = controller.get(f"{law}.{gain}") if ours_law == law else None
            if ours is not None and len(ours) == 1:
                ours = list(ours) * 5
            row = f"  {gain:<7} paper {_cells(paper, '10.4g')}"
            if ours is not None:
                row += f" | ours {_cells(tuple(float(x) for x in ours), '10.4g')}"
            lines.append(row)
    lines.append("  (Table 2 read literally fails: scenario uvms_setpoint_paper_gains; README.md, \"Printed gains\")")
    return lines


def report(records: Mapping[str, RunRecord], *, out: Path) -> str:
    """The tables (module docstring) for ``records`` (paper column, or any label -> run); plots under ``out``."""
    runs: dict[str, tuple[UVMSRun, UVMSMetrics]] = {}
    lines = ["Seed 003: MS-ISMC and SMC, physical plant with the 15 % mismatch, the disturbance and the actuator "
             "limits (uvms_track_paper_speed: the replica plant, limits lifted)"]
    written = []
    for label, record in records.items():
        run = run_of(record)
        m = metrics(run)
        runs[label] = (run, m)
        lines += ["", f"{label}:", format_metrics(run, m)]
        written += write_figures(Path(out), run.scenario, figures(run))
    lines += _table(runs) + _gains(records)
    lines += [""] + [f"wrote {path}" for path in written]
    return "\n".join(lines)
