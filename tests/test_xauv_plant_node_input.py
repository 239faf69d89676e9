"""Bad actuator commands to the XAUV plant node: rejected, counted, the last valid command kept."""

from __future__ import annotations

import math

import pytest

rclpy = pytest.importorskip("rclpy")

from rclpy.context import Context  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402

from marine_msgs_py.conversions import joint_state_from_values  # noqa: E402
from plant_sim_node.xauv_node import XAUVPlantNode  # noqa: E402

NAMES = ("fin1", "fin2", "fin3", "fin4", "propeller")


@pytest.fixture
def node():
    ctx = Context()
    rclpy.init(context=ctx)
    plant = XAUVPlantNode(context=ctx, parameter_overrides=[Parameter("mode", value="realtime")])
    for pub in plant.publishers:
        pub.publish = lambda m: None
    yield plant
    plant.destroy_node()
    rclpy.try_shutdown(context=ctx)


def command(stamp_ns, fins=(0.1, 0.0, 0.0, 0.0), thrust=2.0, names=NAMES):
    return joint_state_from_values(stamp_ns, names, positions=(*fins, 0.0)[: len(names)],
                                   efforts=(0.0, 0.0, 0.0, 0.0, thrust)[: len(names)])


def test_nan_inf_wrong_size_and_unknown_names_are_rejected_and_the_last_command_kept(node):
    node.on_command(command(0))
    held = (list(node._fin_command), node._thrust_command)
    bad = [
        command(0, fins=(math.nan, 0.0, 0.0, 0.0)),
        command(0, thrust=math.inf),
        command(0, names=("fin1", "fin2", "fin3", "fin4", "thruster")),
    ]
    short = command(0)
    short.position = [0.1, 0.2]
    bad.append(short)
    empty = command(0)
    empty.name, empty.position, empty.effort = [], [], []
    bad.append(empty)
    for msg in bad:
        node.on_command(msg)
    assert node.health.rejected["actuators/command"] == len(bad)
    assert (list(node._fin_command), node._thrust_command) == held
    assert all(math.isfinite(v) for v in node.plant.state)


def test_invalid_parameter_is_named_at_start_up():
    from marine_msgs_py.errors import ParameterError
    ctx = Context()
    rclpy.init(context=ctx)
    try:
        with pytest.raises(ParameterError, match="'control_period' = -0.02 must be >= 0.0001"):
            XAUVPlantNode(context=ctx, parameter_overrides=[Parameter("control_period", value=-0.02)])
    finally:
        rclpy.try_shutdown(context=ctx)
