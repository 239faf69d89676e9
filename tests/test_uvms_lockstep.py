"""Multi-process lock-step run of ``uvms_setpoint`` (MS-ISMC, its integral state): plant, reference,
controller, allocator and recorder as separate processes (``marine_tools.launcher``), 0.2 s of sim time
(100 steps at 500 Hz), recorded and read back.

The bag must hold every step with no gap or duplicate stamp, and the run must equal the in-process
chain (``marine_tools.uvms_loop``) bit for bit: states, references, generalized forces, surfaces,
efforts and the unallocated remainder (every hop goes through the same JointState conversions);
``odom`` carries the base in map's x-z plane (SPEC 8.5); the metrics and the GA cost evaluated from the bag
equal the in-process ones.  Messages are compared deserialized.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

from marine_bags.reader import BagReader, stamp_ns
from marine_msgs_py.uvms_messages import (
    actuator_efforts_from_message,
    coordinate_efforts_from_message,
    coordinate_states_from_message,
    reference_from_message,
    surface_from_message,
)
from marine_tools.launcher import run_scenario
from marine_tools.uvms_evaluation import evaluate, result_from_bag
from marine_tools.uvms_loop import load_scenario, run_loop

pytestmark = pytest.mark.ros

DURATION = 0.2
PERIOD_NS = 2_000_000
STEPS = int(round(DURATION * 1e9 / PERIOD_NS))
TOPICS = ("/clock", "/joint_states", "/odom", "/joint_reference", "/generalized_force/command", "/controller/surface",
          "/actuators/command", "/allocator/unallocated", "/actuators/applied", "/disturbance/truth")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("uvms_lockstep")
    result = run_scenario("uvms_setpoint", bag_dir=tmp / "bag", overrides={"plant": {"duration": DURATION}},
                          domain_id=int(os.environ.get("ROS_DOMAIN_ID", "41")), log_dir=tmp / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    with BagReader(tmp / "bag") as reader:
        bag = {topic: [m for _, m in reader.read_topic(topic)] for topic in TOPICS}
    return bag, run_loop(load_scenario("uvms_setpoint"), duration=DURATION), tmp / "bag"


def test_every_step_recorded_without_gap_or_duplicate(run):
    bag, _, _ = run
    every = [k * PERIOD_NS for k in range(STEPS + 1)]
    assert [m.clock.sec * 10**9 + m.clock.nanosec for m in bag["/clock"]] == every
    for topic in TOPICS[1:]:
        expected = every[:-1] if topic == "/actuators/applied" else every   # applied over [t_k, t_k+1)
        assert [stamp_ns(m) for m in bag[topic]] == expected, topic


def test_the_lockstep_run_equals_the_in_process_chain_bit_for_bit(run):
    bag, loop, _ = run
    q, qdot = zip(*(coordinate_states_from_message(m) for m in bag["/joint_states"]))
    np.testing.assert_array_equal(np.array(q), loop.position)
    np.testing.assert_array_equal(np.array(qdot), loop.velocity)
    reference = np.array([reference_from_message(m)[0] for m in bag["/joint_reference"]])
    np.testing.assert_array_equal(reference, loop.reference)
    for topic, parse, expected in (("/generalized_force/command", coordinate_efforts_from_message, loop.demand),
                                   ("/controller/surface", surface_from_message, loop.surface),
                                   ("/actuators/command", actuator_efforts_from_message, loop.efforts),
                                   ("/allocator/unallocated", coordinate_efforts_from_message, loop.unallocated)):
        np.testing.assert_array_equal(np.array([parse(m) for m in bag[topic]]), expected, err_msg=topic)
    applied = np.array([actuator_efforts_from_message(m) for m in bag["/actuators/applied"]])
    np.testing.assert_array_equal(applied, np.clip(loop.efforts[:-1], -loop.limits, loop.limits))
    assert np.any(np.abs(loop.efforts[:, 2]) == loop.limits[2])   # the set point starts saturated: limits tested


def test_odom_carries_the_base_in_the_map_xz_plane(run):
    bag, loop, _ = run
    for m, q in zip(bag["/odom"], loop.position):
        p, o = m.pose.pose.position, m.pose.pose.orientation
        assert (p.x, p.y, p.z) == (q[0], 0.0, q[1])
        assert (o.x, o.z) == (0.0, 0.0)
        assert 2.0 * math.atan2(-o.y, o.w) == pytest.approx(q[2], abs=1e-12)


def test_metrics_and_cost_from_the_bag_equal_the_in_process_ones(run):
    _, loop, bag_dir = run
    from_bag, in_process = evaluate(result_from_bag(bag_dir)), evaluate(loop)
    assert from_bag.cost == in_process.cost > 0.0
    for field in ("settling_time", "steady_error", "peak_effort", "total_variation"):
        np.testing.assert_array_equal(getattr(from_bag, field), getattr(in_process, field), err_msg=field)
    assert from_bag.saturated_time == in_process.saturated_time > 0.0
