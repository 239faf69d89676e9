"""Issue 13: ``marine-play`` publishes with the QoS recorded in the bag (as a stock ``ros2 bag play``
does), and a fresh controller process fed a golden bag's odometry, guidance commands and disturbance
estimates that way answers with the bag's ``wrench/command``, field for field."""

from __future__ import annotations

import os
import queue
import subprocess
import threading
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

rclpy = pytest.importorskip("rclpy")

from marine_bags import BagReader  # noqa: E402
from marine_tools.golden import BAGS_DIR  # noqa: E402
from marine_tools.launcher import executable_command  # noqa: E402
from marine_tools.play import play_bag, recorded_qos  # noqa: E402
from marine_tools.replay import compare_messages  # noqa: E402

pytestmark = pytest.mark.ros

BAG = BAGS_DIR / "xauv_case2"
INPUTS = ["/clock", "/odom", "/guidance/command", "/guidance/command_rate", "/disturbance/estimate"]


def spin_until_matched(executor: Any, listener: Any, timeout: float = 60.0) -> bool:
    """The listener's ``wrench/command`` subscription has matched the controller's publisher."""
    sub = next(iter(listener.subscriptions))
    deadline = time.monotonic() + timeout
    while sub.get_publisher_count() < 1 and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    return sub.get_publisher_count() >= 1


def test_recorded_qos_follows_ros2_bag_play_rules() -> None:
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, ReliabilityPolicy

    tl = {"history": "keep_last", "depth": 5, "reliability": "reliable", "durability": "transient_local"}
    be = {"history": "keep_last", "depth": 20, "reliability": "best_effort", "durability": "volatile"}
    one = recorded_qos([tl])
    assert (one.reliability, one.durability, one.history, one.depth) == \
        (ReliabilityPolicy.RELIABLE, DurabilityPolicy.TRANSIENT_LOCAL, HistoryPolicy.KEEP_LAST, 5)
    mixed = recorded_qos([tl, be])
    assert (mixed.reliability, mixed.durability, mixed.depth) == \
        (ReliabilityPolicy.BEST_EFFORT, DurabilityPolicy.VOLATILE, 20)
    assert recorded_qos([tl], 7).depth == 7
    default = recorded_qos([])
    assert (default.reliability, default.durability, default.depth) == \
        (ReliabilityPolicy.RELIABLE, DurabilityPolicy.VOLATILE, 10)


def test_golden_odom_played_into_a_fresh_controller_gives_the_bag_commands(tmp_path: Path) -> None:
    from geometry_msgs.msg import WrenchStamped
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile
    from rclpy.signals import SignalHandlerOptions

    with BagReader(BAG) as reader:
        params = tmp_path / "scenario.yaml"
        # the recorded run's launcher told each node its peers (start_peers): this controller runs alone
        tree = yaml.safe_load(reader.custom_data["marine.scenario"])
        for body in tree.values():
            (body.get("ros__parameters") or {}).pop("start_peers", None)
        params.write_text(yaml.safe_dump(tree))
        expected = {(m.header.stamp.sec, m.header.stamp.nanosec): m for _, m in reader.read_topic("/wrench/command")}
        recorded = {t: reader.offered_qos(t) for t in INPUTS}
    assert len(expected) > 200 and all(recorded.values())
    context = rclpy.Context()
    rclpy.init(context=context, signal_handler_options=SignalHandlerOptions.NO)
    listener = rclpy.create_node("play_golden_listener", context=context)
    received: queue.Queue[Any] = queue.Queue()
    listener.create_subscription(WrenchStamped, "/wrench/command", received.put, QoSProfile(depth=1000))
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(listener)
    offered: dict[str, Any] = {}

    def note_offered_qos() -> None:   # what the player offers, seen from the graph while it plays
        deadline = time.monotonic() + 30.0
        while len(offered) < len(INPUTS) and time.monotonic() < deadline:
            for topic in INPUTS:
                for info in listener.get_publishers_info_by_topic(topic):
                    if info.node_name == "marine_play":
                        offered[topic] = info.qos_profile
            time.sleep(0.02)

    watcher = threading.Thread(target=note_offered_qos, daemon=True)
    cmd = executable_command("controller_nodes", "xauv_controller") + ["--ros-args", "--params-file", str(params)]
    proc = subprocess.Popen(cmd, env=dict(os.environ), stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    got: dict[tuple[int, int], Any] = {}
    try:
        watcher.start()
        # the player sees its side of a match only: it waits for the controller's own readiness too
        assert spin_until_matched(executor, listener)
        result = play_bag(BAG, rate=5.0, topics=INPUTS, wait_for=INPUTS[1:], wait_ready=["controller"],
                          wait_timeout=60.0)
        assert result.per_topic["/odom"] == len(expected)
        deadline = time.monotonic() + 15.0
        while len(got) < len(expected) and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.1)
            while not received.empty():
                msg = received.get()
                got[(msg.header.stamp.sec, msg.header.stamp.nanosec)] = msg
        watcher.join(timeout=5.0)
    finally:
        proc.terminate()
        out, _ = proc.communicate(timeout=15)
        listener.destroy_node()
        rclpy.try_shutdown(context=context)
    for topic in INPUTS:
        want = recorded_qos(recorded[topic])
        have = offered[topic]
        # (the depth is not part of what discovery tells)
        assert (have.reliability, have.durability) == (want.reliability, want.durability), topic
    assert len(got) == len(expected), out.decode(errors="replace")[-2000:]
    for stamp, msg in expected.items():
        assert compare_messages(msg, got[stamp]) is None, stamp
