"""``rov5_ndo``: the nonlinear disturbance observer of seed 004 (eq. (12)-(17)) as a ROS 2 node.

Node name ``observer``.  Subscribes ``odom`` and ``wrench/command``; publishes
``disturbance/estimate`` (WrenchStamped, ``base_link`` FLU, roll moment 0) stamped t_k.

Step k needs odom(t_k) and the wrench held over [t_k-1, t_k), which is the controller's
``wrench/command`` stamped t_k-1 (exactly what the in-process loop feeds :meth:`NDO.step`; at
k = 0 the wrench is zero and unused).  There is no deadlock: the plant publishes odom(t_k) only
after it received wrench(t_k-1), and the controller waits for estimate(t_k) before it sends
wrench(t_k).  The two messages come from different publishers, so their arrival order is not
guaranteed: ``mode: lockstep`` (default) buffers odometry until the wrench stamped with the
previous odometry stamp is there.  ``mode: realtime`` uses the latest valid wrench stamped before
t_k (zero-order hold, as the real-time plant does).

Rejected inputs (NaN/Inf, wrong frames, repeated or backward stamps, a wrench that is not the
previous step's) are counted on ``diagnostics`` and get no answer; the last valid estimate stands,
and a non-finite estimate is never published.
"""

from __future__ import annotations

import math
import sys
from typing import Any

from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry

from controller_nodes.ndo import NDO, NDO_PARAMETERS, NDOConfig
from marine_msgs_py.conversions import ns_from_time, xauv_state_from_odometry
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.lockstep import StampOrder
from marine_msgs_py.node_base import MarineNode, run_node
from marine_msgs_py.parameters import (
    DIAGNOSTICS_PERIOD_PARAMETER, MODE_PARAMETER, QOS_DEPTH_PARAMETER, ParameterSpec, check_mode,
)
from marine_msgs_py.qos import lockstep_qos
from marine_msgs_py.rov5_messages import wrench5_from_message, wrench_message_from_5
from marine_vehicles.rov5.model import Vector5
from marine_msgs_py.timeutil import ns_from_seconds
from marine_msgs_py.topics import DISTURBANCE_ESTIMATE, ODOM, WRENCH_COMMAND

__all__ = ["NODE_PARAMETERS", "ROV5NDONode", "main"]

NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    MODE_PARAMETER,   # lockstep: the wrench of the previous odom stamp; realtime: the latest wrench
    QOS_DEPTH_PARAMETER,
    ParameterSpec("max_pending", 64, "odometry samples buffered while waiting for their wrench", 1, 100000),
    DIAGNOSTICS_PERIOD_PARAMETER,
)

_ZERO5: Vector5 = (0.0, 0.0, 0.0, 0.0, 0.0)


class ROV5NDONode(MarineNode):
    """NDO node; see the module docstring for the step order."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("observer", (*NDO_PARAMETERS, *NODE_PARAMETERS), **kwargs)
        p = self.parameters
        self.mode = check_mode(p["mode"])
        self.config = NDOConfig.from_parameters(p)
        self.observer = NDO(self.config)
        self.last_estimate: Vector5 | None = None
        self.last_step_ns: int | None = None        # stamp of the last odometry the NDO stepped on
        self._odom_order = StampOrder()
        self._pending_odom: dict[int, tuple[float, ...]] = {}
        self._wrenches: dict[int, Vector5] = {}     # wrench/command by stamp, not yet consumed
        self._max_pending = int(p["max_pending"])
        self._diagnostics_period_ns = ns_from_seconds(p["diagnostics_period"])
        self._next_diagnostics_ns = 0
        qos = lockstep_qos(int(p["qos_depth"]))
        self._pub = self.create_publisher(WrenchStamped, DISTURBANCE_ESTIMATE, qos)
        self.create_subscription(Odometry, ODOM, self.on_odom, qos)
        self.create_subscription(WrenchStamped, WRENCH_COMMAND, self.on_wrench, qos)

    # --- inputs -----------------------------------------------------------------------------
    def on_odom(self, msg: Odometry) -> None:
        """Buffer a valid odometry sample, then step as far as the wrenches allow."""
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            state = xauv_state_from_odometry(msg)
            self._odom_order.check(stamp_ns, "odometry")
        except MessageRejected as exc:
            self.reject(ODOM, str(exc))
            return
        self._pending_odom[stamp_ns] = state
        if len(self._pending_odom) > self._max_pending:
            oldest = min(self._pending_odom)
            del self._pending_odom[oldest]
            self.reject(ODOM, f"odometry stamped {oldest} ns dropped: no wrench/command for its step arrived")
        self._advance()

    def on_wrench(self, msg: WrenchStamped) -> None:
        """Store a valid wrench/command (the wrench held from its stamp to the next odometry)."""
        try:
            stamp_ns = ns_from_time(msg.header.stamp)
            tau = wrench5_from_message(msg)
            if self.last_step_ns is not None and stamp_ns < self.last_step_ns:
                text = f"wrench stamped {stamp_ns} ns is stale: the observer is at {self.last_step_ns} ns"
                raise MessageRejected(text)
            if stamp_ns in self._wrenches:
                text = f"wrench stamped {stamp_ns} ns arrived twice"
                raise MessageRejected(text)
        except MessageRejected as exc:
            self.reject(WRENCH_COMMAND, str(exc))
            return
        self._wrenches[stamp_ns] = tau
        if len(self._wrenches) > self._max_pending:
            del self._wrenches[min(self._wrenches)]
        self._advance()

    # --- stepping ---------------------------------------------------------------------------
    def _held_wrench(self, stamp_ns: int) -> Vector5 | None:
        """The wrench held over [last step, stamp_ns), or None if it has not arrived yet."""
        last = self.last_step_ns
        if last is None:
            return _ZERO5
        if self.mode == "lockstep":
            return self._wrenches.get(last)
        earlier = [s for s in self._wrenches if s < stamp_ns]
        return self._wrenches[max(earlier)] if earlier else None

    def _advance(self) -> None:
        while self._pending_odom:
            stamp_ns = min(self._pending_odom)
            held = self._held_wrench(stamp_ns)
            if held is None:
                return
            state = self._pending_odom.pop(stamp_ns)
            self.step(stamp_ns, state, held)

    def step(self, stamp_ns: int, state: tuple[float, ...], held: Vector5) -> None:
        """One NDO step at ``stamp_ns`` with the odometry ``state`` and the ``held`` wrench; publish."""
        try:
            estimate = self.observer.step(stamp_ns, state[0:5], state[5:10], held)
        except MessageRejected as exc:
            self.reject(ODOM, str(exc))
            return
        if not all(math.isfinite(x) for x in estimate):
            self.reject(ODOM, f"estimate at {stamp_ns} ns is not finite: not published")
            return
        self.last_step_ns = stamp_ns
        older = [s for s in self._wrenches if s < stamp_ns]
        if self.mode == "realtime" and older:
            older.remove(max(older))                 # still the held one until a newer arrives
        for s in older:
            del self._wrenches[s]
        self.last_estimate = estimate
        self._pub.publish(wrench_message_from_5(stamp_ns, estimate, serialized=True))
        if stamp_ns >= self._next_diagnostics_ns:
            self._next_diagnostics_ns = stamp_ns + self._diagnostics_period_ns
            self.health.flags["estimate"] = " ".join(f"{x:.6g}" for x in estimate)
            self.publish_diagnostics(stamp_ns)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``rov5_ndo``."""
    sys.exit(run_node(ROV5NDONode, args))


if __name__ == "__main__":
    main()
