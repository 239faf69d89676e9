"""Node tests of the seed 003 UVMS nodes (``uvms_plant``, ``uvms_reference``, ``uvms_controller``,
``uvms_allocator``), each with its own rclpy Context; callbacks are called directly.  Bad input as for
the other stacks: NaN/Inf, wrong names or counts, stale or backward stamps, efforts beyond the limits
(clipped on the command itself), unreachable thrust demands (reported as unallocated force), the
real-time fail-safe and watchdog."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy")


from node_bus import capture, overrides  # noqa: E402

from allocator_node.uvms_allocator_node import UVMSAllocatorNode  # noqa: E402
from controller_nodes.uvms_controller_node import UVMSControllerNode  # noqa: E402
from guidance_node.uvms_reference_node import UVMSReferenceNode  # noqa: E402
from marine_msgs_py.errors import ParameterError  # noqa: E402
from marine_msgs_py.uvms_messages import (  # noqa: E402
    actuator_efforts_from_message,
    actuator_efforts_message,
    coordinate_efforts_from_message,
    coordinate_efforts_message,
    coordinate_states_message,
    reference_from_message,
    reference_message,
)
from marine_msgs_py.uvms_topics import UVMS_ACTUATORS, UVMS_COORDINATES  # noqa: E402
from marine_vehicles.uvms.description import load_uvms_description  # noqa: E402
from plant_sim_node.uvms_node import UVMSPlantNode  # noqa: E402

pytestmark = pytest.mark.ros

Q = [0.05, 0.05, 0.5, 0.8, 0.5]
ZERO = [0.0] * 5


def _states(stamp: int, q=Q, names=UVMS_COORDINATES) -> Any:
    msg = coordinate_states_message(stamp, q, ZERO[: len(q)])
    msg.name = list(names)
    return msg


def _bad_states() -> list[Any]:
    return [
        _states(2_000_000, q=[math.nan] + Q[1:]),                                   # NaN
        _states(2_000_000, q=[math.inf] + Q[1:]),                                   # Inf
        _states(2_000_000, names=["base_x", "base_y", "base_pitch", "joint1", "elbow"]),   # wrong name
        _states(2_000_000, q=Q[:4], names=UVMS_COORDINATES[:4]),                    # wrong count
        _states(2_000_000, names=["joint1"] * 5),                                   # repeated name
        _states(0),                                                                 # stale (repeated stamp)
    ]


def test_message_names_are_the_model_and_description_names():
    d = load_uvms_description()
    assert UVMS_ACTUATORS == d.actuator_names
    from marine_vehicles.uvms.model import UVMSModel
    assert tuple(UVMSModel(d).model.names)[1:] == UVMS_COORDINATES


def test_controller_rejects_bad_joint_states_and_stamps(context):
    node = UVMSControllerNode(context=context, parameter_overrides=overrides({"control_period": 0.002}))
    try:
        sent = capture(node._pub)
        node.on_joint_states(_states(0))
        node.on_reference(reference_message(0, ZERO, ZERO, ZERO))
        assert len(sent) == 1
        bad = _bad_states()
        for msg in bad:
            node.on_joint_states(msg)
        assert node.health.total_rejected == len(bad)
        node.on_reference(reference_message(2_000_000, ZERO, ZERO, ZERO))
        assert len(sent) == 1                    # no complete valid set at 2 ms: no answer
        integral = node.law.integral.copy()
        node.on_joint_states(_states(2_000_000))
        assert len(sent) == 2
        tau = coordinate_efforts_from_message(sent[-1])
        assert all(math.isfinite(x) for x in tau)
        np.testing.assert_allclose(node.law.integral - integral, 0.002 * (-np.array(Q)))   # e = q_d - q over 2 ms
    finally:
        node.destroy_node()


def test_controller_method_selects_the_law_and_refuses_unknown_ones(context):
    node = UVMSControllerNode(context=context, parameter_overrides=overrides({"method": "smc"}))
    try:
        assert type(node.law).__name__ == "SMC" and node.health.flags["method"] == "smc"
    finally:
        node.destroy_node()
    with pytest.raises(ParameterError, match="method"):
        UVMSControllerNode(context=context, parameter_overrides=overrides({"method": "pid"}))
    with pytest.raises(ParameterError, match=r"rho / msismc.phi <= 0.5"):
        UVMSControllerNode(context=context, parameter_overrides=overrides({"msismc.rho": [1e4]}))


def test_reference_node_samples_at_the_stamp_and_rejects_bad_states(context):
    node = UVMSReferenceNode(context=context, parameter_overrides=overrides(
        {"offset": [0.0, 0.0, 1.0, 0.0, 0.0], "sin_amplitude": [0.0, 1.0, 0.0, 1.0, 0.0],
         "cos_amplitude": [1.0, 0.0, -1.0, 0.0, 1.0], "time_scale": 0.25}))
    try:
        sent = capture(node._reference_pub)
        node.on_joint_states(_states(0))
        for msg in _bad_states():
            node.on_joint_states(msg)
        assert len(sent) == 1 and node.health.total_rejected == 6
        node.on_joint_states(_states(2_000_000_000))
        q_d, qdot_d, _ = reference_from_message(sent[-1])
        w = math.pi / 4.0   # paper x = sin(pi t / 4), y = cos(pi t / 4) at t = 2 s; model order x, y first
        assert q_d[0] == pytest.approx(1.0) and q_d[1] == pytest.approx(0.0, abs=1e-15)
        assert qdot_d[1] == pytest.approx(-w)
    finally:
        node.destroy_node()


def test_allocator_limits_the_command_itself_and_reports_what_it_could_not_deliver(context):
    node = UVMSAllocatorNode(context=context)
    try:
        sent, rest = capture(node._pub), capture(node._unallocated_pub)
        node.on_joint_states(_states(0, q=[0.0, 0.0, 0.0, 0.0, 0.0]))
        node.on_force(coordinate_efforts_message(0, [2000.0, 100.0, 0.0, 50.0, -1.0]))   # unreachable thrust
        efforts = actuator_efforts_from_message(sent[-1])
        assert efforts == (500.0, 500.0, 100.0, 20.0, -1.0)
        unallocated = coordinate_efforts_from_message(rest[-1])
        assert unallocated == pytest.approx((1000.0, 0.0, 0.0, 30.0, 0.0))
        assert node.saturated_commands == 1
        node.on_force(coordinate_efforts_message(2_000_000, [math.nan, 0.0, 0.0, 0.0, 0.0]))
        bad = coordinate_efforts_message(2_000_000, ZERO)
        bad.name = list(UVMS_ACTUATORS)
        node.on_force(bad)
        assert node.health.total_rejected == 2 and len(sent) == 1
    finally:
        node.destroy_node()


def test_plant_clips_and_counts_commands_beyond_limits_and_rejects_bad_ones(context):
    node = UVMSPlantNode(context=context, parameter_overrides=overrides({"mode": "realtime", "duration": 10.0}))
    try:
        applied = capture(node._applied_pub)
        node.on_command(actuator_efforts_message(0, [900.0, -900.0, 10.0, 0.0, 99.0]))
        node.step_core()
        assert node.plant.applied.tolist() == [500.0, -500.0, 10.0, 0.0, 20.0]
        assert actuator_efforts_from_message(applied[-1]) == (500.0, -500.0, 10.0, 0.0, 20.0)
        assert node.health.flags["saturated_steps"] == "1"
        bad_names = actuator_efforts_message(2_000_000, ZERO)
        bad_names.name = list(UVMS_COORDINATES)
        nan = actuator_efforts_message(2_000_000, [math.nan] + ZERO[1:])
        short = actuator_efforts_message(2_000_000, ZERO[:4])
        short.name = list(UVMS_ACTUATORS[:4])
        backward = actuator_efforts_message(0, ZERO)             # repeats the stamp of the first
        future = actuator_efforts_message(10_000_000_000, ZERO)  # ahead of the plant
        for msg in (bad_names, nan, short, backward, future):
            node.on_command(msg)
        assert node.health.total_rejected == 5
    finally:
        node.destroy_node()


def test_realtime_fail_safe_is_zero_effort(context):
    node = UVMSPlantNode(context=context, parameter_overrides=overrides(
        {"mode": "realtime", "duration": 10.0, "command_timeout": 0.001}))
    try:
        node.on_command(actuator_efforts_message(0, [100.0, 100.0, 100.0, 5.0, 5.0]))
        for _ in range(100):
            node.on_realtime_tick()
        assert node.fail_safe and node.health.flags["fail_safe"] == "true"
        assert node.plant.applied.tolist() == ZERO
    finally:
        node.destroy_node()


def test_allocator_watchdog_publishes_zero_efforts(context):
    node = UVMSAllocatorNode(context=context, parameter_overrides=overrides({"mode": "realtime"}))
    try:
        sent = capture(node._pub)
        assert node.publish_safe_output(4_000_000)
        assert actuator_efforts_from_message(sent[-1]) == (0.0,) * 5
    finally:
        node.destroy_node()
