"""The XAUV inner loops written out for speed give the floats of the compositions they replace.

Each fast path is compared bit for bit (IEEE bits, so -0.0 != 0.0) with the plain composition of
the project's one-home functions, on random values with signed zeros:
:meth:`XAUVModel.state_derivative` with :meth:`~XAUVModel.kinematics`, :meth:`~XAUVModel.drift` and
:meth:`~XAUVModel.fin_forces`; the plant's fused RK4 with :func:`rk4_integrate` of
:func:`derivative`; the written-out fixed frame rotations with two :func:`quaternion_multiply`.
"""

from __future__ import annotations

import math
import random
import struct
from collections.abc import Sequence

import pytest

from marine_msgs_py.frames import (
    quaternion_enu_flu_to_ned_frd,
    quaternion_multiply,
    quaternion_ned_frd_to_enu_flu,
)
from marine_tools.scenario import load_scenario
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.model import XAUVModel
from marine_vehicles.xauv.plant import HeldCommand, XAUVPlant, XAUVPlantConfig, derivative
from plant_sim_node.integration import rk4_integrate


def bits(values: Sequence[float]) -> tuple[bytes, ...]:
    return tuple(struct.pack("<d", v) for v in values)


def draw(rng: random.Random, scale: float) -> float:
    pick = rng.random()
    if pick < 0.1:
        return rng.choice((0.0, -0.0))
    return rng.uniform(-scale, scale)


def test_state_derivative_is_kinematics_drift_and_fin_forces_bit_for_bit():
    model = XAUVModel(load_xauv_description())
    g = model.input_gains
    rng = random.Random(2)
    for _ in range(2000):
        state = tuple([draw(rng, 50.0) for _ in range(3)] + [draw(rng, 1.4), draw(rng, 10.0)]
                      + [draw(rng, 3.0) for _ in range(5)])
        fins = [draw(rng, 0.4) for _ in range(4)]
        thrust, dist = draw(rng, 10.0), [draw(rng, 0.5) for _ in range(5)]
        nu = state[5:10]
        f = model.drift(nu)
        tau = (thrust, *model.fin_forces(nu[0], fins))
        expected = (*model.kinematics(state, nu), *(f[i] + g[i] * tau[i] + dist[i] for i in range(5)))
        assert bits(model.state_derivative(state, thrust, fins, dist)) == bits(expected)


def held_command(plant: XAUVPlant, fins: Sequence[float], thrust: float) -> HeldCommand:
    """The command :meth:`XAUVPlant.step` holds (its documented clipping)."""
    limits, max_thrust = plant.config.description.fins, plant.config.description.max_thrust
    deltas = tuple(min(max(c, -limits.max_angle), limits.max_angle) - s for c, s in zip(fins, plant.fins))
    return HeldCommand(plant.time, plant.fins, deltas, limits.max_rate, min(max(thrust, -max_thrust), max_thrust))


@pytest.mark.parametrize("scenario,overrides", [
    ("xauv_case2", {}),                                   # one disturbance segment, one RK4 step per period
    ("xauv_case1_4", {"disturbance.segment_ends": [1.0, 2.0, 2.5]}),   # segmented disturbance, across its ends
    ("xauv_case2", {"integration_step": 0.005}),          # four RK4 substeps per period
])
def test_fused_rk4_is_rk4_integrate_of_derivative_bit_for_bit(scenario, overrides):
    params = {**load_scenario(scenario).parameters("plant"), **overrides, "duration": 3.0}   # 150 periods
    plant = XAUVPlant(XAUVPlantConfig.from_parameters(params))
    rng = random.Random(7)
    period = plant.config.control_period_ns * 1e-9
    step = period / plant.config.substeps
    k = 0
    while not plant.finished:
        fins, thrust = [draw(rng, 0.6) for _ in range(4)], draw(rng, 20.0)
        held = held_command(plant, fins, thrust)
        expected = rk4_integrate(derivative, 0.0, plant.state, held, plant.params,
                                 step=step, steps=plant.config.substeps)
        expected_fins = tuple(held.fins_at(period))
        plant.step(fins, thrust)
        assert bits(plant.state) == bits(expected)
        assert bits(plant.fins) == bits(expected_fins)
        k += 1
    assert k == 150


def test_disturbance_brackets_give_each_channel_of_the_docstring_formula_bit_for_bit():
    """D_i = coefficient[seg] / inertia (c0 + a_s sin(w_s t + phi_s) + a_c cos(w_c t + phi_c) + a_q x^2)."""
    config = XAUVPlantConfig.from_parameters(load_scenario("xauv_case1_4").parameters("plant"))
    d = config.disturbance
    rng = random.Random(3)
    for _ in range(500):
        t, nu = rng.uniform(0.0, 160.0), [draw(rng, 3.0) for _ in range(5)]
        seg = d.segment(t)
        expected = []
        for ch, inertia in zip(d.channels, d.inertias):
            coefficient = ch.coefficients[min(seg, len(ch.coefficients) - 1)]
            x = nu[ch.square_index]
            expected.append(0.0 if coefficient == 0.0 else coefficient / inertia * (
                ch.constant + ch.sin_amplitude * math.sin(ch.sin_frequency * t + ch.sin_phase)
                + ch.cos_amplitude * math.cos(ch.cos_frequency * t + ch.cos_phase) + ch.square_amplitude * x * x))
        assert bits(d.accelerations_of(d.brackets(t), nu)) == bits(expected)
        assert bits(d.accelerations(t, nu)) == bits(expected)


def between_fixed_rotations(q):
    s = math.sqrt(0.5)
    r = quaternion_multiply(quaternion_multiply((0.0, s, s, 0.0), q), (0.0, 1.0, 0.0, 0.0))
    return r if r[0] >= 0.0 else (-r[0], -r[1], -r[2], -r[3])


def test_fixed_frame_rotations_are_the_two_quaternion_products_bit_for_bit():
    rng = random.Random(5)
    for _ in range(5000):
        q = (draw(rng, 1.0), draw(rng, 1.0), draw(rng, 1.0), draw(rng, 1.0))
        assert bits(quaternion_ned_frd_to_enu_flu(q)) == bits(between_fixed_rotations(q))
        assert bits(quaternion_enu_flu_to_ned_frd(q)) == bits(between_fixed_rotations(q))
    # a pure yaw of +90 deg in NED is a yaw of 0 in ENU (w = 1 there)
    c = math.sqrt(0.5)
    assert quaternion_ned_frd_to_enu_flu((c, 0.0, 0.0, c)) == pytest.approx((1.0, 0.0, 0.0, 0.0), abs=1e-15)
