"""Issue 18 item 5: FTTSMC without the disturbance feed-forward, and the loop without the observer node."""

from __future__ import annotations

import numpy as np
import pytest

from controller_nodes.xauv_fttsmc import XAUVFTTSMC, XAUVFTTSMCConfig
from marine_msgs_py.errors import ParameterError
from marine_tools.xauv_loop import XAUVLoop, load_scenario

STATE = (0.0, 0.0, 10.0, 0.02, 0.1, 1.2, 0.01, -0.02, 0.003, -0.004)


def _law_output(use: bool, estimate: tuple[float, float, float]) -> tuple[float, float, float]:
    law = XAUVFTTSMC(XAUVFTTSMCConfig.from_parameters({"use_disturbance_estimate": use}))
    out = law.step(0, state=STATE, command=(1.5, 0.0, 0.01), command_rates=(0.0, 0.0, 0.0), estimate_forces=estimate)
    return (out.thrust, out.tau_q, out.tau_r)


def test_switch_drops_the_estimate_and_only_it() -> None:
    estimate = (3.0, -1.0, 0.5)
    with_ff, without_ff = _law_output(True, estimate), _law_output(False, estimate)
    assert without_ff == _law_output(True, (0.0, 0.0, 0.0))   # D_hat = 0 exactly
    # the feed-forward enters as -inertia * g * F = -F in each channel (eq. (33), (43), (47))
    assert np.allclose(np.subtract(with_ff, without_ff), [-3.0, 1.0, -0.5], atol=1e-9)


def test_case2_runs_without_the_observer_and_the_observer_pays_off() -> None:
    sections = load_scenario("xauv_case2_no_observer")
    loop = XAUVLoop(sections)
    assert loop.observer is None and "observer" not in [s.name for s in loop.chain.stages]
    rec = loop.run(60.0).arrays()
    assert np.all(rec["estimate"] == 0.0)
    ref = XAUVLoop.from_file("scenarios/xauv_case2.yaml").run(60.0).arrays()
    late = rec["t"] >= 40.0
    mae_without = np.abs(rec["errors"][late, 1:3]).mean(axis=0)
    mae_with = np.abs(ref["errors"][late, 1:3]).mean(axis=0)
    assert np.all(mae_without < 0.2)                 # still tracks (integral terms, robust terms)
    assert np.all(mae_with * 10.0 < mae_without)     # the FTEDOs buy at least a factor 10 in y_e and z_e


def test_no_observer_needs_both_switches_off() -> None:
    sections = load_scenario("xauv_case2_no_observer")
    sections["controller"]["use_disturbance_estimate"] = True
    with pytest.raises(ParameterError, match="use_disturbance_estimate false"):
        XAUVLoop(sections)
    sections = load_scenario("xauv_case2_no_observer")
    sections["guidance"]["use_kinematic_estimate"] = True
    with pytest.raises(ParameterError, match="use_kinematic_estimate false"):
        XAUVLoop(sections)


def test_golden_lockstep_run_without_observer_is_the_in_process_run() -> None:
    """The six-process (five without the observer) lock-step bag of xauv_case2_no_observer and the in-process
    chain give the same odometry, float for float."""
    from marine_bags import BagReader
    from marine_msgs_py.conversions import ns_from_time, odometry_from_state5, state5_from_odometry
    from marine_tools.golden import BAGS_DIR, golden_duration

    with BagReader(BAGS_DIR / "xauv_case2_no_observer") as reader:
        odom = [m for _, m in reader.read_topic("odom")]
        assert reader.counts().get("/disturbance/estimate", 0) == 0      # no observer ran
    rec = XAUVLoop(load_scenario("xauv_case2_no_observer")).run(golden_duration("xauv_case2_no_observer"))
    _, states = rec.plant_states()
    assert len(odom) == len(states) > 100
    for k, msg in enumerate(odom):
        expected = odometry_from_state5(ns_from_time(msg.header.stamp), states[k])
        assert state5_from_odometry(msg) == state5_from_odometry(expected)
