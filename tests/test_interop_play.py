"""``marine play`` publishes with the QoS recorded in the bag (as a stock ``ros2 bag play`` does:
docs/CONVENTIONS.md, "QoS"), and a fresh XAUV controller process fed a golden bag's odometry, guidance
commands and disturbance estimates that way answers with the bag's ``wrench/command``, field for field."""

from __future__ import annotations

import os
import queue
import subprocess
import threading
from pathlib import Path
from typing import Any

import pytest
import rclpy
import yaml
from waiting import wait_until

from marine_bags import BagReader
from marine_tools.golden import BAGS_DIR
from marine_tools.launcher import executable_command
from marine_tools.message_compare import compare_messages
from marine_tools.play import play_bag, recorded_qos

pytestmark = pytest.mark.ros

BAG = BAGS_DIR / "xauv_case2"
INPUTS = ["/clock", "/odom", "/guidance/command", "/guidance/command_rate", "/disturbance/estimate"]


def spin_until_matched(executor: Any, listener: Any, timeout: float = 60.0) -> None:
    """Spin until the listener's ``wrench/command`` subscription has matched the controller's publisher."""
    sub = next(iter(listener.subscriptions))
    wait_until(lambda: sub.get_publisher_count() >= 1, timeout=timeout, what="the controller's wrench/command",
               spin=lambda s: executor.spin_once(timeout_sec=s))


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
        def every_topic_seen() -> bool:
            for topic in INPUTS:
                for info in listener.get_publishers_info_by_topic(topic):
                    if info.node_name == "marine_play":
                        offered[topic] = info.qos_profile
            return len(offered) >= len(INPUTS)
        try:
            wait_until(every_topic_seen, timeout=30.0, what="the player's publishers")
        except AssertionError:
            pass                      # the comparison below names the topic not seen

    watcher = threading.Thread(target=note_offered_qos, daemon=True)
    cmd = executable_command("controller_nodes", "xauv_controller") + ["--ros-args", "--params-file", str(params)]
    proc = subprocess.Popen(cmd, env=dict(os.environ), stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    got: dict[tuple[int, int], Any] = {}
    try:
        watcher.start()
        # the player sees its side of a match only: it waits for the controller's own readiness too
        spin_until_matched(executor, listener)
        result = play_bag(BAG, rate=5.0, topics=INPUTS, wait_for=INPUTS[1:], wait_ready=["controller"],
                          wait_timeout=60.0)
        assert result.per_topic["/odom"] == len(expected)

        def all_answers() -> bool:
            while not received.empty():
                msg = received.get()
                got[(msg.header.stamp.sec, msg.header.stamp.nanosec)] = msg
            return len(got) >= len(expected)
        try:
            wait_until(all_answers, timeout=15.0, what="every recorded wrench/command",
                       spin=lambda s: executor.spin_once(timeout_sec=s))
        except AssertionError:
            pass                      # reported below, with the controller's log
        watcher.join(timeout=5.0)
    finally:
        proc.terminate()
        out, _ = proc.communicate(timeout=15)
        listener.destroy_node()
        rclpy.try_shutdown(context=context)
    assert set(offered) == set(INPUTS), f"the player's publishers not seen on {sorted(set(INPUTS) - set(offered))}"
    for topic in INPUTS:
        want = recorded_qos(recorded[topic])
        have = offered[topic]
        # (the depth is not part of what discovery tells)
        assert (have.reliability, have.durability) == (want.reliability, want.durability), topic
    assert len(got) == len(expected), out.decode(errors="replace")[-2000:]
    for stamp, msg in expected.items():
        assert compare_messages(msg, got[stamp]) is None, stamp
