"""Golden bags of the UVMS (bags/uvms_*): a 1 % change of a gain of either law, or of the allocator's
thrust limit, shows up as a replay divergence (the bit-exact replay of every node is
tests/test_golden_bags.py)."""

from __future__ import annotations

import pytest

from marine_tools.golden import BAGS_DIR
from marine_tools.replay import replay_node
from marine_tools.scenario import load_scenario

pytestmark = pytest.mark.ros

GAINS = {"uvms_setpoint": "msismc.kp", "uvms_track": "msismc.rho", "uvms_setpoint_smc": "smc.lambda",
         "uvms_track_smc": "smc.k"}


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
