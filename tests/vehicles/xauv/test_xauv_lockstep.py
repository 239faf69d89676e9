"""Six-process lock-step run of seed 002 Case 2 (plant, guidance, observer, controller, allocator,
recorder, each its own OS process via :mod:`marine_tools.launcher`) against the in-process run.

30 s of Case 2 (1500 control steps).  From the bag:
(a) ``odom`` has every step t_0 .. t_N once, in order, no gap, no duplicate stamp; so do the
    other loop topics for t_0 .. t_N-1 (the answer to the final odometry t_N may be missing);
(b) its record equals the in-process run's: every topic on the stamps before t_N and the plant's
    topics up to t_N, value for value (so the positions agree to < 1e-9 m, in fact bit for bit);
(c) no applied fin angle, fin rate or thrust is beyond its limit.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from marine_bags.reader import BagReader
from marine_msgs_py import topics as T
from marine_msgs_py.conversions import ns_from_time
from marine_tools.launcher import run_scenario as launch
from marine_tools.record import record_from_bag
from marine_tools.runner import run_scenario
from marine_vehicles.xauv.description import load_xauv_description

pytestmark = pytest.mark.ros

DURATION = 30.0
PERIOD_NS = 20_000_000
STEPS = int(round(DURATION * 1e9)) // PERIOD_NS     # commands for t_0 .. t_N-1; odom also at t_N
PLANT_TOPICS = (T.ODOM, T.ACTUATORS_APPLIED, T.DISTURBANCE_TRUTH)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """The six-process run (bag) and the in-process run of the same scenario and duration.

    The launcher gives every node ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, Fast DDS unless set, and
    this test's own ROS_DOMAIN_ID (from the pid)."""
    base = tmp_path_factory.mktemp("xauv_lockstep")
    result = launch("xauv_case2", bag_dir=base / "bag", overrides={"plant": {"duration": DURATION}},
                    domain_id=130 + os.getpid() % 100, log_dir=base / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    with BagReader(result.bag_dir) as reader:
        topics = {name: reader.read_topic(name) for name in (
            "odom", "actuators/applied", "actuators/command", "wrench/command", "guidance/command",
            "guidance/command_rate", "reference", "disturbance/estimate", "disturbance/kinematic_estimate")}
    return record_from_bag(result.bag_dir), run_scenario("xauv_case2", duration=DURATION), topics


def test_every_step_present_once_in_order(run):
    _, _, topics = run
    odom_stamps = [ns_from_time(m.header.stamp) for _, m in topics["odom"]]
    assert odom_stamps == [k * PERIOD_NS for k in range(STEPS + 1)]          # no gap, no duplicate
    assert [ns_from_time(m.header.stamp) for _, m in topics["actuators/applied"]] == odom_stamps
    for name in ("actuators/command", "wrench/command", "guidance/command", "guidance/command_rate", "reference"):
        stamps = [ns_from_time(m.header.stamp) for _, m in topics[name]]
        # the nodes also answer the plant's final odometry (t_N), which nothing waits for: the
        # launcher may stop them before that answer reaches the bag
        assert stamps in (odom_stamps, odom_stamps[:STEPS]), name
    for name in ("disturbance/estimate", "disturbance/kinematic_estimate"):
        stamps = [ns_from_time(m.header.stamp) for _, m in topics[name]]
        # published one step ahead, so also for t_N+1 (which the plant never reaches)
        assert stamps in (odom_stamps + [(STEPS + 1) * PERIOD_NS], odom_stamps), name


def test_the_bags_record_is_the_in_process_record(run):
    bag, ours, _ = run
    end = ours.final_ns
    assert bag.final_ns == end == STEPS * PERIOD_NS
    a, b = bag.until(end, keep=PLANT_TOPICS), ours.until(end, keep=PLANT_TOPICS)
    assert sorted(a.topics) == sorted(b.topics)
    for topic in a.topics:
        assert a.topics[topic] == b.topics[topic], topic
    positions = np.asarray(bag.values(T.ODOM))[:, :3]
    assert np.abs(positions - np.asarray(ours.values(T.ODOM))[:, :3]).max() < 1e-9
    assert abs(positions[-1, 0] - positions[0, 0]) > 30.0        # the vehicle did move: not a trivial agreement


def test_applied_actuators_within_limits(run):
    _, _, topics = run
    d = load_xauv_description()
    fins = np.array([m.position[:4] for _, m in topics["actuators/applied"]])
    rates = np.array([m.velocity[:4] for _, m in topics["actuators/applied"]])
    thrust = np.array([m.effort[4] for _, m in topics["actuators/applied"]])
    assert list(topics["actuators/applied"][0][1].name) == ["fin1", "fin2", "fin3", "fin4", "propeller"]
    assert np.abs(fins).max() <= d.fins.max_angle + 1e-12
    assert np.abs(rates).max() <= d.fins.max_rate * (1.0 + 1e-9)
    assert np.abs(np.diff(fins, axis=0)).max() <= d.fins.max_rate * PERIOD_NS * 1e-9 + 1e-12
    assert np.abs(thrust).max() <= d.max_thrust + 1e-12
    assert np.abs(fins).max() > 0.01 and np.abs(thrust).max() > 1.0      # the actuators were used


def test_every_reader_acknowledges_the_plants_last_outputs(tmp_path):
    """A short run ends about when the first periodic heartbeat is due: with Fast DDS's 3 s period
    the plant's end-of-run wait for acknowledgments timed out on /clock (2 s); with the launcher's
    profile (0.1 s) every reader confirms it has the last outputs before the plant exits."""
    result = launch("xauv_case2", bag_dir=tmp_path / "bag", overrides={"plant": {"duration": 6.0}},
                    domain_id=30 + os.getpid() % 100, log_dir=tmp_path / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    plant_log = next(result.log_dir.glob("*xauv_plant.log")).read_text()
    assert "every reader acknowledged the last outputs" in plant_log, plant_log[-2000:]


def test_water_track_run_is_the_in_process_run(tmp_path):
    """The water track through DDS (dvl/water_track, read by the observer and the allocator) in a current: the
    bag's record is the in-process record, value for value, and the current changed the run."""
    overrides = {"plant": {"duration": 4.0, "water_track": True, "current.velocity": [-0.4, 0.3, 0.0],
                           "initial_state": [1.4, 10.0, 10.0, 0.0, 0.0, 1.0, 0.3, 0.0, 0.0, 0.0]},
                 "observer": {"water_velocity_input": True}, "allocator": {"water_velocity_input": True}}
    result = launch("xauv_case2", bag_dir=tmp_path / "bag", overrides=overrides,
                    domain_id=130 + (os.getpid() + 50) % 100, log_dir=tmp_path / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    bag, ours = record_from_bag(result.bag_dir), run_scenario("xauv_case2", overrides=overrides)
    end = ours.final_ns
    keep = (*PLANT_TOPICS, "dvl/water_track")
    a, b = bag.until(end, keep=keep), ours.until(end, keep=keep)
    assert "dvl/water_track" in a.topics
    assert sorted(a.topics) == sorted(b.topics)
    for topic in a.topics:
        assert a.topics[topic] == b.topics[topic], topic
    water = [reading[2] for reading in a.values("dvl/water_track")]
    assert water[0] == pytest.approx((1.4, 0.0, 0.0))          # 1.0 m/s over ground into a 0.4 m/s head current
