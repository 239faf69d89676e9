"""Seed 001 golden bags (bags/target_tracking*): a 1 % change of a gain of the controller, the guidance or the
target is caught by node replay; the evaluation and the report read the bags through the vehicle's hooks."""

from __future__ import annotations

from pathlib import Path

import pytest

from marine_tools.evaluate import evaluate_record
from marine_tools.record import record_from_bag
from marine_tools.replay import replay_node
from marine_vehicles.target5.report import report

pytestmark = pytest.mark.ros

BAG = Path(__file__).resolve().parents[3] / "bags" / "target_tracking"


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


def test_the_evaluation_reads_a_target5_bag_beside_table_2():
    result = evaluate_record(record_from_bag(BAG), window=(0.0, 1e9))
    assert set(result.channels) == {"delta-delta~", "beta_deg", "alpha_deg", "Z_e"}
    assert result.evaluation.paper_label == "seed 001 Table 2, PNTSMC"
    assert result.evaluation.actuators["funnel_violation_samples"] == 0.0
    assert result.evaluation.actuators["thrust_peak_X"] == pytest.approx(6000.0)


def test_the_report_reads_the_bag(tmp_path):
    text = report({"PNTSMC": record_from_bag(BAG)}, out=tmp_path)
    assert "PNTSMC 2.0 s" in text and "Table 2" in text and "funnel violations (0, 0, 0, 0)" in text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["target5_pntsmc_chase.png", "target5_pntsmc_depth.png",
                                                         "target5_pntsmc_errors.png", "target5_pntsmc_thrust.png"]
