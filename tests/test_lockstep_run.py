"""Multi-process lock-step: plant, stand-in controller and recorder as separate processes (the XAUV
open loop: the generic plant and controller nodes, the controller's method ``standin``).

20 s of sim time; the bag must hold every step with no gap and no duplicate stamp, and a second
run must give byte-identical message payloads (docs/CONVENTIONS.md, "Time and determinism": the nodes
publish the CDR bytes of ``marine_msgs_py.cdr``, whose padding is zero; rclpy's serializer leaves it
uninitialised).
"""

from __future__ import annotations

import os

import pytest

from marine_bags.reader import BagReader, stamp_ns
from marine_msgs_py.conversions import odometry_from_state5, state5_from_odometry
from marine_tools.launcher import run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.xauv.plant import XAUVPlant, XAUVPlantConfig

pytestmark = pytest.mark.ros

DURATION = 20.0
PERIOD_NS = 20_000_000
FINS = [0.05, -0.02, 0.03, 0.01]
TOPICS = ("/clock", "/odom", "/actuators/applied", "/disturbance/truth", "/actuators/command")


def record(tmp_path, name: str):
    overrides = {"plant": {"duration": DURATION, "disturbance.segment_ends": [1e9]},
                 "controller": {"fins": FINS}}
    result = run_scenario("xauv_open_loop", bag_dir=tmp_path / name, overrides=overrides,
                          domain_id=int(os.environ["ROS_DOMAIN_ID"]), log_dir=tmp_path / f"{name}-logs",
                          progress=False)
    assert result.returncode == 0, result.explain()
    reader = BagReader(tmp_path / name)
    return {topic: [m for _, m in reader.read_topic(topic)] for topic in TOPICS}, \
        {topic: [m.data for m in reader.messages([topic])] for topic in TOPICS}


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("lockstep")
    return record(tmp, "run1"), record(tmp, "run2")


def test_every_step_recorded_without_gap_or_duplicate(two_runs):
    (run, _), _ = two_runs
    steps = int(DURATION * 1e9 // PERIOD_NS)
    for topic in ("/clock", "/odom", "/actuators/applied", "/disturbance/truth"):
        stamps = [m.clock.sec * 10**9 + m.clock.nanosec for m in run[topic]] if topic == "/clock" \
            else [stamp_ns(m) for m in run[topic]]
        assert stamps == [k * PERIOD_NS for k in range(steps + 1)], topic
    command_stamps = [stamp_ns(m) for m in run["/actuators/command"]]
    assert command_stamps[:steps] == [k * PERIOD_NS for k in range(steps)]


def test_second_run_gives_byte_identical_payloads(two_runs):
    (_, first), (_, second) = two_runs
    steps = int(DURATION / 0.02)
    for topic in TOPICS:
        a = first[topic] if topic != "/actuators/command" else first[topic][:steps]
        b = second[topic] if topic != "/actuators/command" else second[topic][:steps]
        assert len(a) == len(b) >= steps, topic
        assert a == b, topic


def test_ros_run_equals_the_in_process_plant(two_runs):
    (run, _), _ = two_runs
    params = load_scenario("xauv_open_loop").parameters("plant")
    params["duration"] = DURATION
    plant = XAUVPlant(XAUVPlantConfig.from_parameters(params))
    worst = 0.0
    for msg in run["/odom"]:
        ros_state = state5_from_odometry(msg)
        assert stamp_ns(msg) == plant.time_ns
        # the node publishes the state through the same conversion
        own = state5_from_odometry(odometry_from_state5(plant.time_ns, plant.state))
        worst = max(worst, max(abs(a - b) for a, b in zip(ros_state[:3], own[:3])))
        if not plant.finished:
            plant.step(FINS, 3.86)
    assert worst == 0.0
