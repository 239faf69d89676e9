"""Issue 18 item 4: the allocator commands only the thrust the propeller can give; the law keeps its demand."""

from __future__ import annotations

import pytest

from allocator_node.xauv_allocation import XAUVAllocator, XAUVAllocatorConfig
from marine_msgs_py import topics as T
from marine_msgs_py.errors import MessageRejected
from marine_tools.xauv_loop import XAUVLoop
from marine_vehicles.xauv.description import load_xauv_description

MAX_THRUST = load_xauv_description().max_thrust


def test_thrust_is_clipped_to_the_description_limit_and_the_rest_reported() -> None:
    alloc = XAUVAllocator(XAUVAllocatorConfig.from_parameters({"limit_thrust": True}))
    out = alloc.allocate(0, 0.0, 0.0, 1.5, 0.0, thrust_demand=159.0)
    assert MAX_THRUST == pytest.approx(6.48)
    assert out.thrust == MAX_THRUST and out.unallocated_thrust == pytest.approx(159.0 - 6.48)
    out = alloc.allocate(20_000_000, 0.0, 0.0, 1.5, 0.0, thrust_demand=-10.0)
    assert out.thrust == -MAX_THRUST
    out = alloc.allocate(40_000_000, 0.0, 0.0, 1.5, 0.0, thrust_demand=3.0)
    assert (out.thrust, out.unallocated_thrust) == (3.0, 0.0)
    with pytest.raises(MessageRejected, match="thrust_demand"):
        alloc.allocate(60_000_000, 0.0, 0.0, 1.5, 0.0, thrust_demand=float("nan"))


def _run(limit: bool, steps: int) -> tuple[list[float], list[float], XAUVLoop]:
    # Case 2 started 5 m behind the reference: the surge law asks for up to ~150 N (limit 6.48 N)
    loop = XAUVLoop.from_file("scenarios/xauv_case2.yaml", allocator={"limit_thrust": limit},
                              plant={"initial_state": [-5.0, 10.0, 10.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]})
    demand, command = [], []
    for _ in range(steps):
        bus = loop.chain.compute()
        demand.append(bus[T.WRENCH_COMMAND].thrust)
        command.append(bus[T.ACTUATORS_COMMAND][1])
        loop.chain.apply()
    return demand, command, loop


def test_start_behind_command_stays_within_the_limit_and_the_trajectory_is_unchanged() -> None:
    demand, command, limited = _run(True, 300)
    demand_free, command_free, free = _run(False, 300)
    assert max(abs(d) for d in demand) > 5 * MAX_THRUST          # the law's transient demand
    assert max(abs(c) for c in command) <= MAX_THRUST             # what the driver receives
    assert max(abs(c) for c in command_free) > 5 * MAX_THRUST     # limit_thrust false passes it through
    # the plant clipped the same way before: same states, same unsaturated demand, same RBFNN weights
    assert limited.plant.state == free.plant.state
    assert demand == demand_free
    assert limited.controller.weights == free.controller.weights


@pytest.mark.ros
def test_allocator_node_commands_the_limit_and_reports_the_rest(context) -> None:
    from rclpy.parameter import Parameter

    from allocator_node.xauv_allocator_node import XAUVAllocatorNode
    from marine_msgs_py.conversions import (
        odometry_from_state5,
        reference_messages_from_ned,
        wrench_stamped_from_frd,
    )
    from marine_msgs_py.node_base import published_message

    node = XAUVAllocatorNode(context=context, parameter_overrides=[Parameter("limit_thrust", value=True)])
    try:
        sent: list = []
        node._pub.publish = lambda msg: sent.append(published_message(node._pub, msg))
        state = (10.0, 2.0, 5.0, 0.05, 0.3, 1.5, 0.02, -0.01, 0.01, -0.02)
        stamp = 1_000_000_000
        node.on_wrench(wrench_stamped_from_frd(stamp, (40.0, 0.0, 0.0), (0.0, 0.5, -0.3)))
        node.on_odom(odometry_from_state5(stamp, state))
        node.on_reference(reference_messages_from_ned(stamp, (11.0, 2.5, 4.0, 0.0, 0.0), (1.5, 0.0, 0.0, 0.0, 0.0),
                                                      (0.0,) * 5)[0])
        assert sent[-1].effort[4] == pytest.approx(MAX_THRUST)
        node.report(node.last_result)
        assert float(node.health.flags["unallocated_thrust"]) == pytest.approx(40.0 - MAX_THRUST)
    finally:
        node.destroy_node()
