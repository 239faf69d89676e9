"""Multi-process lock-step run of ``target_tracking``: plant, target, guidance, controller and recorder as
separate processes (``marine_tools.launcher``), 3 s of sim time, recorded and read back.

Every step must be in the bag with no gap or duplicate stamp, and the run must equal the in-process run
(``marine_tools.runner``) bit for bit: states, errors, transformed errors and commands.  The evaluation
read from the bag must give the in-process figures.  Without a target node the run reaches its end in
zero thrust instead of stalling.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from guidance_node.target_monitor import TARGET_ZERO_THRUST
from marine_bags.reader import BagReader, stamp_ns
from marine_tools.launcher import run_scenario as launch
from marine_tools.record import record_from_bag
from marine_tools.runner import run_scenario
from marine_tools.scenario import find_scenario
from marine_vehicles.target5.evaluation import tracking_metrics
from marine_vehicles.target5.topics import transformed_from_message, wrench4_from_message

pytestmark = pytest.mark.ros

DURATION = 3.0
PERIOD_NS = 10_000_000
STEPS = int(round(DURATION * 1e9 / PERIOD_NS))
TOPICS = ("/clock", "/odom", "/target/odom", "/target_tracking/errors", "/target_tracking/funnel",
          "/target_tracking/transformed", "/disturbance/truth", "/wrench/command")
PLANT_TOPICS = ("odom", "disturbance/truth", "wrench/applied")
DOMAIN = int(os.environ.get("ROS_DOMAIN_ID", "22"))


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("target5_lockstep")
    result = launch("target_tracking", bag_dir=tmp / "bag", overrides={"plant": {"duration": DURATION}},
                    domain_id=DOMAIN, log_dir=tmp / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    with BagReader(tmp / "bag") as reader:
        bag = {topic: [m for _, m in reader.read_topic(topic)] for topic in (*TOPICS, "/wrench/applied")}
    return bag, run_scenario("target_tracking", duration=DURATION), tmp / "bag"


def test_every_step_recorded_without_gap_or_duplicate(run):
    bag, _, _ = run
    every = [k * PERIOD_NS for k in range(STEPS + 1)]
    assert [m.clock.sec * 10**9 + m.clock.nanosec for m in bag["/clock"]] == every
    for topic in TOPICS[1:]:
        assert [stamp_ns(m) for m in bag[topic]] == every, topic
    assert [stamp_ns(m) for m in bag["/wrench/applied"]] == every[:-1]


def test_multi_process_run_equals_in_process_run_bit_for_bit(run):
    bag, in_process, bag_dir = run
    from_bag = record_from_bag(bag_dir)
    end = in_process.final_ns
    assert from_bag.final_ns == end
    a, b = from_bag.until(end, keep=PLANT_TOPICS), in_process.until(end, keep=PLANT_TOPICS)
    assert sorted(a.topics) == sorted(b.topics)
    for topic in a.topics:
        assert a.topics[topic].stamps == b.topics[topic].stamps, topic
        assert a.topics[topic].values == b.topics[topic].values, topic
    for topic, series in from_bag.topics.items():          # the answers to the last step the bag holds
        assert [v for s, v in zip(series.stamps, series.values) if s == end] == \
            [v for s, v in zip(in_process.topics[topic].stamps, in_process.topics[topic].values) if s == end], topic
    np.testing.assert_array_equal([wrench4_from_message(m) for m in bag["/wrench/command"]],
                                  in_process.array("wrench/command"))
    np.testing.assert_array_equal([wrench4_from_message(m) for m in bag["/wrench/applied"]],
                                  in_process.array("wrench/applied"))


def test_evaluation_from_the_bag_equals_the_in_process_one(run):
    _, in_process, bag_dir = run
    from_bag, ours = tracking_metrics(record_from_bag(bag_dir)), tracking_metrics(in_process)
    assert from_bag == ours          # both read the pitch from odom: every figure is exact
    assert from_bag.method == "pntsmc" and from_bag.funnel_violations == (0, 0, 0, 0)


def test_lockstep_run_without_a_target_node_ends_in_zero_thrust_instead_of_stalling(tmp_path):
    """No target node in the run (and nothing else on target/odom): the first step waits
    ``target.lockstep_grace`` for a target, then every step goes on at once with the zero-thrust status,
    so the plant reaches its duration (its lock-step timeout would have aborted a stalled run)."""
    import yaml

    data = yaml.safe_load(find_scenario("target_tracking").read_text())
    meta = data["scenario"]["ros__parameters"]
    meta["executables"] = [e for e in meta["executables"] if e != "guidance_node/target5_target"]
    del data["target"]
    data["guidance"]["ros__parameters"]["target"]["lockstep_grace"] = 0.5
    data["plant"]["ros__parameters"]["lockstep_timeout"] = 5.0
    scenario = tmp_path / "target_tracking_no_target.yaml"
    scenario.write_text(yaml.safe_dump(data, sort_keys=False))
    duration = 1.0
    result = launch(scenario, bag_dir=tmp_path / "bag", overrides={"plant": {"duration": duration}},
                    domain_id=DOMAIN, log_dir=tmp_path / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    with BagReader(tmp_path / "bag") as reader:
        transformed = [m for _, m in reader.read_topic("/target_tracking/transformed")]
        commands = [m for _, m in reader.read_topic("/wrench/command")]
    steps = int(round(duration * 1e9 / PERIOD_NS)) + 1
    assert [stamp_ns(m) for m in commands] == [k * PERIOD_NS for k in range(steps)]
    assert {transformed_from_message(m)[4] for m in transformed} == {TARGET_ZERO_THRUST}
    assert all(wrench4_from_message(m) == (0.0, 0.0, 0.0, 0.0) for m in commands)
    log = (tmp_path / "logs" / "guidance_node__target5_guidance.log").read_text(errors="replace")
    assert "no target/odom for step 0 ns within 0.5 s" in log and "[ERROR]" in log and "zero thrust" in log
