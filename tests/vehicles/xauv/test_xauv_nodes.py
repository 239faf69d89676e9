"""Node tests of the XAUV's guidance, observer, controller and allocator (the generic nodes of vehicle ``xauv``)
with their own rclpy Context; inputs are handed to the nodes directly: outputs equal the cores' for the
same inputs, rejections are counted, invalid gains are refused with the paper's rule, and the four nodes
chained around the plant core reproduce the in-process run bit for bit."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from node_bus import Bus, capture, overrides
from rclpy.parameter import Parameter

from controller_nodes.ftedo import FTEDO, FTEDOConfig
from controller_nodes.fttsmc import FTTSMCConfig, FTTSMCLaw
from guidance_node.ftlos import FTLOSGuidance, FTLOSGuidanceConfig
from guidance_node.path_reference import PathReference, PathReferenceConfig
from marine_msgs_py import topics as T
from marine_msgs_py.component_node import ComponentNode
from marine_msgs_py.conversions import (
    frd_from_twist_stamped,
    frd_from_wrench_stamped,
    joint_state_from_values,
    ned_from_reference,
    ns_from_time,
    odometry_from_state5,
    state5_from_odometry,
    twist_stamped_from_frd,
    values_from_vector3_stamped,
    vector3_stamped_from_values,
    wrench_stamped_from_frd,
)
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.timeutil import seconds_from_ns
from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.model import XAUVModel
from marine_vehicles.xauv.roles import LAWS, GuidanceComponent, XAUVPlantComponent
from marine_vehicles.xauv.topics import path_channel, path_message

pytestmark = pytest.mark.ros

ROOT = Path(__file__).resolve().parents[3]
NAMES = ("fin1", "fin2", "fin3", "fin4", "propeller")
DT = 20_000_000
MODEL = XAUVModel(load_xauv_description())
STATES = [
    (1.4, 10.0, 10.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0),
    (1.43, 9.99, 10.002, 0.004, -0.01, 1.02, 0.003, -0.002, 0.01, -0.02),
    (1.46, 9.98, 10.004, 0.006, -0.02, 1.05, 0.004, -0.003, 0.012, -0.03),
    (1.49, 9.96, 10.006, 0.007, -0.03, 1.07, 0.005, -0.004, 0.011, -0.035),
]
FINS = [(0.0, 0.0, 0.0, 0.0), (0.003, -0.002, 0.001, 0.0), (0.006, -0.004, 0.002, 0.001), (0.009, -0.006, 0.003, 0.0)]


def node(role: str, context: Any, **params: Any) -> ComponentNode:
    return ComponentNode(role, vehicle="xauv", context=context, parameter_overrides=overrides(params))


def out(n: ComponentNode, name: str) -> list[Any]:
    """Capture what the node publishes on its output ``name``."""
    return capture(n._output_publishers[name])


def odom(stamp, state):
    return odometry_from_state5(stamp, state)


def applied(stamp, fins, thrust):
    return joint_state_from_values(stamp, NAMES, positions=(*fins, 0.0), efforts=(0.0,) * 4 + (thrust,))


def kinematic(stamp, d_alpha, d_beta):
    return vector3_stamped_from_values(stamp, (d_alpha, d_beta, 0.0))


def case2(section: str) -> dict[str, Any]:
    return {k: v for k, v in load_scenario("xauv_case2").parameters(section).items() if k != "use_sim_time"}


# --- guidance --------------------------------------------------------------------------------

def test_guidance_outputs_equal_the_cores(context):
    params = case2("guidance")
    n = node("guidance", context, **params)
    try:
        refs, cmds, rates = out(n, "reference"), out(n, "command"), out(n, "rate")
        reference = PathReference(PathReferenceConfig.from_parameters(params))
        guidance = FTLOSGuidance(FTLOSGuidanceConfig.from_parameters(params))
        for k, state in enumerate(STATES):
            stamp = 5 * DT + k * DT
            d_alpha, d_beta = 1e-3 * k, -2e-3 * k
            n.receive("kinematic", kinematic(stamp, d_alpha, d_beta))   # arrival order is free
            n.receive("odom", odom(stamp, state))
            seen = state5_from_odometry(odom(stamp, state))
            ref = reference.sample(seconds_from_ns(stamp))
            o = guidance.step(stamp, seen, ref, d_alpha, d_beta)
            assert len(refs) == len(cmds) == len(rates) == k + 1
            for msg in (refs[-1], cmds[-1], rates[-1]):
                assert ns_from_time(msg.header.stamp) == stamp
            assert frd_from_twist_stamped(cmds[-1]) == ((o.u_d, 0.0, 0.0), (0.0, o.q_d, o.r_d))
            assert frd_from_twist_stamped(rates[-1]) == ((o.u_d_dot, 0.0, 0.0), (0.0, o.q_d_dot, o.r_d_dot))
            eta, eta_dot = ned_from_reference(refs[-1])
            assert eta[:3] == (ref.x, ref.y, ref.z)                        # ENU <-> NED swap: exact
            assert eta_dot == (ref.x_dot, ref.y_dot, ref.z_dot, o.errors.theta_d_dot, o.errors.psi_d_dot)
            assert eta[3] == pytest.approx(o.errors.theta_d, abs=1e-12)  # through a quaternion
            assert eta[4] == pytest.approx(o.errors.psi_d, abs=1e-12)
        assert refs[0].child_frame_id == "map" and cmds[0].header.frame_id == "base_link"
        assert n.health.total_rejected == 0
        assert n.get_name() == "guidance"
    finally:
        n.destroy_node()


@pytest.mark.parametrize("mode", ["lockstep", "realtime"])
def test_sim_time_clock_follows_completed_steps_in_lockstep_and_clock_topic_in_realtime(context, mode):
    n = node("guidance", context, use_sim_time=True, mode=mode)
    try:
        assert n.get_clock().ros_time_is_active                          # use_sim_time stays true
        clock_subscriptions = [s for s in n.subscriptions if s.topic_name == "/clock"]
        assert len(clock_subscriptions) == (0 if mode == "lockstep" else 1)
        stamp = 7 * DT
        n.receive("kinematic", kinematic(stamp, 0.0, 0.0))
        assert n.get_clock().now().nanoseconds == 0                      # the step is not complete yet
        n.receive("odom", odom(stamp, STATES[0]))
        assert n.get_clock().now().nanoseconds == (stamp if mode == "lockstep" else 0)
    finally:
        n.destroy_node()


def test_guidance_rejections_are_counted_and_get_no_answer(context):
    n = node("guidance", context)
    try:
        cmds = out(n, "command")
        out(n, "reference"), out(n, "rate")
        n.receive("kinematic", kinematic(0, math.nan, 0.0))          # NaN
        bad = odom(0, STATES[0])
        bad.header.frame_id = "odom"                                 # wrong frame
        n.receive("odom", bad)
        inf = kinematic(0, 0.0, 0.0)
        inf.vector.y = math.inf
        n.receive("kinematic", inf)
        assert cmds == []
        n.receive("odom", odom(DT, STATES[0]))
        n.receive("kinematic", kinematic(DT, 0.0, 0.0))
        assert len(cmds) == 1
        n.receive("odom", odom(DT, STATES[1]))                       # repeated stamp
        n.receive("kinematic", kinematic(0, 0.0, 0.0))               # stale stamp
        assert len(cmds) == 1
        assert n.health.rejected["disturbance/kinematic_estimate"] == 3
        assert n.health.rejected["odom"] == 2
        assert n.health.total_rejected == 5
        assert all(math.isfinite(v) for v in frd_from_twist_stamped(cmds[-1])[0])
    finally:
        n.destroy_node()


def _path(component: GuidanceComponent, points_enu, frame="map", stamp_ns=0) -> None:
    """Hand a nav_msgs/Path (ENU) to the guidance's side input ``path`` through its channel."""
    msg = path_message(stamp_ns, [(y, x, -z) for x, y, z in points_enu])      # the helper takes NED
    msg.header.frame_id = frame
    for pose in msg.poses:
        pose.header.frame_id = frame
    component.receive("path", path_channel(T.FrameIds()).decode(msg))


def test_guidance_path_is_converted_enu_to_ned():
    component = GuidanceComponent({"reference.type": "path", "reference.path_speed": 1.0})
    assert "path" in component.side_inputs and component.side_inputs["path"].topic == T.GUIDANCE_PATH
    # ENU (east, north, up): 10 m north at 5 m depth, then 10 m east
    _path(component, [(0.0, 0.0, -5.0), (0.0, 10.0, -5.0), (10.0, 10.0, -5.0)])
    s = component.reference.sample(0.0)
    assert (s.x, s.y, s.z) == (0.0, 0.0, 5.0)
    s = component.reference.sample(10.0)
    assert (s.x, s.y, s.z) == pytest.approx((10.0, 0.0, 5.0))
    s = component.reference.sample(20.0)
    assert (s.x, s.y, s.z) == pytest.approx((10.0, 10.0, 5.0))
    assert component.flags()["path_waypoints"] == "3"
    for points, frame in (([(0.0, 0.0, 0.0), (1.0, 0.0, 0.0)], "base_link"),    # wrong frame
                          ([(0.0, 0.0, 0.0)], "map"),                           # one waypoint
                          ([(0.0, 0.0, 0.0), (math.nan, 0.0, 0.0)], "map")):   # NaN
        with pytest.raises(MessageRejected):
            _path(component, points, frame)
    assert component.reference.sample(20.0).y == pytest.approx(10.0)             # path unchanged


def test_guidance_path_refused_for_a_parametric_reference():
    with pytest.raises(MessageRejected, match="reference.type 'path'"):
        _path(GuidanceComponent({}), [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0)])


def test_guidance_invalid_gain_refused_with_the_rule(context):
    with pytest.raises(ParameterError, match=r"k3 - 1/\(2 xi1\) > 0 \(eq. \(28\)\)"):
        node("guidance", context, k3=0.01, xi1=10.0)
    with pytest.raises(ParameterError, match=r"0 < r2 < 1"):
        node("guidance", context, r2=1.2)


# --- observer --------------------------------------------------------------------------------

def stamped(messages: list[Any], stamp_ns: int) -> Any:
    """The one message of ``messages`` stamped ``stamp_ns``."""
    found = [m for m in messages if ns_from_time(m.header.stamp) == stamp_ns]
    assert len(found) == 1, (stamp_ns, [ns_from_time(m.header.stamp) for m in messages])
    return found[0]


def test_observer_outputs_equal_the_core_and_go_out_one_step_ahead(context):
    params = case2("observer")
    n = node("observer", context, **params)
    try:
        wrenches, kins = out(n, "estimate"), out(n, "kinematic")
        core = FTEDO(FTEDOConfig.from_parameters(params, MODEL))
        for k, (state, fins) in enumerate(zip(STATES, FINS)):
            stamp = k * DT
            thrust = 3.0 + 0.1 * k
            n.receive("odom", odom(stamp, state))
            n.receive("applied", applied(stamp, fins, thrust))
            o = core.step(stamp, state=state5_from_odometry(odom(stamp, state)), fins=fins, thrust=thrust)
            # stamp k was published after step k (k < 2) or, from k = 2 on, ahead after step k-1
            wrench, kin = stamped(wrenches, stamp), stamped(kins, stamp)
            assert frd_from_wrench_stamped(wrench) == ((o.force_u, 0.0, 0.0), (0.0, o.moment_q, o.moment_r))
            assert wrench.wrench.torque.y == -o.moment_q                       # FLU on the topic
            assert values_from_vector3_stamped(kin) == (o.d_alpha, o.d_beta, 0.0)
            if k >= 1:   # the period is known from two stamps: the next stamp's estimates are out already
                assert ns_from_time(wrenches[-1].header.stamp) == ns_from_time(kins[-1].header.stamp) == stamp + DT
        assert [ns_from_time(m.header.stamp) for m in wrenches] == [k * DT for k in range(len(STATES) + 1)]
        assert len(kins) == len(STATES) + 1
        assert o.force_u != 0.0 and o.d_alpha != 0.0                                # not trivially zero
    finally:
        n.destroy_node()


def test_observer_rejections_are_counted_and_get_no_answer(context):
    n = node("observer", context)
    try:
        wrenches = out(n, "estimate")
        out(n, "kinematic")
        nan = applied(0, FINS[1], 3.0)
        nan.position[2] = math.nan
        n.receive("applied", nan)
        partial = joint_state_from_values(0, NAMES[:3], positions=(0.0, 0.0, 0.0))  # no fin4, no thrust
        n.receive("applied", partial)
        unknown = joint_state_from_values(0, ("fin1", "rudder"), positions=(0.0, 0.0))
        n.receive("applied", unknown)
        bad = odom(0, STATES[0])
        bad.child_frame_id = "map"
        n.receive("odom", bad)
        assert wrenches == []
        n.receive("odom", odom(DT, STATES[0]))
        n.receive("applied", applied(DT, FINS[0], 3.0))
        assert len(wrenches) == 1
        n.receive("applied", applied(DT, FINS[0], 3.0))             # repeated
        n.receive("odom", odom(0, STATES[1]))                       # backwards
        assert len(wrenches) == 1
        assert n.health.rejected["actuators/applied"] == 4
        assert n.health.rejected["odom"] == 2
    finally:
        n.destroy_node()


def test_observer_invalid_gain_refused_with_the_rule(context):
    with pytest.raises(ParameterError, match=r"lipschitz.u > 0"):
        node("observer", context, **{"lipschitz.u": -0.05})


# --- controller ------------------------------------------------------------------------------

def feed_controller(n, stamp, state, command, rates, forces):
    n.receive("estimate", wrench_stamped_from_frd(stamp, (forces[0], 0.0, 0.0), (0.0, forces[1], forces[2])))
    n.receive("rate", twist_stamped_from_frd(stamp, (rates[0], 0.0, 0.0), (0.0, rates[1], rates[2])))
    n.receive("command", twist_stamped_from_frd(stamp, (command[0], 0.0, 0.0), (0.0, command[1], command[2])))
    n.receive("odom", odom(stamp, state))


def test_controller_output_equals_the_core(context):
    params = case2("controller")
    n = node("controller", context, **params)
    try:
        sent = out(n, "wrench")
        core = FTTSMCLaw(FTTSMCConfig.from_parameters(params, MODEL))
        assert n.component.method == "fttsmc" and set(LAWS) >= {"fttsmc"}
        for k, state in enumerate(STATES):
            stamp = 3 * DT + k * DT
            command = (1.5 + 0.01 * k, 0.01 * k, -0.02 * k)
            rates = (0.001 * k, -0.002 * k, 0.003)
            forces = (0.1 * k, -0.02, 0.03 * k)
            feed_controller(n, stamp, state, command, rates, forces)
            o = core.step(stamp, state=state5_from_odometry(odom(stamp, state)), command=command,
                          command_rates=rates, estimate_forces=forces)
            msg = sent[-1]
            assert ns_from_time(msg.header.stamp) == stamp
            assert frd_from_wrench_stamped(msg) == ((o.thrust, 0.0, 0.0), (0.0, o.tau_q, o.tau_r))
        assert len(sent) == len(STATES)
    finally:
        n.destroy_node()


def test_controller_rejections_are_counted_and_get_no_answer(context):
    n = node("controller", context)
    try:
        sent = out(n, "wrench")
        bad = twist_stamped_from_frd(0, (1.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        bad.twist.angular.z = math.nan
        n.receive("command", bad)
        wrong = wrench_stamped_from_frd(0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), frame_id="map")
        n.receive("estimate", wrong)
        n.receive("rate", twist_stamped_from_frd(0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
        n.receive("odom", odom(0, STATES[0]))
        assert sent == []
        feed_controller(n, DT, STATES[0], (1.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        assert len(sent) == 1
        feed_controller(n, DT, STATES[0], (1.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))  # repeated
        assert len(sent) == 1
        assert n.health.rejected["guidance/command"] == 2
        assert n.health.rejected["disturbance/estimate"] == 2
        assert n.health.rejected["guidance/command_rate"] == 1
        assert n.health.rejected["odom"] == 1
        force, torque = frd_from_wrench_stamped(sent[-1])
        assert all(math.isfinite(v) for v in (*force, *torque))
    finally:
        n.destroy_node()


def test_controller_invalid_gain_and_method_refused(context):
    with pytest.raises(ParameterError, match=r"k7 - 1/\(2 sigma1\) > 0 \(eq. \(36\)\)"):
        node("controller", context, k7=0.001, sigma1=100.0)
    with pytest.raises(ParameterError, match=r"method in \('fttsmc',"):
        node("controller", context, method="pid")


def test_controller_declares_only_its_laws_parameters(context):
    n = node("controller", context, k8=2.5, not_a_gain=1.0)
    try:
        assert n.has_parameter("k8") and n.get_parameter("k8").value == 2.5
        assert not n.has_parameter("not_a_gain") and not n.has_parameter("lambda")     # the ISMC's
        assert n.health.flags["unknown_parameters"] == "not_a_gain"
    finally:
        n.destroy_node()


def test_standin_controller_answers_each_odometry_with_its_constant_command(context):
    n = ComponentNode("controller", vehicle="xauv", defaults={"method": "standin"}, context=context,
                      parameter_overrides=overrides({"thrust": 2.5, "fins": [0.1, 0.0, -0.1, 0.0]}))
    try:
        sent = out(n, "command")
        n.receive("odom", odom(0, STATES[0]))
        bad = odom(DT, STATES[0])
        bad.header.frame_id = "odom"
        n.receive("odom", bad)
        n.receive("odom", odom(2 * DT, STATES[1]))
        assert [ns_from_time(m.header.stamp) for m in sent] == [0, 2 * DT]
        assert list(sent[-1].name) == list(NAMES) and tuple(sent[-1].position) == (0.1, 0.0, -0.1, 0.0, 0.0)
        assert tuple(sent[-1].effort) == (0.0, 0.0, 0.0, 0.0, 2.5)
        assert n.health.rejected["odom"] == 1 and n.component.flags() == {}
    finally:
        n.destroy_node()
    with pytest.raises(ParameterError, match=r"fins\[1\] breaks the rule"):
        ComponentNode("controller", vehicle="xauv", defaults={"method": "standin"}, context=context,
                      parameter_overrides=overrides({"fins": [0.0, 1.0, 0.0, 0.0]}))


@pytest.mark.parametrize("executable, args, rule", [
    ("xauv_controller", ["-p", "k9:=0.001"], "k9 - 1/(2 sigma2) > 0"),
    ("xauv_guidance", ["-p", "k5:=0.001"], "k5 - 1/(2 xi2) > 0"),
    ("xauv_observer", ["-p", "lipschitz.q:=0.0"], "lipschitz.q > 0"),
])
def test_invalid_parameter_stops_the_process_with_exit_2(executable, args, rule):
    package = "guidance_node" if executable == "xauv_guidance" else "controller_nodes"
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", RMW_IMPLEMENTATION="rmw_fastrtps_cpp",
               ROS_DOMAIN_ID=str(100 + os.getpid() % 100), PYTHONPATH=str(ROOT))
    code = f"from {package}.nodes import EXECUTABLES; EXECUTABLES.{executable}()"
    proc = subprocess.run([sys.executable, "-c", code, "--ros-args", *args], env=env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2, proc.stderr
    assert rule in proc.stderr


# --- the four nodes chained around the plant core: the in-process run, bit for bit -------------

def test_node_chain_reproduces_the_in_process_run(context):
    """Plant core -> messages -> observer, guidance, controller, allocator nodes -> plant core, for 5 s
    of Case 2, against the in-process run of the same scenario: the same odometry, bit for bit."""
    record = run_scenario("xauv_case2", duration=5.0)
    plant = XAUVPlantComponent({**case2("plant"), "duration": 5.0})
    nodes = {role: node(role, context, **case2(role)) for role in ("observer", "guidance", "controller", "allocator")}
    try:
        bus = Bus()
        for n in nodes.values():
            for name, channel in n.component.outputs.items():
                bus.attach(n._output_publishers[name], channel.topic)
            for name, port in n.component.inputs.items():
                bus.subscribe(port.channel.topic, lambda msg, n=n, name=name: n.receive(name, msg))
        commands: list[Any] = []
        bus.subscribe(T.ACTUATORS_COMMAND, commands.append)
        seen = []
        while True:
            stamp = plant.clock.time_ns
            outputs = plant.publish()
            seen.append(plant.outputs["odom"].read_back(stamp, outputs["odom"]))
            if plant.clock.finished:
                break
            for name in ("odom", "applied"):
                bus.queue.append((plant.outputs[name].topic,
                                  _message(plant.outputs[name], stamp, outputs[name])))
            bus.pump()
            assert ns_from_time(commands[-1].header.stamp) == stamp
            plant.hold(plant.read_command(commands[-1]))
            plant.step()
        assert len(seen) == 251
        assert seen == record.values(T.ODOM)
        assert all(n.health.total_rejected == 0 for n in nodes.values())
    finally:
        for n in nodes.values():
            n.destroy_node()


def _message(channel: Any, stamp_ns: int, value: Any) -> Any:
    from rclpy.serialization import deserialize_message
    encoded = channel.encode(stamp_ns, value)
    return deserialize_message(encoded, channel.msg_type) if isinstance(encoded, bytes) else encoded


# --- allocator ---------------------------------------------------------------------------------

STATE = (10.0, 2.0, 5.0, 0.05, 0.3, 1.5, 0.02, -0.01, 0.01, -0.02)
P_D = (11.0, 2.5, 4.0)


def feed_allocator(n, stamp_ns, thrust, tau_q, tau_r, state=STATE, p_d=P_D):
    from marine_msgs_py.conversions import reference_messages_from_ned
    n.receive("wrench", wrench_stamped_from_frd(stamp_ns, (thrust, 0.0, 0.0), (0.0, tau_q, tau_r)))
    n.receive("odom", odometry_from_state5(stamp_ns, state))
    n.receive("reference", reference_messages_from_ned(stamp_ns, (*p_d, 0.0, 0.0), (1.5, 0.0, 0.0, 0.0, 0.0),
                                                       (0.0,) * 5)[0])


def test_allocator_command_matches_core_and_carries_input_stamp(context):
    from allocator_node.x_rudder import XRudderAllocator, XRudderAllocatorConfig
    n = node("allocator", context)
    try:
        sent = out(n, "command")
        core = XRudderAllocator(XRudderAllocatorConfig.from_parameters({}, MODEL))
        err = math.dist(STATE[:3], P_D)
        for k, (tq, tr) in enumerate([(0.5, -0.3), (2.0, 1.0), (0.0, 4.0)]):
            stamp = 1_000_000_000 + k * 20_000_000
            feed_allocator(n, stamp, 3.2, tq, tr)
            expected = core.allocate(stamp, tq, tr, STATE[5], err)
            msg = sent[-1]
            assert ns_from_time(msg.header.stamp) == stamp
            assert list(msg.name) == list(NAMES)
            assert tuple(msg.position[:4]) == expected.fins
            assert msg.effort[4] == pytest.approx(3.2)
            assert n.component.last.xi == expected.xi
        assert len(sent) == 3
    finally:
        n.destroy_node()


def test_allocator_flu_torque_signs(context):
    """A positive FRD pitch demand arrives as torque.y < 0 in FLU and gives positive tau_q."""
    n = node("allocator", context, xi_min=0.99, xi_max=0.99, rate_limit=False)
    try:
        out(n, "command")
        msg = wrench_stamped_from_frd(0, (1.0, 0.0, 0.0), (0.0, 0.8, 0.0))
        assert msg.wrench.torque.y == pytest.approx(-0.8)
        n.receive("wrench", msg)
        n.receive("odom", odometry_from_state5(0, STATE))
        assert n.component.last.achieved[0] == pytest.approx(0.8, rel=0.02)
        assert abs(n.component.last.achieved[1]) < 1e-9
    finally:
        n.destroy_node()


def test_allocator_reference_not_needed_for_pseudo_inverse(context):
    n = node("allocator", context, method="pseudo_inverse")
    try:
        sent = out(n, "command")
        assert not n.component.needs_reference and "reference" not in n.component.inputs
        n.receive("wrench", wrench_stamped_from_frd(0, (1.0, 0.0, 0.0), (0.0, 0.1, 0.0)))
        n.receive("odom", odometry_from_state5(0, STATE))
        assert len(sent) == 1
    finally:
        n.destroy_node()


def test_allocator_rejections_are_counted_and_get_no_answer(context):
    from marine_msgs_py.conversions import reference_messages_from_ned
    n = node("allocator", context)
    try:
        sent = out(n, "command")
        bad = wrench_stamped_from_frd(0, (1.0, 0.0, 0.0), (0.0, 0.1, 0.0))
        bad.wrench.torque.z = math.nan
        n.receive("wrench", bad)
        n.receive("odom", odometry_from_state5(0, STATE))
        n.receive("reference", reference_messages_from_ned(0, (*P_D, 0.0, 0.0), (0.0,) * 5, (0.0,) * 5)[0])
        assert sent == []
        assert n.health.rejected["wrench/command"] == 1
        feed_allocator(n, 20_000_000, 1.0, 0.1, 0.1)
        assert len(sent) == 1
        feed_allocator(n, 20_000_000, 1.0, 0.1, 0.1)   # repeated stamp
        assert len(sent) == 1
        assert n.health.total_rejected == 4
    finally:
        n.destroy_node()


def test_allocator_invalid_parameters_refused(context):
    with pytest.raises(ParameterError, match="xi_min <= xi_max"):
        node("allocator", context, xi_min=0.9, xi_max=0.2)


def test_allocator_round_trip_over_dds(context):
    import queue
    import time

    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from sensor_msgs.msg import JointState

    from marine_msgs_py.qos import lockstep_qos

    n = node("allocator", context)
    listener = rclpy.create_node("listener", context=context)
    received: queue.Queue = queue.Queue()
    listener.create_subscription(JointState, T.ACTUATORS_COMMAND, received.put, lockstep_qos())
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(n)
    executor.add_node(listener)
    try:
        feed_allocator(n, 40_000_000, 2.0, 0.3, -0.2)
        deadline = time.monotonic() + 10.0
        while received.empty() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        msg = received.get(timeout=0.1)
        assert ns_from_time(msg.header.stamp) == 40_000_000
        assert tuple(msg.position[:4]) == n.component.last.fins
    finally:
        executor.shutdown()
        listener.destroy_node()
        n.destroy_node()


# --- plant -------------------------------------------------------------------------------------

def _command(stamp_ns, fins=(0.1, 0.0, 0.0, 0.0), thrust=2.0, names=NAMES):
    return joint_state_from_values(stamp_ns, names, positions=(*fins, 0.0)[: len(names)],
                                   efforts=(0.0, 0.0, 0.0, 0.0, thrust)[: len(names)])


def test_plant_rejects_bad_commands_counts_them_and_keeps_the_last_valid_one(context):
    from plant_sim_node.plant_node import PlantNode
    plant = PlantNode("plant", vehicle="xauv", context=context,
                      parameter_overrides=[Parameter("mode", value="realtime")])
    try:
        for pub in plant.publishers:
            pub.publish = lambda m: None
        plant.on_command(_command(0))
        held = (list(plant.core._fin_command), plant.core._thrust_command)
        bad = [
            _command(0, fins=(math.nan, 0.0, 0.0, 0.0)),
            _command(0, thrust=math.inf),
            _command(0, names=("fin1", "fin2", "fin3", "fin4", "thruster")),
        ]
        short = _command(0)
        short.position = [0.1, 0.2]
        bad.append(short)
        empty = _command(0)
        empty.name, empty.position, empty.effort = [], [], []
        bad.append(empty)
        for msg in bad:
            plant.on_command(msg)
        assert plant.health.rejected["actuators/command"] == len(bad)
        assert (list(plant.core._fin_command), plant.core._thrust_command) == held
        assert all(math.isfinite(v) for v in plant.plant.state)
    finally:
        plant.destroy_node()


def test_plant_partial_command_changes_only_what_it_names() -> None:
    plant = XAUVPlantComponent({})
    plant.hold(plant.command.channel.decode(_command(0, fins=(0.1, 0.2, 0.3, 0.4), thrust=3.0)))
    fins_only = joint_state_from_values(0, NAMES[:2], positions=(-0.1, -0.2))
    plant.hold(plant.command.channel.decode(fins_only))
    assert (plant._fin_command, plant._thrust_command) == ([-0.1, -0.2, 0.3, 0.4], 3.0)
    thrust_only = joint_state_from_values(0, NAMES[4:], efforts=(5.0,))
    plant.hold(plant.command.channel.decode(thrust_only))
    assert (plant._fin_command, plant._thrust_command) == ([-0.1, -0.2, 0.3, 0.4], 5.0)


def test_plant_invalid_parameter_is_named_at_start_up(context):
    from plant_sim_node.plant_node import PlantNode
    with pytest.raises(ParameterError, match="'control_period' = -0.02 must be >= 0.0001"):
        PlantNode("plant", vehicle="xauv", context=context,
                  parameter_overrides=[Parameter("control_period", value=-0.02)])
