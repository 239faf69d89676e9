"""Node tests of the seed 003 UVMS nodes (the generic plant, reference, controller and allocator nodes of
vehicle ``uvms``, as its aliases ``uvms_plant``, ``uvms_reference``, ``uvms_controller``, ``uvms_allocator``
start them), each with its own rclpy Context; callbacks are called directly.  Bad input as for the other
stacks: NaN/Inf, wrong names or counts, stale or backward stamps, efforts beyond the limits (clipped on the
command itself), unreachable thrust demands (reported as unallocated force), the real-time fail-safe and
watchdog."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from node_bus import capture, overrides

from marine_msgs_py.component_node import ComponentNode
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.registry import get_vehicle
from marine_vehicles.uvms.description import load_uvms_description
from marine_vehicles.uvms.model import UVMSModel
from marine_vehicles.uvms.topics import (
    ACTUATORS,
    COORDINATES,
    actuator_efforts_from_message,
    actuator_efforts_message,
    coordinate_efforts_from_message,
    coordinate_efforts_message,
    coordinate_states_message,
    reference_from_message,
    reference_message,
)
from plant_sim_node.plant_node import PlantNode

pytestmark = pytest.mark.ros

Q = [0.05, 0.05, 0.5, 0.8, 0.5]
ZERO = [0.0] * 5


def node(role: str, context: Any, params: dict[str, Any] | None = None) -> Any:
    """The node of ``role`` as the vehicle's alias starts it (vehicle ``uvms`` set)."""
    cls = PlantNode if role == "plant" else ComponentNode
    return cls(role, vehicle="uvms", context=context, parameter_overrides=overrides(params or {}))


def out(n: Any, name: str) -> list[Any]:
    """Capture what the node publishes on its output ``name``."""
    return capture(n._output_publishers[name])


def _states(stamp: int, q=Q, names=COORDINATES) -> Any:
    msg = coordinate_states_message(stamp, q, ZERO[: len(q)])
    msg.name = list(names)
    return msg


def _bad_states() -> list[Any]:
    return [
        _states(2_000_000, q=[math.nan] + Q[1:]),                                   # NaN
        _states(2_000_000, q=[math.inf] + Q[1:]),                                   # Inf
        _states(2_000_000, names=["base_x", "base_y", "base_pitch", "joint1", "elbow"]),   # wrong name
        _states(2_000_000, q=Q[:4], names=COORDINATES[:4]),                         # wrong count
        _states(2_000_000, names=["joint1"] * 5),                                   # repeated name
        _states(0),                                                                 # stale (repeated stamp)
    ]


def test_message_names_are_the_model_and_description_names():
    d = load_uvms_description()
    assert d.actuator_names == ACTUATORS
    assert tuple(UVMSModel(d).model.names)[1:] == COORDINATES


def test_aliases_are_the_generic_nodes_of_uvms():
    vehicle = get_vehicle("uvms")
    for exe, role in (("plant_sim_node/uvms_plant", "plant"), ("guidance_node/uvms_reference", "reference"),
                      ("controller_nodes/uvms_controller", "controller"),
                      ("allocator_node/uvms_allocator", "allocator")):
        assert vehicle.executable(exe)[0].role == role
    assert {r: vehicle.role(r).section for r in vehicle.roles} == {
        "plant": "plant", "reference": "guidance", "controller": "controller", "allocator": "allocator"}


def test_controller_rejects_bad_joint_states_and_stamps(context):
    # the paper's integral (governor and saturation anti-windup off): e = q_d - q itself is integrated
    n = node("controller", context, {"control_period": 0.002, "governor": False,
                                     "msismc.saturation_anti_windup": False})
    try:
        sent = out(n, "force")
        out(n, "surface")
        n.receive("joint_states", _states(0))
        n.receive("reference", reference_message(0, ZERO, ZERO, ZERO))
        assert len(sent) == 1
        bad = _bad_states()
        for msg in bad:
            n.receive("joint_states", msg)
        assert n.health.total_rejected == len(bad)
        n.receive("reference", reference_message(2_000_000, ZERO, ZERO, ZERO))
        assert len(sent) == 1                    # no complete valid set at 2 ms: no answer
        integral = n.component.law.integral.copy()
        n.receive("joint_states", _states(2_000_000))
        assert len(sent) == 2
        tau = coordinate_efforts_from_message(sent[-1])
        assert all(math.isfinite(x) for x in tau)
        # e = q_d - q integrated over 2 ms
        np.testing.assert_allclose(n.component.law.integral - integral, 0.002 * (-np.array(Q)))
    finally:
        n.destroy_node()


def test_controller_method_selects_the_law_and_refuses_unknown_ones(context):
    n = node("controller", context, {"method": "smc"})
    try:
        assert type(n.component.law).__name__ == "MultibodySMC" and n.component.flags()["method"] == "smc"
    finally:
        n.destroy_node()
    with pytest.raises(ParameterError, match="method"):
        node("controller", context, {"method": "pid"})
    with pytest.raises(ParameterError, match=r"rho / msismc.phi <= 0.5"):
        node("controller", context, {"msismc.rho": [1e4]})


def test_reference_node_samples_at_the_stamp_and_rejects_bad_states(context):
    n = node("reference", context, {"offset": [0.0, 0.0, 1.0, 0.0, 0.0], "sin_amplitude": [0.0, 1.0, 0.0, 1.0, 0.0],
                                    "cos_amplitude": [1.0, 0.0, -1.0, 0.0, 1.0], "time_scale": 0.25})
    try:
        assert n.get_name() == "guidance"
        sent = out(n, "reference")
        n.receive("joint_states", _states(0))
        for msg in _bad_states():
            n.receive("joint_states", msg)
        assert len(sent) == 1 and n.health.total_rejected == 6
        n.receive("joint_states", _states(2_000_000_000))
        q_d, qdot_d, _ = reference_from_message(sent[-1])
        w = math.pi / 4.0   # paper x = sin(pi t / 4), y = cos(pi t / 4) at t = 2 s; model order x, y first
        assert q_d[0] == pytest.approx(1.0) and q_d[1] == pytest.approx(0.0, abs=1e-15)
        assert qdot_d[1] == pytest.approx(-w)
    finally:
        n.destroy_node()


def test_allocator_limits_the_command_itself_and_reports_what_it_could_not_deliver(context):
    n = node("allocator", context)
    try:
        sent, rest = out(n, "command"), out(n, "unallocated")
        n.receive("joint_states", _states(0, q=[0.0, 0.0, 0.0, 0.0, 0.0]))
        n.receive("force", coordinate_efforts_message(0, [2000.0, 100.0, 0.0, 50.0, -1.0]))   # unreachable thrust
        efforts = actuator_efforts_from_message(sent[-1])
        assert efforts == (500.0, 500.0, 100.0, 20.0, -1.0)
        unallocated = coordinate_efforts_from_message(rest[-1])
        assert unallocated == pytest.approx((1000.0, 0.0, 0.0, 30.0, 0.0))
        assert n.component.saturated_commands == 1
        n.receive("force", coordinate_efforts_message(2_000_000, [math.nan, 0.0, 0.0, 0.0, 0.0]))
        bad = coordinate_efforts_message(2_000_000, ZERO)
        bad.name = list(ACTUATORS)
        n.receive("force", bad)
        assert n.health.total_rejected == 2 and len(sent) == 1
        assert n.health.rejected["generalized_force/command"] == 2
    finally:
        n.destroy_node()


def test_plant_clips_and_counts_commands_beyond_limits_and_rejects_bad_ones(context):
    n = node("plant", context, {"mode": "realtime", "duration": 10.0})
    try:
        assert n.health.flags["variant"] == "physical"          # from the start, as the bags record it
        applied = capture(n._applied_pubs["applied"])
        n.on_command(actuator_efforts_message(0, [900.0, -900.0, 10.0, 0.0, 99.0]))
        n.step_core()
        assert n.plant.applied.tolist() == [500.0, -500.0, 10.0, 0.0, 20.0]
        assert actuator_efforts_from_message(applied[-1]) == (500.0, -500.0, 10.0, 0.0, 20.0)
        assert n.health.flags["saturated_steps"] == "1"
        bad_names = actuator_efforts_message(2_000_000, ZERO)
        bad_names.name = list(COORDINATES)
        nan = actuator_efforts_message(2_000_000, [math.nan] + ZERO[1:])
        short = actuator_efforts_message(2_000_000, ZERO[:4])
        short.name = list(ACTUATORS[:4])
        backward = actuator_efforts_message(0, ZERO)             # repeats the stamp of the first
        future = actuator_efforts_message(10_000_000_000, ZERO)  # ahead of the plant
        for msg in (bad_names, nan, short, backward, future):
            n.on_command(msg)
        assert n.health.total_rejected == 5
    finally:
        n.destroy_node()


def test_realtime_fail_safe_is_zero_effort(context):
    n = node("plant", context, {"mode": "realtime", "duration": 10.0, "command_timeout": 0.001})
    try:
        n.on_command(actuator_efforts_message(0, [100.0, 100.0, 100.0, 5.0, 5.0]))
        for _ in range(100):
            n.on_realtime_tick()
        assert n.fail_safe and n.health.flags["fail_safe"] == "true"
        assert n.plant.applied.tolist() == ZERO
    finally:
        n.destroy_node()


def test_allocator_watchdog_publishes_zero_efforts(context):
    n = node("allocator", context, {"mode": "realtime"})
    try:
        sent = out(n, "command")
        assert n.publish_safe_output(4_000_000)
        assert actuator_efforts_from_message(sent[-1]) == (0.0,) * 5
    finally:
        n.destroy_node()
