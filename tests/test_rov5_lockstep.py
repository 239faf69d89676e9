"""Multi-process lock-step run of ``rov5_ndob``: plant, reference, NDO, controller and recorder as
separate processes (``marine_tools.launcher``), 10 s of sim time, recorded and read back.

The bag must hold every step with no gap or duplicate stamp, and the run must agree with the
in-process loop (``marine_tools.rov5_loop``): positions to < 1e-9 m (in fact bit-identical, since
every hop goes through the same conversions).  Messages are compared deserialized (the in-process
loop builds no messages to compare bytes with).
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from marine_bags.reader import BagReader, stamp_ns
from marine_msgs_py.channels import wrench5_from_message
from marine_msgs_py.conversions import ned_from_reference, state5_from_odometry
from marine_tools.launcher import run_scenario
from marine_tools.rov5_loop import load_scenario, run_loop

pytestmark = pytest.mark.ros

DURATION = 10.0
PERIOD_NS = 10_000_000
STEPS = int(round(DURATION * 1e9 / PERIOD_NS))
TOPICS = ("/clock", "/odom", "/reference", "/reference/acceleration", "/disturbance/estimate",
          "/disturbance/truth", "/wrench/command")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("rov5_lockstep")
    result = run_scenario("rov5_ndob", bag_dir=tmp / "bag", overrides={"plant": {"duration": DURATION}},
                          domain_id=101 + os.getpid() % 100, log_dir=tmp / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    with BagReader(tmp / "bag") as reader:
        bag = {topic: [m for _, m in reader.read_topic(topic)] for topic in TOPICS}
    return bag, run_loop(load_scenario("rov5_ndob"), duration=DURATION)


def test_every_step_recorded_without_gap_or_duplicate(run):
    bag, _ = run
    every = [k * PERIOD_NS for k in range(STEPS + 1)]
    assert [m.clock.sec * 10**9 + m.clock.nanosec for m in bag["/clock"]] == every
    for topic in TOPICS[1:]:
        assert [stamp_ns(m) for m in bag[topic]] == every, topic   # the controller answers the last odom too


def test_positions_agree_with_in_process_loop(run):
    bag, loop = run
    ros = np.array([state5_from_odometry(m) for m in bag["/odom"]])
    assert ros.shape == loop.states.shape == (STEPS + 1, 10)
    worst = float(np.max(np.abs(ros[:, 0:3] - loop.states[:, 0:3])))
    assert worst < 1e-9, worst
    np.testing.assert_allclose(ros, loop.states, rtol=0.0, atol=1e-9)


def test_reference_estimate_and_wrench_agree_with_in_process_loop(run):
    bag, loop = run
    eta_r = np.array([ned_from_reference(m)[0] for m in bag["/reference"]])
    np.testing.assert_array_equal(eta_r, loop.eta_r)
    estimate = np.array([wrench5_from_message(m) for m in bag["/disturbance/estimate"]])
    np.testing.assert_array_equal(estimate, loop.estimate)
    wrench = np.array([wrench5_from_message(m) for m in bag["/wrench/command"]])
    np.testing.assert_array_equal(wrench, loop.wrench)
