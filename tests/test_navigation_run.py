"""Control on estimated state (docs/NAVIGATION.md): the sensors and estimator nodes in a run, in process and in
lock-step, the schedule rules across their sections, and a DVL without bottom lock."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.sensor_channels import DVL, ODOMETRY_FILTERED, POSITION_FIX
from marine_tools.evaluate import evaluate_record
from marine_tools.record import RunRecord, record_from_bag
from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario

SCENARIO = "xauv_case2_estimated"


@pytest.fixture(scope="module")
def estimated() -> RunRecord:
    return run_scenario(SCENARIO, duration=30.0)


def test_the_estimate_tracks_the_truth_within_what_the_sensors_allow(estimated: RunRecord) -> None:
    """30 s of seed 002 Case 2 flown on the EKF's estimate: the horizontal error is set by the USBL fixes (1 m
    per axis, every 5 s), depth by the pressure sensor (20 Pa, 2 mm), heading by the AHRS (1 deg per sample)."""
    nav = evaluate_record(estimated).navigation
    assert 0.05 < nav["position_rms_m"] < 1.0
    assert nav["depth_rms_m"] < 0.01
    assert nav["heading_rms_deg"] < 0.5 and nav["pitch_rms_deg"] < 0.5
    assert nav["velocity_rms_m_s"] < 0.03


def test_the_sensor_topics_follow_their_grids(estimated: RunRecord) -> None:
    """IMU every step, DVL every 0.2 s, the fix every 5 s recorded at its measurement time (released 1 s later)."""
    steps = estimated.topics["imu"].stamps
    assert np.all(np.diff(steps) == 20_000_000)
    assert estimated.topics[DVL].stamps == list(range(0, steps[-1] + 1, 200_000_000))
    fixes = estimated.topics[POSITION_FIX]
    assert fixes.stamps == [0, 5_000_000_000, 10_000_000_000, 15_000_000_000, 20_000_000_000, 25_000_000_000]
    assert [v[0] for v in fixes.values] == fixes.stamps
    assert estimated.topics[ODOMETRY_FILTERED].stamps == steps


def test_a_dvl_without_bottom_lock_publishes_invalid_samples_the_estimator_skips() -> None:
    """Seabed 5 m above the vehicle: every DVL grid time is published (so a lock-step estimator never waits in
    vain) and marked invalid; the estimate drifts on the IMU and fixes alone, and no update is refused."""
    record = run_scenario(SCENARIO, duration=2.0, overrides={"sensors": {"sensors": {"dvl": {"seabed_depth": 5.0}}}})
    dvl = record.topics[DVL]
    assert dvl.stamps == list(range(0, 2_000_000_001, 200_000_000)) and not any(v[1] for v in dvl.values)
    assert evaluate_record(record).navigation["velocity_rms_m_s"] > 0.0


@pytest.mark.parametrize(("section", "values", "rule"), [
    ("sensors", {"sensors": {"imu": {"rate": 25.0}}}, "sensors.imu.rate"),
    ("sensors", {"sensors": {"dvl": {"rate": 3.0}}}, "sensors.dvl.rate"),
    ("sensors", {"sensors": {"fix": {"latency": 0.99}}}, "sensors.fix.latency"),
    ("estimator", {"sensors": {"pressure": {"rate": 5.0}}}, "estimator sensors.pressure.rate"),
])
def test_the_schedule_rules_across_sections(section: str, values: dict, rule: str) -> None:
    with pytest.raises(ParameterError, match=rule):
        load_scenario(SCENARIO).with_overrides({section: values})


@pytest.mark.ros
def test_the_lockstep_run_on_estimated_state_equals_the_in_process_run(tmp_path: Path) -> None:
    """The soft inputs on a schedule keep the lock-step run deterministic: its bag equals the in-process record
    on every topic, the late position fix included."""
    from marine_tools.launcher import run_scenario as launch

    scenario = load_scenario(SCENARIO)
    result = launch(scenario, bag_dir=tmp_path / "bag", overrides={"plant": {"duration": 1.2}}, progress=False)
    assert result.returncode == 0, result.explain()
    bag, memory = record_from_bag(tmp_path / "bag"), run_scenario(scenario, duration=1.2)
    final = memory.final_ns
    a, b = bag.until(final, keep={memory.primary_topic}), memory.until(final, keep={memory.primary_topic})
    assert sorted(a.topics) == sorted(b.topics) and POSITION_FIX in b.topics
    for topic in b.topics:
        assert a.topics[topic].stamps == b.topics[topic].stamps, topic
        assert a.topics[topic].values == b.topics[topic].values, topic


def test_the_readme_row_of_seed_002_on_estimated_state() -> None:
    """README, "Control on estimated state": the whole Case 2 on the estimate, its paper metric on the truth and
    the estimate's errors, as the table gives them (rounded as there)."""
    result = evaluate_record(run_scenario(SCENARIO))
    mae = [result.channels[c].mae for c in ("x_e", "y_e", "z_e")]
    assert [round(float(m), 3) for m in mae[:2]] == [0.174, 0.114] and round(float(mae[2]), 4) == 0.0082
    nav = result.navigation
    assert round(nav["position_rms_m"], 2) == 0.28 and round(nav["heading_rms_deg"], 2) == 0.05


def test_the_readme_row_of_seed_001_on_estimated_state() -> None:
    """The third row: seed 001's law on the estimate runs its 60 s with the pitch held by its envelope
    (marine_vehicles/target5/README.md), its paper metric and the estimate's errors as the table gives them."""
    result = evaluate_record(run_scenario("target_tracking_estimated"))
    pitch = np.asarray(result.record.series("odom").values)[:, 3]
    assert result.record.final_ns == 60_000_000_000 and np.degrees(np.abs(pitch)).max() < 76.0
    rmse = [result.channels[c].rmse for c in result.channels]
    assert round(float(rmse[0]), 3) == 0.371 and round(float(rmse[2]), 1) == 19.4
    nav = result.navigation
    assert round(nav["position_rms_m"], 2) == 0.43 and round(nav["heading_rms_deg"], 2) == 0.06
