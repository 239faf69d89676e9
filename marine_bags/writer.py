"""Crash-safe rosbag2 writer: a bag directory with ``metadata.yaml`` and ``<name>_0.mcap``, ``<name>_1.mcap``, ...

The ``.mcap`` is written with the ``mcap`` library: profile ``ros2``, ``ros2msg`` schemas as
``ros2 bag record`` stores them, ``cdr`` channels with ``offered_qos_profiles`` and
``topic_type_hash`` metadata, chunks of ``chunk_size`` bytes (64-256 KiB) compressed with zstd
(or lz4) and each carrying the CRC-32 of its uncompressed content, a data-section CRC and a
summary CRC.  Every finished chunk is handed to the operating system at once (no user-space
buffer), so a SIGKILL loses only the chunk being filled; ``fsync=True`` also survives power loss.

The bag is split into files as rosbag2's ``max_bag_size`` does: once the file being written reaches
``max_file_size`` bytes it is finished (summary, footer) and the next one is started, so the chunk
index the ``mcap`` writer keeps in memory until a file's summary (about 1.4 KiB per chunk) never holds
more than one file's chunks.  Every file is a complete MCAP of its own (header, ``marine`` record,
schemas and channels of the topics it holds, ``rosbag2`` record at its close); ``metadata.yaml`` lists
them all (``relative_file_paths``, ``files``) and is rewritten at each split.

``metadata.yaml`` (rosbag2 version 9, the Jazzy layout) is written atomically when the bag opens
(with ``custom_data["marine.state"] = "open"`` and zero counts), again when a topic is added and at each
split (with the counts so far), and on :meth:`BagWriter.close` with the counts.  A deferred topic's MCAP
channel is registered at its first message, into the chunk that holds it, or at close; profiles
:meth:`BagWriter.start_channel` gives it then reach ``metadata.yaml`` at close (a rewrite, tens of ms of
YAML, would stall the writing loop; recovery reads them from the channel).  The scenario file content,
package version and git commit go into ``custom_data`` and into an MCAP metadata record ``marine`` written
at open (of each file), so they survive a crash too.  :func:`install_stop_handlers` turns SIGINT/SIGTERM
into a flag the writing loop polls, so the bag is closed outside the signal handler.
"""

from __future__ import annotations

import os
import signal
import subprocess
import threading
import time
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from types import FrameType, TracebackType
from typing import Any

import yaml
from mcap.opcode import Opcode
from mcap.writer import CompressionType, Writer

from marine_bags.errors import BagError
from marine_bags.msgdefs import message_definition, type_hash

__all__ = [
    "scenario_identity",
    "DEFAULT_CHUNK_SIZE", "DEFAULT_MAX_FILE_SIZE", "MAX_CHUNK_SIZE", "MIN_CHUNK_SIZE", "BagWriter", "FileEntry",
    "default_qos", "StopFlag", "install_stop_handlers", "metadata_info", "provenance", "write_metadata_yaml",
]

MIN_CHUNK_SIZE = 64 * 1024
MAX_CHUNK_SIZE = 256 * 1024
DEFAULT_CHUNK_SIZE = 128 * 1024
#: Bytes after which a bag file is closed and the next one started (0: never).  A Case 2 run's 128 KiB
#: chunks compress to about 21 kB, so a 32 MiB file holds about 1600 chunks, about 2 MiB of chunk index.
DEFAULT_MAX_FILE_SIZE = 32 * 2**20
ROSBAG2_VERSION = 9          # metadata.yaml version written by rosbag2 on Jazzy
PACKAGE_NAME = "marine-robust-control"

_CHUNK_OPCODE = bytes([Opcode.CHUNK])
_COMPRESSION = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}


class _DirectFile:
    """Write-through file for :class:`mcap.writer.Writer`: every write reaches the OS at once.

    The mcap writer writes one finished chunk (or one group of small records) per call, so this
    costs a few system calls per chunk.  Not a ``RawIOBase``, so the writer does not wrap it in
    a ``BufferedWriter`` (whose buffer a SIGKILL would lose).
    """

    def __init__(self, path: Path, *, fsync: bool) -> None:
        self._fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
        self._pos = 0
        self.chunks = 0     # chunk records written (the mcap writer writes each in a call of its own)
        self._fsync = fsync

    def write(self, data: bytes | bytearray | memoryview) -> int:
        view = memoryview(data)
        if view[:1] == _CHUNK_OPCODE:
            self.chunks += 1
        while view:
            written = os.write(self._fd, view)
            view = view[written:]
            self._pos += written
        return len(data)

    def tell(self) -> int:
        return self._pos

    def flush(self) -> None:
        if self._fsync:
            os.fsync(self._fd)

    def close(self) -> None:
        if self._fd >= 0:
            self.flush()
            os.close(self._fd)
            self._fd = -1


def default_qos(depth: int = 1000) -> dict[str, Any]:
    """rosbag2 v9 QoS entry: reliable, keep-last ``depth``, volatile, default durations."""
    zero = {"sec": 0, "nsec": 0}
    return {
        "history": "keep_last", "depth": depth, "reliability": "reliable", "durability": "volatile",
        "deadline": dict(zero), "lifespan": dict(zero), "liveliness": "automatic",
        "liveliness_lease_duration": dict(zero), "avoid_ros_namespace_conventions": False,
    }


def _git_commit() -> str:
    env = os.environ.get("MARINE_GIT_COMMIT")
    if env:
        return env
    root = Path(__file__).resolve().parents[1]
    if not (root / ".git").exists():
        return "unknown"
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                                text=True, timeout=5, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=5, check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return f"{commit}-dirty" if dirty else commit


#: The distributions whose versions decide a run's floats (with Python's), as a bag stores them.
FLOAT_DEPENDENCIES = ("numpy", "scipy", "pin", "ros-jazzy-rclpy")


def dependency_versions() -> str:
    """``python=3.11.7 numpy=2.4.6 ...``: the versions of Python and of :data:`FLOAT_DEPENDENCIES` here
    ("none" for one that is not installed)."""
    import platform

    parts = [f"python={platform.python_version()}"]
    for name in FLOAT_DEPENDENCIES:
        try:
            parts.append(f"{name}={version(name)}")
        except PackageNotFoundError:
            parts.append(f"{name}=none")
    return " ".join(parts)


def provenance(*, scenario_file: str | os.PathLike[str] | None = None,
               scenario_text: str | None = None) -> dict[str, str]:
    """``custom_data`` entries: package version, git commit, the versions the floats depend on
    (:func:`dependency_versions`), the scenario's name, vehicle and content (no path of the machine that
    recorded it)."""
    try:
        pkg_version = version(PACKAGE_NAME)
    except PackageNotFoundError:
        pkg_version = "0+unknown"
    data = {"marine.package_version": pkg_version, "marine.git_commit": _git_commit(),
            "marine.versions": dependency_versions()}
    if scenario_file is not None and str(scenario_file):
        path = Path(scenario_file)
        try:
            text = path.read_text(encoding="utf-8") if scenario_text is None else scenario_text
        except OSError as exc:
            msg = f"{path}: cannot read the scenario file to store in the bag: {exc.strerror}"
            raise BagError(msg) from exc
        data["marine.scenario"] = text
    elif scenario_text is not None:
        data["marine.scenario"] = scenario_text
    data.update(scenario_identity(data.get("marine.scenario", "")))
    return data


def scenario_identity(scenario_text: str) -> dict[str, str]:
    """``marine.vehicle`` and ``marine.scenario_name`` of a scenario text (its ``scenario`` section), where given.

    The tools look the vehicle up in the registry by this name instead of guessing it from a file name.
    """
    try:
        tree = yaml.safe_load(scenario_text) if scenario_text.strip() else None
    except yaml.YAMLError:
        return {}
    meta = ((tree or {}).get("scenario") or {}).get("ros__parameters") if isinstance(tree, dict) else None
    if not isinstance(meta, dict):
        return {}
    out = {}
    if meta.get("vehicle"):
        out["marine.vehicle"] = str(meta["vehicle"])
    if meta.get("name"):
        out["marine.scenario_name"] = str(meta["name"])
    return out


@dataclass
class FileEntry:
    """One file of a bag as ``metadata.yaml`` lists it: its name, messages and log-time span (ns)."""

    path: str
    message_count: int = 0
    start_ns: int = 2**63 - 1
    end_ns: int = 0

    def add(self, log_time_ns: int) -> None:
        """Count one message of log time ``log_time_ns``."""
        self.message_count += 1
        self.start_ns = min(self.start_ns, log_time_ns)
        self.end_ns = max(self.end_ns, log_time_ns)

    def info(self) -> dict[str, Any]:
        """The rosbag2 ``files`` entry."""
        count = self.message_count
        return {"path": self.path, "starting_time": {"nanoseconds_since_epoch": self.start_ns if count else 0},
                "duration": {"nanoseconds": max(0, self.end_ns - self.start_ns) if count else 0},
                "message_count": count}


def metadata_info(*, files: Iterable[FileEntry], topics: Iterable[Mapping[str, Any]], counts: Mapping[str, int],
                  custom_data: Mapping[str, str]) -> dict[str, Any]:
    """The ``rosbag2_bagfile_information`` mapping (rosbag2 version 9) of a bag of ``files`` (in order).

    ``topics`` holds ``{"name", "type", "qos" (list of v9 dicts), "type_description_hash"}``.
    """
    entries = list(files)
    total = sum(counts.values())
    spans = [(f.start_ns, f.end_ns) for f in entries if f.message_count]
    start = min(s for s, _ in spans) if spans else 0
    duration = max(e for _, e in spans) - start if spans else 0
    info = {
        "version": ROSBAG2_VERSION,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": duration},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": total,
        "topics_with_message_count": [
            {
                "topic_metadata": {
                    "name": t["name"], "type": t["type"], "serialization_format": "cdr",
                    "offered_qos_profiles": list(t["qos"]),
                    "type_description_hash": t["type_description_hash"],
                },
                "message_count": int(counts.get(t["name"], 0)),
            }
            for t in topics
        ],
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [f.path for f in entries],
        "files": [f.info() for f in entries],
        "custom_data": dict(custom_data),
        "ros_distro": "jazzy",
    }
    return info


def write_metadata_yaml(bag_dir: Path, info: Mapping[str, Any]) -> None:
    """Write ``bag_dir/metadata.yaml`` atomically (tmp file + rename)."""
    text = yaml.safe_dump({"rosbag2_bagfile_information": dict(info)}, sort_keys=False, allow_unicode=True)
    tmp = bag_dir / "metadata.yaml.tmp"
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(bag_dir / "metadata.yaml")


class BagWriter:
    """Write pre-serialized CDR messages into a rosbag2 MCAP bag directory.

    Usage::

        with BagWriter(path, scenario_file="scenarios/xauv/xauv_case1_1.yaml") as bag:
            bag.add_topic("odom", "nav_msgs/msg/Odometry")
            bag.write("odom", cdr_bytes, log_time_ns)

    ``path`` must not exist; the files are ``<path.name>_0.mcap``, ``<path.name>_1.mcap``, ... as rosbag2
    names them, the next one started when the current one reaches ``max_file_size`` bytes (0: one file).
    """

    def __init__(self, path: str | os.PathLike[str], *, chunk_size: int = DEFAULT_CHUNK_SIZE,
                 compression: str = "zstd", scenario_file: str | os.PathLike[str] | None = None,
                 scenario_text: str | None = None, custom_data: Mapping[str, str] | None = None,
                 fsync: bool = False, max_file_size: int = DEFAULT_MAX_FILE_SIZE) -> None:
        if not MIN_CHUNK_SIZE <= int(chunk_size) <= MAX_CHUNK_SIZE:
            msg = f"chunk_size = {chunk_size} must lie in [{MIN_CHUNK_SIZE}, {MAX_CHUNK_SIZE}] bytes"
            raise BagError(msg)
        if int(max_file_size) != 0 and int(max_file_size) < MIN_CHUNK_SIZE:
            msg = f"max_file_size = {max_file_size} must be 0 (one file) or at least {MIN_CHUNK_SIZE} bytes"
            raise BagError(msg)
        if compression not in _COMPRESSION:
            msg = f"compression = {compression!r} must be one of {sorted(_COMPRESSION)}"
            raise BagError(msg)
        self.path = Path(path)
        self.max_file_size = int(max_file_size)
        self.files: list[FileEntry] = [FileEntry(self._file_name(0))]   # the last one is being written
        self.chunk_size = int(chunk_size)
        self.compression = compression
        self.custom_data: dict[str, str] = provenance(scenario_file=scenario_file, scenario_text=scenario_text)
        for key, value in (custom_data or {}).items():
            if not isinstance(value, str):
                msg = f"custom_data[{key!r}] = {value!r} must be a string"
                raise BagError(msg)
            self.custom_data[key] = value
        self._fsync = fsync
        self._file: _DirectFile | None = None
        self._writer: Writer | None = None
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._topics: list[dict[str, Any]] = []
        self._deferred: dict[str, dict[str, Any]] = {}     # topics whose MCAP channel is not registered yet
        self.counts: dict[str, int] = {}
        self._done_bytes = 0        # bytes and chunks of the finished files
        self._done_chunks = 0
        self._lock = threading.Lock()
        self.closed = False

    # -- life cycle -------------------------------------------------------------------------
    def open(self) -> BagWriter:
        """Create the directory, start the ``.mcap`` and write the provisional ``metadata.yaml``."""
        if self._writer is not None or self.closed:
            msg = f"{self.path}: bag writer already opened"
            raise BagError(msg)
        try:
            self.path.mkdir(parents=True, exist_ok=False)
        except FileExistsError:
            msg = f"{self.path}: exists already, not overwriting"
            raise BagError(msg) from None
        self._start_file()
        self._write_metadata(state="open")
        return self

    def __enter__(self) -> BagWriter:
        return self.open() if self._writer is None else self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    def close(self) -> None:
        """Finish the ``.mcap`` (last chunk, indexes, summary, footer) and rewrite ``metadata.yaml``."""
        with self._lock:
            if self.closed or self._writer is None or self._file is None:
                self.closed = True
                return
            for entry in list(self._deferred.values()):    # topics without messages keep their profiles
                self._register_channel(self._writer, entry)
            self._finish_file(state="closed")
            self._writer = None
            self.closed = True
            self._write_metadata(state="closed")

    # -- topics and messages ----------------------------------------------------------------
    def add_topic(self, topic: str, msgtype: str, *, qos: Iterable[Mapping[str, Any]] | None = None,
                  deferred: bool = False) -> int | None:
        """Register ``topic`` of type ``msgtype`` (``pkg/msg/Name``) with the rosbag2 ``qos`` profiles
        (default ``[default_qos()]``); return its channel id.

        ``deferred``: metadata.yaml lists the topic at once, its MCAP channel comes later (None returned):
        from :meth:`start_channel`, else from its first :meth:`write` or from :meth:`close`, with ``qos``.
        """
        writer = self._require_open()
        if topic in self.counts:
            msg = f"{self.path}: topic {topic!r} added twice"
            raise BagError(msg)
        if msgtype.count("/") == 1:
            pkg, name = msgtype.split("/")
            msgtype = f"{pkg}/msg/{name}"
        qos_list = [dict(q) for q in qos] if qos is not None else [default_qos()]
        entry = {"name": topic, "type": msgtype, "qos": qos_list, "type_description_hash": type_hash(msgtype)}
        channel = None
        with self._lock:
            if msgtype not in self._schemas:
                self._register_schema(writer, msgtype)
            self._topics.append(entry)
            self.counts[topic] = 0
            if deferred:
                self._deferred[topic] = entry
            else:
                channel = self._register_channel(writer, entry)
        self._write_metadata(state="open")
        return channel

    def is_deferred(self, topic: str) -> bool:
        """Whether ``topic`` was added ``deferred`` and has no MCAP channel yet."""
        return topic in self._deferred

    def start_channel(self, topic: str, qos: Iterable[Mapping[str, Any]] | None = None) -> int:
        """Register the MCAP channel of the deferred ``topic``; return its id.

        ``qos`` (when given) replaces the topic's profiles: in the channel, and in metadata.yaml when it
        is next written (at close at the latest).
        """
        writer = self._require_open()
        with self._lock:
            entry = self._deferred.get(topic)
            if entry is None:
                msg = f"{self.path}: topic {topic!r} is not a deferred topic without channel"
                raise BagError(msg)
            if qos is not None:
                entry["qos"] = [dict(q) for q in qos]
            return self._register_channel(writer, entry)

    @property
    def topics(self) -> dict[str, str]:
        """``{topic: msgtype}`` of the registered topics."""
        return {t["name"]: t["type"] for t in self._topics}

    @property
    def message_count(self) -> int:
        return sum(self.counts.values())

    @property
    def mcap_path(self) -> Path:
        """The ``.mcap`` being written (the last one once closed)."""
        return self.path / self.files[-1].path

    @property
    def bytes_written(self) -> int:
        """Bytes of the bag's files that reached the OS so far (the chunk being filled excluded)."""
        return self._done_bytes + (self._file.tell() if self._file is not None else 0)

    @property
    def chunk_flushes(self) -> int:
        """Chunks written to the OS so far, in every file (each one is crash-safe from then on)."""
        return self._done_chunks + (self._file.chunks if self._file is not None else 0)

    def write(self, topic: str, data: bytes | bytearray | memoryview, log_time_ns: int,
              publish_time_ns: int | None = None) -> None:
        """Append one serialized (CDR) message; ``log_time_ns`` orders it in the bag."""
        writer = self._require_open()
        log_time_ns = int(log_time_ns)
        with self._lock:
            channel = self._channels.get(topic)
            if channel is None:
                entry = self._deferred.get(topic)
                if entry is None:
                    msg = f"{self.path}: topic {topic!r} was not added (add_topic first)"
                    raise BagError(msg)
                channel = self._register_channel(writer, entry)
            writer.add_message(channel_id=channel, log_time=log_time_ns, data=bytes(data),
                               publish_time=log_time_ns if publish_time_ns is None else int(publish_time_ns),
                               sequence=self.counts[topic] & 0xFFFFFFFF)
            self.counts[topic] += 1
            self.files[-1].add(log_time_ns)
            self._split_if_full()

    def flush(self) -> None:
        """Close the chunk being filled now (it becomes crash-safe; compression suffers if frequent)."""
        writer = self._require_open()
        with self._lock:
            writer.flush()
            self._split_if_full()

    # -- internals --------------------------------------------------------------------------
    def _require_open(self) -> Writer:
        if self._writer is None:
            msg = f"{self.path}: bag is not open" + (" (already closed)" if self.closed else "")
            raise BagError(msg)
        return self._writer

    def _file_name(self, index: int) -> str:
        return f"{self.path.name}_{index}.mcap"

    def _start_file(self) -> None:
        """Start the ``.mcap`` of ``self.files[-1]``: header, ``marine`` record, the schemas of every topic and
        the channels of the topics that have one (lock held, or not open yet)."""
        self._file = _DirectFile(self.mcap_path, fsync=self._fsync)
        writer = Writer(self._file, chunk_size=self.chunk_size,  # type: ignore[arg-type]
                        compression=_COMPRESSION[self.compression], enable_crcs=True, enable_data_crcs=True)
        writer.start(profile="ros2", library=f"marine_bags/{self.custom_data['marine.package_version']}")
        writer.add_metadata("marine", {**self.custom_data, "marine.state": "open"})
        self._file.flush()
        self._writer = writer
        started = [t for t in self._topics if t["name"] in self._channels]
        self._schemas.clear()
        self._channels.clear()
        for msgtype in dict.fromkeys(t["type"] for t in self._topics):
            self._register_schema(writer, msgtype)
        for entry in started:
            self._register_channel(writer, entry)

    def _finish_file(self, *, state: str) -> None:
        """Finish the ``.mcap`` being written: last chunk, the ``rosbag2`` record (rosbag2 keeps a copy of
        metadata.yaml in each file), indexes, summary, footer (lock held)."""
        assert self._writer is not None and self._file is not None
        meta = yaml.safe_dump(self._metadata_info(state=state), sort_keys=False, allow_unicode=True)
        self._writer.add_metadata("rosbag2", {"serialized_metadata": meta})
        self._writer.finish()
        self._file.close()
        self._done_bytes += self._file.tell()
        self._done_chunks += self._file.chunks

    def _split_if_full(self) -> None:
        """Finish the file being written once it holds ``max_file_size`` bytes and start the next one, then
        rewrite ``metadata.yaml`` listing it (lock held).  A crash in between leaves a complete last file
        listed, or an unlisted next one that recovery finds."""
        if not self.max_file_size or self._file is None or self._file.tell() < self.max_file_size:
            return
        self._finish_file(state="open")
        self.files.append(FileEntry(self._file_name(len(self.files))))
        self._start_file()
        self._write_metadata(state="open")

    def _register_schema(self, writer: Writer, msgtype: str) -> None:
        self._schemas[msgtype] = writer.register_schema(name=msgtype, encoding="ros2msg",
                                                        data=message_definition(msgtype).encode())

    def _register_channel(self, writer: Writer, entry: Mapping[str, Any]) -> int:
        """Register the MCAP channel of the topic ``entry`` (lock held); return its id."""
        metadata = {"offered_qos_profiles": yaml.safe_dump(entry["qos"], sort_keys=False).strip()}
        if entry["type_description_hash"]:
            metadata["topic_type_hash"] = entry["type_description_hash"]
        channel = writer.register_channel(topic=entry["name"], message_encoding="cdr",
                                          schema_id=self._schemas[entry["type"]], metadata=metadata)
        self._channels[entry["name"]] = channel
        self._deferred.pop(entry["name"], None)
        return channel

    def _metadata_info(self, *, state: str) -> dict[str, Any]:
        return metadata_info(files=self.files, topics=self._topics, counts=self.counts,
                             custom_data={**self.custom_data, "marine.state": state})

    def _write_metadata(self, *, state: str) -> None:
        write_metadata_yaml(self.path, self._metadata_info(state=state))


class StopFlag:
    """What the SIGINT/SIGTERM handler of :func:`install_stop_handlers` sets: a plain attribute.

    Not a ``threading.Event``: a signal handler runs in the main thread between two bytecodes, and
    if it interrupts that thread inside ``Event.wait`` while it holds the Event's internal lock,
    ``Event.set`` in the handler waits for that lock forever.  The recorder hung on SIGINT this way
    now and then (killed after the launcher's 15 s, twice in a few hundred lock-step runs).
    """

    #: Longest sleep of :meth:`wait` between two looks at the flag (s).
    SLICE_S = 0.01

    def __init__(self) -> None:
        self._set = False

    def set(self) -> None:
        self._set = True

    def is_set(self) -> bool:
        return self._set

    def wait(self, timeout: float) -> bool:
        """Sleep until the flag is set or ``timeout`` seconds passed; whether it is set."""
        deadline = time.monotonic() + timeout
        while not self._set:
            left = deadline - time.monotonic()
            if left <= 0.0:
                break
            time.sleep(min(left, self.SLICE_S))
        return self._set


def install_stop_handlers(signals: Iterable[int] = (signal.SIGINT, signal.SIGTERM)) -> StopFlag:
    """Replace the handlers of ``signals`` by one that only sets the returned flag.

    The writing loop polls the flag and closes the bag itself; nothing is written from inside
    the signal handler, so a signal arriving mid-write cannot leave a half-updated chunk.
    """
    flag = StopFlag()

    def _handler(signum: int, frame: FrameType | None) -> None:
        flag.set()

    for sig in signals:
        signal.signal(sig, _handler)
    return flag

