"""Fuzz every role node's input handlers through its rclpy callbacks: generated messages, no DDS traffic.

    python bench/fuzz_nodes.py [--messages 10000] [--seed 1] [--vehicle NAME ...]

For each registered vehicle, every node of the scenarios that between them run every role and method it has
(``fuzz_roles.coverage_scenarios``), the plant's included, is built in an rclpy Context of its own with its
scenario section's parameters (lock-step) and its subscriptions' callbacks are called directly, as the executor
would with what DDS delivered (the CDR bytes for a raw subscription: the node's own decoder runs).  Step after
step, each input handler gets the valid message of the step (what its writer wrote in an in-process run of the
scenario, or of another scenario of the vehicle when this one runs no writer of it, stamped for the step: a
lag-one input the previous step's), and, with probability 1/2 instead or
beside it, a generated one: that message with one field NaN, +-Inf, +-1e308, +-1e-308, 0, an empty or 300-char
frame id, a sequence emptied, cut or given a bad last entry (a joint named ``no_such_joint``), an integer field
moved (the stamp's seconds 0, 1 or 2^31 - 1), or its stamp moved (backwards, repeated, one period forwards,
10^6 s ahead); side inputs (a path of waypoints) get their default message so mutated.  ``--messages`` per handler.
A generated stamp ahead of the step but within ``max_stamp_lead`` is one the node takes (in lock-step a later
step's input may come first), after which it refuses the valid messages before it as stale: the valid stream
goes on after the node's last step, so the cores keep stepping.

Per handler it prints the messages sent, the generated ones, and the rejections counted on the node's
diagnostics for its topic; per node the outputs published, those not finite (must be 0), the exceptions
counted by the node's callback guard and core guard or escaping a callback (must be 0), and its restarts: a
fresh node is built when one took, before its first step, a stamp beyond any lead (it would wait for that time),
and for a plant node that diverged (the node's clean end).  A plant node is stepped by its valid command of the
awaited stamp and answers the generated ones (a command 10^6 s ahead included).  Exits 1 on any failure.
The unit tests run a small sample of it (tests/test_fuzz_nodes.py).
"""

from __future__ import annotations

import argparse
import copy
import math
import random
import sys
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import rclpy
from rclpy.context import Context
from rclpy.logging import LoggingSeverity
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message, serialize_message

from marine_msgs_py.channel import Channel
from marine_msgs_py.component_node import ComponentNode
from marine_msgs_py.conversions import time_from_ns
from marine_msgs_py.node_base import published_message
from marine_msgs_py.registry import known_vehicles
from marine_tools.scenario import Scenario
from plant_sim_node.plant_node import PlantNode

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fuzz_roles import EXTREME_AFTER, EXTREME_AT, coverage_scenarios, mutate_message, record_run

#: How a generated message moves the valid one's stamp, in control periods (10^6 s: far in the future).
STAMP_MOVES = (-2, -1, 1, None)
FAR_FUTURE_NS = 10**15


@dataclass
class HandlerTally:
    """Messages into one input handler."""

    sent: int = 0
    generated: int = 0
    rejected: int = 0

    def line(self, name: str) -> str:
        return f"    {name:36s} {self.sent:7d} sent {self.generated:7d} generated {self.rejected:7d} rejected"


@dataclass
class NodeTally:
    """One node's outcomes."""

    handlers: dict[str, HandlerTally] = field(default_factory=dict)
    published: int = 0
    non_finite: list[str] = field(default_factory=list)
    exceptions: list[str] = field(default_factory=list)
    restarts: int = 0

    @property
    def failures(self) -> list[str]:
        """Non-finite outputs and exceptions."""
        return self.non_finite + self.exceptions

    def line(self, name: str) -> str:
        restarts = f" {self.restarts} restarts" if self.restarts else ""
        return (f"  {name:38s} {self.published:7d} published {len(self.non_finite):3d} non-finite "
                f"{len(self.exceptions):3d} exceptions{restarts}")


def all_finite(msg: Any) -> bool:
    """Every float of a ROS message (recursively, arrays included) is finite."""
    if isinstance(msg, float):
        return math.isfinite(msg)
    if hasattr(msg, "get_fields_and_field_types"):
        return all(all_finite(getattr(msg, f)) for f in msg.get_fields_and_field_types())
    if hasattr(msg, "tolist"):
        return all_finite(msg.tolist())
    if isinstance(msg, (list, tuple)):
        return all(all_finite(x) for x in msg)
    return True


def _parameters(scenario: Scenario, section: str) -> list[Parameter]:
    values = {k: v for k, v in scenario.parameters(section).items() if k != "use_sim_time"}
    return [Parameter(k, value=list(v) if isinstance(v, tuple) else v) for k, v in values.items()]


def _build(scenario: Scenario, section: str, context: Context) -> Any:
    role = scenario.nodes[section][1].role
    vehicle = scenario.spec.name
    if role == "plant":
        node = PlantNode("plant", vehicle=vehicle, context=context, parameter_overrides=_parameters(scenario, section))
    else:
        node = ComponentNode(role, vehicle=vehicle, context=context, parameter_overrides=_parameters(scenario, section))
    node.get_logger().set_level(LoggingSeverity.FATAL)    # a rejection logs a warning: 10^4 of them here
    return node


def _capture(node: Any, tally: NodeTally) -> None:
    """Check every message the node publishes (diagnostics and logs excepted)."""
    for pub in node.publishers:
        if pub.topic_name.endswith(("/diagnostics", "/rosout")):
            continue

        def publish(msg: Any, _pub: Any = pub) -> None:
            tally.published += 1
            if not all_finite(published_message(_pub, msg)):
                tally.non_finite.append(f"{_pub.topic_name}: {published_message(_pub, msg)}"[:240])
        pub.publish = publish


class _Handler:
    """One input handler of a node: its subscription's callback as DDS calls it, and its valid message."""

    def __init__(self, node: Any, channel: Channel | None, msg_type: Any, topic: str, value: Any, *,
                 held: bool = False) -> None:
        sub = next(s for s in node.subscriptions if s.topic_name.lstrip("/") == topic.lstrip("/"))
        self.raw = bool(sub.raw)
        self.callback: Callable[[Any], None] = sub.callback
        self.channel, self.msg_type, self.topic, self.value, self.held = channel, msg_type, topic, value, held

    def valid(self, stamp_ns: int) -> Any:
        """The valid message of ``stamp_ns`` (a message object; a side input's default message)."""
        if self.channel is None or self.value is None:
            return self.msg_type()
        out = self.channel.encode(stamp_ns, self.value)
        return deserialize_message(out, self.msg_type) if isinstance(out, bytes) else out

    def send(self, msg: Any) -> None:
        self.callback(serialize_message(msg) if self.raw else msg)


def generated(msg: Any, stamp_ns: int, period_ns: int, rng: random.Random) -> Any:
    """A generated message from the valid ``msg`` of ``stamp_ns`` (module docstring)."""
    if hasattr(msg, "header") and rng.random() < 0.3:
        out = copy.deepcopy(msg)
        move = rng.choice(STAMP_MOVES)
        moved = stamp_ns + FAR_FUTURE_NS if move is None else max(0, stamp_ns + move * period_ns)
        out.header.stamp = time_from_ns(moved)
        return out
    return mutate_message(msg, rng)


def _handlers(node: Any, component: Any, written: dict[str, Any]) -> list[_Handler]:
    ports = sorted(component.inputs.values(), key=lambda port: not port.held)   # t_k-1's before t_k's, as a plant
    out = [_Handler(node, port.channel, port.channel.msg_type, port.channel.topic, written.get(port.channel.topic),
                    held=port.held) for port in ports]
    out += [_Handler(node, None, ch.msg_type, ch.topic, None) for ch in component.side_inputs.values()]
    return out


def fuzz_node(scenario: Scenario, section: str, recorded: Any, messages: int, rng: random.Random) -> NodeTally:
    """``messages`` per input handler of the node of ``section`` (module docstring)."""
    context = Context()
    rclpy.init(context=context)
    tally = NodeTally()
    try:
        if scenario.nodes[section][1].role == "plant":
            _fuzz_plant(scenario, section, recorded, messages, rng, context, tally)
        else:
            _fuzz_component_node(scenario, section, recorded, messages, rng, context, tally)
    finally:
        rclpy.try_shutdown(context=context)
    return tally


def _call(handler: _Handler, msg: Any, tally: NodeTally) -> None:
    try:
        handler.send(msg)
    except Exception as exc:  # noqa: BLE001 - an exception out of a callback is what is counted
        tally.exceptions.append(f"{handler.topic}: {type(exc).__name__}: {exc}"[:240])


def _fuzz_component_node(scenario: Scenario, section: str, recorded: Any, messages: int, rng: random.Random,
                         context: Context, tally: NodeTally) -> None:
    period = recorded.run.plant_stage.core.clock.control_period_ns
    stamp = recorded.steps[section][0][0] if recorded.steps.get(section) else 0
    while not tally.handlers or min(t.sent for t in tally.handlers.values()) < messages:
        node = _build(scenario, section, context)
        try:
            _capture(node, tally)
            handlers = _handlers(node, node.component, recorded.written)
            for h in handlers:
                tally.handlers.setdefault(h.topic, HandlerTally())
            lead = int(node.parameters["max_stamp_lead"] * 1e9)
            while min(t.sent for t in tally.handlers.values()) < messages:
                for h in handlers:
                    _feed(node, h, tally.handlers[h.topic], stamp - period if h.held else stamp, period, rng, tally)
                # the valid stream goes on after the node's last step (a generated stamp ahead within
                # max_stamp_lead is one it takes: every valid message before it would be refused as stale)
                stamp = max(stamp, min(node.last_output_ns or 0, stamp + lead)) + period
                if node.last_output_ns is not None and node.last_output_ns > stamp + lead:
                    tally.restarts += 1     # its first step took a stamp beyond any lead: it waits for that time
                    stamp = recorded.steps[section][0][0] if recorded.steps.get(section) else 0
                    break
            _guards(node, tally)
        finally:
            node.destroy_node()


def _feed(node: Any, h: _Handler, t: HandlerTally, at: int, period: int, rng: random.Random,
          tally: NodeTally) -> None:
    """The valid message of ``at``, a generated one instead or beside it (module docstring)."""
    valid = h.valid(max(0, at))
    before = node.health.rejected.get(h.topic, 0)
    if rng.random() < 0.5:
        _call(h, generated(valid, at, period, rng), tally)
        t.sent += 1
        t.generated += 1
        if rng.random() < 0.5:
            _call(h, valid, tally)
            t.sent += 1
    else:
        _call(h, valid, tally)
        t.sent += 1
    t.rejected += node.health.rejected.get(h.topic, 0) - before


def _guards(node: Any, tally: NodeTally) -> None:
    """The exceptions the node's guards counted (callbacks, the core)."""
    for name in ("callback_exceptions", "core_exceptions"):
        count = getattr(node, name, 0)
        if count:
            tally.exceptions.append(f"{name}: {count}")


def _fuzz_plant(scenario: Scenario, section: str, recorded: Any, messages: int, rng: random.Random,
                context: Context, tally: NodeTally) -> None:
    scenario = scenario.with_overrides({section: {"duration": 1e5}})
    core = recorded.run.plant_stage.core
    channel = core.command.channel
    value = recorded.written.get(channel.topic)
    topic = channel.topic
    handler_tally = tally.handlers[topic] = HandlerTally()
    period = core.clock.control_period_ns
    while handler_tally.sent < messages:
        node = _build(scenario, section, context)
        try:
            _capture(node, tally)
            handler = _Handler(node, channel, channel.msg_type, topic, value)
            node._publish_and_await()
            while handler_tally.sent < messages and not node.sim_finished:
                awaited = node.sim_time_ns
                valid = handler.valid(awaited)
                before = node.health.rejected.get(topic, 0)
                if rng.random() < 0.5:
                    _call(handler, generated(valid, awaited, period, rng), tally)
                    handler_tally.generated += 1
                    handler_tally.sent += 1
                else:
                    _call(handler, valid, tally)
                    handler_tally.sent += 1
                handler_tally.rejected += node.health.rejected.get(topic, 0) - before
                if node.done.done():       # diverged: the node's clean end (exit code 1)
                    tally.restarts += 1
                    break
            _guards(node, tally)
        finally:
            node.destroy_node()


def fuzz_vehicle(name: str, messages: int, seed: int, *, one_per_role: bool = False) -> dict[str, NodeTally]:
    """Every node of ``name``'s coverage scenarios (module docstring); ``one_per_role``: the first of each role
    only (one method)."""
    rng = random.Random(f"{seed}:{name}")
    results: dict[str, NodeTally] = {}
    plant_done = False
    done_roles: set[str] = set()
    written: dict[str, Any] = {}       # every topic's value, from whichever scenario of the vehicle writes it
    for scenario, sections in coverage_scenarios(name):
        recorded = record_run(scenario, EXTREME_AT + 1 + EXTREME_AFTER)
        written.update({k: v for k, v in recorded.written.items() if k not in written})
        recorded.written = {**written, **recorded.written}
        for section in scenario.nodes:
            role, method = scenario.nodes[section][1].role, str(scenario.resolved(section).get("method", ""))
            if role == "plant" and plant_done or role != "plant" and section not in sections:
                continue
            if one_per_role and role in done_roles:
                continue
            plant_done = plant_done or role == "plant"
            done_roles.add(role)
            label = f"{role}[{method}]" if method else role
            results[label] = fuzz_node(scenario, section, recorded, messages, rng)
    return results


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--messages", type=int, default=10_000, help="messages per input handler")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--vehicle", action="append", help="only these vehicles (repeatable)")
    args = parser.parse_args()
    warnings.simplefilter("ignore", RuntimeWarning)     # numpy's overflow warnings: the outcomes are counted
    failed = False
    sent = generated_count = nodes = 0
    for name in args.vehicle or known_vehicles():
        print(name, flush=True)
        for label, tally in fuzz_vehicle(name, args.messages, args.seed).items():
            nodes += 1
            print(tally.line(label))
            for topic, handler in tally.handlers.items():
                print(handler.line(topic))
                sent += handler.sent
                generated_count += handler.generated
            for failure in tally.failures[:3]:
                print(f"      {failure}")
            failed = failed or bool(tally.failures)
    print(f"  all: {nodes} nodes, {sent} messages sent, {generated_count} generated; "
          f"{'FAILURES' if failed else 'no exception, no non-finite output'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
