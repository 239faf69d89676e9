"""The UVMS's tool hooks on records: ``evaluate`` (``marine eval``) from a golden bag and from memory, and
``report`` (``marine report uvms``): the paper's gain tables beside ours, the results table, the plots."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from marine_msgs_py.registry import get_vehicle, resolve
from marine_tools.evaluate import evaluate_record, format_result
from marine_tools.golden import BAGS_DIR
from marine_tools.record import record_from_bag
from marine_tools.runner import run_scenario
from marine_vehicles.uvms.evaluation import CHANNELS, PAPER_GAINS, run_of


def test_evaluate_reads_only_the_record() -> None:
    bag, memory = record_from_bag(BAGS_DIR / "uvms_track_smc"), run_scenario("uvms_track_smc", duration=0.2)
    results = [evaluate_record(r) for r in (bag, memory)]
    for result in results:
        part = result.evaluation
        assert list(part.errors) == list(CHANNELS) and part.case == "5.3 trajectory tracking" and part.paper == {}
        assert [f.name for f in part.figures] == ["coordinates", "efforts", "surfaces"]
        assert "cost_J" in part.actuators and "settling_theta0" in part.actuators
        assert "uvms_track_smc" in format_result(result)
    a, b = (r.evaluation for r in results)
    assert a.actuators.keys() == b.actuators.keys()
    assert all(a.actuators[k] == b.actuators[k] or (np.isnan(a.actuators[k]) and np.isnan(b.actuators[k]))
               for k in a.actuators)
    for ch in CHANNELS:
        np.testing.assert_array_equal(a.errors[ch], b.errors[ch])
    run = run_of(memory)
    np.testing.assert_array_equal(a.errors["x"], run.reference[:, 0] - run.position[:, 0])   # e = q_d - q


def test_report_puts_the_gain_tables_beside_ours(tmp_path: Path) -> None:
    vehicle = get_vehicle("uvms")
    records = {column: record_from_bag(BAGS_DIR / scenario) for column, scenario in vehicle.paper_runs.items()}
    text = resolve(vehicle.report)(records, out=tmp_path)
    for table in PAPER_GAINS:
        assert f"{table} (" in text
    assert "| MS-ISMC, set point (uvms_setpoint, 0.2 s) | msismc |" in text
    assert "  kp      paper      1e-05   0.006001" in text and "| ours      6.604      197.2" in text
    written = sorted(p.name for p in tmp_path.glob("*.png"))
    assert len(written) == 3 * len(records) and "uvms_setpoint_coordinates.png" in written


@pytest.mark.parametrize("name", sorted(get_vehicle("uvms").paper_runs.values()))
def test_paper_runs_are_shipped_scenarios_with_golden_bags(name: str) -> None:
    assert (BAGS_DIR / name / "metadata.yaml").is_file()
