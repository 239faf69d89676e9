"""Off the paper's script with the shipped scenario as it is (README.md, "Off the paper's script"): a slow path
with the vehicle ahead, and a 0.5 m/s steady current from ahead and from the side.  Nothing is switched on
for these runs: the safeguards are the shipped defaults.  Pass criteria (the README's): the run ends without
error, the fins and the thrust stay inside their limits, and |p - p_d| stays below HOLD m over the last
HOLD_WINDOW s."""

from __future__ import annotations

import math

import numpy as np
import pytest

from marine_msgs_py import topics as T
from marine_tools.runner import run_scenario
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.evaluation import control_steps, tracking_errors

HOLD = 0.5           # m
HOLD_WINDOW = 20.0   # s, at the end of the run


def _line(speed: float, start: list[float], duration: float, current: list[float]) -> tuple[np.ndarray, np.ndarray,
                                                                                         np.ndarray, np.ndarray]:
    """(t, errors, odom, applied actuators) of ``xauv_case2`` (its disturbance, gains and safeguards) on a line
    north at ``speed`` from (0, 10, 10), started at ``start`` = (x, y, z, u, v), in the NED ``current``."""
    x, y, z, u, v = start
    record = run_scenario("xauv_case2", duration=duration, overrides={
        "guidance": {"reference.origin": [0.0, 10.0, 10.0], "reference.velocity": [speed, 0.0, 0.0],
                     "reference.amplitude": [0.0, 0.0, 0.0], "reference.frequency": [0.0, 0.0, 0.0]},
        "plant": {"initial_state": [x, y, z, 0.0, 0.0, u, v, 0.0, 0.0, 0.0], "current.velocity": current}})
    t, e = tracking_errors(record)
    steps = control_steps(record)
    return t, e, steps.array(T.ODOM), steps.array(T.ACTUATORS_APPLIED)


def _assert_inside_limits_and_holding(t: np.ndarray, e: np.ndarray, applied: np.ndarray, duration: float) -> None:
    d = load_xauv_description()
    assert t[-1] == pytest.approx(duration - 0.02)                     # ran to the end (the last control step)
    assert np.abs(applied[:, 0:4]).max() <= d.fins.max_angle + 1e-12
    assert np.abs(applied[:, 8]).max() <= d.max_thrust + 1e-12
    late = t >= t[-1] - HOLD_WINDOW
    assert np.linalg.norm(e[late], axis=1).max() < HOLD


def test_vehicle_ahead_of_a_slow_path_falls_back() -> None:
    # a path at u_d_min (1.0 m/s), the vehicle 5 m ahead: with the absolute clip u_d >= 1.0 it never drops back
    duration = 70.0
    t, e, state, applied = _line(1.0, [5.0, 10.0, 10.0, 1.0, 0.0], duration, [0.0, 0.0, 0.0])
    assert e[0, 0] == pytest.approx(5.0, abs=1e-9)
    _assert_inside_limits_and_holding(t, e, applied, duration)
    assert state[:, 5].min() >= 0.85 - 0.05                            # slower than the path, never below the floor


@pytest.mark.parametrize(("name", "current"), [("head", [-0.5, 0.0, 0.0]), ("beam", [0.0, 0.5, 0.0])])
def test_path_held_in_a_half_metre_per_second_current(name: str, current: list[float]) -> None:
    # a line north at 1.2 m/s, started 2 m off it, moving with the water sideways; the water speed stays
    # within the thrust's 2.0 m/s (the head case needs 1.7 m/s through the water)
    duration = 60.0
    t, e, state, applied = _line(1.2, [0.0, 12.0, 10.0, 1.2, current[1]], duration, current)
    _assert_inside_limits_and_holding(t, e, applied, duration)
    if name == "beam":   # it crabs: heading into the current, course along the path
        crab = -math.asin(0.5 / math.hypot(1.2, 0.5))
        assert state[-1, 4] == pytest.approx(crab, abs=0.05)


@pytest.mark.parametrize(("speed", "current"), [(1.15, [-0.35, -0.42, 0.0]), (1.2, [-0.3, 0.4, 0.0])])
def test_path_held_in_a_current_from_ahead_and_across(speed: float, current: list[float]) -> None:
    # the defect class of the off-script campaign: a 0.55 / 0.5 m/s current with an along-path part (head) and a
    # beam part on a straight line, the vehicle started 2 m off, moving with the water sideways.  Before the
    # current was estimated in NED (its along-body part too) and from the first sample on, both runs lost the
    # line by 66 m and 98 m (the Munk moments cancelled on the ground surge, the estimate's body-frame lag)
    duration = 60.0
    t, e, state, applied = _line(speed, [0.0, 12.0, 10.0, speed, current[1]], duration, current)
    _assert_inside_limits_and_holding(t, e, applied, duration)
    water = np.array([speed, 0.0]) - np.array(current[0:2])   # the water's velocity past a vehicle on the line
    crab = -math.atan2(current[1], water[0])                   # heading into the beam part, course along the line
    assert state[-1, 4] == pytest.approx(crab, abs=0.05)


def test_current_estimate_in_ned_from_the_first_sample() -> None:
    # the estimate is the NED current: started from the ground sway beyond the dead zone (no sideslip through the
    # water), exactly 0 below it, and the same whatever the heading (a steady current is steady on the ground)
    from controller_nodes.current_observer import CurrentObserver, CurrentObserverConfig
    from marine_vehicles.xauv.model import XAUVModel
    model = XAUVModel(load_xauv_description())
    config = CurrentObserverConfig.from_parameters({}, model)
    assert config is not None
    fins = (0.0, 0.0, 0.0, 0.0)
    obs = CurrentObserver(config)
    obs.step(0.0, [0.0, 0.0, 10.0, 0.0, 0.0, 1.2, 0.01, 0.0, 0.0, 0.0], fins)
    assert obs.estimate == (0.0, 0.0, 0.0)
    obs = CurrentObserver(config)
    psi = math.radians(30.0)
    body = obs.step(0.0, [0.0, 0.0, 10.0, 0.0, psi, 1.2, 0.42, 0.0, 0.0, 0.0], fins)
    assert body[1] == pytest.approx(0.4, abs=1e-12)                       # 0.42 less the 0.02 m/s dead zone
    assert obs.estimate == pytest.approx((-0.4 * math.sin(psi), 0.4 * math.cos(psi), 0.0), abs=1e-12)


def test_no_current_no_compensation() -> None:
    # without a current the estimate stays exactly 0 (the dead zone): the observer is the paper's, float for float
    def estimates(on: bool) -> list[tuple[float, ...]]:
        record = run_scenario("xauv_case2", duration=10.0, overrides={"observer": {"current_compensation": on}})
        return record.series(T.DISTURBANCE_ESTIMATE).values
    assert estimates(True) == estimates(False)
