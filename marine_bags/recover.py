"""``marine bag recover BAG_DIR``: make a bag readable again after a crash (``marine bag check`` validates).

Recovery reads each file of the bag (those ``metadata.yaml`` lists, then any other ``.mcap`` of the
directory: one the writer started after its last ``metadata.yaml``) record by record.  A file that
validates, before the last, is kept as it is (a split bag's files before the one being written were
closed complete); the last file and any damaged one are rewritten from the chunks whose CRC holds (a
killed writer loses only the chunk it was filling; a chunk that fails its CRC is dropped and reported)
as complete, indexed ``.mcap`` files (same schemas, channels, messages in their order, the ``marine``
provenance record), and ``metadata.yaml`` is rewritten with the true counts of every file.  A topic the
old ``metadata.yaml`` lists without a channel in any readable chunk (a deferred channel not written yet)
keeps its listed profiles, with no messages, its channel in the last file.  A rewritten file is kept
beside it as ``<name>_<k>.mcap.orig`` unless ``--no-backup``.

Exit codes: 0 bag valid (or recovered), 1 bag invalid (``--check``) or not recoverable, 2 usage.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from mcap.writer import CompressionType, Writer

from marine_bags.errors import BagError
from marine_bags.mcap_scan import MAGIC, McapScan, check_bag, find_mcaps, load_metadata, mcap_files, scan_mcap
from marine_bags.msgdefs import message_definition
from marine_bags.writer import (
    DEFAULT_CHUNK_SIZE,
    FileEntry,
    _DirectFile,
    default_qos,
    metadata_info,
    write_metadata_yaml,
)
from marine_msgs_py.untrusted import load_untrusted_yaml

__all__ = ["RecoveryReport", "recover_bag"]


class RecoveryReport:
    """What :func:`recover_bag` did."""

    def __init__(self, *, path: Path, counts: dict[str, int], chunks: int, bad_chunks: list[str],
                 dropped_bytes: int, was_valid: bool, backups: list[Path], files: int = 1,
                 rewritten: list[Path] | None = None) -> None:
        self.path = path
        self.counts = counts
        self.chunks = chunks
        self.bad_chunks = bad_chunks
        self.dropped_bytes = dropped_bytes
        self.was_valid = was_valid
        self.backups = backups
        self.files = files
        self.rewritten = rewritten or []

    @property
    def messages(self) -> int:
        return sum(self.counts.values())

    def summary(self) -> str:
        if self.was_valid:
            return f"{self.path}: bag is valid, nothing to recover ({self.messages} messages)"
        text = (f"{self.path}: recovered {self.messages} messages from {self.chunks} complete chunks; "
                f"dropped {self.dropped_bytes} trailing bytes (the chunk being written, lost) and "
                f"{len(self.bad_chunks)} corrupt chunks")
        if self.files > 1:
            text += (f"\n  {self.files} files, {self.files - len(self.rewritten)} complete and kept, rewritten: "
                     + ", ".join(p.name for p in self.rewritten))
        for reason in self.bad_chunks:
            text += f"\n  dropped: {reason}"
        for backup in self.backups:
            text += f"\n  original kept as {backup}"
        return text


def _profiles(value: Any) -> list[dict[str, Any]]:
    """rosbag2 ``offered_qos_profiles`` (a list, or its YAML text); ``[default_qos()]`` if none or unreadable."""
    if isinstance(value, str):
        try:
            value = load_untrusted_yaml(value, "offered_qos_profiles", error=BagError)
        except BagError:
            value = None
    if not isinstance(value, list) or not value:
        return [default_qos()]
    return [dict(p) for p in value if isinstance(p, dict)] or [default_qos()]


@dataclass
class _FileRead:
    """What the first pass learnt of one file of the bag."""

    path: Path
    entry: FileEntry
    valid: bool                                  # complete, every chunk and CRC holds
    topics: list[dict[str, Any]] = field(default_factory=list)   # its channels as metadata_info topics
    counts: dict[str, int] = field(default_factory=dict)
    schemas: set[str] = field(default_factory=set)                # the names of its schemas


def _scan(path: Path) -> McapScan:
    """Every readable record of ``path``; a file cut inside its magic (the writer killed as it created it)
    reads as an empty, truncated one."""
    data = path.read_bytes()
    return scan_mcap(path, allow_truncated=True, on_error="skip", data=MAGIC if MAGIC.startswith(data) else data)


def _read_file(path: Path) -> tuple[_FileRead, McapScan]:
    scan = _scan(path)
    read = _FileRead(path, FileEntry(path.name), valid=scan.complete and not scan.bad_chunks
                     and scan.summary_crc != "mismatch", schemas={s.name for s in scan.schemas.values()})
    for ch in sorted(scan.channels.values(), key=lambda c: c.id):
        channel_schema = scan.schemas.get(ch.schema_id)
        read.topics.append({"name": ch.topic, "type": channel_schema.name if channel_schema else "",
                            "qos": _profiles(ch.metadata.get("offered_qos_profiles")),
                            "type_description_hash": ch.metadata.get("topic_type_hash", "")})
        read.counts[ch.topic] = 0
    for m in scan.messages:
        if m.channel_id in scan.channels:
            read.counts[scan.channels[m.channel_id].topic] += 1
            read.entry.add(m.log_time)
    return read, scan


def _listed_topics(meta: dict[str, Any], known: set[str], schemas: set[str]) -> list[dict[str, Any]]:
    """The topics ``metadata.yaml`` lists that no readable channel has, with a type installed here or among
    ``schemas`` (those of the file that will hold their channels)."""
    out = []
    for entry in meta.get("topics_with_message_count") or []:
        listed = entry.get("topic_metadata") or {}
        name, msgtype = str(listed.get("name") or ""), str(listed.get("type") or "")
        if not name or name in known:
            continue
        if msgtype not in schemas:
            try:
                message_definition(msgtype)
            except BagError:
                continue
        known.add(name)
        out.append({"name": name, "type": msgtype, "qos": _profiles(listed.get("offered_qos_profiles")),
                    "type_description_hash": str(listed.get("type_description_hash") or "")})
    return out


def _rewrite(path: Path, scan: McapScan, custom: dict[str, str], extra: list[dict[str, Any]],
             info: dict[str, Any], *, backup: bool) -> Path | None:
    """Rewrite ``path`` from ``scan`` (its readable records) plus the channels of the ``extra`` topics; return the
    backup of the damaged file (None: deleted)."""
    tmp = path.with_name(path.name + ".recovering")
    if tmp.exists():
        tmp.unlink()
    out = _DirectFile(tmp, fsync=True)
    writer = Writer(out, chunk_size=DEFAULT_CHUNK_SIZE, compression=CompressionType.ZSTD,  # type: ignore[arg-type]
                    enable_crcs=True, enable_data_crcs=True)
    writer.start(profile=scan.header.profile if scan.header else "ros2", library="marine_bags/recover")
    writer.add_metadata("marine", custom)
    schema_ids: dict[int, int] = {}
    channel_ids: dict[int, int] = {}
    for sid, schema in sorted(scan.schemas.items()):
        schema_ids[sid] = writer.register_schema(schema.name, schema.encoding, schema.data)
    for cid, ch in sorted(scan.channels.items()):
        channel_ids[cid] = writer.register_channel(ch.topic, ch.message_encoding, schema_ids.get(ch.schema_id, 0),
                                                   dict(ch.metadata))
    schema_by_name = {scan.schemas[sid].name: new_id for sid, new_id in schema_ids.items()}
    for topic in extra:
        if topic["type"] not in schema_by_name:
            schema_by_name[topic["type"]] = writer.register_schema(topic["type"], "ros2msg",
                                                                   message_definition(topic["type"]).encode())
        metadata = {"offered_qos_profiles": yaml.safe_dump(topic["qos"], sort_keys=False).strip()}
        if topic["type_description_hash"]:
            metadata["topic_type_hash"] = topic["type_description_hash"]
        writer.register_channel(topic["name"], "cdr", schema_by_name[topic["type"]], metadata)
    for m in scan.messages:
        if m.channel_id in channel_ids:
            writer.add_message(channel_ids[m.channel_id], m.log_time, m.data, m.publish_time, m.sequence)
    writer.add_metadata("rosbag2", {"serialized_metadata": yaml.safe_dump(info, sort_keys=False)})
    writer.finish()
    out.close()
    backup_path: Path | None = None
    if backup:
        backup_path = path.with_name(path.name + ".orig")
        path.replace(backup_path)
    tmp.replace(path)
    return backup_path


def recover_bag(bag_dir: str | os.PathLike[str], *, backup: bool = True, force: bool = False) -> RecoveryReport:
    """Rewrite ``bag_dir``'s last ``.mcap`` and every damaged one from their readable chunks, and its
    ``metadata.yaml`` (``force``: every file).

    A bag that passes :func:`~marine_bags.mcap_scan.check_bag` is left alone unless ``force``.  The bag's
    files are read one at a time (twice for a rewritten one), so memory stays that of one file.
    """
    bag = Path(bag_dir)
    if not bag.is_dir():
        msg = f"{bag}: not a bag directory (give the directory holding metadata.yaml and the .mcap)"
        raise BagError(msg)
    meta = load_metadata(bag, required=False)
    files = find_mcaps(bag)
    files += [f for f in mcap_files(bag) if f not in files]
    if not force:
        try:
            report = check_bag(bag, require_crcs=False)
        except BagError:
            pass
        else:
            return RecoveryReport(path=bag, counts=report.counts, chunks=report.chunks, bad_chunks=[],
                                  dropped_bytes=0, was_valid=True, backups=[], files=report.files)
    custom: dict[str, str] = {str(k): str(v) for k, v in (meta.get("custom_data") or {}).items()}
    reads: list[_FileRead] = []
    chunks = dropped = 0
    bad: list[str] = []
    for path in files:
        read, scan = _read_file(path)
        reads.append(read)
        chunks += scan.chunks
        dropped += scan.size - scan.truncated_at if scan.truncated_at is not None else 0
        bad += [f"{path.name}: {reason}" if len(files) > 1 else reason for reason in scan.bad_chunks]
        if len(reads) == 1:
            for record in scan.metadata:
                if record.name == "marine":
                    custom = {**record.metadata, **custom}
    messages = sum(r.entry.message_count for r in reads)
    custom["marine.state"] = "recovered"
    custom["marine.recovery"] = (f"{messages} messages from {chunks} chunks; "
                                 f"{dropped} trailing bytes and {len(bad)} corrupt chunks dropped")
    topics: dict[str, dict[str, Any]] = {}
    counts: dict[str, int] = {}
    for read in reads:
        for topic in read.topics:
            topics.setdefault(topic["name"], topic)
        for name, n in read.counts.items():
            counts[name] = counts.get(name, 0) + n
    extra = _listed_topics(meta, set(topics), reads[-1].schemas)
    counts.update({t["name"]: 0 for t in extra})
    info = metadata_info(files=[r.entry for r in reads], topics=[*topics.values(), *extra], counts=counts,
                         custom_data=custom)
    rewrite = [r.path for i, r in enumerate(reads) if force or not r.valid or i == len(reads) - 1]
    backups = []
    for path in rewrite:
        kept = _rewrite(path, _scan(path), custom, extra if path == reads[-1].path else [], info, backup=backup)
        backups += [kept] if kept is not None else []
    write_metadata_yaml(bag, info)
    return RecoveryReport(path=bag, counts=counts, chunks=chunks, bad_chunks=bad, dropped_bytes=dropped,
                          was_valid=False, backups=backups, files=len(reads), rewritten=rewrite)
