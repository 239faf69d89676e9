"""``xauv_observer``: the FTEDOs of seed 002 as a ROS 2 node (node ``observer``).

A thin wrapper around :class:`~controller_nodes.ftedo.XAUVObserver`, doing per stamp exactly what
:mod:`marine_tools.xauv_loop` does (step 3 there):

* inputs, synchronised on the exact stamp: ``odom`` (the 5-DOF state) and ``actuators/applied``
  (JointState: ``fin1``..``fin4`` positions in rad at t_k, ``propeller`` effort = the thrust the
  plant held over the last period, N);
* ``out = XAUVObserver.step(t_k, state, fins, thrust)``, then, stamped t_k:

  - ``disturbance/estimate`` (WrenchStamped, ``base_link``): the estimate as forces (inertia * D,
    SPEC 3): force FRD (F_u, 0, 0), torque FRD (0, M_q, M_r), converted to FLU;
  - ``disturbance/kinematic_estimate`` (Vector3Stamped, ``base_link``): x = D_alpha, y = D_beta,
    z = 0.

Publishing ahead (lock-step mode).  The estimates at t_k depend on nothing measured at t_k
(:meth:`~controller_nodes.ftedo.XAUVObserver.predict`), so once step k is done the node publishes
those of t_k+1 = t_k + (t_k - t_k-1), the lock-step period: guidance and controller then hold them
when ``odom`` arrives, and a control step waits for four nodes instead of five.  When the set of
a stamp that was published ahead completes, the step only updates the observer (its outputs are
those published); any other stamp is published after its step as in real-time mode.  The stamp
after the run's last step is published too (one estimate more than the plant's steps).

Rejected inputs (NaN/Inf, wrong frames, missing or unknown joints, repeated or backward stamps)
are counted on ``diagnostics`` and get no answer; the observer state is untouched by them.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Mapping
from functools import partial
from typing import Any

from geometry_msgs.msg import Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from controller_nodes.contracts import ObserverOutput
from controller_nodes.ftedo import OBSERVER_PARAMETERS, XAUVObserver, XAUVObserverConfig
from marine_msgs_py.conversions import (
    joint_values_from_message,
    state5_from_odometry,
    vector3_stamped_from_values,
    wrench_stamped_from_frd,
)
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.topics import ACTUATORS_APPLIED, DISTURBANCE_ESTIMATE, DISTURBANCE_KINEMATIC_ESTIMATE, ODOM

__all__ = ["NODE_PARAMETERS", "XAUVObserverNode", "applied_actuators", "main"]

#: Time mode, watchdog, QoS depth and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`).
NODE_PARAMETERS: tuple[ParameterSpec, ...] = SYNC_NODE_PARAMETERS


def applied_actuators(msg: JointState, fin_names: tuple[str, ...],
                      propeller_name: str) -> tuple[tuple[float, ...], float]:
    """(fin angles in ``fin_names`` order, thrust) of an ``actuators/applied``; every joint required."""
    names = (*fin_names, propeller_name)
    positions = joint_values_from_message(msg, "position", names)
    efforts = joint_values_from_message(msg, "effort", names)
    missing = [n for n in fin_names if n not in positions]
    if propeller_name not in efforts:
        missing.append(f"{propeller_name} (effort)")
    if missing:
        text = f"applied actuators lack {missing}"
        raise MessageRejected(text)
    return tuple(positions[n] for n in fin_names), efforts[propeller_name]


def _published_values(out: ObserverOutput) -> tuple[float, ...]:
    return (out.force_u, out.moment_q, out.moment_r, out.d_alpha, out.d_beta)


class XAUVObserverNode(SynchronizedNode):
    """The seed 002 disturbance observer node; see the module docstring for the protocol."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("observer", OBSERVER_PARAMETERS, **kwargs)
        self.config = XAUVObserverConfig.from_parameters(self.parameters)
        self.observer = XAUVObserver(self.config)
        description = self.config.description
        self._fin_names = description.fins.names
        self._propeller = description.propeller_name
        self.last_output: ObserverOutput | None = None
        self._previous_ns: int | None = None        # stamp of the step before the last one
        self._published_ahead_ns: int | None = None
        self._estimate_pub = self.create_publisher(WrenchStamped, DISTURBANCE_ESTIMATE, self.qos)
        self._kinematic_pub = self.create_publisher(Vector3Stamped, DISTURBANCE_KINEMATIC_ESTIMATE, self.qos)
        self.add_input("odom", Odometry, ODOM, partial(state5_from_odometry, frame_id=self.frames.world,
                                                       child_frame_id=self.frames.body), self.on_odom)
        self.add_input("applied", JointState, ACTUATORS_APPLIED,
                       lambda msg: applied_actuators(msg, self._fin_names, self._propeller), self.on_applied)

    # --- inputs -----------------------------------------------------------------------------
    def on_odom(self, msg: Odometry) -> None:
        """Vehicle state [x, y, z, theta, psi, u, v, w, q, r] (NED/FRD)."""
        self.receive("odom", msg)

    def on_applied(self, msg: JointState) -> None:
        """Fin angles and thrust the plant applied."""
        self.receive("applied", msg)

    # --- one observer step ------------------------------------------------------------------
    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> ObserverOutput:
        """Observer update for the complete input set of ``stamp_ns``; publish both estimates."""
        fins, thrust = values["applied"]
        out = self.observer.step(stamp_ns, state=values["odom"], fins=fins, thrust=thrust)
        self.require_finite(_published_values(out), "estimate")
        if stamp_ns != self._published_ahead_ns:
            self._publish(out)
        self.last_output = out
        if self.mode == "lockstep" and self._previous_ns is not None:
            ahead = self.observer.predict(2 * stamp_ns - self._previous_ns)
            if ahead is not None and all(math.isfinite(v) for v in _published_values(ahead)):
                self._publish(ahead)
                self._published_ahead_ns = ahead.stamp_ns
        self._previous_ns = stamp_ns
        return out

    def _publish(self, out: ObserverOutput) -> None:
        # the kinematic estimate first: guidance waits for it, the controller only later for the other
        self._kinematic_pub.publish(vector3_stamped_from_values(
            out.stamp_ns, (out.d_alpha, out.d_beta, 0.0), frame_id=self.frames.body, serialized=True))
        self._estimate_pub.publish(wrench_stamped_from_frd(
            out.stamp_ns, (out.force_u, 0.0, 0.0), (0.0, out.moment_q, out.moment_r), frame_id=self.frames.body,
            serialized=True))

    def report(self, output: ObserverOutput) -> None:
        flags = self.health.flags
        for key, v in (("d_u", output.d_u), ("d_q", output.d_q), ("d_r", output.d_r),
                       ("d_alpha", output.d_alpha), ("d_beta", output.d_beta)):
            flags[key] = f"{v:.6g}"


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``xauv_observer``."""
    sys.exit(run_node(XAUVObserverNode, args))


if __name__ == "__main__":
    main()
