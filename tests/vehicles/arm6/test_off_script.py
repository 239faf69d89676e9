"""FT-PP-SMC-IS off the paper's script (marine_vehicles/arm6/README.md, "Off the paper's script"): references of
ours, one test per defect class, each run in process on the exact plant to its end.

* faster helices (1.25 and 2 times the paper's speed): the wrist rode the edge of its funnel, where the
  barrier's gain G made the explicit robust term a sampled loop of gain above 2, and chattered (joint 6 up to
  170 per s over a second);
* another centre and radius at twice the speed: the same chatter from another IK path;
* joint steps to targets of ours (the arm comes to rest): smooth, inside the funnel and the limits.

Each run must stay finite and inside the torque limits, keep every joint's torque total variation
sum |d tau| / tau_max under 50 per s over every second of the run, stay inside the funnel the law prescribes
(every situation here is feasible: reachable on one IK branch, half of each limit left) and end near its
reference.  Only long-standing APIs are used, so the file also runs against an older tree.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from marine_tools.runner import run_scenario
from marine_vehicles.arm6.evaluation import ArmRun, run_of, torque_variation

#: the paper's w = 2 pi / 5 rad/s (README eq. (22))
PAPER_OMEGA = 2.0 * math.pi / 5.0
#: the tracking case's start pose (IK of the paper's helix at t = 0 +- 0.05 rad): the IK's warm start off the paper
START = [0.05, -0.037222546175, 0.812745786409, -0.05, -0.725523240213, -0.05]
TV_LIMIT = 50.0        # per s, per joint
SITUATIONS: dict[str, tuple[dict[str, Any], float]] = {
    "helix_1.25x": ({"helix.omega": 1.25 * PAPER_OMEGA}, 4.0),
    "helix_2x": ({"helix.omega": 2.0 * PAPER_OMEGA}, 3.0),
    "other_centre_radius_2x": ({"helix.centre": [0.85, -0.1, -0.3], "helix.radius": 0.08,
                                "helix.omega": 2.0 * PAPER_OMEGA, "ik.seed": START}, 3.0),
    "joint_step": ({"trajectory": "joint_step", "step.target": [0.8, 0.7, 1.5, 0.7, -1.1, 0.7]}, 2.5),
}


def _run(situation: str) -> ArmRun:
    guidance, duration = SITUATIONS[situation]
    return run_of(run_scenario("arm6_ee_track", overrides={"guidance": guidance}, duration=duration))


def _worst_second(run: ArmRun) -> np.ndarray:
    """Per joint, the largest torque total variation / tau_max over one second of the run (every 50 ms)."""
    per_second = [torque_variation(run.applied[k:k + 1001], run.torque_limit, 1.0)
                  for k in range(0, len(run.t) - 1000, 50)]
    return np.max(per_second, axis=0)


@pytest.mark.parametrize("situation", sorted(SITUATIONS))
def test_off_script_reference_runs_smooth_inside_limits_and_funnel(situation: str) -> None:
    run = _run(situation)
    assert run.t[-1] == pytest.approx(SITUATIONS[situation][1])            # ran to its end
    assert np.all(np.isfinite(run.torque)) and np.all(np.isfinite(run.q))
    assert np.all(np.abs(run.torque) <= run.torque_limit)
    worst = _worst_second(run)
    assert np.all(worst <= TV_LIMIT), f"{situation}: torque TV / tau_max per s over one second {worst.round(1)}"
    e = run.error
    assert run.lower is not None and run.upper is not None
    outside = np.sum((e <= -run.lower) | (e >= run.upper), axis=0)
    assert not outside.any(), f"{situation}: samples outside the funnel per joint {outside}"
    assert np.abs(e[run.t >= run.t[-1] - 0.5]).max() < 0.05


def test_safeguard_is_on_in_the_node_defaults_and_the_shipped_scenarios() -> None:
    from controller_nodes.ftppsmc_is import FTPPSMCConfig
    from marine_tools.scenario import load_scenario

    assert FTPPSMCConfig.from_parameters({}).implicit_above == 2.0
    for name in ("arm6_step", "arm6_ee_track"):
        assert load_scenario(name).parameters("controller")["ftppsmc.robust.implicit_above"] == 2.0
