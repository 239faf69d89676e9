"""Multi-process lock-step run of ``uvms_setpoint`` (MS-ISMC, its integral state): plant, reference,
controller, allocator and recorder as separate processes (``marine_tools.launcher``), 0.2 s of sim time
(100 steps at 500 Hz), recorded and read back.

The bag must hold every step with no gap or duplicate stamp, carry the golden bag's payloads byte for byte,
and its record must equal the in-process run's bit for bit: states, references, generalized forces,
surfaces, efforts and the unallocated remainder (every hop goes through the same JointState conversions);
``odom`` carries the base in map's x-z plane (marine_vehicles/uvms/README.md, "Nodes and topics"); the
metrics and the GA cost evaluated from the bag equal the in-process ones.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

from marine_bags.reader import BagReader, stamp_ns
from marine_tools.golden import BAGS_DIR
from marine_tools.launcher import run_scenario as launch
from marine_tools.record import record_from_bag
from marine_tools.runner import run_scenario
from marine_vehicles.uvms.evaluation import metrics, run_of

pytestmark = pytest.mark.ros

DURATION = 0.2
PERIOD_NS = 2_000_000
STEPS = int(round(DURATION * 1e9 / PERIOD_NS))
TOPICS = ("/clock", "/joint_states", "/odom", "/joint_reference", "/generalized_force/command", "/controller/surface",
          "/actuators/command", "/allocator/unallocated", "/actuators/applied", "/disturbance/truth")


def _payloads(path):
    with BagReader(path) as reader:
        return {topic: sorted(m.data for m in reader.messages([topic])) for topic in TOPICS}


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("uvms_lockstep")
    result = launch("uvms_setpoint", bag_dir=tmp / "bag", overrides={"plant": {"duration": DURATION}},
                    domain_id=int(os.environ.get("ROS_DOMAIN_ID", "41")), log_dir=tmp / "logs", progress=False)
    assert result.returncode == 0, result.explain()
    with BagReader(tmp / "bag") as reader:
        bag = {topic: [m for _, m in reader.read_topic(topic)] for topic in TOPICS}
    return bag, run_scenario("uvms_setpoint", duration=DURATION), tmp / "bag"


def test_every_step_recorded_without_gap_or_duplicate(run):
    bag, _, _ = run
    every = [k * PERIOD_NS for k in range(STEPS + 1)]
    assert [m.clock.sec * 10**9 + m.clock.nanosec for m in bag["/clock"]] == every
    for topic in TOPICS[1:]:
        expected = every[:-1] if topic == "/actuators/applied" else every   # applied over [t_k, t_k+1)
        assert [stamp_ns(m) for m in bag[topic]] == expected, topic


def test_the_lockstep_run_has_the_golden_payloads(run):
    _, _, path = run
    assert _payloads(path) == _payloads(BAGS_DIR / "uvms_setpoint")


def test_the_lockstep_record_equals_the_in_process_one_bit_for_bit(run):
    _, memory, path = run
    bag = record_from_bag(path)
    end = memory.final_ns
    assert end == bag.final_ns == STEPS * PERIOD_NS
    plant = ("joint_states", "odom", "disturbance/truth", "actuators/applied")
    a, b = memory.until(end, keep=plant), bag.until(end, keep=plant)
    assert sorted(a.topics) == sorted(b.topics)
    for topic in a.topics:
        assert a.topics[topic].stamps == b.topics[topic].stamps, topic
        assert a.topics[topic].values == b.topics[topic].values, topic
    run_bag, run_memory = run_of(bag), run_of(memory)
    for field in ("position", "velocity", "reference", "demand", "surface", "efforts", "unallocated"):
        np.testing.assert_array_equal(getattr(run_bag, field), getattr(run_memory, field), err_msg=field)
    applied = np.array([run_bag.applied[int(s)] for s in run_bag.stamps[:-1]])
    np.testing.assert_array_equal(applied, np.clip(run_memory.efforts[:-1], -run_memory.limits, run_memory.limits))
    assert np.any(np.abs(run_memory.efforts[:, 2]) == run_memory.limits[2])   # the set point starts saturated


def test_odom_carries_the_base_in_the_map_xz_plane(run):
    bag, memory, _ = run
    for m, q in zip(bag["/odom"], run_of(memory).position):
        p, o = m.pose.pose.position, m.pose.pose.orientation
        assert (p.x, p.y, p.z) == (q[0], 0.0, q[1])
        assert (o.x, o.z) == (0.0, 0.0)
        assert 2.0 * math.atan2(-o.y, o.w) == pytest.approx(q[2], abs=1e-12)


def test_metrics_and_cost_from_the_bag_equal_the_in_process_ones(run):
    _, memory, path = run
    from_bag, in_process = metrics(run_of(record_from_bag(path))), metrics(run_of(memory))
    assert from_bag.cost == in_process.cost > 0.0
    for field in ("settling_time", "steady_error", "peak_effort", "total_variation"):
        np.testing.assert_array_equal(getattr(from_bag, field), getattr(in_process, field), err_msg=field)
    assert from_bag.saturated_time == in_process.saturated_time > 0.0
