"""Seed 001 off the paper's script: one situation per defect class runs to the end inside the vehicle's
limits and passes its criteria (marine_vehicles/target5/README.md, "Off the paper's script").

The paper's start has the target 0.1 m above and to the left of the vehicle, circling counter-clockwise and
rising; each test changes one of these.  The scenario is ``target_tracking`` with the controller's pitch
envelope at its node default (45 deg): the paper scenario widens it to 75 deg for Table 2's transient, so
that block is taken out, nothing else.  Before the envelope and the funnel widening the laws tumbled in
three of the four (peak pitch 1710, 1169 and 1710 deg; the mirrored start peaked at 64 deg).  20 s runs: the
criteria are checked after the transient, from 15 s (3 / a_i, the funnels' rate a_i = 0.2 1/s).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
import yaml

from marine_tools.runner import InProcessRun, run_scenario
from marine_tools.scenario import find_scenario, load_scenario
from marine_vehicles.target5.evaluation import tracking_metrics

DURATION = 20.0
#: The node default of the pitch envelope (deg) and the envelope's discrete overshoot allowed beyond it.
SAFE_PITCH_DEG = 45.0 + 2.0
AFTER_TRANSIENT = (15.0, math.inf)
PAPER_START = [1.25, 1.25, 100.1, 0.0, 0.5 * math.pi, 0.0, 0.0, 0.0, 0.0, 0.0]


def start(**changes: float) -> list[float]:
    """The paper's initial state with x, y, z changed."""
    state = list(PAPER_START)
    for axis, value in changes.items():
        state["xyz".index(axis)] = value
    return state


SITUATIONS: dict[str, dict[str, dict[str, Any]]] = {
    # the target 0.4 m below the vehicle (the paper: 0.1 m above), outside the Z_e funnel at t = 0
    "target_below": {"plant": {"initial_state": start(z=99.6)}},
    # the paper's start mirrored across the target's path: the target ahead and to the right
    "mirrored_start": {"plant": {"initial_state": start(x=2.75)}},
    # the target circles clockwise: at t = 0 it moves away from the vehicle's heading
    "turning_the_other_way": {"target": {"target.angular_rate": -math.pi / 10.0}},
    # the target sinks at 0.2 m/s (the paper: rises at 0.05 m/s) from 0.2 m below the vehicle
    "depth_rate_down": {"target": {"target.drift": [0.0, 0.0, 0.2]}, "plant": {"initial_state": start(z=99.8)}},
}


def off_script_scenario(tmp_path: Path) -> Path:
    """``target_tracking`` with the pitch envelope at its node default (the paper's 75 deg block removed)."""
    data = yaml.safe_load(find_scenario("target_tracking").read_text())
    data["controller"]["ros__parameters"].pop("pitch_envelope", None)
    path = tmp_path / "target_tracking_off_script.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.mark.parametrize("situation", sorted(SITUATIONS))
def test_a_situation_off_script_stays_inside_the_limits_and_passes(tmp_path: Path, situation: str) -> None:
    record = run_scenario(load_scenario(off_script_scenario(tmp_path)), duration=DURATION,
                          overrides=SITUATIONS[situation])
    m = tracking_metrics(record)
    assert m.peak_pitch_deg < SAFE_PITCH_DEG, m.peak_pitch_deg
    assert m.duration == pytest.approx(DURATION)
    from marine_vehicles.target5.evaluation import campaign_metrics

    verdict = campaign_metrics(record, AFTER_TRANSIENT)
    assert verdict["feasible"] == 1.0
    assert verdict["late_funnel_violations"] == 0.0 and verdict["late_saturated_share"] <= 0.05, verdict
    assert verdict["final_range"] < 0.2 and verdict["passed"] == 1.0, verdict


def test_an_infeasible_funnel_is_widened_warned_and_flagged(tmp_path: Path) -> None:
    """The target below starts outside the Z_e funnel: the guidance widens it (WARN with the factor, flags
    with the factors and the count, what the node publishes on diagnostics and the recorder records) and the
    controller warns while the envelope bounds the pitch torque; the widening decays back to the paper's funnel."""
    scenario = load_scenario(off_script_scenario(tmp_path)).with_overrides(
        {**SITUATIONS["target_below"], "plant": {**SITUATIONS["target_below"]["plant"], "duration": 8.0}})
    run = InProcessRun(scenario)
    guidance, controller = run.components["guidance"], run.components["controller"]
    warnings: dict[str, str] = {}
    while run.step():
        for name, component in (("guidance", guidance), ("controller", controller)):
            condition = component.condition()
            if condition is not None and condition[0] == "warn":
                warnings.setdefault(name, condition[1])
    assert warnings["guidance"].startswith("funnel widened (infeasible for the actuators): Z_e x")
    assert "pitch at its envelope (45 deg)" in warnings["controller"]
    flags = guidance.flags()
    assert int(flags["funnel_widened_steps"]) > 0
    peak = dict(item.split("=") for item in flags["funnel_widening_peak"].split())
    assert float(peak["Z_e"]) > 2.0           # 0.4 m against the funnel's 0.2 m at t = 0
    assert int(controller.flags()["pitch_envelope_steps"]) > 0
    assert any("funnel of Z_e widened" in text for level, text in guidance.events() if level == "warn")


def test_the_paper_case_is_untouched_by_the_safeguards() -> None:
    """In the paper's scenario neither safeguard acts (the golden bags replay bit for bit): no widening, no
    bounded pitch torque over the first 5 s, the transient's 70 deg peak included."""
    run = InProcessRun(load_scenario("target_tracking").with_overrides({"plant": {"duration": 5.0}}))
    run.run()
    guidance, controller = run.components["guidance"], run.components["controller"]
    assert "funnel_widened_steps" not in guidance.flags()
    assert "pitch_envelope_steps" not in controller.flags()
    assert controller.condition() == ("warn", "peak pitch above 60 deg (pitch is unregulated)")
    assert "chatter_events" not in controller.flags()
    assert "rbf_held_steps" not in controller.flags()


#: A situation of the chattering class (ours, not a campaign draw): the target circles clockwise at 0.35 rad/s
#: (1.75 m/s on its 5 m circle), the vehicle starts 0.3 m south and 0.6 m west of the paper's start, heading
#: 0.4 rad to the right of the paper's.  Before the sampled-gain limit the yaw command flipped
#: between +-6000 N m on successive steps for most of the run (a limit cycle of the 0.01 s loop).
CHATTER: dict[str, dict[str, Any]] = {"target": {"target.angular_rate": -0.35},
           "plant": {"initial_state": [0.95, 0.65, 100.1, 0.0, 0.5 * math.pi + 0.4, 0.0, 0.0, 0.0, 0.0, 0.0]}}


def _chatter_run(tmp_path: Path, *, guard: bool) -> tuple[Any, Any]:
    overrides = {**CHATTER, "controller": {"sampled_gain.enabled": guard}}
    scenario = load_scenario(off_script_scenario(tmp_path)).with_overrides(
        {**overrides, "plant": {**CHATTER["plant"], "duration": DURATION}})
    run = InProcessRun(scenario)
    record = run.run()
    return record, run.components["controller"]


def test_a_chattering_command_is_limited_and_the_run_passes(tmp_path: Path) -> None:
    """The sampled loop of the alpha channel (gain dt C (p/(k q)) |eps_dot|^(2/3) above 2) makes the yaw command
    flip between its limits; the sampled-gain limit stops the flip, the run passes its criteria, the flags
    say so; with the limit off the same situation saturates the yaw for most of the judged window."""
    from marine_vehicles.target5.evaluation import campaign_metrics

    record, controller = _chatter_run(tmp_path, guard=True)
    verdict = campaign_metrics(record, AFTER_TRANSIENT)
    assert verdict["feasible"] == 1.0 and verdict["passed"] == 1.0, verdict
    assert verdict["late_saturated_share"] == 0.0 and verdict["final_range"] < 0.3, verdict
    flags = controller.flags()
    assert int(flags["chatter_events"]) >= 1 and int(flags["sampled_gain_steps"]) > 0
    before, _ = _chatter_run(tmp_path, guard=False)
    old = campaign_metrics(before, AFTER_TRANSIENT)
    assert old["passed"] == 0.0 and old["late_saturated_share"] > 0.5, old


#: A situation of the wind-up class (ours, not a campaign draw): the target circles counter-clockwise at 0.2 rad/s
#: (1 m/s on its 5 m circle) and sinks at 0.15 m/s; the vehicle starts 1.2 m north, 1 m west and 0.2 m above the
#: paper's start, heading 0.4 rad to the right of it.  30 s, judged from 25 s (the campaign's window).  Without the
#: conditional integration the pitch envelope holds T_q while eq. (43) keeps integrating: the RBF pitch estimate
#: winds up, and beta leaves its funnel for the whole judged window (501 samples).
WIND_UP: dict[str, dict[str, Any]] = {
    "target": {"target.angular_rate": 0.2, "target.drift": [0.0, 0.0, 0.15]},
    "plant": {"duration": 30.0, "initial_state": [2.45, 0.25, 99.9, 0.0, 0.5 * math.pi + 0.4, 0.0, 0.0, 0.0, 0.0, 0.0]}}


def _wind_up_run(tmp_path: Path, *, guard: bool) -> tuple[Any, Any]:
    scenario = load_scenario(off_script_scenario(tmp_path)).with_overrides(
        {**WIND_UP, "controller": {"rbf.conditional_integration": guard}})
    run = InProcessRun(scenario)
    record = run.run()
    return record, run.components["controller"]


def test_the_rbf_estimate_does_not_wind_up_against_the_envelope(tmp_path: Path) -> None:
    """While the envelope bounds the pitch torque, eq. (43) does not move a clipped channel's weights further into
    its bound: the run passes, the flag ``rbf_held_steps`` says so; with ``rbf.conditional_integration`` off the
    same situation leaves the beta funnel after the transient (fails)."""
    from marine_vehicles.target5.evaluation import campaign_metrics

    window = (25.0, math.inf)
    record, controller = _wind_up_run(tmp_path, guard=True)
    verdict = campaign_metrics(record, window)
    assert verdict["feasible"] == 1.0 and verdict["passed"] == 1.0, verdict
    assert int(controller.flags()["rbf_held_steps"]) > 0
    before, old_controller = _wind_up_run(tmp_path, guard=False)
    old = campaign_metrics(before, window)
    assert old["passed"] == 0.0 and old["late_funnel_violations"] > 0, old
    assert "rbf_held_steps" not in old_controller.flags()
