"""Issue 18 item 1: u_d bounds relative to the path speed let a vehicle ahead of the reference fall back."""

from __future__ import annotations

import numpy as np
import pytest

from guidance_node.xauv_guidance import XAUVGuidance, XAUVGuidanceConfig
from marine_msgs_py.errors import ParameterError
from marine_tools.xauv_loop import XAUVLoop


def _line_ahead(speed: float, lead: float, duration: float, **guidance: object) -> dict[str, np.ndarray]:
    """Case 2 scenario (disturbances, gains) on a straight line at ``speed``, the vehicle ``lead`` m ahead."""
    ref = {"reference.type": "parametric", "reference.origin": [0.0, 10.0, 10.0],
           "reference.velocity": [speed, 0.0, 0.0], "reference.amplitude": [0.0, 0.0, 0.0],
           "reference.frequency": [0.0, 0.0, 0.0]}
    loop = XAUVLoop.from_file("scenarios/xauv_case2.yaml", guidance={**ref, **guidance},
                              plant={"initial_state": [lead, 10.0, 10.0, 0.0, 0.0, speed, 0.0, 0.0, 0.0, 0.0]})
    return loop.run(duration).arrays()


@pytest.mark.parametrize("speed", [1.0, 1.8])
def test_vehicle_ahead_falls_back_on_slow_and_fast_paths(speed: float) -> None:
    rec = _line_ahead(speed, 5.0, 60.0, speed_bounds="relative_to_path")
    x_e = rec["errors"][:, 0]
    assert x_e[0] == pytest.approx(5.0, abs=1e-6)
    assert abs(x_e[-1]) < 0.01                              # converged along the path
    assert rec["state"][:, 5].min() >= 0.6 * speed - 0.05   # never slower than the relative floor allows
    assert np.abs(rec["errors"][-500:, 1:3]).max() < 0.02   # cross-track and depth held meanwhile


def test_relative_bounds_follow_the_path_speed_and_keep_the_fin_floor() -> None:
    g = XAUVGuidance(XAUVGuidanceConfig.from_parameters({"speed_bounds": "relative_to_path"}))
    assert g.relative_speed_bounds(1.0) == pytest.approx((0.6, 1.6))
    assert g.relative_speed_bounds(1.8) == pytest.approx((1.08, 2.0))     # u_d_max caps the upper bound
    assert g.relative_speed_bounds(0.3) == pytest.approx((0.5, 0.5))      # u_d_floor: fin authority
    with pytest.raises(ParameterError, match="speed_bounds"):
        XAUVGuidanceConfig.from_parameters({"speed_bounds": "loose"})
    with pytest.raises(ParameterError, match="u_d_floor"):
        XAUVGuidanceConfig.from_parameters({"u_d_floor": 3.0})
