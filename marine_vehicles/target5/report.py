"""Seed 001 report: the three methods beside Table 2, the RMSE ratios, final x_e, funnels, thrust and pitch (README.md).

Per channel delta - delta~ (m), beta (deg), alpha (deg), Z_e (m): the RMSE and the convergence time of each
run beside Table 2's (metric definitions: :mod:`marine_vehicles.target5.evaluation`), then the RMSE ratios
PTSMC/PNTSMC and TSMC/PNTSMC, ours beside the paper's (the vehicle differs, so the comparison is
relative: which method wins, by how much), and per run the final x_e against the safe distance, the
funnel violations, the peak and total variation of the commanded thrust and the peak pitch (warned
above 60 deg).  Figures ``target5_<method>_{errors,thrust,chase,depth}.png`` go under ``out``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

from marine_tools.plots import write_figures
from marine_tools.record import RunRecord
from marine_vehicles.target5.evaluation import (
    CHANNEL_UNITS,
    PITCH_WARNING_DEG,
    TABLE2,
    TrackingMetrics,
    evaluate,
    ratio_table,
    tracking_metrics,
)

__all__ = ["format_tables", "report"]

_CHANNELS = ("delta-delta~", "beta", "alpha", "Z_e")


def _row(label: str, values: tuple[float, ...]) -> str:
    """One table row; '-' where a figure does not exist (a channel that never converged within the run)."""
    return f"  {label:<14}" + "".join(f"{x:16.4g}" if math.isfinite(x) else f"{'-':>16}" for x in values)


def format_tables(metrics: Mapping[str, TrackingMetrics]) -> str:
    """The tables of the module docstring for ``metrics`` (paper column -> figures of its run)."""
    head = "  " + " " * 14 + "".join(f"{c} ({u})".rjust(16) for c, u in zip(_CHANNELS, CHANNEL_UNITS))
    lines = ["Seed 001 Table 2 beside ours (" + ", ".join(f"{k} {m.duration:.1f} s" for k, m in metrics.items())
             + "; RMSE over the whole run, convergence: last exit from 5 % of |e(0)|, '-' if never inside)"]
    for what, key, attribute in (("RMSE", "rmse", "rmse"), ("convergence time (s)", "convergence", "convergence")):
        lines += ["", what, head]
        for name, m in metrics.items():
            lines.append(_row(f"{name} ours", getattr(m, attribute)))
            paper = TABLE2.get(name)
            if paper is not None:
                lines.append(_row(f"{name} paper", paper[key]))
    rows = ratio_table(metrics)
    if rows:
        lines += ["", "RMSE ratio to PNTSMC", head]
        for name, ours, paper_ratio in rows:
            lines.append(_row(f"{name} ours", ours))
            lines.append(_row(f"{name} paper", paper_ratio))
    lines.append("")
    for name, m in metrics.items():
        warn = f"  WARNING: above {PITCH_WARNING_DEG:g} deg" if m.pitch_warning else ""
        lines += [f"{name}: final x_e {m.final_x_e:.4f} m (paper: -> 0.102 m); funnel violations "
                  f"{m.funnel_violations}",
                  "  peak |T| (X Z M N) " + " ".join(f"{x:.0f}" for x in m.peak_thrust)
                  + "; total variation /s " + " ".join(f"{x:.4g}" for x in m.thrust_variation),
                  f"  peak |pitch| {m.peak_pitch_deg:.1f} deg at {m.peak_pitch_time:.2f} s{warn}"]
    return "\n".join(lines)


def report(records: Mapping[str, RunRecord], *, out: Path) -> str:
    """The tables (module docstring) for ``records`` (paper column -> run); the figures go under ``out``."""
    metrics = {name: tracking_metrics(record) for name, record in records.items()}
    lines = [format_tables(metrics)]
    for name, record in records.items():
        label = name if name in TABLE2 else record.spec.method_label(record.method)
        stem = f"target5_{label.lower()}"
        for path in write_figures(Path(out), stem, evaluate(record).figures):
            lines.append(f"wrote {path}")
    return "\n".join(lines)
