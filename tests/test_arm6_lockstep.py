"""Multi-process lock-step run of ``arm6_step``: plant, reference, controller and recorder as
separate processes (``marine_tools.launcher``), 0.3 s of sim time (300 steps at 1 kHz), recorded
and read back.

The bag must hold every step with no gap or duplicate stamp, and the run must equal the in-process
loop (``marine_tools.arm6_loop``) bit for bit: joint states, references, commands and the funnel
(every hop goes through the same CDR encoders and decoders).  Messages are compared deserialized.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from marine_bags.reader import BagReader, stamp_ns
from marine_msgs_py.arm6_messages import (
    funnel_from_message,
    joint_command_from_message,
    joint_reference_from_message,
    joint_states_from_message,
)
from marine_tools.arm6_evaluation import evaluate_run, run_from_bag
from marine_tools.arm6_loop import load_sections, run_loop
from marine_tools.launcher import run_scenario

pytestmark = pytest.mark.ros

DURATION = 0.3
PERIOD_NS = 1_000_000
STEPS = int(round(DURATION * 1e9 / PERIOD_NS))
TOPICS = ("/clock", "/joint_states", "/joint_reference", "/joint_commands", "/disturbance/truth", "/ee_pose",
          "/ee_pose/desired", "/controller/funnel", "/controller/auxiliary")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("arm6_lockstep")
    result = run_scenario("arm6_step", bag_dir=tmp / "bag", overrides={"plant": {"duration": DURATION}},
                          domain_id=int(os.environ.get("ROS_DOMAIN_ID", "31")), log_dir=tmp / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    with BagReader(tmp / "bag") as reader:
        bag = {topic: [m for _, m in reader.read_topic(topic)] for topic in TOPICS}
    return bag, run_loop(load_sections("arm6_step"), duration=DURATION), tmp / "bag"


def test_every_step_recorded_without_gap_or_duplicate(run):
    bag, _, _ = run
    every = [k * PERIOD_NS for k in range(STEPS + 1)]
    assert [m.clock.sec * 10**9 + m.clock.nanosec for m in bag["/clock"]] == every
    for topic in TOPICS[1:]:
        assert [stamp_ns(m) for m in bag[topic]] == every, topic


def test_joint_states_reference_and_commands_equal_the_in_process_loop(run):
    bag, loop, _ = run
    q, qdot = zip(*(joint_states_from_message(m) for m in bag["/joint_states"]))
    np.testing.assert_array_equal(np.array(q), loop.q)
    np.testing.assert_array_equal(np.array(qdot), loop.qdot)
    q_d = np.array([joint_reference_from_message(m)[0] for m in bag["/joint_reference"]])
    np.testing.assert_array_equal(q_d, loop.q_d)
    torque = np.array([joint_command_from_message(m) for m in bag["/joint_commands"]])
    np.testing.assert_array_equal(torque, loop.torque)
    lower = np.array([funnel_from_message(m)[0] for m in bag["/controller/funnel"]])
    np.testing.assert_array_equal(lower, loop.lower)


def test_metrics_from_the_bag_equal_the_in_process_ones(run):
    _, loop, bag_dir = run
    from_bag, in_process = evaluate_run(run_from_bag(bag_dir, "ftppsmc_is")), evaluate_run(loop)
    np.testing.assert_array_equal(from_bag.funnel_violations, in_process.funnel_violations)
    assert int(np.sum(from_bag.funnel_violations)) == 0
    np.testing.assert_array_equal(from_bag.peak_torque, in_process.peak_torque)
    assert from_bag.ee_error_max == in_process.ee_error_max
