"""``rov5_controller``: the seed 004 tracking laws (:class:`ROV5Controller`) as a ROS 2 node.

Node name ``controller``; parameter ``method`` selects ``ndob_bftsmc``, ``bftsmc``, ``smc`` or
``afsmc`` (gains ``bftsmc.*``, ``smc.*``, ``afsmc.*``; only the selected method's are validated).
An exact-stamp :class:`~marine_msgs_py.lockstep.InputSynchronizer` collects, per stamp t_k:

* ``odom`` (the measured eta, nu),
* ``reference`` and ``reference/acceleration`` (eta_r, eta_r_dot, eta_r_ddot, read with
  ``ned_from_reference`` / ``ned_from_reference_acceleration``),
* ``disturbance/estimate`` (the NDO's tau_hat_d; subscribed only by ``ndob_bftsmc``, the one law
  that uses it; the others get zeros),

runs one controller step and publishes ``wrench/command`` (WrenchStamped, ``base_link`` FLU,
(X, Y, Z, M, N) with roll moment K = 0) stamped t_k.  Rejected inputs (NaN/Inf, wrong frames,
repeated or backward stamps, a pitch at the singularity of J) are counted on ``diagnostics`` and
get no answer; the last valid wrench stands (``last_wrench``) and a non-finite wrench is never
published.
"""

from __future__ import annotations

import math
import sys
from typing import Any

from geometry_msgs.msg import AccelStamped, WrenchStamped
from nav_msgs.msg import Odometry

from controller_nodes.rov5_smc import CONTROLLER_PARAMETERS, ROV5Controller, ROV5ControllerConfig
from marine_msgs_py.conversions import (
    ned_from_reference, ned_from_reference_acceleration, ns_from_time, xauv_state_from_odometry,
)
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.lockstep import InputSynchronizer
from marine_msgs_py.node_base import MarineNode, run_node
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.qos import lockstep_qos
from marine_msgs_py.rov5_messages import wrench5_from_message, wrench_message_from_5
from marine_msgs_py.rov5_model import Vector5
from marine_msgs_py.timeutil import ns_from_seconds
from marine_msgs_py.topics import DISTURBANCE_ESTIMATE, ODOM, REFERENCE, REFERENCE_ACCELERATION, WRENCH_COMMAND

__all__ = ["NODE_PARAMETERS", "ROV5ControllerNode", "main"]

NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("qos_depth", 10, "history depth of the lock-step topics", 1, 10000),
    ParameterSpec("diagnostics_period", 1.0, "sim seconds between diagnostics messages", 1e-3, 3600.0),
)

_ZERO5: Vector5 = (0.0, 0.0, 0.0, 0.0, 0.0)


class ROV5ControllerNode(MarineNode):
    """Tracking-law node; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("controller", (*CONTROLLER_PARAMETERS, *NODE_PARAMETERS), **kwargs)
        p = self.parameters
        self.config = ROV5ControllerConfig.from_parameters(p)
        self.controller = ROV5Controller(self.config)
        self.uses_estimate = self.controller.uses_estimate
        required = ["odom", "reference", "acceleration"] + (["estimate"] if self.uses_estimate else [])
        self._sync = InputSynchronizer(required)
        self.last_wrench: Vector5 | None = None
        self._diagnostics_period_ns = ns_from_seconds(p["diagnostics_period"])
        self._next_diagnostics_ns = 0
        self.health.flags["method"] = self.config.method
        qos = lockstep_qos(int(p["qos_depth"]))
        self._pub = self.create_publisher(WrenchStamped, WRENCH_COMMAND, qos)
        self.create_subscription(Odometry, ODOM, self.on_odom, qos)
        self.create_subscription(Odometry, REFERENCE, self.on_reference, qos)
        self.create_subscription(AccelStamped, REFERENCE_ACCELERATION, self.on_reference_acceleration, qos)
        if self.uses_estimate:
            self.create_subscription(WrenchStamped, DISTURBANCE_ESTIMATE, self.on_estimate, qos)

    # --- inputs -----------------------------------------------------------------------------
    def on_odom(self, msg: Odometry) -> None:
        """Measured state [x y z theta psi u v w q r] (NED/FRD)."""
        self._input("odom", ODOM, msg, xauv_state_from_odometry)

    def on_reference(self, msg: Odometry) -> None:
        """(eta_r, eta_r_dot)."""
        self._input("reference", REFERENCE, msg, ned_from_reference)

    def on_reference_acceleration(self, msg: AccelStamped) -> None:
        """eta_r_ddot."""
        self._input("acceleration", REFERENCE_ACCELERATION, msg, ned_from_reference_acceleration)

    def on_estimate(self, msg: WrenchStamped) -> None:
        """tau_hat_d (X, Y, Z, M, N) of the NDO."""
        self._input("estimate", DISTURBANCE_ESTIMATE, msg, wrench5_from_message)

    def _input(self, name: str, topic: str, msg: Any, read: Any) -> None:
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            value = read(msg)
            inputs = self._sync.add(name, stamp_ns, value)
        except MessageRejected as exc:
            self.reject(topic, str(exc))
            return
        self.health.flags["dropped_incomplete_steps"] = str(self._sync.dropped_incomplete)
        if inputs is not None:
            self.step(stamp_ns, inputs)

    # --- one control step -------------------------------------------------------------------
    def step(self, stamp_ns: int, inputs: dict[str, Any]) -> None:
        """Run the law on the complete input set of ``stamp_ns`` and publish ``wrench/command``."""
        state = inputs["odom"]
        eta_r, eta_r_dot = inputs["reference"]
        estimate = inputs.get("estimate", _ZERO5)
        try:
            tau = self.controller.step(stamp_ns, state[0:5], state[5:10], eta_r=eta_r, eta_r_dot=eta_r_dot,
                                       eta_r_ddot=inputs["acceleration"], disturbance_estimate=estimate)
        except MessageRejected as exc:
            self.reject(ODOM, str(exc))
            return
        if not all(math.isfinite(x) for x in tau):
            self.reject(ODOM, f"wrench at {stamp_ns} ns is not finite: not published")
            return
        self.last_wrench = tau
        self._pub.publish(wrench_message_from_5(stamp_ns, tau))
        if stamp_ns >= self._next_diagnostics_ns:
            self._next_diagnostics_ns = stamp_ns + self._diagnostics_period_ns
            self.health.flags["wrench"] = " ".join(f"{x:.6g}" for x in tau)
            self.publish_diagnostics(stamp_ns)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``rov5_controller``."""
    sys.exit(run_node(ROV5ControllerNode, args))


if __name__ == "__main__":
    main()
