"""``rov5_controller``: the seed 004 tracking laws (:mod:`controller_nodes.rov5_laws`) as a ROS 2 node.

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

import sys
from collections.abc import Mapping
from functools import partial
from typing import Any

from geometry_msgs.msg import AccelStamped, WrenchStamped
from nav_msgs.msg import Odometry

from controller_nodes.rov5_laws import CONTROLLER_PARAMETERS, controller_config, make_controller
from marine_msgs_py.conversions import ned_from_reference, ned_from_reference_acceleration, xauv_state_from_odometry
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.rov5_messages import wrench5_from_message, wrench_message_from_5
from marine_msgs_py.sync_node import SYNC_NODE_PARAMETERS, SynchronizedNode
from marine_msgs_py.topics import DISTURBANCE_ESTIMATE, ODOM, REFERENCE, REFERENCE_ACCELERATION, WRENCH_COMMAND
from marine_vehicles.rov5.model import Vector5

__all__ = ["NODE_PARAMETERS", "ROV5ControllerNode", "main"]

#: Time mode, watchdog, QoS depth and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`).
NODE_PARAMETERS: tuple[ParameterSpec, ...] = SYNC_NODE_PARAMETERS

_ZERO5: Vector5 = (0.0, 0.0, 0.0, 0.0, 0.0)


class ROV5ControllerNode(SynchronizedNode):
    """Tracking-law node; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("controller", CONTROLLER_PARAMETERS, **kwargs)
        self.config = controller_config(self.parameters)
        self.controller = make_controller(self.config)
        self.uses_estimate = self.controller.uses_estimate
        self.last_wrench: Vector5 | None = None
        self.health.flags["method"] = self.config.method
        self._pub = self.create_publisher(WrenchStamped, WRENCH_COMMAND, self.qos)
        world, body = self.frames.world, self.frames.body
        self.add_input("odom", Odometry, ODOM,
                       partial(xauv_state_from_odometry, frame_id=world, child_frame_id=body), self.on_odom)
        self.add_input("reference", Odometry, REFERENCE, partial(ned_from_reference, world_frame=world),
                       self.on_reference)
        self.add_input("acceleration", AccelStamped, REFERENCE_ACCELERATION,
                       partial(ned_from_reference_acceleration, world_frame=world), self.on_reference_acceleration)
        if self.uses_estimate:
            self.add_input("estimate", WrenchStamped, DISTURBANCE_ESTIMATE,
                           partial(wrench5_from_message, frame_id=body), self.on_estimate)

    # --- inputs -----------------------------------------------------------------------------
    def on_odom(self, msg: Odometry) -> None:
        """Measured state [x y z theta psi u v w q r] (NED/FRD)."""
        self.receive("odom", msg)

    def on_reference(self, msg: Odometry) -> None:
        """(eta_r, eta_r_dot)."""
        self.receive("reference", msg)

    def on_reference_acceleration(self, msg: AccelStamped) -> None:
        """eta_r_ddot."""
        self.receive("acceleration", msg)

    def on_estimate(self, msg: WrenchStamped) -> None:
        """tau_hat_d (X, Y, Z, M, N) of the NDO."""
        self.receive("estimate", msg)

    # --- one control step -------------------------------------------------------------------
    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> Vector5:
        """Run the law on the complete input set of ``stamp_ns`` and publish ``wrench/command``."""
        state = values["odom"]
        eta_r, eta_r_dot = values["reference"]
        estimate = values.get("estimate", _ZERO5)
        tau = self.controller.step(stamp_ns, eta=state[0:5], nu=state[5:10], eta_r=eta_r, eta_r_dot=eta_r_dot,
                                   eta_r_ddot=values["acceleration"], disturbance_estimate=estimate).wrench
        self.require_finite(tau, f"wrench at {stamp_ns} ns")
        self.last_wrench = tau
        self._pub.publish(wrench_message_from_5(stamp_ns, tau, frame_id=self.frames.body, serialized=True))
        return tau

    def report(self, output: Vector5) -> None:
        self.health.flags["wrench"] = " ".join(f"{x:.6g}" for x in output)

    def publish_safe_output(self, stamp_ns: int) -> bool:
        """Zero wrench."""
        self._pub.publish(wrench_message_from_5(stamp_ns, _ZERO5, frame_id=self.frames.body, serialized=True))
        return True


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``rov5_controller``."""
    sys.exit(run_node(ROV5ControllerNode, args))


if __name__ == "__main__":
    main()
