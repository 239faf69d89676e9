"""Parameter schemas shared by nodes (declared as ROS parameters) and in-process runs.

A core declares its parameters once as a tuple of :class:`ParameterSpec`.  The node declares
them with descriptors and ranges; the in-process runner reads the same names from the scenario
file.  Both end with a flat ``{dotted.name: value}`` mapping that the core's ``from_parameters``
turns into a validated, frozen config.  Nothing here imports rclpy.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal, TypeVar, overload

from marine_msgs_py.errors import ParameterError

T = TypeVar("T")

__all__ = [
    "ARBITRATION_PARAMETERS", "BODY_FRAME_PARAMETER", "DIAGNOSTICS_PERIOD_PARAMETER", "FRAME_PARAMETERS",
    "INPUT_TIMEOUT_PARAMETER",
    "LOCKSTEP_PLANT_PARAMETERS", "MAX_STAMP_LEAD_PARAMETER", "MODES", "MODE_PARAMETER", "ODOMETRY_TOPIC_PARAMETER",
    "ParameterSpec", "QOS_DEPTH_PARAMETER", "QOS_DURABILITY_PARAMETER", "QOS_PARAMETERS", "QOS_RELIABILITY_PARAMETER",
    "START_PEERS_PARAMETER", "SYNC_NODE_PARAMETERS", "WORLD_FRAME_PARAMETER", "check_entries",
    "check_in_open_unit_interval", "check_mode", "check_positive", "choose", "flatten_parameters",
    "resolve_parameters", "unknown_parameters", "vector_parameter", "vehicle_file_parameter",
]


@dataclass(frozen=True)
class ParameterSpec:
    """One parameter: dotted name, default (its type fixes the ROS type), text, optional range.

    ``read_only``: the value is fixed at start-up (a period, a file, a mode, a law choice); the node
    declares it read-only, so ``ros2 param set`` is refused by ROS itself.
    """

    name: str
    default: Any
    description: str
    minimum: float | None = None
    maximum: float | None = None
    read_only: bool = False


#: History depth of every lock-step topic, shared by all nodes.  Deep on purpose: a subscriber
#: that DDS matches late (start-up) still gets the first samples from the transient-local
#: history, and a reliable writer only retransmits within its history.
QOS_DEPTH_PARAMETER = ParameterSpec("qos_depth", 1000, "history depth of the lock-step topics", 1, 100000,
                                    read_only=True)

#: Durability every subscription of a node requests.  Volatile matches volatile publishers (rclpy's
#: default, ``ros2 topic pub``) and transient-local ones; transient_local matches only the latter.
QOS_DURABILITY_PARAMETER = ParameterSpec(
    "qos_durability", "volatile", "durability the subscriptions request: 'volatile' (matches every publisher) "
    "or 'transient_local' (only transient-local publishers, but gets their history)")

#: Reliability every subscription of a node requests.  Reliable (nothing dropped, lock-step) does not
#: match best-effort publishers: reported on ``diagnostics`` as ``incompatible_qos/<topic>``.
QOS_RELIABILITY_PARAMETER = ParameterSpec(
    "qos_reliability", "reliable", "reliability the subscriptions request: 'reliable' (lock-step: nothing may be "
    "dropped; best-effort publishers are incompatible) or 'best_effort' (matches every publisher)")

#: The other nodes of a run, which a node's readiness waits to have discovered (the
#: launcher sets it; empty strings: none).  With them, a node cannot call itself ready before it
#: knows the endpoints of every node it exchanges messages with.
START_PEERS_PARAMETER = ParameterSpec(
    "start_peers", ("",), "names of the run's other nodes; readiness (lock-step, and the recorder's in real time) "
    "waits until each is discovered")

#: The three QoS parameters of every node with subscriptions.
QOS_PARAMETERS: tuple[ParameterSpec, ...] = (QOS_DEPTH_PARAMETER, QOS_DURABILITY_PARAMETER, QOS_RELIABILITY_PARAMETER)

#: The frame ids of docs/CONVENTIONS.md as parameters (REP 105: a localisation stack may call its world ``odom``).
#: Inputs in other frames are rejected; outputs carry these.
WORLD_FRAME_PARAMETER = ParameterSpec("world_frame", "map", "frame id of the world (ENU) frame of inputs and outputs")
BODY_FRAME_PARAMETER = ParameterSpec("body_frame", "base_link",
                                     "frame id of the body (FLU) frame of inputs and outputs")
FRAME_PARAMETERS: tuple[ParameterSpec, ...] = (WORLD_FRAME_PARAMETER, BODY_FRAME_PARAMETER)

#: Sim seconds between two ``diagnostics`` messages of a node.
DIAGNOSTICS_PERIOD_PARAMETER = ParameterSpec("diagnostics_period", 1.0, "sim seconds between diagnostics messages",
                                             1e-3, 3600.0)


#: The two time modes of docs/CONVENTIONS.md (every node of a run is in the same one).
MODES = ("lockstep", "realtime")

#: Time mode of a node: lock-step (plant-owned clock, nothing may be missed) or real-time (wall clock,
#: watchdogs on the inputs).
MODE_PARAMETER = ParameterSpec(
    "mode", "lockstep", "'lockstep' (plant-owned clock, runs on message arrival) or 'realtime'", read_only=True)

#: Real-time watchdog of the loop nodes: wall seconds an input may be silent before the safe output.
INPUT_TIMEOUT_PARAMETER = ParameterSpec(
    "input_timeout", 0.5, "real-time: wall seconds without a valid input before the safe output", 1e-3, 60.0)

#: How far ahead an input stamp may lie: of the node's clock (real-time) or of the last complete step
#: (lock-step).  Later stamps are rejected as coming from the future.
MAX_STAMP_LEAD_PARAMETER = ParameterSpec(
    "max_stamp_lead", 10.0, "sim seconds an input stamp may lie ahead of the node's time before it is rejected",
    0.0, 1e6)


def check_mode(value: str) -> str:
    """Raise unless ``value`` is one of :data:`MODES`."""
    if value not in MODES:
        msg = f"parameter 'mode' = {value!r} must be 'lockstep' or 'realtime'"
        raise ParameterError(msg)
    return value


def vehicle_file_parameter(shipped: str, what: str = "") -> ParameterSpec:
    """The ``vehicle_file`` parameter every vehicle core takes (empty: the shipped ``shipped``)."""
    detail = f" ({what})" if what else ""
    return ParameterSpec("vehicle_file", "", f"vehicle description YAML{detail}; empty: the shipped {shipped}",
                         read_only=True)


def flatten_parameters(tree: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested params-file mapping -> ``{dotted.name: value}`` (what rcl does with a params file)."""
    flat: dict[str, Any] = {}
    for key, value in tree.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            flat.update(flatten_parameters(value, f"{name}."))
        else:
            flat[name] = value
    return flat


def unknown_parameters(given: Iterable[str], specs: Sequence[ParameterSpec], ignored: Iterable[str] = ()) -> list[str]:
    """Names in ``given`` that no spec declares (``use_sim_time`` and ``ignored`` excepted)."""
    known = {s.name for s in specs} | {"use_sim_time", *ignored}
    return sorted(name for name in given if name not in known)


def _coerce(spec: ParameterSpec, value: Any) -> Any:
    default = spec.default
    if isinstance(default, bool):
        if not isinstance(value, bool):
            msg = f"parameter '{spec.name}' = {value!r} must be a bool"
            raise ParameterError(msg)
        return value
    if isinstance(default, (int, float)):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            msg = f"parameter '{spec.name}' = {value!r} must be a number"
            raise ParameterError(msg)
        number = float(value) if isinstance(default, float) else value
        if isinstance(default, int) and not isinstance(value, int):
            msg = f"parameter '{spec.name}' = {value!r} must be an integer"
            raise ParameterError(msg)
        if not math.isfinite(float(number)):
            msg = f"parameter '{spec.name}' = {value!r} must be finite"
            raise ParameterError(msg)
        if spec.minimum is not None and number < spec.minimum:
            msg = f"parameter '{spec.name}' = {value!r} must be >= {spec.minimum}"
            raise ParameterError(msg)
        if spec.maximum is not None and number > spec.maximum:
            msg = f"parameter '{spec.name}' = {value!r} must be <= {spec.maximum}"
            raise ParameterError(msg)
        return number
    if isinstance(default, str):
        if not isinstance(value, str):
            msg = f"parameter '{spec.name}' = {value!r} must be a string"
            raise ParameterError(msg)
        return value
    if isinstance(default, (list, tuple)):
        if not isinstance(value, (list, tuple)):
            msg = f"parameter '{spec.name}' = {value!r} must be a list"
            raise ParameterError(msg)
        items = list(value)
        if default and isinstance(default[0], str):
            if not all(isinstance(x, str) for x in items):
                msg = f"parameter '{spec.name}' = {value!r} must be a list of strings"
                raise ParameterError(msg)
            return tuple(items)
        try:
            numbers = tuple(float(x) for x in items if not isinstance(x, bool))
        except (TypeError, ValueError):
            numbers = ()
        if len(numbers) != len(items) or not all(math.isfinite(x) for x in numbers):
            msg = f"parameter '{spec.name}' = {value!r} must be a list of finite numbers"
            raise ParameterError(msg)
        return numbers
    msg = f"parameter '{spec.name}' has an unsupported default {default!r}"
    raise ParameterError(msg)


def resolve_parameters(specs: Sequence[ParameterSpec], given: Mapping[str, Any]) -> dict[str, Any]:
    """Defaults overlaid with ``given``, each value type- and range-checked."""
    out: dict[str, Any] = {}
    for spec in specs:
        value = given.get(spec.name, spec.default)
        out[spec.name] = _coerce(spec, value)
    return out


@overload
def vector_parameter(p: Mapping[str, Any], name: str, axes: Literal[3] | tuple[str, str, str], *,
                     broadcast: bool = ..., rule: str = ...) -> tuple[float, float, float]: ...
@overload
def vector_parameter(p: Mapping[str, Any], name: str, axes: Literal[5] | tuple[str, str, str, str, str], *,
                     broadcast: bool = ..., rule: str = ...) -> tuple[float, float, float, float, float]: ...
@overload
def vector_parameter(p: Mapping[str, Any], name: str, axes: int | Sequence[str], *,
                     broadcast: bool = ..., rule: str = ...) -> tuple[float, ...]: ...
def vector_parameter(
    p: Mapping[str, Any], name: str, axes: int | Sequence[str], *, broadcast: bool = True, rule: str = "",
) -> tuple[float, ...]:
    """Parameter ``name`` of a resolved mapping as one float per axis (a per-axis gain, a per-DOF limit).

    ``axes`` is the axis count or their labels (``("u", "q", "r")``), which name the entries in the
    errors (``name[q]``; by index ``name[2]`` for a count).  With ``broadcast`` a single value is
    repeated on every axis.  ``rule`` ``"> 0"`` (a positive definite diagonal) or ``">= 0"`` is
    checked on every entry.  The one home of per-axis vector parameters.
    """
    labels = tuple(str(i) for i in range(axes)) if isinstance(axes, int) else tuple(axes)
    value = tuple(p[name])
    if broadcast and len(value) == 1:
        value = value * len(labels)
    if len(value) != len(labels):
        expected = f"1 or {len(labels)}" if broadcast else str(len(labels))
        axes_text = "" if isinstance(axes, int) else f" ({' '.join(labels)})"
        msg = f"parameter '{name}' has {len(value)} values, expected {expected}{axes_text}"
        raise ParameterError(msg)
    out = tuple(float(x) for x in value)
    return check_entries(name, out, labels, rule) if rule else out


def check_entries(name: str, values: Sequence[float], axes: int | Sequence[str], rule: str) -> tuple[float, ...]:
    """Raise unless ``values`` has one entry per axis and every entry keeps ``rule`` (``"> 0"``,
    ``">= 0"`` or ``"finite"``), naming the entry ``name[label]``; returns the values.  What a config's
    ``__post_init__`` checks on its vector fields (and :func:`vector_parameter` on a parameter)."""
    labels = tuple(str(i) for i in range(axes)) if isinstance(axes, int) else tuple(axes)
    if rule not in ("> 0", ">= 0", "finite"):
        msg = f"check_entries: unknown rule {rule!r} (use '> 0', '>= 0' or 'finite')"
        raise ValueError(msg)
    if len(values) != len(labels):
        msg = f"parameter '{name}' has {len(values)} values, expected {len(labels)}"
        raise ParameterError(msg)
    for label, x in zip(labels, values):
        if ((rule == "> 0" and not x > 0.0) or (rule == ">= 0" and not x >= 0.0)
                or (rule == "finite" and not math.isfinite(x))):
            entry = f"{name}[{label}]"
            msg = f"parameter '{entry}' = {x} breaks the rule {entry} {rule}"
            raise ParameterError(msg)
    return tuple(values)


def check_positive(name: str, value: float) -> float:
    """Raise unless value > 0 (a gain's rule)."""
    if not value > 0.0:
        msg = f"parameter '{name}' = {value} breaks the rule {name} > 0"
        raise ParameterError(msg)
    return value


def check_in_open_unit_interval(name: str, value: float) -> float:
    """Raise unless 0 < value < 1 (the exponents r_i of the finite-time laws)."""
    if not 0.0 < value < 1.0:
        msg = f"parameter '{name}' = {value} breaks the rule 0 < {name} < 1"
        raise ParameterError(msg)
    return value


def choose(name: str, value: str, table: Mapping[str, T]) -> T:
    """``table[value]`` for a parameter that names one entry of a registry (a law's ``method``, ...);
    ParameterError naming the parameter and the known names otherwise."""
    try:
        return table[value]
    except KeyError:
        msg = f"parameter '{name}' = {value!r} breaks the rule {name} in {tuple(table)}"
        raise ParameterError(msg) from None


#: Where a node reads the vehicle's state: the plant's truth (``odom``), an estimate (``odometry/filtered``
#: of the estimator node) or a stack's own estimator.
ODOMETRY_TOPIC_PARAMETER = ParameterSpec(
    "odometry_topic", "odom", "topic of the vehicle state this node reads: 'odom' (the plant's truth), "
    "'odometry/filtered' (the estimator's) or a stack's own estimate (nav_msgs/Odometry)")

#: Command arbitration (docs/FAULTS.md, "Command arbitration"; :mod:`marine_msgs_py.arbitration`): the one node
#: whose messages each command input takes (the launcher names the scenario's writer of the topic), and the
#: sources that override it while they publish.
ARBITRATION_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("command_sources", ("",), "command inputs and the node each takes its messages from, 'topic=node' "
                  "(a relative node name is in this node's namespace); messages of any other publisher are refused "
                  "(diagnostics ERROR naming it); none (empty strings): every publisher is accepted"),
    ParameterSpec("priority_sources", ("",), "'topic=node' of nodes that take a command input over from its "
                  "command source while they publish (several for one topic: the first highest)"),
    ParameterSpec("priority_timeout", 0.5, "wall seconds after a priority source's last message before the "
                  "command source has the input again", 1e-3, 60.0),
)

#: The parameters every synchronised node has (time mode, watchdog, QoS depth, diagnostics cadence).
SYNC_NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    MODE_PARAMETER,
    ODOMETRY_TOPIC_PARAMETER,
    INPUT_TIMEOUT_PARAMETER,
    MAX_STAMP_LEAD_PARAMETER,
    ParameterSpec("max_input_age", 0.2,
                  "real-time: sim seconds a complete input set may lag the node's clock before it is dropped as stale",
                  1e-3, 60.0),
    *QOS_PARAMETERS,
    *FRAME_PARAMETERS,
    START_PEERS_PARAMETER,
    DIAGNOSTICS_PERIOD_PARAMETER,
    *ARBITRATION_PARAMETERS,
)

#: The time-protocol parameters of every plant node (lock-step gate and timeouts, real-time fail-safe).
LOCKSTEP_PLANT_PARAMETERS: tuple[ParameterSpec, ...] = (
    MODE_PARAMETER,
    ParameterSpec("command_timeout", 0.5, "real-time: wall seconds without a valid command, or sim seconds the held "
                  "command's stamp may lag the plant's clock, before fail-safe", 1e-3, 60.0),
    ParameterSpec("lockstep_timeout", 20.0,
                  "lock-step: wall seconds waiting for one command before aborting (0: never)", 0.0, 3600.0),
    ParameterSpec("start_after_nodes", ("",),
                  "names of the nodes whose readiness (diagnostics status <node>/start) the first step waits for: "
                  "lock-step, step 0 (none, empty strings: the subscriber counts below); real-time, at most "
                  "realtime_start_timeout (the launcher names the recorder; none: no wait)"),
    ParameterSpec("realtime_start_timeout", 10.0,
                  "real-time: wall seconds the first step waits for start_after_nodes and the plant's own endpoints "
                  "before it starts anyway (WARN: a recorder may miss the first steps)", 0.0, 3600.0),
    ParameterSpec("min_subscribers", 1, "lock-step without start_after_nodes: odom subscriptions DDS must have "
                  "matched before step 0", 0, 100),
    ParameterSpec("min_subscribers_per_output", 0,
                  "lock-step without start_after_nodes: matched subscriptions every other output needs before step 0",
                  0, 100),
    *QOS_PARAMETERS,
    *FRAME_PARAMETERS,
    DIAGNOSTICS_PERIOD_PARAMETER,
    *ARBITRATION_PARAMETERS,
)
