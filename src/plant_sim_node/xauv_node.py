"""``xauv_plant``: the XAUV plant as a ROS 2 node (thin wrapper around :class:`XAUVPlant`).

Publishes ``/clock``, ``odom``, ``actuators/applied``, ``disturbance/truth`` and ``diagnostics``;
subscribes ``actuators/command``.  Lock-step (default): step k is published, the command stamped
t_k is awaited, then the plant integrates to t_k+1.  Real-time: a wall timer steps the plant
with the latest command held, and a command older than ``command_timeout`` puts the plant in
fail-safe (zero thrust, fins commanded neutral).
"""

from __future__ import annotations

import sys
import time
from typing import Any

from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from rclpy.duration import Duration
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState

from marine_msgs_py.conversions import (
    joint_state_from_values, joint_values_from_message, ns_from_time, odometry_from_xauv_state,
    time_from_ns, wrench_stamped_from_frd,
)
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.lockstep import CommandGate, StampOrder
from marine_msgs_py.node_base import MarineNode, run_node
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.qos import lockstep_qos
from marine_msgs_py.timeutil import ns_from_seconds
from marine_msgs_py.topics import ACTUATORS_APPLIED, ACTUATORS_COMMAND, CLOCK, DISTURBANCE_TRUTH, ODOM
from plant_sim_node.xauv_plant import PLANT_PARAMETERS, XAUVPlant, XAUVPlantConfig

__all__ = ["NODE_PARAMETERS", "XAUVPlantNode", "main", "parse_actuator_command"]

NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("mode", "lockstep", "'lockstep' (plant-owned clock, waits for each command) or 'realtime'"),
    ParameterSpec("command_timeout", 0.5, "real-time: wall seconds without a valid command before fail-safe", 1e-3, 60.0),
    ParameterSpec("lockstep_timeout", 20.0, "lock-step: wall seconds waiting for one command before aborting (0: never)", 0.0, 3600.0),
    ParameterSpec("min_subscribers", 1, "lock-step: odom subscribers to wait for before step 0", 0, 100),
    ParameterSpec("qos_depth", 10, "history depth of the lock-step topics", 1, 10000),
    ParameterSpec("diagnostics_period", 1.0, "sim seconds between diagnostics messages", 1e-3, 3600.0),
)


def parse_actuator_command(
    msg: JointState, fin_names: tuple[str, ...], propeller_name: str
) -> tuple[dict[int, float], float | None]:
    """({fin index: angle}, thrust or None) of an ``actuators/command``; partial commands allowed."""
    names = (*fin_names, propeller_name)
    positions = joint_values_from_message(msg, "position", names) if msg.position else {}
    efforts = joint_values_from_message(msg, "effort", names) if msg.effort else {}
    if not msg.position and not msg.effort:
        if msg.name:
            text = f"actuator command names {list(msg.name)} but carries no position or effort"
            raise MessageRejected(text)
        raise MessageRejected("actuator command is empty")
    fins = {i: positions[n] for i, n in enumerate(fin_names) if n in positions}
    thrust = efforts.get(propeller_name)
    if not fins and thrust is None:
        raise MessageRejected("actuator command sets no fin position and no propeller effort")
    return fins, thrust


class XAUVPlantNode(MarineNode):
    """The XAUV plant node; see the module docstring for the protocol."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("plant", (*PLANT_PARAMETERS, *NODE_PARAMETERS), **kwargs)
        p = self.parameters
        self.config = XAUVPlantConfig.from_parameters(p)
        self.mode = p["mode"]
        if self.mode not in ("lockstep", "realtime"):
            msg = f"parameter 'mode' = {self.mode!r} must be 'lockstep' or 'realtime'"
            raise ParameterError(msg)
        self.plant = XAUVPlant(self.config)
        description = self.config.description
        self._fin_names = description.fins.names
        self._propeller = description.propeller_name
        self._actuator_names = description.actuator_names
        self._fin_command = list(self.config.initial_fins)
        self._thrust_command = 0.0
        self._gate = CommandGate()
        self._stamp_order = StampOrder()
        self._awaiting_since = 0.0
        self._last_command_wall: float | None = None
        self._fail_safe = False
        self._previous_fins = self.plant.fins
        self._next_diagnostics_ns = 0
        self._diagnostics_period_ns = ns_from_seconds(p["diagnostics_period"])
        qos = lockstep_qos(int(p["qos_depth"]))
        self._clock_pub = self.create_publisher(Clock, CLOCK, qos)
        self._odom_pub = self.create_publisher(Odometry, ODOM, qos)
        self._applied_pub = self.create_publisher(JointState, ACTUATORS_APPLIED, qos)
        self._truth_pub = self.create_publisher(WrenchStamped, DISTURBANCE_TRUTH, qos)
        self.create_subscription(JointState, ACTUATORS_COMMAND, self.on_command, qos)
        if self.mode == "lockstep":
            self._min_subscribers = int(p["min_subscribers"])
            self._lockstep_timeout = float(p["lockstep_timeout"])
            self._start_timer = self.create_timer(0.01, self._start_when_subscribed)
            self.create_timer(0.1, self._check_lockstep_timeout)
        else:
            self._command_timeout = float(p["command_timeout"])
            self.create_timer(self.config.control_period_ns * 1e-9, self.on_realtime_tick)
            self.publish_step()

    # --- publishing -------------------------------------------------------------------------
    def publish_step(self) -> None:
        """Publish the outputs of the current step (all stamped with its sim time)."""
        plant = self.plant
        t_ns = plant.time_ns
        clock = Clock()
        clock.clock = time_from_ns(t_ns)
        self._clock_pub.publish(clock)
        self._odom_pub.publish(odometry_from_xauv_state(t_ns, plant.state))
        period = self.config.control_period_ns * 1e-9
        rates = [(a - b) / period for a, b in zip(plant.fins, self._previous_fins)]
        self._applied_pub.publish(joint_state_from_values(
            t_ns, self._actuator_names,
            positions=(*plant.fins, 0.0), velocities=(*rates, 0.0), efforts=(0.0, 0.0, 0.0, 0.0, plant.thrust),
        ))
        d = plant.disturbance_forces()
        self._truth_pub.publish(wrench_stamped_from_frd(t_ns, d[0:3], (0.0, d[3], d[4])))
        if t_ns >= self._next_diagnostics_ns:
            self._next_diagnostics_ns = t_ns + self._diagnostics_period_ns
            level = DiagnosticStatus.ERROR if self._fail_safe else None
            self.publish_diagnostics(t_ns, level=level, message="fail-safe: no valid command" if self._fail_safe else "")

    # --- lock-step --------------------------------------------------------------------------
    def _start_when_subscribed(self) -> None:
        if self.count_subscribers(ODOM) < self._min_subscribers:
            return
        self._start_timer.cancel()
        self._publish_and_await()

    def _publish_and_await(self) -> None:
        self.publish_step()
        self._gate.await_stamp(self.plant.time_ns)
        self._awaiting_since = time.monotonic()

    def _check_lockstep_timeout(self) -> None:
        if self._gate.awaited_ns is None or self._lockstep_timeout <= 0.0:
            return
        waited = time.monotonic() - self._awaiting_since
        if waited > self._lockstep_timeout:
            self.get_logger().error(
                f"lock-step: no valid '{ACTUATORS_COMMAND}' stamped {self._gate.awaited_ns} ns "
                f"within {self._lockstep_timeout} s: aborting the run")
            self.finish(3)

    # --- commands ---------------------------------------------------------------------------
    def on_command(self, msg: JointState) -> None:
        """Validate an actuator command; in lock-step, step the plant when it is the awaited one."""
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            fins, thrust = parse_actuator_command(msg, self._fin_names, self._propeller)
            if self.mode == "lockstep":
                self._gate.accept(stamp_ns)
            else:
                if stamp_ns > self.plant.time_ns:
                    text = f"command stamped {stamp_ns} ns lies in the future (plant at {self.plant.time_ns} ns)"
                    raise MessageRejected(text)
                self._stamp_order.check(stamp_ns, "actuator command")
        except MessageRejected as exc:
            self.reject(ACTUATORS_COMMAND, str(exc))
            return
        for i, angle in fins.items():
            self._fin_command[i] = angle
        if thrust is not None:
            self._thrust_command = thrust
        self._last_command_wall = time.monotonic()
        if self.mode == "lockstep":
            self._advance()
            if self.plant.finished:
                self.publish_step()
                self._flush_and_finish()
            else:
                self._publish_and_await()

    def _advance(self) -> None:
        self._previous_fins = self.plant.fins
        self.plant.step(self._fin_command, self._thrust_command)

    def _flush_and_finish(self) -> None:
        for pub in (self._clock_pub, self._odom_pub, self._applied_pub, self._truth_pub):
            pub.wait_for_all_acked(Duration(seconds=2.0))
        self.finish(0)

    # --- real-time --------------------------------------------------------------------------
    def on_realtime_tick(self) -> None:
        """Real-time step: zero-order hold of the latest command, fail-safe after the timeout."""
        now = time.monotonic()
        stale = self._last_command_wall is None or now - self._last_command_wall > self._command_timeout
        if stale and not self._fail_safe:
            self.get_logger().error("no valid actuator command within the timeout: fail-safe (zero thrust, fins neutral)")
            self.health.flags["fail_safe"] = "true"
        elif not stale and self._fail_safe:
            self.get_logger().info("valid actuator commands again: leaving fail-safe")
            self.health.flags["fail_safe"] = "false"
        self._fail_safe = stale
        if stale:
            self._fin_command = [0.0, 0.0, 0.0, 0.0]
            self._thrust_command = 0.0
        self._advance()
        self.publish_step()
        if self.plant.finished:
            self._flush_and_finish()


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``xauv_plant``."""
    sys.exit(run_node(XAUVPlantNode, args))


if __name__ == "__main__":
    main()
