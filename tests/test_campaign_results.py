"""The shipped campaign results (campaigns/results/) are what the shipped campaigns and today's code give.

The README and docs/CAMPAIGNS.md quote the summaries of the shipped campaigns, every campaign of campaigns/:
each summary must be what :func:`~marine_tools.campaign.report.format_summary` makes of the shipped
result rows, and the first run of each campaign, simulated again in process, must give its row's
metrics (the CSV keeps every float's repr): exactly, but to rtol 1e-12 for rov5_model_error (see
:data:`RTOL`), so a change of a law, a model or a metric that would make the quoted figures stale
fails here.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from marine_tools.campaign import runners
from marine_tools.campaign.report import format_summary
from marine_tools.campaign.results import read_rows
from marine_tools.campaign.spec import load_campaign, plan_runs

CAMPAIGNS = Path(__file__).resolve().parents[1] / "campaigns"
RESULTS = CAMPAIGNS / "results"

#: campaign file -> (its shipped result rows, its shipped summary): every campaign of campaigns/
SHIPPED_RESULTS = {
    "arm6_off_script": ("arm6_off_script_200draws_results.csv", "arm6_off_script_200draws_summary.txt"),
    "arm6_off_script_baselines": ("arm6_off_script_baselines_200draws_results.csv",
                                  "arm6_off_script_baselines_200draws_summary.txt"),
    "bluerov2_station": ("bluerov2_station_40draws_results.csv", "bluerov2_station_40draws_summary.txt"),
    "rov5_model_error": ("rov5_model_error_200pi_results.csv", "rov5_model_error_200pi_summary.txt"),
    "rov5_off_script": ("rov5_off_script_200draws_results.csv", "rov5_off_script_200draws_summary.txt"),
    "rov5_off_script_saturated": ("rov5_off_script_saturated_200draws_results.csv",
                                  "rov5_off_script_saturated_200draws_summary.txt"),
    "target5_off_script": ("target5_off_script_200draws_results.csv", "target5_off_script_200draws_summary.txt"),
    "uvms_off_script": ("uvms_off_script_200draws_results.csv", "uvms_off_script_200draws_summary.txt"),
    "xauv_case2_disturbance": ("xauv_case2_disturbance_200draws_results.csv",
                               "xauv_case2_disturbance_200draws_summary.txt"),
    "xauv_off_script": ("xauv_off_script_200draws_results.csv", "xauv_off_script_200draws_summary.txt"),
    "xauv_off_script_baselines": ("xauv_off_script_baselines_30draws_results.csv",
                                  "xauv_off_script_baselines_30draws_summary.txt"),
    "xauv_off_script_no_water_track": ("xauv_off_script_no_water_track_200draws_results.csv",
                                       "xauv_off_script_no_water_track_200draws_summary.txt"),
}

#: Relative tolerance of a re-run's metrics against its shipped row (absent: exact).  The rov5 rows were
#: computed by the old evaluation from the plant's internal state (eta itself, t = time_ns * 1e-9); the one
#: evaluation reads what a bag holds (odom, the attitude through its quaternion, t = stamp / 1e9), so
#: the first rov5 run reproduces its row to about 1e-15 relative, not bit for bit.  Re-computing the
#: shipped 800 runs of 200 pi s each takes hours, so the row stays and the comparison allows float
#: noise only: a 1 % change of a gain moves them by far more (bftsmc.k[0] 30 -> 30.3: rmse_x by 1.2e-5,
#: rmse_z by 1.2e-9 relative).  The xauv rows are still exact.
RTOL = {"rov5_model_error": 1e-12}


def test_every_shipped_campaign_has_its_results_here() -> None:
    assert sorted(path.stem for path in CAMPAIGNS.glob("*.yaml")) == sorted(SHIPPED_RESULTS)


@pytest.mark.parametrize("name", sorted(SHIPPED_RESULTS))
def test_shipped_summary_is_the_summary_of_the_shipped_rows(name: str) -> None:
    rows_file, summary_file = SHIPPED_RESULTS[name]
    spec = load_campaign(CAMPAIGNS / f"{name}.yaml")
    rows = read_rows(RESULTS / rows_file)
    assert len(rows) == spec.total_runs
    assert sorted(int(row["run"]) for row in rows) == list(range(spec.total_runs))
    summary = (RESULTS / summary_file).read_text().split("\n", 1)[1]   # after the comment line
    assert format_summary(rows, spec).strip() == summary.strip()


@pytest.mark.parametrize("name", sorted(SHIPPED_RESULTS))
def test_first_shipped_run_is_reproduced(name: str) -> None:
    rows_file, _ = SHIPPED_RESULTS[name]
    spec = load_campaign(CAMPAIGNS / f"{name}.yaml")
    run = plan_runs(spec, 1)[0]
    row = next(r for r in read_rows(RESULTS / rows_file) if int(r["run"]) == 0)
    assert (row["draw"], row["method"]) == (run.draw, run.method)
    assert {k: row[k] for k in run.variables} == run.variables
    metrics = runners.run_one(run)["metrics"]
    shipped = {k: row[k] for k in spec.metrics}
    if name in RTOL:
        assert list(metrics) == list(shipped)
        np.testing.assert_allclose(list(metrics.values()), list(shipped.values()), rtol=RTOL[name], atol=0.0)
    else:
        assert metrics == shipped
