"""The one evaluation: a run's record -> its vehicle's error channels and figures -> the metrics
(docs/CONVENTIONS.md, "Metrics").

Every vehicle's ``evaluate`` (registry entry, ``module:function``) reads a :class:`~marine_tools.record.RunRecord`
and returns a :class:`VehicleEvaluation`: its error channels on their sample times, the steady-state
window, the paper's figures of the run's case and method, actuator figures, an optional limits check and
the panels its plots show.  :func:`evaluate_record` adds the channel metrics (MAE, VAR, IAE, ISE, RMSE,
convergence time, steady-state error, peak) of :mod:`marine_tools.evaluation`, and, for a run on estimated
state (a record with ``odometry/filtered`` beside the plant's ``odom``), the estimate's errors; the same code
runs on a bag (:func:`evaluate_bag`) and on an in-process record, so a figure is the same from either.
"""

from __future__ import annotations

import csv
import html
import math
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from urllib.parse import quote

import numpy as np

from marine_msgs_py.registry import resolve
from marine_msgs_py.sensor_channels import ODOMETRY_FILTERED
from marine_msgs_py.topics import ODOM
from marine_tools import evaluation as ev
from marine_tools.plots import Bars, Figure, Panel, write_figures
from marine_tools.record import IN_PROCESS, RecordError, RunRecord, record_from_bag

__all__ = ["METRICS", "RunResult", "VehicleEvaluation", "evaluate_bag", "evaluate_fleet_bag", "evaluate_record",
           "feasibility_figures", "format_result", "paper_figure", "run_figures", "table_rows", "write_csv",
           "write_index", "write_markdown", "write_plots"]

#: The channel metrics, in the order of the reports.
METRICS = ("MAE", "VAR", "IAE", "ISE", "RMSE", "T_conv", "SSE", "MAX")


@dataclass
class VehicleEvaluation:
    """What a vehicle's ``evaluate`` returns (module docstring)."""

    t: np.ndarray                                # sample times of the error channels (s)
    errors: dict[str, np.ndarray]                # channel -> error samples
    window: tuple[float, float] | None           # steady-state window of MAE / VAR (None: the whole run)
    paper: dict[tuple[str, str], float]          # (metric, channel) -> the paper's figure
    paper_label: str
    actuators: dict[str, float] = field(default_factory=dict)
    limits: ev.ActuatorLimitsCheck | None = None
    figures: list[Figure] = field(default_factory=list)
    case: str = ""                               # the paper case of the scenario, if any
    units: dict[str, str] = field(default_factory=dict)   # channel -> unit of its error ("m", "rad", "-")


@dataclass
class RunResult:
    """Figures of one run."""

    record: RunRecord
    evaluation: VehicleEvaluation
    channels: dict[str, ev.ChannelMetrics]
    seconds: float = 0.0
    #: RMS errors of ``odometry/filtered`` against the truth (:func:`~marine_tools.evaluation.navigation_errors`)
    navigation: dict[str, float] = field(default_factory=dict)
    #: The feasibility monitor over the recorded actuator commands (:func:`feasibility_figures`)
    feasibility: dict[str, float] = field(default_factory=dict)

    @property
    def window(self) -> tuple[float, float] | None:
        return self.evaluation.window


def evaluate_record(record: RunRecord, *, window: tuple[float, float] | None = None, band: float = 0.05,
                    tail: float = 10.0) -> RunResult:
    """The vehicle's channels and figures of ``record``, then the channel metrics."""
    t0 = time.perf_counter()
    parts: VehicleEvaluation = resolve(record.spec.evaluate)(record, window=window)
    channels = ev.channel_metrics(parts.t, parts.errors, window=parts.window, band=band, tail=tail)
    navigation: dict[str, float] = {}
    if record.has(ODOM) and record.has(ODOMETRY_FILTERED):
        _, (truth, estimate) = record.aligned(ODOM, ODOMETRY_FILTERED)
        navigation = ev.navigation_errors(np.asarray(truth), np.asarray(estimate))
    return RunResult(record=record, evaluation=parts, channels=channels, seconds=time.perf_counter() - t0,
                     navigation=navigation, feasibility=feasibility_figures(record))


def feasibility_figures(record: RunRecord) -> dict[str, float]:
    """The feasibility monitor (:mod:`marine_msgs_py.feasibility`) over the record's actuator commands, as the
    nodes ran it: ``sustained_saturation`` (1: an actuator sat at a limit for the monitor's time or longer),
    ``saturation_warnings`` and ``longest_saturation_s`` over every component that names its actuators."""
    from marine_msgs_py.feasibility import longest_saturation

    spec = record.spec
    warnings, longest, found = 0, 0.0, False
    for name in spec.roles:
        role = spec.role(name)
        if role.role == "plant" or role.section not in record.sections:
            continue
        component = role.build(record.sections[role.section])
        actuators = component.actuators
        if actuators is None:
            continue
        topic = component.outputs[actuators.output].topic
        if not record.has(topic):
            continue
        found = True
        series = record.series(topic)
        times, count = longest_saturation(actuators, series.stamps, series.values)
        warnings += count
        longest = max(longest, *times.values())
    if not found:
        return {}
    return {"sustained_saturation": float(warnings > 0), "saturation_warnings": float(warnings),
            "longest_saturation_s": longest}


def evaluate_bag(path: str | Path, *, window: tuple[float, float] | None = None, band: float = 0.05,
                 tail: float = 10.0, **read: Any) -> RunResult:
    """:func:`~marine_tools.record.record_from_bag` (``read``: its keyword arguments) then :func:`evaluate_record`."""
    t0 = time.perf_counter()
    result = evaluate_record(record_from_bag(path, **read), window=window, band=band, tail=tail)
    result.seconds = time.perf_counter() - t0
    return result


def evaluate_fleet_bag(path: str | Path, *, window: tuple[float, float] | None = None, band: float = 0.05,
                       tail: float = 10.0) -> dict[str, RunResult]:
    """``{namespace: result}``: each member of a fleet's bag (docs/FLEETS.md) evaluated by its vehicle."""
    from marine_bags import BagReader
    from marine_tools.fleet import fleet_of_bag
    from marine_tools.fleet_run import fleet_record_from_bag, member_record

    with BagReader(path) as reader:
        fleet = fleet_of_bag(reader)
    if fleet is None:
        msg = f"{path}: not the bag of a fleet"
        raise RecordError(msg)
    record = fleet_record_from_bag(path, fleet)
    return {m.namespace: evaluate_record(member_record(record, fleet, m.namespace), window=window, band=band,
                                         tail=tail) for m in fleet.members}


def _fmt(x: float | None) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.4g}" if abs(x) >= 1e-3 or x == 0 else f"{x:.4e}"


def _metric_cell(ours: float, paper: float | None) -> str:
    """``ours`` alone, or ``ours / paper (ratio)``."""
    if paper is None:
        return _fmt(ours)
    ratio = ours / paper if paper else math.nan
    return f"{_fmt(ours)} / {_fmt(paper)} ({ratio:.2g})"


def _navigation_items(navigation: dict[str, float]) -> list[tuple[str, str, float]]:
    """(name, unit, value) of each navigation error (``position_rms_m`` -> ("position", "m", value))."""
    out = []
    for key, value in navigation.items():
        name, _, unit = key.partition("_rms_")
        out.append((name, unit.replace("_", "/"), value))
    return out


def _heading(res: RunResult) -> tuple[str, str]:
    """The run's title (scenario, vehicle, method, case) and its samples, window and paper."""
    rec, part = res.record, res.evaluation
    t = part.t
    win = "whole run" if part.window is None else f"{part.window[0]:g}-{part.window[1]:g} s"
    if part.window is not None and t.size and (part.window[1] > t[-1] or part.window[0] < t[0]):
        win += f" (data only {max(part.window[0], t[0]):.2f}-{min(part.window[1], t[-1]):.2f} s)"
    case = f", case {part.case}" if part.case else ""
    return (f"scenario {rec.scenario}  ({rec.vehicle}, method {rec.method}{case})",
            f"{len(t)} samples, {t[0]:.2f}-{t[-1]:.2f} s; MAE/VAR over {win}; paper: {part.paper_label}")


def format_result(res: RunResult) -> str:
    """Human-readable report of one run: every channel metric beside the paper's figure."""
    rec, part = res.record, res.evaluation
    title, span = _heading(res)
    lines = [f"== {rec.source}  {title}{'  [TRUNCATED: readable part only]' if rec.truncated else ''}",
             f"   {span}"]
    lines.append(f"   {'metric':<7}" + "".join(f"{ch:>32}" for ch in res.channels))
    lines.append("   " + " " * 7 + "".join(f"{'ours / paper (ratio)':>32}" for _ in res.channels))
    for metric in METRICS:
        row = f"   {metric:<7}"
        for ch, m in res.channels.items():
            row += f"{_metric_cell(m.as_dict()[metric], part.paper.get((metric, ch))):>32}"
        lines.append(row)
    if part.actuators:
        lines.append("   actuators: " + ", ".join(f"{k} {_fmt(v)}" for k, v in part.actuators.items()))
    if part.limits is not None:
        lines.append("   limits: " + part.limits.describe())
    if res.feasibility:
        lines.append("   feasibility: " + ", ".join(f"{k} {_fmt(v)}" for k, v in res.feasibility.items()))
    if res.navigation:
        lines.append("   estimate (odometry/filtered) vs truth, RMS: " + ", ".join(
            f"{name} {_fmt(value)} {unit}" for name, unit, value in _navigation_items(res.navigation)))
    lines.append(f"   evaluated in {res.seconds:.2f} s")
    return "\n".join(lines)


def table_rows(results: Sequence[RunResult]) -> tuple[list[str], list[list[str]]]:
    """One row per run: identification, every channel metric (ours, paper), actuator figures."""
    metric_names = ("MAE", "VAR", "IAE", "ISE", "RMSE", "T_conv", "SSE")
    head = ["run", "scenario", "vehicle", "case", "method", "window", "samples", "truncated"]
    chan_cols: list[tuple[str, str]] = []
    act_cols: list[str] = []
    for r in results:
        for ch in r.channels:
            for m in metric_names:
                if (ch, m) not in chan_cols:
                    chan_cols.append((ch, m))
        act_cols.extend(k for k in (*r.evaluation.actuators, *r.feasibility) if k not in act_cols)
    header = head + [f"{m} {ch}" for ch, m in chan_cols] + [f"paper {m} {ch}" for ch, m in chan_cols] + act_cols
    header += ["limits_ok"]
    rows = []
    for r in results:
        part = r.evaluation
        win = "" if part.window is None else f"{part.window[0]:g}-{part.window[1]:g}"
        row = [r.record.source, r.record.scenario, r.record.vehicle, part.case, r.record.method, win,
               str(len(part.t)), str(r.record.truncated)]
        row += [_fmt(r.channels[ch].as_dict()[m]) if ch in r.channels else "" for ch, m in chan_cols]
        row += [_fmt(part.paper[(m, ch)]) if (m, ch) in part.paper else "" for ch, m in chan_cols]
        figures = {**part.actuators, **r.feasibility}
        row += [_fmt(figures[k]) if k in figures else "" for k in act_cols]
        row += ["" if part.limits is None else str(part.limits.ok)]
        rows.append(row)
    return header, rows


def write_csv(results: Sequence[RunResult], path: str | Path) -> None:
    """One CSV row per run (:func:`table_rows`)."""
    header, rows = table_rows(results)
    with open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        writer.writerows(rows)


def write_markdown(results: Sequence[RunResult], path: str | Path) -> None:
    """A Markdown table, one row per run (:func:`table_rows`)."""
    header, rows = table_rows(results)
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")


def _unit(part: VehicleEvaluation, channel: str) -> str:
    """The unit of ``channel``'s errors; ValueError if the vehicle gives none."""
    unit = part.units.get(channel)
    if not unit:
        msg = f"error channel {channel!r} has no unit (VehicleEvaluation.units)"
        raise ValueError(msg)
    return unit


def _metric_unit(metric: str, unit: str) -> str:
    """The unit of ``metric`` of a channel in ``unit`` (IAE of m: "m s")."""
    if metric == "T_conv":
        return "s"
    if unit in ("-", "1"):
        return {"IAE": "s", "ISE": "s"}.get(metric, unit)
    base = f"({unit})" if " " in unit or "/" in unit else unit
    return {"VAR": f"{base}^2", "ISE": f"{base}^2 s", "IAE": f"{base} s"}.get(metric, unit)


def paper_figure(res: RunResult) -> Figure:
    """Our metrics beside the paper's, one panel of grouped bars per metric the paper gives (no panel: it
    gives none); a channel without the paper's value says "no paper value"."""
    part = res.evaluation
    given = [m for m in METRICS if any((m, ch) in part.paper for ch in res.channels)]
    panels = []
    for metric in given:
        units = [_metric_unit(metric, _unit(part, ch)) for ch in res.channels]
        bars = Bars([f"{ch} ({u})" for ch, u in zip(res.channels, units)],
                    {"ours": [m.as_dict()[metric] for m in res.channels.values()],
                     "paper": [part.paper.get((metric, ch), math.nan) for ch in res.channels]})
        panels.append(Panel(f"{metric} ({', '.join(dict.fromkeys(units))})", bars=bars, xlabel="error channel (-)"))
    others = [m for m in METRICS if m not in given]
    title = f"{res.record.scenario}: ours beside {part.paper_label}"
    if others:
        title += f"\n(no paper value for {', '.join(others)})"
    return Figure("paper", title, panels)


def run_figures(res: RunResult) -> list[Figure]:
    """The figures of one run: its error channels (steady-state window shaded), the vehicle's (one of the
    same name in place of the former), ours beside the paper's (where the paper gives values)."""
    part = res.evaluation
    shaded = "" if part.window is None else " (shaded: steady-state window)"
    errors = Figure("errors", f"{res.record.scenario}: tracking errors{shaded}",
                    [Panel(f"{ch} ({_unit(part, ch)})", [(ch, part.t, e)], shade=part.window)
                     for ch, e in part.errors.items()])
    figures = {f.name: f for f in [errors, *part.figures, paper_figure(res)]}
    return [f for f in figures.values() if f.panels]


def write_plots(res: RunResult, directory: str | Path) -> list[Path]:
    """PNG plots of one run (:func:`run_figures`) under ``directory``, and its section of the directory's
    ``index.html`` (:func:`write_index`); the PNG paths."""
    in_process = res.record.source == IN_PROCESS
    stem = res.record.scenario if in_process else Path(res.record.source).name   # a bag: its directory's name
    figures = run_figures(res)
    written = write_figures(Path(directory), stem, figures)
    write_index(res, Path(directory), stem, [(f.title, p) for f, p in zip(figures, written)])
    return written


_SECTION = re.compile(r"<!-- run (?P<stem>.+?) -->\n.*?<!-- /run (?P=stem) -->\n", re.DOTALL)
_STYLE = ("body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse;margin:.5em 0}"
          "td,th{border:1px solid #bbb;padding:2px 6px;text-align:right;font-size:90%}"
          "img{max-width:100%}figure{margin:1em 0}section{border-top:2px solid #888;margin-top:1em}")


def _table(head: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    out = ["<table>", "<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>"]
    out += ["<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>" for row in rows]
    return "\n".join([*out, "</table>"])


def _section(res: RunResult, stem: str, pngs: Sequence[tuple[str, Path]]) -> str:
    """One run's report: title, metrics ours / paper (as :func:`format_result`), navigation, every PNG."""
    rec, part, key = res.record, res.evaluation, html.escape(stem)
    title, span = _heading(res)
    source = rec.source if rec.source == IN_PROCESS else f"bag {Path(rec.source).name}"
    out = [f'<section id="{key}">', f"<h1>{html.escape(title)}</h1>",
           f"<p>{html.escape(source)}{' (truncated: readable part only)' if rec.truncated else ''}; "
           f"{html.escape(span)}</p>", "<h2>Metrics, ours / paper (ratio)</h2>",
           _table(["metric", *(f"{ch} ({_unit(part, ch)})" for ch in res.channels)],
                  [[metric, *(_metric_cell(m.as_dict()[metric], part.paper.get((metric, ch)))
                              for ch, m in res.channels.items())] for metric in METRICS])]
    if not part.paper:
        out.append("<p>no paper value for this run</p>")
    if part.actuators:
        out += ["<h2>Actuators</h2>", _table(["figure", "value"], [[k, _fmt(v)] for k, v in part.actuators.items()])]
    if part.limits is not None:
        out.append(f"<p>limits: {html.escape(part.limits.describe())}</p>")
    if res.navigation:
        out += ["<h2>Estimate (odometry/filtered) vs truth, RMS</h2>",
                _table(["error", "RMS", "unit"], [[n, _fmt(v), u] for n, u, v in _navigation_items(res.navigation)])]
    for title, path in pngs:
        caption = " ".join(title.split())
        out.append(f'<figure><img src="{quote(path.name)}" alt="{html.escape(caption)}">'
                   f"<figcaption>{html.escape(caption)}</figcaption></figure>")
    out.append("</section>")
    return f"<!-- run {key} -->\n" + "\n".join(out) + f"\n<!-- /run {key} -->\n"


def write_index(res: RunResult, directory: Path, stem: str, pngs: Sequence[tuple[str, Path]]) -> Path:
    """``directory/index.html``, one self-contained page (relative links, no scripts): the section of this
    run (``stem``; ``pngs``: (figure title, PNG in ``directory``)) in place of a former one, after the
    sections of the other runs already there."""
    path = directory / "index.html"
    sections = {m["stem"]: m[0] for m in _SECTION.finditer(path.read_text(encoding="utf-8"))} if path.exists() else {}
    sections[html.escape(stem)] = _section(res, stem, pngs)
    title = "marine runs: " + ", ".join(html.unescape(s) for s in sections)
    page = ['<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">',
            f"<title>{html.escape(title)}</title>\n<style>{_STYLE}</style>\n</head>\n<body>", *sections.values(),
            "</body>\n</html>\n"]
    directory.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(page), encoding="utf-8")
    return path
