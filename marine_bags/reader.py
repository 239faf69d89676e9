"""The one bag reader of the project: rosbag2 MCAP directories or bare ``.mcap`` files.

Every read validates what the file carries: each chunk's CRC-32 (of its uncompressed content),
the data-section CRC and the summary CRC, and that the file ends with a footer.  Problems raise
:class:`~marine_bags.errors.BagError` naming the file and what is wrong: truncated ``.mcap`` (a
writer that did not close it), CRC mismatch (a flipped byte), missing ``metadata.yaml``,
unknown message type.  ``allow_truncated=True`` reads every complete chunk of a truncated file.

Messages come out in log-time order (the recorder's receive time); header stamps are untouched.
``topic_map`` renames topics of bags from other stacks (``{"/xauv/odom": "odom"}``); a topic can
be asked for with or without its leading ``/``.
"""

from __future__ import annotations

import os
import struct
import zlib
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path
from typing import Any, Iterable, Iterator, Mapping

import yaml
from mcap.data_stream import ReadDataStream
from mcap.opcode import Opcode
from mcap.records import Channel, Chunk, DataEnd, Footer, Header, Message, Metadata, Schema
from mcap.stream_reader import get_chunk_data_stream

from marine_bags.errors import BagError
from marine_bags.msgdefs import import_message_type

__all__ = [
    "BagMessage", "BagReader", "CheckReport", "McapScan", "check_bag", "find_mcap", "load_metadata", "scan_mcap",
    "stamp_ns",
]

MAGIC = b"\x89MCAP0\r\n"
_RECOVER_HINT = "run `marine-bag-recover {bag}` to rewrite it from its complete chunks, or read with allow_truncated=True"


@dataclass
class McapScan:
    """What a record-by-record pass over one ``.mcap`` found."""

    path: Path
    size: int
    header: Header | None = None
    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    messages: list[Message] = field(default_factory=list)
    metadata: list[Metadata] = field(default_factory=list)
    chunks: int = 0                      # complete chunks read and accepted
    chunks_without_crc: int = 0          # accepted chunks whose writer stored no CRC
    bad_chunks: list[str] = field(default_factory=list)   # skipped chunks (on_error="skip")
    truncated_at: int | None = None      # offset of the first incomplete record (no footer)
    data_crc: str = "absent"             # "ok", "absent" (0 stored) or "not reached"
    summary_crc: str = "absent"

    @property
    def complete(self) -> bool:
        return self.truncated_at is None


def find_mcap(path: str | os.PathLike[str]) -> Path:
    """The ``.mcap`` of a bag directory (from ``metadata.yaml`` if present) or ``path`` itself."""
    p = Path(path)
    if p.is_file():
        return p
    if not p.is_dir():
        msg = f"{p}: no such bag directory or .mcap file"
        raise BagError(msg)
    meta = load_metadata(p, required=False)
    files = meta.get("relative_file_paths") or []
    if len(files) > 1:
        msg = f"{p}: split bags ({len(files)} files) are not supported"
        raise BagError(msg)
    if files:
        candidate = p / str(files[0])
        if candidate.is_file():
            return candidate
        msg = f"{p}: metadata.yaml names {files[0]!r} but that file does not exist"
        raise BagError(msg)
    found = sorted(p.glob("*.mcap"))
    if len(found) != 1:
        msg = f"{p}: expected exactly one .mcap file, found {len(found)}"
        raise BagError(msg)
    return found[0]


def load_metadata(bag_dir: Path, *, required: bool) -> dict[str, Any]:
    """``rosbag2_bagfile_information`` of ``bag_dir/metadata.yaml`` ({} if absent and not ``required``)."""
    path = bag_dir / "metadata.yaml"
    if not path.is_file():
        if required:
            msg = (f"{bag_dir}: missing metadata.yaml (not a rosbag2 directory, or a writer that never "
                   f"started); " + _RECOVER_HINT.format(bag=bag_dir))
            raise BagError(msg)
        return {}
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
        info = doc["rosbag2_bagfile_information"]
    except (yaml.YAMLError, KeyError, TypeError) as exc:
        msg = f"{path}: not a rosbag2 metadata file ({type(exc).__name__}: {exc})"
        raise BagError(msg) from exc
    if info.get("storage_identifier") not in ("mcap", None):
        msg = f"{path}: storage {info.get('storage_identifier')!r} is not supported (MCAP only)"
        raise BagError(msg)
    return dict(info)


def _parse(opcode: int, body: bytes) -> Any:
    stream = ReadDataStream(BytesIO(body))
    if opcode == Opcode.HEADER:
        return Header.read(stream)
    if opcode == Opcode.SCHEMA:
        return Schema.read(stream)
    if opcode == Opcode.CHANNEL:
        return Channel.read(stream)
    if opcode == Opcode.MESSAGE:
        return Message.read(stream, len(body))
    if opcode == Opcode.CHUNK:
        return Chunk.read(stream)
    if opcode == Opcode.METADATA:
        return Metadata.read(stream)
    if opcode == Opcode.DATA_END:
        return DataEnd.read(stream)
    if opcode == Opcode.FOOTER:
        return Footer.read(stream)
    return None  # indexes, statistics, attachments: not needed to read messages


_RECORD = struct.Struct("<BQ")
_MESSAGE_HEAD = struct.Struct("<HIQQ")   # channel id, sequence, log time, publish time


def breakup_chunk(chunk: Chunk, *, validate_crc: bool) -> list[Any]:
    """Schemas, channels and messages of one chunk (what ``mcap.stream_reader.breakup_chunk`` gives).

    Decompression and the CRC check are mcap's (``get_chunk_data_stream``); the records are cut
    with ``struct.unpack_from`` on the decompressed bytes, about 20x faster than mcap's stream reads
    (which cost about 30 us per message).  A record running past the chunk's end raises ValueError.
    """
    stream, size = get_chunk_data_stream(chunk, validate_crc=validate_crc)
    data = stream.read(size)
    records: list[Any] = []
    pos = 0
    unpack_record, unpack_head = _RECORD.unpack_from, _MESSAGE_HEAD.unpack_from
    message_op = int(Opcode.MESSAGE)
    while pos < size:
        if pos + 9 > size:
            msg = f"record header at chunk offset {pos} runs past the chunk end ({size} bytes)"
            raise ValueError(msg)
        opcode, length = unpack_record(data, pos)
        start = pos + 9
        end = start + length
        if end > size:
            msg = f"record at chunk offset {pos} (length {length}) runs past the chunk end ({size} bytes)"
            raise ValueError(msg)
        if opcode == message_op:
            if length < 22:
                msg = f"message record at chunk offset {pos} is too short ({length} bytes)"
                raise ValueError(msg)
            cid, seq, log_time, pub_time = unpack_head(data, start)
            records.append(Message(channel_id=cid, log_time=log_time, data=data[start + 22:end],
                                   publish_time=pub_time, sequence=seq))
        elif opcode in (Opcode.CHANNEL, Opcode.SCHEMA):
            records.append(_parse(opcode, data[start:end]))
        pos = end
    return records


def scan_mcap(path: str | os.PathLike[str], *, allow_truncated: bool = False, validate_crcs: bool = True,
              on_error: str = "raise", data: bytes | None = None) -> McapScan:
    """Read one ``.mcap`` record by record, validating CRCs.

    ``on_error="skip"`` drops a chunk that fails its CRC or does not decode (and goes on with the
    next record); ``"raise"`` raises BagError.  A file without footer raises unless
    ``allow_truncated``.  ``data`` gives the file content already in memory.
    """
    p = Path(path)
    buf = p.read_bytes() if data is None else data
    scan = McapScan(path=p, size=len(buf))
    if not buf.startswith(MAGIC):
        msg = f"{p}: not an MCAP file (bad magic {buf[:8]!r})"
        raise BagError(msg)
    pos = len(MAGIC)
    data_end_pos: int | None = None
    footer: Footer | None = None
    footer_pos = 0

    def fail(reason: str) -> None:
        if on_error == "skip":
            scan.bad_chunks.append(reason)
            return
        raise BagError(f"{p}: {reason}")

    while True:
        if pos + 9 > len(buf):
            scan.truncated_at = pos
            break
        opcode, length = struct.unpack_from("<BQ", buf, pos)
        end = pos + 9 + length
        if end > len(buf):
            scan.truncated_at = pos
            break
        body = buf[pos + 9:end]
        try:
            record = _parse(opcode, body)
        except Exception as exc:  # noqa: BLE001 - any decoding failure is corruption of this record
            if opcode == Opcode.CHUNK:
                fail(f"corrupt chunk at offset {pos} ({type(exc).__name__}: {exc})")
                pos = end
                continue
            msg = f"{p}: corrupt record (opcode 0x{opcode:02x}) at offset {pos}: {type(exc).__name__}: {exc}"
            raise BagError(msg) from exc
        if isinstance(record, Header):
            scan.header = record
        elif isinstance(record, Schema):
            scan.schemas[record.id] = record
        elif isinstance(record, Channel):
            scan.channels[record.id] = record
        elif isinstance(record, Message):
            scan.messages.append(record)
        elif isinstance(record, Metadata):
            scan.metadata.append(record)
        elif isinstance(record, Chunk):
            try:
                inner = breakup_chunk(record, validate_crc=validate_crcs)
            except Exception as exc:  # noqa: BLE001 - CRC mismatch or undecodable content
                fail(f"chunk at offset {pos} fails validation ({type(exc).__name__}: {exc})")
                pos = end
                continue
            scan.chunks += 1
            scan.chunks_without_crc += record.uncompressed_crc == 0
            for item in inner:
                if isinstance(item, Schema):
                    scan.schemas[item.id] = item
                elif isinstance(item, Channel):
                    scan.channels[item.id] = item
                elif isinstance(item, Message):
                    scan.messages.append(item)
        elif isinstance(record, DataEnd):
            data_end_pos = pos
            if record.data_section_crc and validate_crcs:
                actual = zlib.crc32(buf[:pos])
                if actual != record.data_section_crc:
                    fail(f"data-section CRC mismatch (stored 0x{record.data_section_crc:08x}, "
                         f"computed 0x{actual:08x}): a byte outside the chunks changed")
                    scan.data_crc = "mismatch"
                else:
                    scan.data_crc = "ok"
        elif isinstance(record, Footer):
            footer, footer_pos = record, pos
            pos = end
            break
        pos = end

    if data_end_pos is None and scan.data_crc == "absent" and scan.truncated_at is not None:
        scan.data_crc = "not reached"
    if footer is not None:
        if buf[pos:pos + len(MAGIC)] != MAGIC:
            scan.truncated_at = pos
        elif footer.summary_crc and validate_crcs:
            start = footer.summary_start or footer_pos
            actual = zlib.crc32(buf[start:footer_pos + 1 + 8 + 8 + 8])
            if actual != footer.summary_crc:
                msg = (f"{p}: summary CRC mismatch (stored 0x{footer.summary_crc:08x}, computed "
                       f"0x{actual:08x}): the index at the end of the file is corrupt")
                if on_error != "skip":
                    raise BagError(msg)
                scan.summary_crc = "mismatch"
            else:
                scan.summary_crc = "ok"
    if scan.truncated_at is not None and not allow_truncated:
        bag = p.parent if p.parent.joinpath("metadata.yaml").exists() else p
        msg = (f"{p}: truncated at byte {scan.truncated_at} of {len(buf)} (no footer: the writer was killed "
               f"or the copy is incomplete; {scan.chunks} complete chunks, {len(scan.messages)} messages "
               f"readable); " + _RECOVER_HINT.format(bag=bag))
        raise BagError(msg)
    return scan


@dataclass(frozen=True)
class CheckReport:
    """Result of :func:`check_bag` (raised as BagError instead when something is wrong)."""

    path: Path
    chunks: int
    chunks_without_crc: int
    messages: int
    counts: dict[str, int]
    data_crc: str
    summary_crc: str
    metadata_counts_match: bool | None

    def summary(self) -> str:
        per_topic = ", ".join(f"{t}: {n}" for t, n in sorted(self.counts.items()))
        return (f"{self.path}: OK, {self.messages} messages in {self.chunks} chunks "
                f"({self.chunks - self.chunks_without_crc} with CRC), data CRC {self.data_crc}, "
                f"summary CRC {self.summary_crc}; {per_topic}")


def check_bag(path: str | os.PathLike[str], *, require_crcs: bool = True) -> CheckReport:
    """Validate a bag completely; raise BagError naming the first problem.

    Checks: metadata.yaml present (for a directory), footer present, every chunk CRC, the
    data-section and summary CRCs, and that metadata.yaml's counts match the messages.
    ``require_crcs`` also rejects chunks stored without CRC (other writers).
    """
    p = Path(path)
    meta = load_metadata(p, required=True) if p.is_dir() else {}
    mcap_path = find_mcap(p)
    scan = scan_mcap(mcap_path)
    if require_crcs and scan.chunks_without_crc:
        msg = (f"{mcap_path}: {scan.chunks_without_crc} of {scan.chunks} chunks carry no CRC, so corruption "
               f"cannot be detected (written by {scan.header.library if scan.header else 'unknown'})")
        raise BagError(msg)
    counts: dict[str, int] = {}
    for m in scan.messages:
        topic = scan.channels[m.channel_id].topic if m.channel_id in scan.channels else f"#{m.channel_id}"
        counts[topic] = counts.get(topic, 0) + 1
    match: bool | None = None
    if meta:
        declared = {t["topic_metadata"]["name"]: int(t["message_count"])
                    for t in meta.get("topics_with_message_count") or []}
        match = all(counts.get(t, 0) == n for t, n in declared.items()) and \
            int(meta.get("message_count", -1)) == len(scan.messages)
        if not match:
            msg = (f"{p / 'metadata.yaml'}: message counts {declared} (total {meta.get('message_count')}) do not "
                   f"match the .mcap ({counts}, total {len(scan.messages)}); " + _RECOVER_HINT.format(bag=p))
            raise BagError(msg)
    return CheckReport(path=p, chunks=scan.chunks, chunks_without_crc=scan.chunks_without_crc,
                       messages=len(scan.messages), counts=counts, data_crc=scan.data_crc,
                       summary_crc=scan.summary_crc, metadata_counts_match=match)


def stamp_ns(msg: Any) -> int | None:
    """Header stamp (or ``Clock.clock``) of a deserialized message in ns, None if it has neither."""
    t = getattr(getattr(msg, "header", None), "stamp", None)
    if t is None:
        t = getattr(msg, "clock", None)
    if t is None:
        return None
    return int(t.sec) * 1_000_000_000 + int(t.nanosec)


# -- columnar fast path ---------------------------------------------------------------------
# CDR (XCDR1, as rmw_fastrtps writes it): a 4-byte encapsulation header (byte 1: 1 = little
# endian), then the fields in order, each primitive aligned to min(size, 8) bytes counted from the
# end of the header; strings are uint32 length (with the NUL) + bytes; sequences uint32 count +
# elements; fixed arrays the elements alone.  Messages of one topic whose variable-length parts
# (string lengths, sequence counts) agree share one layout, so a layout computed from one message
# is checked against the others in numpy (every length field compared) and every numeric leaf is
# then one strided copy.

_PRIMITIVES: dict[str, str] = {
    "bool": "u1", "byte": "u1", "char": "u1", "octet": "u1", "uint8": "u1", "int8": "i1",
    "uint16": "u2", "int16": "i2", "uint32": "u4", "int32": "i4", "uint64": "u8", "int64": "i8",
    "float32": "f4", "float64": "f8",
}


@dataclass(frozen=True)
class _Leaf:
    key: str
    kind: str          # "num" (count values at offset), "str" (bytes at offset, length count)
    offset: int
    dtype: str
    count: int
    scalar: bool       # a plain field (1-D column), not an array or sequence


def _align(pos: int, size: int) -> int:
    size = min(size, 8)
    rem = (pos - 4) % size
    return pos + (size - rem if rem else 0)


class _Layout:
    """Leaves and length fields of one concrete message buffer (see the comment above)."""

    def __init__(self, fielddefs: Mapping[str, Any], msgtype: str, buf: bytes, end: str) -> None:
        self.leaves: list[_Leaf] = []
        self.checks: list[tuple[int, int]] = []   # (offset of a uint32 length field, its value)
        self._defs = fielddefs
        self._buf = buf
        self._u32 = struct.Struct(end + "I")
        self.size = self._message(msgtype, 4, "")
        if self.size > len(buf):
            msg = f"message of {len(buf)} bytes is shorter than its {msgtype} layout ({self.size} bytes)"
            raise ValueError(msg)

    def _length(self, pos: int) -> tuple[int, int]:
        pos = _align(pos, 4)
        (n,) = self._u32.unpack_from(self._buf, pos)
        self.checks.append((pos, n))
        return pos + 4, n

    def _string(self, pos: int, key: str, scalar: bool) -> int:
        pos, n = self._length(pos)
        self.leaves.append(_Leaf(key, "str", pos, "S", max(n - 1, 0), scalar))
        return pos + n

    def _message(self, msgtype: str, pos: int, prefix: str) -> int:
        try:
            _, fields = self._defs[msgtype]
        except KeyError:
            msg = f"no definition of {msgtype!r} in the bag's schema"
            raise ValueError(msg) from None
        if not fields:   # an empty message is one uint8 on the wire
            return pos + 1
        for name, (node, spec) in fields:
            key = prefix + name
            pos = self._field(int(node), spec, pos, key)
        return pos

    def _field(self, node: int, spec: Any, pos: int, key: str) -> int:
        if node == 1:            # BASE
            typ = spec[0]
            if typ == "string":
                return self._string(pos, key, True)
            dtype = _primitive(typ)
            size = int(dtype[1])
            pos = _align(pos, size)
            self.leaves.append(_Leaf(key, "num", pos, dtype, 1, True))
            return pos + size
        if node == 2:            # NAME (nested message)
            return self._message(spec, pos, key + ".")
        if node in (3, 4):       # ARRAY (fixed) or SEQUENCE
            (sub_node, sub_spec), count = spec
            if node == 4:
                pos, count = self._length(pos)
            if int(sub_node) == 1 and sub_spec[0] != "string":
                dtype = _primitive(sub_spec[0])
                size = int(dtype[1])
                if count:
                    pos = _align(pos, size)
                self.leaves.append(_Leaf(key, "num", pos, dtype, int(count), False))
                return pos + size * int(count)
            if int(sub_node) == 1:   # strings
                for i in range(int(count)):
                    pos = self._string(pos, f"{key}[{i}]", False)
                self.leaves.append(_Leaf(key, "strs", pos, "S", int(count), False))
                return pos
            msg = f"field {key!r} is an array of messages: not columnar (use deserialized())"
            raise ValueError(msg)
        msg = f"field {key!r}: unsupported node type {node}"
        raise ValueError(msg)


def _primitive(typ: str) -> str:
    try:
        return _PRIMITIVES[typ]
    except KeyError:
        msg = f"unsupported primitive type {typ!r} (wstring?): not columnar"
        raise ValueError(msg) from None


def _columns_of_group(layout: _Layout, rows: Any, end: str) -> dict[str, Any]:
    """Extract every leaf of ``layout`` from ``rows`` (uint8 array, one message per row)."""
    import numpy as np

    out: dict[str, Any] = {}
    strings: dict[str, list[Any]] = {}
    for leaf in layout.leaves:
        if leaf.kind == "num":
            size = int(leaf.dtype[1]) * leaf.count
            block = np.ascontiguousarray(rows[:, leaf.offset:leaf.offset + size])
            values = block.view(end + leaf.dtype)
            out[leaf.key] = values[:, 0] if leaf.scalar else values.reshape(len(rows), leaf.count)
        elif leaf.kind == "str":
            block = np.ascontiguousarray(rows[:, leaf.offset:leaf.offset + leaf.count])
            text = block.view(f"S{leaf.count}")[:, 0] if leaf.count else np.full(len(rows), b"", dtype="S1")
            decoded = np.char.decode(text, "utf-8")
            if leaf.scalar:
                out[leaf.key] = decoded
            else:
                base = leaf.key.rsplit("[", 1)[0]
                strings.setdefault(base, []).append(decoded)
        else:  # "strs": the end of a string sequence
            parts = strings.pop(leaf.key, [])
            out[leaf.key] = (np.stack(parts, axis=1) if parts else np.empty((len(rows), 0), dtype=str))
    return out


def _merge_groups(n: int, parts: list[tuple[Any, dict[str, Any]]], where: str) -> dict[str, Any]:
    """Scatter per-layout columns back into log-time order; ragged fields become object arrays."""
    import numpy as np

    keys: list[str] = []
    for _, cols in parts:
        keys.extend(k for k in cols if k not in keys)
    out: dict[str, Any] = {}
    for key in keys:
        present = [(idx, cols[key]) for idx, cols in parts if key in cols]
        if sum(len(idx) for idx, _ in present) != n:
            msg = f"{where}: field {key!r} is missing in some messages (different layouts)"
            raise BagError(msg)
        shapes = {v.shape[1:] for _, v in present}
        kinds = {v.dtype.kind for _, v in present}
        if len(shapes) == 1 and len(kinds) == 1 and "U" not in kinds:
            first = present[0][1]
            arr = np.empty((n, *first.shape[1:]), dtype=np.result_type(*[v.dtype for _, v in present]))
            for idx, v in present:
                arr[idx] = v
        elif len(shapes) == 1 and kinds == {"U"}:
            width = max(v.dtype.itemsize for _, v in present) // 4
            arr = np.empty((n, *present[0][1].shape[1:]), dtype=f"<U{max(width, 1)}")
            for idx, v in present:
                arr[idx] = v
        else:   # ragged sequences: one array per message
            arr = np.empty(n, dtype=object)
            for idx, v in present:
                for i, row in zip(idx, v):
                    arr[i] = row
        out[key] = arr
    return out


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
        n = len(datas)
        groups: dict[tuple[int, bytes], list[int]] = {}
        for i, d in enumerate(datas):
            groups.setdefault((len(d), d[:2]), []).append(i)
        parts: list[tuple[Any, dict[str, Any]]] = []
        for (length, encap), members in groups.items():
            if length < 4 or encap not in (b"\x00\x00", b"\x00\x01"):
                msg = f"{where}: encapsulation {encap!r} is not plain CDR (XCDR2 is not supported)"
                raise BagError(msg)
            end = "<" if encap == b"\x00\x01" else ">"
            rows = np.frombuffer(b"".join(datas[i] for i in members), dtype=np.uint8).reshape(len(members), length)
            index = np.asarray(members)
            pending = np.arange(len(members))
            while len(pending):
                try:
                    layout = _Layout(defs, msgtype, datas[members[int(pending[0])]], end)
                except (ValueError, struct.error) as exc:
                    msg = f"{where}: message {members[int(pending[0])]} does not decode: {exc}"
                    raise BagError(msg) from None
                sub = rows[pending]
                same = np.ones(len(pending), dtype=bool)
                for off, value in layout.checks:
                    same &= np.ascontiguousarray(sub[:, off:off + 4]).view(end + "u4")[:, 0] == value
                parts.append((index[pending[same]], _columns_of_group(layout, sub[same], end)))
                pending = pending[~same]
        out = _merge_groups(n, parts, where) if n else {}
        out["log_time_ns"] = np.asarray(times, dtype=np.int64)
        return out

    def _fielddefs(self, channel_id: int, msgtype: str, where: str) -> Mapping[str, Any]:
        """rosbags field definitions of ``msgtype`` from the channel's schema (cached per type)."""
        cache = self._defs_cache
        if msgtype in cache:
            return cache[msgtype]
        from rosbags.typesys import Stores, get_types_from_msg, get_typestore

        schema = self._scan.schemas.get(self._scan.channels[channel_id].schema_id)
        try:
            if schema is not None and schema.data and schema.encoding == "ros2msg":
                store = get_typestore(Stores.EMPTY)
                store.register(get_types_from_msg(schema.data.decode(), msgtype))
            else:
                store = get_typestore(Stores.ROS2_JAZZY)
            defs = store.fielddefs
            if msgtype not in defs:
                raise KeyError(msgtype)
        except Exception as exc:  # noqa: BLE001 - any parse failure means: no usable definition
            msg = f"{where}: no usable message definition ({type(exc).__name__}: {exc})"
            raise BagError(msg) from None
        cache[msgtype] = defs
        return defs
