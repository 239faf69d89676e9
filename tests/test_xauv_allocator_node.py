"""Node tests of ``xauv_allocator`` with their own rclpy Context (callbacks called directly, and one
round trip over DDS)."""

from __future__ import annotations

import math
import queue
import time

import pytest

rclpy = pytest.importorskip("rclpy")

from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402

from allocator_node.xauv_allocation import XAUVAllocator, XAUVAllocatorConfig  # noqa: E402
from allocator_node.xauv_allocator_node import XAUVAllocatorNode  # noqa: E402
from marine_msgs_py.conversions import (  # noqa: E402
    ns_from_time,
    odometry_from_state5,
    reference_messages_from_ned,
    wrench_stamped_from_frd,
)
from marine_msgs_py.errors import ParameterError  # noqa: E402
from marine_msgs_py.node_base import published_message  # noqa: E402
from marine_msgs_py.qos import lockstep_qos  # noqa: E402
from marine_msgs_py.topics import ACTUATORS_COMMAND  # noqa: E402

pytestmark = pytest.mark.ros

STATE = (10.0, 2.0, 5.0, 0.05, 0.3, 1.5, 0.02, -0.01, 0.01, -0.02)
P_D = (11.0, 2.5, 4.0)


def make_node(context, **params):
    overrides = [Parameter(k, value=v) for k, v in params.items()]
    return XAUVAllocatorNode(context=context, parameter_overrides=overrides)


def capture(node):
    sent = []
    # the node's only output besides diagnostics
    node._pub.publish = lambda msg: sent.append(published_message(node._pub, msg))
    return sent


def feed(node, stamp_ns, thrust, tau_q, tau_r, state=STATE, p_d=P_D):
    node.on_wrench(wrench_stamped_from_frd(stamp_ns, (thrust, 0.0, 0.0), (0.0, tau_q, tau_r)))
    node.on_odom(odometry_from_state5(stamp_ns, state))
    node.on_reference(reference_messages_from_ned(stamp_ns, (*p_d, 0.0, 0.0), (1.5, 0.0, 0.0, 0.0, 0.0), (0.0,) * 5)[0])


def test_command_matches_core_and_carries_input_stamp(context):
    node = make_node(context)
    try:
        sent = capture(node)
        core = XAUVAllocator(XAUVAllocatorConfig.from_parameters({}))
        err = math.dist(STATE[:3], P_D)
        for k, (tq, tr) in enumerate([(0.5, -0.3), (2.0, 1.0), (0.0, 4.0)]):
            stamp = 1_000_000_000 + k * 20_000_000
            feed(node, stamp, 3.2, tq, tr)
            expected = core.allocate(stamp, tq, tr, STATE[5], err)
            msg = sent[-1]
            assert ns_from_time(msg.header.stamp) == stamp
            assert list(msg.name) == ["fin1", "fin2", "fin3", "fin4", "propeller"]
            assert tuple(msg.position[:4]) == expected.fins
            assert msg.effort[4] == pytest.approx(3.2)
            assert node.last_result.xi == expected.xi
        assert len(sent) == 3
    finally:
        node.destroy_node()


def test_flu_torque_signs(context):
    """A positive FRD pitch demand arrives as torque.y < 0 in FLU and gives positive tau_q."""
    node = make_node(context, xi_min=0.99, xi_max=0.99, rate_limit=False)
    try:
        capture(node)
        msg = wrench_stamped_from_frd(0, (1.0, 0.0, 0.0), (0.0, 0.8, 0.0))
        assert msg.wrench.torque.y == pytest.approx(-0.8)
        node.on_wrench(msg)
        node.on_odom(odometry_from_state5(0, STATE))
        assert node.last_result.achieved[0] == pytest.approx(0.8, rel=0.02)
        assert abs(node.last_result.achieved[1]) < 1e-9
    finally:
        node.destroy_node()


def test_reference_not_needed_for_pseudo_inverse(context):
    node = make_node(context, method="pseudo_inverse")
    try:
        sent = capture(node)
        assert not node.needs_reference
        node.on_wrench(wrench_stamped_from_frd(0, (1.0, 0.0, 0.0), (0.0, 0.1, 0.0)))
        node.on_odom(odometry_from_state5(0, STATE))
        assert len(sent) == 1
    finally:
        node.destroy_node()


def test_rejections_are_counted_and_get_no_answer(context):
    node = make_node(context)
    try:
        sent = capture(node)
        bad = wrench_stamped_from_frd(0, (1.0, 0.0, 0.0), (0.0, 0.1, 0.0))
        bad.wrench.torque.z = math.nan
        node.on_wrench(bad)
        node.on_odom(odometry_from_state5(0, STATE))
        node.on_reference(reference_messages_from_ned(0, (*P_D, 0.0, 0.0), (0.0,) * 5, (0.0,) * 5)[0])
        assert sent == []
        assert node.health.rejected["wrench/command"] == 1
        feed(node, 20_000_000, 1.0, 0.1, 0.1)
        assert len(sent) == 1
        feed(node, 20_000_000, 1.0, 0.1, 0.1)   # repeated stamp
        assert len(sent) == 1
        assert node.health.total_rejected == 4
    finally:
        node.destroy_node()


def test_invalid_parameters_refused(context):
    with pytest.raises(ParameterError, match="xi_min <= xi_max"):
        make_node(context, xi_min=0.9, xi_max=0.2)


def test_round_trip_over_dds(context):
    node = make_node(context)
    listener = rclpy.create_node("listener", context=context)
    received: queue.Queue = queue.Queue()
    listener.create_subscription(JointState, ACTUATORS_COMMAND, received.put, lockstep_qos())
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    executor.add_node(listener)
    try:
        feed(node, 40_000_000, 2.0, 0.3, -0.2)
        deadline = time.monotonic() + 10.0
        while received.empty() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        msg = received.get(timeout=0.1)
        assert ns_from_time(msg.header.stamp) == 40_000_000
        assert tuple(msg.position[:4]) == node.last_result.fins
    finally:
        executor.shutdown()
        listener.destroy_node()
        node.destroy_node()
