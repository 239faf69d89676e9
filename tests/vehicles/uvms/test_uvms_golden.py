"""Golden bags of the UVMS (bags/uvms_*): every node replays bit for bit through the generic nodes; a 1 % change
of a gain of either law, or of the allocator's thrust limit, shows up as a replay divergence; the record of
a golden bag equals the in-process record of the same 0.2 s (the bit-exact replay of every bag is also
tests/test_golden_bags.py)."""

from __future__ import annotations

import pytest

from marine_bags import BagReader
from marine_tools.golden import BAGS_DIR
from marine_tools.record import record_from_bag
from marine_tools.replay import replay_node, replayable_nodes, scenario_of_bag
from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario

pytestmark = pytest.mark.ros

SCENARIOS = ("uvms_setpoint", "uvms_setpoint_paper_gains", "uvms_setpoint_smc", "uvms_track", "uvms_track_paper_speed",
             "uvms_track_smc")
GAINS = {"uvms_setpoint": "msismc.kp", "uvms_track": "msismc.rho", "uvms_setpoint_smc": "smc.lambda",
         "uvms_track_smc": "smc.k"}


@pytest.mark.parametrize("name", SCENARIOS)
def test_every_node_replays_bit_exact_and_the_record_is_the_in_process_one(name: str) -> None:
    with BagReader(BAGS_DIR / name) as reader:
        nodes = sorted(replayable_nodes(scenario_of_bag(reader)))
        assert nodes == ["allocator", "controller", "guidance", "plant"]
        results = [replay_node(reader, node) for node in nodes]
    failed = [r.summary() for r in results if not r.ok]
    assert not failed, "\n".join(failed)
    for r in results:                    # the diagnostics too: the plant's variant flag from step 0
        assert r.compared.get("/diagnostics", 0) >= 1 and sum(r.compared.values()) > 100, r.summary()
    bag, memory = record_from_bag(BAGS_DIR / name), run_scenario(name, duration=0.2)
    assert sorted(bag.topics) == sorted(memory.topics)
    for topic, series in memory.topics.items():
        assert bag.topics[topic].stamps == series.stamps, topic
        assert bag.topics[topic].values == series.values, topic


@pytest.mark.parametrize("name", sorted(GAINS))
def test_one_percent_gain_change_is_caught(name: str) -> None:
    gain = GAINS[name]
    value = load_scenario(name).parameters("controller")[gain]
    changed = [1.01 * x for x in value]
    result = replay_node(BAGS_DIR / name, "controller", params={gain: changed})
    assert not result.ok, f"{name}: a 1 % change of {gain} replayed bit-exact"
    # one of the controller's outputs: where tanh(s / phi) is saturated at step 0 (e_dot = 0 there, so Kp then
    # enters only through s) a Kp change shows in the surface before the force
    assert result.first is not None and result.first.topic in ("/generalized_force/command", "/controller/surface")
    assert replay_node(BAGS_DIR / name, "controller", params={gain: list(value)}).ok


def test_one_percent_thrust_limit_change_is_caught() -> None:
    """The set point starts at the thrust limit: the allocator's limit is in the recorded efforts."""
    result = replay_node(BAGS_DIR / "uvms_setpoint", "allocator", params={"max_thrust": 505.0})
    assert not result.ok and result.first is not None and result.first.topic == "/actuators/command"
