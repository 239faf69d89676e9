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
The paper column is the entry's label of the scenario's ``controller.method``.

Sim time: stamps are used as they are when the first odometry stamp is below one hour (our sim-time
runs start at 0), else relative to the first odometry stamp (a run recorded on wall time).
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any, Callable, Mapping, Sequence

import numpy as np
import yaml

from marine_bags import BagError, BagReader
from marine_msgs_py.conversions import (
    frd_from_wrench_stamped,
    ned_from_odometry,
    ned_from_reference,
)
from marine_msgs_py.errors import MarineError, MessageRejected, ParameterError
from marine_msgs_py import topics as T
from marine_tools import evaluation as ev
from marine_tools.registry import VehicleSpec, get_vehicle, known_vehicles

__all__ = ["RunData", "RunResult", "evaluate_bag", "evaluate_run", "load_run", "main", "write_plots"]

SIM_TIME_LIMIT_NS = 3600 * 1_000_000_000


# --- reading a bag ---------------------------------------------------------------------------

def _stamps(cols: Mapping[str, np.ndarray]) -> np.ndarray:
    return cols["header.stamp.sec"].astype(np.int64) * 1_000_000_000 + cols["header.stamp.nanosec"].astype(np.int64)


def _vec(cols: Mapping[str, Any], prefix: str, i: int) -> SimpleNamespace:
    return SimpleNamespace(x=cols[prefix + ".x"][i], y=cols[prefix + ".y"][i], z=cols[prefix + ".z"][i])


def _odometry_row(cols: Mapping[str, Any], i: int) -> SimpleNamespace:
    """A view of row ``i`` with the attributes the Odometry converters read."""
    o = SimpleNamespace(w=cols["pose.pose.orientation.w"][i], x=cols["pose.pose.orientation.x"][i],
                        y=cols["pose.pose.orientation.y"][i], z=cols["pose.pose.orientation.z"][i])
    return SimpleNamespace(
        header=SimpleNamespace(frame_id=cols["header.frame_id"][i]),
        child_frame_id=cols["child_frame_id"][i],
        pose=SimpleNamespace(pose=SimpleNamespace(position=_vec(cols, "pose.pose.position", i), orientation=o)),
        twist=SimpleNamespace(twist=SimpleNamespace(linear=_vec(cols, "twist.twist.linear", i),
                                                    angular=_vec(cols, "twist.twist.angular", i))),
    )


def _wrench_row(cols: Mapping[str, Any], i: int) -> SimpleNamespace:
    return SimpleNamespace(header=SimpleNamespace(frame_id=cols["header.frame_id"][i]),
                           wrench=SimpleNamespace(force=_vec(cols, "wrench.force", i),
                                                  torque=_vec(cols, "wrench.torque", i)))


def _convert(where: str, cols: Mapping[str, np.ndarray], row: Callable[[Mapping[str, Any], int], Any],
             convert: Callable[[Any], Sequence[float]]) -> np.ndarray:
    n = len(cols["log_time_ns"])
    lists = {k: v.tolist() for k, v in cols.items() if v.ndim == 1}   # plain floats / str: fast indexing
    out = []
    for i in range(n):
        try:
            out.append(convert(row(lists, i)))
        except MessageRejected as exc:
            msg = f"{where}: message {i} rejected: {exc}"
            raise BagError(msg) from None
    return np.asarray(out, dtype=float).reshape(n, -1)


@dataclass
class Series:
    """Samples of one topic: time (s, sim time) and values (n x k)."""

    t: np.ndarray
    values: np.ndarray
    names: tuple[str, ...] = ()


@dataclass
class RunData:
    """What a bag holds, as NED/FRD arrays (see the module docstring)."""

    path: Path
    scenario: str
    vehicle: str                       # registry name (marine_tools.registry)
    case: str | None                   # the paper's case of the scenario (seed 002 "1.1" .. "2"), if any
    method: str                        # Table 8 / Table 1 column
    truncated: bool
    t: np.ndarray                      # odometry stamps (s)
    state: np.ndarray                  # n x 10 [x, y, z, theta, psi, u, v, w, q, r]
    ref_eta: np.ndarray                # n x 5 reference pose at the odometry stamps
    ref_vel: np.ndarray                # n x 3 reference world velocity (NED)
    reference_source: str
    applied: dict[str, Series] = field(default_factory=dict)    # fins (n x 4, rad), fin_rates, thrust (n x 1)
    command: dict[str, Series] = field(default_factory=dict)
    wrench: Series | None = None       # wrench/command (X, Y, Z, M, N), FRD
    disturbance_truth: Series | None = None
    disturbance_estimate: Series | None = None


def _scenario_of(bag: BagReader) -> tuple[str, dict[str, Any]]:
    data = bag.custom_data
    text = data.get("marine.scenario", "")
    tree: dict[str, Any] = {}
    if text:
        try:
            loaded = yaml.safe_load(text)
            tree = loaded if isinstance(loaded, dict) else {}
        except yaml.YAMLError:
            tree = {}
    name = str(((tree.get("scenario") or {}).get("ros__parameters") or {}).get("name", ""))
    if not name and data.get("marine.scenario_file"):
        name = Path(data["marine.scenario_file"]).stem
    return name, tree


def vehicle_of_bag(custom_data: Mapping[str, str], tree: Mapping[str, Any], explicit: str | None = None) -> VehicleSpec:
    """The registry entry of the bag's vehicle: ``explicit`` if given, else what the bag records."""
    name = explicit or custom_data.get("marine.vehicle") or str(
        ((tree.get("scenario") or {}).get("ros__parameters") or {}).get("vehicle", ""))
    if not name:
        msg = (f"the bag does not say which vehicle it holds (no custom_data 'marine.vehicle', no scenario.vehicle): "
               f"pass --vehicle, one of {list(known_vehicles())}")
        raise ParameterError(msg)
    return get_vehicle(name)


def _method_of(spec: VehicleSpec, tree: Mapping[str, Any]) -> str:
    params = ((tree.get("controller") or {}).get("ros__parameters") or {})
    return spec.method_label(str(params.get("method", "")))


def _time_base(stamps_ns: np.ndarray) -> int:
    return 0 if stamps_ns.size == 0 or int(stamps_ns[0]) < SIM_TIME_LIMIT_NS else int(stamps_ns[0])


def _joint_series(bag: BagReader, topic: str, names: Sequence[str], base: int) -> dict[str, Series]:
    cols = bag.columns(topic)
    where = f"{bag.mcap_path}: topic {topic!r}"
    if len(cols["log_time_ns"]) == 0:
        return {}
    if cols["name"].dtype == object:
        msg = f"{where}: the joint names change between messages"
        raise BagError(msg)
    present = [str(x) for x in cols["name"][0]]
    if np.any(cols["name"] != cols["name"][0]):
        msg = f"{where}: the joint names change between messages"
        raise BagError(msg)
    t = (_stamps(cols) - base) * 1e-9
    out: dict[str, Series] = {}
    fins = [present.index(n) for n in names[:4] if n in present]
    prop = present.index(names[4]) if names[4] in present else None

    def field_of(key: str) -> np.ndarray | None:
        arr = cols.get(key)
        if arr is None or arr.dtype == object or arr.ndim != 2 or arr.shape[1] != len(present):
            return None
        return arr.astype(float)

    pos, vel, eff = field_of("position"), field_of("velocity"), field_of("effort")
    if len(fins) == 4 and pos is not None:
        out["fins"] = Series(t, pos[:, fins], tuple(names[:4]))
        if vel is not None:
            out["fin_rates"] = Series(t, vel[:, fins], tuple(names[:4]))
    if prop is not None and eff is not None:
        out["thrust"] = Series(t, eff[:, [prop]], (names[4],))
    return out


def _wrench_series(bag: BagReader, topic: str, base: int) -> Series | None:
    if topic not in bag.topics and ("/" + topic) not in bag.topics:
        return None
    cols = bag.columns(topic)
    if len(cols["log_time_ns"]) == 0:
        return None

    def five(msg: Any) -> tuple[float, ...]:
        f, m = frd_from_wrench_stamped(msg)
        return (f[0], f[1], f[2], m[1], m[2])

    values = _convert(f"{bag.mcap_path}: topic {topic!r}", cols, _wrench_row, five)
    return Series((_stamps(cols) - base) * 1e-9, values, ("X", "Y", "Z", "M", "N"))


def _has(bag: BagReader, topic: str) -> bool:
    return topic in bag.topics or ("/" + topic) in bag.topics or topic.lstrip("/") in bag.topics


def _interp_rows(t: np.ndarray, tr: np.ndarray, values: np.ndarray, angle_columns: Sequence[int] = ()) -> np.ndarray:
    """``values`` sampled at ``tr`` -> at ``t`` (exact where stamps coincide); angles unwrapped first."""
    v = np.array(values, dtype=float)
    for k in angle_columns:
        v[:, k] = np.unwrap(v[:, k])
    out = np.stack([np.interp(t, tr, v[:, k]) for k in range(v.shape[1])], axis=1)
    for k in angle_columns:
        out[:, k] = ev.wrap_angle(out[:, k])
    return out


def load_run(path: str | Path, *, topic_map: Mapping[str, str] | None = None, allow_truncated: bool = False,
             vehicle: str | None = None, scenario: str | None = None, frames: tuple[str, str] = (T.WORLD_FRAME, T.BODY_FRAME),
             path_topic: str | None = None, disturbances: bool = True) -> RunData:
    """Read the topics the evaluation needs from one bag (BagError names the file on any problem).

    ``disturbances=False`` skips ``disturbance/truth`` and ``disturbance/estimate`` (only plotted).
    """
    with BagReader(path, topic_map=topic_map, allow_truncated=allow_truncated) as bag:
        name, tree = _scenario_of(bag)
        name = scenario or name or Path(path).name
        try:
            spec = vehicle_of_bag(bag.custom_data, tree, vehicle)
        except ParameterError as exc:
            msg = f"{bag.mcap_path}: {exc}"
            raise BagError(msg) from None
        if not _has(bag, T.ODOM):
            msg = f"{bag.mcap_path}: no '{T.ODOM}' topic (topics: {sorted(bag.topics)}); use --topic-map OLD=odom"
            raise BagError(msg)
        where = f"{bag.mcap_path}: topic 'odom'"
        odom = bag.columns(T.ODOM)
        if len(odom["log_time_ns"]) == 0:
            msg = f"{where}: no messages"
            raise BagError(msg)
        stamps = _stamps(odom)
        order = np.argsort(stamps, kind="stable")
        odom = {k: v[order] for k, v in odom.items()}
        stamps = stamps[order]
        base = _time_base(stamps)
        world, body = frames

        def state_of(msg: Any) -> tuple[float, ...]:
            pos, euler, lin, ang = ned_from_odometry(msg, frame_id=world, child_frame_id=body)
            return (*pos, euler[1], euler[2], *lin, ang[1], ang[2])

        state = _convert(where, odom, _odometry_row, state_of)
        t = (stamps - base) * 1e-9

        if _has(bag, T.REFERENCE):
            ref = bag.columns(T.REFERENCE)
            if len(ref["log_time_ns"]) < 1:
                msg = f"{bag.mcap_path}: topic 'reference' has no messages"
                raise BagError(msg)

            def ref_of(msg: Any) -> tuple[float, ...]:
                if world != T.WORLD_FRAME:   # ned_from_reference checks the project's frame name
                    if msg.header.frame_id == world:
                        msg.header.frame_id = T.WORLD_FRAME
                    if msg.child_frame_id == world:
                        msg.child_frame_id = T.WORLD_FRAME
                eta, eta_dot = ned_from_reference(msg)
                return (*eta, *eta_dot)

            rv = _convert(f"{bag.mcap_path}: topic 'reference'", ref, _odometry_row, ref_of)
            rs = _stamps(ref)
            ro = np.argsort(rs, kind="stable")
            rs, rv = rs[ro], rv[ro]
            keep = (stamps >= rs[0]) & (stamps <= rs[-1])
            if not keep.any():
                msg = f"{bag.mcap_path}: the 'odom' and 'reference' stamps do not overlap"
                raise BagError(msg)
            t, state, stamps = t[keep], state[keep], stamps[keep]
            idx = np.searchsorted(rs, stamps)
            idx_c = np.minimum(idx, len(rs) - 1)
            if np.all(rs[idx_c] == stamps):
                rows = rv[idx_c]
            else:
                rows = _interp_rows((stamps - base) * 1e-9, (rs - base) * 1e-9, rv, angle_columns=(3, 4))
            ref_eta, ref_vel, source = rows[:, 0:5], rows[:, 5:8], "reference"
        else:
            ptopic = path_topic or next((tp for tp, ty in bag.topics.items() if ty == "nav_msgs/msg/Path"), None)
            if ptopic is None:
                msg = (f"{bag.mcap_path}: no 'reference' (nav_msgs/Odometry) and no nav_msgs/Path topic "
                       f"(topics: {sorted(bag.topics)}); use --topic-map OLD=reference")
                raise BagError(msg)
            ref_pos, ref_vel, ref_eta = _reference_from_path_topic(bag, ptopic, t, state, base, world)
            source = f"path {ptopic}"
        names = spec.actuator_names
        applied = _joint_series(bag, T.ACTUATORS_APPLIED, names, base) if names and _has(bag, T.ACTUATORS_APPLIED) else {}
        command = _joint_series(bag, T.ACTUATORS_COMMAND, names, base) if names and _has(bag, T.ACTUATORS_COMMAND) else {}
        try:
            method = _method_of(spec, tree)
        except ParameterError as exc:
            msg = f"{bag.mcap_path}: {exc}"
            raise BagError(msg) from None
        return RunData(
            path=Path(path), scenario=name, vehicle=spec.name, case=spec.cases(name),
            method=method, truncated=bag.truncated, t=t, state=state, ref_eta=ref_eta,
            ref_vel=ref_vel, reference_source=source, applied=applied, command=command,
            wrench=_wrench_series(bag, T.WRENCH_COMMAND, base),
            disturbance_truth=_wrench_series(bag, T.DISTURBANCE_TRUTH, base) if disturbances else None,
            disturbance_estimate=_wrench_series(bag, T.DISTURBANCE_ESTIMATE, base) if disturbances else None,
        )


def _reference_from_path_topic(bag: BagReader, topic: str, t: np.ndarray, state: np.ndarray, base: int,
                               world: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Reference samples from the last ``nav_msgs/Path`` message (positions ENU -> NED)."""
    from marine_msgs_py.frames import enu_to_ned

    msgs = bag.read_topic(topic)
    if not msgs:
        msg = f"{bag.mcap_path}: path topic {topic!r} has no messages"
        raise BagError(msg)
    path_msg = msgs[-1][1]
    if path_msg.header.frame_id not in (world, ""):
        msg = f"{bag.mcap_path}: path topic {topic!r} is in frame {path_msg.header.frame_id!r}, expected {world!r}"
        raise BagError(msg)
    pts = np.array([enu_to_ned((p.pose.position.x, p.pose.position.y, p.pose.position.z)) for p in path_msg.poses])
    pt = np.array([(p.header.stamp.sec * 1_000_000_000 + p.header.stamp.nanosec - base) * 1e-9
                   for p in path_msg.poses])
    timed = len(pt) > 1 and bool(np.all(np.diff(pt) > 0))
    try:
        ref_pos, ref_vel = ev.reference_from_path(pts, state[:, 0:3], path_t=pt if timed else None,
                                                  t=t if timed else None)
    except ev.EvaluationError as exc:
        msg = f"{bag.mcap_path}: path topic {topic!r}: {exc}"
        raise BagError(msg) from None
    h = np.hypot(ref_vel[:, 0], ref_vel[:, 1])
    eta = np.column_stack([ref_pos, np.arctan2(-ref_vel[:, 2], h), np.arctan2(ref_vel[:, 1], ref_vel[:, 0])])
    return ref_pos, ref_vel, eta


# --- metrics ---------------------------------------------------------------------------------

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


# --- tables ----------------------------------------------------------------------------------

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
             f"{', case ' + run.case if run.case else ''}){'  [TRUNCATED: readable part only]' if run.truncated else ''}",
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


# --- plots -----------------------------------------------------------------------------------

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
            for series, style, lab in ((run.disturbance_truth, "k", "truth"), (run.disturbance_estimate, "r--", "estimate")):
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
