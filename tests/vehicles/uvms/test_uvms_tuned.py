"""Acceptance of the shipped, GA-tuned UVMS scenarios (seed 003) on the physical plant under the 15 % mismatch,
the disturbance and the actuator limits, both laws tuned with one GA cost and budget
(marine_vehicles/uvms/README.md, "GA tuning"): both laws reach the set point in every coordinate; SMC keeps on
theta1 the boundary-layer error phi atanh(Delta / K) / lambda that the mismatch and the disturbance dictate
(no integral action), inside the 2 % band but above half of it; both track the 1/4 time-scaled trajectory in
every coordinate (gains tuned on the tracking case); the printed Table 2 gains do not reach the set point.
The runs are the one in-process runner's; the figures the README's results table quotes are checked to
the digit (J exactly: the same as before the vehicle moved onto the one pipeline)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.uvms.description import load_uvms_description, paper_from_model
from marine_vehicles.uvms.evaluation import UVMSMetrics, UVMSRun, metrics, run_of, settling_bands
from marine_vehicles.uvms.model import UVMSModel
from marine_vehicles.uvms.plant import UVMSDisturbance

SET_POINTS = {"msismc": "uvms_setpoint", "smc": "uvms_setpoint_smc"}
TRACKS = {"msismc": "uvms_track", "smc": "uvms_track_smc"}
TRACK_BAND = 0.02  # m or rad: the 2 % band of the trajectory (half its peak-to-peak is 1)

#: The README's results table (J exactly; settling time, s, to the 0.01 s it prints).
README_FIGURES = {
    "uvms_setpoint": (14660.150613184715, (2.12, 1.56, 1.51, 1.88, 1.39)),
    "uvms_setpoint_smc": (12237.842387125742, (3.12, 1.55, 1.32, 1.92, 1.61)),
    "uvms_track": (390.11553909995695, (0.83, 0.71, 0.25, 1.25, 1.36)),
    "uvms_track_smc": (375.16710415417964, (13.90, 0.36, 0.29, 0.05, 0.74)),
}


def _run(name: str, duration: float | None = None) -> UVMSRun:
    s = load_scenario(name)
    plant, controller = s.parameters("plant"), s.parameters("controller")
    assert plant["variant"] == "physical" and controller["nominal_scale"] == 0.85
    assert plant["max_thrust"] == 500.0 and plant["disturbance.amplitude"] == 0.5
    r = run_of(run_scenario(s, duration=duration))
    assert not r.diverged
    assert np.all(np.abs(r.efforts) <= r.limits + 1e-9)
    return r


@pytest.fixture(scope="module")
def set_points() -> dict[str, tuple[UVMSMetrics, np.ndarray]]:
    out = {}
    for method, name in SET_POINTS.items():
        r = _run(name)
        out[method] = (metrics(r), settling_bands(r))
    return out


def test_msismc_reaches_the_set_point_in_every_coordinate(
    set_points: dict[str, tuple[UVMSMetrics, np.ndarray]]
) -> None:
    m, bands = set_points["msismc"]
    assert all(math.isfinite(t) and t < 5.0 for t in m.settling_time), m.settling_time
    assert np.all(np.array(m.steady_error) < 0.5 * bands), (m.steady_error, bands)


def test_smc_reaches_the_set_point_and_theta1_keeps_its_boundary_layer_error(
    set_points: dict[str, tuple[UVMSMetrics, np.ndarray]]
) -> None:
    m, bands = set_points["smc"]
    assert all(math.isfinite(t) and t < 5.0 for t in m.settling_time), m.settling_time
    for i in (0, 2, 3, 4):  # theta0, theta2, x, y
        assert m.steady_error[i] < 0.5 * bands[i], (m.steady_error, bands)
    assert m.steady_error[1] < bands[1], (m.steady_error, bands)
    # theta1: the switching term must supply Delta = M0^-1 (h - h0 + d) at the set point (paper order index 1)
    c = load_scenario(SET_POINTS["smc"]).parameters("controller")
    lam, k, phi = (float(c[f"smc.{n}"][1]) for n in ("lambda", "k", "phi"))
    description = load_uvms_description()
    true, nominal = UVMSModel(description, variant="physical"), UVMSModel(description, variant="physical", scale=0.85)
    q, zero = np.array([3.0, 3.0, 0.0, 0.0, 0.0]), np.zeros(5)  # model order x y theta0 theta1 theta2
    d = np.mean([UVMSDisturbance(0.5, math.pi / 20.0, 20.0).at(t) for t in np.arange(9.0, 10.0, 0.002)])
    h_gap = true.inverse_dynamics(q, zero, zero) - nominal.inverse_dynamics(q, zero, zero) + d
    delta = float(np.linalg.solve(nominal.mass_matrix(q), h_gap)[3])
    predicted = phi * math.atanh(delta / k) / lam
    assert m.steady_error[1] == pytest.approx(predicted, rel=0.05), (m.steady_error[1], predicted)


def test_msismc_steady_joint_error_is_below_the_smcs(set_points: dict[str, tuple[UVMSMetrics, np.ndarray]]) -> None:
    """The integral of the PID surface removes what SMC's boundary layer keeps, e = phi atanh(Delta / K) / lambda."""
    ms, smc = set_points["msismc"][0], set_points["smc"][0]
    for i in (1, 2):  # theta1, theta2
        assert ms.steady_error[i] < smc.steady_error[i], (ms.steady_error, smc.steady_error)


def test_set_point_figures_are_the_readmes(set_points: dict[str, tuple[UVMSMetrics, np.ndarray]]) -> None:
    for method, name in SET_POINTS.items():
        m = set_points[method][0]
        cost, settling = README_FIGURES[name]
        assert m.cost == cost, (name, m.cost)
        assert [round(x, 2) for x in m.settling_time] == list(settling), (name, m.settling_time)


def test_both_laws_track_the_time_scaled_trajectory() -> None:
    """Over the whole 40 s run every coordinate of either law enters its 2 % band and stays (the tracking
    scenarios' gains are tuned on the tracking case, started from the set-point gains)."""
    for name in TRACKS.values():
        assert load_scenario(name).parameters("guidance")["time_scale"] == 0.25
        r = _run(name)
        m, bands = metrics(r), settling_bands(r)
        assert np.allclose(bands, TRACK_BAND), bands
        assert all(math.isfinite(t) and t < 20.0 for t in m.settling_time), (name, m.settling_time)
        assert np.all(np.array(m.steady_error) < bands), (name, m.steady_error)
        cost, settling = README_FIGURES[name]
        assert m.cost == cost, (name, m.cost)
        assert [round(x, 2) for x in m.settling_time] == list(settling), (name, m.settling_time)


def test_printed_table2_gains_do_not_reach_the_set_point() -> None:
    r = run_of(run_scenario("uvms_setpoint_paper_gains", duration=4.0))
    m = metrics(r)
    assert max(abs(x) for x in paper_from_model(r.error[-1])) > 1.0
    assert m.saturated_time > 3.9  # at a limit for the whole run
