"""Beyond the paper: the XAUV plant in an ocean current, Fossen's relative-velocity model (README.md, deviations)."""

from __future__ import annotations

import math

import pytest

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_vehicles.xauv.plant import HeldCommand, XAUVPlant, XAUVPlantConfig, derivative
from plant_sim_node.ocean_current import OceanCurrent, OceanCurrentConfig, body_current, relative_velocity

CURRENT = (0.1, 0.3, 0.02)   # NED, m/s


def test_body_current_of_known_headings() -> None:
    # heading east (psi = +90 deg), current to the north: it comes from port, v_c = -0.3 (FRD y is starboard)
    assert body_current((0, 0, 0, 0.0, 0.5 * math.pi), (0.3, 0.0, 0.0)) == pytest.approx((0.0, -0.3, 0.0), abs=1e-15)
    # pitched nose-down 90 deg would see a downward current as surge; 30 deg: split by cos / sin
    th = math.radians(30.0)
    expected = (-0.2 * math.sin(th), 0.0, 0.2 * math.cos(th))
    assert body_current((0, 0, 0, th, 0.0), (0.0, 0.0, 0.2)) == pytest.approx(expected)
    assert relative_velocity((0, 0, 0, 0.0, 0.0), (1.5, 0.1, 0.0, 0.01, 0.02), (0.2, -0.1, 0.0)) == pytest.approx(
        (1.3, 0.2, 0.0, 0.01, 0.02))


def test_motion_relative_to_a_constant_current_is_the_still_water_motion() -> None:
    """Run the plant once in still water and once in CURRENT started with nu + nu_c."""
    state = (0.0, 0.0, 10.0, 0.1, 0.3, 1.5, 0.1, 0.0, 0.01, 0.02)
    still = XAUVPlant(XAUVPlantConfig.from_parameters({"initial_state": list(state)}))
    uc, vc, wc = body_current(state, CURRENT)
    moving_state = [*state[:5], state[5] + uc, state[6] + vc, state[7] + wc, state[8], state[9]]
    moving = XAUVPlant(XAUVPlantConfig.from_parameters({"initial_state": moving_state,
                                                         "current.velocity": list(CURRENT)}))
    for _ in range(400):
        still.step((0.0,) * 4, 4.0)
        moving.step((0.0,) * 4, 4.0)
    t = still.time
    for i in range(3):   # position = still-water position + V_c t
        assert moving.state[i] - still.state[i] == pytest.approx(CURRENT[i] * t, abs=1e-7)
    assert moving.state[3:5] == pytest.approx(still.state[3:5], abs=1e-8)
    assert relative_velocity(moving.state, moving.state[5:10], CURRENT) == pytest.approx(still.state[5:10], abs=1e-8)
    assert moving.state[6] != pytest.approx(still.state[6], abs=1e-3)   # the ground velocity does differ


def test_cross_current_sets_the_hydrodynamics_not_a_body_force() -> None:
    # vehicle held at heading north by nothing: a 0.3 m/s east current drags it east until it moves with the water
    plant = XAUVPlant(XAUVPlantConfig.from_parameters({"initial_state": [0, 0, 10, 0, 0, 0, 0, 0, 0, 0],
                                                       "current.velocity": [0.0, 0.3, 0.0]}))
    for _ in range(1500):
        plant.step((0.0,) * 4, 0.0)
    v_r = relative_velocity(plant.state, plant.state[5:10], (0.0, 0.3, 0.0))
    assert abs(v_r[1]) < 0.01 and abs(v_r[0]) < 0.01                 # at rest in the water after 30 s
    assert plant.current_velocity() == (0.0, 0.3, 0.0)


def test_accelerating_water_pushes_through_the_added_mass_only() -> None:
    # vehicle at rest in water that accelerates north at a: u_r_dot = -(m / (m - X_udot)) a, so
    # u_dot = a - m / (m - X_udot) a = (-X_udot / (m - X_udot)) a (Fossen, M_RB [R^T V_c_dot; 0])
    w, amp = 0.05, 0.2
    plant = XAUVPlant(XAUVPlantConfig.from_parameters({
        "initial_state": [0.0] * 10, "current.variation_amplitude": [amp, 0.0, 0.0],
        "current.variation_frequency": w}))
    held = HeldCommand(0.0, (0.0,) * 4, (0.0,) * 4, 0.1, 0.0)
    x_dot = derivative(0.0, plant.state, held, plant.params)
    d = plant.config.description
    assert x_dot[5] == pytest.approx(-d.hydro["X_udot"] / (d.mass - d.hydro["X_udot"]) * amp * w, rel=1e-12)
    assert plant.current_velocity() == (0.0, 0.0, 0.0)          # sin(0) = 0 at t = 0


def test_current_parameters_and_topic_values_are_checked() -> None:
    with pytest.raises(ParameterError, match="current.velocity"):
        OceanCurrentConfig.from_parameters({"current.velocity": [0.1, 0.2]})
    current = OceanCurrent(OceanCurrentConfig.from_parameters({}))
    assert not current.active
    with pytest.raises(MessageRejected):
        current.set_velocity((0.1, float("nan"), 0.0))
    current.set_velocity((0.0, 0.4, 0.0))
    assert current.active and current.velocity(12.0) == (0.0, 0.4, 0.0) and current.acceleration(3.0) == (0.0, 0.0, 0.0)
