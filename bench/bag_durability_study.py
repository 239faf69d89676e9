"""Durability study: what survives a SIGKILL and a flipped byte, per bag writer (docs/BAGS.md, "Durability").

Writers compared, each in a real subprocess killed with SIGKILL:

* ``rosbags``  - ``rosbags.rosbag2.Writer`` (version 9, MCAP storage, its defaults);
* ``mcap``     - plain ``mcap.writer.Writer`` on ``open(path, "wb")`` (128 KiB chunks, CRCs);
* ``marine``   - ``marine_bags.writer.BagWriter`` (128 KiB zstd chunks, CRCs, write-through file).

    python bench/bag_durability_study.py        # about 20 s; prints its findings

The children run with the checkout on ``PYTHONPATH`` (no install needed).
"""

from __future__ import annotations

import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from functools import cache
from pathlib import Path

# no DDS traffic here, but keep any rclpy use local and on the fast RMW
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
os.environ.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
os.environ.setdefault("ROS_DOMAIN_ID", str(1 + os.getpid() % 100))

N_MESSAGES = 5000
FLIPS = 150


@cache
def _odometry(i: int) -> bytes:
    from nav_msgs.msg import Odometry
    from rclpy.serialization import serialize_message
    msg = Odometry()
    msg.header.stamp.sec = i
    msg.header.frame_id = "map"
    msg.child_frame_id = "base_link"
    msg.pose.pose.position.x = float(i)
    msg.pose.covariance = [0.01 * (k % 7) for k in range(36)]
    return bytes(serialize_message(msg))


# ---------------------------------------------------------------------------------- children
def child(kind: str, out: Path, count: int) -> None:
    """Write ``count`` Odometry messages (or forever if count < 0), report, then wait to be killed."""
    i = 0

    def more() -> bool:
        return count < 0 or i < count

    if kind == "rosbags":
        from rosbags.rosbag2 import StoragePlugin, Writer
        from rosbags.typesys import Stores, get_typestore
        store = get_typestore(Stores.ROS2_JAZZY)
        writer = Writer(out, version=9, storage_plugin=StoragePlugin.MCAP)
        writer.open()
        conn = writer.add_connection("odom", "nav_msgs/msg/Odometry", typestore=store)
        while more():
            writer.write(conn, i * 1_000_000, _odometry(i))
            i += 1
    elif kind == "mcap":
        from mcap.writer import Writer as McapWriter
        out.mkdir(parents=True)
        stream = open(out / f"{out.name}_0.mcap", "wb")
        writer = McapWriter(stream, chunk_size=128 * 1024)
        writer.start(profile="ros2", library="study")
        schema = writer.register_schema("nav_msgs/msg/Odometry", "ros2msg", b"")
        channel = writer.register_channel("odom", "cdr", schema)
        while more():
            writer.add_message(channel, i * 1_000_000, _odometry(i), i * 1_000_000)
            i += 1
    else:
        from marine_bags.writer import BagWriter
        writer = BagWriter(out, chunk_size=128 * 1024)
        writer.open()
        writer.add_topic("odom", "nav_msgs/msg/Odometry")
        while more():
            writer.write("odom", _odometry(i), i * 1_000_000)
            i += 1
    print(f"written {i}", flush=True)
    time.sleep(3600)


def run_and_kill(kind: str, out: Path, count: int, *, after_s: float | None = None) -> None:
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])}
    proc = subprocess.Popen([sys.executable, __file__, "--child", kind, str(out), str(count)],
                            stdout=subprocess.PIPE, text=True, env=env)
    assert proc.stdout is not None
    if after_s is None:
        line = proc.stdout.readline()
        assert line.startswith("written"), line
    else:
        time.sleep(after_s)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=10)


# ---------------------------------------------------------------------------------- analysis
def mcap_file(bag: Path) -> Path:
    return next(bag.glob("*.mcap"))


def salvage(path: Path) -> tuple[list[bytes], str]:
    """Stream-read with CRC validation; return every message payload and how the read ended."""
    from mcap.stream_reader import StreamReader
    payloads: list[bytes] = []
    ending = "complete"
    try:
        with path.open("rb") as f:
            for record in StreamReader(f, validate_crcs=True).records:
                if type(record).__name__ == "Message":
                    payloads.append(bytes(record.data))  # type: ignore[attr-defined]
    except Exception as exc:  # noqa: BLE001 - a study reports every failure kind
        ending = f"{type(exc).__name__}: {str(exc)[:70]}"
    return payloads, ending


def is_prefix(payloads: list[bytes]) -> bool:
    """Messages 0..n-1 in order?  Compared after deserializing: rclpy's serialize_message leaves
    CDR alignment padding uninitialized, so equal messages need not have equal bytes."""
    from nav_msgs.msg import Odometry
    from rclpy.serialization import deserialize_message
    for i, p in enumerate(payloads):
        msg = deserialize_message(p, Odometry)
        if msg.header.stamp.sec != i or msg.pose.pose.position.x != float(i):
            return False
    return True


def padding_study() -> None:
    """Equal messages, different bytes: stale padding after a longer string was serialized."""
    from nav_msgs.msg import Odometry
    from rclpy.serialization import serialize_message
    msg = Odometry()
    msg.header.frame_id, msg.child_frame_id = "map", "base_link"
    first = bytes(serialize_message(msg))
    other = Odometry()
    other.child_frame_id = "x" * 16
    serialize_message(other)
    again = bytes(serialize_message(msg))
    diff = [i for i, (a, b) in enumerate(zip(first, again)) if a != b]
    print("== CDR padding ==")
    print(f"same Odometry serialized twice in one process: bytes equal: {first == again}"
          f"{'' if first == again else f' (differ at padding offsets {diff})'}")
    print()


def rosbags_read(bag: Path) -> tuple[int, str]:
    from rosbags.rosbag2 import Reader
    try:
        with Reader(bag) as reader:
            n = sum(1 for _ in reader.messages())
        return n, "ok"
    except Exception as exc:  # noqa: BLE001
        return -1, f"{type(exc).__name__}: {str(exc)[:90]}"


VERDICTS: list[str] = []


def kill_study(root: Path) -> None:
    print(f"== SIGKILL after {N_MESSAGES} Odometry messages (writer alive, idle, then killed) ==")
    for kind in ("rosbags", "mcap", "marine"):
        bag = root / f"kill_{kind}"
        run_and_kill(kind, bag, N_MESSAGES)
        size = mcap_file(bag).stat().st_size
        meta = (bag / "metadata.yaml").exists()
        n_rb, rb = rosbags_read(bag)
        xs, ending = salvage(mcap_file(bag))
        prefix = is_prefix(xs)
        print(f"{kind:8s} file {size / 1024:7.1f} KiB  metadata.yaml: {'yes' if meta else 'NO '}  "
              f"rosbags Reader: {rb if n_rb < 0 else f'{n_rb} msgs'}")
        if kind == "rosbags":
            VERDICTS.append(f"rosbags after SIGKILL: metadata.yaml {'present' if meta else 'absent'}, its Reader "
                            f"{'refuses the bag' if n_rb < 0 else 'reads it'}; a stream read still salvages "
                            f"{len(xs)}/{N_MESSAGES} (its chunks are 1 MiB, so up to ~1 MiB is lost)")
        else:
            VERDICTS.append(f"{kind} after SIGKILL: {N_MESSAGES - len(xs)} messages lost, every complete chunk "
                            f"salvaged with CRC validation: {prefix and ending.startswith('EndOfFile')}")
        print(f"{'':8s} stream salvage: {len(xs)}/{N_MESSAGES} msgs "
              f"(lost {N_MESSAGES - len(xs)}), contiguous prefix: {prefix}, ended: {ending}")
    print()
    print("== SIGKILL while writing flat out (kill at a random point, 3 trials each) ==")
    for kind in ("rosbags", "mcap", "marine"):
        results = []
        for trial in range(3):
            bag = root / f"run_{kind}_{trial}"
            run_and_kill(kind, bag, -1, after_s=1.5 + 0.37 * trial)
            xs, _ = salvage(mcap_file(bag))
            results.append(f"{len(xs)} msgs{'' if is_prefix(xs) else ' NOT a prefix'}")
        print(f"{kind:8s} salvaged: {', '.join(results)}")
    print()


def flip_study(root: Path) -> None:
    print(f"== {FLIPS} single-byte flips at random offsets of a closed bag ==")
    rng = random.Random(7)
    for kind in ("rosbags", "marine"):
        bag = root / f"flip_{kind}"
        write_closed(kind, bag, 2000)
        path = mcap_file(bag)
        original = path.read_bytes()
        good, _ = salvage(path)
        counts = {"detected": 0, "undetected, data changed": 0, "undetected, harmless": 0}
        for _ in range(FLIPS):
            pos = rng.randrange(len(original))
            data = bytearray(original)
            data[pos] ^= 0x5A
            path.write_bytes(bytes(data))
            detected = False
            if kind == "marine":
                from marine_bags.reader import check_bag
                try:
                    check_bag(bag)
                except Exception:  # noqa: BLE001
                    detected = True
            else:
                n, status = rosbags_read(bag)
                detected = n < 0
            if detected:
                counts["detected"] += 1
            else:
                xs, _ = salvage(path)
                counts["undetected, data changed" if xs != good else "undetected, harmless"] += 1
        path.write_bytes(original)
        print(f"{kind:8s} " + ", ".join(f"{k}: {v}" for k, v in counts.items()))
        VERDICTS.append(f"{kind}: {counts['undetected, data changed']}/{FLIPS} flipped bytes silently changed data")
    print("(rosbags: its own Reader reading every message; marine: marine_bags.reader.check_bag)")
    print()
    print("== findings ==")
    for line in VERDICTS:
        print("-", line)


def write_closed(kind: str, bag: Path, count: int) -> None:
    if kind == "rosbags":
        from rosbags.rosbag2 import StoragePlugin, Writer
        from rosbags.typesys import Stores, get_typestore
        store = get_typestore(Stores.ROS2_JAZZY)
        with Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
            conn = writer.add_connection("odom", "nav_msgs/msg/Odometry", typestore=store)
            for i in range(count):
                writer.write(conn, i * 1_000_000, _odometry(i))
    else:
        from marine_bags.writer import BagWriter
        with BagWriter(bag, chunk_size=64 * 1024) as writer:
            writer.add_topic("odom", "nav_msgs/msg/Odometry")
            for i in range(count):
                writer.write("odom", _odometry(i), i * 1_000_000)


def main() -> None:
    if len(sys.argv) == 5 and sys.argv[1] == "--child":
        child(sys.argv[2], Path(sys.argv[3]), int(sys.argv[4]))
        return
    root = Path(tempfile.mkdtemp(prefix="bag_study_"))
    try:
        padding_study()
        kill_study(root)
        flip_study(root)
    finally:
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    main()
