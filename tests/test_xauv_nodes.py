"""Node tests of ``xauv_guidance``, ``xauv_observer`` and ``xauv_controller`` with their own rclpy
Context (callbacks called directly): outputs equal the cores' for the same inputs, rejections are
counted, invalid gains are refused with the paper's rule, and the chain of the five nodes' callbacks
reproduces the in-process loop bit for bit."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

rclpy = pytest.importorskip("rclpy")

from geometry_msgs.msg import PoseStamped  # noqa: E402
from nav_msgs.msg import Path as PathMsg  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402

from allocator_node.xauv_allocator_node import XAUVAllocatorNode  # noqa: E402
from controller_nodes.ftedo import XAUVObserver, XAUVObserverConfig  # noqa: E402
from controller_nodes.xauv_controller_node import XAUVControllerNode  # noqa: E402
from controller_nodes.xauv_fttsmc import XAUVFTTSMC, XAUVFTTSMCConfig  # noqa: E402
from controller_nodes.xauv_laws import XAUV_LAWS  # noqa: E402
from controller_nodes.xauv_observer_node import XAUVObserverNode  # noqa: E402
from guidance_node.xauv_guidance import XAUVGuidance, XAUVGuidanceConfig  # noqa: E402
from guidance_node.xauv_guidance_node import XAUVGuidanceNode  # noqa: E402
from guidance_node.xauv_reference import XAUVReference, XAUVReferenceConfig  # noqa: E402
from marine_msgs_py.conversions import (  # noqa: E402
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
from marine_msgs_py.errors import ParameterError  # noqa: E402
from marine_msgs_py.node_base import published_message  # noqa: E402
from marine_msgs_py.timeutil import seconds_from_ns  # noqa: E402
from marine_tools.xauv_loop import XAUVLoop, load_scenario  # noqa: E402
from marine_vehicles.xauv.plant import XAUVPlant, XAUVPlantConfig  # noqa: E402
from plant_sim_node.xauv_node import parse_actuator_command  # noqa: E402

pytestmark = pytest.mark.ros

ROOT = Path(__file__).resolve().parents[1]
CASE2 = ROOT / "scenarios" / "xauv_case2.yaml"
NAMES = ("fin1", "fin2", "fin3", "fin4", "propeller")
DT = 20_000_000
STATES = [
    (1.4, 10.0, 10.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0),
    (1.43, 9.99, 10.002, 0.004, -0.01, 1.02, 0.003, -0.002, 0.01, -0.02),
    (1.46, 9.98, 10.004, 0.006, -0.02, 1.05, 0.004, -0.003, 0.012, -0.03),
    (1.49, 9.96, 10.006, 0.007, -0.03, 1.07, 0.005, -0.004, 0.011, -0.035),
]
FINS = [(0.0, 0.0, 0.0, 0.0), (0.003, -0.002, 0.001, 0.0), (0.006, -0.004, 0.002, 0.001), (0.009, -0.006, 0.003, 0.0)]


def make(cls, context, **params):
    return cls(context=context, parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])


def capture(publisher):
    sent: list = []
    publisher.publish = lambda msg: sent.append(published_message(publisher, msg))
    return sent


def odom(stamp, state):
    return odometry_from_state5(stamp, state)


def applied(stamp, fins, thrust):
    return joint_state_from_values(stamp, NAMES, positions=(*fins, 0.0), efforts=(0.0,) * 4 + (thrust,))


def kinematic(stamp, d_alpha, d_beta):
    return vector3_stamped_from_values(stamp, (d_alpha, d_beta, 0.0))


def case2(section):
    return load_scenario(CASE2)[section]


# --- guidance --------------------------------------------------------------------------------

def test_guidance_outputs_equal_the_cores(context):
    params = case2("guidance")
    node = make(XAUVGuidanceNode, context, **params)
    try:
        refs, cmds, rates = capture(node._reference_pub), capture(node._command_pub), capture(node._rate_pub)
        reference = XAUVReference(XAUVReferenceConfig.from_parameters(params))
        guidance = XAUVGuidance(XAUVGuidanceConfig.from_parameters(params))
        for k, state in enumerate(STATES):
            stamp = 5 * DT + k * DT
            d_alpha, d_beta = 1e-3 * k, -2e-3 * k
            node.on_kinematic_estimate(kinematic(stamp, d_alpha, d_beta))   # arrival order is free
            node.on_odom(odom(stamp, state))
            seen = state5_from_odometry(odom(stamp, state))
            ref = reference.sample(seconds_from_ns(stamp))
            out = guidance.step(stamp, seen, ref, d_alpha, d_beta)
            assert len(refs) == len(cmds) == len(rates) == k + 1
            for msg in (refs[-1], cmds[-1], rates[-1]):
                assert ns_from_time(msg.header.stamp) == stamp
            assert frd_from_twist_stamped(cmds[-1]) == ((out.u_d, 0.0, 0.0), (0.0, out.q_d, out.r_d))
            assert frd_from_twist_stamped(rates[-1]) == ((out.u_d_dot, 0.0, 0.0), (0.0, out.q_d_dot, out.r_d_dot))
            eta, eta_dot = ned_from_reference(refs[-1])
            assert eta[:3] == (ref.x, ref.y, ref.z)                        # ENU <-> NED swap: exact
            assert eta_dot == (ref.x_dot, ref.y_dot, ref.z_dot, out.errors.theta_d_dot, out.errors.psi_d_dot)
            assert eta[3] == pytest.approx(out.errors.theta_d, abs=1e-12)  # through a quaternion
            assert eta[4] == pytest.approx(out.errors.psi_d, abs=1e-12)
        assert refs[0].child_frame_id == "map" and cmds[0].header.frame_id == "base_link"
        assert node.health.total_rejected == 0
    finally:
        node.destroy_node()


@pytest.mark.parametrize("mode", ["lockstep", "realtime"])
def test_sim_time_clock_follows_completed_steps_in_lockstep_and_clock_topic_in_realtime(context, mode):
    node = make(XAUVGuidanceNode, context, use_sim_time=True, mode=mode)
    try:
        assert node.get_clock().ros_time_is_active                          # use_sim_time stays true
        clock_subscriptions = [s for s in node.subscriptions if s.topic_name == "/clock"]
        assert len(clock_subscriptions) == (0 if mode == "lockstep" else 1)
        stamp = 7 * DT
        node.on_kinematic_estimate(kinematic(stamp, 0.0, 0.0))
        assert node.get_clock().now().nanoseconds == 0                      # the step is not complete yet
        node.on_odom(odom(stamp, STATES[0]))
        assert node.get_clock().now().nanoseconds == (stamp if mode == "lockstep" else 0)
    finally:
        node.destroy_node()


def test_guidance_rejections_are_counted_and_get_no_answer(context):
    node = make(XAUVGuidanceNode, context)
    try:
        cmds = capture(node._command_pub)
        capture(node._reference_pub), capture(node._rate_pub)
        node.on_kinematic_estimate(kinematic(0, math.nan, 0.0))          # NaN
        bad = odom(0, STATES[0])
        bad.header.frame_id = "odom"                                     # wrong frame
        node.on_odom(bad)
        inf = kinematic(0, 0.0, 0.0)
        inf.vector.y = math.inf
        node.on_kinematic_estimate(inf)
        assert cmds == []
        node.on_odom(odom(DT, STATES[0]))
        node.on_kinematic_estimate(kinematic(DT, 0.0, 0.0))
        assert len(cmds) == 1
        node.on_odom(odom(DT, STATES[1]))                                # repeated stamp
        node.on_kinematic_estimate(kinematic(0, 0.0, 0.0))               # stale stamp
        assert len(cmds) == 1
        assert node.health.rejected["disturbance/kinematic_estimate"] == 3
        assert node.health.rejected["odom"] == 2
        assert node.health.total_rejected == 5
        assert all(math.isfinite(v) for v in frd_from_twist_stamped(cmds[-1])[0])
    finally:
        node.destroy_node()


def _path(points_enu, frame="map", stamp_ns=0):
    msg = PathMsg()
    msg.header.frame_id = frame
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp_ns, 1_000_000_000)
    for x, y, z in points_enu:
        pose = PoseStamped()
        pose.header.frame_id = frame
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = x, y, z
        pose.pose.orientation.w = 1.0
        msg.poses.append(pose)
    return msg


def test_guidance_path_is_converted_enu_to_ned(context):
    node = make(XAUVGuidanceNode, context, **{"reference.type": "path", "reference.path_speed": 1.0})
    try:
        # ENU (east, north, up): 10 m north at 5 m depth, then 10 m east
        node.on_path(_path([(0.0, 0.0, -5.0), (0.0, 10.0, -5.0), (10.0, 10.0, -5.0)]))
        assert node.health.total_rejected == 0
        s = node.reference.sample(0.0)
        assert (s.x, s.y, s.z) == (0.0, 0.0, 5.0)
        s = node.reference.sample(10.0)
        assert (s.x, s.y, s.z) == pytest.approx((10.0, 0.0, 5.0))
        s = node.reference.sample(20.0)
        assert (s.x, s.y, s.z) == pytest.approx((10.0, 10.0, 5.0))
        node.on_path(_path([(0.0, 0.0, 0.0), (1.0, 0.0, 0.0)], frame="base_link"))   # wrong frame
        node.on_path(_path([(0.0, 0.0, 0.0)]))                                        # one waypoint
        node.on_path(_path([(0.0, 0.0, 0.0), (math.nan, 0.0, 0.0)]))
        assert node.health.rejected["guidance/path"] == 3
        assert node.reference.sample(20.0).y == pytest.approx(10.0)                   # path unchanged
    finally:
        node.destroy_node()


def test_guidance_path_refused_for_a_parametric_reference(context):
    node = make(XAUVGuidanceNode, context)
    try:
        node.on_path(_path([(0.0, 0.0, 0.0), (1.0, 0.0, 0.0)]))
        assert node.health.rejected["guidance/path"] == 1
    finally:
        node.destroy_node()


def test_guidance_invalid_gain_refused_with_the_rule(context):
    with pytest.raises(ParameterError, match=r"k3 - 1/\(2 xi1\) > 0 \(eq. \(28\)\)"):
        make(XAUVGuidanceNode, context, k3=0.01, xi1=10.0)
    with pytest.raises(ParameterError, match=r"0 < r2 < 1"):
        make(XAUVGuidanceNode, context, r2=1.2)


# --- observer --------------------------------------------------------------------------------

def stamped(messages: list[Any], stamp_ns: int) -> Any:
    """The one message of ``messages`` stamped ``stamp_ns``."""
    found = [m for m in messages if ns_from_time(m.header.stamp) == stamp_ns]
    assert len(found) == 1, (stamp_ns, [ns_from_time(m.header.stamp) for m in messages])
    return found[0]


def test_observer_outputs_equal_the_core(context):
    params = case2("observer")
    node = make(XAUVObserverNode, context, **params)
    try:
        wrenches, kins = capture(node._estimate_pub), capture(node._kinematic_pub)
        core = XAUVObserver(XAUVObserverConfig.from_parameters(params))
        for k, (state, fins) in enumerate(zip(STATES, FINS)):
            stamp = k * DT
            thrust = 3.0 + 0.1 * k
            node.on_odom(odom(stamp, state))
            node.on_applied(applied(stamp, fins, thrust))
            out = core.step(stamp, state=state5_from_odometry(odom(stamp, state)), fins=fins, thrust=thrust)
            # stamp k was published after step k (k < 2) or, from k = 2 on, ahead after step k-1
            wrench, kin = stamped(wrenches, stamp), stamped(kins, stamp)
            assert frd_from_wrench_stamped(wrench) == ((out.force_u, 0.0, 0.0), (0.0, out.moment_q, out.moment_r))
            assert wrench.wrench.torque.y == -out.moment_q                       # FLU on the topic
            assert values_from_vector3_stamped(kin) == (out.d_alpha, out.d_beta, 0.0)
            if k >= 1:   # the period is known from two stamps: the next stamp's estimates are out already
                assert ns_from_time(wrenches[-1].header.stamp) == ns_from_time(kins[-1].header.stamp) == stamp + DT
        assert [ns_from_time(m.header.stamp) for m in wrenches] == [k * DT for k in range(len(STATES) + 1)]
        assert len(kins) == len(STATES) + 1
        assert out.force_u != 0.0 and out.d_alpha != 0.0                                # not trivially zero
    finally:
        node.destroy_node()


def test_observer_rejections_are_counted_and_get_no_answer(context):
    node = make(XAUVObserverNode, context)
    try:
        wrenches = capture(node._estimate_pub)
        capture(node._kinematic_pub)
        nan = applied(0, FINS[1], 3.0)
        nan.position[2] = math.nan
        node.on_applied(nan)
        partial = joint_state_from_values(0, NAMES[:3], positions=(0.0, 0.0, 0.0))  # no fin4, no thrust
        node.on_applied(partial)
        unknown = joint_state_from_values(0, ("fin1", "rudder"), positions=(0.0, 0.0))
        node.on_applied(unknown)
        bad = odom(0, STATES[0])
        bad.child_frame_id = "map"
        node.on_odom(bad)
        assert wrenches == []
        node.on_odom(odom(DT, STATES[0]))
        node.on_applied(applied(DT, FINS[0], 3.0))
        assert len(wrenches) == 1
        node.on_applied(applied(DT, FINS[0], 3.0))             # repeated
        node.on_odom(odom(0, STATES[1]))                       # backwards
        assert len(wrenches) == 1
        assert node.health.rejected["actuators/applied"] == 4
        assert node.health.rejected["odom"] == 2
    finally:
        node.destroy_node()


def test_observer_invalid_gain_refused_with_the_rule(context):
    with pytest.raises(ParameterError, match=r"lipschitz.u > 0"):
        make(XAUVObserverNode, context, **{"lipschitz.u": -0.05})


# --- controller ------------------------------------------------------------------------------

def feed_controller(node, stamp, state, command, rates, forces):
    node.on_estimate(wrench_stamped_from_frd(stamp, (forces[0], 0.0, 0.0), (0.0, forces[1], forces[2])))
    node.on_command_rate(twist_stamped_from_frd(stamp, (rates[0], 0.0, 0.0), (0.0, rates[1], rates[2])))
    node.on_command(twist_stamped_from_frd(stamp, (command[0], 0.0, 0.0), (0.0, command[1], command[2])))
    node.on_odom(odom(stamp, state))


def test_controller_output_equals_the_core(context):
    params = case2("controller")
    node = make(XAUVControllerNode, context, **params)
    try:
        sent = capture(node._pub)
        core = XAUVFTTSMC(XAUVFTTSMCConfig.from_parameters(params))
        assert node.method == "fttsmc" and set(XAUV_LAWS) >= {"fttsmc"}
        for k, state in enumerate(STATES):
            stamp = 3 * DT + k * DT
            command = (1.5 + 0.01 * k, 0.01 * k, -0.02 * k)
            rates = (0.001 * k, -0.002 * k, 0.003)
            forces = (0.1 * k, -0.02, 0.03 * k)
            feed_controller(node, stamp, state, command, rates, forces)
            out = core.step(stamp, state=state5_from_odometry(odom(stamp, state)), command=command,
                            command_rates=rates, estimate_forces=forces)
            msg = sent[-1]
            assert ns_from_time(msg.header.stamp) == stamp
            assert frd_from_wrench_stamped(msg) == ((out.thrust, 0.0, 0.0), (0.0, out.tau_q, out.tau_r))
        assert len(sent) == len(STATES)
    finally:
        node.destroy_node()


def test_controller_rejections_are_counted_and_get_no_answer(context):
    node = make(XAUVControllerNode, context)
    try:
        sent = capture(node._pub)
        bad = twist_stamped_from_frd(0, (1.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        bad.twist.angular.z = math.nan
        node.on_command(bad)
        wrong = wrench_stamped_from_frd(0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), frame_id="map")
        node.on_estimate(wrong)
        node.on_command_rate(twist_stamped_from_frd(0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
        node.on_odom(odom(0, STATES[0]))
        assert sent == []
        feed_controller(node, DT, STATES[0], (1.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        assert len(sent) == 1
        feed_controller(node, DT, STATES[0], (1.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))  # repeated
        assert len(sent) == 1
        assert node.health.rejected["guidance/command"] == 2
        assert node.health.rejected["disturbance/estimate"] == 2
        assert node.health.rejected["guidance/command_rate"] == 1
        assert node.health.rejected["odom"] == 1
        force, torque = frd_from_wrench_stamped(sent[-1])
        assert all(math.isfinite(v) for v in (*force, *torque))
    finally:
        node.destroy_node()


def test_controller_invalid_gain_and_method_refused(context):
    with pytest.raises(ParameterError, match=r"k7 - 1/\(2 sigma1\) > 0 \(eq. \(36\)\)"):
        make(XAUVControllerNode, context, k7=0.001, sigma1=100.0)
    with pytest.raises(ParameterError, match=r"method in \('fttsmc',"):
        make(XAUVControllerNode, context, method="pid")


def test_controller_declares_only_its_laws_parameters(context):
    node = make(XAUVControllerNode, context, k8=2.5, not_a_gain=1.0)
    try:
        assert node.has_parameter("k8") and node.get_parameter("k8").value == 2.5
        assert not node.has_parameter("not_a_gain")
        assert node.health.flags["unknown_parameters"] == "not_a_gain"
    finally:
        node.destroy_node()


@pytest.mark.parametrize("module, args, rule", [
    ("controller_nodes.xauv_controller_node", ["-p", "k9:=0.001"], "k9 - 1/(2 sigma2) > 0"),
    ("guidance_node.xauv_guidance_node", ["-p", "k5:=0.001"], "k5 - 1/(2 xi2) > 0"),
    ("controller_nodes.xauv_observer_node", ["-p", "lipschitz.q:=0.0"], "lipschitz.q > 0"),
])
def test_invalid_parameter_stops_the_process_with_exit_2(module, args, rule):
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", RMW_IMPLEMENTATION="rmw_fastrtps_cpp",
               ROS_DOMAIN_ID=str(100 + os.getpid() % 100), PYTHONPATH=str(ROOT))
    proc = subprocess.run([sys.executable, "-m", module, "--ros-args", *args], env=env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2, proc.stderr
    assert rule in proc.stderr


# --- the five nodes' callbacks chained: the in-process loop, bit for bit ----------------------

def test_node_chain_reproduces_the_in_process_loop(context):
    """Plant core -> messages -> observer, guidance, controller, allocator nodes -> plant core,
    for 5 s of Case 2, against :class:`XAUVLoop`: the same states, bit for bit."""
    sections = load_scenario(CASE2)
    loop = XAUVLoop(sections)
    rec = loop.run(5.0)
    plant = XAUVPlant(XAUVPlantConfig.from_parameters(sections["plant"]))
    observer = make(XAUVObserverNode, context, **sections["observer"])
    guidance = make(XAUVGuidanceNode, context, **sections["guidance"])
    controller = make(XAUVControllerNode, context, **sections["controller"])
    allocator = make(XAUVAllocatorNode, context, **sections["allocator"])
    nodes = (observer, guidance, controller, allocator)
    try:
        estimates, kins = capture(observer._estimate_pub), capture(observer._kinematic_pub)
        refs, cmds = capture(guidance._reference_pub), capture(guidance._command_pub)
        rates = capture(guidance._rate_pub)
        wrenches, actuators = capture(controller._pub), capture(allocator._pub)
        states = []
        while plant.time_ns < 5_000_000_000:
            t = plant.time_ns
            states.append(plant.state)
            o = odometry_from_state5(t, plant.state)
            observer.on_odom(o)
            observer.on_applied(applied(t, plant.fins, plant.thrust))
            guidance.on_odom(o)
            guidance.on_kinematic_estimate(stamped(kins, t))
            controller.on_odom(o)
            controller.on_command(cmds[-1])
            controller.on_command_rate(rates[-1])
            controller.on_estimate(stamped(estimates, t))
            allocator.on_odom(o)
            allocator.on_reference(refs[-1])
            allocator.on_wrench(wrenches[-1])
            fins, thrust = parse_actuator_command(actuators[-1], NAMES[:4], "propeller")
            assert ns_from_time(actuators[-1].header.stamp) == t
            plant.step([fins[i] for i in range(4)], thrust)
        assert len(states) == len(rec.state) == 250
        assert states == rec.state
        assert plant.state == rec.final_state
        assert all(n.health.total_rejected == 0 for n in nodes)
    finally:
        for n in nodes:
            n.destroy_node()
