"""Node-level regression replay: feed a node its recorded inputs, compare its outputs with the bag.

``marine-replay BAG --node NAME`` builds the node ``NAME`` (``plant``, ``guidance``, ``observer``,
``controller``, ``allocator``) of the scenario the bag was recorded from (the recorder stores the
merged scenario YAML as ``custom_data['marine.scenario']``), with the parameters of the section
named like the node, in its own :class:`rclpy.Context`.  No DDS traffic is used: every publisher's
``publish`` is replaced by a capture, and the recorded inputs (the bag's messages on the node's
subscribed topics) are handed to the subscription callbacks directly, in stamp order (ties in the
order they were published, the DDS source timestamp; an input that comes a fixed latency after its stamp, a
position fix, at stamp + latency).  A plant is started without waiting for
other nodes or subscribers (``start_after_nodes`` none, ``min_subscribers: 0``) and then stepped by
the recorded commands.

Each captured output is compared, as it is published, with the recorded message of the same topic
and stamp (``/clock``: its ``clock``; ``diagnostics``: only this node's statuses).  Field values are
compared bit for bit by default (floats by their IEEE-754 bits: NaN equals NaN, -0.0 differs from
0.0); ``--tolerance T`` accepts floats with ``|actual - expected| <= T * max(1, |expected|)``.
Raw CDR bytes are never compared: rclpy leaves padding bytes uninitialised (docs/BAGS.md), and a
node's ``serialized=True`` bytes are deserialized like its messages before the comparison.

A divergence is a field that differs, a recorded output the node did not reproduce, or an output
the bag does not have (except on ``diagnostics``, which is volatile and may lose samples, and after
the last recorded stamp of a topic, which the recorder may not have received before it stopped).
The earliest one is reported with topic, stamp, field path, expected and actual value, and, for a
float, how many doubles apart they are (ULP).  A failed replay also lists the largest ULP distance per
field and reads the first divergence: at most :data:`DRIFT_ULP` ULP is float-rounding drift (another
numpy, scipy, libm or compiler, grown by the closed loop afterwards), anything else a behaviour change.
A bag records the versions of Python, numpy, scipy, Pinocchio and rclpy (``marine.versions``); the report
names those that differ from this machine's before the comparison's outcome.

``--param gain=1.01`` overrides one parameter of the node (repeatable; the value is YAML), so a
changed gain shows up as a divergence.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from marine_bags import BagReader
from marine_msgs_py.errors import MarineError, ParameterError
from marine_msgs_py.registry import resolve
from marine_tools.message_compare import compare_messages, float_differences
from marine_tools.scenario import Scenario, scenario_of_bag

__all__ = [
    "Divergence", "ReplayError", "ReplayResult", "node_factory", "nodes_to_replay", "parse_param", "replay_node",
    "replayable_nodes",
]

#: Parameters a replayed plant always gets: lock-step, started at once, never timing out.
PLANT_REPLAY_OVERRIDES: dict[str, Any] = {
    "mode": "lockstep", "start_after_nodes": [""], "min_subscribers": 0, "min_subscribers_per_output": 0,
    "lockstep_timeout": 0.0,
}

#: Outputs whose samples may be missing from a bag (volatile QoS): extra replayed ones are not divergences.
LOSSY_TOPICS = frozenset({"/diagnostics"})
DIAGNOSTICS_TOPIC = "/diagnostics"
#: A first divergence at most this many ULP apart reads as float-rounding drift, not a behaviour change.
DRIFT_ULP = 64
CLOCK_TOPIC = "/clock"


class ReplayError(MarineError):
    """A bag or node that cannot be replayed (no scenario, unknown node, invalid parameter)."""


@dataclass(frozen=True)
class Divergence:
    """Where the replayed output first differs from the recorded one."""

    topic: str
    stamp_ns: int
    field: str            # dotted field path, '' for a missing / extra message
    expected: Any
    actual: Any
    kind: str = "value"   # 'value', 'missing' (recorded, not reproduced), 'extra' (reproduced, not recorded)
    ulp: int | None = None   # a 'value' divergence of a float: how many doubles apart (None: not a float)

    def describe(self) -> str:
        t = f"{self.stamp_ns / 1e9:.9f} s"
        if self.kind == "missing":
            return f"{self.topic} @ {t}: recorded output not reproduced"
        if self.kind == "extra":
            return f"{self.topic} @ {t}: output not in the bag"
        apart = f" ({self.ulp} ULP apart)" if self.ulp is not None else ""
        return f"{self.topic} @ {t}: field '{self.field}' expected {self.expected!r}, got {self.actual!r}{apart}"


@dataclass(frozen=True)
class ReplayResult:
    """Outcome of one node replay (nothing accumulates across calls: one result per replay)."""

    bag: Path
    node: str
    executable: str
    inputs_fed: int
    compared: Mapping[str, int]        # topic -> outputs compared with a recorded message
    mismatched: int                    # outputs that differ in a field
    missing: int                       # recorded outputs not reproduced
    extra: int                         # reproduced outputs the bag does not have (lossy topics excluded)
    unrecorded_tail: int               # outputs after a topic's last recorded stamp (not divergences)
    first: Divergence | None
    wall_time: float
    rejected: int = 0                  # inputs the node rejected during the replay
    last_rejection: str = ""
    #: topic.field -> the largest ULP distance of its mismatches (None: a mismatch that is not a float's)
    max_ulp: Mapping[str, int | None] = field(default_factory=dict)
    #: the versions the bag was recorded with where they differ from this machine's ('' : the same, or unknown)
    versions: str = ""

    @property
    def ok(self) -> bool:
        return self.first is None

    @property
    def messages(self) -> int:
        """Messages handled: inputs fed plus outputs compared."""
        return self.inputs_fed + sum(self.compared.values())

    def summary(self) -> str:
        outputs = ", ".join(f"{t} {n}" for t, n in sorted(self.compared.items())) or "none"
        head = (f"{self.node} ({self.executable}) on {self.bag}: {self.inputs_fed} inputs fed, "
                f"outputs compared: {outputs}; {self.wall_time:.2f} s")
        if self.versions:
            head += f"\n  {self.versions}"
        if self.ok:
            tail = f" ({self.unrecorded_tail} after the bag's end)" if self.unrecorded_tail else ""
            return f"PASS {head}{tail}"
        rejected = f"; the node rejected {self.rejected} inputs (last: {self.last_rejection})" if self.rejected else ""
        return (f"FAIL {head}\n  {self.mismatched} mismatched, {self.missing} missing, {self.extra} extra; "
                f"first divergence: {self.first.describe() if self.first else ''}{rejected}{self._drift()}")

    def _drift(self) -> str:
        """The largest ULP distances and what the first divergence reads as (module docstring)."""
        if not self.max_ulp:
            return ""
        worst = sorted(self.max_ulp.items(), key=lambda kv: -1 if kv[1] is None else -kv[1])[:5]
        cells = ", ".join(f"{k} {'not a float' if v is None else f'{v} ULP'}" for k, v in worst)
        first = self.first
        if first is not None and first.ulp is not None and first.ulp <= DRIFT_ULP:
            verdict = (f"the first divergence is {first.ulp} ULP: float-rounding drift (another numpy, scipy, "
                       "libm or compiler?), grown by the closed loop")
        else:
            verdict = "the first divergence is not a rounding: a behaviour change"
        return f"\n  largest ULP distance per field: {cells}; {verdict}"


# --- scenario and node -------------------------------------------------------------------------
def replayable_nodes(scenario: Scenario) -> dict[str, str]:
    """``{node name: package/executable}`` of the scenario's nodes (the recorder excepted)."""
    return {section: exe for section, (exe, _, _) in scenario.nodes.items()}


def node_factory(scenario: Scenario, node: str) -> tuple[str, Callable[..., Any], bool]:
    """``(package/executable, factory(**node kwargs), is_plant)`` of the node named ``node`` in ``scenario``."""
    nodes = scenario.nodes
    if node not in nodes:
        msg = (f"scenario '{scenario.name}' has no replayable node '{node}' (its nodes: {sorted(nodes)}; "
               f"executables: {list(scenario.executables)})")
        raise ReplayError(msg)
    exe, role, defaults = nodes[node]
    target = "plant_sim_node.plant_node:PlantNode" if role.role == "plant" else \
        "marine_msgs_py.component_node:ComponentNode"
    cls = resolve(target)
    return exe, functools.partial(cls, role.role, vehicle=scenario.vehicle, defaults=defaults), role.role == "plant"


def _parameters(scenario: Scenario, node: str, is_plant: bool, params: Mapping[str, Any] | None) -> list[Any]:
    from rclpy.parameter import Parameter

    values = scenario.parameters(node)
    if is_plant:
        values.update(PLANT_REPLAY_OVERRIDES)
    values.update(params or {})
    out = []
    for name, value in values.items():
        try:
            out.append(Parameter(name, value=value))
        except (TypeError, ValueError) as exc:
            msg = f"parameter '{name}' = {value!r} of node '{node}': {exc}"
            raise ReplayError(msg) from None
    return out


def _replay_target(reader: BagReader, node: str) -> tuple[Scenario, str, dict[str, Any]]:
    """(scenario, section, node keywords) of ``node`` in the bag: a fleet bag's node is ``<namespace>/<section>``,
    built under its namespace with its member's remap rules (docs/FLEETS.md)."""
    from marine_tools.fleet import fleet_of_bag

    try:
        fleet = fleet_of_bag(reader)
        if fleet is None:
            return scenario_of_bag(reader), node, {}
        namespace, _, section = node.rpartition("/")
        member = fleet.member(namespace)
    except ParameterError as exc:
        raise ReplayError(str(exc)) from None
    rules = [arg for source, target in member.remaps for arg in ("-r", f"{source}:={target}")]
    return member.scenario, section, {"namespace": namespace, "cli_args": ["--ros-args", *rules] if rules else None}


# --- messages ------------------------------------------------------------------------------------
def _stamp(topic: str, msg: Any) -> int | None:
    t = msg.clock if topic == CLOCK_TOPIC else getattr(getattr(msg, "header", None), "stamp", None)
    if t is None:
        return None
    return int(t.sec) * 1_000_000_000 + int(t.nanosec)


def _release_latencies(instance: Any) -> dict[str, int]:
    """{topic: ns} of the node's inputs whose messages come a fixed time after their stamp (a soft input's
    ``latency_ns``: a position fix): fed at stamp + latency, when the node received them in the run."""
    component = getattr(instance, "component", None)
    if component is None:
        return {}
    return {instance.resolve_topic_name(port.channel.topic): port.latency_ns
            for port in component.inputs.values() if port.latency_ns}


def _own_diagnostics(msg: Any, node_fqn: str) -> Any | None:
    """The node's own statuses of a diagnostics message (None if it has none), ``hardware_id`` left out of the
    comparison: it labels vehicle and node (docs/BAGS.md, "Regression replay and playback"), and older bags hold
    the node name."""
    statuses = [s for s in msg.status if s.name == node_fqn]
    if not statuses:
        return None
    if len(statuses) != len(msg.status):
        msg.status = statuses
    for status in statuses:
        status.hardware_id = ""
    return msg


class _Capture:
    """Compares each published output with the recorded one as it comes (first divergence kept)."""

    def __init__(self, expected: dict[str, dict[int, list[Any]]], tolerance: float) -> None:
        self.expected = expected
        self.tolerance = tolerance
        self.last_stamp = {t: max(by_stamp) if by_stamp else -1 for t, by_stamp in expected.items()}
        self.seen: dict[tuple[str, int], int] = {}
        self.compared: dict[str, int] = {t: 0 for t in expected}
        self.mismatched = self.extra = self.tail = 0
        self.max_ulp: dict[str, int | None] = {}
        self.divergences: list[tuple[int, int, Divergence]] = []   # (stamp, order, divergence)
        self._order = 0

    def _note(self, d: Divergence) -> None:
        self._order += 1
        if len(self.divergences) < 100:
            self.divergences.append((d.stamp_ns, self._order, d))

    def publisher(self, pub: Any, node_fqn: str) -> Callable[[Any], None]:
        from marine_msgs_py.node_base import published_message

        topic = pub.topic_name
        recorded = self.expected.get(topic)

        def publish(msg: Any) -> None:
            if recorded is None:
                return
            msg = published_message(pub, msg)
            if topic == DIAGNOSTICS_TOPIC and _own_diagnostics(msg, node_fqn) is None:
                return
            stamp = _stamp(topic, msg)
            key = (topic, -1 if stamp is None else stamp)
            index = self.seen.get(key, 0)
            self.seen[key] = index + 1
            candidates = recorded.get(key[1], [])
            if index >= len(candidates):
                if key[1] > self.last_stamp[topic]:
                    self.tail += 1
                elif topic not in LOSSY_TOPICS:
                    self.extra += 1
                    self._note(Divergence(topic, key[1], "", None, msg, kind="extra"))
                return
            self.compared[topic] += 1
            found = compare_messages(candidates[index], msg, tolerance=self.tolerance)
            if found is not None:
                self.mismatched += 1
                differences = float_differences(candidates[index], msg)
                for name, ulp in differences.items():
                    key_name = f"{topic}.{name}"
                    known = self.max_ulp.get(key_name, 0)
                    self.max_ulp[key_name] = None if ulp is None or known is None else max(known, ulp)
                self._note(Divergence(topic, key[1], *found, ulp=differences.get(found[0])))

        return publish

    def missing(self) -> int:
        count = 0
        for topic, by_stamp in self.expected.items():
            for stamp, msgs in by_stamp.items():
                short = len(msgs) - self.seen.get((topic, stamp), 0)
                if short > 0:
                    count += short
                    self._note(Divergence(topic, stamp, "", msgs[-1], None, kind="missing"))
        return count

    def first(self) -> Divergence | None:
        return min(self.divergences, key=lambda x: (x[0], x[1]))[2] if self.divergences else None


def _start_plant(node: Any) -> None:
    """Publish step 0 of a lock-step plant at once (its subscriber wait is 0 in replay)."""
    start = getattr(node, "start_lockstep", None) or getattr(node, "_start_when_subscribed", None)
    if start is None:
        msg = f"plant node {type(node).__name__} has no lock-step start hook"
        raise ReplayError(msg)
    start()


def replay_node(bag: str | Path | BagReader, node: str, *, tolerance: float = 0.0,
                params: Mapping[str, Any] | None = None) -> ReplayResult:
    """Replay the recorded inputs of ``node`` through a fresh instance and compare its outputs."""
    import rclpy
    from rclpy.signals import SignalHandlerOptions

    start_wall = time.perf_counter()
    reader = bag if isinstance(bag, BagReader) else BagReader(bag)
    scenario, section, where = _replay_target(reader, node)
    exe, factory, is_plant = node_factory(scenario, section)
    overrides = _parameters(scenario, section, is_plant, params)
    context = rclpy.Context()
    rclpy.init(context=context, signal_handler_options=SignalHandlerOptions.NO)
    instance = None
    try:
        try:
            instance = factory(context=context, parameter_overrides=overrides, **where)
        except ParameterError as exc:
            msg = f"node '{node}' ({exe}) refuses its parameters: {exc}"
            raise ReplayError(msg) from None
        fqn = instance.get_fully_qualified_name()
        topics = set(reader.topics)
        callbacks: dict[str, list[tuple[Callable[[Any], None], bool]]] = {}
        for sub in instance.subscriptions:
            if sub.topic_name in topics:   # a raw subscription takes the recorded bytes
                callbacks.setdefault(sub.topic_name, []).append((sub.callback, sub.raw))
        outputs = sorted({pub.topic_name for pub in instance.publishers} & topics - set(callbacks))
        expected: dict[str, dict[int, list[Any]]] = {t: {} for t in outputs}
        inputs: list[tuple[int, int, str, Any]] = []
        wanted = sorted(set(callbacks) | set(outputs))
        released = _release_latencies(instance)
        for m, msg in reader.deserialized(wanted) if wanted else ():
            stamp = _stamp(m.topic, msg)
            if m.topic in callbacks:
                at = -1 if stamp is None else stamp + released.get(m.topic, 0)
                inputs.append((at, m.publish_time_ns, m.topic, (msg, m.data)))
                continue
            if m.topic == DIAGNOSTICS_TOPIC and _own_diagnostics(msg, fqn) is None:
                continue
            expected[m.topic].setdefault(-1 if stamp is None else stamp, []).append(msg)
        inputs.sort(key=lambda x: (x[0], x[1]))
        capture = _Capture(expected, tolerance)
        for pub in instance.publishers:
            pub.publish = capture.publisher(pub, fqn)
        if is_plant:
            _start_plant(instance)
        for _, _, topic, (msg, data) in inputs:
            for callback, raw in callbacks[topic]:
                callback(data if raw else msg)
        missing = capture.missing()
        return ReplayResult(
            bag=reader.path, node=node, executable=exe, inputs_fed=len(inputs), compared=dict(capture.compared),
            mismatched=capture.mismatched, missing=missing, extra=capture.extra, unrecorded_tail=capture.tail,
            first=capture.first(), wall_time=time.perf_counter() - start_wall,
            rejected=instance.health.total_rejected, last_rejection=instance.health.last_reason,
            max_ulp=dict(capture.max_ulp), versions=version_difference(reader.custom_data.get("marine.versions", "")))
    finally:
        if instance is not None:
            instance.destroy_node()
        rclpy.try_shutdown(context=context)
        if not isinstance(bag, BagReader):
            reader.close()


# --- command line --------------------------------------------------------------------------------
def version_difference(recorded: str) -> str:
    """Which of a bag's recorded versions (``marine.versions``) differ from this machine's, as one line ('' when
    none does or the bag does not say): floats may then differ by rounding, not behaviour."""
    from marine_bags.writer import dependency_versions

    if not recorded:
        return ""
    here = dict(item.split("=", 1) for item in dependency_versions().split())
    then = dict(item.split("=", 1) for item in recorded.split() if "=" in item)
    changed = [f"{name} {then[name]} (here {here.get(name, 'none')})" for name in then if then[name] != here.get(name)]
    return f"recorded with other versions: {', '.join(changed)}" if changed else ""


def parse_param(text: str) -> tuple[str, Any]:
    """``name=value`` (value parsed as YAML: ``1.01``, ``[1, 2]``, ``true``, ``optimal``)."""
    name, sep, value = text.partition("=")
    if not sep or not name:
        msg = f"--param {text!r}: expected name=value"
        raise ReplayError(msg)
    try:
        return name.strip(), yaml.safe_load(value)
    except yaml.YAMLError as exc:
        msg = f"--param {text!r}: value is not YAML ({exc})"
        raise ReplayError(msg) from None


def nodes_to_replay(reader: BagReader, names: Sequence[str]) -> list[str]:
    if names == ["all"]:
        from marine_tools.fleet import fleet_of_bag
        try:
            fleet = fleet_of_bag(reader)
            if fleet is not None:
                return [m.section(n) for m in fleet.members for n in sorted(replayable_nodes(m.scenario))]
            return sorted(replayable_nodes(scenario_of_bag(reader)))
        except ParameterError as exc:
            raise ReplayError(str(exc)) from None
    return list(names)

