"""In-process closed loop of seed 002: message-conversion exactness, Case 2 convergence, limits."""

from __future__ import annotations

import math
import random
from pathlib import Path

import numpy as np
import pytest

from marine_msgs_py.conversions import (
    frd_from_twist_stamped,
    frd_from_wrench_stamped,
    joint_state_from_values,
    joint_values_from_message,
    twist_stamped_from_frd,
    values_from_vector3_stamped,
    vector3_stamped_from_values,
    wrench_stamped_from_frd,
)
from marine_tools.xauv_loop import XAUVLoop, load_scenario

SCENARIOS = Path(__file__).resolve().parents[1] / "scenarios"
CASES = ("xauv_case1_1", "xauv_case1_2", "xauv_case1_3", "xauv_case1_4", "xauv_case2")


def test_non_odometry_conversions_are_bit_exact() -> None:
    """xauv_loop skips building these messages: it relies on their round trips being exact."""
    rng = random.Random(7)
    for _ in range(200):
        f = tuple(rng.uniform(-10, 10) * 10 ** rng.randint(-12, 3) for _ in range(3))
        t = tuple(rng.uniform(-10, 10) * 10 ** rng.randint(-12, 3) for _ in range(3))
        assert frd_from_wrench_stamped(wrench_stamped_from_frd(5, f, t)) == (f, t)
        assert frd_from_twist_stamped(twist_stamped_from_frd(5, f, t)) == (f, t)
        assert values_from_vector3_stamped(vector3_stamped_from_values(5, f)) == f
        names = ("fin1", "fin2", "fin3", "fin4", "propeller")
        msg = joint_state_from_values(5, names, positions=(*f, t[0], 0.0), efforts=(0.0,) * 4 + (t[1],))
        pos = joint_values_from_message(msg, "position", names)
        assert tuple(pos[n] for n in names[:4]) == (*f, t[0])
        assert joint_values_from_message(msg, "effort", names)["propeller"] == t[1]


@pytest.mark.parametrize("name", CASES)
def test_scenario_files_have_every_node_section(name: str) -> None:
    sections = load_scenario(SCENARIOS / f"{name}.yaml")
    assert {"scenario", "plant", "guidance", "observer", "controller", "allocator", "recorder"} <= set(sections)
    assert sections["scenario"]["name"] == name
    loop = XAUVLoop(sections)       # every section validates
    assert loop.plant.config.control_period_ns == 20_000_000


def test_case2_closed_loop_converges_in_30_s() -> None:
    loop = XAUVLoop.from_file(SCENARIOS / "xauv_case2.yaml")
    rec = loop.run(30.0)
    a = rec.arrays()
    t, err = a["t"], a["errors"]
    assert abs(err[0, 1]) > 9.0                                  # starts 9 m off the path (path frame)
    late = t >= 25.0
    assert np.abs(err[late, 0]).max() < 0.1
    assert np.abs(err[late, 1]).max() < 0.2
    assert np.abs(err[late, 2]).max() < 0.01
    assert abs(err[-1, 1]) < abs(err[int(25 / 0.02), 1])        # still converging, not oscillating
    # observers: below 5 % of the disturbance amplitude (about 0.019 in Case 2) after 10 s
    obs = t >= 10.0
    assert np.abs(a["estimate"][obs, :3] - a["disturbance"][obs]).max() < 0.05 * 0.019
    # actuator limits: angle, rate, thrust
    fins = a["fins"]
    assert np.abs(fins).max() <= math.radians(35.0) + 1e-12
    assert np.abs(np.diff(fins, axis=0)).max() <= math.radians(10.0) * 0.02 + 1e-12
    assert np.abs(a["thrust"]).max() <= 6.48 + 1e-12


def test_loop_is_deterministic() -> None:
    r1 = XAUVLoop.from_file(SCENARIOS / "xauv_case1_3.yaml").run(3.0)
    r2 = XAUVLoop.from_file(SCENARIOS / "xauv_case1_3.yaml").run(3.0)
    assert r1.state == r2.state and r1.control == r2.control


def test_plant_states_include_the_final_step() -> None:
    """``plant_states`` is what a lock-step run's ``odom`` carries: t_0 .. t_N, N + 1 rows."""
    loop = XAUVLoop.from_file(SCENARIOS / "xauv_case2.yaml")
    rec = loop.run(0.2)
    t, states = rec.plant_states()
    assert states.shape == (11, 10)
    assert t[0] == 0.0 and t[-1] == pytest.approx(0.2)
    assert tuple(states[-1]) == loop.plant.state
    assert tuple(states[0]) == (1.4, 10.0, 10.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0)


def test_allocator_section_must_agree_with_the_plant() -> None:
    """The allocator node reads only its own section, so the loop does too, and checks it."""
    from marine_msgs_py.errors import ParameterError
    with pytest.raises(ParameterError, match="initial_fins"):
        XAUVLoop.from_file(SCENARIOS / "xauv_case2.yaml", plant={"initial_fins": [0.1, 0.0, 0.0, 0.0]})
