"""Golden bags of the arm (bags/arm6_*): a 1 % gain change of each law shows up as a replay divergence of the
controller, the funnel counted from the bag is never left, and the one evaluation reads an arm bag by the
vehicle the bag names (the bit-exact replay of every node is tests/test_golden_bags.py)."""

from __future__ import annotations

import numpy as np
import pytest

from marine_bags import BagReader
from marine_tools.evaluate import evaluate_bag, format_result
from marine_tools.golden import BAGS_DIR
from marine_tools.record import record_from_bag
from marine_tools.replay import replay_node
from marine_vehicles.arm6.description import ARM6_JOINTS
from marine_vehicles.arm6.evaluation import arm_metrics, run_of

pytestmark = pytest.mark.ros

GAINS = {"arm6_step": ("ftppsmc.reaching.k1", 6.0), "arm6_step_nftsmc": ("nftsmc.c1", [20.0] * 6),
         "arm6_step_aftsmc": ("aftsmc.c", [10.0] * 6)}


@pytest.mark.parametrize("name", sorted(GAINS))
def test_one_percent_gain_change_is_caught(name):
    gain, value = GAINS[name]
    changed = [1.01 * x for x in value] if isinstance(value, list) else 1.01 * value
    result = replay_node(BAGS_DIR / name, "controller", params={gain: changed})
    assert not result.ok, f"{name}: a 1 % change of {gain} replayed bit-exact"
    assert replay_node(BAGS_DIR / name, "controller", params={gain: value}).ok


@pytest.mark.parametrize("name", ["arm6_step", "arm6_ee_track"])
def test_ftppsmc_golden_bag_stays_in_its_funnel(name):
    metrics = arm_metrics(run_of(record_from_bag(BAGS_DIR / name)))
    assert metrics.method == "ftppsmc_is"
    assert int(np.sum(metrics.funnel_violations)) == 0
    assert metrics.nan_commands == 0
    assert np.all(metrics.peak_torque_ratio <= 1.0)


@pytest.mark.parametrize("name", ["arm6_step_aftsmc", "arm6_ee_track"])
def test_the_evaluation_reads_arm6_bags_by_the_vehicle_they_name(name):
    """``evaluate_bag`` picks the arm from the bag's ``marine.vehicle`` (nothing given) and reports the joint
    errors and the arm's figures, the same as computed from the bag's record directly."""
    with BagReader(BAGS_DIR / name) as bag:
        assert bag.custom_data["marine.vehicle"] == "arm6"
    result = evaluate_bag(BAGS_DIR / name)
    assert list(result.channels) == list(ARM6_JOINTS)
    metrics = arm_metrics(run_of(record_from_bag(BAGS_DIR / name)))
    act = result.evaluation.actuators
    np.testing.assert_array_equal([act[f"steady_error_{j}"] for j in ARM6_JOINTS], metrics.steady_error)
    assert act["torque_tv"] == metrics.torque_variation
    printed = format_result(result)
    assert f"torque_tv {metrics.torque_variation:.4g}" in printed
    assert result.evaluation.case == ("joint step" if "step" in name else "end-effector tracking")
