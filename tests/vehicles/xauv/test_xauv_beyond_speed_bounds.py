"""Beyond the paper: u_d bounds relative to the path speed (the default) let a vehicle ahead of the reference fall
back; on paths faster than u_d_min / speed_ratio_min they are the absolute clip."""

from __future__ import annotations

import numpy as np
import pytest

from guidance_node.ftlos import FTLOSGuidance, FTLOSGuidanceConfig
from marine_msgs_py import topics as T
from marine_msgs_py.errors import ParameterError
from marine_tools.runner import run_scenario
from marine_vehicles.xauv.evaluation import control_steps, tracking_errors


def _line_ahead(speed: float, lead: float, duration: float, current: tuple[float, float] = (0.0, 0.0),
                **guidance: object) -> tuple[np.ndarray, np.ndarray]:
    """(errors, odom) of the Case 2 scenario (disturbances, gains) on a straight line north at ``speed``, the
    vehicle ``lead`` m ahead, in a steady ``current`` (north, east; m/s, the vehicle starting with the water
    sideways), on the control steps."""
    ref = {"reference.type": "parametric", "reference.origin": [0.0, 10.0, 10.0],
           "reference.velocity": [speed, 0.0, 0.0], "reference.amplitude": [0.0, 0.0, 0.0],
           "reference.frequency": [0.0, 0.0, 0.0]}
    record = run_scenario("xauv_case2", duration=duration, overrides={
        "guidance": {**ref, **guidance},
        "plant": {"initial_state": [lead, 10.0, 10.0, 0.0, 0.0, speed, current[1], 0.0, 0.0, 0.0],
                  "current.velocity": [current[0], current[1], 0.0]}})
    return tracking_errors(record)[1], control_steps(record).array(T.ODOM)


@pytest.mark.parametrize("speed", [1.0, 1.8])
def test_vehicle_ahead_falls_back_on_slow_and_fast_paths(speed: float) -> None:
    errors, state = _line_ahead(speed, 5.0, 60.0, speed_bounds="relative_to_path")
    x_e = errors[:, 0]
    assert x_e[0] == pytest.approx(5.0, abs=1e-6)
    assert abs(x_e[-1]) < 0.01                              # converged along the path
    assert state[:, 5].min() >= min(1.0, 0.85 * speed) - 0.05   # never slower than the lower clip allows
    assert np.abs(errors[-500:, 1:3]).max() < 0.02          # cross-track and depth held meanwhile


def test_vehicle_ahead_falls_back_while_crabbing_across_a_following_current() -> None:
    # ours: 0.49 m/s across and 0.30 m/s along a 0.93 m/s line; the vehicle crabs about 30 deg into the current,
    # so its surge is below its speed along the path and a clip on the surge at 0.85 U_p held it ahead (the lead
    # grew from 3 m to 4.8 m in 60 s); the clip on the surge that holds U_p lets it fall back
    errors, _ = _line_ahead(0.93, 3.0, 60.0, current=(0.30, 0.49))
    assert errors[0, 0] == pytest.approx(3.0, abs=1e-6)
    assert np.abs(errors[-1250:, 0]).max() < 0.1           # fallen back within 35 s, held over the last 25 s
    assert np.abs(errors[-1]).max() < 0.05                 # and on the path at the end


def test_relative_bounds_follow_the_path_speed_and_keep_the_fin_floor() -> None:
    g = FTLOSGuidance(FTLOSGuidanceConfig.from_parameters({}))
    assert g.config.speed_bounds == "relative_to_path"                    # the default
    assert g.relative_speed_bounds(1.0) == pytest.approx((0.85, 1.6))     # below u_d_min: a vehicle ahead falls back
    assert g.relative_speed_bounds(1.2)[0] == 1.0                         # Case 1's path: the absolute lower clip
    assert g.relative_speed_bounds(1.8) == pytest.approx((1.0, 2.0))      # u_d_max caps the upper bound
    assert g.relative_speed_bounds(0.3) == pytest.approx((0.5, 0.5))      # u_d_floor: fin authority
    with pytest.raises(ParameterError, match="speed_bounds"):
        FTLOSGuidanceConfig.from_parameters({"speed_bounds": "loose"})
    with pytest.raises(ParameterError, match="u_d_floor"):
        FTLOSGuidanceConfig.from_parameters({"u_d_floor": 3.0})
