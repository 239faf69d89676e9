"""Beyond the paper: the allocator commands only the thrust the propeller can give; the law keeps its demand."""

from __future__ import annotations

import pytest

from allocator_node.x_rudder import XRudderAllocator, XRudderAllocatorConfig
from marine_msgs_py import topics as T
from marine_msgs_py.errors import MessageRejected
from marine_tools.runner import InProcessRun
from marine_tools.scenario import load_scenario
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.model import XAUVModel

MODEL = XAUVModel(load_xauv_description())
MAX_THRUST = MODEL.max_thrust


def test_thrust_is_clipped_to_the_description_limit_and_the_rest_reported() -> None:
    alloc = XRudderAllocator(XRudderAllocatorConfig.from_parameters({"limit_thrust": True}, MODEL))
    out = alloc.allocate(0, 0.0, 0.0, 1.5, 0.0, thrust_demand=159.0)
    assert MAX_THRUST == pytest.approx(6.48)
    assert out.thrust == MAX_THRUST and out.unallocated_thrust == pytest.approx(159.0 - 6.48)
    out = alloc.allocate(20_000_000, 0.0, 0.0, 1.5, 0.0, thrust_demand=-10.0)
    assert out.thrust == -MAX_THRUST
    out = alloc.allocate(40_000_000, 0.0, 0.0, 1.5, 0.0, thrust_demand=3.0)
    assert (out.thrust, out.unallocated_thrust) == (3.0, 0.0)
    with pytest.raises(MessageRejected, match="thrust_demand"):
        alloc.allocate(60_000_000, 0.0, 0.0, 1.5, 0.0, thrust_demand=float("nan"))


def _run(limit: bool, steps: int) -> tuple[list[float], list[float], InProcessRun]:
    # Case 2 started 5 m behind the reference: the surge law asks for up to ~150 N (limit 6.48 N)
    run = InProcessRun(load_scenario("xauv_case2").with_overrides({
        "allocator": {"limit_thrust": limit},
        "plant": {"duration": steps * 0.02, "initial_state": [-5.0, 10.0, 10.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]}}))
    record = run.run()
    demand = [w[0] for w in record.values(T.WRENCH_COMMAND)[:steps]]
    command = [c[4] for c in record.values(T.ACTUATORS_COMMAND)[:steps]]
    return demand, command, run


def test_start_behind_command_stays_within_the_limit_and_the_trajectory_is_unchanged() -> None:
    demand, command, limited = _run(True, 300)
    demand_free, command_free, free = _run(False, 300)
    assert max(abs(d) for d in demand) > 5 * MAX_THRUST          # the law's transient demand
    assert max(abs(c) for c in command) <= MAX_THRUST             # what the driver receives
    assert max(abs(c) for c in command_free) > 5 * MAX_THRUST     # limit_thrust false passes it through
    # the plant clipped the same way before: same states, same unsaturated demand, same RBFNN weights
    assert limited.plant.plant.state == free.plant.plant.state
    assert demand == demand_free
    assert limited.components["controller"].law.weights == free.components["controller"].law.weights


@pytest.mark.ros
def test_allocator_node_commands_the_limit_and_reports_the_rest(context) -> None:
    from node_bus import capture
    from rclpy.parameter import Parameter

    from marine_msgs_py.component_node import ComponentNode
    from marine_msgs_py.conversions import odometry_from_state5, reference_messages_from_ned, wrench_stamped_from_frd

    node = ComponentNode("allocator", vehicle="xauv", context=context,
                         parameter_overrides=[Parameter("limit_thrust", value=True)])
    try:
        sent = capture(node._output_publishers["command"])
        state = (10.0, 2.0, 5.0, 0.05, 0.3, 1.5, 0.02, -0.01, 0.01, -0.02)
        stamp = 1_000_000_000
        node.receive("wrench", wrench_stamped_from_frd(stamp, (40.0, 0.0, 0.0), (0.0, 0.5, -0.3)))
        node.receive("odom", odometry_from_state5(stamp, state))
        node.receive("reference", reference_messages_from_ned(stamp, (11.0, 2.5, 4.0, 0.0, 0.0),
                                                              (1.5, 0.0, 0.0, 0.0, 0.0), (0.0,) * 5)[0])
        assert sent[-1].effort[4] == pytest.approx(MAX_THRUST)
        node.report(None)
        assert float(node.health.flags["unallocated_thrust"]) == pytest.approx(40.0 - MAX_THRUST)
    finally:
        node.destroy_node()
