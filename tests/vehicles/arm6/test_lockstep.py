"""Multi-process lock-step run of ``arm6_step``: plant, reference, controller and recorder as separate
processes (``marine_tools.launcher``), 0.3 s of sim time (300 steps at 1 kHz), recorded and read back.

The bag must hold every step with no gap or duplicate stamp, and its record (``record_from_bag``) must equal
the in-process run's (``marine_tools.runner.run_scenario``) bit for bit on every topic: joint states,
references, commands, the funnel, the auxiliary state, the disturbance and both poses (every hop goes
through the same channels' encoders and decoders); so must the metrics computed from either.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from marine_bags.reader import BagReader, stamp_ns
from marine_tools.launcher import run_scenario as launch
from marine_tools.record import record_from_bag
from marine_tools.runner import run_scenario
from marine_vehicles.arm6.evaluation import arm_metrics, run_of

pytestmark = pytest.mark.ros

DURATION = 0.3
PERIOD_NS = 1_000_000
STEPS = int(round(DURATION * 1e9 / PERIOD_NS))
TOPICS = ("/clock", "/joint_states", "/joint_reference", "/joint_commands", "/disturbance/truth", "/ee_pose",
          "/ee_pose/desired", "/controller/funnel", "/controller/auxiliary")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("arm6_lockstep")
    result = launch("arm6_step", bag_dir=tmp / "bag", overrides={"plant": {"duration": DURATION}},
                    domain_id=int(os.environ.get("ROS_DOMAIN_ID", "31")), log_dir=tmp / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    with BagReader(tmp / "bag") as reader:
        bag = {topic: [m for _, m in reader.read_topic(topic)] for topic in TOPICS}
    return bag, record_from_bag(tmp / "bag"), run_scenario("arm6_step", duration=DURATION)


def test_every_step_recorded_without_gap_or_duplicate(run):
    bag, _, _ = run
    every = [k * PERIOD_NS for k in range(STEPS + 1)]
    assert [m.clock.sec * 10**9 + m.clock.nanosec for m in bag["/clock"]] == every
    for topic in TOPICS[1:]:
        assert [stamp_ns(m) for m in bag[topic]] == every, topic


def test_the_bag_record_equals_the_in_process_record(run):
    _, from_bag, in_process = run
    assert sorted(from_bag.topics) == sorted(in_process.topics) == sorted(t.lstrip("/") for t in TOPICS[1:])
    for topic, series in in_process.topics.items():
        assert from_bag.topics[topic].stamps == series.stamps, topic
        assert from_bag.topics[topic].values == series.values, topic


def test_metrics_from_the_bag_equal_the_in_process_ones(run):
    _, from_bag, in_process = run
    bag_run, loop_run = run_of(from_bag), run_of(in_process)
    np.testing.assert_array_equal(bag_run.q, loop_run.q)
    np.testing.assert_array_equal(bag_run.lower, loop_run.lower)
    bag_metrics, loop_metrics = arm_metrics(bag_run), arm_metrics(loop_run)
    np.testing.assert_array_equal(bag_metrics.funnel_violations, loop_metrics.funnel_violations)
    assert int(np.sum(bag_metrics.funnel_violations)) == 0
    np.testing.assert_array_equal(bag_metrics.peak_torque, loop_metrics.peak_torque)
    assert bag_metrics.ee_error_max == loop_metrics.ee_error_max
    assert bag_metrics.torque_variation == loop_metrics.torque_variation
