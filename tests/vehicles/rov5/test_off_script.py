"""Off the paper's script (marine_vehicles/rov5/README.md): the reference's beyond-paper terms, the feasibility
judgement from a situation's parameters, and one situation of our own (a 0.5 m/s cross-current, a path 35x faster
than eq. (46), a start offset) that NDOB-BFTSMC runs to the end within the pass criteria."""

from __future__ import annotations

import math

import numpy as np
import pytest

from marine_msgs_py.errors import ParameterError
from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.rov5.evaluation import PASS_CRITERIA, campaign_metrics
from marine_vehicles.rov5.reference import ROV5Reference, ROV5ReferenceConfig
from marine_vehicles.rov5.situation import feed_forward_wrench, situation_feasible

#: Our situation: a transit of 0.6 m/s north with a circle of 1.5 m at 0.3 rad/s (up to 1.05 m/s over the
#: ground, about 35x eq. (46)'s 0.030 m/s), a depth weave, pitch and yaw sweeps, a steady turn; the
#: current 0.5 m/s east; the start 0.8 m, 0.1 rad, 0.3 rad off.
GUIDANCE = {"offset": [0.0, -1.5, 5.0, 0.0, 0.0], "rate": [0.6, 0.0, 0.05, 0.0, 0.05],
            "sin_amplitude": [1.5, 0.0, 0.8, 0.2, 0.3], "sin_frequency": [0.3, 0.0, 0.25, 0.2, 0.3],
            "cos_amplitude": [0.0, 1.5, 0.0, 0.0, 0.0], "cos_frequency": [0.0, 0.3, 0.0, 0.0, 0.0]}
PLANT: dict[str, object] = {"duration": 30.0, "initial_state": [0.5, -0.4, 5.5, 0.1, -0.3, 0.0, 0.0, 0.0, 0.0, 0.0],
         "current.velocity": [0.0, 0.5, 0.0]}
WINDOW = (10.0, math.inf)           # the campaign's late window


def _times(duration: float) -> list[float]:
    return [k * 0.01 for k in range(int(round(duration / 0.01)) + 1)]


def test_zero_phases_and_rates_sample_eq_46_float_for_float() -> None:
    paper = ROV5Reference(ROV5ReferenceConfig.from_parameters({}))
    explicit = ROV5Reference(ROV5ReferenceConfig.from_parameters(
        {"sin_phase": [0.0] * 5, "cos_phase": [0.0] * 5, "rate": [0.0] * 5}))
    for stamp in (0, 10_000_000, 123_456_789_000, 628_318_530_717):
        assert paper.step(stamp) == explicit.step(stamp)
        s = paper.step(stamp)
        t = stamp * 1e-9
        assert s.eta[0] == math.sin(0.02 * t)          # eq. (46), x, as the code always computed it
        assert s.eta[2] == 0.0 + math.sin(0.01 * t) + 2.0 * math.cos(0.01 * t)


def test_phases_and_rates_have_exact_derivatives() -> None:
    ref = ROV5Reference(ROV5ReferenceConfig.from_parameters(
        {**GUIDANCE, "sin_phase": [0.3, 0.0, -1.0, 0.5, 2.0], "cos_phase": [0.0, 0.7, 0.0, 0.0, 0.0]}))
    h = 1e-4
    for t in (0.5, 7.0, 31.0):
        a, b, c = (ref.step(int(round(x * 1e9))) for x in (t - h, t, t + h))
        assert np.allclose((np.subtract(c.eta, a.eta)) / (2 * h), b.eta_dot, atol=1e-6)
        assert np.allclose((np.subtract(c.eta_dot, a.eta_dot)) / (2 * h), b.eta_ddot, atol=1e-6)
    start = ROV5Reference(ROV5ReferenceConfig.from_parameters(GUIDANCE)).step(0)
    assert start.eta == pytest.approx((0.0, 0.0, 5.0, 0.0, 0.0))


def test_a_pitch_rate_is_refused() -> None:
    with pytest.raises(ParameterError, match="rate\\[theta\\] = 0"):
        ROV5ReferenceConfig.from_parameters({"rate": [0.0, 0.0, 0.0, 0.01, 0.0]})


def test_feasibility_is_judged_from_the_parameters() -> None:
    base = load_scenario("rov5_ndob")
    plant, guidance = base.resolved("plant"), base.resolved("guidance")
    times = _times(30.0)
    assert situation_feasible(plant, guidance, times)                       # the paper's case (its first 30 s)
    assert situation_feasible({**plant, **PLANT}, {**guidance, **GUIDANCE}, times)   # ours
    # the paper's slow reference in still water: the feed-forward is mostly eq. (45) and the restoring moment
    need = np.abs(feed_forward_wrench(plant, guidance, times)).max(axis=0)
    assert need[:3].max() < 15.0 and need[3:].max() < 100.0
    fast = {**guidance, **GUIDANCE, "rate": [0.0, 1.6, 0.0, 0.0, 0.0]}      # sideways at 1.6 m/s: > 1000 N of drag
    assert not situation_feasible({**plant, **PLANT}, fast, times)
    steep = {**guidance, "sin_amplitude": [1.0, 0.0, 1.0, 0.6, -0.1],       # |theta_r| up to 0.61 rad
             "sin_frequency": [0.02, 0.01, 0.01, 0.1, 0.01]}
    assert not situation_feasible(plant, steep, times)
    far = {**plant, "initial_state": [0.0, 1.0, 30.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]}   # 28 m below the start
    assert not situation_feasible(far, guidance, times)


def test_ndob_bftsmc_holds_a_faster_path_in_a_half_metre_current() -> None:
    base = load_scenario("rov5_ndob")
    record = run_scenario(base, duration=30.0, overrides={"plant": PLANT, "guidance": GUIDANCE})
    assert record.final_ns == 30_000_000_000                                  # ran to the end
    metrics = campaign_metrics(record, WINDOW)
    assert all(math.isfinite(v) for v in metrics.values())
    assert metrics["feasible"] == 1.0
    assert metrics["passed"] == 1.0, {k: metrics[k] for k in PASS_CRITERIA}
    assert metrics["late_position_error"] < 1e-3 * PASS_CRITERIA["late_position_error"]
