"""A :class:`~marine_bags.writer.BagWriter` in a child process, fed through a pipe.

The composed recorder (``RecorderNode(polled=False)``, :mod:`marine_tools.composed`) shares its
process's one Python thread with every node of the loop; writing MCAP in pure Python (about 20 us
per message, 11 messages per XAUV step) would lengthen every lock-step step.
:class:`BagWriterProcess` has the part of the writer's interface the recorder uses: it frames
each message (topic index, log time, publish time, the CDR bytes) into a buffer that goes to the
child's stdin when :data:`SEND_BYTES` are pending, at every :meth:`BagWriterProcess.send_pending`
(the recorder's tick) and at :meth:`BagWriterProcess.close`; the child
(``python -m marine_bags.writer_process``) writes them in order with a BagWriter, on the other
core.  The bag is the one a BagWriter of the recorder's own would write (same messages, same
order, same times).  The child ignores SIGINT and SIGTERM and closes the bag when its stdin ends,
so also when the parent dies; it reports ``stats <bytes written> <chunk flushes>`` on its stdout
whenever a chunk went out, and logs its CPU time on stderr at exit (the benchmarks count it).
"""

from __future__ import annotations

import json
import os
import resource
import signal
import struct
import subprocess
import sys
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import IO, Any

from marine_bags.writer import BagError, BagWriter

__all__ = ["SEND_BYTES", "BagWriterProcess", "main"]

#: Pending bytes that make a write go to the child at once (a pipe holds 64 KiB).
SEND_BYTES = 32 * 1024
#: Wall seconds :meth:`BagWriterProcess.close` waits for the child to finish the bag.
CLOSE_TIMEOUT_S = 60.0
_TOPIC = struct.Struct("<cI")           # b"T", length of the JSON entry
_MESSAGE = struct.Struct("<cIqqI")      # b"M", topic index, log time, publish time, length
_CLOSE = b"C"


class BagWriterProcess:
    """What the recorder calls on a BagWriter, with the writing done by a child process."""

    def __init__(self, path: str | os.PathLike[str], *, chunk_size: int, compression: str,
                 scenario_file: str | None = None, custom_data: Mapping[str, str] | None = None) -> None:
        self.path = Path(path)
        self._config = {"path": str(self.path), "chunk_size": int(chunk_size), "compression": compression,
                        "scenario_file": scenario_file, "custom_data": dict(custom_data or {})}
        self.counts: dict[str, int] = {}
        self.message_count = 0
        self.bytes_written = 0
        self.chunk_flushes = 0
        self.closed = False
        self._index: dict[str, int] = {}
        self._pending = bytearray()
        self._stats_tail = b""
        self._proc: subprocess.Popen[bytes] | None = None

    def open(self) -> BagWriterProcess:
        """Start the child and let it open the bag (BagError as BagWriter.open raises it)."""
        self._proc = subprocess.Popen([sys.executable, "-m", "marine_bags.writer_process"],
                                      stdin=subprocess.PIPE, stdout=subprocess.PIPE)
        assert self._proc.stdin is not None and self._proc.stdout is not None
        self._proc.stdin.write(json.dumps(self._config).encode() + b"\n")
        self._proc.stdin.flush()
        answer = self._proc.stdout.readline().decode().strip()
        if answer != "ok":
            self._proc.wait()
            self.closed = True
            raise BagError(answer.removeprefix("error ") or f"bag writer process exited with {self._proc.returncode}")
        os.set_blocking(self._proc.stdout.fileno(), False)
        return self

    def add_topic(self, topic: str, msgtype: str, *, qos: Iterable[Mapping[str, Any]] | None = None) -> None:
        """Register ``topic`` of type ``msgtype`` (sent with the next messages)."""
        if topic in self._index:
            msg = f"{self.path}: topic {topic!r} added twice"
            raise BagError(msg)
        entry = json.dumps({"topic": topic, "msgtype": msgtype, "qos": None if qos is None else list(qos)}).encode()
        self._pending += _TOPIC.pack(b"T", len(entry)) + entry
        self._index[topic] = len(self._index)
        self.counts[topic] = 0

    def write(self, topic: str, data: bytes, log_time_ns: int, publish_time_ns: int | None = None) -> None:
        """Queue one serialized message (sent at once when :data:`SEND_BYTES` are pending)."""
        index = self._index.get(topic)
        if index is None or self.closed:
            msg = f"{self.path}: topic {topic!r} was not added (add_topic first)" if index is None \
                else f"{self.path}: bag is not open (already closed)"
            raise BagError(msg)
        log_time_ns = int(log_time_ns)
        publish = log_time_ns if publish_time_ns is None else int(publish_time_ns)
        self._pending += _MESSAGE.pack(b"M", index, log_time_ns, publish, len(data))
        self._pending += data
        self.counts[topic] += 1
        self.message_count += 1
        if len(self._pending) >= SEND_BYTES:
            self.send_pending()

    def send_pending(self) -> None:
        """Send what is pending to the child; read the statistics it reported."""
        if self._proc is None or self.closed:
            return
        assert self._proc.stdin is not None
        if self._pending:
            try:
                self._proc.stdin.write(self._pending)
                self._proc.stdin.flush()
            except BrokenPipeError as exc:
                msg = f"{self.path}: the bag writer process ended early ({self._proc.poll()})"
                raise BagError(msg) from exc
            self._pending.clear()
        self._read_stats()

    def _read_stats(self) -> None:
        assert self._proc is not None and self._proc.stdout is not None
        lines = (self._stats_tail + (self._proc.stdout.read() or b"")).split(b"\n")
        self._stats_tail = lines.pop()          # a line the child has not finished yet
        for line in (raw.decode() for raw in lines):
            fields = line.split()
            if len(fields) == 3 and fields[0] == "stats":
                self.bytes_written, self.chunk_flushes = int(fields[1]), int(fields[2])

    def close(self) -> None:
        """Send the rest, let the child finish the bag (last chunk, indexes, metadata.yaml) and exit."""
        if self.closed or self._proc is None:
            self.closed = True
            return
        self.send_pending()
        assert self._proc.stdin is not None and self._proc.stdout is not None
        self._proc.stdin.write(_CLOSE)
        self._proc.stdin.close()
        code = self._proc.wait(timeout=CLOSE_TIMEOUT_S)
        os.set_blocking(self._proc.stdout.fileno(), True)
        self._read_stats()
        self.closed = True
        if code != 0:
            msg = f"{self.path}: the bag writer process exited with {code}"
            raise BagError(msg)


def _serve(source: IO[bytes], report: IO[str]) -> int:
    """The child: open the bag of the first line's config, write the framed entries, close."""
    config = json.loads(source.readline())
    try:
        writer = BagWriter(config["path"], chunk_size=config["chunk_size"], compression=config["compression"],
                           scenario_file=config["scenario_file"], custom_data=config["custom_data"]).open()
    except BagError as exc:
        print(f"error {exc}", file=report, flush=True)
        return 1
    print("ok", file=report, flush=True)
    names: list[str] = []
    flushes = 0
    read = source.read
    while (kind := read(1)) and kind != _CLOSE:
        if kind == b"T":
            (length,) = struct.unpack("<I", read(4))
            entry = json.loads(read(length))
            writer.add_topic(entry["topic"], entry["msgtype"], qos=entry["qos"])
            names.append(entry["topic"])
        elif kind == b"M":
            index, log_time, publish_time, length = _MESSAGE.unpack(kind + read(_MESSAGE.size - 1))[1:]
            writer.write(names[index], read(length), log_time, publish_time)
            if writer.chunk_flushes != flushes:
                flushes = writer.chunk_flushes
                print(f"stats {writer.bytes_written} {flushes}", file=report, flush=True)
        else:
            print(f"bag writer process: unknown frame {kind!r}: closing the bag", file=sys.stderr)
            break
    writer.close()
    print(f"stats {writer.bytes_written} {writer.chunk_flushes}", file=report, flush=True)
    return 0


def main() -> int:
    """``python -m marine_bags.writer_process`` (started by :class:`BagWriterProcess`)."""
    for s in (signal.SIGINT, signal.SIGTERM):
        signal.signal(s, signal.SIG_IGN)
    code = _serve(sys.stdin.buffer, sys.stdout)
    usage = resource.getrusage(resource.RUSAGE_SELF)
    print(f"[bag writer process]: CPU time: {usage.ru_utime:.3f} s user, {usage.ru_stime:.3f} s system",
          file=sys.stderr)
    return code


if __name__ == "__main__":
    raise SystemExit(main())
