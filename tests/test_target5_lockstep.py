"""Multi-process lock-step run of ``target_tracking``: plant, target, guidance, controller and
recorder as separate processes (``marine_tools.launcher``), 3 s of sim time, recorded and read back.

Every step must be in the bag with no gap or duplicate stamp, and the run must equal the in-process
loop (``marine_tools.target5_loop``) bit for bit: states, errors, transformed errors and commands.
The evaluation read from the bag must give the in-process figures.
"""

from __future__ import annotations

import dataclasses
import os

import numpy as np
import pytest

from marine_bags.reader import BagReader, stamp_ns
from marine_msgs_py.conversions import odometry_from_state5, state5_from_odometry
from marine_msgs_py.target5_messages import errors_from_message, transformed_from_message, wrench4_from_message
from marine_msgs_py.target5_topics import TARGET_ZERO_THRUST
from marine_tools.launcher import run_scenario
from marine_tools.target5_evaluation import evaluate, record_from_bag, record_from_loop
from marine_tools.target5_loop import load_scenario, run_loop

pytestmark = pytest.mark.ros

DURATION = 3.0
PERIOD_NS = 10_000_000
STEPS = int(round(DURATION * 1e9 / PERIOD_NS))
TOPICS = ("/clock", "/odom", "/target/odom", "/target_tracking/errors", "/target_tracking/funnel",
          "/target_tracking/transformed", "/disturbance/truth", "/wrench/command")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("target5_lockstep")
    result = run_scenario("target_tracking", bag_dir=tmp / "bag", overrides={"plant": {"duration": DURATION}},
                          domain_id=101 + os.getpid() % 100, log_dir=tmp / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    with BagReader(tmp / "bag") as reader:
        bag = {topic: [m for _, m in reader.read_topic(topic)] for topic in (*TOPICS, "/wrench/applied")}
    return bag, run_loop(load_scenario("target_tracking"), duration=DURATION), tmp / "bag"


def test_every_step_recorded_without_gap_or_duplicate(run):
    bag, _, _ = run
    every = [k * PERIOD_NS for k in range(STEPS + 1)]
    assert [m.clock.sec * 10**9 + m.clock.nanosec for m in bag["/clock"]] == every
    for topic in TOPICS[1:]:
        assert [stamp_ns(m) for m in bag[topic]] == every, topic
    assert [stamp_ns(m) for m in bag["/wrench/applied"]] == every[:-1]


def test_multi_process_run_equals_in_process_run_bit_for_bit(run):
    bag, loop, _ = run
    # odom carries the state through a quaternion: compare with the loop's state sent the same way
    sent = [state5_from_odometry(odometry_from_state5(0, s)) for s in loop.state]
    np.testing.assert_array_equal([state5_from_odometry(m) for m in bag["/odom"]], sent)
    np.testing.assert_array_equal([errors_from_message(m)[0] for m in bag["/target_tracking/errors"]], loop.errors)
    np.testing.assert_array_equal([errors_from_message(m)[1] for m in bag["/target_tracking/errors"]], loop.error_rates)
    np.testing.assert_array_equal([transformed_from_message(m)[0] for m in bag["/target_tracking/transformed"]],
                                  loop.eps)
    np.testing.assert_array_equal([wrench4_from_message(m) for m in bag["/wrench/command"]], loop.command)
    np.testing.assert_array_equal([wrench4_from_message(m) for m in bag["/wrench/applied"]], loop.applied[:-1])


def test_evaluation_from_the_bag_equals_the_in_process_one(run):
    _, loop, bag_dir = run
    from_bag, in_process = evaluate(record_from_bag(bag_dir)), evaluate(record_from_loop(loop))
    # pitch comes from odom's quaternion in the bag (last-bit differences), everything else is exact
    assert from_bag.peak_pitch_deg == pytest.approx(in_process.peak_pitch_deg, rel=1e-12)
    assert dataclasses.replace(from_bag, peak_pitch_deg=0.0) == dataclasses.replace(in_process, peak_pitch_deg=0.0)
    assert from_bag.method == "pntsmc" and from_bag.funnel_violations == (0, 0, 0, 0)


def test_lockstep_run_without_a_target_node_ends_in_zero_thrust_instead_of_stalling(tmp_path):
    """No target node in the run (and nothing else on target/odom): the first step waits
    ``target.lockstep_grace`` for a target, then every step goes on at once with the zero-thrust status,
    so the plant reaches its duration (its lock-step timeout would have aborted a stalled run)."""
    import yaml

    from marine_tools.scenario import load_scenario as load_any

    data = yaml.safe_load(load_any("target_tracking").path.read_text())
    meta = data["scenario"]["ros__parameters"]
    meta["executables"] = [e for e in meta["executables"] if e != "guidance_node/target5_target"]
    del data["target"]
    data["guidance"]["ros__parameters"]["target"]["lockstep_grace"] = 0.5
    data["plant"]["ros__parameters"]["lockstep_timeout"] = 5.0
    scenario = tmp_path / "target_tracking_no_target.yaml"
    scenario.write_text(yaml.safe_dump(data, sort_keys=False))
    duration = 1.0
    result = run_scenario(scenario, bag_dir=tmp_path / "bag", overrides={"plant": {"duration": duration}},
                          domain_id=101 + os.getpid() % 100, log_dir=tmp_path / "logs", progress=False)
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
