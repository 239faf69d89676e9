"""Recorder node (console script ``recorder``): every topic of a run into a crash-safe MCAP bag.

Subscriptions are raw (the CDR bytes go to the bag without deserialization), reliable,
keep-last ``qos_depth`` (1000 by default, far above what a poll period ever queues).  Durability is
volatile by default, so volatile publishers (rclpy's default, ``ros2 topic pub``, other stacks)
are recorded as well as our transient-local ones.  ``durability: transient_local`` also takes the
history of transient-local publishers that DDS matched late, but misses volatile publishers
(``diagnostics`` is always volatile); the launcher chooses it for lock-step runs, whose publishers
are all ours.  Before step 0 (lock-step; real time when the launcher names the recorder in the plant's
``start_after_nodes``) the plant's start gate waits for the recorder's readiness (every node of
``start_peers`` discovered, every topic's subscription matched to every publisher the ROS graph knows,
those of incompatible QoS excepted, and with ``use_sim_time`` a matched ``/clock`` publisher: the graph may
know a peer node before its publishers), so the bag holds every step (docs/BAGS.md, "Recording").

Every ``diagnostics_period`` wall seconds, and at once when its state changes, the recorder
publishes its own ``diagnostics``: the number of topics, messages per topic, bytes written, chunk
flushes (chunks written to the OS), messages DDS reported lost (``dropped_messages``) and
publishers of incompatible QoS.

The node does not hand each message to an executor callback: every ``poll_period`` it takes what
all subscriptions hold, sorts that batch by receive time and writes it (11 messages per lock-step
step would otherwise cost Python's executor about one core).  Log time is the DDS receive time
(system clock), like ``ros2 bag record``; publish time is the DDS source timestamp; header stamps are
untouched.  With ``use_sim_time`` the log time is the sim time of the reception: the last
``/clock`` sample received before the message (the node's own clock only before the first); the
recorded ``/clock`` also sets the node clock, so rclpy's time source needs no subscription of its own.
Between polls an executor serves the node's parameter services.  SIGINT and SIGTERM
only set a flag; the loop then takes what DDS still delivers and closes the bag (last chunk,
index, metadata.yaml counts) outside the signal handler.

``offered_qos_profiles`` are what ``ros2 bag record`` stores: the profiles the topic's publishers offer
(:func:`offered_qos`, as the ROS graph knows them at the topic's first message; discovery tells no history
or depth, so those read ``unknown`` and 0).  Every topic is in ``metadata.yaml`` from the start with the
requested profile (``default_qos(qos_depth)``); its MCAP channel is registered at its first message with
the offered profiles, which replace the requested one in ``metadata.yaml`` at close.  A topic without a
message (or whose publishers the graph no longer knows then) keeps the requested profile, its channel
registered at close.

Composed (``RecorderNode(polled=False)``, :mod:`marine_tools.composed`): the recorder shares one
EventsExecutor with the scenario's other nodes; the messages of the process reach its callbacks
in-process (:mod:`marine_msgs_py.intra_process`: the CDR bytes the publisher serialized once, no
DDS), those of other processes through DDS (raw callbacks: the bytes only, no message info).
Receive time and publish time are then the system clock when the callback runs (in-process: in
the drain that follows the publishing callback); with ``use_sim_time`` the log time is the sim
time of the reception as above.  A 0.05 s wall timer sends readiness and diagnostics.

Parameters: ``output_dir`` (bag directory, must not exist; default ``out/bags/run_<UTC time>``),
``scenario_file`` (its content goes into the bag metadata), ``topics`` (default every standard topic,
relative names resolve in the node's namespace), ``topic_types`` (``topic=pkg/msg/Type`` entries for
topics beyond the standard ones or of another type: the launcher gives those of the scenario's
channels), ``chunk_size`` (bytes, 64-256 KiB), ``compression`` (zstd, lz4, none), ``max_file_size`` (bytes
after which the bag's file is closed and the next one started, rosbag2's ``max_bag_size``; 0: one file),
``qos_depth``, ``durability``, ``poll_period`` (s), ``diagnostics_period`` (wall s).
"""

from __future__ import annotations

import functools
import sys
import time
from collections.abc import Sequence
from typing import Any

import rclpy
import yaml
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from marine_bags.msgdefs import import_message_type
from marine_bags.writer import (
    DEFAULT_CHUNK_SIZE,
    DEFAULT_MAX_FILE_SIZE,
    MAX_CHUNK_SIZE,
    MIN_CHUNK_SIZE,
    BagWriter,
    StopFlag,
    default_qos,
    install_stop_handlers,
)
from marine_msgs_py.cdr import decode
from marine_msgs_py.conversions import ns_from_time
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.executables import answer_before_start, split_arguments
from marine_msgs_py.node_base import MarineNode, run_node
from marine_msgs_py.parameters import START_PEERS_PARAMETER, ParameterSpec, resolve_parameters
from marine_msgs_py.topics import ALL_TOPICS, CLOCK, DIAGNOSTICS, TOPIC_TYPES

__all__ = ["INFINITE_DURATION", "RECORDER_PARAMETERS", "RecorderNode", "drain", "main", "offered_qos", "qos_entry",
           "record"]

#: How often the main loop lets the executor serve parameter services (wall seconds).
SERVICE_PERIOD_S = 0.2
#: Composed: wall seconds between two :meth:`RecorderNode.tick` (readiness, diagnostics).
COMPOSED_TICK_S = 0.05

RECORDER_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("output_dir", "", "bag directory to create (empty: out/bags/run_<UTC time>)"),
    ParameterSpec("scenario_file", "", "scenario YAML whose content is stored in the bag metadata"),
    ParameterSpec("topics", tuple(ALL_TOPICS),
                  "topics to record (relative names resolve in the namespace; 'diagnostics' is /diagnostics)"),
    ParameterSpec("topic_types", ("",),
                  "extra or changed topic types as 'topic=pkg/msg/Type' (the launcher gives those of the "
                  "scenario's channels); empty entries ignored"),
    ParameterSpec("chunk_size", DEFAULT_CHUNK_SIZE, "MCAP chunk size in bytes (a crash loses at most one chunk)",
                  minimum=MIN_CHUNK_SIZE, maximum=MAX_CHUNK_SIZE),
    ParameterSpec("compression", "zstd", "chunk compression: zstd, lz4 or none"),
    ParameterSpec("max_file_size", DEFAULT_MAX_FILE_SIZE,
                  "bytes after which the bag's .mcap is closed and the next one started (bounds the memory of "
                  "its chunk index); 0: one file", minimum=0),
    ParameterSpec("qos_depth", 1000, "keep-last depth of every subscription", minimum=1, maximum=100000),
    ParameterSpec("durability", "volatile", "subscription durability: volatile (matches every publisher) or "
                  "transient_local (only transient-local publishers, with their history)"),
    ParameterSpec("diagnostics_period", 1.0, "wall seconds between two diagnostics messages", 0.01, 3600.0),
    START_PEERS_PARAMETER,
    ParameterSpec("poll_period", 0.005, "wall seconds between takes of every subscription's queue",
                  minimum=0.0005, maximum=0.1),
)

#: How rosbag2 stores an infinite QoS duration (rclpy's ``Infinite``: 2**63 - 1 ns).
INFINITE_DURATION = {"sec": 2147483647, "nsec": 4294967295}
_INFINITE_FROM_NS = INFINITE_DURATION["sec"] * 1_000_000_000


def _duration(duration: Duration) -> dict[str, int]:
    """``{sec, nsec}`` of a QoS duration; 2**31 - 1 s or more is :data:`INFINITE_DURATION`."""
    ns = duration.nanoseconds
    if ns >= _INFINITE_FROM_NS:
        return dict(INFINITE_DURATION)
    sec, nsec = divmod(ns, 1_000_000_000)
    return {"sec": sec, "nsec": nsec}


def qos_entry(profile: QoSProfile) -> dict[str, Any]:
    """The rosbag2 v9 ``offered_qos_profiles`` entry of ``profile`` (policies by their rclpy names in lower case:
    ``keep_last``, ``unknown``, ``transient_local``, ...; the shape of :func:`~marine_bags.writer.default_qos`)."""
    return {
        "history": profile.history.name.lower(), "depth": int(profile.depth),
        "reliability": profile.reliability.name.lower(), "durability": profile.durability.name.lower(),
        "deadline": _duration(profile.deadline), "lifespan": _duration(profile.lifespan),
        "liveliness": profile.liveliness.name.lower(),
        "liveliness_lease_duration": _duration(profile.liveliness_lease_duration),
        "avoid_ros_namespace_conventions": bool(profile.avoid_ros_namespace_conventions),
    }


def offered_qos(node: Node, topic: str) -> list[dict[str, Any]]:
    """What the publishers of ``topic`` that ``node`` knows offer: one :func:`qos_entry` per publisher, sorted by
    its YAML text (not in discovery order); [] if none is known."""
    entries = [qos_entry(info.qos_profile) for info in node.get_publishers_info_by_topic(topic)]
    return sorted(entries, key=lambda entry: yaml.safe_dump(entry, sort_keys=False))


def _topic_types(entries: Sequence[str]) -> dict[str, str]:
    """``{topic: type}`` of ``topic=pkg/msg/Type`` entries (ParameterError on a malformed one)."""
    out = {}
    for entry in entries:
        if not entry:
            continue
        topic, sep, msgtype = entry.partition("=")
        if not sep or not topic or msgtype.count("/") != 2:
            msg = f"parameter 'topic_types' entry {entry!r} must read 'topic=pkg/msg/Type'"
            raise ParameterError(msg)
        out[topic] = msgtype
    return out


def _absolute_diagnostics(topics: Sequence[str]) -> list[str]:
    """``topics`` with ``diagnostics`` read as ``/diagnostics``, where every node publishes its statuses (the
    name scenarios written before diagnostics went absolute give; both were one topic in the root namespace)."""
    return [DIAGNOSTICS if topic == DIAGNOSTICS.lstrip("/") else topic for topic in topics]


class RecorderNode(MarineNode):
    """Subscribe raw to the configured topics and write every message to a :class:`BagWriter`."""

    def __init__(self, *, polled: bool = True, **kwargs: Any) -> None:
        """``polled``: :func:`record` takes the messages (own process); False: the executor hands
        them to the callbacks (composed with other nodes), a wall timer calls :meth:`tick`."""
        super().__init__("recorder", RECORDER_PARAMETERS, **kwargs)
        params = resolve_parameters(RECORDER_PARAMETERS, self.parameters)
        self.topic_types = {**TOPIC_TYPES, **_topic_types(params["topic_types"])}
        topics = _absolute_diagnostics(params["topics"])
        for topic in topics:
            if topic not in self.topic_types:
                msg = (f"parameter 'topics' = {list(params['topics'])!r}: {topic!r} is not a standard topic "
                       f"({list(ALL_TOPICS)}) nor given in 'topic_types' (the launcher gives the type of every "
                       f"topic of the scenario's nodes)")
                raise ParameterError(msg)
        output = params["output_dir"] or time.strftime("out/bags/run_%Y%m%dT%H%M%SZ", time.gmtime())
        depth = int(params["qos_depth"])
        self.poll_period = float(params["poll_period"])
        durabilities = {"transient_local": DurabilityPolicy.TRANSIENT_LOCAL, "volatile": DurabilityPolicy.VOLATILE}
        if params["durability"] not in durabilities:
            msg = f"parameter 'durability' = {params['durability']!r} must be one of {list(durabilities)}"
            raise ParameterError(msg)
        self.qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                              reliability=ReliabilityPolicy.RELIABLE, durability=durabilities[params["durability"]])
        volatile_qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                                  reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
        self.writer = BagWriter(output, chunk_size=int(params["chunk_size"]), compression=params["compression"],
                                max_file_size=int(params["max_file_size"]),
                                scenario_file=params["scenario_file"] or None,
                                custom_data={"marine.recorder_node": self.get_fully_qualified_name()})
        self.writer.open()
        self._subscriptions_by_topic: dict[str, Any] = {}
        self.dropped_messages = 0
        self.diagnostics_period = float(params["diagnostics_period"])
        self._next_diagnostics_wall = time.monotonic()
        self._sim_time_ns: int | None = None   # last /clock received (log time with use_sim_time)
        for topic in topics:
            msgtype = self.topic_types[topic]
            events = SubscriptionEventCallbacks(
                incompatible_qos=self.guard(functools.partial(self.on_incompatible_qos, topic), "qos event"),
                message_lost=self.guard(self.on_message_lost, "lost event"))
            sub = self.create_subscription(import_message_type(msgtype), topic, self._callback_for(topic),
                                           volatile_qos if topic == DIAGNOSTICS else self.qos, raw=True,
                                           event_callbacks=events)
            name = sub.topic_name  # fully qualified, as ros2 bag stores it
            self.writer.add_topic(name, msgtype, qos=[default_qos(depth)], deferred=True)
            self._subscriptions_by_topic[topic] = (sub, name)
        # the recorded /clock drives the node clock: no second /clock subscription for rclpy's time source
        self._clock_follows_recorded = CLOCK in self._subscriptions_by_topic and self.clock_from_received_stamps()
        self.get_logger().info(f"recording {len(self._subscriptions_by_topic)} topics to {self.writer.path}")
        self.start_readiness_reports()
        if not polled:
            self._tick_timer = self.create_timer(COMPOSED_TICK_S, self.tick,
                                                 clock=Clock(clock_type=ClockType.STEADY_TIME))

    # --- health -----------------------------------------------------------------------------
    def on_message_lost(self, event: Any) -> None:
        """DDS reports samples lost before the recorder took them."""
        self.dropped_messages += int(event.total_count_change)
        self.publish_health_if_changed(self.diagnostics_stamp_ns())

    def readiness(self) -> tuple[bool, str]:
        """Ready when every node of ``start_peers`` is discovered and every subscription matched
        every publisher the ROS graph knows on its topic (those whose QoS it cannot match excepted); with
        ``use_sim_time`` also once ``/clock`` has a matched publisher: the graph can know a peer node before
        any of its publishers, and the run's clock comes from the plant, whose other outputs DDS announces
        with it."""
        missing = self.missing_peers()
        if self._clock_follows_recorded:
            clock_subscription, _ = self._subscriptions_by_topic[CLOCK]
            if self.matched_publisher_count(clock_subscription) < 1:
                missing.append(f"{CLOCK} (its publisher)")
        for sub, name in self._subscriptions_by_topic.values():
            known = self.count_publishers(name) - self.incompatible_publishers.get(sub.topic_name, 0)
            if (matched := self.matched_publisher_count(sub)) < known:
                missing.append(f"{name} ({matched} of {known} publishers)")
        return (not missing, "waiting for " + ", ".join(missing) if missing else "ready: every publisher matched")

    def update_health(self) -> None:
        """Refresh the recorder's counters in the health flags (what its diagnostics report)."""
        flags = self.health.flags
        flags["topics"] = str(len(self._subscriptions_by_topic))
        for topic, count in self.writer.counts.items():
            flags[f"messages/{topic}"] = str(count)
        flags["messages"] = str(self.writer.message_count)
        flags["bytes_written"] = str(self.writer.bytes_written)
        flags["chunk_flushes"] = str(self.writer.chunk_flushes)
        flags["dropped_messages"] = str(self.dropped_messages)

    def health_level(self) -> tuple[bytes, str]:
        """WARN once DDS reported lost messages, else the counters' level."""
        if self.dropped_messages:
            return DiagnosticStatus.WARN, f"{self.dropped_messages} messages lost before they were recorded"
        level, text = super().health_level()
        return level, (f"recording {self.writer.message_count} messages on {len(self._subscriptions_by_topic)} topics"
                       if text == "ok" else text)

    def health_state(self) -> tuple[Any, ...]:
        return (*super().health_state(), bool(self.dropped_messages))

    def diagnostics_stamp_ns(self) -> int:
        """The last recorded ``/clock`` with ``use_sim_time``, else the node's clock."""
        if self.ros_clock().ros_time_is_active and self._sim_time_ns is not None:
            return self._sim_time_ns
        return super().diagnostics_stamp_ns()

    def publish_diagnostics(self, stamp_ns: int, **kwargs: Any) -> None:
        self.update_health()
        super().publish_diagnostics(stamp_ns, **kwargs)

    def tick(self) -> None:
        """Periodic work of the record loop: readiness before the run, diagnostics every period."""
        if self._readiness_timer is not None:
            self.report_readiness()
            if self._sim_time_ns is not None:
                self.stop_readiness_reports()    # the run has started
        now = time.monotonic()
        if now >= self._next_diagnostics_wall:
            self._next_diagnostics_wall = now + self.diagnostics_period
            self.publish_diagnostics(self.diagnostics_stamp_ns())

    def _callback_for(self, topic: str) -> Any:
        """The subscription callback of ``topic``: the bytes only (what rclpy's EventsExecutor
        passes); receive and publish time are the system clock at the call."""
        def callback(data: bytes) -> None:
            now = time.time_ns()
            self.on_message(topic, data, {"received_timestamp": now, "source_timestamp": now})
        return callback

    def _log_time(self, info: Any) -> int:
        """DDS receive time (system clock); with use_sim_time the sim time of the reception: the
        last ``/clock`` sample received before it (the node's clock until the first one)."""
        if self.ros_clock().ros_time_is_active:
            return self._sim_time_ns if self._sim_time_ns is not None else self.get_clock().now().nanoseconds
        if isinstance(info, dict) and info.get("received_timestamp"):
            return int(info["received_timestamp"])
        return self.get_clock().now().nanoseconds

    def on_message(self, topic: str, data: bytes, info: Any = None) -> None:
        """Write one serialized message of ``topic`` (public so tests can call it); the topic's first one
        registers its channel with the profiles its publishers offer (:func:`offered_qos`)."""
        if topic == CLOCK:
            try:
                self._sim_time_ns = ns_from_time(decode(TOPIC_TYPES[CLOCK], data).clock)
                if self._clock_follows_recorded:
                    self.set_sim_time(self._sim_time_ns)
            except ValueError:   # MessageRejected, UnsupportedEncapsulation: recorded as is, clock kept
                pass
        publish_time = info.get("source_timestamp") if isinstance(info, dict) else None
        name = self._subscriptions_by_topic[topic][1]
        if self.writer.is_deferred(name):    # the first message: its publishers are discovered by now
            self.writer.start_channel(name, offered_qos(self, name) or None)
        self.writer.write(name, data, self._log_time(info), publish_time)

    def take_available(self) -> int:
        """Take every message the subscriptions hold and write them in DDS receive order; return the count."""
        batch: list[tuple[int, int, str, bytes, Any]] = []
        for topic, (sub, _) in self._subscriptions_by_topic.items():
            with sub.handle:
                while (taken := sub.handle.take_message(sub.msg_type, True)) is not None:
                    data, info = taken
                    received = info.get("received_timestamp", 0) if isinstance(info, dict) else 0
                    batch.append((received, len(batch), topic, data, info))
        batch.sort()
        for _, _, topic, data, info in batch:
            self.on_message(topic, data, info)
        return len(batch)

    def close_bag(self) -> None:
        """Finish the bag (idempotent)."""
        if not self.writer.closed:
            self.writer.close()
            self.get_logger().info(f"closed {self.writer.path}: {self.writer.message_count} messages")

    def destroy_node(self) -> None:
        self.close_bag()
        super().destroy_node()


def record(executor: SingleThreadedExecutor, node: RecorderNode, stop: StopFlag) -> None:
    """Until ``stop``: take and write every ``poll_period``; let the executor serve services between."""
    next_service = time.monotonic()
    while not stop.is_set() and rclpy.ok():
        node.take_available()
        node.tick()
        if time.monotonic() >= next_service:
            executor.spin_once(timeout_sec=0.0)
            next_service = time.monotonic() + SERVICE_PERIOD_S
        stop.wait(node.poll_period)


def drain(node: RecorderNode, *, quiet_s: float = 0.2, limit_s: float = 2.0) -> None:
    """After a stop request, take what the subscriptions still receive until nothing arrived for
    ``quiet_s`` (at most ``limit_s``), so a SIGINT right after the last publish loses nothing
    that DDS delivers."""
    deadline = time.monotonic() + limit_s
    quiet_since = time.monotonic()
    while rclpy.ok() and time.monotonic() < deadline and time.monotonic() - quiet_since < quiet_s:
        if node.take_available():
            quiet_since = time.monotonic()
        time.sleep(node.poll_period)


def _usage() -> str:
    lines = ["usage: ros2 run marine_bags recorder [--help] [--version] [--ros-args -p NAME:=VALUE ...]",
             "Records every topic of a run into a crash-safe MCAP bag.", "parameters:"]
    for spec in RECORDER_PARAMETERS:
        lines.append(f"  {spec.name} = {spec.default!r}\n      {spec.description}")
    return "\n".join(lines)


def main(args: Sequence[str] | None = None) -> int:
    """Console script ``recorder``; returns the exit code (2 for invalid parameters).  ``--help`` and
    ``--version`` answer without recording."""
    argv = list(sys.argv[1:] if args is None else args)
    answered = answer_before_start("marine_bags/recorder", split_arguments(argv)[0], _usage)
    if answered is not None:
        return answered
    stop = install_stop_handlers()

    def spin(node: RecorderNode) -> int:
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        record(executor, node, stop)
        drain(node)
        return 0
    return run_node(RecorderNode, args, spin=spin, ros_signal_handlers=False,
                    composed=functools.partial(RecorderNode, polled=False))


if __name__ == "__main__":
    raise SystemExit(main())
