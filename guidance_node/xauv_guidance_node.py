"""``xauv_guidance``: reference generator + FTLOS guidance of seed 002 as a ROS 2 node (node ``guidance``).

A thin wrapper around :class:`~guidance_node.xauv_reference.XAUVReference` and
:class:`~guidance_node.xauv_guidance.XAUVGuidance`, doing per stamp exactly what
:mod:`marine_tools.xauv_loop` does (steps 2 and 4 there):

* inputs, synchronised on the exact stamp (:class:`~marine_msgs_py.lockstep.InputSynchronizer`):
  ``odom`` (the 5-DOF state) and ``disturbance/kinematic_estimate`` (Vector3Stamped, x = D_alpha,
  y = D_beta; not subscribed when ``use_kinematic_estimate`` is false: no observer node);
* for each complete stamp t_k: ``ref = XAUVReference.sample(t_k)``,
  ``out = XAUVGuidance.step(t_k, state, ref, D_alpha, D_beta)``, then, all stamped t_k:

  - ``reference`` (Odometry, :func:`~marine_msgs_py.conversions.reference_odometry_from_ned`):
    desired position, the path angles (theta_d, psi_d of eq. (12)) as pitch and yaw, the desired
    world velocity and the path-angle rates;
  - ``guidance/command`` (TwistStamped, ``base_link``): linear.x = u_d, angular = FRD (0, q_d, r_d)
    in FLU;
  - ``guidance/command_rate``: the same for (u_d_dot, q_d_dot, r_d_dot).

* optional ``guidance/path`` (nav_msgs/Path in ``map``, ENU): its poses' positions, converted to
  NED, replace the waypoints (:meth:`XAUVReference.set_path`; only with ``reference.type`` =
  'path').  A path stamped 0 starts at ``reference.path_start_time``, any other stamp at that time.

Rejected inputs (NaN/Inf, wrong frames, repeated or backward stamps, a rejected guidance step) are
counted on ``diagnostics`` and get no answer: nothing is published for that stamp, the last valid
outputs stand, no NaN ever leaves the node.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Mapping
from functools import partial
from typing import Any

from geometry_msgs.msg import TwistStamped, Vector3Stamped
from nav_msgs.msg import Odometry, Path

from guidance_node.xauv_guidance import GUIDANCE_PARAMETERS, GuidanceOutput, XAUVGuidance, XAUVGuidanceConfig
from guidance_node.xauv_reference import REFERENCE_PARAMETERS, XAUVReference, XAUVReferenceConfig
from marine_msgs_py.conversions import (
    ns_from_time,
    reference_odometry_from_ned,
    state5_from_odometry,
    twist_stamped_from_frd,
    values_from_vector3_stamped,
)
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.frames import enu_to_ned
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.timeutil import seconds_from_ns
from marine_msgs_py.topics import (
    DISTURBANCE_KINEMATIC_ESTIMATE,
    GUIDANCE_COMMAND,
    GUIDANCE_COMMAND_RATE,
    GUIDANCE_PATH,
    ODOM,
    REFERENCE,
    WORLD_FRAME,
)

__all__ = ["NODE_PARAMETERS", "XAUVGuidanceNode", "main", "waypoints_from_path"]

#: Time mode, watchdog, QoS depth and diagnostics cadence (owned by :mod:`marine_msgs_py.sync_node`).
NODE_PARAMETERS: tuple[ParameterSpec, ...] = SYNC_NODE_PARAMETERS


def _kinematic_estimate(msg: Vector3Stamped, body_frame: str) -> tuple[float, float]:
    values = values_from_vector3_stamped(msg, frame_id=body_frame)
    return (values[0], values[1])


def waypoints_from_path(msg: Path, world_frame: str = WORLD_FRAME) -> list[tuple[float, float, float]]:
    """NED waypoints of a validated nav_msgs/Path in ``world_frame`` (ENU); orientations are ignored."""
    if msg.header.frame_id != world_frame:
        text = f"path has frame_id '{msg.header.frame_id}', expected '{world_frame}'"
        raise MessageRejected(text)
    points = []
    for i, pose in enumerate(msg.poses):
        if pose.header.frame_id not in ("", world_frame):
            text = f"path pose {i} has frame_id '{pose.header.frame_id}', expected '{world_frame}' or empty"
            raise MessageRejected(text)
        p = pose.pose.position
        if not all(math.isfinite(c) for c in (p.x, p.y, p.z)):
            text = f"path pose {i} position ({p.x}, {p.y}, {p.z}) is not finite"
            raise MessageRejected(text)
        points.append(enu_to_ned((p.x, p.y, p.z)))
    return points


class XAUVGuidanceNode(SynchronizedNode):
    """The seed 002 guidance node; see the module docstring for the protocol."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("guidance", (*REFERENCE_PARAMETERS, *GUIDANCE_PARAMETERS), **kwargs)
        p = self.parameters
        self.reference_config = XAUVReferenceConfig.from_parameters(p)
        self.config = XAUVGuidanceConfig.from_parameters(p)
        self.reference = XAUVReference(self.reference_config)
        self.guidance = XAUVGuidance(self.config)
        self.last_output: GuidanceOutput | None = None
        self._reference_pub = self.create_publisher(Odometry, REFERENCE, self.qos)
        self._command_pub = self.create_publisher(TwistStamped, GUIDANCE_COMMAND, self.qos)
        self._rate_pub = self.create_publisher(TwistStamped, GUIDANCE_COMMAND_RATE, self.qos)
        world, body = self.frames.world, self.frames.body
        self.add_input("odom", Odometry, ODOM,
                       partial(state5_from_odometry, frame_id=world, child_frame_id=body), self.on_odom)
        if self.config.use_kinematic_estimate:   # false: runs without the observer node (D_alpha = D_beta = 0)
            self.add_input("kinematic", Vector3Stamped, DISTURBANCE_KINEMATIC_ESTIMATE,
                           partial(_kinematic_estimate, body_frame=body), self.on_kinematic_estimate)
        self.create_subscription(Path, GUIDANCE_PATH, self.on_path, self.input_qos)   # optional: not awaited
        self.health.flags["reference_type"] = self.reference_config.kind
        self.health.flags["los_law"] = self.config.los_law

    # --- inputs -----------------------------------------------------------------------------
    def on_odom(self, msg: Odometry) -> None:
        """Vehicle state [x, y, z, theta, psi, u, v, w, q, r] (NED/FRD)."""
        self.receive("odom", msg)

    def on_kinematic_estimate(self, msg: Vector3Stamped) -> None:
        """(D_alpha_hat, D_beta_hat) of the kinematic FTEDOs."""
        self.receive("kinematic", msg)

    def on_path(self, msg: Path) -> None:
        """New waypoints for the 'path' reference (the path in use stays on any rejection)."""
        try:
            if self.reference_config.kind != "path":
                text = f"a path needs reference.type 'path', this node runs '{self.reference_config.kind}'"
                raise MessageRejected(text)
            points = waypoints_from_path(msg, self.frames.world)
            stamp_ns = ns_from_time(msg.header.stamp)
            self.reference.set_path(points, start_time=seconds_from_ns(stamp_ns) if stamp_ns else None)
        except MessageRejected as exc:
            self.reject(GUIDANCE_PATH, str(exc))
            return
        self.health.flags["path_waypoints"] = str(len(points))

    # --- one guidance step ------------------------------------------------------------------
    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> GuidanceOutput:
        """Reference sample + guidance law for the complete input set of ``stamp_ns``; publish."""
        state = values["odom"]
        d_alpha, d_beta = values.get("kinematic", (0.0, 0.0))
        ref = self.reference.sample(seconds_from_ns(stamp_ns))
        out = self.guidance.step(stamp_ns, state, ref, d_alpha, d_beta)
        e = out.errors
        self.require_finite((out.u_d, out.q_d, out.r_d, out.u_d_dot, out.q_d_dot, out.r_d_dot, e.theta_d, e.psi_d,
                             e.theta_d_dot, e.psi_d_dot, ref.x, ref.y, ref.z, ref.x_dot, ref.y_dot, ref.z_dot,
                             ref.x_ddot, ref.y_ddot, ref.z_ddot),
                            "guidance output")
        reference = reference_odometry_from_ned(
            stamp_ns, (ref.x, ref.y, ref.z, e.theta_d, e.psi_d),
            (ref.x_dot, ref.y_dot, ref.z_dot, e.theta_d_dot, e.psi_d_dot), world_frame=self.frames.world,
            serialized=True)
        # the controller's inputs first (it is next in the chain); the allocator needs reference later
        self._command_pub.publish(twist_stamped_from_frd(stamp_ns, (out.u_d, 0.0, 0.0), (0.0, out.q_d, out.r_d),
                                                         frame_id=self.frames.body, serialized=True))
        self._rate_pub.publish(twist_stamped_from_frd(
            stamp_ns, (out.u_d_dot, 0.0, 0.0), (0.0, out.q_d_dot, out.r_d_dot), frame_id=self.frames.body,
            serialized=True))
        self._reference_pub.publish(reference)
        self.last_output = out
        return out

    def report(self, output: GuidanceOutput) -> None:
        e = output.errors
        flags = self.health.flags
        flags["x_e"], flags["y_e"], flags["z_e"] = (f"{v:.6g}" for v in (e.x_e, e.y_e, e.z_e))
        flags["u_d"] = f"{output.u_d:.6g}"


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``xauv_guidance``."""
    sys.exit(run_node(XAUVGuidanceNode, args))


if __name__ == "__main__":
    main()
