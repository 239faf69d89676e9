"""Acceptance of the shipped, GA-tuned UVMS scenarios (seed 003, SPEC 8.5) on the physical plant under the
15 % mismatch, the disturbance and the actuator limits: MS-ISMC reaches the set point and tracks the 1/4
time-scaled trajectory in all five coordinates; SMC (same GA budget) reaches and tracks the base but keeps a
steady joint error (no integral action against the mismatch), so MS-ISMC beats it there; the printed Table 2
gains do not reach the set point."""

from __future__ import annotations

import math

import numpy as np
import pytest

from marine_tools.uvms_evaluation import UVMSMetrics, evaluate
from marine_tools.uvms_loop import load_scenario, run_loop
from marine_vehicles.uvms.description import paper_from_model

BAND = 0.02  # m or rad: "reached"
BASE = (0, 3, 4)  # theta0, x, y in the paper's order
JOINTS = (1, 2)


def _set_point(name: str) -> UVMSMetrics:
    s = load_scenario(name)
    assert s.sections["plant"]["variant"] == "physical" and s.sections["controller"]["nominal_scale"] == 0.85
    assert s.sections["plant"]["max_thrust"] == 500.0 and s.sections["plant"]["disturbance.amplitude"] == 0.5
    r = run_loop(s)
    assert not r.diverged
    assert np.all(np.abs(r.efforts) <= r.limits + 1e-9)
    return evaluate(r)


@pytest.fixture(scope="module")
def set_points() -> dict[str, UVMSMetrics]:
    return {"msismc": _set_point("uvms_setpoint"), "smc": _set_point("uvms_setpoint_smc")}


def test_msismc_reaches_the_set_point(set_points: dict[str, UVMSMetrics]) -> None:
    m = set_points["msismc"]
    assert all(math.isfinite(t) and t < 5.0 for t in m.settling_time), m.settling_time
    assert max(m.steady_error) < BAND, m.steady_error


def test_smc_reaches_the_base_set_point_and_msismc_beats_it_on_the_joints(set_points: dict[str, UVMSMetrics]) -> None:
    smc, ms = set_points["smc"], set_points["msismc"]
    assert all(math.isfinite(smc.settling_time[i]) for i in BASE), smc.settling_time
    assert max(smc.steady_error[i] for i in BASE) < BAND
    for i in JOINTS:
        assert smc.steady_error[i] > 10.0 * ms.steady_error[i], (smc.steady_error, ms.steady_error)


def _late_error(name: str) -> np.ndarray:
    s = load_scenario(name)
    assert s.sections["guidance"]["time_scale"] == 0.25
    r = run_loop(s, duration=10.0)
    assert not r.diverged
    return np.abs(paper_from_model(r.error[r.t >= 6.0])).max(axis=0)


def test_both_laws_track_the_time_scaled_trajectory() -> None:
    ms = _late_error("uvms_track")
    smc = _late_error("uvms_track_smc")
    assert ms.max() < BAND, ms
    assert max(smc[i] for i in BASE) < BAND, smc
    assert max(smc[i] for i in JOINTS) < 0.5, smc  # bounded, but a joint lag MS-ISMC does not have
    assert max(smc[i] for i in JOINTS) > max(ms[i] for i in JOINTS)


def test_printed_table2_gains_do_not_reach_the_set_point() -> None:
    r = run_loop(load_scenario("uvms_setpoint_paper_gains"), duration=4.0)
    m = evaluate(r)
    assert max(abs(x) for x in paper_from_model(r.error[-1])) > 1.0
    assert m.saturated_time > 3.9  # at a limit for the whole run
