"""The seed 003 laws off the paper's script (marine_vehicles/uvms/README.md, "Saturation safeguards", "Pass
criteria"): situations of ours that the actuators cannot follow in the law's time, one per defect class, run
from the paper's set-point scenario at the controller's node defaults (the safeguards on) with only the
reference changed: each runs to its end inside the limits, never near the divergence rule, and passes the
vehicle's criteria.  Without the safeguards (the paper's law, the shipped paper cases) the far set points spin
the base up (|e| beyond 50 rad) and the larger curve loses its joints for most of the run.  The cores' checks:
the base force reacts to the joint torque the limits let through, and the integral stops against the limit."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from marine_tools.record import RunRecord
from marine_tools.runner import run_scenario
from marine_tools.scenario import Scenario, load_scenario, scenario_from_text
from marine_vehicles.uvms.description import load_uvms_description, model_from_paper
from marine_vehicles.uvms.evaluation import feasibility, pass_figures, run_of
from marine_vehicles.uvms.model import UVMSModel

#: Situation -> (guidance overrides, paper order; duration s).
SITUATIONS: dict[str, tuple[dict[str, Any], float]] = {
    "far set point, saturating": ({"offset": [0.69, -0.32, -0.03, 2.83, -7.03]}, 8.0),
    "far set point, other signs": ({"offset": [-0.1, 0.9, -1.32, -2.88, 4.8]}, 8.0),
    "the paper's curve at 1.5x its amplitude": ({"offset": [0.0, 0.0, 1.0, 0.0, 0.0],
                                                 "sin_amplitude": [0.0, 1.5, 0.0, 1.5, 0.0],
                                                 "cos_amplitude": [1.5, 0.0, -1.5, 0.0, 1.5],
                                                 "frequency": 3.141592653589793, "time_scale": 0.25}, 10.0),
}
#: The controller entries that are not node defaults in the shipped paper case (its paper's-setting switches and
#: the limits it writes out, the defaults' values).
_NOT_DEFAULT = ("governor", "governor_share", "joint_saturation", "max_thrust", "max_joint_torque")

DESCRIPTION = load_uvms_description()
NOMINAL = UVMSModel(DESCRIPTION, scale=0.85)


def _at_node_defaults(name: str, method: str) -> Scenario:
    """The shipped paper case ``name`` with its controller at the node defaults (its gains kept)."""
    base = load_scenario(name)
    tree = yaml.safe_load(base.text)
    controller = tree["controller"]["ros__parameters"]
    for key in _NOT_DEFAULT:
        controller.pop(key, None)
    controller.get(method, {}).pop("saturation_anti_windup", None)
    return scenario_from_text(yaml.safe_dump(tree, sort_keys=False), path=Path(f"{name}.yaml"))


def _run(method: str, situation: str) -> tuple[RunRecord, float]:
    guidance, duration = SITUATIONS[situation]
    name = "uvms_setpoint" if method == "msismc" else "uvms_setpoint_smc"
    return run_scenario(_at_node_defaults(name, method), overrides={"guidance": guidance}, duration=duration), duration


@pytest.mark.parametrize("situation", sorted(SITUATIONS))
def test_msismc_off_script_runs_to_the_end_and_passes(situation: str) -> None:
    record, duration = _run("msismc", situation)
    run = run_of(record)
    assert feasibility(run, record)["feasible"] == 1.0        # the situation is inside workspace and joint ranges
    assert run.t[-1] == pytest.approx(duration)                # ran to the end
    figures = pass_figures(run, record)
    start = float(np.max(np.abs(run.error[0])))
    assert figures["diverged"] == 0.0 and float(np.max(np.abs(run.error))) <= start + 1.0   # no spin-up
    assert figures["within_limits"] == 1.0, figures
    assert figures["passed"] == 1.0, figures


def test_smc_off_script_runs_to_the_end_inside_the_limits() -> None:
    """SMC (stateless: no windup) with the same safeguards: the far set point runs to the end, never diverging,
    inside the limits, and settles (its steady errors are its boundary-layer floor, README.md)."""
    record, duration = _run("smc", "far set point, saturating")
    run = run_of(record)
    assert run.t[-1] == pytest.approx(duration)
    figures = pass_figures(run, record)
    assert figures["diverged"] == 0.0 and figures["within_limits"] == 1.0 and figures["settled"] == 1.0, figures


def _state(paper: list[float]) -> np.ndarray:
    return model_from_paper(np.array(paper))


def _laws(params: dict[str, object], off: dict[str, object]) -> tuple[Any, Any, Any]:
    """The MS-ISMC core with the shipped limits (500 N, 20 N m), the same with ``off``, and the limits."""
    from controller_nodes.multibody_laws import make_law
    from marine_vehicles.uvms.actuation import UVMSActuatorAuthority

    limits = UVMSActuatorAuthority(DESCRIPTION, 500.0, 20.0)
    return make_law("msismc", params, NOMINAL, limits), make_law("msismc", {**params, **off}, NOMINAL, limits), limits


def test_the_base_force_reacts_to_the_joint_torque_the_limits_let_through() -> None:
    """A joint error that asks beyond 20 N m: the command holds the joint at its limit and the base's force is the
    one that gives the base its commanded acceleration with that torque (the nominal forward dynamics of the
    command accelerate the base as commanded); the paper's inverse dynamics would not."""
    q, v = _state([0.3, 0.5, -0.4, 1.0, -1.0]), _state([0.2, -0.5, 1.0, 0.1, -0.2])
    x = {"position": q, "velocity": v, "reference_position": q + _state([0.0, 2.0, -2.0, 0.0, 0.0]),
         "reference_velocity": v, "reference_acceleration": np.zeros(5)}
    params = {"msismc.kp": [40.0], "msismc.ki": [1000.0], "msismc.kd": [1.0], "msismc.rho": [5.0],
              "msismc.phi": [0.1], "governor": False}
    guarded, paper, limits = _laws(params, {"joint_saturation": False})
    out, demand = guarded.step(0, **x).tau, paper.step(0, **x).tau
    assert np.all(np.abs(demand[3:5]) > 20.0) and np.all(np.abs(out[3:5]) == 20.0)
    assert np.array_equal(np.sign(out[3:5]), np.sign(demand[3:5]))
    # the base is on its reference (e = e_dot = 0, int e = 0): its commanded acceleration is 0
    assert np.allclose(NOMINAL.forward_dynamics(q, v, out)[0:3], 0.0, atol=1e-9)
    held = np.clip(demand, -limits.direct, limits.direct)       # the paper's demand as the limits deliver it
    assert np.max(np.abs(NOMINAL.forward_dynamics(q, v, held)[0:3])) > 1.0


def test_the_integral_stops_while_the_limits_refuse_its_force() -> None:
    """Saturation anti-windup: while joint 1's demand is beyond its limit the way its error pushes, its int e
    does not grow; without the safeguard it grows with the error."""
    q, v = _state([0.0, 0.0, 0.0, 0.0, 0.0]), np.zeros(5)
    e = _state([0.0, 2.0, 0.0, 0.0, 0.0])
    x = {"position": q, "velocity": v, "reference_position": q + e, "reference_velocity": v,
         "reference_acceleration": np.zeros(5)}
    params = {"msismc.kp": [40.0], "msismc.ki": [1000.0], "msismc.kd": [1.0], "msismc.rho": [5.0],
              "msismc.phi": [0.1], "governor": False}
    guarded, plain, _ = _laws(params, {"msismc.saturation_anti_windup": False})
    for k in range(5):
        guarded.step(k * 2_000_000, **x)
        plain.step(k * 2_000_000, **x)
    assert guarded.refused[3] * e[3] > 0.0
    assert guarded.integral[3] == 0.0
    assert plain.integral[3] == pytest.approx(4 * 0.002 * e[3], rel=1e-12)
