"""Republish a recorded bag on ROS topics, paced by the recorded stamps (like ``ros2 bag play``).

``marine-play BAG [--rate R] [--topics T ...] [--exclude T ...] [--topic-map old=new ...]``
publishes the recorded CDR bytes as they are (rclpy's ``Publisher.publish(bytes)``: nothing is
deserialized), in stamp order: the header stamp (``/clock``: its ``clock``) is read from the first
eight bytes after the CDR encapsulation header of every message whose type starts with a
``std_msgs/Header`` or a ``builtin_interfaces/Time``; messages without one keep the previous
stamp.  Ties go in the order they were published (DDS source timestamp).  A message stamped s is
sent ``(s - s_0) / R`` wall seconds after the first one.

``/clock`` is republished as recorded when it is in the bag and selected; otherwise (unless
``--no-clock``) a ``rosgraph_msgs/Clock`` is published at every new stamp, so ``use_sim_time``
nodes follow the bag.  Each topic is published with the QoS recorded in the bag, as a stock
``ros2 bag play`` does (:func:`recorded_qos` of its ``offered_qos_profiles``: reliability,
durability, history and depth, a depth discovery did not record (0) read as 1000; reliable only if every
recorded publisher was, transient-local only if every one was); ``--qos-depth`` overrides the depth, and a
topic without a recorded profile (and the generated ``/clock``) gets rclpy's default (reliable, volatile, keep-last 10);
``--wait-for TOPIC`` holds the start until that topic has a subscriber; ``--wait-ready NODE`` until
that node of ours reports ready on ``diagnostics`` (its ``<node>/start`` status: its own
subscriptions matched, which the player cannot see from its side); ``--delay`` adds wall
seconds before the first message.  At the end every publisher waits until its messages are
acknowledged.

The player's node is ``marine_play`` (``node_name``).  A node whose command inputs are arbitrated
(``command_sources``, docs/FAULTS.md, "Command arbitration") takes the player's messages on them only if it
names the player (``command_sources:=[wrench/command=marine_play]``); a bag's scenario carries no
``command_sources``, so a node started from it takes them as they are.
"""

from __future__ import annotations

import struct
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from marine_bags import BagReader
from marine_bags.msgdefs import import_message_type
from marine_msgs_py.errors import MarineError

__all__ = ["PlayError", "PlayResult", "parse_map", "play_bag", "playback_schedule", "recorded_qos"]

CLOCK_TOPIC = "/clock"
_STAMP = struct.Struct("<iI")
_STAMP_BE = struct.Struct(">iI")
_STAMPED_FIRST_FIELDS = ("std_msgs/Header", "builtin_interfaces/Time")


class PlayError(MarineError):
    """A bag that cannot be played as asked (unknown topic, bad mapping, bad rate)."""


@dataclass(frozen=True)
class PlayResult:
    """What one playback did."""

    messages: int
    per_topic: Mapping[str, int]      # published topic name -> messages
    clock_generated: int              # generated /clock messages (0 when the bag's own /clock is played)
    first_stamp_ns: int
    last_stamp_ns: int
    wall_time: float

    @property
    def rate(self) -> float:
        """Sim seconds played per wall second."""
        return (self.last_stamp_ns - self.first_stamp_ns) * 1e-9 / self.wall_time if self.wall_time > 0 else 0.0


def _has_stamp_first(msg_class: Any) -> bool:
    fields = list(msg_class.get_fields_and_field_types().values())
    return bool(fields) and fields[0] in _STAMPED_FIRST_FIELDS


def cdr_stamp_ns(data: bytes) -> int:
    """Header stamp of a CDR message whose first field is a Header or a Time (no deserialization)."""
    unpack = _STAMP.unpack_from if data[1:2] == b"\x01" else _STAMP_BE.unpack_from
    sec, nanosec = unpack(data, 4)
    return sec * 1_000_000_000 + nanosec


def playback_schedule(reader: BagReader, topics: Iterable[str]) -> list[tuple[int, int, str, bytes]]:
    """``(stamp_ns, publish_time_ns, topic, cdr)`` of ``topics``, in stamp order (no deserialization)."""
    wanted = [reader.resolve(t) for t in topics]
    stamped = {t: _has_stamp_first(import_message_type(reader.topics[t])) for t in wanted}
    out = []
    last = 0
    for m in reader.messages(wanted):
        if stamped[m.topic] and len(m.data) >= 12:
            last = cdr_stamp_ns(m.data)
        out.append((last, m.publish_time_ns, m.topic, m.data))
    out.sort(key=lambda x: (x[0], x[1]))
    return out


#: The keep-last depth of a recorded profile whose depth discovery did not carry (0): our outputs' ``qos_depth``.
UNKNOWN_DEPTH = 1000


def recorded_qos(profiles: Sequence[Mapping[str, Any]], depth: int | None = None) -> Any:
    """The QoSProfile ``ros2 bag play`` publishes a topic with, from its recorded rosbag2
    ``offered_qos_profiles``: one profile (or several that agree) as it is; several that differ:
    reliable only if all are, transient-local only if all are, keep-last the largest depth.
    ``depth`` overrides the depth; no profile gives rclpy's default (reliable, volatile, depth 10)."""
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    if not profiles:
        return QoSProfile(depth=depth or 10)
    reliable = all(str(p.get("reliability", "reliable")) == "reliable" for p in profiles)
    transient = all(str(p.get("durability", "volatile")) == "transient_local" for p in profiles)
    keep_all = all(str(p.get("history", "keep_last")) == "keep_all" for p in profiles)
    # discovery carries no history depth (a recorded publisher shows depth 0): then the depth our own outputs
    # offer, so a reliable player keeps what a slow subscriber has not acknowledged yet
    recorded_depth = max(int(p.get("depth", 0) or UNKNOWN_DEPTH) for p in profiles)
    return QoSProfile(
        history=HistoryPolicy.KEEP_ALL if keep_all else HistoryPolicy.KEEP_LAST,
        depth=depth or recorded_depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if transient else DurabilityPolicy.VOLATILE,
    )


def _wait_until_ready(node: Any, names: Sequence[str], deadline: float) -> None:
    """Spin ``node`` until each of ``names`` (nodes of its namespace) reported ``ready`` in its readiness status."""
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile

    from marine_msgs_py.node_base import READINESS_KEY, readiness_status_name
    from marine_msgs_py.topics import DIAGNOSTICS

    ready: set[str] = set()
    awaited = {readiness_status_name(node.get_namespace(), n): n for n in names}

    def on_diagnostics(msg: DiagnosticArray) -> None:
        for status in msg.status:
            if status.name in awaited and any(kv.key == READINESS_KEY and kv.value == "true" for kv in status.values):
                ready.add(awaited[status.name])

    sub = node.create_subscription(DiagnosticArray, DIAGNOSTICS, on_diagnostics, QoSProfile(depth=100))
    executor = SingleThreadedExecutor(context=node.context)
    executor.add_node(node)
    try:
        while set(names) - ready:
            if time.monotonic() > deadline:
                msg = f"nodes {sorted(set(names) - ready)} did not report ready in time"
                raise PlayError(msg)
            executor.spin_once(timeout_sec=0.05)
    finally:
        executor.remove_node(node)
        executor.shutdown()
        node.destroy_subscription(sub)


def parse_map(items: Sequence[str]) -> dict[str, str]:
    mapping = {}
    for item in items:
        old, sep, new = item.partition("=")
        if not sep or not old or not new:
            msg = f"--topic-map {item!r}: expected old=new"
            raise PlayError(msg)
        mapping[old if old.startswith("/") else "/" + old] = new
    return mapping


def play_bag(bag: str | Path, *, rate: float = 1.0, topics: Sequence[str] | None = None,
             exclude: Sequence[str] = (), topic_map: Mapping[str, str] | None = None, clock: bool = True,
             qos_depth: int | None = None, wait_for: Sequence[str] = (), wait_timeout: float = 30.0,
             delay: float = 0.0, wait_ready: Sequence[str] = (), node_name: str = "marine_play") -> PlayResult:
    """Publish the bag's messages (see the module docstring); returns when all are acknowledged."""
    import rclpy
    from rclpy.duration import Duration
    from rclpy.signals import SignalHandlerOptions
    from rosgraph_msgs.msg import Clock

    if not rate > 0.0:
        msg = f"--rate {rate} must be > 0"
        raise PlayError(msg)
    with BagReader(bag) as reader:
        counts = reader.counts()
        chosen = [reader.resolve(t) for t in topics] if topics else [t for t, n in counts.items() if n]
        excluded = {reader.resolve(t) for t in exclude}
        chosen = [t for t in chosen if t not in excluded]
        types = {t: reader.topics[t] for t in chosen}
        offered = {t: reader.offered_qos(t) for t in chosen}
        schedule = playback_schedule(reader, chosen)
        wait_topics = {reader.resolve(t) for t in wait_for}
    mapping = dict(topic_map or {})
    context = rclpy.Context()
    rclpy.init(context=context, signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node(node_name, context=context)
    try:
        pubs = {t: node.create_publisher(import_message_type(types[t]), mapping.get(t, t),
                                         recorded_qos(offered[t], qos_depth)) for t in chosen}
        clock_pub = None
        if clock and CLOCK_TOPIC not in pubs:
            clock_pub = node.create_publisher(Clock, mapping.get(CLOCK_TOPIC, CLOCK_TOPIC), recorded_qos((), qos_depth))
        waits = [p for t, p in pubs.items() if t in wait_topics]
        deadline = time.monotonic() + wait_timeout
        while any(p.get_subscription_count() == 0 for p in waits):
            if time.monotonic() > deadline:
                missing = [p.topic_name for p in waits if p.get_subscription_count() == 0]
                msg = f"no subscriber on {missing} within {wait_timeout} s"
                raise PlayError(msg)
            time.sleep(0.01)
        if wait_ready:
            _wait_until_ready(node, wait_ready, deadline)
        if delay > 0:
            time.sleep(delay)
        per_topic = {pubs[t].topic_name: 0 for t in chosen}
        generated = 0
        start = time.monotonic()
        first = schedule[0][0] if schedule else 0
        last_clock = None
        for stamp, _, topic, data in schedule:
            due = start + (stamp - first) * 1e-9 / rate
            pause = due - time.monotonic()
            if pause > 0:
                time.sleep(pause)
            if clock_pub is not None and stamp != last_clock:
                last_clock = stamp
                message = Clock()
                message.clock.sec, message.clock.nanosec = divmod(stamp, 1_000_000_000)
                clock_pub.publish(message)
                generated += 1
            pub = pubs[topic]
            pub.publish(data)
            per_topic[pub.topic_name] += 1
        for pub in [*pubs.values(), *([clock_pub] if clock_pub else [])]:
            pub.wait_for_all_acked(Duration(seconds=5.0))
        wall = time.monotonic() - start
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=context)
    return PlayResult(messages=len(schedule), per_topic=per_topic, clock_generated=generated,
                      first_stamp_ns=first, last_stamp_ns=schedule[-1][0] if schedule else 0, wall_time=wall)
