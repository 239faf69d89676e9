"""Node tests of the seed 000 arm nodes (the generic plant, reference and controller nodes of vehicle ``arm6``,
as its aliases ``arm6_plant``, ``arm6_reference``, ``arm6_controller`` start them), each with its own rclpy
Context; callbacks are called directly.  Bad input: NaN/Inf joint states, wrong joint names or counts, stale
or backward stamps, unreachable end-effector targets, torque commands beyond the limits; and the real-time
fail-safe that holds the arm.  That the nodes chained give the in-process run's numbers is test_lockstep.py's.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from node_bus import capture, overrides
from sensor_msgs.msg import JointState

from marine_msgs_py.component_node import ComponentNode
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.registry import get_vehicle, vehicle_of_alias
from marine_vehicles.arm6.plant import Arm6Plant, Arm6PlantConfig
from marine_vehicles.arm6.topics import (
    ARM6_JOINTS,
    joint_command_from_message,
    joint_command_message,
    joint_reference_message,
    joint_states_message,
    pose_from_message,
)
from plant_sim_node.plant_node import PlantNode

pytestmark = pytest.mark.ros

Q = [0.1, 0.2, -0.3, 0.4, -0.5, 0.6]
ZERO = [0.0] * 6


def plant_node(**kwargs: Any) -> PlantNode:
    return PlantNode("plant", vehicle="arm6", **kwargs)


def reference_node(**kwargs: Any) -> ComponentNode:
    return ComponentNode("reference", vehicle="arm6", **kwargs)


def controller_node(**kwargs: Any) -> ComponentNode:
    return ComponentNode("controller", vehicle="arm6", **kwargs)


def _states(stamp: int, q=Q, names=ARM6_JOINTS) -> JointState:
    msg = joint_states_message(stamp, q, ZERO, ZERO)
    msg.name = list(names)
    return msg


def test_aliases_are_the_generic_nodes_of_the_arm():
    spec = get_vehicle("arm6")
    for alias, role, section in (("plant_sim_node/arm6_plant", "plant", "plant"),
                                 ("guidance_node/arm6_reference", "reference", "guidance"),
                                 ("controller_nodes/arm6_controller", "controller", "controller")):
        assert vehicle_of_alias(alias) == "arm6"
        found, _ = spec.executable(alias)
        assert found.role == role and found.section == section
    names = {m: {s.name for s in spec.node_parameters("controller_nodes/arm6_controller", {"method": m})}
             for m in spec.methods}
    assert "ftppsmc.ppf.rho_inf" in names["ftppsmc_is"] and "nftsmc.c1" not in names["ftppsmc_is"]
    assert "nftsmc.c1" in names["nftsmc"] and "aftsmc.gamma" in names["aftsmc"]
    assert all("vehicle_file" in n and "method" in n for n in names.values())


def test_controller_rejects_bad_joint_states_and_stamps(context):
    node = controller_node(context=context)
    try:
        sent = capture(node._output_publishers["torque"])
        node.receive("joint_states", _states(0))
        node.receive("reference", joint_reference_message(0, ZERO, ZERO, ZERO))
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
            node.receive("joint_states", msg)
        assert node.health.total_rejected == len(bad)
        node.receive("reference", joint_reference_message(1_000_000, ZERO, ZERO, ZERO))
        assert len(sent) == 1                    # no complete valid set at 1 ms: no answer
        node.receive("joint_states", _states(1_000_000))
        assert len(sent) == 2
        torque = joint_command_from_message(sent[-1])
        assert all(math.isfinite(x) for x in torque)
        assert node.health.flags["method"] == "ftppsmc_is"
    finally:
        node.destroy_node()


def test_controller_publishes_funnel_and_auxiliary_for_ftppsmc_only(context):
    node = controller_node(context=context)
    try:
        funnel, aux = capture(node._output_publishers["funnel"]), capture(node._output_publishers["auxiliary"])
        node.receive("joint_states", _states(0))
        node.receive("reference", joint_reference_message(0, ZERO, ZERO, ZERO))
        assert len(funnel) == 1 and len(aux) == 1
        assert all(x < 0.0 for x in funnel[0].position) and all(x > 0.0 for x in funnel[0].effort)
        assert tuple(aux[0].position) == node.component.last.surface
        assert tuple(aux[0].effort) == node.component.last.auxiliary
    finally:
        node.destroy_node()
    baseline = controller_node(context=context, parameter_overrides=overrides({"method": "nftsmc"}))
    try:
        assert set(baseline._output_publishers) == {"torque"}
    finally:
        baseline.destroy_node()


def test_controller_unknown_method_is_a_parameter_error(context):
    with pytest.raises(ParameterError, match="method"):
        controller_node(context=context, parameter_overrides=overrides({"method": "pid"}))


def test_plant_clips_and_counts_commands_beyond_limits_and_rejects_bad_ones(context):
    node = plant_node(context=context, parameter_overrides=overrides({"mode": "realtime", "duration": 10.0}))
    try:
        node.on_command(joint_command_message(0, [500.0, -500.0, 0.0, 0.0, 0.0, 99.0]))
        node.step_core()
        assert node.plant.applied_torque.tolist() == [150.0, -200.0, 0.0, 0.0, 0.0, 15.0]
        assert node.health.flags["saturated_steps"] == "1"
        assert node.health.flags["applied_torque"] == "150 -200 0 0 0 15"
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
    node = plant_node(context=context, parameter_overrides=overrides(
        {"mode": "realtime", "duration": 10.0, "initial_position": start, "command_timeout": 0.001}))
    try:
        for _ in range(500):                       # 0.5 s without any command
            node.on_realtime_tick()
        assert node.fail_safe and node.health.flags["fail_safe"] == "true"
        assert node.health.flags["fail_safe_hold_position"] == " ".join(f"{x:.6g}" for x in start)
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
    node = reference_node(context=context, parameter_overrides=overrides(
        {"trajectory": "ee_helix", "helix.centre": [2.5, 0.0, 0.0]}))
    try:
        sent = capture(node._output_publishers["reference"])
        node.receive("joint_states", _states(0))
        node.receive("joint_states", _states(1_000_000))
        assert len(sent) == 2
        assert node.component.flags()["unreachable_targets"] == "2"   # what the next diagnostics carry
        assert node.health.flags["unreachable_targets"] == "1"        # the diagnostics of the first step
        assert tuple(sent[-1].position) == tuple(node.component.reference.config.seed.tolist())
        assert tuple(sent[-1].velocity) == (0.0,) * 6
    finally:
        node.destroy_node()


def test_base_frame_parameter_names_the_frame_of_the_poses(context):
    renamed = overrides({"mode": "realtime", "base_frame": "arm2_base"})
    plant = plant_node(context=context, parameter_overrides=renamed)
    reference = reference_node(context=context, parameter_overrides=overrides({"base_frame": "arm2_base"}))
    try:
        poses, desired = capture(plant._output_pubs["ee_pose"]), capture(reference._output_publishers["desired"])
        plant.publish_outputs(0)
        reference.receive("joint_states", _states(0))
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
        reference_node(context=context, parameter_overrides=overrides({"base_frame": " arm_base"}))
