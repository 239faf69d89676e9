"""``marine play``: recorded inputs republished over DDS drive a node in its own process, whose outputs
equal the recorded ones field for field (the XAUV allocator of a short Case 2 run)."""

from __future__ import annotations

import os
import queue
import subprocess
from pathlib import Path
from typing import Any

import pytest
from waiting import wait_until

from marine_bags import BagReader
from marine_tools.cli import main as marine
from marine_tools.launcher import executable_command, run_scenario
from marine_tools.message_compare import compare_messages
from marine_tools.play import cdr_stamp_ns, play_bag, playback_schedule

pytestmark = pytest.mark.ros

DURATION = 1.0


@pytest.fixture(scope="module")
def case2_bag(tmp_path_factory: pytest.TempPathFactory) -> Path:
    base = tmp_path_factory.mktemp("play")
    result = run_scenario("xauv_case2", bag_dir=base / "bag", overrides={"plant": {"duration": DURATION}},
                          log_dir=base / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    return base / "bag"


def test_schedule_is_in_stamp_order_without_deserializing(case2_bag: Path) -> None:
    with BagReader(case2_bag) as reader:
        schedule = playback_schedule(reader, ["/odom", "/wrench/command", "/clock"])
        stamps = [s for s, *_ in schedule]
        assert stamps == sorted(stamps)
        assert len(schedule) == 3 * (int(DURATION / 0.02) + 1)
        for m, msg in reader.deserialized(["/odom"]):
            assert cdr_stamp_ns(m.data) == msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec


def test_allocator_process_reproduces_its_recorded_outputs(case2_bag: Path, tmp_path: Path) -> None:
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions
    from sensor_msgs.msg import JointState

    from marine_msgs_py.qos import lockstep_qos

    with BagReader(case2_bag) as reader:
        params = tmp_path / "scenario.yaml"
        params.write_text(reader.custom_data["marine.scenario"])
        expected = {(m.header.stamp.sec, m.header.stamp.nanosec): m for _, m in reader.read_topic("/actuators/command")}
    context = rclpy.Context()
    rclpy.init(context=context, signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node("play_test_listener", context=context)
    received: queue.Queue[Any] = queue.Queue()
    node.create_subscription(JointState, "/actuators/command", received.put, lockstep_qos())
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    cmd = executable_command("allocator_node", "xauv_allocator") + ["--ros-args", "--params-file", str(params)]
    proc = subprocess.Popen(cmd, env=dict(os.environ), stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    got: dict[tuple[int, int], Any] = {}
    try:
        result = play_bag(case2_bag, rate=4.0, topics=["/clock", "/odom", "/wrench/command", "/reference"],
                          wait_for=["/odom", "/wrench/command", "/reference"], wait_timeout=30.0)
        assert result.messages == 4 * len(expected)

        def all_answers() -> bool:
            while not received.empty():
                msg = received.get()
                got[(msg.header.stamp.sec, msg.header.stamp.nanosec)] = msg
            return len(got) >= len(expected)
        try:
            wait_until(all_answers, timeout=15.0, what="every recorded actuators/command",
                       spin=lambda s: executor.spin_once(timeout_sec=s))
        except AssertionError:
            pass                                      # reported below, with the allocator's log
    finally:
        proc.terminate()
        out, _ = proc.communicate(timeout=15)
        node.destroy_node()
        rclpy.try_shutdown(context=context)
    assert len(got) == len(expected), out.decode(errors="replace")[-2000:]
    for stamp, msg in expected.items():
        assert compare_messages(msg, got[stamp]) is None, stamp


def test_cli_plays_with_a_topic_map_and_generated_clock(case2_bag: Path) -> None:
    code = marine(["play", str(case2_bag), "--rate", "20", "--topics", "/odom", "--topic-map", "/odom=/xauv/odom"])
    assert code == 0
    result = play_bag(case2_bag, rate=50.0, topics=["odom"], topic_map={"/odom": "/xauv/odom"})
    assert result.per_topic == {"/xauv/odom": int(DURATION / 0.02) + 1}
    assert result.clock_generated == int(DURATION / 0.02) + 1
    assert 1.0 < result.rate < 60.0
    assert marine(["play", str(case2_bag), "--rate", "0"]) == 2
    assert marine(["play", str(case2_bag), "--topics", "/nope"]) == 2
