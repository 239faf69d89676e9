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
nodes follow the bag.  Publishers are reliable and transient-local, keep-last ``--qos-depth``
(compatible with the lock-step subscribers of our nodes and with volatile ones);
``--wait-for TOPIC`` holds the start until that topic has a subscriber, ``--delay`` adds wall
seconds before the first message.  At the end every publisher waits until its messages are
acknowledged.
"""

from __future__ import annotations

import argparse
import struct
import sys
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from marine_bags import BagReader
from marine_bags.errors import BagError
from marine_bags.msgdefs import import_message_type
from marine_msgs_py.errors import MarineError

__all__ = ["PlayError", "PlayResult", "main", "play_bag", "playback_schedule"]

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


def _parse_map(items: Sequence[str]) -> dict[str, str]:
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
             qos_depth: int = 1000, wait_for: Sequence[str] = (), wait_timeout: float = 30.0,
             delay: float = 0.0, node_name: str = "marine_play") -> PlayResult:
    """Publish the bag's messages (see the module docstring); returns when all are acknowledged."""
    import rclpy
    from rclpy.duration import Duration
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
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
        schedule = playback_schedule(reader, chosen)
        wait_topics = {reader.resolve(t) for t in wait_for}
    mapping = dict(topic_map or {})
    qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=qos_depth, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    context = rclpy.Context()
    rclpy.init(context=context, signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node(node_name, context=context)
    try:
        pubs = {t: node.create_publisher(import_message_type(types[t]), mapping.get(t, t), qos) for t in chosen}
        clock_pub = None
        if clock and CLOCK_TOPIC not in pubs:
            clock_pub = node.create_publisher(Clock, mapping.get(CLOCK_TOPIC, CLOCK_TOPIC), qos)
        waits = [p for t, p in pubs.items() if t in wait_topics]
        deadline = time.monotonic() + wait_timeout
        while any(p.get_subscription_count() == 0 for p in waits):
            if time.monotonic() > deadline:
                missing = [p.topic_name for p in waits if p.get_subscription_count() == 0]
                msg = f"no subscriber on {missing} within {wait_timeout} s"
                raise PlayError(msg)
            time.sleep(0.01)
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


def main(argv: Iterable[str] | None = None) -> int:
    """``marine-play BAG [--rate R] [--topics ...] [--topic-map old=new ...]``."""
    parser = argparse.ArgumentParser(prog="marine-play", description=__doc__.split("\n\n")[0])
    parser.add_argument("bag", help="rosbag2 MCAP directory (or .mcap file)")
    parser.add_argument("--rate", type=float, default=1.0,
                        help="playback rate: sim seconds per wall second (default 1)")
    parser.add_argument("--topics", nargs="+", default=None, help="only these topics (default: every recorded one)")
    parser.add_argument("--exclude", nargs="+", default=[], help="leave these topics out")
    parser.add_argument("--topic-map", nargs="+", default=[], metavar="OLD=NEW", help="publish OLD as NEW")
    parser.add_argument("--no-clock", action="store_true", help="do not generate /clock when the bag's is not played")
    parser.add_argument("--qos-depth", type=int, default=1000, help="keep-last depth of every publisher (default 1000)")
    parser.add_argument("--wait-for", nargs="+", default=[], metavar="TOPIC",
                        help="start only when these topics have a subscriber")
    parser.add_argument("--delay", type=float, default=0.0, help="wall seconds to wait before the first message")
    args = parser.parse_args(None if argv is None else list(argv))
    try:
        result = play_bag(args.bag, rate=args.rate, topics=args.topics, exclude=args.exclude,
                          topic_map=_parse_map(args.topic_map), clock=not args.no_clock, qos_depth=args.qos_depth,
                          wait_for=args.wait_for, delay=args.delay)
    except (MarineError, BagError) as exc:
        print(f"marine-play: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    topics = ", ".join(f"{t} {n}" for t, n in sorted(result.per_topic.items()))
    print(f"marine-play: {result.messages} messages in {result.wall_time:.2f} s wall "
          f"(sim/wall {result.rate:.2f}x): {topics}" + (f"; /clock generated {result.clock_generated}"
                                                        if result.clock_generated else ""), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
