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


#: The vehicle with a DVL that also gives its water track, read by the observer and the allocator.
WATER_TRACK = {"plant": {"water_track": True}, "observer": {"water_velocity_input": True},
               "allocator": {"water_velocity_input": True}}


def _line(speed: float, start: list[float], duration: float, current: list[float], *, water_track: bool = False
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(t, errors, odom, applied actuators) of ``xauv_case2`` (its disturbance, gains and safeguards) on a line
    north at ``speed`` from (0, 10, 10), started at ``start`` = (x, y, z, u, v), in the NED ``current``; with
    ``water_track`` the vehicle measures its velocity through the water (:data:`WATER_TRACK`)."""
    x, y, z, u, v = start
    overrides: dict[str, dict[str, object]] = {
        "guidance": {"reference.origin": [0.0, 10.0, 10.0], "reference.velocity": [speed, 0.0, 0.0],
                     "reference.amplitude": [0.0, 0.0, 0.0], "reference.frequency": [0.0, 0.0, 0.0]},
        "plant": {"initial_state": [x, y, z, 0.0, 0.0, u, v, 0.0, 0.0, 0.0], "current.velocity": current}}
    if water_track:
        for section, values in WATER_TRACK.items():
            overrides.setdefault(section, {}).update(values)
    record = run_scenario("xauv_case2", duration=duration, overrides=overrides)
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


@pytest.mark.parametrize(("speed", "start", "current"), [
    (1.05, [1.4, 10.3, 12.2, 1.05, -0.33], [-0.5, -0.33, 0.0]),    # from ahead and across, 1.6 m/s through the water
    (1.0, [2.0, 9.0, 8.5, 1.0, 0.47], [0.37, 0.47, 0.0]),          # from behind and across, 0.8 m/s through it
    (0.9, [2.0, 9.0, 10.0, 0.9, -0.45], [0.36, -0.45, 0.0]),       # from behind and across, 0.7 m/s through it
])
def test_path_held_with_the_water_track_where_the_estimate_cannot_learn_the_along_path_current(
        speed: float, start: list[float], current: list[float]) -> None:
    # the campaign's two remaining classes, on a line that never turns, so the along-body current is not
    # observable (README, "Off the paper's script"): without the water track the first run stops with a
    # non-finite wrench (fins scheduled on the ground surge at 2.3 times their lift, the Munk moments of the
    # wrong water speed) and the others miss by 0.62 and 1.23 m; the measured current holds all three
    duration = 60.0
    t, e, _, applied = _line(speed, start, duration, current, water_track=True)
    _assert_inside_limits_and_holding(t, e, applied, duration)


def test_water_track_without_a_current_is_the_paper_case() -> None:
    # no current: the water track reads the ground velocity, the measured current is exactly 0 and every
    # estimate and command is the paper case's, float for float
    def run(water_track: bool) -> dict[str, list[object]]:
        overrides = WATER_TRACK if water_track else {}
        record = run_scenario("xauv_case2", duration=10.0, overrides=overrides)
        return {topic: record.series(topic).values for topic in record.topics if topic != "dvl/water_track"}
    assert run(True) == run(False)


def test_current_measured_from_the_water_track() -> None:
    # V = R (nu - nu_r): the NED current of one water-track sample, whatever the attitude
    from controller_nodes.current_observer import CurrentObserver, CurrentObserverConfig
    from marine_vehicles.xauv.model import XAUVModel
    from plant_sim_node.ocean_current import relative_velocity
    config = CurrentObserverConfig.from_parameters({}, XAUVModel(load_xauv_description()))
    assert config is not None
    current = (-0.4, 0.3, 0.05)
    state = [0.0, 0.0, 10.0, 0.3, -2.0, 1.2, 0.1, -0.05, 0.02, 0.1]
    nu_r = relative_velocity(state, state[5:10], current)
    obs = CurrentObserver(config)
    body = obs.measure(state, nu_r[0:3])
    assert obs.estimate == pytest.approx(current, abs=1e-12)
    assert body == pytest.approx(tuple(state[5 + i] - nu_r[i] for i in range(3)), abs=1e-15)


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


@pytest.mark.parametrize("reader", ["observer", "allocator"])
def test_reading_a_water_track_the_plant_does_not_publish_is_refused(reader: str) -> None:
    # the reader would wait for dvl/water_track forever in lock-step: the scenario is refused when loaded
    from marine_msgs_py.errors import ParameterError
    from marine_tools.scenario import load_scenario
    with pytest.raises(ParameterError, match=f"the {reader} read dvl/water_track .* set the plant's water_track"):
        load_scenario("xauv_case2").with_overrides({reader: {"water_velocity_input": True}})
