"""Golden bags (bags/) as files: they stay small and documented (bags/README.md names each one's command),
pass CRC validation with the ``mcap`` reader and open with ``rosbags`` (docs/CONVENTIONS.md, "Bags").  That
every shipped scenario has one and that every node of each replays bit for bit against the current code
is the conformance suite's (``tests/conformance/test_vehicles.py``).  A failure there after a deliberate
change of a node means: regenerate (``scripts/regenerate_golden_bags.sh``), read the metric differences
it prints, commit the bags."""

from __future__ import annotations

import pytest

from marine_bags import BagReader
from marine_bags.reader import find_mcap
from marine_tools.golden import BAGS_DIR, golden_command

GOLDEN = sorted(p.name for p in BAGS_DIR.iterdir() if (p / "metadata.yaml").is_file()) if BAGS_DIR.is_dir() else []


def test_golden_bags_are_small_and_documented() -> None:
    assert GOLDEN, f"no golden bags in {BAGS_DIR}"
    total = sum(f.stat().st_size for f in BAGS_DIR.rglob("*") if f.is_file())
    assert total < 50 * 2**20
    readme = (BAGS_DIR / "README.md").read_text()
    for name in GOLDEN:
        assert f"| `{name}` | `{golden_command(name)}` |" in readme


@pytest.mark.parametrize("name", GOLDEN)
def test_mcap_reader_validates_every_crc(name: str) -> None:
    from mcap.records import Chunk, DataEnd
    from mcap.stream_reader import StreamReader

    path = find_mcap(BAGS_DIR / name)
    chunks = data_end = 0
    with path.open("rb") as f:
        for record in StreamReader(f, emit_chunks=True, validate_crcs=True).records:
            if isinstance(record, Chunk):
                assert record.uncompressed_crc != 0
                chunks += 1
            elif isinstance(record, DataEnd):
                assert record.data_section_crc != 0
                data_end += 1
    assert chunks >= 1 and data_end == 1
    from mcap.reader import make_reader
    with path.open("rb") as f:
        count = sum(1 for _ in make_reader(f, validate_crcs=True).iter_messages())
    with BagReader(BAGS_DIR / name) as reader:
        assert count == reader.message_count


@pytest.mark.parametrize("name", [n for n in ("xauv_case2", "rov5_ndob") if n in GOLDEN] or GOLDEN[:1])
def test_rosbags_opens_a_golden_bag(name: str) -> None:
    from rosbags.rosbag2 import Reader
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    with BagReader(BAGS_DIR / name) as ours:
        expected = {t: n for t, n in ours.counts().items() if n}
        last_odom = ours.read_topic("/odom")[-1][1]
        assert ours.custom_data["marine.scenario"].strip()
    with Reader(BAGS_DIR / name) as bag:
        counts = {c.topic: c.msgcount for c in bag.connections if c.msgcount}
        assert counts == expected
        assert bag.message_count == sum(expected.values())
        assert bag.ros_distro == "jazzy"
        odom = [c for c in bag.connections if c.topic == "/odom"]
        last = None
        for _, _, raw in bag.messages(connections=odom):
            last = store.deserialize_cdr(raw, "nav_msgs/msg/Odometry")
        assert last is not None
        assert last.pose.pose.position.x == last_odom.pose.pose.position.x
        assert last.twist.twist.linear.x == last_odom.twist.twist.linear.x
