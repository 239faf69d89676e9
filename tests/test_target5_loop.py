"""Seed 001 closed loop in process (``marine_tools.target5_loop``) and its evaluation.

Horizons are shortened to keep the suite fast (30 s of the paper's 60 s: x_e is within 10 % of the
safe distance 0.102 m after about 27 s for PNTSMC/PTSMC, after about 40 s for TSMC); the 60 s figures
are the report's (docs/DEVIATIONS.md "Seed 001").
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from marine_msgs_py.errors import ParameterError
from marine_tools.scenario import find_scenario
from marine_tools.target5_evaluation import (
    PAPER_TABLE2,
    evaluate,
    format_report,
    plot_run,
    ratio_table,
    record_from_loop,
)
from marine_tools.target5_loop import load_scenario, run_loop

SCENARIOS = {"pntsmc": "target_tracking", "ptsmc": "target_tracking_ptsmc", "tsmc": "target_tracking_tsmc"}
HORIZON = 30.0


@pytest.fixture(scope="module")
def runs():
    return {m: run_loop(load_scenario(name), duration=HORIZON) for m, name in SCENARIOS.items()}


@pytest.fixture(scope="module")
def metrics(runs):
    return {m: evaluate(record_from_loop(r)) for m, r in runs.items()}


def test_every_method_tracks_the_target(runs, metrics):
    for method, r in runs.items():
        m = metrics[method]
        assert np.all(np.isfinite(r.state)), method
        assert abs(m.final_errors[0]) < 0.05, (method, m.final_errors)        # delta - delta~ (m)
        assert abs(m.final_errors[1]) < 0.5 and abs(m.final_errors[2]) < 1.0, (method, m.final_errors)   # deg
        assert abs(m.final_errors[3]) < 0.005, (method, m.final_errors)       # Z_e (m)
        assert all(c < (18.0 if method != "tsmc" else HORIZON) for c in m.convergence), (method, m.convergence)
        # the vehicle really follows the circle: 30 s is 1.5 laps of radius 5 m
        assert np.linalg.norm(r.state[-1, 0:3] - r.target[-1, 0:3]) < 0.2


def test_prescribed_performance_keeps_every_error_in_its_funnel(runs, metrics):
    for method in ("pntsmc", "ptsmc"):
        assert metrics[method].funnel_violations == (0, 0, 0, 0), method
        r = runs[method]
        assert np.all((r.errors[:, 0:4] > r.lower) & (r.errors[:, 0:4] < r.upper))
    # raw errors are not constrained: TSMC's alpha leaves its funnel (SPEC 8.3b, the ranking's cause)
    assert metrics["tsmc"].funnel_violations[2] > 100


def test_final_x_e_approaches_the_safe_distance(metrics):
    for method in ("pntsmc", "ptsmc"):
        assert metrics[method].final_x_e == pytest.approx(0.102, rel=0.10), method
    assert 0.102 < metrics["tsmc"].final_x_e < 0.16      # still converging at 30 s (within 10 % after ~40 s)


def test_ranking_against_table_2(metrics):
    """PNTSMC beats TSMC on delta and alpha as in Table 2 (ratios > 1.3, the paper's 3.2 and 2.0);
    PNTSMC and PTSMC agree to 3 digits (the RBF barely acts, SPEC 8.3b)."""
    rows = {name: (ours, paper) for name, ours, paper in ratio_table(metrics)}
    ours, paper = rows["tsmc"]
    assert ours[0] > 1.3 and ours[2] > 1.3
    assert paper[0] == pytest.approx(0.6008 / 0.1870)
    ours_p, _ = rows["ptsmc"]
    assert all(abs(x - 1.0) < 0.01 for x in ours_p)
    assert "Table 2" in format_report(list(metrics.values()))
    assert set(PAPER_TABLE2) == set(SCENARIOS)


def test_pitch_is_reported_and_warned(metrics):
    assert metrics["pntsmc"].pitch_warning and 60.0 < metrics["pntsmc"].peak_pitch_deg < 80.0
    assert 2.0 < metrics["pntsmc"].peak_pitch_time < 6.0
    assert not metrics["tsmc"].pitch_warning
    assert "WARNING" in format_report([metrics["pntsmc"]])


def test_thrust_saturates_only_at_start_up(runs, metrics):
    r = runs["pntsmc"]
    late = r.t > 5.0
    assert np.max(np.abs(r.command[late])) < 6000.0
    assert max(metrics["pntsmc"].peak_thrust) == pytest.approx(6000.0)
    assert np.all(np.abs(r.applied) <= 6000.0)


def test_plots_are_written(runs, tmp_path):
    paths = plot_run(record_from_loop(runs["pntsmc"]), tmp_path)
    assert [p.name for p in paths] == ["pntsmc_chase.png", "pntsmc_errors.png", "pntsmc_thrust.png"]
    assert all(p.stat().st_size > 10_000 for p in paths)


def test_control_period_0_02_loses_tracking():
    """SPEC 8.3b predicts it; measured: T_w, T_q, T_r go bang-bang at +-6000 from the start, alpha
    stalls near -15 deg and leaves its funnel at 11.2 s, after which the vehicle tumbles."""
    scenario = load_scenario("target_tracking")
    with pytest.raises(ParameterError, match="control_period <= 0.01"):
        run_loop(scenario, duration=1.0, overrides={"plant": {"control_period": 0.02}})
    r = run_loop(scenario, duration=12.0, overrides={"plant": {"control_period": 0.02}}, allow_long_period=True)
    ok = run_loop(scenario, duration=12.0)
    m, m_ok = evaluate(record_from_loop(r)), evaluate(record_from_loop(ok))
    late = r.t > 2.0
    assert np.mean(np.abs(r.command[late, 3]) >= 6000.0) > 0.5          # N at its limit most of the time
    assert np.mean(np.abs(ok.command[ok.t > 2.0, 3]) >= 6000.0) < 0.05
    assert m.funnel_violations[2] > 0 and m_ok.funnel_violations == (0, 0, 0, 0)
    alpha_10, alpha_10_ok = (abs(math.degrees(x.errors[x.t >= 10.0][0, 2])) for x in (r, ok))
    assert alpha_10 > 10.0 and alpha_10 > 2.0 * alpha_10_ok        # measured 14.4 vs 5.1 deg


def test_unseen_initial_offset_tracks_with_the_shipped_gains():
    """Not in the paper: the vehicle starts 1.1 m behind the target, heading 69 deg, 5 cm below."""
    r = run_loop(load_scenario("target_tracking"), duration=20.0,
                 overrides={"plant": {"initial_state": [1.6, 1.0, 99.95, 0.0, 1.2, 0.0, 0.0, 0.0, 0.0, 0.0]}})
    m = evaluate(record_from_loop(r))
    assert m.funnel_violations == (0, 0, 0, 0)
    assert abs(m.final_errors[0]) < 0.05 and abs(m.final_errors[2]) < 0.5 and abs(m.final_errors[3]) < 0.005
    assert m.peak_pitch_deg < 30.0


def test_unseen_straight_target_loses_the_vehicle_by_pitch_runaway():
    """Not in the paper: a straight-line target (1.12 m/s heading 27 deg) from the paper's start.  The
    shipped gains turn the vehicle and the unregulated pitch runs past 90 deg within 3 s (measured)."""
    r = run_loop(load_scenario("target_tracking"), duration=4.0,
                 overrides={"target": {"target.radius": 0.0, "target.centre": [2.0, 2.0, 100.0],
                                       "target.drift": [1.0, 0.5, -0.05]}})
    m = evaluate(record_from_loop(r))
    assert m.peak_pitch_deg > 90.0
    k = int(np.argmax(np.abs(r.state[:, 3]) > math.radians(90.0)))
    assert 1.5 < r.t[k] < 3.0
    assert sum(m.funnel_violations) > 0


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
    ("target_tracking", "vehicle: target5", "vehicle: rov5", "not nodes of vehicle"),
])
def test_bad_scenarios_are_refused(tmp_path, name, old, new, match):
    with pytest.raises(ParameterError, match=match):
        load_scenario(_edited(tmp_path, name, old, new))


def test_invalid_gains_in_a_scenario_are_refused_with_the_papers_rule(tmp_path):
    path = _edited(tmp_path, "target_tracking", "p: [5.0, 5.0, 5.0, 5.0]", "p: [7.0, 5.0, 5.0, 5.0]")
    with pytest.raises(ParameterError, match="1 < p/q < 2"):
        run_loop(load_scenario(path), duration=0.1)


def test_in_process_cli_prints_the_report(capsys) -> None:
    """``python -m marine_tools.target5_loop``: the run's record goes through the evaluation (it crashed
    when the raw loop result was handed to ``evaluate``)."""
    from marine_tools.target5_loop import main
    assert main(["target_tracking", "--duration", "0.2"]) in (0, None)
    out = capsys.readouterr().out
    assert "final x_e" in out and "funnel violations (0, 0, 0, 0)" in out
