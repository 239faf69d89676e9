"""Golden bags of the arm (bags/arm6_*): a 1 % gain change of each law shows up as a replay
divergence of the controller, and the funnel counted from the bag is never left (the bit-exact
replay of every node is tests/test_golden_bags.py)."""

from __future__ import annotations

import numpy as np
import pytest

from marine_tools.arm6_evaluation import evaluate_run, run_from_bag
from marine_tools.golden import BAGS_DIR
from marine_tools.replay import replay_node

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
    metrics = evaluate_run(run_from_bag(BAGS_DIR / name))
    assert metrics.method == "ftppsmc_is"
    assert int(np.sum(metrics.funnel_violations)) == 0
    assert metrics.nan_commands == 0
    assert np.all(metrics.peak_torque_ratio <= 1.0)


@pytest.mark.parametrize("name", ["arm6_step_aftsmc", "arm6_ee_track"])
def test_marine_eval_reads_arm6_bags_through_the_registry(name, capsys):
    """``marine-eval BAG`` picks the arm from the bag's ``marine.vehicle`` (no --vehicle given) and
    prints the figures ``python -m marine_tools.arm6_evaluation BAG`` prints."""
    from marine_bags import BagReader
    from marine_tools.arm6_evaluation import main as arm6_main
    from marine_tools.eval_cli import main as eval_main

    with BagReader(BAGS_DIR / name) as bag:
        assert bag.custom_data["marine.vehicle"] == "arm6"
    assert eval_main([str(BAGS_DIR / name)]) == 0
    printed = capsys.readouterr().out
    assert arm6_main([str(BAGS_DIR / name)]) == 0
    assert printed == capsys.readouterr().out
    metrics = evaluate_run(run_from_bag(BAGS_DIR / name))
    steady = next(line for line in printed.splitlines() if line.strip().startswith("steady error (mrad)"))
    np.testing.assert_allclose([float(x) for x in steady.split()[3:]], 1e3 * metrics.steady_error, rtol=1e-3)
    assert f"TV total per s {metrics.torque_variation:.4g}" in printed
