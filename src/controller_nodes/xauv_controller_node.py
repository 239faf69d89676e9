"""``xauv_controller``: the XAUV dynamics laws of seed 002 as a ROS 2 node (node ``controller``).

A thin wrapper around the law that parameter ``method`` picks from
:data:`controller_nodes.xauv_laws.XAUV_LAWS` (now only 'fttsmc', :class:`XAUVFTTSMC`); the law's
own parameters are declared after ``method`` is read, so a node only knows (and checks) the gains
of its law.  Per stamp it does exactly what :mod:`marine_tools.xauv_loop` does (step 5 there):

* inputs, synchronised on the exact stamp: ``odom`` (5-DOF state), ``guidance/command``
  (TwistStamped: linear.x = u_d, angular FRD (0, q_d, r_d)), ``guidance/command_rate`` (their
  derivatives, the same way) and ``disturbance/estimate`` (WrenchStamped: force.x = F_u, torque
  FRD (0, M_q, M_r));
* ``out = law.step(t_k, state, (u_d, q_d, r_d), (u_d_dot, q_d_dot, r_d_dot), (F_u, M_q, M_r))``;
* ``wrench/command`` stamped t_k: force FRD (X_T, 0, 0), torque FRD (0, tau_q, tau_r), in FLU.

Rejected inputs (NaN/Inf, wrong frames, repeated or backward stamps, a rejected law step) are
counted on ``diagnostics`` and get no answer; the law's state is untouched by them.
"""

from __future__ import annotations

import sys
from typing import Any, Sequence

from geometry_msgs.msg import TwistStamped, WrenchStamped
from nav_msgs.msg import Odometry

from controller_nodes.xauv_laws import XAUV_LAWS, LawOutput, XAUVLaw, law_spec
from marine_msgs_py.conversions import (
    frd_from_twist_stamped, frd_from_wrench_stamped, ns_from_time, wrench_stamped_from_frd, xauv_state_from_odometry,
)
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.lockstep import InputSynchronizer
from marine_msgs_py.node_base import MarineNode, run_node
from marine_msgs_py.parameters import DIAGNOSTICS_PERIOD_PARAMETER, QOS_DEPTH_PARAMETER, ParameterSpec
from marine_msgs_py.qos import lockstep_qos
from marine_msgs_py.timeutil import ns_from_seconds
from marine_msgs_py.topics import DISTURBANCE_ESTIMATE, GUIDANCE_COMMAND, GUIDANCE_COMMAND_RATE, ODOM, WRENCH_COMMAND

__all__ = ["NODE_PARAMETERS", "XAUVControllerNode", "main"]

NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("method", "fttsmc", f"dynamics law, one of {tuple(XAUV_LAWS)} (its gains are declared after it)"),
    QOS_DEPTH_PARAMETER,
    DIAGNOSTICS_PERIOD_PARAMETER,
)


class XAUVControllerNode(MarineNode):
    """The seed 002 controller node; see the module docstring for the protocol."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("controller", NODE_PARAMETERS, **kwargs)
        p = self.parameters
        self.method: str = p["method"]
        spec = law_spec(self.method)
        self.config = spec.config_class.from_parameters(p)
        self.law: XAUVLaw = spec.core_class(self.config)
        self._sync = InputSynchronizer(("odom", "command", "rate", "estimate"))
        self._diagnostics_period_ns = ns_from_seconds(p["diagnostics_period"])
        self._next_diagnostics_ns = 0
        self.last_output: LawOutput | None = None
        qos = lockstep_qos(int(p["qos_depth"]))
        self._pub = self.create_publisher(WrenchStamped, WRENCH_COMMAND, qos)
        self.create_subscription(Odometry, ODOM, self.on_odom, qos)
        self.create_subscription(TwistStamped, GUIDANCE_COMMAND, self.on_command, qos)
        self.create_subscription(TwistStamped, GUIDANCE_COMMAND_RATE, self.on_command_rate, qos)
        self.create_subscription(WrenchStamped, DISTURBANCE_ESTIMATE, self.on_estimate, qos)
        self.health.flags["method"] = self.method

    def more_parameters(self, declared: dict[str, Any]) -> Sequence[ParameterSpec]:
        """The parameters of the law that ``method`` names (ParameterError if it names none)."""
        return law_spec(declared["method"]).parameters

    # --- inputs -----------------------------------------------------------------------------
    def on_odom(self, msg: Odometry) -> None:
        """Vehicle state [x, y, z, theta, psi, u, v, w, q, r] (NED/FRD)."""
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            state = xauv_state_from_odometry(msg)
        except MessageRejected as exc:
            self.reject(ODOM, str(exc))
            return
        self._add("odom", ODOM, stamp_ns, state)

    def on_command(self, msg: TwistStamped) -> None:
        """Virtual commands (u_d, q_d, r_d)."""
        self._twist("command", GUIDANCE_COMMAND, msg)

    def on_command_rate(self, msg: TwistStamped) -> None:
        """Derivatives (u_d_dot, q_d_dot, r_d_dot) of the virtual commands."""
        self._twist("rate", GUIDANCE_COMMAND_RATE, msg)

    def on_estimate(self, msg: WrenchStamped) -> None:
        """Disturbance estimate as forces (F_u, M_q, M_r)."""
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            force, torque = frd_from_wrench_stamped(msg)
        except MessageRejected as exc:
            self.reject(DISTURBANCE_ESTIMATE, str(exc))
            return
        self._add("estimate", DISTURBANCE_ESTIMATE, stamp_ns, (force[0], torque[1], torque[2]))

    def _twist(self, name: str, topic: str, msg: TwistStamped) -> None:
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            linear, angular = frd_from_twist_stamped(msg)
        except MessageRejected as exc:
            self.reject(topic, str(exc))
            return
        self._add(name, topic, stamp_ns, (linear[0], angular[1], angular[2]))

    def _add(self, name: str, topic: str, stamp_ns: int, value: Any) -> None:
        try:
            inputs = self._sync.add(name, stamp_ns, value)
        except MessageRejected as exc:
            self.reject(topic, str(exc))
            return
        self.health.flags["dropped_incomplete_steps"] = str(self._sync.dropped_incomplete)
        if inputs is not None:
            self.step(stamp_ns, inputs)

    # --- one control step -------------------------------------------------------------------
    def step(self, stamp_ns: int, inputs: dict[str, Any]) -> None:
        """Law step for the complete input set of ``stamp_ns``; publish ``wrench/command``."""
        try:
            out = self.law.step(stamp_ns, inputs["odom"], inputs["command"], inputs["rate"], inputs["estimate"])
        except MessageRejected as exc:
            self.reject(ODOM, str(exc))
            return
        self._pub.publish(wrench_stamped_from_frd(stamp_ns, (out.thrust, 0.0, 0.0), (0.0, out.tau_q, out.tau_r)))
        self.last_output = out
        if stamp_ns >= self._next_diagnostics_ns:
            self._next_diagnostics_ns = stamp_ns + self._diagnostics_period_ns
            flags = self.health.flags
            flags["thrust"], flags["tau_q"], flags["tau_r"] = (f"{v:.6g}" for v in (out.thrust, out.tau_q, out.tau_r))
            self.publish_diagnostics(stamp_ns)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``xauv_controller``."""
    sys.exit(run_node(XAUVControllerNode, args))


if __name__ == "__main__":
    main()
