"""Reading a recorded run for evaluation: the topics ``marine-eval`` needs, as NED/FRD numpy arrays.

Reads a bag through :class:`marine_bags.BagReader` (its columnar fast path: only the topics needed,
no message objects) and converts with :mod:`marine_msgs_py.conversions` (the one home of the
ENU/FLU <-> NED/FRD rules; every sample goes through the converters on a light row view).  The
vehicle is the bag's own (registry entry), never guessed from a name.  Times are header stamps
(sim time), never log times: used as they are when the first odometry stamp is below one hour
(our sim-time runs start at 0), else relative to the first odometry stamp (a wall-time recording).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import yaml

from marine_bags import BagError, BagReader
from marine_msgs_py import topics as T
from marine_msgs_py.conversions import frd_from_wrench_stamped, ned_from_odometry, ned_from_reference
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.target5_messages import target_from_odometry
from marine_tools import evaluation as ev
from marine_tools.registry import VehicleSpec, get_vehicle, known_vehicles

__all__ = ["RunData", "Series", "load_run", "vehicle_of_bag", "vehicle_of_bag_file"]

SIM_TIME_LIMIT_NS = 3600 * 1_000_000_000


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


def vehicle_of_bag_file(path: str | Path, explicit: str | None = None, *,
                        allow_truncated: bool = False) -> VehicleSpec:
    """:func:`vehicle_of_bag` of the bag at ``path`` (BagError naming the file if it says none)."""
    with BagReader(path, allow_truncated=allow_truncated) as bag:
        _, tree = _scenario_of(bag)
        try:
            return vehicle_of_bag(bag.custom_data, tree, explicit)
        except ParameterError as exc:
            msg = f"{bag.mcap_path}: {exc}"
            raise BagError(msg) from None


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
             vehicle: str | None = None, scenario: str | None = None,
             frames: tuple[str, str] = (T.WORLD_FRAME, T.BODY_FRAME),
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
        elif _has(bag, T.TARGET_ODOM):     # seed 001: the moving target is the reference position
            tv = _convert(f"{bag.mcap_path}: topic 'target/odom'", bag.columns(T.TARGET_ODOM), _odometry_row,
                          lambda msg: tuple(x for part in target_from_odometry(msg) for x in part))
            ts = _stamps(bag.columns(T.TARGET_ODOM))
            to = np.argsort(ts, kind="stable")
            rows = _interp_rows((stamps - base) * 1e-9, (ts[to] - base) * 1e-9, tv[to])
            ref_eta = np.hstack([rows[:, 0:3], np.zeros((len(rows), 2))])
            ref_vel, source = rows[:, 3:6], "target/odom"
        else:
            ptopic = path_topic or next((tp for tp, ty in bag.topics.items() if ty == "nav_msgs/msg/Path"), None)
            if ptopic is None:
                msg = (f"{bag.mcap_path}: no 'reference' (nav_msgs/Odometry) and no nav_msgs/Path topic "
                       f"(topics: {sorted(bag.topics)}); use --topic-map OLD=reference")
                raise BagError(msg)
            ref_pos, ref_vel, ref_eta = _reference_from_path_topic(bag, ptopic, t, state, base, world)
            source = f"path {ptopic}"
        names = spec.actuator_names
        applied = (_joint_series(bag, T.ACTUATORS_APPLIED, names, base)
                   if names and _has(bag, T.ACTUATORS_APPLIED) else {})
        command = (_joint_series(bag, T.ACTUATORS_COMMAND, names, base)
                   if names and _has(bag, T.ACTUATORS_COMMAND) else {})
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
