"""XAUV plant core: physics checks of the model (README.md, "Model"), limits, disturbances, parameter validation."""

from __future__ import annotations

import math
from importlib import resources

import pytest

from marine_msgs_py.errors import ParameterError
from marine_tools.scenario import load_scenario
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.model import XAUVModel
from marine_vehicles.xauv.plant import XAUVPlant, XAUVPlantConfig

A, B = 3.4083, 2.1744   # per-fin coefficients (README.md, "Fins")


def plant(**params) -> XAUVPlant:
    return XAUVPlant(XAUVPlantConfig.from_parameters(params))


def test_fin_effectiveness_matches_the_spec_sign_table():
    rows = load_xauv_description().fins.effectiveness_per_u2()
    expected = ((-A, -A, +A, +A), (+A, -A, -A, +A), (+B, -B, -B, +B), (+B, +B, -B, -B))
    for row, want in zip(rows, expected):
        assert row == pytest.approx(want, abs=1e-4)
    # whatever the numbering: tau_q row has the signs of tau_w, tau_r is minus tau_v, equal fins do nothing
    tau = XAUVModel(load_xauv_description()).fin_forces(1.5, (0.1, 0.1, 0.1, 0.1))
    assert tau == pytest.approx((0.0, 0.0, 0.0, 0.0), abs=1e-12)


def test_constant_thrust_settles_at_prestero_speed():
    p = plant(duration=200.0)
    while not p.finished:
        p.step((0.0, 0.0, 0.0, 0.0), 3.86)
    assert p.state[5] == pytest.approx(1.544, rel=0.01)
    # analytic drag balance: X_T = -X_u|u| u^2
    assert p.state[5] == pytest.approx(math.sqrt(3.86 / 1.62), rel=1e-4)


def test_neutral_fins_and_no_disturbance_hold_depth_and_heading():
    p = plant(duration=60.0, initial_state=[0.0, 0.0, 20.0, 0.0, 0.3, 1.5, 0.0, 0.0, 0.0, 0.0])
    while not p.finished:
        p.step((0.0, 0.0, 0.0, 0.0), 3.86)
    assert p.state[2] == pytest.approx(20.0, abs=1e-9)
    assert p.state[4] == pytest.approx(0.3, abs=1e-9)
    assert p.state[3] == pytest.approx(0.0, abs=1e-9)


def test_fin_commands_give_the_pitch_and_yaw_signs_of_the_table():
    start = [0.0, 0.0, 20.0, 0.0, 0.0, 1.5, 0.0, 0.0, 0.0, 0.0]
    # tau_q = b u^2 (d1 - d2 - d3 + d4) > 0: nose up, theta grows, the vehicle rises (z falls)
    p = plant(duration=5.0, initial_state=start)
    for _ in range(100):
        p.step((0.1, -0.1, -0.1, 0.1), 3.86)
    assert p.state[8] > 0.0 and p.state[3] > 0.0 and p.state[2] < 20.0
    # tau_r = b u^2 (d1 + d2 - d3 - d4) > 0: yaw to starboard, psi grows
    p = plant(duration=5.0, initial_state=start)
    for _ in range(100):
        p.step((0.1, 0.1, -0.1, -0.1), 3.86)
    assert p.state[9] > 0.0 and p.state[4] > 0.0


def test_fin_angle_and_rate_limits_and_thrust_saturation_are_enforced():
    description = load_xauv_description()
    p = plant(duration=100.0, initial_state=[0.0, 0.0, 20.0, 0.0, 0.0, 1.5, 0.0, 0.0, 0.0, 0.0])
    max_step = description.fins.max_rate * 0.02
    previous = p.fins
    for k in range(200):
        p.step((1.0, -1.0, 0.0, 0.3 if k % 2 else -0.3), 100.0)
        for a, b in zip(p.fins, previous):
            assert abs(a - b) <= max_step + 1e-15
            assert abs(a) <= description.fins.max_angle + 1e-15
        previous = p.fins
        assert p.thrust == description.max_thrust
    assert p.fins[0] == pytest.approx(description.fins.max_angle)   # reached the angle limit, not 1 rad


def test_case1_1_disturbance_reading():
    """Seed 002 Table 5, Case 1.1: D_u = 31.41 (0.01 + 0.1 sin 0.3 t) / (m - X_udot)."""
    scenario = load_scenario("xauv_case1_1")
    config = XAUVPlantConfig.from_parameters(scenario.parameters("plant"))
    t = 2.0
    d = config.disturbance.accelerations(t, (1.2, 0.0, 0.0, 0.0, 0.0))
    assert d[0] == pytest.approx(31.41 * (0.01 + 0.1 * math.sin(0.3 * t)) / 31.41)
    assert d[3] == pytest.approx(8.33 * (0.01 + 0.1 * math.cos(0.3 * t)) / 8.33, rel=1e-3)


def test_case1_4_disturbance_is_segmented():
    config = XAUVPlantConfig.from_parameters(load_scenario("xauv_case1_4").parameters("plant"))
    nu = (1.2, 0.0, 0.0, 0.0, 0.0)
    d = [config.disturbance.accelerations(t, nu)[0] - 0.1 * math.sin(0.3 * t) * c / 31.41
         for t, c in ((10.0, 31.41), (60.0, 15.71), (120.0, 23.56))]
    assert d == pytest.approx([0.01 * 31.41 / 31.41, 0.01 * 15.71 / 31.41, 0.01 * 23.56 / 31.41], rel=1e-6)


def test_case2_disturbance_is_state_dependent():
    config = XAUVPlantConfig.from_parameters(load_scenario("xauv_case2").parameters("plant"))
    t = 3.0
    d_slow = config.disturbance.accelerations(t, (1.0, 0.0, 0.0, 0.0, 0.0))
    d_fast = config.disturbance.accelerations(t, (2.0, 0.0, 0.0, 0.0, 0.0))
    assert d_fast[0] - d_slow[0] == pytest.approx(0.01 * (4.0 - 1.0))


@pytest.mark.parametrize("params,match", [
    ({"control_period": -0.02}, "control_period"),
    ({"control_period": 0.02, "integration_step": 0.015}, "must divide"),
    ({"initial_state": [0.0] * 9}, "initial_state"),
    ({"initial_state": [0, 0, 0, 2.0, 0, 0, 0, 0, 0, 0]}, "pitch"),
    ({"disturbance.u.square_state": "x"}, "square_state"),
    ({"duration": "long"}, "duration"),
    ({"vehicle_file": "/nonexistent.yaml"}, "cannot read"),
])
def test_invalid_parameters_name_the_parameter(params, match):
    with pytest.raises(ParameterError, match=match):
        XAUVPlantConfig.from_parameters(params)


def test_negative_mass_in_a_vehicle_file_is_refused(tmp_path):
    text = resources.files("marine_vehicles.xauv").joinpath("xauv.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("mass: 30.48", "mass: -30.48"))
    with pytest.raises(ParameterError, match="'mass' = -30.48 must be > 0"):
        XAUVPlantConfig.from_parameters({"vehicle_file": str(bad)})
    missing = tmp_path / "missing.yaml"
    missing.write_text(text.replace("  max_thrust: 6.48", ""))
    with pytest.raises(ParameterError, match="max_thrust"):
        XAUVPlantConfig.from_parameters({"vehicle_file": str(missing)})


def test_disturbance_accelerations_of_the_plant_equal_the_disturbance_at_its_time_and_state():
    p = XAUVPlant(XAUVPlantConfig.from_parameters(load_scenario("xauv_case2").parameters("plant")))
    for k in range(40):
        expected = p.config.disturbance.accelerations(p.time, p.state[5:10])
        assert p.disturbance_accelerations() == expected, k
        assert any(expected), k
        p.step([0.1, -0.05, 0.02, 0.0], 20.0)
