"""The arm's campaign hooks (marine_vehicles/arm6/README.md, "Off the paper's script"): the pass criteria and the
feasibility check of marine_vehicles.arm6.evaluation, on short in-process runs, and the shipped campaign
feasible-draw rates (campaigns/results/arm6_off_script_200draws_feasible.txt) are those of their rows."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from marine_tools.campaign.results import read_rows
from marine_tools.campaign.spec import load_campaign
from marine_tools.runner import run_scenario
from marine_vehicles.arm6.evaluation import campaign_metrics, worst_torque_variation
from marine_vehicles.arm6.report import feasible_summary
from marine_vehicles.arm6.vehicle import CAMPAIGN_METRICS, VEHICLE

CAMPAIGNS = Path(__file__).resolve().parents[3] / "campaigns"
RESULTS = CAMPAIGNS / "results"
#: campaign file -> the stem of its shipped rows and summary
SHIPPED = {"arm6_off_script": "arm6_off_script_200draws",
           "arm6_off_script_baselines": "arm6_off_script_baselines_200draws"}


def test_worst_torque_variation_finds_a_burst_the_run_average_hides():
    t = np.arange(3001) * 1e-3
    torque = np.zeros((3001, 6))
    torque[2000:2500:2, 5] = 1.5                     # 250 pulses of 1.5 N m inside one second
    worst = worst_torque_variation(t, torque, np.full(6, 15.0))
    np.testing.assert_allclose(worst, [0, 0, 0, 0, 0, 2 * 250 * 1.5 / 15.0])
    np.testing.assert_allclose(worst_torque_variation(t[:500], torque[:500], np.full(6, 15.0)), 0.0)


def test_campaign_metrics_pass_the_paper_helix_and_flag_an_unreachable_one():
    assert VEHICLE.campaign_metric_names == CAMPAIGN_METRICS
    paper = campaign_metrics(run_scenario("arm6_ee_track", duration=0.8), None)   # the last 0.5 s past e(0)
    assert list(paper) == list(CAMPAIGN_METRICS)
    assert paper["feasible"] == 1.0 and paper["passed"] == 1.0 and paper["funnel_violations"] == 0.0
    far = campaign_metrics(run_scenario("arm6_ee_track", duration=0.2,
                                        overrides={"guidance": {"helix.centre": [2.5, 0.0, 0.0]}}), None)
    assert far["ik_residual"] > 1.0 and far["feasible"] == 0.0


def test_shipped_feasible_rates_are_those_of_the_shipped_rows():
    """The feasible-draw rates (campaigns/results/arm6_off_script_200draws_feasible.txt) of both campaigns' rows;
    the summaries and the first runs are checked with every campaign's, tests/test_campaign_results.py."""
    every, methods = [], []
    for name, stem in SHIPPED.items():
        spec = load_campaign(CAMPAIGNS / f"{name}.yaml")
        every += read_rows(RESULTS / f"{stem}_results.csv")
        methods += list(spec.methods)
    feasible = (RESULTS / "arm6_off_script_200draws_feasible.txt").read_text().split("\n", 1)[1]
    assert feasible_summary(every, methods).strip() == feasible.strip()
