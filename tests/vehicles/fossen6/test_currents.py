"""A described vehicle in a current (marine_vehicles/fossen6/README.md, "Currents"): the plant's water track
is the body velocity through the water, a law that reads it without a plant that publishes it is refused, and
the REMUS twin's velocity-tracking law holds its lawnmower in a steady current with the water track where on
the ground velocity it loses it."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from controller_nodes.velocity_tracking import VelocityTracking
from marine_msgs_py import topics as T
from marine_msgs_py.errors import ParameterError
from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.fossen6.model import euler_rotation
from marine_vehicles.fossen6.plant import Fossen6Plant, Fossen6PlantConfig
from marine_vehicles.fossen6.roles import CONTROLLER, pose_of

REMUS = "remus100_twin_lawnmower"


def test_the_water_track_is_the_body_velocity_through_the_water() -> None:
    start = [1.0, 2.0, 3.0, 0.1, -0.2, 2.5, 0.8, 0.1, -0.05, 0.0, 0.0, 0.0]
    current = [0.3, -0.2, 0.05]
    plant = Fossen6Plant(Fossen6PlantConfig.from_parameters({
        "vehicle_file": "remus100_twin", "initial_state": start, "current.velocity": current, "water_track": True}))
    r = np.array(euler_rotation(*start[3:6])).reshape(3, 3)               # body -> NED
    expected = np.array(start[6:9]) - r.T @ np.array(current)
    assert plant.water_velocity() == pytest.approx(tuple(expected), abs=1e-12)
    still = Fossen6Plant(Fossen6PlantConfig.from_parameters({"vehicle_file": "remus100_twin", "initial_state": start}))
    assert still.water_velocity() == tuple(still.state[7:10])             # no current: the ground velocity itself


def test_a_law_reading_a_water_track_the_plant_does_not_publish_is_refused() -> None:
    # in lock-step the controller would wait for dvl/water_track forever: refused when the scenario is loaded
    with pytest.raises(ParameterError, match="the controller reads dvl/water_track .* set the plant's water_track"):
        load_scenario(REMUS).with_overrides({"plant": {"water_track": False}})


def _lawnmower(current: list[float], water_track: bool) -> tuple[np.ndarray, np.ndarray]:
    base = load_scenario(REMUS)
    start = list(base.resolved("plant")["initial_state"])
    start[6:9] = [start[6] + current[0], current[1], current[2]]          # moving with the water
    record = run_scenario(base, overrides={
        "plant": {"current.velocity": current, "initial_state": start, "water_track": water_track},
        "controller": {"water_velocity_input": water_track}})
    t, (state, reference) = record.aligned(T.ODOM, T.REFERENCE)
    return t, np.linalg.norm(state[:, 0:3] - reference[:, 0, 0:3], axis=1)


@pytest.mark.parametrize("current", [[-0.3, 0.0, 0.0], [0.0, 0.3, 0.0], [0.2, -0.2, 0.0]],
                         ids=["head", "beam", "following-quarter"])
def test_the_lawnmower_is_held_in_a_current_with_the_water_track(current: list[float]) -> None:
    # a steady current of 0.3 m/s (0.28 on the quarter) against a path at 1 m/s: on the ground velocity the model's
    # Munk moment and damping are those of the wrong water speed and the heading loop goes unstable
    t, error = _lawnmower(current, water_track=True)
    assert t[-1] == pytest.approx(170.0)
    assert np.max(error[t >= 150.0]) < 0.5              # back on the last leg
    assert np.max(error[t >= 50.0]) < 5.0               # the turns' overshoot stays within half the leg spacing
    t, ground = _lawnmower(current, water_track=False)
    assert np.max(ground[t >= 50.0]) > 5.0              # the law on the ground velocity loses the path


def test_a_water_track_without_lock_falls_back_to_the_ground_velocity_with_a_warning() -> None:
    def controller() -> Any:
        return CONTROLLER.build(load_scenario(REMUS).resolved("controller"))

    state = (0.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.1, 0.05, 0.0, 0.0, 0.01, 0.02)
    inputs = {"odom": state, "command": (1.0, 0.0, 0.05), "rate": (0.0, 0.0, 0.0)}
    locked, lost = controller(), controller()
    ground = VelocityTracking(locked.law.config)
    out = locked.step(0, {**inputs, "water_track": (0, True, (0.9, 0.05, 0.0), (0.0,) * 3)})
    assert locked.condition() is None
    assert out["wrench"] != ground.step(0, eta=pose_of(state), nu=state[7:13], command=inputs["command"],
                                        command_rate=inputs["rate"]).wrench
    out = lost.step(0, {**inputs, "water_track": (0, False, (0.0, 0.0, 0.0), (0.0,) * 3)})
    assert lost.condition() == ("warn", "dvl/water_track has no lock: the law's model is on the ground velocity")
    assert out["wrench"] == VelocityTracking(lost.law.config).step(
        0, eta=pose_of(state), nu=state[7:13], command=inputs["command"], command_rate=inputs["rate"]).wrench
