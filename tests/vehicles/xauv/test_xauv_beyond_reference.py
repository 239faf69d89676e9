"""Beyond the paper: any parametric curve whose speed stays positive; circle, helix and lawnmower helpers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from guidance_node.path_reference import PathReference, PathReferenceConfig, circle, helix, lawnmower
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_tools.runner import run_scenario
from marine_vehicles.xauv.evaluation import tracking_errors


def _speed(s) -> float:
    return math.sqrt(s.x_dot ** 2 + s.y_dot ** 2 + s.z_dot ** 2)


def test_helix_is_accepted_and_is_the_helix() -> None:
    ref = PathReference(PathReferenceConfig.from_parameters(helix((5.0, -3.0, 10.0), 30.0, 1.5, 0.05)))
    for t in np.linspace(0.0, 300.0, 37):
        s = ref.sample(float(t))
        assert math.hypot(s.x - 5.0, s.y + 3.0) == pytest.approx(30.0, rel=1e-12)
        assert s.z == pytest.approx(10.0 + 0.05 * t, rel=1e-12)
        assert _speed(s) == pytest.approx(math.hypot(1.5, 0.05), rel=1e-12)
    s0, s1 = ref.sample(0.0), ref.sample(1.0)
    assert (s0.x, s0.y) == pytest.approx((35.0, -3.0))            # bearing 0: due north of the centre
    assert s1.y > s0.y                                            # clockwise in NED: heading east from north
    ccw = PathReference(PathReferenceConfig.from_parameters(circle((0.0, 0.0, 5.0), 10.0, 1.0, clockwise=False)))
    assert ccw.sample(1.0).y < 0.0


def test_speed_is_checked_along_the_curve_not_by_a_bound() -> None:
    # |velocity| = sum |a w| (the old rule refused it), but the speed never drops below 1 m/s
    PathReferenceConfig.from_parameters({"reference.velocity": [1.0, 0.0, 0.0], "reference.amplitude": [0.0, 10.0, 0.0],
                                         "reference.frequency": [0.0, 0.1, 0.0]})
    # x_dot = 1 + cos(0.1 t) reaches zero at t = 10 pi: refused
    with pytest.raises(ParameterError, match="min_speed"):
        PathReferenceConfig.from_parameters({"reference.velocity": [1.0, 0.0, 0.0],
                                             "reference.amplitude": [10.0, 0.0, 0.0],
                                             "reference.frequency": [0.1, 0.0, 0.0]})


def test_lawnmower_passes_its_legs_and_keeps_its_speed() -> None:
    params = lawnmower((0.0, 0.0, 10.0), 0.0, 60.0, 20.0, 4, 1.5)
    ref = PathReference(PathReferenceConfig.from_parameters(params))
    assert ref.path_minimum_speed() > 0.9 * 1.5
    pts = np.asarray(params["reference.waypoints"]).reshape(-1, 3)
    for leg_start in ((0.0, 0.0), (60.0, 0.0), (60.0, 20.0), (0.0, 20.0), (0.0, 40.0), (60.0, 60.0)):
        assert np.min(np.hypot(pts[:, 0] - leg_start[0], pts[:, 1] - leg_start[1])) < 1e-9
    assert np.all(pts[:, 1] >= -1e-9)                              # turns to starboard of north: east


def test_waypoint_reversal_has_zero_speed_and_is_refused() -> None:
    cfg = PathReferenceConfig.from_parameters({"reference.type": "path",
                                               "reference.waypoints": [0.0, 0.0, 0.0, 20.0, 0.0, 0.0, 20.0, 5.0, 0.0]})
    ref = PathReference(cfg)
    with pytest.raises(MessageRejected, match="min_speed"):
        ref.set_path([(0.0, 0.0, 0.0), (10.0, 0.0, 0.0), (0.0, 0.0, 0.0)])
    assert ref.path_minimum_speed() > 0.1                           # the old path is kept


def test_xauv_tracks_a_helix_with_the_shipped_gains() -> None:
    record = run_scenario("xauv_case2", duration=60.0, overrides={
        "guidance": helix((0.0, 0.0, 10.0), 30.0, 1.5, 0.05),
        "plant": {"initial_state": [30.0, 0.0, 10.0, 0.0, 0.5 * math.pi, 1.5, 0.0, 0.0, 0.0, 0.0]}})
    t, err = tracking_errors(record)
    assert np.abs(err[t > 30.0]).max() < 0.01
