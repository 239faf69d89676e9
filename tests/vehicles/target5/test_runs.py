"""Seed 001 closed loop in process (``marine_tools.runner``) and its evaluation and report.

Horizons are shortened to keep the suite fast (30 s of the paper's 60 s: x_e is within 10 % of the
safe distance 0.102 m after about 27 s for PNTSMC/PTSMC, after about 40 s for TSMC); the 60 s figures
are the README's (marine_vehicles/target5/README.md, "Results").
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from marine_msgs_py.errors import ParameterError
from marine_tools.record import RunRecord
from marine_tools.runner import run_scenario
from marine_tools.scenario import find_scenario, load_scenario
from marine_vehicles.target5.evaluation import (
    TABLE2,
    campaign_metrics,
    model_uncertainty,
    ratio_table,
    rbf_estimate,
    tracking_metrics,
    unfolded_attitude,
)
from marine_vehicles.target5.report import format_tables, report

SCENARIOS = {"PNTSMC": "target_tracking", "PTSMC": "target_tracking_ptsmc", "TSMC": "target_tracking_tsmc"}
HORIZON = 30.0


def t_of(record: RunRecord, topic: str = "odom") -> np.ndarray:
    return record.stamps(topic) * 1e-9


def errors_of(record: RunRecord) -> np.ndarray:
    """(n, 7) delta beta alpha Z_e x_e y_e z_e."""
    return np.array([values for values, _ in record.values("target_tracking/errors")])


def funnel_of(record: RunRecord) -> tuple[np.ndarray, np.ndarray]:
    values = record.values("target_tracking/funnel")
    return np.array([f[0] for f in values]), np.array([f[1] for f in values])


def target_of(record: RunRecord) -> np.ndarray:
    return np.array([position for position, _ in record.values("target/odom")])


@pytest.fixture(scope="module")
def runs():
    return {m: run_scenario(name, duration=HORIZON) for m, name in SCENARIOS.items()}


@pytest.fixture(scope="module")
def metrics(runs):
    return {m: tracking_metrics(r) for m, r in runs.items()}


def test_every_method_tracks_the_target(runs, metrics):
    for method, r in runs.items():
        m = metrics[method]
        state = r.array("odom")
        assert np.all(np.isfinite(state)), method
        assert abs(m.final_errors[0]) < 0.05, (method, m.final_errors)        # delta - delta~ (m)
        assert abs(m.final_errors[1]) < 0.5 and abs(m.final_errors[2]) < 1.0, (method, m.final_errors)   # deg
        assert abs(m.final_errors[3]) < 0.005, (method, m.final_errors)       # Z_e (m)
        assert all(c < (18.0 if method != "TSMC" else HORIZON) for c in m.convergence), (method, m.convergence)
        # the vehicle really follows the circle: 30 s is 1.5 laps of radius 5 m
        assert np.linalg.norm(state[-1, 0:3] - target_of(r)[-1]) < 0.2


def test_prescribed_performance_keeps_every_error_in_its_funnel(runs, metrics):
    for method in ("PNTSMC", "PTSMC"):
        assert metrics[method].funnel_violations == (0, 0, 0, 0), method
        r = runs[method]
        lower, upper = funnel_of(r)
        errors = errors_of(r)
        assert np.all((errors[:, 0:4] > lower) & (errors[:, 0:4] < upper))
    # raw errors are not constrained: TSMC's alpha leaves its funnel (the ranking's cause, README.md)
    assert metrics["TSMC"].funnel_violations[2] > 100


def test_final_x_e_approaches_the_safe_distance(metrics):
    for method in ("PNTSMC", "PTSMC"):
        assert metrics[method].final_x_e == pytest.approx(0.102, rel=0.10), method
    assert 0.102 < metrics["TSMC"].final_x_e < 0.16      # still converging at 30 s (within 10 % after ~40 s)


def test_ranking_against_table_2(metrics):
    """PNTSMC beats TSMC on delta and alpha as in Table 2 (ratios > 1.3, the paper's 3.2 and 2.0);
    PNTSMC and PTSMC agree to 3 digits (the RBF barely acts, README.md)."""
    rows = {name: (ours, paper) for name, ours, paper in ratio_table(metrics)}
    ours, paper = rows["TSMC"]
    assert ours[0] > 1.3 and ours[2] > 1.3
    assert paper[0] == pytest.approx(0.6008 / 0.1870)
    ours_p, _ = rows["PTSMC"]
    assert all(abs(x - 1.0) < 0.01 for x in ours_p)
    assert "Table 2" in format_tables(metrics)
    assert set(TABLE2) == set(SCENARIOS)


def test_pitch_is_reported_and_warned(metrics):
    assert metrics["PNTSMC"].pitch_warning and 60.0 < metrics["PNTSMC"].peak_pitch_deg < 80.0
    assert 2.0 < metrics["PNTSMC"].peak_pitch_time < 6.0
    assert not metrics["TSMC"].pitch_warning
    assert "WARNING" in format_tables({"PNTSMC": metrics["PNTSMC"]})


def test_thrust_saturates_only_at_start_up(runs, metrics):
    r = runs["PNTSMC"]
    command = r.array("wrench/command")
    late = t_of(r, "wrench/command") > 5.0
    assert np.max(np.abs(command[late])) < 6000.0
    assert max(metrics["PNTSMC"].peak_thrust) == pytest.approx(6000.0)
    assert np.all(np.abs(r.array("wrench/applied")) <= 6000.0)


def test_the_rbf_barely_acts(runs):
    """PNTSMC and PTSMC agree because the RBF estimate stays far below the Delta of eq. (47) it should learn
    (README.md, "Ranking"); the estimate, on no topic, is recomputed from the record by the law itself."""
    t, estimate = rbf_estimate(runs["PNTSMC"])
    tu, delta = model_uncertainty(runs["PNTSMC"])
    assert np.array_equal(t, tu) and estimate.shape == (len(t), 4)
    late = t > 20.0
    assert abs(np.mean(estimate[late, 0])) < 0.1 * np.mean(delta[late, 0])      # surge: under 10 % of Delta_u
    _, none = rbf_estimate(runs["PTSMC"])
    assert not none.any()


def test_report_writes_the_tables_and_plots(runs, tmp_path):
    """The vehicle's report hook (what the report command runs): Table 2 beside ours, then the figures."""
    text = report({"PNTSMC": runs["PNTSMC"]}, out=tmp_path)
    assert "Table 2" in text and "final x_e" in text and "funnel violations (0, 0, 0, 0)" in text
    paths = sorted(tmp_path.iterdir())
    assert [p.name for p in paths] == ["target5_pntsmc_chase.png", "target5_pntsmc_depth.png",
                                       "target5_pntsmc_errors.png", "target5_pntsmc_thrust.png"]
    assert all(p.stat().st_size > 10_000 for p in paths)


def test_control_period_0_02_loses_tracking():
    """The reconstruction predicted it (README.md); measured without the sampled-gain limit: T_w, T_q, T_r go
    bang-bang at +-6000 from the start and alpha stalls near -15 deg; its funnel, which it left at 9.3 s before
    the vehicle tumbled, is widened instead (x2.0 from 1.4 s, README.md "Off the paper's script").  With the
    limit (the default) the yaw no longer chatters: no command at its limit after 2 s, nothing widened."""
    with pytest.raises(ParameterError, match="control_period <= 0.01"):
        run_scenario("target_tracking", duration=1.0, overrides={"plant": {"control_period": 0.02}})
    long_period = {"control_period": 0.02, "allow_long_control_period": True}
    limited = run_scenario("target_tracking", duration=12.0, overrides={"plant": long_period})
    command_limited = limited.array("wrench/command")
    assert np.mean(np.abs(command_limited[t_of(limited, "wrench/command") > 2.0]) >= 6000.0) == 0.0
    assert tracking_metrics(limited).funnel_violations == (0, 0, 0, 0)
    assert campaign_metrics(limited, None)["peak_widening"] == 1.0
    r = run_scenario("target_tracking", duration=12.0,
                     overrides={"plant": long_period, "controller": {"sampled_gain.enabled": False}})
    ok = run_scenario("target_tracking", duration=12.0)
    m, m_ok = tracking_metrics(r), tracking_metrics(ok)
    command, command_ok = r.array("wrench/command"), ok.array("wrench/command")
    t, t_ok = t_of(r, "wrench/command"), t_of(ok, "wrench/command")
    assert np.mean(np.abs(command[t > 2.0, 3]) >= 6000.0) > 0.5           # N at its limit most of the time
    assert np.mean(np.abs(command_ok[t_ok > 2.0, 3]) >= 6000.0) < 0.05
    assert m.funnel_violations == (0, 0, 0, 0) and m_ok.funnel_violations == (0, 0, 0, 0)
    widened, widened_ok = (campaign_metrics(x, None)["peak_widening"] for x in (r, ok))
    assert widened > 1.5 and widened_ok == 1.0
    alpha_10, alpha_10_ok = (abs(math.degrees(errors_of(x)[t_of(x, "target_tracking/errors") >= 10.0][0, 2]))
                             for x in (r, ok))
    assert alpha_10 > 10.0 and alpha_10 > 2.0 * alpha_10_ok        # measured 14.9 vs 5.1 deg


def test_unseen_initial_offset_tracks_with_the_shipped_gains():
    """Not in the paper: the vehicle starts 1.1 m behind the target, heading 69 deg, 5 cm below."""
    r = run_scenario("target_tracking", duration=20.0,
                     overrides={"plant": {"initial_state": [1.6, 1.0, 99.95, 0.0, 1.2, 0.0, 0.0, 0.0, 0.0, 0.0]}})
    m = tracking_metrics(r)
    assert m.funnel_violations == (0, 0, 0, 0)
    assert abs(m.final_errors[0]) < 0.05 and abs(m.final_errors[2]) < 0.5 and abs(m.final_errors[3]) < 0.005
    assert m.peak_pitch_deg < 30.0


def test_unseen_straight_target_is_held_by_the_pitch_envelope():
    """Not in the paper: a straight-line target (1.12 m/s heading 27 deg) from the paper's start.  The shipped
    gains turn the vehicle and the pitch, which ran past 90 deg within 3 s before the envelope, is held at the
    paper scenario's envelope of 75 deg (measured 75.5 deg at 2.3 s); no error leaves its funnel."""
    r = run_scenario("target_tracking", duration=4.0,
                     overrides={"target": {"target.radius": 0.0, "target.centre": [2.0, 2.0, 100.0],
                                           "target.drift": [1.0, 0.5, -0.05]}})
    m = tracking_metrics(r)
    assert 70.0 < m.peak_pitch_deg < 77.0 and 1.5 < m.peak_pitch_time < 3.0
    assert m.funnel_violations == (0, 0, 0, 0)


def test_a_pitch_past_90_deg_is_unfolded_from_odom():
    """odom carries the attitude as a quaternion (roll 0, |theta| <= 90 deg read back): the evaluation
    continues theta through 90 and 180 deg, so a tumbling vehicle's peak pitch is its true one."""
    from marine_msgs_py.conversions import state5_as_read

    theta = np.linspace(0.0, 7.0, 701)                       # 0 .. 401 deg, 10 ms apart at 1 rad/s
    raw = np.zeros((theta.size, 10))
    raw[:, 3], raw[:, 4] = theta, 0.3 + 0.05 * theta
    read = np.array([state5_as_read(x) for x in raw])
    assert np.max(np.abs(read[:, 3])) <= 0.5 * math.pi + 1e-12
    unfolded = unfolded_attitude(read)
    np.testing.assert_allclose(unfolded[:, 3], theta, atol=1e-12)
    np.testing.assert_allclose(np.cos(unfolded[:, 4] - raw[:, 4]), 1.0, atol=1e-12)
    assert np.array_equal(unfolded_attitude(read[:100]), read[:100])     # below 90 deg: unchanged


def without_target_node(tmp_path, **guidance):
    """target_tracking without its target node (nothing publishes target/odom), as a scenario file."""
    import yaml

    data = yaml.safe_load(find_scenario("target_tracking").read_text())
    meta = data["scenario"]["ros__parameters"]
    meta["executables"] = [e for e in meta["executables"] if e != "guidance_node/target5_target"]
    del data["target"]
    data["guidance"]["ros__parameters"]["target"].update(guidance)
    path = tmp_path / "target_tracking_no_target.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_a_scenario_without_a_target_node_runs_in_zero_thrust(tmp_path):
    """In process, a soft input nobody writes gets no samples: the guidance publishes the zero-thrust status
    and the controller a zero wrench (the lock-step nodes do the same after one grace)."""
    r = run_scenario(load_scenario(without_target_node(tmp_path)), duration=0.2)
    assert {status for *_, status in r.values("target_tracking/transformed")} == {2}
    assert all(w == (0.0, 0.0, 0.0, 0.0) for w in r.values("wrench/command"))
    assert not r.has("target/odom") and len(r.stamps("wrench/command")) == 21


def _edited(tmp_path, name: str, old: str, new: str):
    text = find_scenario(name).read_text()
    assert old in text
    path = tmp_path / f"{name}.yaml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize(("name", "old", "new", "match"), [
    ("target_tracking_tsmc", "error_transform: none", "error_transform: prescribed", "do not match"),
    ("target_tracking", "    funnel:", "    funel:\n      rate: [1.0, 1.0, 1.0, 1.0]\n    funnel:",
     "unknown parameters"),
    ("target_tracking", "method: pntsmc", "method: lqr", "method in"),
    ("target_tracking", "vehicle: target5", "vehicle: rov5", "has no node"),
])
def test_bad_scenarios_are_refused(tmp_path, name, old, new, match):
    with pytest.raises(ParameterError, match=match):
        load_scenario(_edited(tmp_path, name, old, new))


def test_invalid_gains_in_a_scenario_are_refused_with_the_papers_rule(tmp_path):
    path = _edited(tmp_path, "target_tracking", "p: [5.0, 5.0, 5.0, 5.0]", "p: [7.0, 5.0, 5.0, 5.0]")
    with pytest.raises(ParameterError, match="1 < p/q < 2"):
        run_scenario(load_scenario(path), duration=0.1)
