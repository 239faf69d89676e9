"""Split bags (docs/BAGS.md, "Format"): ``BagWriter(max_file_size=...)`` closes each ``.mcap`` at the size
limit and starts the next, as rosbag2's ``max_bag_size`` does; every reader of the project reads the files
as one bag, a stock reader (``rosbags``) reads them from ``metadata.yaml``; a SIGKILL during a later file
leaves the earlier ones complete and the last recoverable; the writer's memory stays that of one file."""

from __future__ import annotations

import hashlib
import os
import pickle
import signal
import subprocess
import sys
import textwrap
import tracemalloc
from pathlib import Path

import pytest
import yaml

from marine_bags.errors import BagError
from marine_bags.mcap_scan import check_bag, scan_mcap
from marine_bags.reader import BagReader
from marine_bags.recover import recover_bag
from marine_bags.writer import MIN_CHUNK_SIZE, BagWriter
from marine_tools.golden import BAGS_DIR

SRC = Path(__file__).resolve().parents[1]
STRING = "std_msgs/msg/String"


def _string(text: str) -> bytes:
    """The CDR of a ``std_msgs/String``."""
    raw = text.encode() + b"\0"
    return b"\0\1\0\0" + len(raw).to_bytes(4, "little") + raw


def _files(bag: Path) -> list[Path]:
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert [f["path"] for f in meta["files"]] == meta["relative_file_paths"]
    return [bag / name for name in meta["relative_file_paths"]]


def test_a_small_max_file_size_splits_the_bag_and_it_reads_back_as_one(tmp_path: Path) -> None:
    bag = tmp_path / "run"
    written = []
    with BagWriter(bag, chunk_size=MIN_CHUNK_SIZE, max_file_size=MIN_CHUNK_SIZE, compression="none",
                   scenario_text="scenario: {ros__parameters: {name: split, vehicle: xauv}}\n") as writer:
        for topic in ("/a", "/b", "/c"):
            writer.add_topic(topic, STRING)
        writer.add_topic("/silent", STRING, deferred=True)        # no message: its channel comes at close
        for i in range(6000):
            topic = ("/a", "/b", "/c")[i % 3]
            data = _string(f"{topic} {i} " + "x" * (i % 50))
            writer.write(topic, data, 1000 * (i // 2))             # pairs of equal log times keep their order
            written.append((topic, 1000 * (i // 2), data))
    files = _files(bag)
    assert len(files) >= 4 and [f.name for f in files] == [f"run_{k}.mcap" for k in range(len(files))]
    assert sorted(bag.glob("*.mcap")) == sorted(files)
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    per_file = [len(scan_mcap(f).messages) for f in files]        # each file a complete MCAP of its own
    assert [f["message_count"] for f in meta["files"]] == per_file and sum(per_file) == 6000
    assert meta["message_count"] == 6000 and meta["custom_data"]["marine.state"] == "closed"

    with BagReader(bag) as reader:
        assert [(m.topic, m.log_time_ns, m.data) for m in reader.messages()] == written
        assert reader.counts() == {"/a": 2000, "/b": 2000, "/c": 2000, "/silent": 0}
        assert reader.custom_data["marine.scenario_name"] == "split" and not reader.truncated
        assert [t for t, _ in reader.read_topic("/b")] == [t for topic, t, _ in written if topic == "/b"]
    report = check_bag(bag)
    assert (report.files, report.messages) == (len(files), 6000), report.summary()

    from rosbags.rosbag2 import Reader
    with Reader(bag) as stock:
        assert stock.message_count == 6000
        assert [(c.topic, t, raw) for c, t, raw in stock.messages()] == written


def test_a_wrong_file_count_in_metadata_fails_the_check(tmp_path: Path) -> None:
    bag = tmp_path / "run"
    with BagWriter(bag, chunk_size=MIN_CHUNK_SIZE, max_file_size=MIN_CHUNK_SIZE, compression="none") as writer:
        writer.add_topic("/a", STRING)
        for i in range(3000):
            writer.write("/a", _string("y" * 40), i)
    path = bag / "metadata.yaml"
    doc = yaml.safe_load(path.read_text())
    files = doc["rosbag2_bagfile_information"]["files"]
    files[0]["message_count"], files[1]["message_count"] = files[0]["message_count"] + 1, files[1]["message_count"] - 1
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    with pytest.raises(BagError, match=r"file run_0.mcap declares \d+ messages, it holds \d+"):
        check_bag(bag)


def _copy(source: Path, target: Path, max_file_size: int) -> None:
    """The messages, profiles and provenance of ``source`` written again, with 64 KiB chunks."""
    with BagReader(source) as reader, BagWriter(target, chunk_size=MIN_CHUNK_SIZE, max_file_size=max_file_size,
                                                custom_data=reader.custom_data) as writer:
        for topic, msgtype in reader.topics.items():
            writer.add_topic(topic, msgtype, qos=reader.offered_qos(topic) or None)
        for m in reader.messages():
            writer.write(m.topic, m.data, m.log_time_ns, m.publish_time_ns)


@pytest.mark.ros
def test_a_split_bag_records_plays_and_replays_like_the_unsplit_one(tmp_path: Path) -> None:
    from marine_tools.play import playback_schedule
    from marine_tools.record import record_from_bag
    from marine_tools.replay import replay_node

    golden = BAGS_DIR / "xauv_case2"
    whole, split = tmp_path / "whole", tmp_path / "split"
    _copy(golden, whole, 0)
    _copy(golden, split, MIN_CHUNK_SIZE)
    assert len(_files(whole)) == 1 and len(_files(split)) >= 3
    records = [record_from_bag(bag) for bag in (whole, split)]
    assert records[0].topics and pickle.dumps(records[0].topics) == pickle.dumps(records[1].topics)
    schedules = []
    for bag in (whole, split):
        with BagReader(bag) as reader:
            schedules.append(playback_schedule(reader, reader.topics))
    with BagReader(golden) as reader:
        assert schedules[0] == schedules[1] and len(schedules[0]) == reader.message_count
    results = [replay_node(bag, "controller") for bag in (whole, split)]
    assert all(r.ok for r in results), results[1].summary()
    assert results[1].compared == results[0].compared and results[1].inputs_fed == results[0].inputs_fed > 0


_KILLED_WRITER = textwrap.dedent("""
    import sys
    from marine_bags.writer import BagWriter
    path, n = sys.argv[1], int(sys.argv[2])
    bag = BagWriter(path, chunk_size=64 * 1024, max_file_size=64 * 1024).open()
    bag.add_topic("/count", "std_msgs/msg/String")
    for i in range(n):
        text = f"{i:08d} ".encode() * 40 + b"\\0"
        bag.write("/count", b"\\0\\1\\0\\0" + len(text).to_bytes(4, "little") + text, i)
    print(len(bag.files), flush=True)
    sys.stdin.readline()     # killed in this wait
""")


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_a_kill_during_a_later_file_leaves_the_earlier_complete_and_the_last_recoverable(tmp_path: Path) -> None:
    bag = tmp_path / "killed"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(SRC), os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen([sys.executable, "-c", _KILLED_WRITER, str(bag), "4000"], env=env, text=True,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.stdout is not None
    line = proc.stdout.readline()
    assert line.strip().isdigit(), (line, proc.stderr.read() if proc.stderr else "")
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=10)
    files = _files(bag)
    assert len(files) == int(line) >= 3
    closed = {f.name: _digest(f) for f in files[:-1]}
    for f in files[:-1]:
        assert scan_mcap(f).complete                               # finished before the next one began
    with pytest.raises(BagError, match=rf"{files[-1].name}: truncated at byte .*marine bag recover"):
        BagReader(bag)
    with BagReader(bag, allow_truncated=True) as partial:
        assert partial.truncated and partial.message_count > 0
    unlisted = tmp_path / "unlisted"                               # killed before metadata.yaml named the last
    unlisted.mkdir()
    for f in bag.iterdir():
        (unlisted / f.name).write_bytes(f.read_bytes())
    doc = yaml.safe_load((unlisted / "metadata.yaml").read_text())
    info = doc["rosbag2_bagfile_information"]
    info["relative_file_paths"], info["files"] = info["relative_file_paths"][:-1], info["files"][:-1]
    (unlisted / "metadata.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))

    reports = [recover_bag(bag), recover_bag(unlisted, backup=False)]
    for target, report in zip((bag, unlisted), reports):
        assert report.files == len(files) and [p.name for p in report.rewritten] == [files[-1].name]
        assert {f.name: _digest(f) for f in _files(target)[:-1]} == closed     # the closed files untouched
        assert check_bag(target).files == len(files)
        with BagReader(target) as recovered:
            counts = [int(m.data[8:16]) for m in recovered.messages()]
            assert recovered.custom_data["marine.state"] == "recovered"
        assert counts == list(range(len(counts))) and 0 <= 4000 - len(counts) <= 64 * 1024 // 360 + 1
        assert report.messages == len(counts)
    assert [p.name for p in reports[0].backups] == [files[-1].name + ".orig"] and not reports[1].backups
    assert recover_bag(bag).was_valid


def _grow(max_file_size: int, tmp: Path, chunks: int = 1500) -> tuple[int, int]:
    """(files, peak traced bytes above those held after the first 16 chunks) of writing ``chunks`` chunks of
    7 topics (one message of each per chunk)."""
    payload = _string("z" * 9000)
    topics = [f"/t{k}" for k in range(7)]
    with BagWriter(tmp, chunk_size=MIN_CHUNK_SIZE, max_file_size=max_file_size, compression="none") as writer:
        for topic in topics:
            writer.add_topic(topic, STRING)
        i = 0
        tracemalloc.start()
        try:
            while writer.chunk_flushes < 16:
                writer.write(topics[i % 7], payload, i)
                i += 1
            base = tracemalloc.get_traced_memory()[0]
            tracemalloc.reset_peak()
            while writer.chunk_flushes < chunks:
                writer.write(topics[i % 7], payload, i)
                i += 1
            peak = tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()
        return len(writer.files), peak - base


def test_the_writers_memory_stays_that_of_one_file(tmp_path: Path) -> None:
    files, split_growth = _grow(96 * MIN_CHUNK_SIZE, tmp_path / "split")
    assert files >= 14
    one_file, whole_growth = _grow(0, tmp_path / "whole")
    assert one_file == 1
    # a file of 96 chunks holds about 100 KiB of chunk index, 1500 chunks in one file about 1.5 MiB
    assert split_growth < 2**19 < 2**20 < whole_growth, (split_growth, whole_growth)
