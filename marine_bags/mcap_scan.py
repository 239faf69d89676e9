"""Record-by-record pass over one ``.mcap`` with CRC validation, and the whole-bag check.

:func:`scan_mcap` reads every record and validates what the file carries: each chunk's CRC-32 (of
its uncompressed content), the data-section CRC and the summary CRC, and that the file ends with
a footer.  Problems raise :class:`~marine_bags.errors.BagError` naming the file and what is wrong:
truncated ``.mcap`` (a writer that did not close it), CRC mismatch (a flipped byte), missing
``metadata.yaml``.  :func:`check_bag` adds the comparison with ``metadata.yaml``'s counts (what
``marine bag check`` runs).  :class:`~marine_bags.reader.BagReader` reads through here.
"""

from __future__ import annotations

import os
import struct
import zlib
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path
from typing import Any

import yaml
from mcap.data_stream import ReadDataStream
from mcap.opcode import Opcode
from mcap.records import Channel, Chunk, DataEnd, Footer, Header, Message, Metadata, Schema
from mcap.stream_reader import get_chunk_data_stream

from marine_bags.errors import BagError

__all__ = ["MAGIC", "CheckReport", "McapScan", "breakup_chunk", "check_bag", "find_mcap", "load_metadata", "scan_mcap"]

MAGIC = b"\x89MCAP0\r\n"
_RECOVER_HINT = ("run 'marine bag recover {bag}' to rewrite it from its complete chunks, "
                 "or read it with --allow-truncated")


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
        except Exception as exc:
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
