"""The shared plant protocol (``plant_sim_node.lockstep_plant``, docs/CONVENTIONS.md "Time and determinism")
through the generic plant node of two vehicles, the XAUV and seed 004: lock-step gate, end of run, real-time
zero-order hold, fail-safe and stamp checks.  Own rclpy Context per test; callbacks and timer callbacks are
called directly."""

from __future__ import annotations

import functools

import pytest
from rclpy.parameter import Parameter

from marine_msgs_py.channels import wrench_message_from_5
from marine_msgs_py.conversions import joint_state_from_values, ns_from_time, state5_from_odometry
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.node_base import published_message
from marine_vehicles.xauv.plant import XAUVPlant, XAUVPlantConfig
from plant_sim_node.plant_node import PlantNode

pytestmark = pytest.mark.ros

NAMES = ("fin1", "fin2", "fin3", "fin4", "propeller")
#: The generic plant node of each vehicle (called with ``context`` and ``parameter_overrides``).
XAUV_PLANT = functools.partial(PlantNode, "plant", vehicle="xauv")
ROV5_PLANT = functools.partial(PlantNode, "plant", vehicle="rov5")


def actuators(stamp_ns, fins, thrust):
    return joint_state_from_values(stamp_ns, NAMES, positions=(*fins, 0.0), efforts=(0.0, 0.0, 0.0, 0.0, thrust))


def test_xauv_lockstep_equals_core_and_finishes(context):
    node = XAUV_PLANT(context=context, parameter_overrides=[Parameter("duration", value=0.1)])
    try:
        odoms = []
        odom_pub = node._output_pubs["odom"]
        odom_pub.publish = lambda msg: odoms.append(published_message(odom_pub, msg))
        node._output_pubs["applied"].publish = lambda m: None
        node._output_pubs["truth"].publish = lambda m: None
        core = XAUVPlant(XAUVPlantConfig.from_parameters({"duration": 0.1}))
        node._publish_and_await()
        period = node.plant.control_period_ns
        k = 0
        while not node.done.done():
            fins, thrust = (0.05, -0.05, 0.02 * k, 0.0), 100.0 + k
            node.on_command(actuators(k * period, fins, thrust))
            core.step(fins, thrust)
            assert node.plant.state == core.state
            k += 1
        assert node.done.result() == 0
        assert [ns_from_time(m.header.stamp) for m in odoms] == [i * period for i in range(k + 1)]
        assert state5_from_odometry(odoms[-1]) == pytest.approx(core.state, abs=1e-9)
        node.on_command(actuators(k * period, (0.0,) * 4, 0.0))     # the answer to the last odom
        assert node.health.total_rejected == 0 and node.health.flags["commands_after_end"] == "1"
    finally:
        node.destroy_node()


def test_xauv_gate_rejects_wrong_stamps_and_partial_names(context):
    node = XAUV_PLANT(context=context)
    try:
        for pub in node._output_pubs.values():
            pub.publish = lambda m: None
        node._publish_and_await()
        period = node.plant.control_period_ns
        node.on_command(actuators(period, (0.0,) * 4, 1.0))          # future
        bad = actuators(0, (0.0,) * 4, 1.0)
        bad.name[0] = "rudder"
        node.on_command(bad)                                          # unknown joint
        assert node.plant.time_ns == 0 and node.health.rejected["actuators/command"] == 2
        node.on_command(actuators(0, (0.0,) * 4, 1.0))
        assert node.plant.time_ns == period
    finally:
        node.destroy_node()


@pytest.mark.parametrize("factory", [XAUV_PLANT, ROV5_PLANT], ids=["xauv", "rov5"])
def test_realtime_fail_safe_and_recovery(context, factory):
    node = factory(context=context, parameter_overrides=[Parameter("mode", value="realtime"),
                                                         Parameter("command_timeout", value=0.05)])
    try:
        node.on_realtime_tick()                                      # nothing received yet
        assert node.fail_safe and node.health.flags["fail_safe"] == "true"
        stamp = node.sim_time_ns
        if factory is XAUV_PLANT:
            node.on_command(actuators(stamp, (0.1, 0.1, 0.1, 0.1), 50.0))
        else:
            node.on_command(wrench_message_from_5(stamp, (10.0, 0.0, 0.0, 0.0, 0.0)))
        node.on_command(wrench_message_from_5(stamp, (1.0,) * 5) if factory is ROV5_PLANT
                        else actuators(stamp, (0.0,) * 4, 1.0))       # repeated stamp
        future = node.sim_time_ns + 10**9
        node.on_command(wrench_message_from_5(future, (1.0,) * 5) if factory is ROV5_PLANT
                        else actuators(future, (0.0,) * 4, 1.0))      # from the future
        assert node.health.total_rejected == 2
        node.on_realtime_tick()
        assert not node.fail_safe and node.health.flags["fail_safe"] == "false"
        if factory is ROV5_PLANT:
            assert node.plant.applied_wrench == (10.0, 0.0, 0.0, 0.0, 0.0)
        else:
            assert node.core._thrust_command == 50.0
        node._last_command_wall -= 1.0                               # command now older than the timeout
        node.on_realtime_tick()
        assert node.fail_safe
        if factory is ROV5_PLANT:
            assert node.plant.applied_wrench == (0.0,) * 5
        else:
            assert node.core._thrust_command == 0.0 and node.core._fin_command == [0.0] * 4
    finally:
        node.destroy_node()


@pytest.mark.parametrize("factory", [XAUV_PLANT, ROV5_PLANT], ids=["xauv", "rov5"])
def test_mode_must_be_known(context, factory):
    with pytest.raises(ParameterError, match="'lockstep' or 'realtime'"):
        factory(context=context, parameter_overrides=[Parameter("mode", value="turbo")])


@pytest.mark.ros
@pytest.mark.parametrize("vehicle", ["xauv", "rov5", "target5"])
def test_plant_node_serves_the_current_topics_of_any_vehicle(context, vehicle: str) -> None:
    """A plant in a current publishes its truth on current/truth (ENU) and takes current from the topic
    (a wrong frame is rejected); without a current it has no such topic, so its bags are unchanged."""
    from geometry_msgs.msg import TwistStamped
    from rclpy.parameter import Parameter

    from marine_msgs_py.current_messages import current_message_from_ned
    from marine_msgs_py.node_base import published_message
    from plant_sim_node.plant_node import PlantNode

    plain = PlantNode("plant", vehicle=vehicle, context=context,
                      parameter_overrides=[Parameter("duration", value=0.1)])
    try:
        assert plain._current_io._pub is None                     # no current: no topic, bags unchanged
    finally:
        plain.destroy_node()
    node = PlantNode("plant", vehicle=vehicle, context=context,
                     parameter_overrides=[Parameter("duration", value=0.1),
                                          Parameter("current.from_topic", value=True)])
    try:
        sent: list = []
        pub = node._current_io._pub
        pub.publish = lambda msg: sent.append(published_message(pub, msg))
        node._current_io.on_current(current_message_from_ned(0, (0.3, -0.1, 0.0)))
        assert node.plant.current_velocity() == pytest.approx((0.3, -0.1, 0.0))
        bad = current_message_from_ned(0, (0.5, 0.0, 0.0))
        bad.header.frame_id = "base_link"
        node._current_io.on_current(bad)
        assert node.health.total_rejected == 1 and node.plant.current_velocity() == pytest.approx((0.3, -0.1, 0.0))
        node._current_io.publish(0, node.plant.current_velocity())
        msg = sent[-1]
        assert isinstance(msg, TwistStamped) and msg.header.frame_id == "map"
        assert (msg.twist.linear.x, msg.twist.linear.y, msg.twist.linear.z) == pytest.approx((-0.1, 0.3, 0.0))  # ENU
    finally:
        node.destroy_node()
