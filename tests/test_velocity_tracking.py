"""The velocity-tracking law of LOS path following (controller_nodes/velocity_tracking.py): its equation on a
hand-computed sample, the wrench only on the controlled DOFs, the anti-windup, refused input leaving the state,
and the underactuated AUV of the shipped scenario following its lawnmower."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controller_nodes.velocity_tracking import VelocityTracking, VelocityTrackingConfig
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_tools.runner import run_scenario
from marine_vehicles.fossen6.description import load_description
from marine_vehicles.fossen6.evaluation import pose_error
from marine_vehicles.fossen6.model import Fossen6Model

MODEL = Fossen6Model(load_description("remus100_twin"))
ETA = (1.0, 2.0, 3.0, 0.02, -0.05, 0.3)
NU = (0.9, 0.05, -0.02, 0.01, 0.03, -0.04)


def law(controlled: list[str], kp: list[float], ki: list[float], limits: tuple[float, ...] = (0.0,) * 6
        ) -> VelocityTracking:
    params = {"los_velocity.controlled": controlled, "los_velocity.kp": kp, "los_velocity.ki": ki}
    return VelocityTracking(VelocityTrackingConfig.from_parameters(params, MODEL, limits))


def test_the_wrench_is_inverse_dynamics_with_a_pi_on_the_controlled_velocities() -> None:
    core = law(["u", "q", "r"], [1.5, 2.0, 3.0], [0.1, 0.2, 0.3])
    command, rate = (1.2, 0.01, 0.05), (0.1, 0.0, -0.02)
    first = core.step(0, eta=ETA, nu=NU, command=command, command_rate=rate).wrench
    m = np.array(MODEL.inertia_matrix)
    n = np.array(MODEL.n_vector(ETA, NU))
    e = np.array([1.2 - 0.9, 0.0, 0.0, 0.0, 0.01 - 0.03, 0.05 + 0.04])
    a = np.array([0.1, 0.0, 0.0, 0.0, 0.0, -0.02]) + np.array([1.5, 0, 0, 0, 2.0, 3.0]) * e
    expected = m @ a + n
    for i in (0, 4, 5):
        assert first[i] == pytest.approx(expected[i], rel=1e-12)
    assert [first[i] for i in (1, 2, 3)] == [0.0, 0.0, 0.0]          # nothing asked of sway, heave, roll
    second = core.step(100_000_000, eta=ETA, nu=NU, command=command, command_rate=rate).wrench
    a2 = a + np.array([0.1, 0, 0, 0, 0.2, 0.3]) * 0.1 * e              # the integral of one 0.1 s step
    assert second[0] == pytest.approx((m @ a2 + n)[0], rel=1e-12)


def test_the_integral_is_held_while_a_limit_clips_the_axis_it_would_push() -> None:
    core = law(["u"], [1.0], [1.0], limits=(1.0, 0.0, 0.0, 0.0, 0.0, 0.0))
    for k in range(20):
        out = core.step(k * 10_000_000, eta=ETA, nu=(0.0,) * 6, command=(2.0, 0.0, 0.0), command_rate=(0.0,) * 3)
        assert out.wrench[0] == 1.0                                       # clipped on the command itself
    free = law(["u"], [1.0], [1.0])
    for k in range(20):
        free.step(k * 10_000_000, eta=ETA, nu=(0.0,) * 6, command=(2.0, 0.0, 0.0), command_rate=(0.0,) * 3)
    assert core._integral == [0.0] and free._integral[0] == pytest.approx(19 * 0.01 * 2.0)


def test_refused_input_leaves_the_law_unchanged_and_bad_parameters_name_the_key() -> None:
    core = law(["u", "r"], [1.0], [0.5])
    core.step(0, eta=ETA, nu=NU, command=(1.0, 0.0, 0.0), command_rate=(0.0,) * 3)
    before = (list(core._integral), core._last_error)
    for bad in ({"nu": (*NU[:5], math.nan)}, {"command": (1.0, 0.0)}):
        kwargs = {"eta": ETA, "nu": NU, "command": (1.0, 0.0, 0.0), "command_rate": (0.0,) * 3, **bad}
        with pytest.raises(MessageRejected):
            core.step(10_000_000, **kwargs)
    with pytest.raises(MessageRejected, match="not later"):
        core.step(0, eta=ETA, nu=NU, command=(1.0, 0.0, 0.0), command_rate=(0.0,) * 3)
    assert (list(core._integral), core._last_error) == before
    with pytest.raises(ParameterError, match="los_velocity.controlled"):
        law(["u", "yaw"], [1.0], [0.5])
    with pytest.raises(ParameterError, match="los_velocity.kp"):
        law(["u", "r"], [1.0, 2.0, 3.0], [0.5])
    with pytest.raises(ParameterError, match="los_velocity.kp"):
        law(["u"], [0.0], [0.5])


def test_the_underactuated_auv_follows_its_lawnmower() -> None:
    record = run_scenario("remus100_twin_lawnmower")
    t, e = pose_error(record)
    horizontal = np.hypot(e[:, 0], e[:, 1])
    assert horizontal[0] == pytest.approx(2.0, abs=0.01)               # it starts 2 m off the first leg
    assert np.max(horizontal[t >= 30.0]) < 0.6                          # through both turns
    assert np.max(np.abs(e[t >= 30.0, 2])) < 0.1                       # depth held through pitch
    wrench = record.array("wrench/command")
    assert not wrench[:, 1].any() and not wrench[:, 2].any() and not wrench[:, 3].any()
    thrust = record.array("actuators/command")
    limits = load_description("remus100_twin").thrusters
    assert all(np.all((thrust[:, i] >= th.min_thrust) & (thrust[:, i] <= th.max_thrust))
               for i, th in enumerate(limits))


def test_with_a_water_track_the_model_is_taken_on_the_velocity_through_the_water() -> None:
    core = law(["u", "q", "r"], [1.5, 2.0, 3.0], [0.1, 0.2, 0.3])
    water = (0.7, 0.12, -0.05)                          # (u_r, v_r, w_r): a current of nu - water in the body
    command, rate = (1.2, 0.01, 0.05), (0.1, 0.0, -0.02)
    tau = core.step(0, eta=ETA, nu=NU, command=command, command_rate=rate, water_velocity=water).wrench
    m = np.array(MODEL.inertia_matrix)
    nu_r = np.array([*water, *NU[3:]])
    v_c = np.array(NU[:3]) - np.array(water)
    e = np.array([1.2 - 0.9, 0.0, 0.0, 0.0, 0.01 - 0.03, 0.05 + 0.04])
    a = np.array([0.1, 0.0, 0.0, 0.0, 0.0, -0.02]) + np.array([1.5, 0, 0, 0, 2.0, 3.0]) * e
    a[:3] += np.cross(np.array(NU[3:]), v_c)             # nu_r_dot = nu_dot + omega x v_c for a steady current
    expected = m @ a + np.array(MODEL.n_vector(ETA, tuple(nu_r)))
    for i in (0, 4, 5):
        assert tau[i] == pytest.approx(expected[i], rel=1e-12)
    ground = law(["u", "q", "r"], [1.5, 2.0, 3.0], [0.1, 0.2, 0.3]).step(
        0, eta=ETA, nu=NU, command=command, command_rate=rate).wrench
    assert abs(tau[5] - ground[5]) > 1e-3                  # the Munk moment and damping of the other water speed
    still = law(["u", "q", "r"], [1.5, 2.0, 3.0], [0.1, 0.2, 0.3]).step(
        0, eta=ETA, nu=NU, command=command, command_rate=rate, water_velocity=NU[:3]).wrench
    assert still == ground                                 # no current: the ground-velocity law, float for float
    with pytest.raises(MessageRejected, match="water velocity"):
        core.step(10_000_000, eta=ETA, nu=NU, command=command, command_rate=rate, water_velocity=(0.7, math.inf, 0.0))
