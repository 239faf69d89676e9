"""The feasibility monitor (marine_msgs_py/feasibility.py; docs/FAULTS.md, "Feasibility monitor"): sustained
actuator saturation as a WARN naming the actuator, the same figure from the recorded commands."""

from __future__ import annotations

import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.parameter import Parameter

from marine_msgs_py.component_node import ComponentNode
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.feasibility import ActuatorLimits, SaturationMonitor, longest_saturation
from marine_tools.evaluate import evaluate_record
from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario

STEP = 10_000_000          # 10 ms
LIMITS = ActuatorLimits.symmetric("command", ("a", "b"), (1.0, 2.0), lambda value: value)


def test_an_actuator_at_its_limit_for_the_sustain_time_is_reported_then_released() -> None:
    monitor = SaturationMonitor(LIMITS, sustain_s=0.5)
    for k in range(50):                                   # 0.49 s at the limit: not yet
        monitor.update(k * STEP, (1.0, 0.0))
    assert monitor.condition() is None and monitor.warnings == 0 and monitor.events() == []
    monitor.update(50 * STEP, (1.0, 0.0))                 # 0.50 s
    level, text = monitor.condition()
    assert level == "warn" and "actuator a at its limit" in text and "actuator b" not in text
    assert monitor.events()[0][0] == "warn" and monitor.flags()["saturated_actuators"] == "a"
    monitor.update(51 * STEP, (0.5, -2.0))                # a released, b just reached its lower limit
    assert monitor.condition() is None and monitor.events() == [("info", "actuator a off its limit again")]
    assert monitor.flags() == {"saturated_actuators": "none", "saturation_warnings": "1",
                               "longest_saturation_s": "0.500"}


def test_limits_and_monitor_settings_are_checked() -> None:
    with pytest.raises(ParameterError, match="lower limit 1.0 must be below upper"):
        ActuatorLimits("command", ("a",), (1.0,), (1.0,), lambda v: v)
    with pytest.raises(ParameterError, match="1 names, 2 lower"):
        ActuatorLimits("command", ("a",), (0.0, 0.0), (1.0,), lambda v: v)
    with pytest.raises(ParameterError, match="sustain_s"):
        SaturationMonitor(LIMITS, sustain_s=0.0)


def test_the_recorded_figure_is_the_monitors() -> None:
    stamps = [k * STEP for k in range(300)]
    values = [(1.0 if 100 <= k < 250 else 0.2, 0.0) for k in range(300)]
    times, warnings = longest_saturation(LIMITS, stamps, values)
    assert times == {"a": pytest.approx(1.49), "b": 0.0} and warnings == 1


def _bluerov2_in(current: float):
    return load_scenario("bluerov2_station").with_overrides({"plant": {"current.velocity": [current, 0.0, 0.0]}})


def test_a_current_the_thrusters_cannot_hold_is_flagged_and_the_shipped_case_is_not() -> None:
    shipped = evaluate_record(run_scenario(_bluerov2_in(0.1), duration=20.0)).feasibility
    strong = evaluate_record(run_scenario(_bluerov2_in(2.5), duration=20.0)).feasibility
    assert shipped["sustained_saturation"] == 0.0
    assert strong["sustained_saturation"] == 1.0 and strong["longest_saturation_s"] > 5.0


@pytest.mark.ros
def test_the_allocator_node_warns_naming_the_saturated_thrusters(context) -> None:
    scenario = load_scenario("bluerov2_station")
    params = [Parameter(k, value=v) for k, v in scenario.parameters("allocator").items() if k != "use_sim_time"]
    node = ComponentNode("allocator", vehicle="fossen6", context=context, parameter_overrides=params)
    try:
        demand = (1e4, 0.0, 0.0, 0.0, 0.0, 0.0)            # far beyond the thrusters
        for k in range(120):
            node.on_inputs(k * STEP, {"wrench": demand})
        level, text = node.health_level()
        assert level == DiagnosticStatus.WARN and "at its limit" in text, text
        assert node.health.flags["saturation_warnings"] != "0"
        assert node.health.flags["saturated_actuators"] != "none"
    finally:
        node.destroy_node()


def test_a_wrench_controller_with_limits_names_its_dofs_and_its_start_up_is_flagged() -> None:
    """Seed 004's vehicle has no allocator: with a limit on every DOF the controller's wrench is the command a
    driver receives.  The paper gives none (the shipped scenarios: no actuators, no figures); at 500 N / N m the
    start from the paper's 0.5 m error keeps an axis at its limit for more than the monitor's 1 s."""
    from marine_tools.components import build_components

    limited = {"plant": {"max_wrench": [500.0] * 5}, "controller": {"max_wrench": [500.0] * 5}}
    _, _, components = build_components(load_scenario("rov5_ndob").with_overrides(limited))
    actuators = components["controller"].actuators
    assert actuators is not None and actuators.names == ("X", "Y", "Z", "M", "N") and actuators.upper == (500.0,) * 5
    _, _, shipped = build_components(load_scenario("rov5_ndob"))
    assert shipped["controller"].actuators is None
    figures = evaluate_record(run_scenario("rov5_ndob", duration=4.0, overrides=limited)).feasibility
    assert figures["sustained_saturation"] == 1.0 and figures["longest_saturation_s"] > 1.0
    assert evaluate_record(run_scenario("rov5_ndob", duration=1.0)).feasibility == {}
