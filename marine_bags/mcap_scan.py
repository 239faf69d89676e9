"""Record-by-record pass over one ``.mcap`` with CRC validation, a bag's files, and the whole-bag check.

:func:`scan_mcap` reads every record and validates what the file carries: each chunk's CRC-32 (of
its uncompressed content), the data-section CRC and the summary CRC, and that the file ends with
a footer.  Problems raise :class:`~marine_bags.errors.BagError` naming the file and what is wrong:
truncated ``.mcap`` (a writer that did not close it, or a record claiming more bytes than are left),
CRC mismatch (a flipped byte), a chunk larger than :data:`MAX_CHUNK_BYTES` or decompressing to other than
it claims, missing or hostile ``metadata.yaml`` (read with :mod:`marine_msgs_py.untrusted`).
:func:`find_mcaps` gives a bag's files in order (a split bag has several, ``metadata.yaml`` lists them);
:func:`check_bag` validates each and compares them with ``metadata.yaml``'s counts (what ``marine bag check`` runs).
:class:`~marine_bags.reader.BagReader` reads through here.
"""

from __future__ import annotations

import os
import re
import struct
import zlib
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path
from typing import Any

import lz4.frame
import zstandard
from mcap.data_stream import ReadDataStream
from mcap.opcode import Opcode
from mcap.records import Channel, Chunk, DataEnd, Footer, Header, Message, Metadata, Schema

from marine_bags.errors import BagError
from marine_msgs_py.untrusted import load_untrusted_yaml, plain_name, read_untrusted_text

__all__ = ["MAGIC", "MAX_CHUNK_BYTES", "CheckReport", "McapScan", "breakup_chunk", "check_bag", "chunk_content",
           "find_mcap", "find_mcaps", "load_metadata", "mcap_files", "scan_mcap"]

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
    truncated_claim: int | None = None   # the length that record claims (None: not even its 9-byte head)
    data_crc: str = "absent"             # "ok", "absent" (0 stored) or "not reached"
    summary_crc: str = "absent"

    @property
    def complete(self) -> bool:
        return self.truncated_at is None


_SPLIT_NAME = re.compile(r"(.*?)(?:_(\d+))?\.mcap")


def mcap_files(bag_dir: Path) -> list[Path]:
    """The ``.mcap`` files of a directory in rosbag2's order (``<name>_2.mcap`` before ``<name>_10.mcap``)."""
    def key(path: Path) -> tuple[str, int]:
        match = _SPLIT_NAME.fullmatch(path.name)
        return (match.group(1), int(match.group(2))) if match and match.group(2) else (path.stem, -1)
    return sorted((f for f in bag_dir.glob("*.mcap") if f.is_file()), key=key)


def find_mcaps(path: str | os.PathLike[str]) -> list[Path]:
    """The files of a bag in order: those ``metadata.yaml``'s ``relative_file_paths`` lists, else every ``.mcap``
    of the directory (:func:`mcap_files`); ``[path]`` for a ``.mcap`` file."""
    p = Path(path)
    if p.is_file():
        return [p]
    if not p.is_dir():
        msg = f"{p}: no such bag directory or .mcap file"
        raise BagError(msg)
    meta = load_metadata(p, required=False)
    listed = meta.get("relative_file_paths") or []
    if not isinstance(listed, list):
        msg = f"{p}: metadata.yaml relative_file_paths is not a list"
        raise BagError(msg)
    out = []
    for name in listed:   # a plain name: recovery writes beside it, which must stay inside the bag
        candidate = p / plain_name(str(name), f"{p}: metadata.yaml relative_file_paths entry", error=BagError)
        if not candidate.is_file():
            msg = f"{p}: metadata.yaml names {name!r} but that file does not exist"
            raise BagError(msg)
        out.append(candidate)
    if out:
        return out
    found = mcap_files(p)
    if not found:
        msg = f"{p}: no .mcap file"
        raise BagError(msg)
    return found


def find_mcap(path: str | os.PathLike[str]) -> Path:
    """The one ``.mcap`` of a bag that is not split (:func:`find_mcaps`); BagError for a split bag."""
    files = find_mcaps(path)
    if len(files) != 1:
        msg = f"{path}: a split bag of {len(files)} files, not one .mcap"
        raise BagError(msg)
    return files[0]


def load_metadata(bag_dir: Path, *, required: bool) -> dict[str, Any]:
    """``rosbag2_bagfile_information`` of ``bag_dir/metadata.yaml`` ({} if absent and not ``required``)."""
    path = bag_dir / "metadata.yaml"
    if not path.is_file():
        if required:
            msg = (f"{bag_dir}: missing metadata.yaml (not a rosbag2 directory, or a writer that never "
                   f"started); " + _RECOVER_HINT.format(bag=bag_dir))
            raise BagError(msg)
        return {}
    doc = load_untrusted_yaml(read_untrusted_text(path, str(path), error=BagError), str(path), error=BagError)
    try:
        info = (doc or {})["rosbag2_bagfile_information"]
    except (KeyError, TypeError) as exc:
        msg = f"{path}: not a rosbag2 metadata file ({type(exc).__name__}: {exc})"
        raise BagError(msg) from exc
    if not isinstance(info, dict):
        msg = f"{path}: not a rosbag2 metadata file (rosbag2_bagfile_information is not a mapping)"
        raise BagError(msg)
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
#: Largest uncompressed chunk read (ours are 64-256 KiB, other writers' a few MiB): a chunk claiming more,
#: or decompressing to more than it claims, is refused before its content is held in memory.
MAX_CHUNK_BYTES = 64 * 2**20


def chunk_content(chunk: Chunk, *, validate_crc: bool) -> bytes:
    """The uncompressed records of one chunk, at most :data:`MAX_CHUNK_BYTES` and never more than the
    chunk claims (mcap's ``get_chunk_data_stream`` trusts a zstd frame's own size, so a small chunk
    could decompress to gigabytes); ValueError for an oversized, mis-sized or unsupported chunk, and
    a CRC mismatch."""
    claimed = chunk.uncompressed_size
    if claimed > MAX_CHUNK_BYTES:
        msg = f"chunk claims {claimed} bytes uncompressed, more than the {MAX_CHUNK_BYTES} a chunk may have"
        raise ValueError(msg)
    if chunk.compression == "zstd":
        with zstandard.ZstdDecompressor().stream_reader(chunk.data) as reader:
            data = reader.read(claimed + 1)
    elif chunk.compression == "lz4":
        data = lz4.frame.LZ4FrameDecompressor().decompress(chunk.data, max_length=claimed + 1)
    elif chunk.compression == "":
        data = chunk.data
    else:
        msg = f"chunk compression {chunk.compression!r} is not supported (zstd, lz4 or none)"
        raise ValueError(msg)
    if chunk.compression and len(data) != claimed:
        size = f"more than {claimed}" if len(data) > claimed else str(len(data))
        msg = f"chunk decompresses to {size} bytes, it claims {claimed}"
        raise ValueError(msg)
    if validate_crc and chunk.uncompressed_crc and zlib.crc32(data) != chunk.uncompressed_crc:
        msg = f"chunk CRC mismatch (stored 0x{chunk.uncompressed_crc:08x}, computed 0x{zlib.crc32(data):08x})"
        raise ValueError(msg)
    return data


def breakup_chunk(chunk: Chunk, *, validate_crc: bool) -> list[Any]:
    """Schemas, channels and messages of one chunk (what ``mcap.stream_reader.breakup_chunk`` gives).

    The content comes from :func:`chunk_content` (bounded, CRC-checked); the records are cut with
    ``struct.unpack_from`` on the decompressed bytes, about 20x faster than mcap's stream reads
    (which cost about 30 us per message).  A record running past the chunk's end raises ValueError.
    """
    data = chunk_content(chunk, validate_crc=validate_crc)
    size = len(data)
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
            scan.truncated_at, scan.truncated_claim = pos, length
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
        claim = ("" if scan.truncated_claim is None else
                 f"its record claims {scan.truncated_claim} bytes, {len(buf) - scan.truncated_at - 9} are left; ")
        msg = (f"{p}: truncated at byte {scan.truncated_at} of {len(buf)} ({claim}no footer: the writer was killed "
               f"or the copy is incomplete; {scan.chunks} complete chunks, {len(scan.messages)} messages "
               f"readable); " + _RECOVER_HINT.format(bag=bag))
        raise BagError(msg)
    return scan


@dataclass(frozen=True)
class CheckReport:
    """Result of :func:`check_bag` (raised as BagError instead when something is wrong); CRC states are the
    first file's that is not "ok" (all "ok": "ok")."""

    path: Path
    files: int
    chunks: int
    chunks_without_crc: int
    messages: int
    counts: dict[str, int]
    data_crc: str
    summary_crc: str
    metadata_counts_match: bool | None

    def summary(self) -> str:
        per_topic = ", ".join(f"{t}: {n}" for t, n in sorted(self.counts.items()))
        where = f" of {self.files} files" if self.files > 1 else ""
        return (f"{self.path}: OK, {self.messages} messages in {self.chunks} chunks{where} "
                f"({self.chunks - self.chunks_without_crc} with CRC), data CRC {self.data_crc}, "
                f"summary CRC {self.summary_crc}; {per_topic}")


def check_bag(path: str | os.PathLike[str], *, require_crcs: bool = True) -> CheckReport:
    """Validate a bag completely; raise BagError naming the first problem.

    Checks: metadata.yaml present (for a directory), no ``.mcap`` of the directory left out of it, in every
    file of the bag a footer, every chunk CRC, the data-section and summary CRCs, and that metadata.yaml's
    counts (per topic, in total and per file) match the messages.  ``require_crcs`` also rejects chunks
    stored without CRC (other writers).  One file is held in memory at a time.
    """
    p = Path(path)
    meta = load_metadata(p, required=True) if p.is_dir() else {}
    counts: dict[str, int] = {}
    per_file: dict[str, int] = {}
    chunks = without_crc = 0
    data_crc = summary_crc = "ok"
    files = find_mcaps(p)
    unlisted = [f.name for f in mcap_files(p) if f not in files] if p.is_dir() else []
    if unlisted:
        msg = (f"{p}: {', '.join(unlisted)} not listed in metadata.yaml (a writer killed as it started the next "
               f"file); " + _RECOVER_HINT.format(bag=p))
        raise BagError(msg)
    for mcap_path in files:
        scan = scan_mcap(mcap_path)
        if require_crcs and scan.chunks_without_crc:
            msg = (f"{mcap_path}: {scan.chunks_without_crc} of {scan.chunks} chunks carry no CRC, so corruption "
                   f"cannot be detected (written by {scan.header.library if scan.header else 'unknown'})")
            raise BagError(msg)
        for m in scan.messages:
            topic = scan.channels[m.channel_id].topic if m.channel_id in scan.channels else f"#{m.channel_id}"
            counts[topic] = counts.get(topic, 0) + 1
        per_file[mcap_path.name] = len(scan.messages)
        chunks += scan.chunks
        without_crc += scan.chunks_without_crc
        data_crc = scan.data_crc if data_crc == "ok" else data_crc
        summary_crc = scan.summary_crc if summary_crc == "ok" else summary_crc
    total = sum(per_file.values())
    match: bool | None = None
    if meta:
        declared = {t["topic_metadata"]["name"]: int(t["message_count"])
                    for t in meta.get("topics_with_message_count") or []}
        match = all(counts.get(t, 0) == n for t, n in declared.items()) and \
            int(meta.get("message_count", -1)) == total
        if not match:
            msg = (f"{p / 'metadata.yaml'}: message counts {declared} (total {meta.get('message_count')}) do not "
                   f"match the .mcap ({counts}, total {total}); " + _RECOVER_HINT.format(bag=p))
            raise BagError(msg)
        for entry in meta.get("files") or []:
            name = str(entry.get("path", "")) if isinstance(entry, dict) else ""
            if name in per_file and int(entry.get("message_count", -1)) != per_file[name]:
                msg = (f"{p / 'metadata.yaml'}: file {name} declares {entry.get('message_count')} messages, it holds "
                       f"{per_file[name]}; " + _RECOVER_HINT.format(bag=p))
                raise BagError(msg)
    return CheckReport(path=p, files=len(files), chunks=chunks, chunks_without_crc=without_crc, messages=total,
                       counts=counts, data_crc=data_crc, summary_crc=summary_crc, metadata_counts_match=match)
