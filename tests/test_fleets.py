"""Several vehicles in one run (docs/FLEETS.md): fleet files, the one clock, in process and as ROS nodes.

The golden bags of the shipped fleets (``bags/fleets/``) are lock-step runs of two vehicles: every node of
both replays bit for bit, the in-process fleet gives the same record, and ``/diagnostics`` carries the nodes
of both vehicles.  One fresh lock-step run checks the launcher and the plants' shared clock end to end.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
import yaml

from marine_bags import BagReader
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.lockstep import StepBarrier
from marine_tools.fleet import fleet_from_text, known_fleets, load_fleet, resolve_topic
from marine_tools.fleet_run import FleetRun, fleet_record_from_bag, member_record, run_fleet
from marine_tools.golden import BAGS_DIR, golden_duration
from marine_tools.record import RunRecord
from marine_tools.replay import nodes_to_replay, replay_node

FLEETS = sorted(known_fleets())


def _tree(name: str) -> dict:
    return yaml.safe_load(known_fleets()[name].read_text())


def _refused(tree: dict, says: str) -> None:
    with pytest.raises(ParameterError, match=says):
        fleet_from_text(yaml.safe_dump(tree), path=Path("broken.yaml"))


def test_shipped_fleets_load_with_members_under_their_namespaces() -> None:
    assert {"bluerov2_pair_survey", "target_tracking_vehicle"} <= set(FLEETS)
    fleet = load_fleet("target_tracking_vehicle")
    target, tracker = fleet.members
    assert (target.namespace, target.scenario.vehicle, tracker.scenario.vehicle) == ("target", "fossen6", "target5")
    assert tracker.topic("target/odom") == "/target/odom" == target.topic("odom")
    assert tracker.topic("odom") == "/tracker/odom" and resolve_topic("tracker", "/clock") == "/clock"


def test_fleet_files_are_checked_before_anything_runs() -> None:
    tree = _tree("bluerov2_pair_survey")
    tree["auv2"]["plant"]["ros__parameters"]["control_period"] = 0.02
    _refused(tree, "one clock needs the same")
    tree = _tree("bluerov2_pair_survey")
    tree["scenario"]["ros__parameters"]["vehicles"] = ["auv1", "auv1"]
    _refused(tree, "distinct ROS name tokens")
    tree = _tree("target_tracking_vehicle")
    tree["tracker"]["scenario"]["ros__parameters"]["remap"] = ["no/such/topic:=/target/odom"]
    _refused(tree, "none of its nodes reads or writes")
    tree = _tree("bluerov2_pair_survey")
    tree["auv1"]["controller"]["ros__parameters"]["no_such_gain"] = 1.0
    _refused(tree, r"member 'auv1'.*unknown parameters \['no_such_gain'\]")
    tree = _tree("bluerov2_pair_survey")
    tree["stray"] = {"ros__parameters": {}}
    _refused(tree, "belong to no member")


def test_hostile_fleet_files_end_in_one_error() -> None:
    bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"{chr(98 + i)}: &{chr(98 + i)} [*{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, "
        f"*{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}]\n" for i in range(8))
    with pytest.raises(ParameterError, match="anchor bomb"):
        fleet_from_text(bomb, path=Path("bomb.yaml"))
    tree = _tree("bluerov2_pair_survey")
    tree["scenario"]["ros__parameters"]["name"] = "../../escaped"
    _refused(tree, "must be a plain file name")


def test_step_barrier_releases_once_every_plant_arrived() -> None:
    barrier, first, second = StepBarrier(), object(), object()
    barrier.join(first)
    barrier.join(second)
    assert barrier.owns_clock(first) and not barrier.owns_clock(second)
    assert not barrier.arrive(first)
    assert not barrier.arrive(first)      # the same plant twice is still one
    assert barrier.arrive(second)
    assert not barrier.arrive(second)     # reset for the next step
    with pytest.raises(ValueError, match="not a member"):
        barrier.arrive(object())


def test_in_process_fleet_equals_each_vehicle_run_alone() -> None:
    """Two vehicles that never read each other give, in one fleet, the floats each gives alone."""
    from marine_tools.runner import InProcessRun

    fleet = load_fleet("bluerov2_pair_survey").with_overrides(
        {f"{ns}/plant": {"duration": 1.0} for ns in ("auv1", "auv2")})
    record = FleetRun(fleet).run()
    for member in fleet.members:
        alone = InProcessRun(member.scenario).run()
        mine = member_record(record, fleet, member.namespace)
        assert sorted(mine.topics) == sorted(alone.topics)
        for topic in alone.topics:
            assert mine.topics[topic].values == alone.topics[topic].values, (member.namespace, topic)


def test_the_tracker_follows_the_target_vehicle() -> None:
    """Seed 001's tracker reads the simulated target vehicle's odometry (through its own channel) and closes in."""
    fleet = load_fleet("target_tracking_vehicle")
    record = run_fleet(fleet, duration=20.0)
    tracker = member_record(record, fleet, "tracker")
    target = member_record(record, fleet, "target")
    seen = np.asarray([position for position, _ in tracker.values("target/odom")])
    assert np.array_equal(seen, target.array("odom")[:, 0:3])   # the target vehicle's NED position, read as a target
    distance = np.linalg.norm(tracker.array("odom")[:, 0:3] - seen, axis=1)
    assert distance[-1] < 0.5 * distance[0] or distance[-1] < 1.0, (distance[0], distance[-1])


@pytest.mark.ros
@pytest.mark.parametrize("name", FLEETS)
def test_golden_fleet_bag_replays_bit_exact_and_equals_the_in_process_fleet(name: str) -> None:
    bag = BAGS_DIR / "fleets" / name
    with BagReader(bag) as reader:
        nodes = nodes_to_replay(reader, ["all"])
        results = [replay_node(reader, node) for node in nodes]
        statuses = {s.name for _, msg in reader.deserialized(["/diagnostics"]) for s in msg.status}
    failed = [r.summary() for r in results if not r.ok]
    assert not failed, "\n".join(failed)
    fleet = load_fleet(name)
    assert len(nodes) == sum(len(m.scenario.nodes) for m in fleet.members)
    for member in fleet.members:      # /diagnostics carries every node of both vehicles
        assert {f"/{member.namespace}/{node}" for node in member.scenario.nodes} <= statuses
    _assert_same(fleet_record_from_bag(bag, fleet), run_fleet(fleet, duration=golden_duration(name)), fleet)


def _assert_same(bag: RunRecord, memory: RunRecord, fleet) -> None:
    """Every topic the bag holds equal to the in-process one before the final stamp (the plants' up to it)."""
    plants = {m.topic("odom") for m in fleet.members}
    final = memory.series(fleet.members[0].topic("odom")).stamps[-1]
    a, b = bag.until(final, keep=plants), memory.until(final, keep=plants)
    assert a.topics and set(a.topics) <= set(b.topics)
    for topic in a.topics:
        assert a.topics[topic].stamps == b.topics[topic].stamps, topic
        assert a.topics[topic].values == b.topics[topic].values, topic


@pytest.mark.ros
def test_lockstep_fleet_run_on_one_clock(tmp_path: Path) -> None:
    """A fresh two-vehicle lock-step run: one /clock, every step of both vehicles, the in-process floats."""
    from marine_tools.launcher import run_fleet as launch

    fleet = load_fleet("target_tracking_vehicle")
    overrides = {m.section("plant"): {"duration": 0.5} for m in fleet.members}
    result = launch(fleet, bag_dir=tmp_path / "bag", overrides=overrides, log_dir=tmp_path / "logs",
                    domain_id=int(os.environ["ROS_DOMAIN_ID"]), progress=False)
    assert result.returncode == 0, result.explain()
    with BagReader(tmp_path / "bag") as reader:
        counts = reader.counts()
    assert counts["/clock"] == counts["/target/odom"] == counts["/tracker/odom"] == 51
    _assert_same(fleet_record_from_bag(tmp_path / "bag", fleet), run_fleet(fleet, duration=0.5), fleet)
