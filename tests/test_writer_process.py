"""The bag writer in a child process (marine_bags/writer_process.py, the composed recorder's).

It writes the bag a BagWriter of one's own writes (every message, in order, same times and
counts, the same metadata topics), small chunks included (statistics come back from the child);
a bag directory that exists is refused at open as BagWriter refuses it; when the parent goes away
without closing (its end of the pipe closes), the child still finishes a readable bag.
"""

from __future__ import annotations

import os

import pytest

from marine_bags.reader import BagReader
from marine_bags.writer import MIN_CHUNK_SIZE, BagError, BagWriter, default_qos
from marine_bags.writer_process import BagWriterProcess

TOPICS = {"/odom": "nav_msgs/msg/Odometry", "/clock": "rosgraph_msgs/msg/Clock"}


def _messages(count: int) -> list[tuple[str, bytes, int, int]]:
    """(topic, payload, log time, publish time): distinct payloads of a few hundred bytes."""
    return [("/odom" if k % 3 else "/clock", os.urandom(200 + k % 50), 1_000 * k, 1_000 * k + 7) for k in range(count)]


def _write(writer, messages) -> None:
    writer.open()
    for topic, msgtype in TOPICS.items():
        writer.add_topic(topic, msgtype, qos=[default_qos(10)])
    for topic, data, log_time, publish_time in messages:
        writer.write(topic, data, log_time, publish_time)
    writer.close()


def _read(path):
    reader = BagReader(path)
    out = [(m.topic, bytes(m.data), m.log_time_ns, m.publish_time_ns) for m in reader.messages()]
    reader.close()
    return out


def test_the_child_writes_the_bag_a_bag_writer_writes(tmp_path):
    messages = _messages(3000)           # about 700 KB: several chunks of the minimum size
    custom = {"marine.recorder_node": "/recorder"}
    own = BagWriter(tmp_path / "own" / "bag", chunk_size=MIN_CHUNK_SIZE, compression="zstd", custom_data=custom)
    child = BagWriterProcess(tmp_path / "child" / "bag", chunk_size=MIN_CHUNK_SIZE, compression="zstd",
                             custom_data=custom)
    _write(own, messages)
    _write(child, messages)
    assert _read(tmp_path / "child" / "bag") == _read(tmp_path / "own" / "bag") == messages
    assert child.counts == own.counts == {"/odom": 2000, "/clock": 1000}
    assert child.message_count == 3000
    assert child.chunk_flushes == own.chunk_flushes > 1
    assert child.bytes_written == own.bytes_written        # the same bag name: the same bytes
    assert child.closed
    with pytest.raises(BagError, match="not open"):
        child.write("/odom", b"x", 0)


def test_an_existing_bag_directory_is_refused_at_open(tmp_path):
    (tmp_path / "taken").mkdir()
    with pytest.raises(BagError, match="exists already"):
        BagWriterProcess(tmp_path / "taken", chunk_size=MIN_CHUNK_SIZE, compression="none").open()


def test_the_child_closes_the_bag_when_the_parent_goes_away(tmp_path):
    writer = BagWriterProcess(tmp_path / "orphan", chunk_size=MIN_CHUNK_SIZE, compression="lz4")
    writer.open()
    writer.add_topic("/odom", TOPICS["/odom"])
    messages = [m for m in _messages(90) if m[0] == "/odom"]
    for topic, data, log_time, publish_time in messages:
        writer.write(topic, data, log_time, publish_time)
    writer.send_pending()
    proc = writer._proc
    assert proc is not None and proc.stdin is not None
    proc.stdin.close()                   # what the parent's death does to the pipe: no close frame
    assert proc.wait(timeout=30) == 0
    assert _read(tmp_path / "orphan") == messages
