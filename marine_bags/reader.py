"""The one bag reader of the project: rosbag2 MCAP directories or bare ``.mcap`` files.

Opening a bag validates it (:mod:`marine_bags.mcap_scan`: every CRC, the footer); problems raise
:class:`~marine_bags.errors.BagError` naming the file and what is wrong: truncated ``.mcap`` (a
writer that did not close it), CRC mismatch (a flipped byte), missing ``metadata.yaml``, unknown
message type.  ``allow_truncated=True`` reads every complete chunk of a truncated file.

Messages come out in log-time order (the recorder's receive time); header stamps are untouched.
``topic_map`` renames topics of bags from other stacks (``{"/xauv/odom": "odom"}``); a topic can
be asked for with or without its leading ``/``.  :meth:`BagReader.columns` gives numpy columns
straight from the CDR bytes (:mod:`marine_bags.cdr_columns`).

The scan and check names (``check_bag``, ``find_mcap``, ``load_metadata``, ``scan_mcap``,
``CheckReport``, ``McapScan``) are re-exported here for existing callers.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from marine_bags.cdr_columns import columns_of_payloads, field_definitions
from marine_bags.errors import BagError
from marine_bags.mcap_scan import CheckReport, McapScan, check_bag, find_mcap, load_metadata, scan_mcap
from marine_bags.msgdefs import import_message_type

__all__ = [
    "BagMessage", "BagReader", "CheckReport", "McapScan", "check_bag", "find_mcap", "load_metadata", "scan_mcap",
    "stamp_ns",
]


def stamp_ns(msg: Any) -> int | None:
    """Header stamp (or ``Clock.clock``) of a deserialized message in ns, None if it has neither."""
    t = getattr(getattr(msg, "header", None), "stamp", None)
    if t is None:
        t = getattr(msg, "clock", None)
    if t is None:
        return None
    return int(t.sec) * 1_000_000_000 + int(t.nanosec)


@dataclass(frozen=True)
class BagMessage:
    """One message: topic (after ``topic_map``), type, times (ns) and CDR payload."""

    topic: str
    msgtype: str
    log_time_ns: int
    publish_time_ns: int
    data: bytes

    def deserialize(self) -> Any:
        """The rclpy message object (BagError if the type is not installed)."""
        from rclpy.serialization import deserialize_message
        return deserialize_message(self.data, import_message_type(self.msgtype))


class BagReader:
    """Read a rosbag2 MCAP directory or a bare ``.mcap``; CRCs are validated when it opens.

    A directory must have ``metadata.yaml`` (``require_metadata=False`` relaxes that).
    """

    def __init__(self, path: str | os.PathLike[str], *, topic_map: Mapping[str, str] | None = None,
                 allow_truncated: bool = False, require_metadata: bool = True) -> None:
        self.path = Path(path)
        self.metadata: dict[str, Any] = (load_metadata(self.path, required=require_metadata)
                                         if self.path.is_dir() else {})
        self.mcap_path = find_mcap(self.path)
        self._scan = scan_mcap(self.mcap_path, allow_truncated=allow_truncated)
        self.truncated = not self._scan.complete
        self._map = dict(topic_map or {})
        self._types: dict[str, str] = {}
        self._by_channel: dict[int, tuple[str, str]] = {}
        for cid, ch in self._scan.channels.items():
            schema = self._scan.schemas.get(ch.schema_id)
            msgtype = schema.name if schema is not None else ""
            if ch.message_encoding != "cdr":
                continue
            topic = self._map.get(ch.topic, ch.topic)
            self._by_channel[cid] = (topic, msgtype)
            self._types[topic] = msgtype
        order = sorted(range(len(self._scan.messages)), key=lambda i: self._scan.messages[i].log_time)
        self._order = order
        self._defs_cache: dict[str, Mapping[str, Any]] = {}

    def __enter__(self) -> BagReader:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        self._scan.messages.clear()

    # -- what is in the bag -----------------------------------------------------------------
    @property
    def topics(self) -> dict[str, str]:
        """``{topic: msgtype}`` (topic names after ``topic_map``)."""
        return dict(self._types)

    @property
    def custom_data(self) -> dict[str, str]:
        """rosbag2 ``custom_data`` (from metadata.yaml, else the MCAP ``marine`` metadata record)."""
        data = self.metadata.get("custom_data") or {}
        if data:
            return {str(k): str(v) for k, v in data.items()}
        for record in self._scan.metadata:
            if record.name == "marine":
                return dict(record.metadata)
        return {}

    @property
    def message_count(self) -> int:
        return sum(1 for m in self._scan.messages if m.channel_id in self._by_channel)

    def counts(self) -> dict[str, int]:
        out = {t: 0 for t in self._types}
        for m in self._scan.messages:
            entry = self._by_channel.get(m.channel_id)
            if entry is not None:
                out[entry[0]] += 1
        return out

    def offered_qos(self, topic: str) -> list[dict[str, Any]]:
        """The rosbag2 ``offered_qos_profiles`` recorded for ``topic`` (channel metadata, else
        metadata.yaml); [] when the bag has none."""
        name = self.resolve(topic)
        for cid, (mapped, _) in self._by_channel.items():
            text = self._scan.channels[cid].metadata.get("offered_qos_profiles") if mapped == name else None
            if text:
                profiles = yaml.safe_load(text)
                return [dict(p) for p in profiles] if isinstance(profiles, list) else []
        for entry in self.metadata.get("topics_with_message_count", []):
            meta = entry.get("topic_metadata", {})
            if self._map.get(meta.get("name"), meta.get("name")) == name:
                profiles = meta.get("offered_qos_profiles")
                if isinstance(profiles, str):
                    profiles = yaml.safe_load(profiles)
                return [dict(p) for p in profiles or []]
        return []

    def resolve(self, topic: str) -> str:
        """The bag's name for ``topic`` (``odom`` finds ``/odom``); BagError if absent."""
        if topic in self._types:
            return topic
        alt = topic[1:] if topic.startswith("/") else "/" + topic
        if alt in self._types:
            return alt
        msg = f"{self.mcap_path}: no topic {topic!r} (topics: {sorted(self._types)})"
        raise BagError(msg)

    # -- messages ---------------------------------------------------------------------------
    def messages(self, topics: Iterable[str] | None = None, *, start_ns: int | None = None,
                 end_ns: int | None = None) -> Iterator[BagMessage]:
        """Messages of ``topics`` (default all) in log-time order, ``start_ns <= t < end_ns``."""
        wanted = None if topics is None else {self.resolve(t) for t in topics}
        msgs = self._scan.messages
        for i in self._order:
            m = msgs[i]
            entry = self._by_channel.get(m.channel_id)
            if entry is None or (wanted is not None and entry[0] not in wanted):
                continue
            if (start_ns is not None and m.log_time < start_ns) or (end_ns is not None and m.log_time >= end_ns):
                continue
            yield BagMessage(topic=entry[0], msgtype=entry[1], log_time_ns=m.log_time,
                             publish_time_ns=m.publish_time, data=m.data)

    def deserialized(self, topics: Iterable[str] | None = None, **kwargs: Any) -> Iterator[tuple[BagMessage, Any]]:
        """``(BagMessage, rclpy message)`` pairs; BagError names the topic if its type is unknown."""
        for m in self.messages(topics, **kwargs):
            try:
                yield m, m.deserialize()
            except BagError as exc:
                msg = f"{self.mcap_path}: topic {m.topic!r}: {exc}"
                raise BagError(msg) from None

    def read_topic(self, topic: str) -> list[tuple[int, Any]]:
        """All ``(log_time_ns, message)`` of one topic, deserialized, in log-time order."""
        return [(m.log_time_ns, obj) for m, obj in self.deserialized([topic])]

    def columns(self, topic: str) -> dict[str, Any]:
        """Every field of ``topic`` as numpy columns in log-time order, without building messages.

        Keys are dotted field paths (``header.stamp.sec``, ``pose.pose.position.x``, ``position``)
        plus ``log_time_ns``; a plain field gives a 1-D array, a fixed array or a sequence of equal
        length in every message a 2-D array (``name`` of a JointState: strings), a sequence whose
        length varies an object array of 1-D arrays.  ``bool`` comes as uint8.  The layout comes
        from the bag's own schema (so bags of other stacks work); messages holding arrays of
        messages (``nav_msgs/Path``) are not columnar: BagError, use :meth:`deserialized`.
        About 100x faster than rclpy deserialization (bench/bench_eval.py).
        """
        import numpy as np

        name = self.resolve(topic)
        channels = [cid for cid, (t, _) in self._by_channel.items() if t == name]
        msgtype = self._types[name]
        where = f"{self.mcap_path}: topic {name!r} ({msgtype})"
        defs = self._fielddefs(channels[0], msgtype, where)
        wanted = set(channels)
        msgs = self._scan.messages
        datas: list[bytes] = []
        times: list[int] = []
        for i in self._order:
            m = msgs[i]
            if m.channel_id in wanted:
                datas.append(m.data)
                times.append(m.log_time)
        out = columns_of_payloads(defs, msgtype, datas, where)
        out["log_time_ns"] = np.asarray(times, dtype=np.int64)
        return out

    def _fielddefs(self, channel_id: int, msgtype: str, where: str) -> Mapping[str, Any]:
        """rosbags field definitions of ``msgtype`` from the channel's schema (cached per type)."""
        cache = self._defs_cache
        if msgtype in cache:
            return cache[msgtype]
        schema = self._scan.schemas.get(self._scan.channels[channel_id].schema_id)
        defs = field_definitions(schema, msgtype, where)
        cache[msgtype] = defs
        return defs
