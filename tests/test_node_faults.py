"""Every node against bad parameters and bad input (docs/CONVENTIONS.md, "Rejected input and safe
reactions"; docs/FAULTS.md), per node: the generic nodes (``PlantNode``, ``ComponentNode``) of the XAUV and
of the seed 004 vehicle, each in its own rclpy Context, callbacks called through the real subscriptions,
nothing spins:

* parameters: every ranged parameter of every node refused below its minimum, every parameter refused
  with a value of the wrong type, each with a message naming the parameter, its value and the rule;
  an unknown key is reported; invalid values end a started node with exit code 2;
* inputs: a catalogue of bad messages per input type (NaN/Inf, wrong sizes, unknown joints, wrong
  or empty frame_id, repeated / backward / future stamps, zero and non-unit quaternions, covariances
  that are not symmetric positive semidefinite) fed to every subscription of every node: each one is
  rejected and counted, nothing is published, and the node's state is the one of a twin that only
  saw the valid messages (bit for bit);
* an unexpected exception in a core is counted and the node keeps running;
* the real-time watchdog: a silent input makes the controller and the allocator publish their safe
  output.
"""

from __future__ import annotations

import copy
import functools
import math
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from geometry_msgs.msg import AccelStamped, TwistStamped, Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from nav_msgs.msg import Path as PathMsg
from rclpy.context import Context
from rclpy.parameter import Parameter
from rclpy.serialization import serialize_message
from sensor_msgs.msg import JointState

from marine_bags.recorder_node import RecorderNode
from marine_msgs_py.channels import wrench_message_from_5
from marine_msgs_py.component_node import ComponentNode
from marine_msgs_py.conversions import (
    joint_state_from_values,
    ns_from_time,
    odometry_from_state5,
    reference_messages_from_ned,
    time_from_ns,
    twist_stamped_from_frd,
    vector3_stamped_from_values,
    wrench_stamped_from_frd,
)
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.node_base import published_message
from marine_msgs_py.topics import (
    ACTUATORS_APPLIED,
    ACTUATORS_COMMAND,
    DISTURBANCE_ESTIMATE,
    DISTURBANCE_KINEMATIC_ESTIMATE,
    GUIDANCE_COMMAND,
    GUIDANCE_COMMAND_RATE,
    GUIDANCE_PATH,
    ODOM,
    REFERENCE,
    REFERENCE_ACCELERATION,
    WRENCH_APPLIED,
    WRENCH_COMMAND,
)
from marine_tools.scenario import load_scenario
from plant_sim_node.plant_node import PlantNode

pytestmark = pytest.mark.ros

DT = 20_000_000
NAMES = ("fin1", "fin2", "fin3", "fin4", "propeller")
STATE = (1.4, 10.0, 10.0, 0.01, -0.02, 1.0, 0.01, -0.01, 0.005, -0.01)


def _section(scenario: str, section: str) -> dict[str, Any]:
    return {k: v for k, v in load_scenario(scenario).parameters(section).items() if k != "use_sim_time"}


def xauv(section: str) -> dict[str, Any]:
    return _section("xauv_case2", section)


def rov5(section: str) -> dict[str, Any]:
    return _section("rov5_ndob", section)


def plant_node(vehicle: str) -> Callable[..., Any]:
    """The generic plant node of ``vehicle`` (called with ``context`` and ``parameter_overrides``)."""
    return functools.partial(PlantNode, "plant", vehicle=vehicle)


def role_node(role: str, vehicle: str, **defaults: Any) -> Callable[..., Any]:
    """The generic node of ``role`` for ``vehicle``; ``defaults``: an alias's (the stand-in's method)."""
    return functools.partial(ComponentNode, role, vehicle=vehicle, defaults=defaults or None)


XAUV_PLANT = plant_node("xauv")
XAUV_CONTROLLER = role_node("controller", "xauv")
XAUV_ALLOCATOR = role_node("allocator", "xauv")
ROV5_PLANT = plant_node("rov5")

#: (id, node factory, scenario section parameters) of every node of the XAUV and the seed 004 vehicle.
NODES: list[tuple[str, Any, Callable[[], dict[str, Any]]]] = [
    ("xauv_plant", XAUV_PLANT, lambda: xauv("plant")),
    ("xauv_guidance", role_node("guidance", "xauv"), lambda: xauv("guidance")),
    ("xauv_observer", role_node("observer", "xauv"), lambda: xauv("observer")),
    ("xauv_controller", XAUV_CONTROLLER, lambda: xauv("controller")),
    ("xauv_allocator", XAUV_ALLOCATOR, lambda: xauv("allocator")),
    ("xauv_allocator_pinv", XAUV_ALLOCATOR, lambda: {**xauv("allocator"), "method": "pseudo_inverse"}),
    ("standin", role_node("controller", "xauv", method="standin"), dict),
    ("rov5_plant", ROV5_PLANT, lambda: rov5("plant")),
    ("rov5_reference", role_node("reference", "rov5"), lambda: rov5("guidance")),
    ("rov5_ndo", role_node("observer", "rov5"), lambda: rov5("observer")),
    ("rov5_controller", role_node("controller", "rov5"), lambda: rov5("controller")),
]
SYNC_NODES = [n for n in NODES if n[0] not in ("xauv_plant", "rov5_plant", "rov5_ndo")]


def make(cls: Any, context: Context, params: dict[str, Any]) -> Any:
    return cls(context=context, parameter_overrides=[
        Parameter(k, value=list(v) if isinstance(v, tuple) else v) for k, v in params.items()])


def capture_all(node: Any) -> list[Any]:
    """Every message the node publishes on any output (diagnostics excepted)."""
    sent: list[Any] = []
    for pub in node.publishers:
        if pub.topic_name.endswith("/diagnostics") or pub.topic_name.endswith("/rosout"):
            continue
        pub.publish = lambda msg, _pub=pub: sent.append((_pub.topic_name, published_message(_pub, msg)))
    return sent


def callbacks(node: Any) -> dict[str, Callable[[Any], None]]:
    """Topic (relative name) -> the subscription's callback, as DDS would call it (serialized
    bytes for a raw subscription, so its decoder runs too)."""
    def as_dds(sub: Any) -> Callable[[Any], None]:
        return (lambda msg: sub.callback(serialize_message(msg))) if sub.raw else sub.callback
    return {sub.topic_name.lstrip("/"): as_dds(sub) for sub in node.subscriptions}


# --- parameters ---------------------------------------------------------------------------------

def _below(spec: Any) -> Any:
    if isinstance(spec.default, int) and not isinstance(spec.default, bool):
        return int(spec.minimum) - 1
    return spec.minimum - max(1e-3, 1e-3 * abs(spec.minimum))


@pytest.mark.parametrize(("name", "cls", "params"), NODES, ids=[n[0] for n in NODES])
def test_every_parameter_is_type_and_range_checked(context, name, cls, params):
    base = params()
    node = make(cls, context, base)
    specs = list(node._specs)
    node.destroy_node()
    checked = 0
    for spec in specs:
        cases = [("a string" if not isinstance(spec.default, str) else 1.5, "must be")]
        if spec.minimum is not None and isinstance(spec.default, (int, float)) and not isinstance(spec.default, bool):
            cases.append((_below(spec), f">= {spec.minimum}"))
        for value, rule in cases:
            with pytest.raises(ParameterError) as info:
                make(cls, context, {**base, spec.name: value})
            text = str(info.value)
            assert f"'{spec.name}'" in text and repr(value) in text and (rule in text or "rule" in text), text
            checked += 1
    assert checked >= len(specs)


@pytest.mark.parametrize(("name", "cls", "params"), NODES, ids=[n[0] for n in NODES])
def test_unknown_parameter_is_reported(context, name, cls, params):
    node = make(cls, context, {**params(), "no_such_gain": 1.0})
    try:
        assert node.health.flags["unknown_parameters"] == "no_such_gain"
        assert ("unknown_parameters", "no_such_gain") in node.health.key_values()
    finally:
        node.destroy_node()


def test_recorder_checks_and_reports_parameters(context, tmp_path):
    with pytest.raises(ParameterError, match=r"'chunk_size' = 10 must be >= "):
        make(RecorderNode, context, {"output_dir": str(tmp_path / "a"), "chunk_size": 10})
    node = make(RecorderNode, context, {"output_dir": str(tmp_path / "b"), "bogus": 1})
    try:
        assert node.health.flags["unknown_parameters"] == "bogus"
    finally:
        node.destroy_node()


@pytest.mark.parametrize(("executable", "param", "value", "rule"), [
    ("xauv_controller", "input_timeout", "-1.0", ">= 0.001"),
    ("xauv_plant", "mode", "fast", "'lockstep' or 'realtime'"),
    ("rov5_ndo", "qos_depth", "0", ">= 1"),
])
def test_invalid_parameter_exits_2_naming_it(executable, param, value, rule):
    exe = Path(sys.executable).parent / executable
    proc = subprocess.run([str(exe), "--ros-args", "-p", f"{param}:={value}"], capture_output=True, text=True,
                          timeout=30)
    assert proc.returncode == 2
    out = proc.stdout + proc.stderr
    assert f"'{param}'" in out and value in out and rule in out, out


# --- inputs: the catalogue of bad messages ---------------------------------------------------------

def valid_messages(stamp: int) -> dict[str, Any]:
    """A valid message of every input topic at ``stamp`` (values change with the stamp)."""
    k = stamp / DT
    state = (STATE[0] + 0.03 * k, *STATE[1:5], STATE[5] + 0.01 * k, *STATE[6:])
    ref, acc = reference_messages_from_ned(stamp, (1.5 + 0.03 * k, 10.0, 10.0, 0.0, 0.0),
                                           (1.5, 0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0, 0.0))
    return {
        ODOM: odometry_from_state5(stamp, state),
        ACTUATORS_APPLIED: joint_state_from_values(stamp, NAMES, positions=(0.01, -0.01, 0.0, 0.0, 0.0),
                                                   efforts=(0.0, 0.0, 0.0, 0.0, 3.0)),
        DISTURBANCE_KINEMATIC_ESTIMATE: vector3_stamped_from_values(stamp, (1e-3, -1e-3, 0.0)),
        GUIDANCE_COMMAND: twist_stamped_from_frd(stamp, (1.5, 0.0, 0.0), (0.0, 0.01, -0.01)),
        GUIDANCE_COMMAND_RATE: twist_stamped_from_frd(stamp, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
        DISTURBANCE_ESTIMATE: wrench_stamped_from_frd(stamp, (0.1, 0.0, 0.0), (0.0, 0.01, -0.01)),
        WRENCH_COMMAND: wrench_stamped_from_frd(stamp, (3.0, 0.0, 0.0), (0.0, 0.5, -0.5)),
        REFERENCE: ref,
        REFERENCE_ACCELERATION: acc,
    }


def _set(path: str, value: Any) -> Callable[[Any], None]:
    def mutate(msg: Any) -> None:
        *parents, leaf = path.split(".")
        target = msg
        for p in parents:
            target = getattr(target, p)
        setattr(target, leaf, value)
    return mutate


def _covariance(field: str, kind: str) -> Callable[[Any], None]:
    def mutate(msg: Any) -> None:
        cov = getattr(msg, field).covariance
        if kind == "asymmetric":
            cov[1] = 0.5
        elif kind == "negative":
            cov[0] = -1.0
        else:
            cov[0] = float("nan")
    return mutate


def _quaternion(w: float, x: float, y: float, z: float) -> Callable[[Any], None]:
    def mutate(msg: Any) -> None:
        o = msg.pose.pose.orientation
        o.w, o.x, o.y, o.z = w, x, y, z
    return mutate


NAN, INF = float("nan"), float("inf")
ODOMETRY_FAULTS: dict[str, Callable[[Any], None]] = {
    "default_constructed": lambda m: m.__init__(header=m.header),
    "nan_position": _set("pose.pose.position.x", NAN),
    "inf_twist": _set("twist.twist.linear.x", INF),
    "nan_angular": _set("twist.twist.angular.z", NAN),
    "wrong_frame": _set("header.frame_id", "odom"),
    "empty_frame": _set("header.frame_id", ""),
    "wrong_child_frame": _set("child_frame_id", "base_footprint"),
    "zero_quaternion": _quaternion(0.0, 0.0, 0.0, 0.0),
    "non_unit_quaternion": _quaternion(2.0, 0.0, 0.0, 0.0),
    "nan_quaternion": _quaternion(NAN, 0.0, 0.0, 0.0),
    "pose_covariance_asymmetric": _covariance("pose", "asymmetric"),
    "pose_covariance_negative": _covariance("pose", "negative"),
    "twist_covariance_asymmetric": _covariance("twist", "asymmetric"),
    "twist_covariance_nan": _covariance("twist", "nan"),
}
VECTOR_FAULTS = {  # WrenchStamped, TwistStamped, Vector3Stamped, AccelStamped
    WrenchStamped: {"nan": _set("wrench.force.x", NAN), "inf": _set("wrench.torque.z", -INF),
                    "wrong_frame": _set("header.frame_id", "map"), "empty_frame": _set("header.frame_id", "")},
    TwistStamped: {"nan": _set("twist.linear.x", NAN), "inf": _set("twist.angular.y", INF),
                   "wrong_frame": _set("header.frame_id", "map"), "empty_frame": _set("header.frame_id", "")},
    Vector3Stamped: {"nan": _set("vector.x", NAN), "inf": _set("vector.y", INF),
                     "wrong_frame": _set("header.frame_id", "map"), "empty_frame": _set("header.frame_id", "")},
    AccelStamped: {"nan": _set("accel.linear.x", NAN), "inf": _set("accel.angular.z", INF),
                   "wrong_frame": _set("header.frame_id", "base_link"), "empty_frame": _set("header.frame_id", "")},
}
JOINT_FAULTS: dict[str, Callable[[Any], None]] = {
    "unknown_joint": lambda m: m.name.__setitem__(0, "fin9"),
    "duplicate_joint": lambda m: m.name.__setitem__(1, "fin1"),
    "short_position": lambda m: setattr(m, "position", list(m.position)[:3]),
    "long_effort": lambda m: setattr(m, "effort", [*m.effort, 0.0]),
    "nan_position": lambda m: m.position.__setitem__(0, NAN),
    "inf_effort": lambda m: m.effort.__setitem__(4, INF),
    "empty": lambda m: m.__init__(header=m.header),
    "names_only": lambda m: (setattr(m, "position", []), setattr(m, "effort", [])),
}


def faults_for(msg: Any) -> dict[str, Callable[[Any], None]]:
    if isinstance(msg, Odometry):
        return ODOMETRY_FAULTS
    if isinstance(msg, JointState):
        return JOINT_FAULTS
    return VECTOR_FAULTS[type(msg)]


STAMP_FAULTS = ("repeated", "backwards", "future")
#: What the fault tests fed, for docs/FAULTS.md (kind -> count), filled as the tests run.
FED: dict[str, int] = {}


def feed_set(node: Any, stamp: int, order: list[str] | None = None) -> None:
    subs = callbacks(node)
    messages = valid_messages(stamp)
    for topic in order or [t for t in subs if t in messages]:
        subs[topic](messages[topic])


@pytest.mark.parametrize(("name", "cls", "params"), SYNC_NODES, ids=[n[0] for n in SYNC_NODES])
def test_bad_inputs_rejected_counted_state_kept(context, name, cls, params):
    p = params()
    node, twin = make(cls, context, p), make(cls, context, p)
    try:
        sent, twin_sent = capture_all(node), capture_all(twin)
        inputs = [t for t in callbacks(node) if t in valid_messages(0)]
        feed_set(node, 5 * DT), feed_set(twin, 5 * DT)
        assert sent and len(sent) == len(twin_sent)
        published = len(sent)
        subs = callbacks(node)
        expected = dict(node.health.rejected)
        for topic in inputs:
            good = valid_messages(6 * DT)[topic]
            cases = {f"{type(good).__name__}:{k}": f for k, f in faults_for(good).items()}
            for stamp_fault in STAMP_FAULTS:
                cases[f"stamp:{stamp_fault}"] = stamp_fault
            for kind, fault in cases.items():
                if isinstance(fault, str):
                    stamp = {"repeated": 5 * DT, "backwards": 4 * DT, "future": 6 * DT + 100 * 10**9}[fault]
                    bad = valid_messages(stamp)[topic]
                else:
                    bad = copy.deepcopy(good)
                    fault(bad)
                subs[topic](bad)
                expected[topic] = expected.get(topic, 0) + 1
                assert dict(node.health.rejected) == expected, (topic, kind, node.health.last_reason)
                FED[kind] = FED.get(kind, 0) + 1
        assert len(sent) == published                      # nothing answered a rejected message
        assert node.callback_exceptions == 0 and "core_exceptions" not in node.health.flags
        for stamp in (6 * DT, 7 * DT):                      # the state is the twin's, bit for bit
            feed_set(node, stamp), feed_set(twin, stamp)
        assert [(t, m) for t, m in sent[published:]] == twin_sent[published:]
        for _, msg in sent:
            assert _all_finite(msg)
        diag = [v for k, v in node.health.key_values() if k.startswith("rejected/")]
        assert sum(int(v) for v in diag) == node.health.total_rejected > 0
    finally:
        node.destroy_node()
        twin.destroy_node()


@pytest.mark.parametrize(("name", "cls", "params"), SYNC_NODES, ids=[n[0] for n in SYNC_NODES])
def test_a_lockstep_stamp_beyond_three_periods_cannot_stall_the_node(context, name, cls, params):
    """Two steps give the period; a whole input set stamped 4 periods ahead is refused (it would complete a step the
    plant has not reached and make the next real steps stale), and the next real steps are answered."""
    node = make(cls, context, params())
    try:
        sent = capture_all(node)
        feed_set(node, 5 * DT)
        feed_set(node, 6 * DT)
        answered = len(sent)
        rejected = node.health.total_rejected
        feed_set(node, 10 * DT)                               # 4 periods ahead of the last step
        assert len(sent) == answered and node.health.total_rejected > rejected
        assert "lies in the future" in node.health.last_reason
        feed_set(node, 7 * DT)
        assert len(sent) > answered and node.last_step_ns == 7 * DT
    finally:
        node.destroy_node()


def _all_finite(msg: Any) -> bool:
    """Every float of a message (recursively) is finite."""
    if isinstance(msg, float):
        return math.isfinite(msg)
    if hasattr(msg, "get_fields_and_field_types"):
        return all(_all_finite(getattr(msg, f)) for f in msg.get_fields_and_field_types())
    if isinstance(msg, (list, tuple)) or hasattr(msg, "__array__"):
        return all(_all_finite(float(x)) if isinstance(x, (int, float)) or hasattr(x, "dtype") else _all_finite(x)
                   for x in msg)
    return True


def test_guidance_path_garbage_rejected(context):
    node = make(role_node("guidance", "xauv"), context, xauv("guidance"))
    try:
        on_path = callbacks(node)[GUIDANCE_PATH]
        path = PathMsg()
        path.header.frame_id = ""
        on_path(path)
        path.header.frame_id = "map"
        on_path(path)          # the parametric reference takes no path
        assert node.health.rejected["guidance/path"] == 2
    finally:
        node.destroy_node()


def test_ndo_node_bad_inputs(context):
    node = make(role_node("observer", "rov5"), context, rov5("observer"))
    try:
        subs = callbacks(node)
        sent = capture_all(node)
        subs[ODOM](odometry_from_state5(0, STATE))
        assert len(sent) == 1
        n = 0
        for kind, fault in ODOMETRY_FAULTS.items():
            bad = odometry_from_state5(DT, STATE)
            fault(bad)
            subs[ODOM](bad)
            n += 1
            FED[f"Odometry:{kind}"] = FED.get(f"Odometry:{kind}", 0) + 1
        for kind, fault in VECTOR_FAULTS[WrenchStamped].items():
            bad = wrench_message_from_5(0, (1.0, 0.0, 0.0, 0.0, 0.0))
            fault(bad)
            subs[WRENCH_APPLIED](bad)
            FED[f"WrenchStamped:{kind}"] = FED.get(f"WrenchStamped:{kind}", 0) + 1
        subs[ODOM](odometry_from_state5(0, STATE))        # repeated stamp
        assert node.health.rejected[ODOM] == n + 1
        assert node.health.rejected[WRENCH_APPLIED] == len(VECTOR_FAULTS[WrenchStamped])
        assert len(sent) == 1 and node.callback_exceptions == 0
    finally:
        node.destroy_node()


@pytest.mark.parametrize("vehicle", ["xauv", "rov5"])
def test_plant_bad_commands(context, vehicle):
    xauv_plant = vehicle == "xauv"
    node = make(plant_node(vehicle), context, xauv("plant") if xauv_plant else rov5("plant"))
    try:
        node._publish_and_await()
        good = (joint_state_from_values(0, NAMES, positions=(0.0,) * 5, efforts=(0.0,) * 4 + (3.0,))
                if xauv_plant else wrench_message_from_5(0, (1.0, 0.0, 0.0, 0.0, 0.0)))
        subs = callbacks(node)
        topic = ACTUATORS_COMMAND if xauv_plant else WRENCH_COMMAND
        cases = dict(faults_for(good))
        for fault in cases.values():
            bad = copy.deepcopy(good)
            fault(bad)
            subs[topic](bad)
        for stamp in (DT, 10**15):                        # future stamps: not the awaited step
            bad = copy.deepcopy(good)
            bad.header.stamp = time_from_ns(stamp)
            subs[topic](bad)
        assert node.health.rejected[topic] == len(cases) + 2
        assert node.sim_time_ns == 0 and node.callback_exceptions == 0
        subs[topic](good)                                 # the awaited command steps the plant
        assert node.sim_time_ns > 0
    finally:
        node.destroy_node()


# --- exceptions and the real-time watchdog ----------------------------------------------------------

def test_unexpected_core_exception_is_counted_and_the_node_runs_on(context):
    node = make(XAUV_CONTROLLER, context, xauv("controller"))
    try:
        sent = capture_all(node)
        feed_set(node, 5 * DT)
        law = node.component.law
        real_step = law.step

        def broken(*args: Any, **kwargs: Any) -> Any:
            raise ZeroDivisionError("injected")
        law.step = broken
        feed_set(node, 6 * DT)
        assert node.health.flags["core_exceptions"] == "1" and len(sent) == 1
        law.step = real_step
        feed_set(node, 7 * DT)
        assert len(sent) == 2 and ns_from_time(sent[-1][1].header.stamp) == 7 * DT
    finally:
        node.destroy_node()


def test_exception_in_any_callback_is_counted(context):
    node = make(ROV5_PLANT, context, rov5("plant"))
    try:
        node._publish_and_await()
        node.parse_command = lambda msg: 1 / 0
        callbacks(node)[WRENCH_COMMAND](wrench_message_from_5(0, (0.0,) * 5))
        assert node.callback_exceptions == 1 and node.health.flags["callback_exceptions"] == "1"
    finally:
        node.destroy_node()


@pytest.mark.parametrize(("cls", "section", "silent", "check"), [
    (XAUV_CONTROLLER, "controller", GUIDANCE_COMMAND,
     lambda m: (m.wrench.force.x, m.wrench.torque.y, m.wrench.torque.z) == (0.0, 0.0, 0.0)),
    (XAUV_ALLOCATOR, "allocator", WRENCH_COMMAND,
     lambda m: list(m.position) == [0.0] * 5 and list(m.effort) == [0.0] * 5),
], ids=["controller", "allocator"])
def test_realtime_watchdog_publishes_the_safe_output(context, cls, section, silent, check):
    # sim time as in the scenarios (no /clock here: the stamps' age is not judged)
    node = make(cls, context, {**xauv(section), "mode": "realtime", "input_timeout": 0.05, "use_sim_time": True})
    try:
        sent = capture_all(node)
        feed_set(node, 5 * DT)
        assert len(sent) == 1
        others = [t for t in callbacks(node) if t in valid_messages(0) and t != silent]
        feed_set(node, 6 * DT, others)                     # ``silent`` stops
        assert len(sent) == 1
        node.check_inputs()                                # still fresh: nothing
        assert len(sent) == 1 and not node.stale_inputs
        for name in node.last_input_wall:
            node.last_input_wall[name] -= 1.0              # as if one wall second had passed
        feed_set(node, 7 * DT, others)
        node.check_inputs()
        assert len(sent) == 2 and check(sent[-1][1]) and ns_from_time(sent[-1][1].header.stamp) == 7 * DT
        assert node.health.flags["stale_inputs"] and node.safe_outputs == 1
        node.check_inputs()                                # no newer stamp: nothing more
        assert len(sent) == 2
    finally:
        node.destroy_node()


@pytest.mark.parametrize(("name", "cls", "params"), [
    ("xauv_controller", XAUV_CONTROLLER, lambda: {**xauv("controller"), "mode": "realtime"}),
    ("xauv_plant", XAUV_PLANT, lambda: {**xauv("plant"), "mode": "realtime"}),
    ("xauv_plant_lockstep", XAUV_PLANT, lambda: xauv("plant")),
], ids=["xauv_controller", "xauv_plant", "xauv_plant_lockstep"])
def test_watchdog_timers_run_on_wall_time_even_with_sim_time(context, name, cls, params):
    """With use_sim_time the node clock stops when the plant stops: the watchdogs must not."""
    from rclpy.clock import ClockType
    node = make(cls, context, {**params(), "use_sim_time": True})
    try:
        assert node.timers, name
        assert all(t.clock.clock_type == ClockType.STEADY_TIME for t in node.timers), name
    finally:
        node.destroy_node()
