"""Reports of evaluated runs: the text table beside the paper's figures, CSV/Markdown rows and PNG plots."""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from marine_tools import evaluation as ev
from marine_tools.run_data import RunData

__all__ = ["RunResult", "format_result", "table_rows", "write_csv", "write_markdown", "write_plots"]


@dataclass
class RunResult:
    """Figures of one run."""

    run: RunData
    window: tuple[float, float] | None
    errors: dict[str, np.ndarray]
    channels: dict[str, ev.ChannelMetrics]
    actuators: dict[str, float]                   # peak / TV / energy figures, flat
    limits: ev.ActuatorLimitsCheck | None
    paper: dict[tuple[str, str], float]           # (metric, channel) -> the paper's figure
    paper_label: str
    seconds: float = 0.0


def _fmt(x: float) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.4g}" if abs(x) >= 1e-3 or x == 0 else f"{x:.4e}"


def format_result(res: RunResult) -> str:
    """Human-readable report of one run."""
    run = res.run
    win = "whole run" if res.window is None else f"{res.window[0]:g}-{res.window[1]:g} s"
    if res.window is not None and (res.window[1] > run.t[-1] or res.window[0] < run.t[0]):
        win += f" (data only {max(res.window[0], run.t[0]):.2f}-{min(res.window[1], run.t[-1]):.2f} s)"
    lines = [f"== {run.path}  scenario {run.scenario or '?'}  ({run.vehicle}, method {run.method}"
             f"{', case ' + run.case if run.case else ''})"
             f"{'  [TRUNCATED: readable part only]' if run.truncated else ''}",
             f"   {len(run.t)} samples, {run.t[0]:.2f}-{run.t[-1]:.2f} s, reference from {run.reference_source}; "
             f"MAE/VAR over {win}; paper: {res.paper_label}"]
    metrics = ("MAE", "VAR", "IAE", "ISE", "RMSE", "T_conv", "SSE", "MAX")
    header = f"   {'metric':<7}" + "".join(f"{ch:>32}" for ch in res.channels)
    lines.append(header)
    lines.append("   " + " " * 7 + "".join(f"{'ours / paper (ratio)':>32}" for _ in res.channels))
    for metric in metrics:
        row = f"   {metric:<7}"
        for ch, m in res.channels.items():
            ours = m.as_dict()[metric]
            paper = res.paper.get((metric, ch))
            if paper is None:
                cell = _fmt(ours)
            else:
                ratio = ours / paper if paper else math.nan
                cell = f"{_fmt(ours)} / {_fmt(paper)} ({ratio:.2g})"
            row += f"{cell:>32}"
        lines.append(row)
    if res.actuators:
        lines.append("   actuators: " + ", ".join(f"{k} {_fmt(v)}" for k, v in res.actuators.items()))
    if res.limits is not None:
        lim = res.limits
        rate_field = "-" if math.isnan(lim.max_fin_rate_field) else f"{math.degrees(lim.max_fin_rate_field):.3f}"
        lines.append(
            f"   limits: fin angle {math.degrees(lim.max_fin_angle):.3f} / {math.degrees(lim.fin_angle_limit):g} deg "
            f"{'OK' if lim.fin_angle_ok else 'EXCEEDED'}; fin rate {math.degrees(lim.max_fin_rate_diff):.3f} (diff), "
            f"{rate_field} (velocity field) / {math.degrees(lim.fin_rate_limit):g} deg/s "
            f"{'OK' if lim.fin_rate_ok else 'EXCEEDED'}; thrust {lim.max_thrust:.4g} / {lim.thrust_limit:g} N "
            f"{'OK' if lim.thrust_ok else 'EXCEEDED'}")
    lines.append(f"   evaluated in {res.seconds:.2f} s")
    return "\n".join(lines)


def table_rows(results: Sequence[RunResult]) -> tuple[list[str], list[list[str]]]:
    """One row per run: identification, every channel metric (ours, paper), actuator figures."""
    metric_names = ("MAE", "VAR", "IAE", "ISE", "RMSE", "T_conv", "SSE")
    head = ["bag", "scenario", "vehicle", "case", "method", "window", "samples", "truncated"]
    chan_cols: list[tuple[str, str]] = []
    act_cols: list[str] = []
    for r in results:
        for ch in r.channels:
            for m in metric_names:
                if (ch, m) not in chan_cols:
                    chan_cols.append((ch, m))
        act_cols.extend(k for k in r.actuators if k not in act_cols)
    header = head + [f"{m} {ch}" for ch, m in chan_cols] + [f"paper {m} {ch}" for ch, m in chan_cols] + act_cols
    header += ["limits_ok"]
    rows = []
    for r in results:
        win = "" if r.window is None else f"{r.window[0]:g}-{r.window[1]:g}"
        row = [str(r.run.path), r.run.scenario, r.run.vehicle, r.run.case or "", r.run.method, win, str(len(r.run.t)),
               str(r.run.truncated)]
        row += [_fmt(r.channels[ch].as_dict()[m]) if ch in r.channels else "" for ch, m in chan_cols]
        row += [_fmt(r.paper[(m, ch)]) if (m, ch) in r.paper else "" for ch, m in chan_cols]
        row += [_fmt(r.actuators[k]) if k in r.actuators else "" for k in act_cols]
        row += ["" if r.limits is None else str(r.limits.ok)]
        rows.append(row)
    return header, rows


def write_csv(results: Sequence[RunResult], path: str | Path) -> None:
    header, rows = table_rows(results)
    with open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        writer.writerows(rows)


def write_markdown(results: Sequence[RunResult], path: str | Path) -> None:
    header, rows = table_rows(results)
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")


def write_plots(res: RunResult, directory: str | Path) -> list[Path]:
    """PNG plots of one run (matplotlib Agg): trajectory, errors, disturbance, actuators."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(directory)
    out_dir.mkdir(parents=True, exist_ok=True)
    stem = res.run.path.name or "run"
    run = res.run
    written: list[Path] = []

    def save(fig: Any, name: str) -> None:
        p = out_dir / f"{stem}_{name}.png"
        fig.savefig(p, dpi=90)
        plt.close(fig)
        written.append(p)

    s, r = run.state, run.ref_eta
    fig = plt.figure(figsize=(12, 8))
    ax = fig.add_subplot(2, 2, 1, projection="3d")
    ax.plot(r[:, 0], r[:, 1], r[:, 2], "k--", lw=1, label="reference")
    ax.plot(s[:, 0], s[:, 1], s[:, 2], "b", lw=1, label="vehicle")
    ax.set_xlabel("x north (m)")
    ax.set_ylabel("y east (m)")
    ax.set_zlabel("z down (m)")
    ax.invert_zaxis()
    ax.legend()
    for k, (i, j, lx, ly) in enumerate(((0, 1, "x north (m)", "y east (m)"), (0, 2, "x north (m)", "z down (m)"))):
        a = fig.add_subplot(2, 2, 2 + k)
        a.plot(r[:, i], r[:, j], "k--", lw=1, label="reference")
        a.plot(s[:, i], s[:, j], "b", lw=1, label="vehicle")
        a.set_xlabel(lx)
        a.set_ylabel(ly)
        if j == 2:
            a.invert_yaxis()
        a.grid(True)
    a = fig.add_subplot(2, 2, 4)
    for i, lab in enumerate("xyz"):
        a.plot(run.t, s[:, i] - r[:, i], lw=1, label=f"{lab} - {lab}_d")
    a.set_xlabel("t (s)")
    a.set_ylabel("position error (m)")
    a.grid(True)
    a.legend()
    fig.suptitle(f"{run.scenario}: trajectory vs reference")
    save(fig, "trajectory")

    fig, axes = plt.subplots(len(res.errors), 1, figsize=(10, 2.2 * len(res.errors)), sharex=True, squeeze=False)
    for a, (ch, e) in zip(axes[:, 0], res.errors.items()):
        a.plot(run.t, e, lw=1)
        if res.window is not None:
            a.axvspan(res.window[0], res.window[1], color="0.9", zorder=0)
        a.set_ylabel(ch)
        a.grid(True)
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(f"{run.scenario}: tracking errors (shaded: steady-state window)")
    save(fig, "errors")

    if run.disturbance_truth is not None or run.disturbance_estimate is not None:
        fig, axes = plt.subplots(5, 1, figsize=(10, 11), sharex=True)
        units = ("N", "N", "N", "N m", "N m")
        for k, a in enumerate(axes):
            for series, style, lab in ((run.disturbance_truth, "k", "truth"),
                                       (run.disturbance_estimate, "r--", "estimate")):
                if series is not None:
                    a.plot(series.t, series.values[:, k], style, lw=1, label=lab)
            a.set_ylabel(f"{'XYZMN'[k]} ({units[k]})")
            a.grid(True)
        axes[0].legend()
        axes[-1].set_xlabel("t (s)")
        fig.suptitle(f"{run.scenario}: disturbance truth vs estimate (body FRD)")
        save(fig, "disturbance")

    fins, thrust = run.applied.get("fins"), run.applied.get("thrust")
    if fins is not None or thrust is not None:
        fig, axes = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
        if fins is not None:
            for k, n in enumerate(fins.names):
                axes[0].plot(fins.t, np.degrees(fins.values[:, k]), lw=1, label=n)
            if res.limits is not None:
                lim = math.degrees(res.limits.fin_angle_limit)
                axes[0].axhline(lim, color="k", ls=":")
                axes[0].axhline(-lim, color="k", ls=":")
            axes[0].set_ylabel("fin angle (deg)")
            axes[0].legend(ncol=4)
            axes[0].grid(True)
        if thrust is not None:
            axes[1].plot(thrust.t, thrust.values[:, 0], lw=1, label="applied")
            cmd = run.command.get("thrust")
            if cmd is not None:
                axes[1].plot(cmd.t, cmd.values[:, 0], "r--", lw=0.8, label="command")
            if res.limits is not None:
                axes[1].axhline(res.limits.thrust_limit, color="k", ls=":")
                axes[1].axhline(-res.limits.thrust_limit, color="k", ls=":")
            axes[1].set_ylabel("thrust X_T (N)")
            axes[1].legend()
            axes[1].grid(True)
        axes[1].set_xlabel("t (s)")
        fig.suptitle(f"{run.scenario}: actuators with limits")
        save(fig, "actuators")
    elif run.wrench is not None:
        fig, axes = plt.subplots(5, 1, figsize=(10, 11), sharex=True)
        for k, a in enumerate(axes):
            a.plot(run.wrench.t, run.wrench.values[:, k], lw=1)
            a.set_ylabel(run.wrench.names[k])
            a.grid(True)
        axes[-1].set_xlabel("t (s)")
        fig.suptitle(f"{run.scenario}: wrench command")
        save(fig, "wrench")
    return written
