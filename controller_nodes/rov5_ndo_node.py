"""``rov5_ndo``: the nonlinear disturbance observer of seed 004 (eq. (12)-(17)) as a ROS 2 node.

Node name ``observer``.  A :class:`~marine_msgs_py.sync_node.SynchronizedNode` with two inputs:

* ``odom`` (the measured eta, nu) stamped t_k;
* ``wrench/applied``, a lag-one input: the wrench the plant applied over [t_k-1, t_k), after its
  limits, which the plant stamps t_k-1 (exactly what the in-process loop feeds :meth:`NDO.step`;
  at k = 0 the wrench is zero and unused).  The observer thus sees the plant's saturation, not the
  controller's demand.

It publishes ``disturbance/estimate`` (WrenchStamped, ``base_link`` FLU, roll moment 0) stamped
t_k.  There is no deadlock: the plant publishes ``wrench/applied`` (t_k-1) when it integrates that
step, before ``odom`` (t_k), and the controller waits for ``disturbance/estimate`` (t_k) before it
sends its command of t_k.  ``mode: lockstep`` (default) waits for the wrench stamped with the
previous step's stamp; ``mode: realtime`` holds the latest valid wrench stamped before t_k.

Rejected inputs (NaN/Inf, wrong frames, repeated or backward stamps, a wrench older than the last
step) are counted on ``diagnostics`` and get no answer; the last valid estimate stands, and a
non-finite estimate is never published.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from typing import Any

from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry

from controller_nodes.ndo import NDO, NDO_PARAMETERS, NDOConfig
from marine_msgs_py.conversions import xauv_state_from_odometry
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.rov5_messages import wrench5_from_message, wrench_message_from_5
from marine_msgs_py.sync_node import SYNC_NODE_PARAMETERS, SynchronizedNode
from marine_msgs_py.topics import DISTURBANCE_ESTIMATE, ODOM, WRENCH_APPLIED
from marine_vehicles.rov5.model import Vector5

__all__ = ["NODE_PARAMETERS", "ROV5NDONode", "main"]

#: Time mode, watchdog, QoS depth and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`).
NODE_PARAMETERS: tuple[ParameterSpec, ...] = SYNC_NODE_PARAMETERS

_ZERO5: Vector5 = (0.0, 0.0, 0.0, 0.0, 0.0)


class ROV5NDONode(SynchronizedNode):
    """NDO node; see the module docstring for the step order."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("observer", NDO_PARAMETERS, **kwargs)
        self.config = NDOConfig.from_parameters(self.parameters)
        self.observer = NDO(self.config)
        self.last_estimate: Vector5 | None = None
        self._pub = self.create_publisher(WrenchStamped, DISTURBANCE_ESTIMATE, self.qos)
        self.add_input("odom", Odometry, ODOM, xauv_state_from_odometry, self.on_odom)
        self.add_input("wrench", WrenchStamped, WRENCH_APPLIED, wrench5_from_message, self.on_wrench,
                       lag_one=True, initial=_ZERO5)

    # --- inputs -----------------------------------------------------------------------------
    def on_odom(self, msg: Odometry) -> None:
        """Measured state [x y z theta psi u v w q r] (NED/FRD) of step t_k."""
        self.receive("odom", msg)

    def on_wrench(self, msg: WrenchStamped) -> None:
        """The wrench the plant applied from this message's stamp to the next step."""
        self.receive("wrench", msg)

    # --- one observer step ------------------------------------------------------------------
    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> Vector5:
        """One NDO step at ``stamp_ns`` with odometry and the wrench held since the last step; publish."""
        state = values["odom"]
        estimate = self.observer.step(stamp_ns, eta=state[0:5], nu=state[5:10], wrench=values["wrench"]).estimate
        self.require_finite(estimate, f"estimate at {stamp_ns} ns")
        self.last_estimate = estimate
        self._pub.publish(wrench_message_from_5(stamp_ns, estimate, serialized=True))
        return estimate

    def report(self, output: Vector5) -> None:
        self.health.flags["estimate"] = " ".join(f"{x:.6g}" for x in output)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``rov5_ndo``."""
    sys.exit(run_node(ROV5NDONode, args))


if __name__ == "__main__":
    main()
