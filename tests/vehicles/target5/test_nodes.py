"""Node tests of the seed 001 nodes (the generic plant, reference, guidance and controller nodes of vehicle
``target5``), each with its own rclpy Context; callbacks are called directly.

The four nodes wired through an in-memory FIFO bus must reproduce the in-process run bit for bit; then
bad input per node: NaN/Inf, wrong frames, stale or backward stamps, a sway demand, a target that jumps
or goes silent (hold station, then zero thrust), invalid gains at start-up.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from node_bus import Bus, capture, overrides

from guidance_node.target_monitor import TARGET_HOLD, TARGET_TRACKING, TARGET_ZERO_THRUST
from marine_msgs_py.channels import wrench_message_from_5
from marine_msgs_py.component_node import ComponentNode
from marine_msgs_py.conversions import ns_from_time, odometry_from_state5, state5_from_odometry
from marine_msgs_py.errors import ParameterError
from marine_tools.runner import InProcessRun
from marine_tools.scenario import load_scenario
from marine_vehicles.target5.topics import (
    errors_message,
    target_odometry_from_ned,
    transformed_from_message,
    transformed_message,
    wrench4_from_message,
    wrench_message_from_4,
)
from plant_sim_node.plant_node import PlantNode

pytestmark = pytest.mark.ros

DT = 10_000_000
plant_node = functools.partial(PlantNode, "plant", vehicle="target5")
target_node = functools.partial(ComponentNode, "reference", vehicle="target5")
guidance_node = functools.partial(ComponentNode, "guidance", vehicle="target5")
controller_node = functools.partial(ComponentNode, "controller", vehicle="target5")


def section(name: str, node: str) -> dict[str, Any]:
    return {k: v for k, v in load_scenario(name).parameters(node).items() if k != "use_sim_time"}


def in_process(scenario: str, duration: float) -> InProcessRun:
    """The scenario run in process to ``duration`` (its record and its components' final state)."""
    run = InProcessRun(load_scenario(scenario).with_overrides({"plant": {"duration": duration}}))
    run.run()
    return run


def wire(context: Any, scenario: str, duration: float, *, guidance: dict[str, Any] | None = None,
         target_silent_from: int | None = None) -> tuple[Bus, dict[str, Any]]:
    """The scenario's four nodes on one Bus; ``target_silent_from``: the target node stops answering
    odom from that stamp on (as if killed)."""
    plant_params = section(scenario, "plant")
    plant_params["duration"] = duration
    nodes = {
        "plant": plant_node(context=context, parameter_overrides=overrides(plant_params)),
        "target": target_node(context=context, parameter_overrides=overrides(section(scenario, "target"))),
        "guidance": guidance_node(context=context, parameter_overrides=overrides({**section(scenario, "guidance"),
                                                                                  **(guidance or {})})),
        "controller": controller_node(context=context, parameter_overrides=overrides(section(scenario, "controller"))),
    }
    bus = Bus()
    plant, target, guide, controller = (nodes[k] for k in ("plant", "target", "guidance", "controller"))
    for pub, topic in ((plant._output_pubs["odom"], "odom"), (plant._output_pubs["truth"], "disturbance/truth"),
                       (plant._clock_pub, "/clock"), (plant._applied_pubs["applied"], "wrench/applied"),
                       (target._output_publishers["target"], "target/odom"),
                       (guide._output_publishers["errors"], "target_tracking/errors"),
                       (guide._output_publishers["funnel"], "target_tracking/funnel"),
                       (guide._output_publishers["transformed"], "target_tracking/transformed"),
                       (controller._output_publishers["wrench"], "wrench/command")):
        bus.attach(pub, topic)
    if target_silent_from is None:
        bus.subscribe("odom", functools.partial(target.receive, "odom"))
    else:
        bus.subscribe("odom", lambda msg: ns_from_time(msg.header.stamp) < target_silent_from
                      and target.receive("odom", msg))
    bus.subscribe("odom", functools.partial(guide.receive, "odom"))
    bus.subscribe("odom", functools.partial(controller.receive, "odom"))
    bus.subscribe("target/odom", functools.partial(guide.receive_soft, "target"))
    bus.subscribe("target_tracking/errors", functools.partial(controller.receive, "errors"))
    bus.subscribe("target_tracking/transformed", functools.partial(controller.receive, "transformed"))
    bus.subscribe("wrench/command", plant.on_command)
    return bus, nodes


@pytest.mark.parametrize("scenario", ["target_tracking", "target_tracking_tsmc"])
def test_nodes_chained_equal_in_process_run(context, scenario):
    duration = 0.5
    bus, nodes = wire(context, scenario, duration)
    try:
        nodes["plant"]._publish_and_await()
        bus.pump()
        assert nodes["plant"].done.done() and nodes["plant"].done.result() == 0
        run = in_process(scenario, duration)
        record = run.record
        assert record is not None
        odoms = bus.log["odom"]
        assert len(odoms) == len(record.stamps("odom")) == 51
        assert [ns_from_time(m.header.stamp) for m in odoms] == list(record.stamps("odom"))
        np.testing.assert_array_equal([state5_from_odometry(m) for m in odoms], record.array("odom"))
        np.testing.assert_array_equal([wrench4_from_message(m) for m in bus.log["wrench/command"]],
                                      record.array("wrench/command"))
        np.testing.assert_array_equal([wrench4_from_message(m) for m in bus.log["wrench/applied"]],
                                      record.array("wrench/applied"))
        np.testing.assert_array_equal([list(m.position) for m in bus.log["target_tracking/errors"]],
                                      [values for values, _ in record.values("target_tracking/errors")])
        assert nodes["plant"].plant.state == run.plant.clock.state
        for node in nodes.values():
            assert node.health.total_rejected == 0, (node.get_name(), node.health.last_reason)
    finally:
        for node in nodes.values():
            node.destroy_node()


@pytest.mark.parametrize("silent_from_step", [30, 0])
def test_lockstep_silent_target_ends_in_zero_thrust_instead_of_stalling(context, silent_from_step):
    """The target node stops answering at step 30 (killed) or never answers (never started): the step
    waits for it once (the grace timer's callback, called here when nothing else can move), then the
    run goes on with the held target: tracking (extrapolated) -> hold station after stale_after ->
    zero thrust after fail_safe_after (sim time), WARN and ERROR diagnostics, late steps counted."""
    duration, stale, fail_safe = 1.0, 0.1, 0.3
    bus, nodes = wire(context, "target_tracking", duration, target_silent_from=silent_from_step * DT,
                      guidance={"target.stale_after": stale, "target.fail_safe_after": fail_safe})
    plant, guidance = nodes["plant"], nodes["guidance"]
    diagnostics = capture(guidance._diagnostics_pub)
    try:
        plant._publish_and_await()
        bus.pump()
        waits = 0
        while not plant.done.done():
            assert guidance.soft_wait_ns is not None and waits < 2    # the only thing the loop waits for
            guidance.on_grace_expired("target")                        # target.lockstep_grace ran out
            waits += 1
            bus.pump()
        assert plant.done.result() == 0 and waits == 1
        steps = int(round(duration * 1e9 / DT)) + 1
        codes = [transformed_from_message(m)[4] for m in bus.log["target_tracking/transformed"]]
        commands = [wrench4_from_message(m) for m in bus.log["wrench/command"]]
        assert len(codes) == len(commands) == steps
        if silent_from_step:
            last = silent_from_step - 1                            # the last target sample's step
            hold_from, zero_from = last + round(stale * 1e9 / DT) + 1, last + round(fail_safe * 1e9 / DT) + 1
        else:
            hold_from = zero_from = 0                              # no target ever: zero thrust at once
        assert codes == ([TARGET_TRACKING] * hold_from + [TARGET_HOLD] * (zero_from - hold_from)
                         + [TARGET_ZERO_THRUST] * (steps - zero_from))
        assert all(c == (0.0, 0.0, 0.0, 0.0) for c in commands[zero_from:])
        assert all(c != (0.0, 0.0, 0.0, 0.0) for c in commands[:hold_from])
        record = in_process("target_tracking", duration).record
        assert record is not None
        np.testing.assert_array_equal(np.reshape(commands[:silent_from_step], (-1, 4)),
                                      record.array("wrench/command")[:silent_from_step])
        late = steps - silent_from_step
        assert guidance.component.late_steps == late and guidance.health.flags["late_target_steps"] == str(late)
        assert guidance.health.flags["target_silent"] == "true"
        levels = {(ns_from_time(d.header.stamp), d.status[0].level) for d in diagnostics}
        assert (zero_from * DT, DiagnosticStatus.ERROR) in levels
        if silent_from_step:
            assert (silent_from_step * DT, DiagnosticStatus.WARN) in levels   # late: held target
            assert (hold_from * DT, DiagnosticStatus.WARN) in levels          # holding station
    finally:
        for node in nodes.values():
            node.destroy_node()


def test_plant_rejects_and_counts_sway_demands_and_bad_commands(context):
    node = plant_node(context=context)
    try:
        odoms = capture(node._output_pubs["odom"])
        capture(node._output_pubs["truth"])
        applied = capture(node._applied_pubs["applied"])
        node._publish_and_await()
        node.on_command(wrench_message_from_5(0, (100.0, 5.0, 0.0, 0.0, 0.0)))           # sway force: no actuator
        bad = wrench_message_from_4(0, (1.0, 0.0, 0.0, 0.0))
        bad.wrench.force.z = math.nan
        node.on_command(bad)
        wrong = wrench_message_from_4(0, (1.0, 0.0, 0.0, 0.0))
        wrong.header.frame_id = "map"
        node.on_command(wrong)
        node.on_command(wrench_message_from_4(DT, (1.0, 0.0, 0.0, 0.0)))               # from the future
        assert len(odoms) == 1 and node.plant.time_ns == 0
        assert node.core.sway_demands == 1 and node.health.flags["sway_demands"] == "1"
        node.on_command(wrench_message_from_4(0, (9000.0, 0.0, 0.0, -10.0)))
        assert len(odoms) == 2 and wrench4_from_message(applied[0]) == (6000.0, 0.0, 0.0, -10.0)
        assert node.core.saturated_steps == 1
        node.on_command(wrench_message_from_4(0, (1.0, 0.0, 0.0, 0.0)))                # stale now
        assert node.health.rejected["wrench/command"] == 5
    finally:
        node.destroy_node()


def _odom(stamp: int, state=(1.25, 1.25, 100.1, 0.0, 0.5 * math.pi, 0.0, 0.0, 0.0, 0.0, 0.0)):
    return odometry_from_state5(stamp, state)


def test_guidance_holds_station_on_a_jump_and_counts_bad_targets(context):
    node = guidance_node(context=context, parameter_overrides=overrides(section("target_tracking", "guidance")))
    try:
        out = capture(node._output_publishers["transformed"])
        errors = capture(node._output_publishers["errors"])
        capture(node._output_publishers["funnel"])
        speed = (0.0, 1.0, 0.0)

        def step(k: int, position=None) -> None:
            node.receive("odom", _odom(k * DT))
            node.receive_soft("target", target_odometry_from_ned(k * DT, position or (2.0, 2.0 + 0.01 * k, 100.0),
                                                                 speed))

        step(0)
        step(1)
        assert [transformed_from_message(m)[4] for m in out] == [TARGET_TRACKING] * 2
        step(2, position=(7.0, 2.0, 100.0))                              # 5 m jump: rejected, hold station
        assert transformed_from_message(out[-1])[4] == TARGET_HOLD
        assert node.component.monitor.jumps == 1 and node.health.rejected["target/odom"] == 1
        assert errors[-1].position[0] == pytest.approx(errors[-2].position[0], abs=1e-12)   # held at (2, 2.01)
        step(3)                                                          # consistent again: tracking
        assert transformed_from_message(out[-1])[4] == TARGET_TRACKING
        bad = target_odometry_from_ned(4 * DT, (2.0, 2.04, 100.0), speed)
        bad.header.frame_id = "odom"
        node.receive("odom", _odom(4 * DT))
        node.receive_soft("target", bad)                                 # wrong frame: rejected, the step still runs
        nan = target_odometry_from_ned(5 * DT, (2.0, 2.05, 100.0), speed)
        nan.twist.twist.linear.x = math.nan
        node.receive("odom", _odom(5 * DT))
        node.receive_soft("target", nan)
        assert len(out) == 6 and node.health.rejected["target/odom"] == 3
        assert all(math.isfinite(x) for m in errors for x in m.position)
    finally:
        node.destroy_node()


def test_guidance_in_real_time_holds_then_zeroes_thrust_when_the_target_goes_silent(context):
    params = {**section("target_tracking", "guidance"), "mode": "realtime", "target.stale_after": 0.02,
              "target.fail_safe_after": 0.05}
    node = guidance_node(context=context, parameter_overrides=overrides(params))
    try:
        out = capture(node._output_publishers["transformed"])
        capture(node._output_publishers["errors"])
        capture(node._output_publishers["funnel"])
        node.receive_soft("target", target_odometry_from_ned(0, (2.0, 2.0, 100.0), (0.0, 1.0, 0.0)))
        node.receive_soft("target", target_odometry_from_ned(0, (2.0, 2.0, 100.0), (0.0, 1.0, 0.0)))   # repeated
        for k in range(8):
            node.receive("odom", _odom(k * DT))
        codes = [transformed_from_message(m)[4] for m in out]
        assert codes == [TARGET_TRACKING] * 3 + [TARGET_HOLD] * 3 + [TARGET_ZERO_THRUST] * 2
        assert node.health.rejected["target/odom"] == 1
        assert "late_target_steps" not in node.health.flags         # real time: no step waits, none is late
    finally:
        node.destroy_node()


def test_controller_sends_zero_wrench_in_fail_safe_and_warns_about_pitch(context):
    node = controller_node(context=context, parameter_overrides=overrides(section("target_tracking", "controller")))
    try:
        sent = capture(node._output_publishers["wrench"])
        diagnostics = capture(node._diagnostics_pub)
        pitched = (1.25, 1.25, 100.1, math.radians(65.0), 1.0, 0.5, 0.0, 0.0, 0.0, 0.0)
        los = (1.0, 0.05, -0.2, -0.05, 0.98, -0.2, -0.05)

        def step(k: int, status: int, zeta: float = 1.1) -> None:
            node.receive("odom", _odom(k * DT, pitched))
            node.receive("errors", errors_message(k * DT, los, (0.0,) * 7))
            node.receive("transformed", transformed_message(k * DT, (0.1,) * 4, (0.01,) * 4, (zeta,) * 4,
                                                            (0.0,) * 4, status))

        step(0, TARGET_ZERO_THRUST)
        assert wrench4_from_message(sent[-1]) == (0.0, 0.0, 0.0, 0.0)
        assert diagnostics[-1].status[0].level == DiagnosticStatus.WARN
        assert "peak pitch above 60 deg" in diagnostics[-1].status[0].message
        assert dict((kv.key, kv.value) for kv in diagnostics[-1].status[0].values)["peak_pitch_deg"] == "65.00"
        step(1, TARGET_TRACKING)
        assert wrench4_from_message(sent[-1]) != (0.0, 0.0, 0.0, 0.0)
        bad = transformed_message(2 * DT, (0.1,) * 4, (0.01,) * 4, (1.1,) * 4, (0.0,) * 4, 7)   # unknown status
        node.receive("odom", _odom(2 * DT, pitched))
        node.receive("errors", errors_message(2 * DT, los, (0.0,) * 7))
        node.receive("transformed", bad)
        raw = transformed_message(2 * DT, (0.1,) * 4, (0.01,) * 4, (1.0,) * 4, (0.0,) * 4, TARGET_TRACKING)
        node.receive("transformed", raw)                                 # raw errors for a PNTSMC: refused by the core
        assert len(sent) == 2 and node.health.total_rejected == 2
    finally:
        node.destroy_node()


@pytest.mark.parametrize(("factory", "params", "match"), [
    (controller_node, {"smc.p": [7.0, 5.0, 5.0, 5.0]}, "1 < p/q < 2"),
    (controller_node, {"method": "lqr"}, "method in"),
    (guidance_node, {"transform.upper": [0.4, 0.4, 1.2, 0.2]}, "H_1 > L_1"),
    (plant_node, {"integration_step": 0.003}, "divide"),
])
def test_invalid_parameters_refused_at_start_up(context, factory, params, match):
    with pytest.raises(ParameterError, match=match):
        factory(context=context, parameter_overrides=overrides(params))
