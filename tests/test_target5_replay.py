"""Seed 001 golden bags (bags/target_tracking*): a 1 % change of a gain of the controller, the guidance
or the target is caught by node replay; marine-eval reads the bags through the registry entry."""

from __future__ import annotations

import pytest

from marine_tools.eval_cli import evaluate_bag
from marine_tools.golden import BAGS_DIR
from marine_tools.replay import replay_node

pytestmark = pytest.mark.ros

BAG = BAGS_DIR / "target_tracking"


@pytest.mark.parametrize(("node", "params"), [
    ("controller", {"smc.c": [1.01, 10.0, 10.0, 10.0]}),
    ("controller", {"rbf.gamma": [0.7, 0.01, 0.808, 0.08]}),
    ("guidance", {"funnel.rate": [0.2, 0.202, 0.2, 0.2]}),
    ("target", {"target.radius": 5.05}),
])
def test_a_one_percent_change_is_caught(node, params):
    assert replay_node(BAG, node).ok
    changed = replay_node(BAG, node, params=params)
    assert not changed.ok
    assert changed.first is not None and changed.mismatched > 0


def test_marine_eval_reads_a_target5_bag_beside_table_2():
    result = evaluate_bag(BAG, window=(0.0, 1e9))
    assert set(result.channels) == {"delta-delta~", "beta_deg", "alpha_deg", "Z_e"}
    assert result.actuators["funnel_violation_samples"] == 0.0
    assert result.actuators["thrust_peak_X"] == pytest.approx(6000.0)


def test_report_command_reads_the_bag(capsys, tmp_path):
    from marine_tools.target5_evaluation import main

    assert main([str(BAG), "--plots", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "PNTSMC (2.0 s)" in out and "Table 2" in out and "funnel violations (0, 0, 0, 0)" in out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["pntsmc_chase.png", "pntsmc_errors.png", "pntsmc_thrust.png"]
