"""Node tests of the seed 000 arm nodes (``arm6_plant``, ``arm6_reference``, ``arm6_controller``),
each with its own rclpy Context; callbacks are called directly.  Bad input of issue 15: NaN/Inf
joint states, wrong joint names or counts, stale or backward stamps, unreachable end-effector
targets, torque commands beyond the limits; and the real-time fail-safe that holds the arm.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy")

from node_bus import capture, overrides  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402

from controller_nodes.arm6_controller_node import Arm6ControllerNode  # noqa: E402
from guidance_node.arm6_reference_node import Arm6ReferenceNode  # noqa: E402
from marine_msgs_py.arm6_messages import (  # noqa: E402
    ARM6_JOINTS,
    joint_command_from_message,
    joint_command_message,
    joint_reference_message,
    joint_states_message,
)
from marine_msgs_py.errors import ParameterError  # noqa: E402
from marine_vehicles.arm6.plant import Arm6Plant, Arm6PlantConfig  # noqa: E402
from plant_sim_node.arm6_node import Arm6PlantNode  # noqa: E402

pytestmark = pytest.mark.ros

Q = [0.1, 0.2, -0.3, 0.4, -0.5, 0.6]
ZERO = [0.0] * 6


def _states(stamp: int, q=Q, names=ARM6_JOINTS) -> JointState:
    msg = joint_states_message(stamp, q, ZERO, ZERO)
    msg.name = list(names)
    return msg


def test_controller_rejects_bad_joint_states_and_stamps(context):
    node = Arm6ControllerNode(context=context)
    try:
        sent = capture(node._pub)
        node.on_joint_states(_states(0))
        node.on_reference(joint_reference_message(0, ZERO, ZERO, ZERO))
        assert len(sent) == 1
        bad = [
            _states(1_000_000, q=[math.nan] + Q[1:]),                          # NaN
            _states(1_000_000, q=[math.inf] + Q[1:]),                          # Inf
            _states(1_000_000, names=["joint1", "joint2", "joint3", "joint4", "joint5", "elbow"]),   # wrong name
            _states(1_000_000, q=Q[:5], names=ARM6_JOINTS[:5]),                # wrong count
            _states(1_000_000, names=["joint1"] * 6),                          # repeated name
            _states(0),                                                        # stale (repeated stamp)
        ]
        for msg in bad:
            node.on_joint_states(msg)
        assert node.health.total_rejected == len(bad)
        node.on_reference(joint_reference_message(1_000_000, ZERO, ZERO, ZERO))
        assert len(sent) == 1                    # no complete valid set at 1 ms: no answer
        node.on_joint_states(_states(1_000_000))
        assert len(sent) == 2
        torque = joint_command_from_message(sent[-1])
        assert all(math.isfinite(x) for x in torque)
    finally:
        node.destroy_node()


def test_controller_publishes_funnel_and_auxiliary_for_ftppsmc(context):
    node = Arm6ControllerNode(context=context)
    try:
        funnel, aux = capture(node._funnel_pub), capture(node._auxiliary_pub)
        node.on_joint_states(_states(0))
        node.on_reference(joint_reference_message(0, ZERO, ZERO, ZERO))
        assert len(funnel) == 1 and len(aux) == 1
        assert all(x < 0.0 for x in funnel[0].position) and all(x > 0.0 for x in funnel[0].effort)
    finally:
        node.destroy_node()


def test_controller_unknown_method_is_a_parameter_error(context):
    with pytest.raises(ParameterError, match="method"):
        Arm6ControllerNode(context=context, parameter_overrides=overrides({"method": "pid"}))


def test_plant_clips_and_counts_commands_beyond_limits_and_rejects_bad_ones(context):
    node = Arm6PlantNode(context=context, parameter_overrides=overrides({"mode": "realtime", "duration": 10.0}))
    try:
        node.on_command(joint_command_message(0, [500.0, -500.0, 0.0, 0.0, 0.0, 99.0]))
        node.step_core()
        assert node.plant.applied_torque.tolist() == [150.0, -200.0, 0.0, 0.0, 0.0, 15.0]
        assert node.health.flags["saturated_steps"] == "1"
        bad_names = joint_command_message(1_000_000, ZERO)
        bad_names.name = ["a", "b", "c", "d", "e", "f"]
        nan = joint_command_message(1_000_000, [math.nan] + ZERO[1:])
        short = joint_command_message(1_000_000, ZERO[:5])
        short.name = list(ARM6_JOINTS[:5])
        backward = joint_command_message(0, ZERO)             # repeats the stamp of the first
        future = joint_command_message(10_000_000_000, ZERO)  # ahead of the plant
        for msg in (bad_names, nan, short, backward, future):
            node.on_command(msg)
        assert node.health.total_rejected == 5
    finally:
        node.destroy_node()


def test_realtime_fail_safe_holds_the_arm_where_zero_torque_drops_it(context):
    start = [0.0, 0.6, 0.4, 0.0, 0.3, 0.0]
    node = Arm6PlantNode(context=context, parameter_overrides=overrides(
        {"mode": "realtime", "duration": 10.0, "initial_position": start, "command_timeout": 0.001}))
    try:
        for _ in range(500):                       # 0.5 s without any command
            node.on_realtime_tick()
        assert node.fail_safe and node.health.flags["fail_safe"] == "true"
        held = np.abs(node.plant.position - np.array(start)).max()
        assert held < 0.05, held
        assert np.all(np.abs(node.plant.applied_torque) <= 0.5 * node.plant.torque_limit + 1e-12)
    finally:
        node.destroy_node()
    falling = Arm6Plant(Arm6PlantConfig.from_parameters({"initial_position": start, "duration": 0.5}))
    while not falling.finished:
        falling.step(ZERO)
    assert np.abs(falling.position - np.array(start)).max() > 0.2   # what the fail-safe prevents


def test_reference_node_reports_and_holds_an_unreachable_target(context):
    node = Arm6ReferenceNode(context=context, parameter_overrides=overrides(
        {"trajectory": "ee_helix", "helix.centre": [2.5, 0.0, 0.0]}))
    try:
        sent = capture(node._reference_pub)
        node.on_joint_states(_states(0))
        node.on_joint_states(_states(1_000_000))
        assert len(sent) == 2
        assert node.health.flags["unreachable_targets"] == "2"
        assert tuple(sent[-1].position) == tuple(node.config.seed.tolist())
        assert tuple(sent[-1].velocity) == (0.0,) * 6
    finally:
        node.destroy_node()


def test_base_frame_parameter_names_the_frame_of_the_poses(context):
    from marine_msgs_py.arm6_messages import pose_from_message
    from marine_msgs_py.errors import MessageRejected

    renamed = overrides({"mode": "realtime", "base_frame": "arm2_base"})
    plant = Arm6PlantNode(context=context, parameter_overrides=renamed)
    reference = Arm6ReferenceNode(context=context, parameter_overrides=overrides({"base_frame": "arm2_base"}))
    try:
        poses, desired = capture(plant._pose_pub), capture(reference._pose_pub)
        plant.publish_outputs(0)
        reference.on_joint_states(_states(0))
        for msg in (poses[0], desired[0]):
            assert msg.header.frame_id == "arm2_base"
            assert pose_from_message(msg, frame_id="arm2_base")[0] == (msg.pose.position.x, msg.pose.position.y,
                                                                       msg.pose.position.z)
            with pytest.raises(MessageRejected, match="arm_base"):
                pose_from_message(msg)                 # the default frame is refused: not that arm
    finally:
        plant.destroy_node()
        reference.destroy_node()
    with pytest.raises(ParameterError, match="base_frame"):
        Arm6ReferenceNode(context=context, parameter_overrides=overrides({"base_frame": " arm_base"}))
