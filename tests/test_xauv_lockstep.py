"""Six-process lock-step run of seed 002 Case 2 (plant, guidance, observer, controller, allocator,
recorder, each its own OS process via :mod:`marine_tools.launcher`) against the in-process loop.

30 s of Case 2 (1500 control steps).  From the bag (deserialized messages; the in-process loop
builds no messages to compare bytes with):
(a) ``odom`` has every step t_0 .. t_N once, in order, no gap, no duplicate stamp; so do the
    other loop topics for t_0 .. t_{N-1} (the answer to the final odometry t_N may be missing);
(b) the odometry equals the in-process run's (:class:`marine_tools.xauv_loop.XAUVLoop`): positions
    to < 1e-9 m as SPEC 4 asks, and in fact every field bit for bit; so do the wrench commands;
(c) no applied fin angle, fin rate or thrust is beyond its limit.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy")

from marine_bags.reader import BagReader  # noqa: E402
from marine_msgs_py.conversions import (  # noqa: E402
    frd_from_wrench_stamped,
    ned_from_odometry,
    ns_from_time,
    odometry_from_state5,
)
from marine_tools.launcher import run_scenario  # noqa: E402
from marine_tools.xauv_loop import XAUVLoop  # noqa: E402
from marine_vehicles.xauv.description import load_xauv_description  # noqa: E402

pytestmark = pytest.mark.ros

ROOT = Path(__file__).resolve().parents[1]
CASE2 = ROOT / "scenarios" / "xauv_case2.yaml"
DURATION = 30.0
PERIOD_NS = 20_000_000
STEPS = int(round(DURATION * 1e9)) // PERIOD_NS     # commands for t_0 .. t_{N-1}; odom also at t_N


def _odometry_fields(msg):
    p, o, t = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist
    return (p.x, p.y, p.z, o.w, o.x, o.y, o.z, t.linear.x, t.linear.y, t.linear.z,
            t.angular.x, t.angular.y, t.angular.z)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """The six-process run (bag) and the in-process run of the same scenario and duration.

    The launcher gives every node ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, Fast DDS unless set, and
    this test's own ROS_DOMAIN_ID (from the pid)."""
    base = tmp_path_factory.mktemp("xauv_lockstep")
    result = run_scenario(CASE2, bag_dir=base / "bag", overrides={"plant": {"duration": DURATION}},
                          domain_id=130 + os.getpid() % 100, log_dir=base / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    rec = XAUVLoop.from_file(CASE2, plant={"duration": DURATION}).run()
    reader = BagReader(result.bag_dir)
    topics = {name: reader.read_topic(name) for name in (
        "odom", "actuators/applied", "actuators/command", "wrench/command", "guidance/command",
        "guidance/command_rate", "reference", "disturbance/estimate", "disturbance/kinematic_estimate")}
    reader.close()
    return result, rec, topics


def test_every_step_present_once_in_order(run):
    _, _, topics = run
    odom_stamps = [ns_from_time(m.header.stamp) for _, m in topics["odom"]]
    assert odom_stamps == [k * PERIOD_NS for k in range(STEPS + 1)]          # no gap, no duplicate
    assert len(set(odom_stamps)) == len(odom_stamps)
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


def test_odometry_equals_the_in_process_run(run):
    _, rec, topics = run
    t, states = rec.plant_states()
    assert states.shape == (STEPS + 1, 10)
    bag_positions = np.array([ned_from_odometry(m)[0] for _, m in topics["odom"]])
    error = np.abs(bag_positions - states[:, :3]).max()
    assert error < 1e-9, f"max |p_lockstep - p_inprocess| = {error:.3e} m"
    # bit-exact: every field of every odometry is what the in-process state gives
    mismatched = [k for k, (_, m) in enumerate(topics["odom"])
                  if _odometry_fields(m) != _odometry_fields(odometry_from_state5(k * PERIOD_NS, states[k]))]
    assert mismatched == [], f"{len(mismatched)} odometry messages differ, first at step {mismatched[:1]}"
    # the vehicle did move and converge: this is not a trivial agreement
    assert abs(states[-1, 0] - states[0, 0]) > 30.0


def test_wrench_commands_equal_the_in_process_run(run):
    _, rec, topics = run
    bag = [frd_from_wrench_stamped(m) for _, m in topics["wrench/command"][:STEPS]]
    ours = [(f[0], tq[1], tq[2]) for f, tq in bag]
    assert ours == [tuple(c) for c in rec.control]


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
    result = run_scenario(CASE2, bag_dir=tmp_path / "bag", overrides={"plant": {"duration": 6.0}},
                          domain_id=30 + os.getpid() % 100, log_dir=tmp_path / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    plant_log = next(result.log_dir.glob("*xauv_plant.log")).read_text()
    assert "every reader acknowledged the last outputs" in plant_log, plant_log[-2000:]
