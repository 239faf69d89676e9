"""``xauv_controller``: the XAUV dynamics laws of seed 002 as a ROS 2 node (node ``controller``).

A thin wrapper around the law that parameter ``method`` picks from
:data:`controller_nodes.xauv_laws.XAUV_LAWS` (now only 'fttsmc', :class:`XAUVFTTSMC`); the law's
own parameters are declared after ``method`` is read, so a node only knows (and checks) the gains
of its law.  Per stamp it does exactly what :mod:`marine_tools.xauv_loop` does (step 5 there):

* inputs, synchronised on the exact stamp: ``odom`` (5-DOF state), ``guidance/command``
  (TwistStamped: linear.x = u_d, angular FRD (0, q_d, r_d)), ``guidance/command_rate`` (their
  derivatives, the same way) and ``disturbance/estimate`` (WrenchStamped: force.x = F_u, torque
  FRD (0, M_q, M_r); not subscribed when the law's ``use_disturbance_estimate`` is false: no observer node);
* ``out = law.step(t_k, state=..., command=(u_d, q_d, r_d), command_rates=(u_d_dot, q_d_dot, r_d_dot),
  estimate_forces=(F_u, M_q, M_r))``;
* ``wrench/command`` stamped t_k: force FRD (X_T, 0, 0), torque FRD (0, tau_q, tau_r), in FLU.

Rejected inputs (NaN/Inf, wrong frames, repeated, backward or future stamps, a rejected law step)
are counted on ``diagnostics`` and get no answer; the law's state is untouched by them.  In
real-time mode an input silent for ``input_timeout`` makes the node publish a zero wrench (see
:mod:`marine_msgs_py.sync_node`).
"""

from __future__ import annotations

import sys
from collections.abc import Mapping, Sequence
from functools import partial
from typing import Any

from geometry_msgs.msg import TwistStamped, WrenchStamped
from nav_msgs.msg import Odometry

from controller_nodes.contracts import ControlOutput, XAUVLaw
from controller_nodes.xauv_laws import XAUV_LAWS, law_spec, law_uses_estimate
from marine_msgs_py.conversions import (
    frd_from_twist_stamped,
    frd_from_wrench_stamped,
    state5_from_odometry,
    wrench_stamped_from_frd,
)
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.topics import DISTURBANCE_ESTIMATE, GUIDANCE_COMMAND, GUIDANCE_COMMAND_RATE, ODOM, WRENCH_COMMAND

__all__ = ["NODE_PARAMETERS", "XAUVControllerNode", "main"]

#: ``method``, then the time mode, watchdog, QoS depth and diagnostics cadence of :mod:`marine_msgs_py.sync_node`.
NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("method", "fttsmc", f"dynamics law, one of {tuple(XAUV_LAWS)} (its gains are declared after it)",
                  read_only=True),
    *SYNC_NODE_PARAMETERS,
)


def _surge_pitch_yaw_twist(msg: TwistStamped, body_frame: str) -> tuple[float, float, float]:
    linear, angular = frd_from_twist_stamped(msg, frame_id=body_frame)
    return (linear[0], angular[1], angular[2])


def _surge_pitch_yaw_wrench(msg: WrenchStamped, body_frame: str) -> tuple[float, float, float]:
    force, torque = frd_from_wrench_stamped(msg, frame_id=body_frame)
    return (force[0], torque[1], torque[2])


class XAUVControllerNode(SynchronizedNode):
    """The seed 002 controller node; see the module docstring for the protocol."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("controller", NODE_PARAMETERS[:1], **kwargs)
        p = self.parameters
        self.method: str = p["method"]
        spec = law_spec(self.method)
        self.config = spec.config_class.from_parameters(p)
        self.law: XAUVLaw = spec.core_class(self.config)
        self.last_output: ControlOutput | None = None
        self._pub = self.create_publisher(WrenchStamped, WRENCH_COMMAND, self.qos)
        world, body = self.frames.world, self.frames.body
        self.add_input("odom", Odometry, ODOM,
                       partial(state5_from_odometry, frame_id=world, child_frame_id=body), self.on_odom)
        self.add_input("command", TwistStamped, GUIDANCE_COMMAND, partial(_surge_pitch_yaw_twist, body_frame=body),
                       self.on_command)
        self.add_input("rate", TwistStamped, GUIDANCE_COMMAND_RATE, partial(_surge_pitch_yaw_twist, body_frame=body),
                       self.on_command_rate)
        if law_uses_estimate(self.law):   # false: runs without the observer node (D_hat = 0)
            self.add_input("estimate", WrenchStamped, DISTURBANCE_ESTIMATE,
                           partial(_surge_pitch_yaw_wrench, body_frame=body), self.on_estimate)
        self.health.flags["method"] = self.method

    def more_parameters(self, declared: dict[str, Any]) -> Sequence[ParameterSpec]:
        """The parameters of the law that ``method`` names (ParameterError if it names none)."""
        return law_spec(declared["method"]).parameters

    # --- inputs -----------------------------------------------------------------------------
    def on_odom(self, msg: Odometry) -> None:
        """Vehicle state [x, y, z, theta, psi, u, v, w, q, r] (NED/FRD)."""
        self.receive("odom", msg)

    def on_command(self, msg: TwistStamped) -> None:
        """Virtual commands (u_d, q_d, r_d)."""
        self.receive("command", msg)

    def on_command_rate(self, msg: TwistStamped) -> None:
        """Derivatives (u_d_dot, q_d_dot, r_d_dot) of the virtual commands."""
        self.receive("rate", msg)

    def on_estimate(self, msg: WrenchStamped) -> None:
        """Disturbance estimate as forces (F_u, M_q, M_r)."""
        self.receive("estimate", msg)

    # --- one control step -------------------------------------------------------------------
    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> ControlOutput:
        """Law step for the complete input set of ``stamp_ns``; publish ``wrench/command``."""
        out = self.law.step(stamp_ns, state=values["odom"], command=values["command"], command_rates=values["rate"],
                            estimate_forces=values.get("estimate", (0.0, 0.0, 0.0)))
        self.require_finite((out.thrust, out.tau_q, out.tau_r), "wrench")
        self._pub.publish(wrench_stamped_from_frd(stamp_ns, (out.thrust, 0.0, 0.0), (0.0, out.tau_q, out.tau_r),
                                                 frame_id=self.frames.body, serialized=True))
        self.last_output = out
        return out

    def report(self, output: ControlOutput) -> None:
        flags = self.health.flags
        flags["thrust"], flags["tau_q"], flags["tau_r"] = (f"{v:.6g}"
                                                           for v in (output.thrust, output.tau_q, output.tau_r))

    def publish_safe_output(self, stamp_ns: int) -> bool:
        """Zero thrust and zero moments (the allocator then holds the fins neutral)."""
        self._pub.publish(wrench_stamped_from_frd(stamp_ns, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), frame_id=self.frames.body,
                                                  serialized=True))
        return True


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``xauv_controller``."""
    sys.exit(run_node(XAUVControllerNode, args))


if __name__ == "__main__":
    main()
