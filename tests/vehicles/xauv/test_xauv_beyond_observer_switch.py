"""Beyond the paper: FTTSMC without the disturbance feed-forward, and Case 2 without the observer node."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from controller_nodes.fttsmc import FTTSMCConfig, FTTSMCLaw
from marine_msgs_py import topics as T
from marine_msgs_py.errors import ParameterError
from marine_tools.runner import InProcessRun, run_scenario
from marine_tools.scenario import load_scenario, scenario_from_text
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.evaluation import tracking_errors
from marine_vehicles.xauv.model import XAUVModel

STATE = (0.0, 0.0, 10.0, 0.02, 0.1, 1.2, 0.01, -0.02, 0.003, -0.004)
MODEL = XAUVModel(load_xauv_description())


def _law_output(use: bool, estimate: tuple[float, float, float]) -> tuple[float, float, float]:
    law = FTTSMCLaw(FTTSMCConfig.from_parameters({"use_disturbance_estimate": use}, MODEL))
    out = law.step(0, state=STATE, command=(1.5, 0.0, 0.01), command_rates=(0.0, 0.0, 0.0), estimate_forces=estimate)
    return (out.thrust, out.tau_q, out.tau_r)


def test_switch_drops_the_estimate_and_only_it() -> None:
    estimate = (3.0, -1.0, 0.5)
    with_ff, without_ff = _law_output(True, estimate), _law_output(False, estimate)
    assert without_ff == _law_output(True, (0.0, 0.0, 0.0))   # D_hat = 0 exactly
    # the feed-forward enters as -inertia * g * F = -F in each channel (eq. (33), (43), (47))
    assert np.allclose(np.subtract(with_ff, without_ff), [-3.0, 1.0, -0.5], atol=1e-9)


def test_case2_runs_without_the_observer_and_the_observer_pays_off() -> None:
    run = InProcessRun(load_scenario("xauv_case2_no_observer").with_overrides({"plant": {"duration": 60.0}}))
    assert "observer" not in run.components
    assert "estimate" not in run.components["controller"].inputs
    assert "kinematic" not in run.components["guidance"].inputs
    record = run.run()
    assert not record.has(T.DISTURBANCE_ESTIMATE) and not record.has(T.DISTURBANCE_KINEMATIC_ESTIMATE)
    t, err = tracking_errors(record)
    ref_t, ref_err = tracking_errors(run_scenario("xauv_case2", duration=60.0))
    mae_without = np.abs(err[t >= 40.0, 1:3]).mean(axis=0)
    mae_with = np.abs(ref_err[ref_t >= 40.0, 1:3]).mean(axis=0)
    assert np.all(mae_without < 0.2)                 # still tracks (integral terms, robust terms)
    assert np.all(mae_with * 10.0 < mae_without)     # the FTEDOs buy at least a factor 10 in y_e and z_e


@pytest.mark.parametrize("old, new, words", [
    ("use_disturbance_estimate: false", "use_disturbance_estimate: true", "use_disturbance_estimate false"),
    ("use_kinematic_estimate: false", "use_kinematic_estimate: true", "use_kinematic_estimate false"),
])
def test_no_observer_needs_both_switches_off(old: str, new: str, words: str) -> None:
    path = load_scenario("xauv_case2_no_observer").path
    text = path.read_text()
    assert text.count(old) == 1
    with pytest.raises(ParameterError, match=words):
        scenario_from_text(text.replace(old, new), path=path)


def test_golden_lockstep_run_without_observer_is_the_in_process_run() -> None:
    """The five-process lock-step bag of xauv_case2_no_observer and the in-process run give the same odometry,
    float for float."""
    from marine_tools.golden import BAGS_DIR, golden_duration
    from marine_tools.record import record_from_bag

    bag = record_from_bag(Path(BAGS_DIR) / "xauv_case2_no_observer")
    assert not bag.has(T.DISTURBANCE_ESTIMATE)                               # no observer ran
    ours = run_scenario("xauv_case2_no_observer", duration=golden_duration("xauv_case2_no_observer"))
    assert len(bag.values(T.ODOM)) == len(ours.values(T.ODOM)) > 100
    assert bag.series(T.ODOM) == ours.series(T.ODOM)
