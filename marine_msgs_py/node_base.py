"""Base class and ``main`` helper of every node (imports rclpy: nodes only).

A node declares its core's :class:`~marine_msgs_py.parameters.ParameterSpec` tuple in one block,
reads them into a flat mapping that the core's ``from_parameters`` validates, counts rejected
inputs and reports them on ``diagnostics``.  Every subscription and timer callback is guarded:
an unexpected exception is logged and counted (flag ``callback_exceptions``) and the node keeps
running.  Every subscription reports publishers whose QoS it cannot match (rclpy's incompatible-QoS
event: flag ``incompatible_qos/<topic>``, WARN level).  Diagnostics go out periodically (the
subclass's cadence) and at once on every change of the health state (level, fail-safe, stale
inputs, first rejection of a topic): :meth:`MarineNode.publish_health_if_changed`.  Before a
lock-step run starts, :meth:`MarineNode.start_readiness_reports` publishes the node's readiness
(every required input matched by a publisher, every output matched by every subscriber the graph
knows) as a second status ``<node>/start`` that the plant's start gate waits for.
:meth:`MarineNode.create_decoded_subscription` receives the types of
:mod:`marine_msgs_py.cdr` raw and decodes them into attribute views (an order of magnitude cheaper
than rclpy's message objects); on a command input named in ``command_sources`` it lets through only the
messages of the source in control (docs/FAULTS.md, "Command arbitration": :mod:`marine_msgs_py.arbitration`
decides, :mod:`marine_msgs_py.publisher_identity` gives each message's publisher, the ROS graph names it,
a refusal is an ERROR naming the publisher).  :func:`run_node` is the jazzy demo ``main()``: an
EventsExecutor, clean shutdown on SIGINT/SIGTERM, exit code 2 for invalid parameters.  Inside
:func:`composing` it starts nothing and hands back what it would run (:class:`NodeEntry`), so
:mod:`marine_tools.composed` can run several nodes' ``main`` in one process on one executor; nodes
created while an
:class:`~marine_msgs_py.intra_process.IntraProcessBus` is active (composed) join it: their
publishers also deliver to the subscriptions of the process directly, each guarded callback
delivers what it published when it returns, and readiness counts the in-process endpoints.

The EventsExecutor of rclpy 7.1 (Jazzy) is spun with a finite timeout only: its
``spin_until_future_complete(future)`` without one loops in C++ without ever running a callback
or timer (measured: 50 % of a core, a 10 ms timer never fires) and, never returning to Python,
ignores SIGINT/SIGTERM; with ``timeout_sec`` it works and returns as soon as the future is done.

Over 400 lines on purpose: the one base every node shares (parameters, guarded callbacks, health,
readiness, decoded subscriptions, spinning), whose parts call one another; splitting it would spread
one node's life cycle over several modules.
"""

from __future__ import annotations

import contextlib
import functools
import math
import resource
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar, cast

import rclpy
import rclpy.logging
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult
from rclpy.clock import Clock, ClockType, ROSClock
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message
from rclpy.signals import SignalHandlerOptions
from rclpy.task import Future
from rclpy.time import Time

from marine_msgs_py.arbitration import IdentityQueue, SourceArbiter, Verdict, gid_text, parse_sources, qualified_node
from marine_msgs_py.build_info import version_line
from marine_msgs_py.cdr import UnsupportedEncapsulation, decoder_for
from marine_msgs_py.conversions import time_from_ns
from marine_msgs_py.diagnostics import HealthCounters
from marine_msgs_py.errors import MarineError, MessageRejected, ParameterError
from marine_msgs_py.intra_process import IntraProcessBus, active_bus
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters, unknown_parameters
from marine_msgs_py.publisher_identity import IdentityReader
from marine_msgs_py.qos import diagnostics_qos
from marine_msgs_py.topics import DIAGNOSTICS

__all__ = [
    "MarineNode", "NodeEntry", "READINESS_KEY", "READINESS_SUFFIX", "composing", "exit_code_of", "log_cpu_time",
    "published_message", "readiness_status_name", "run_node", "spin_until_done",
]

#: Name suffix and key of the readiness status a node publishes before a lock-step run starts.
READINESS_SUFFIX = "/start"
READINESS_KEY = "ready"


def readiness_status_name(namespace: str, node: str) -> str:
    """The readiness status name of node ``node`` of ``namespace`` (its fully qualified name + ``/start``; a
    ``node`` written ``/recorder`` is that fully qualified name): what a node waiting for it matches, so the
    nodes of other namespaces on ``/diagnostics`` never count."""
    if node.startswith("/"):
        return f"{node}{READINESS_SUFFIX}"
    return f"{namespace.rstrip('/')}/{node}{READINESS_SUFFIX}"

#: Wall seconds between two looks at the publishers the ROS graph matches with a command input.
GRAPH_PERIOD_S = 0.1
#: Wall seconds a command input waits for the identity of a message's publisher (its second reader,
#: then the ROS graph, which learns a new node's name after DDS has matched its endpoints).
IDENTITY_WAIT_S = 0.05
GRAPH_WAIT_S = 0.2
#: The node name the ROS graph (rmw_fastrtps) gives an endpoint whose node it does not know yet.
UNNAMED_NODE = "_NODE_NAME_UNKNOWN_"


@dataclass
class _CommandInput:
    """A command input: its arbiter, the second reader that gives each message's publisher, the pairing."""

    arbiter: SourceArbiter
    reader: IdentityReader
    queue: IdentityQueue
    unresolved: set[bytes]        # GIDs the graph did not list within GRAPH_WAIT_S (not waited for again)


#: Wall seconds between two readiness checks / repeats of an unchanged readiness status.
READINESS_CHECK_PERIOD_S = 0.05
READINESS_REPEAT_S = 0.2

NodeT = TypeVar("NodeT", bound="MarineNode")


_INT64_MAX = 2**63 - 1


def _describe(spec: ParameterSpec) -> str:
    text = spec.description
    if spec.minimum is not None or spec.maximum is not None:
        text += f" [range {spec.minimum}, {spec.maximum}]"
    return text


def _descriptor(spec: ParameterSpec) -> ParameterDescriptor:
    """The ROS descriptor of ``spec``: its text, ``read_only``, and its bounds as a FloatingPointRange
    (float default, step 0) or IntegerRange (int default, step 1)."""
    descriptor = ParameterDescriptor(description=_describe(spec), dynamic_typing=True, read_only=spec.read_only)
    if spec.minimum is None and spec.maximum is None or isinstance(spec.default, bool):
        return descriptor
    if isinstance(spec.default, float):
        low = -math.inf if spec.minimum is None else float(spec.minimum)
        high = math.inf if spec.maximum is None else float(spec.maximum)
        descriptor.floating_point_range = [FloatingPointRange(from_value=low, to_value=high, step=0.0)]
    elif isinstance(spec.default, int):
        low_i = -_INT64_MAX if spec.minimum is None else int(spec.minimum)
        high_i = _INT64_MAX if spec.maximum is None else int(spec.maximum)
        descriptor.integer_range = [IntegerRange(from_value=low_i, to_value=high_i, step=1)]
    return descriptor


class MarineNode(Node):
    """Node with declared parameters, input rejection counters and a diagnostics publisher.

    Subclasses set :attr:`done` (a Future) when their run is over; :func:`run_node` then exits.
    """

    def __init__(self, node_name: str, specs: Sequence[ParameterSpec], **kwargs: Any) -> None:
        self.bus: IntraProcessBus | None = active_bus()   # before Node's own endpoints (TimeSource's /clock)
        super().__init__(node_name, **kwargs)
        self.health = HealthCounters()
        self.callback_exceptions = 0
        self.done: Future = Future()
        self._specs = tuple(specs)
        self.parameters: dict[str, Any] = self._declare(self._specs)
        more = tuple(self.more_parameters(self.parameters))
        self.parameters.update(self._declare(more))
        self._specs += more
        # type and range of every declared parameter, before any core sees them (ParameterError: exit 2)
        self.parameters = resolve_parameters(self._specs, self.parameters)
        unknown = unknown_parameters(self._parameter_overrides.keys(), self._specs)
        for name in unknown:
            self.get_logger().warning(f"unknown parameter '{name}' in the parameters given to this node: ignored")
        self.health.flags["unknown_parameters"] = ",".join(unknown)
        self._diagnostics_pub = self.create_publisher(DiagnosticArray, DIAGNOSTICS, diagnostics_qos())
        self.add_on_set_parameters_callback(self._refuse_runtime_change)
        self._published_state: tuple[Any, ...] | None = None   # health state of the last diagnostics
        self._required_inputs: list[Any] = []                  # subscriptions readiness waits for
        self._readiness_timer: Any = None
        self._readiness_sent: tuple[bool, float] | None = None
        self.incompatible_publishers: dict[str, int] = {}       # topic -> publishers of incompatible QoS
        self.start_peers: tuple[str, ...] = tuple(n for n in self.parameters.get("start_peers", ()) if n)
        self._command_sources = self._resolved_sources("command_sources")
        self._priority_sources = self._resolved_sources("priority_sources")
        for topic, nodes in self._command_sources.items():
            if len(nodes) != 1:
                msg = (f"parameter 'command_sources' names {len(nodes)} sources of '{topic}': "
                       "one (the others go in priority_sources)")
                raise ParameterError(msg)
        if stray := sorted(set(self._priority_sources) - set(self._command_sources)):
            msg = f"parameter 'priority_sources' names {stray}, which 'command_sources' does not arbitrate"
            raise ParameterError(msg)
        self.command_inputs: dict[str, _CommandInput] = {}      # resolved topic -> its arbitration
        self._arbitration_state: tuple[Any, ...] = ()
        #: no command input has a priority source: each is its configured source's at all times, so a message
        #: of that source changes no arbitration state and needs no decision (:meth:`_decide` would accept it)
        self._sources_fixed = True

    # --- sim time from stamps the node already receives --------------------------------------
    def clock_from_received_stamps(self) -> bool:
        """With ``use_sim_time``: drop rclpy's own ``/clock`` subscription; the node sets its clock
        itself with :meth:`set_sim_time` from stamps it receives anyway.  Returns whether it did
        (False without ``use_sim_time``: the clock stays the system clock).

        The clock still reads sim time and ``use_sim_time`` stays true; only the second delivery
        per step, to rclpy's time source, is saved (docs/DEVIATIONS.md, time protocol).
        """
        if not self.ros_clock().ros_time_is_active:
            return False
        self._time_source.detach_node()   # rclpy's TimeSource of this node: its /clock subscription goes
        return True

    def set_sim_time(self, stamp_ns: int) -> None:
        """Set the node's ROS clock to ``stamp_ns`` (what rclpy's time source does on each /clock)."""
        self.ros_clock().set_ros_time_override(Time(nanoseconds=stamp_ns, clock_type=ClockType.ROS_TIME))

    def ros_clock(self) -> ROSClock:
        """The node's clock, a ROSClock (rclpy's Node always makes one; ``get_clock`` is typed as Clock)."""
        return cast(ROSClock, self.get_clock())

    # --- guarded callbacks ------------------------------------------------------------------
    def create_subscription(self, msg_type: Any, topic: str, callback: Callable[..., None], qos_profile: Any,
                            **kwargs: Any) -> Any:
        """``Node.create_subscription`` with the callback guarded (see :meth:`guard`) and publishers
        of incompatible QoS reported on ``diagnostics`` (:meth:`on_incompatible_qos`)."""
        kwargs.setdefault("event_callbacks", SubscriptionEventCallbacks(
            incompatible_qos=self.guard(functools.partial(self.on_incompatible_qos, topic), "qos event")))
        local_callback = kwargs.pop("local_callback", None)     # what in-process deliveries call instead
        guarded = self.guard(callback, topic)
        subscription = super().create_subscription(msg_type, topic, guarded, qos_profile, **kwargs)
        if self.bus is not None:
            local = guarded if local_callback is None else self.guard(local_callback, topic)
            self.bus.add_subscription(subscription, local, raw=bool(kwargs.get("raw", False)))
        return subscription

    def create_publisher(self, msg_type: Any, topic: str, qos_profile: Any, **kwargs: Any) -> Any:
        """``Node.create_publisher``; composed, its messages also go to the subscriptions of the
        process directly (:mod:`~marine_msgs_py.intra_process`)."""
        publisher = super().create_publisher(msg_type, topic, qos_profile, **kwargs)
        if self.bus is not None:
            self.bus.add_publisher(publisher)
        return publisher

    def destroy_subscription(self, subscription: Any) -> bool:
        if self.bus is not None:
            self.bus.remove(subscription)
        return super().destroy_subscription(subscription)

    def destroy_publisher(self, publisher: Any) -> bool:
        if self.bus is not None:
            self.bus.remove(publisher)
        return super().destroy_publisher(publisher)

    def matched_publisher_count(self, subscription: Any) -> int:
        """Publishers matched with ``subscription``: by DDS, plus those of the process (composed)."""
        local = 0 if self.bus is None else self.bus.matched_publishers(subscription)
        return int(subscription.get_publisher_count()) + local

    def matched_subscription_count(self, publisher: Any) -> int:
        """Subscriptions matched with ``publisher``: by DDS, plus those of the process (composed)."""
        local = 0 if self.bus is None else self.bus.matched_subscriptions(publisher)
        return int(publisher.get_subscription_count()) + local

    def on_incompatible_qos(self, topic: str, event: Any) -> None:
        """A publisher on ``topic`` offers a QoS this subscription cannot match: flag, log, report now."""
        policy = getattr(event.last_policy_kind, "name", str(event.last_policy_kind)).removeprefix("RMW_QOS_POLICY_")
        self.health.flags[f"incompatible_qos/{topic}"] = f"{event.total_count} publishers ({policy})"
        self.incompatible_publishers[self.resolve_topic_name(topic)] = int(event.total_count)
        self.get_logger().warning(
            f"'{topic}': {event.total_count} publishers offer a QoS this subscription cannot match "
            f"(policy {policy}); see the qos_reliability / qos_durability parameters")
        self.publish_health_if_changed(self.diagnostics_stamp_ns())

    def create_decoded_subscription(self, msg_type: Any, topic: str, callback: Callable[[Any], None],
                                    qos_profile: Any) -> Any:
        """Subscription whose ``callback`` gets a :mod:`~marine_msgs_py.cdr` view of each message
        (the message object itself for types without a fast decoder, or bytes in another encoding);
        undecodable bytes are rejected (counted on ``diagnostics``), never passed on.  On a command input
        (``command_sources``) only the messages of the source in control get through (:meth:`admit_command`)."""
        decode = decoder_for(msg_type)
        command = self._command_input(msg_type, topic, qos_profile)
        if decode is None and command is None:
            return self.create_subscription(msg_type, topic, callback, qos_profile)

        def on_data(data: bytes) -> None:
            try:
                msg = deserialize_message(data, msg_type) if decode is None else decode(data)
            except UnsupportedEncapsulation:
                msg = deserialize_message(data, msg_type)
            except MessageRejected as exc:
                self.reject(topic, str(exc))
                return
            callback(msg)
        if command is None:
            return self.create_subscription(msg_type, topic, on_data, qos_profile, raw=True)

        def on_command(data: bytes) -> None:
            if self.admit_command(command, data):
                on_data(data)

        def on_local_command(data: bytes) -> None:   # composed: from a node of this process, i.e. of the run
            if self._sources_fixed or self._decide(command, command.arbiter.source, b""):
                on_data(data)
        return self.create_subscription(msg_type, topic, on_command, qos_profile, raw=True,
                                        local_callback=on_local_command)

    # --- command arbitration (docs/FAULTS.md, "Command arbitration") ---------------------------
    def _resolved_sources(self, parameter: str) -> dict[str, tuple[str, ...]]:
        """``{resolved topic: (fully qualified node, ...)}`` of a ``topic=node`` list parameter."""
        entries = parse_sources(self.parameters.get(parameter, ()), parameter)
        namespace = self.get_namespace()
        return {self.resolve_topic_name(t): tuple(qualified_node(n, namespace) for n in nodes)
                for t, nodes in entries.items()}

    def _command_input(self, msg_type: Any, topic: str, qos_profile: Any) -> _CommandInput | None:
        """The arbitration of ``topic`` if ``command_sources`` names it (made here, with its second reader)."""
        resolved = self.resolve_topic_name(topic)
        sources = self._command_sources.get(resolved)
        if sources is None:
            return None
        arbiter = SourceArbiter(topic, sources[0], self._priority_sources.get(resolved, ()),
                                float(self.parameters["priority_timeout"]))
        reader = IdentityReader(self, msg_type, topic, qos_profile)
        if self.bus is not None:     # composed: an endpoint of the process (readiness counts it); deliveries dropped
            self.bus.add_subscription(reader, lambda _data: None, raw=True)
        command = _CommandInput(arbiter, reader, IdentityQueue(int(getattr(qos_profile, "depth", 0) or 1000)), set())
        arbiter.observe(self._graph_publishers(topic))
        if not self.command_inputs:
            self.create_timer(GRAPH_PERIOD_S, self.check_command_publishers,
                              clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.command_inputs[resolved] = command
        self._arbitration_state = self._command_state()
        self._sources_fixed = self._sources_fixed and not arbiter.priority
        return command

    def _graph_publishers(self, topic: str) -> list[tuple[bytes, str]]:
        """(GID, fully qualified node) of every publisher the ROS graph lists on ``topic`` with its node's name
        (an endpoint DDS discovered before the node's name arrived is listed as ``_NODE_NAME_UNKNOWN_``:
        left out until it is named, so it is neither accepted nor refused by a placeholder)."""
        return [(bytes(info.endpoint_gid), qualified_node(info.node_name, info.node_namespace))
                for info in self.get_publishers_info_by_topic(topic) if info.node_name != UNNAMED_NODE]

    def check_command_publishers(self) -> None:
        """Graph timer: the publishers matched with each command input; one of another node is logged and
        reported (WARN) before it sends; diagnostics at once when the arbitration state changes."""
        for command in self.command_inputs.values():
            for node in command.arbiter.observe(self._graph_publishers(command.arbiter.topic)):
                self.get_logger().warning(f"'{command.arbiter.topic}' has a publisher of node {node}, which is not "
                                          f"its command source {command.arbiter.source}: its messages are refused")
        self._publish_if_arbitration_changed()

    def _identify(self, command: _CommandInput, data: bytes) -> tuple[str, bytes]:
        """(node, GID) of the publisher of ``data``: paired through the second reader (waiting for it at most
        IDENTITY_WAIT_S unless the graph matches only the command source), named by the graph (waiting
        at most GRAPH_WAIT_S, once per GID, for it to learn a new node's name)."""
        arbiter = command.arbiter
        command.queue.extend(command.reader.take_all())
        gid = command.queue.pop(data)
        deadline = time.monotonic() + IDENTITY_WAIT_S
        while gid is None:
            fallback = arbiter.fallback_source()
            if fallback is not None:
                return fallback, b""
            if time.monotonic() > deadline:
                return "an unidentified publisher", b""
            time.sleep(IDENTITY_WAIT_S / 100)
            command.queue.extend(command.reader.take_all())
            gid = command.queue.pop(data)
        node = arbiter.node_of(gid)
        deadline = time.monotonic() + GRAPH_WAIT_S
        while node is None and gid not in command.unresolved:
            arbiter.observe(self._graph_publishers(arbiter.topic))
            node = arbiter.node_of(gid)
            if node is None and time.monotonic() > deadline:
                command.unresolved.add(gid)
            elif node is None:
                time.sleep(GRAPH_WAIT_S / 40)
        return node or f"unidentified publisher {gid_text(gid)}", gid

    def admit_command(self, command: _CommandInput, data: bytes) -> bool:
        """Whether the command input takes the message ``data`` (its publisher is the source in control);
        refusals are counted and reported at once (diagnostics ERROR naming the publisher)."""
        return self._decide(command, *self._identify(command, data))

    def _decide(self, command: _CommandInput, node: str, gid: bytes) -> bool:
        arbiter = command.arbiter
        now = time.monotonic()
        before = arbiter.active(now)
        verdict = arbiter.admit(node, now, gid)
        if verdict is Verdict.REFUSED:
            self.get_logger().error(f"refused '{arbiter.topic}' from {node}: its command source is {arbiter.source}",
                                    throttle_duration_sec=1.0)
        elif (after := arbiter.active(now)) != before:
            self.get_logger().info(f"'{arbiter.topic}': {after} has the input now (was {before})")
        self._publish_if_arbitration_changed()
        return verdict is Verdict.ACCEPTED

    def _command_state(self) -> tuple[Any, ...]:
        now = time.monotonic()
        return tuple(c.arbiter.state(now) for c in self.command_inputs.values())

    def _publish_if_arbitration_changed(self) -> None:
        state = self._command_state()
        if state != self._arbitration_state:
            self._arbitration_state = state
            self.publish_diagnostics(self.diagnostics_stamp_ns())

    def _arbitration_level(self) -> tuple[str, str]:
        """The worst level (``error`` / ``warn`` / ``ok``) and text of the command inputs."""
        levels = [c.arbiter.level() for c in self.command_inputs.values()]
        for wanted in ("error", "warn"):
            texts = [text for level, text in levels if level == wanted]
            if texts:
                return wanted, "; ".join(texts)
        return "ok", ""

    def destroy_node(self) -> None:
        for command in self.command_inputs.values():
            if self.bus is not None:
                self.bus.remove(command.reader)
            command.reader.destroy()
        self.command_inputs.clear()
        super().destroy_node()

    def create_timer(self, timer_period_sec: float, callback: Callable[[], None], *args: Any,
                     **kwargs: Any) -> Any:
        """``Node.create_timer`` with the callback guarded (see :meth:`guard`)."""
        return super().create_timer(timer_period_sec, self.guard(callback, "timer"), *args, **kwargs)

    def guard(self, callback: Callable[..., Any], source: str) -> Callable[..., Any]:
        """``callback`` that logs and counts any exception instead of ending the node (same signature);
        composed, it then delivers in-process what it published (:meth:`IntraProcessBus.drain`)."""
        bus = self.bus

        @functools.wraps(callback)
        def guarded(*args: Any) -> Any:
            try:
                return callback(*args)
            except Exception as exc:  # noqa: BLE001 - no exception may end a node
                self.callback_exceptions += 1
                self.health.flags["callback_exceptions"] = str(self.callback_exceptions)
                self.get_logger().error(f"callback of {source} raised {type(exc).__name__}: {exc} (ignored)",
                                        throttle_duration_sec=1.0)
                return None
            finally:
                if bus is not None:     # composed: what the callback published reaches the process now
                    bus.drain()
        return guarded

    def more_parameters(self, declared: dict[str, Any]) -> Sequence[ParameterSpec]:
        """Hook: specs that depend on a declared parameter (e.g. a law chosen by ``method``)."""
        return ()

    def _declare(self, specs: Sequence[ParameterSpec]) -> dict[str, Any]:
        values: dict[str, Any] = {}
        for spec in specs:
            default = list(spec.default) if isinstance(spec.default, (list, tuple)) else spec.default
            given = self._parameter_overrides.get(spec.name)
            if given is not None:   # our rule names the parameter before rclpy's range check refuses it
                resolve_parameters((spec,), {spec.name: given.value})
            param = self.declare_parameter(spec.name, default, _descriptor(spec))
            values[spec.name] = param.value
        return values

    def _refuse_runtime_change(self, params: list[Parameter]) -> SetParametersResult:
        names = [p.name for p in params if p.name != "use_sim_time"]
        if not names:
            return SetParametersResult(successful=True)
        return SetParametersResult(
            successful=False,
            reason=f"{names}: gains and limits are fixed at start-up (restart the node to change them)",
        )

    def reject(self, source: str, reason: str) -> None:
        """Count and log a rejected input (diagnostics at once for a topic's first); the caller
        keeps its last valid state."""
        self.health.reject(source, reason)
        self.get_logger().warning(f"rejected {source}: {reason}", throttle_duration_sec=1.0)
        self.publish_health_if_changed(self.diagnostics_stamp_ns())

    # --- diagnostics ------------------------------------------------------------------------
    def diagnostics_stamp_ns(self) -> int:
        """Stamp of a diagnostics message sent outside the periodic cadence: the node's clock."""
        return max(0, self.get_clock().now().nanoseconds)

    def health_level(self) -> tuple[bytes, str]:
        """(level, message) of the current health (subclasses add ERROR states: fail-safe, stale inputs)."""
        arbitration, text = self._arbitration_level()
        if arbitration == "error":
            return DiagnosticStatus.ERROR, text
        if self.health.total_rejected:
            return DiagnosticStatus.WARN, f"{self.health.total_rejected} inputs rejected"
        if any(k.startswith("incompatible_qos/") for k in self.health.flags):
            return DiagnosticStatus.WARN, "publishers with incompatible QoS"
        if arbitration == "warn":
            return DiagnosticStatus.WARN, text
        return DiagnosticStatus.OK, "ok"

    def health_state(self) -> tuple[Any, ...]:
        """What a change of makes diagnostics go out at once: the level, the topics with
        rejections, the incompatible-QoS topics (subclasses add their states)."""
        return (self.health_level()[0], tuple(sorted(self.health.rejected)),
                tuple(sorted(k for k in self.health.flags if k.startswith("incompatible_qos/"))))

    def publish_health_if_changed(self, stamp_ns: int) -> bool:
        """Publish diagnostics now if the health state changed since the last ones; return whether."""
        if self._published_state is not None and self.health_state() == self._published_state:
            return False
        self.publish_diagnostics(stamp_ns)
        return True

    def hardware_id(self) -> str:
        """The ``hardware_id`` of this node's statuses: ``<vehicle>:<fully qualified node name>`` (the node name
        alone for a node of no vehicle, such as the recorder), so one ``/diagnostics`` tells vehicles apart."""
        vehicle = self.parameters.get("vehicle", "")
        name = self.get_fully_qualified_name()
        return f"{vehicle}:{name}" if vehicle else name

    def publish_diagnostics(self, stamp_ns: int, *, level: bytes | None = None, message: str = "") -> None:
        """Publish the health counters as one DiagnosticStatus (level and message: :meth:`health_level`
        unless given)."""
        status = DiagnosticStatus()
        status.name = self.get_fully_qualified_name()
        status.hardware_id = self.hardware_id()
        default_level, default_message = self.health_level()
        status.level = default_level if level is None else level
        status.message = message or default_message
        now = time.monotonic()
        arbitration = [kv for c in self.command_inputs.values() for kv in sorted(c.arbiter.flags(now).items())]
        status.values = [KeyValue(key=k, value=v) for k, v in [*self.health.key_values(), *arbitration]]
        array = DiagnosticArray()
        array.header.stamp = time_from_ns(stamp_ns)
        array.status = [status]
        self._published_state = self.health_state()
        self._diagnostics_pub.publish(array)

    # --- readiness before a lock-step start -------------------------------------------------
    def require_publisher(self, subscription: Any) -> Any:
        """Make ``subscription`` one the node's readiness waits for (a matched publisher); returns it."""
        self._required_inputs.append(subscription)
        return subscription

    def missing_peers(self) -> list[str]:
        """The nodes of ``start_peers`` this node has not discovered yet (a name written ``/recorder`` is a fully
        qualified one; any other, a node of that name in any namespace)."""
        if not self.start_peers:
            return []
        found = self.get_node_names_and_namespaces()
        known = {name for name, _ in found} | {f"{ns.rstrip('/')}/{name}" for name, ns in found}
        return [f"node {n}" for n in self.start_peers if n not in known]

    def readiness(self) -> tuple[bool, str]:
        """(ready, what is missing): every node of ``start_peers`` discovered, every required input
        has a DDS-matched publisher and every output is matched by every subscription the ROS graph
        knows of."""
        missing = self.missing_peers()
        missing += [sub.topic_name for sub in self._required_inputs if self.matched_publisher_count(sub) < 1]
        for pub in self.publishers:
            if pub is self._diagnostics_pub or pub.topic_name.endswith("/rosout"):
                continue
            if self.matched_subscription_count(pub) < self.count_subscribers(pub.topic_name):
                missing.append(f"{pub.topic_name} (subscribers)")
        if missing:
            return False, "waiting for " + ", ".join(missing)
        return True, "ready: every input and output matched"

    def start_readiness_reports(self) -> None:
        """Publish the readiness status ``<node>/start`` on change and every 0.2 s (wall timer)
        until :meth:`stop_readiness_reports` (the node's first lock-step step)."""
        self._readiness_timer = self.create_timer(READINESS_CHECK_PERIOD_S, self.report_readiness,
                                                  clock=Clock(clock_type=ClockType.STEADY_TIME))

    def stop_readiness_reports(self) -> None:
        """The run has started: no more readiness statuses."""
        if self._readiness_timer is not None:
            self._readiness_timer.cancel()
            self.destroy_timer(self._readiness_timer)
            self._readiness_timer = None

    def report_readiness(self) -> None:
        """Publish the readiness status if it changed or was last sent READINESS_REPEAT_S ago."""
        ready, text = self.readiness()
        now = time.monotonic()
        if self._readiness_sent is not None and self._readiness_sent[0] == ready \
                and now - self._readiness_sent[1] < READINESS_REPEAT_S:
            return
        self._readiness_sent = (ready, now)
        status = DiagnosticStatus(name=readiness_status_name(self.get_namespace(), self.get_name()),
                                  hardware_id=self.hardware_id(),
                                  level=DiagnosticStatus.OK if ready else DiagnosticStatus.WARN, message=text,
                                  values=[KeyValue(key=READINESS_KEY, value="true" if ready else "false")])
        array = DiagnosticArray()
        array.header.stamp = time_from_ns(self.diagnostics_stamp_ns())
        array.status = [status]
        self._diagnostics_pub.publish(array)

    def finish(self, result: int = 0) -> None:
        """Mark the run as over with exit code ``result``."""
        if not self.done.done():
            self.done.set_result(result)


@dataclass(frozen=True)
class NodeEntry:
    """What a node's ``main`` runs: the factory of its own process and the one to use when it
    shares a process and an executor with other nodes (:func:`composing`)."""

    factory: Callable[[], MarineNode]
    composed_factory: Callable[[], MarineNode]


_composition: list[NodeEntry] | None = None


@contextlib.contextmanager
def composing() -> Iterator[list[NodeEntry]]:
    """While active, :func:`run_node` starts nothing and appends its :class:`NodeEntry` to the
    yielded list (call a node's console-script ``main`` inside to learn what it runs)."""
    global _composition   # one switch for the mains of every node module
    previous, _composition = _composition, []
    try:
        yield _composition
    finally:
        _composition = previous


def exit_code_of(body: Callable[[], int]) -> int:
    """``body()``'s exit code, or the one its failure maps to (logged): 2 for invalid parameters, 1 for
    another :class:`MarineError`, 0 for SIGINT/SIGTERM (the context shut down)."""
    try:
        return body()
    except ParameterError as exc:
        rclpy.logging.get_logger("marine").fatal(f"invalid parameter: {exc}")
        return 2
    except MarineError as exc:
        rclpy.logging.get_logger("marine").fatal(str(exc))
        return 1
    except (KeyboardInterrupt, ExternalShutdownException):
        return 0


def run_node(factory: Callable[[], NodeT], args: Sequence[str] | None = None, *,
             spin: Callable[[NodeT], int] | None = None, ros_signal_handlers: bool = True,
             composed: Callable[[], NodeT] | None = None) -> int:
    """Create the node, ``spin`` it (default: an EventsExecutor until the node is done or shut
    down; returns the exit code), clean up; return the exit code (2 for invalid parameters).

    ``ros_signal_handlers=False`` leaves SIGINT/SIGTERM to handlers the caller installed.
    ``composed``: the factory to use instead of ``factory`` when the node runs beside others on one
    executor (a node whose ``spin`` is its own loop; default ``factory``).  Inside
    :func:`composing` nothing runs: the entry is recorded and 0 returned.
    """
    if _composition is not None:
        _composition.append(NodeEntry(factory, composed or factory))
        return 0
    argv = None if args is None else list(args)
    if ros_signal_handlers:
        rclpy.init(args=argv)
    else:
        rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    node: NodeT | None = None

    def body() -> int:
        nonlocal node
        node = factory()
        node.get_logger().info(version_line(node.get_name(), import_compiled=False))   # which run compiled
        return (spin or _spin_alone)(node)
    try:
        code = exit_code_of(body)
    finally:
        if node is not None:
            log_cpu_time(node.get_logger())
            node.destroy_node()
        rclpy.try_shutdown()
    return code


#: Wall seconds of one ``spin_until_future_complete`` call (it returns earlier once the future is done).
SPIN_SLICE_S = 0.1


def spin_until_done(executor: Any, done: Future) -> None:
    """Spin ``executor`` until ``done`` completes or the context shuts down (SIGINT/SIGTERM).

    One call per :data:`SPIN_SLICE_S` instead of one ``spin_once`` per event: the callbacks of a
    step run inside the executor without returning to Python's loop between them.
    """
    while rclpy.ok(context=executor.context) and not done.done():
        executor.spin_until_future_complete(done, timeout_sec=SPIN_SLICE_S)


def _spin_alone(node: MarineNode) -> int:
    executor = EventsExecutor()
    executor.add_node(node)
    spin_until_done(executor, node.done)
    return int(node.done.result()) if node.done.done() else 0


def published_message(publisher: Any, published: Any) -> Any:
    """The message object of what ``publisher.publish`` was given: the CDR bytes of a
    ``serialized=True`` builder deserialized into the publisher's type, a message as is
    (replay and tests read published outputs through this)."""
    if isinstance(published, bytes):
        return deserialize_message(published, publisher.msg_type)
    return published


def log_cpu_time(logger: Any) -> None:
    """Log the CPU time this process used (benchmarks read the line from the node logs)."""
    usage = resource.getrusage(resource.RUSAGE_SELF)
    logger.info(f"CPU time: {usage.ru_utime:.3f} s user, {usage.ru_stime:.3f} s system")

