"""The one bag reader of the project: rosbag2 MCAP directories (one file or split into several) or bare
``.mcap`` files.

Opening a bag validates it (:mod:`marine_bags.mcap_scan`: every CRC, the footer); problems raise
:class:`~marine_bags.errors.BagError` naming the file and what is wrong: truncated ``.mcap`` (a
writer that did not close it), CRC mismatch (a flipped byte), missing ``metadata.yaml``, unknown
message type.  ``allow_truncated=True`` reads every complete chunk of a truncated file.

Messages come out in log-time order (the recorder's receive time; equal times in file order, then in
their order in the file); header stamps are untouched.  A split bag reads as one: its files' channels of
equal topic, schema and metadata are one channel, ``custom_data`` is metadata.yaml's or the first file's.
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
from functools import lru_cache
from pathlib import Path
from typing import Any

from mcap.records import Channel, Schema

from marine_bags.cdr_columns import columns_of_payloads, field_definitions
from marine_bags.errors import BagError
from marine_bags.mcap_scan import (
    CheckReport,
    McapScan,
    check_bag,
    find_mcap,
    find_mcaps,
    load_metadata,
    scan_mcap,
)
from marine_bags.msgdefs import import_message_type, message_definition
from marine_msgs_py.untrusted import load_untrusted_yaml

__all__ = [
    "BagMessage", "BagReader", "CheckReport", "McapScan", "check_bag", "find_mcap", "find_mcaps", "load_metadata",
    "scan_mcap", "stamp_ns",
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


def _shape(defs: Mapping[str, Any], msgtype: str, depth: int = 0) -> tuple[Any, ...]:
    """The wire structure of ``msgtype`` in rosbags field definitions ``defs``: (field name, its shape) per
    field, nested types expanded (constants, defaults and comments left out)."""
    from rosbags.interfaces import Nodetype

    if depth > 32:
        msg = f"{msgtype} nests more than 32 levels"
        raise ValueError(msg)

    def node(desc: tuple[Any, Any]) -> Any:
        kind, detail = desc
        if kind == Nodetype.NAME:
            return _shape(defs, detail, depth + 1)
        if kind in (Nodetype.ARRAY, Nodetype.SEQUENCE):
            return (kind.name, node(detail[0]), detail[1])
        return detail

    return tuple((name, node(desc)) for name, desc in defs[msgtype][1])


@lru_cache(maxsize=64)
def definition_mismatch(msgtype: str, encoding: str, data: bytes) -> str:
    """How a bag's schema of ``msgtype`` differs from the installed definition ('' when it has the same fields
    and types, or when ``msgtype`` is not installed or the schema is not ``ros2msg`` text: then only the bag's
    own definition can read it)."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    if encoding != "ros2msg" or not data:
        return ""
    try:
        installed = message_definition(msgtype)
    except BagError:
        return ""
    if data == installed.encode():   # what our recorder and ``ros2 bag record`` of this install store
        return ""
    shapes = []
    for text in (data.decode("utf-8", errors="replace"), installed):
        store = get_typestore(Stores.EMPTY)
        try:
            store.register(get_types_from_msg(text, msgtype))
            shapes.append(_shape(store.fielddefs, msgtype))
        except Exception as exc:  # noqa: BLE001 - any parse failure of the bag's text is the mismatch
            return f"its definition does not parse ({type(exc).__name__}: {exc})"
    ours, theirs = shapes[1], shapes[0]
    for (name, shape), (their_name, their_shape) in zip(ours, theirs):
        if their_name != name:
            return f"field '{their_name}' where the installed type has '{name}'"
        if their_shape != shape:
            return f"field '{name}' has another type or layout"
    return "" if len(ours) == len(theirs) else f"{len(theirs)} fields, the installed type {len(ours)}"


def _merge_scans(scans: list[McapScan]) -> tuple[McapScan, dict[int, Path]]:
    """The scans of a bag's files as one (channel ids renumbered, those of the first file kept; a later file's
    channel equal to an earlier one in topic, encoding, schema and metadata takes its id) and the file each
    channel comes from.  The messages of later files are re-labelled in place."""
    merged = McapScan(path=scans[0].path, size=sum(s.size for s in scans), header=scans[0].header,
                      schemas=dict(scans[0].schemas), channels=dict(scans[0].channels),
                      messages=scans[0].messages, metadata=list(scans[0].metadata),
                      truncated_at=next((s.truncated_at for s in scans if not s.complete), None))
    origin = {cid: scans[0].path for cid in merged.channels}

    def key(scan: McapScan, channel: Any) -> tuple[Any, ...]:
        schema = scan.schemas.get(channel.schema_id)
        described = (schema.name, schema.encoding, schema.data) if schema is not None else None
        return (channel.topic, channel.message_encoding, described, tuple(sorted(channel.metadata.items())))

    known = {key(scans[0], ch): cid for cid, ch in merged.channels.items()}
    schema_ids = {(sc.name, sc.encoding, sc.data): sid for sid, sc in merged.schemas.items()}
    for scan in scans[1:]:
        remap: dict[int, int] = {}
        for cid, ch in scan.channels.items():
            k = key(scan, ch)
            if k not in known:
                new_id = max(merged.channels, default=0) + 1
                schema_id = 0
                schema = scan.schemas.get(ch.schema_id)
                if schema is not None:
                    described = (schema.name, schema.encoding, schema.data)
                    if described not in schema_ids:
                        schema_ids[described] = max(merged.schemas, default=0) + 1
                        merged.schemas[schema_ids[described]] = Schema(
                            id=schema_ids[described], name=schema.name, encoding=schema.encoding, data=schema.data)
                    schema_id = schema_ids[described]
                merged.channels[new_id] = Channel(id=new_id, topic=ch.topic, message_encoding=ch.message_encoding,
                                                  metadata=ch.metadata, schema_id=schema_id)
                known[k], origin[new_id] = new_id, scan.path
            remap[cid] = known[k]
        for m in scan.messages:
            m.channel_id = remap.get(m.channel_id, -1)     # a message of no channel stays without one
        merged.messages.extend(scan.messages)
        merged.metadata.extend(scan.metadata)
    return merged, origin


class BagReader:
    """Read a rosbag2 MCAP directory or a bare ``.mcap``; CRCs are validated when it opens.

    A directory must have ``metadata.yaml`` (``require_metadata=False`` relaxes that).
    """

    def __init__(self, path: str | os.PathLike[str], *, topic_map: Mapping[str, str] | None = None,
                 allow_truncated: bool = False, require_metadata: bool = True) -> None:
        self.path = Path(path)
        self.metadata: dict[str, Any] = (load_metadata(self.path, required=require_metadata)
                                         if self.path.is_dir() else {})
        self.mcap_paths = find_mcaps(self.path)
        self._scan, self._origin = _merge_scans([scan_mcap(f, allow_truncated=allow_truncated)
                                                for f in self.mcap_paths])
        #: what messages name: the ``.mcap`` of a bag of one file, else the bag
        self.source = self.mcap_paths[0] if len(self.mcap_paths) == 1 else self.path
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
        self._verified: set[int] = set()   # channels whose schema matches the installed type (or is not one)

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
        """rosbag2 ``custom_data`` (from metadata.yaml, else the first file's MCAP ``marine`` metadata record)."""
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
                profiles = load_untrusted_yaml(text, f"{self._origin[cid]}: offered_qos_profiles of {name}",
                                               error=BagError)
                return [dict(p) for p in profiles if isinstance(p, dict)] if isinstance(profiles, list) else []
        for entry in self.metadata.get("topics_with_message_count", []):
            meta = entry.get("topic_metadata", {})
            if self._map.get(meta.get("name"), meta.get("name")) == name:
                profiles = meta.get("offered_qos_profiles")
                if isinstance(profiles, str):
                    where = f"{self.path}: metadata.yaml offered_qos_profiles of {name}"
                    profiles = load_untrusted_yaml(profiles, where, error=BagError)
                return [dict(p) for p in profiles if isinstance(p, dict)] if isinstance(profiles, list) else []
        return []

    def resolve(self, topic: str) -> str:
        """The bag's name for ``topic`` (``odom`` finds ``/odom``); BagError if absent."""
        if topic in self._types:
            return topic
        alt = topic[1:] if topic.startswith("/") else "/" + topic
        if alt in self._types:
            return alt
        msg = f"{self.source}: no topic {topic!r} (topics: {sorted(self._types)})"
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
            if m.channel_id not in self._verified:
                self._verify(m.channel_id)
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
                msg = f"{self.source}: topic {m.topic!r}: {exc}"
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
        where = f"{self.source}: topic {name!r} ({msgtype})"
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

    def _verify(self, channel_id: int) -> None:
        """BagError unless the channel's schema has the fields of the installed type of its name (which the
        rclpy classes and the project's CDR decoders read its messages with)."""
        channel = self._scan.channels[channel_id]
        schema = self._scan.schemas.get(channel.schema_id)
        problem = "" if schema is None else definition_mismatch(schema.name, schema.encoding, schema.data)
        if schema is not None and problem:
            msg = (f"{self._origin[channel_id]}: topic {channel.topic!r}: the bag's definition of {schema.name} "
                   f"does not match the installed one ({problem}): written by another interface version, or corrupt")
            raise BagError(msg)
        self._verified.add(channel_id)

    def _fielddefs(self, channel_id: int, msgtype: str, where: str) -> Mapping[str, Any]:
        """rosbags field definitions of ``msgtype`` from the channel's schema (cached per type)."""
        cache = self._defs_cache
        if msgtype in cache:
            return cache[msgtype]
        schema = self._scan.schemas.get(self._scan.channels[channel_id].schema_id)
        defs = field_definitions(schema, msgtype, where)
        cache[msgtype] = defs
        return defs
