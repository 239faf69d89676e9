"""The seed 001 vehicle's own topics: the target, the guidance's outputs and the 4-DOF wrench (README.md, "Nodes").

Each ``*_channel`` function returns a :class:`~marine_msgs_py.channel.Channel` bound to its frame ids;
the state (``odom``) and ``disturbance/truth`` are the shared 5-DOF channels of
:mod:`marine_msgs_py.channels`.  Core values and layouts:

* ``target/odom`` (nav_msgs/Odometry): (position NED, velocity NED) of the target.  Our target node
  writes the pose in ``map`` (ENU) with the identity orientation and the ENU velocity as the twist of
  child frame ``target_link``; any tracker's odometry is read (pose in ``map``, twist in its child frame,
  whatever its name: the twist is rotated by the pose orientation).
* ``target_tracking/errors`` (sensor_msgs/JointState): names :data:`ERROR_NAMES` = delta, beta, alpha,
  Z_e (eq. (11)) and x_e, y_e, z_e (eq. (10)); ``position`` = the value (m or rad), ``velocity`` = its
  time derivative (eq. (13), (15)).  Core value: (values, rates), 7 each.
* ``target_tracking/funnel`` (JointState): names :data:`FUNNEL_NAMES` = <channel>_lower, <channel>_upper;
  ``position`` = the prescribed-performance bound of eq. (16)-(19) at the stamp (-L_j eta_j and
  H_j eta_j; L_1 eta_1 for delta's lower one), ``velocity`` = its rate.  Core value: (lower, upper,
  lower rates, upper rates), 4 each.
* ``target_tracking/transformed`` (JointState): names :data:`TRANSFORMED_NAMES` = eps_<channel>
  (eq. (27)), zeta_<channel> (eq. (28)) and ``target_status``; ``position`` = value, ``velocity`` = time
  derivative.  With raw errors (TSMC) eps is the raw error (delta - delta~ for delta), zeta = 1 and its
  rate 0.  ``target_status`` (``position``; ``velocity`` 0): 0 tracking, 1 holding station, 2 zero thrust
  (:mod:`guidance_node.target_monitor`).  Core value: (eps, eps_dot, zeta, zeta_dot, status).
* ``wrench/command`` / ``wrench/applied`` (geometry_msgs/WrenchStamped, ``base_link`` FLU): the actuated
  wrench (X, Z, M, N) = (T_u, T_w, T_q, T_r) in FRD; the sway force Y and the roll moment K are written 0.
  A message with Y != 0 is rejected with :class:`SwayDemand` (no sway actuator), one with K != 0 too.

The three JointState topics are stamped with the ``odom`` stamp they were computed from, so a bag holds
what the guidance computed.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, cast

from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from guidance_node.target_los import CHANNELS
from guidance_node.target_monitor import TARGET_STATUS_CODES
from marine_msgs_py import cdr
from marine_msgs_py.channel import Channel
from marine_msgs_py.conversions import (
    check_covariance,
    frd_from_wrench_stamped,
    joint_state_from_values,
    joint_values_from_message,
    odometry_from_ned,
    wrench_stamped_from_frd,
)
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.frames import enu_to_ned, ned_to_enu
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.topics import BODY_FRAME, TARGET_ODOM, WORLD_FRAME, FrameIds

__all__ = [
    "CHANNELS", "ERROR_NAMES", "FUNNEL_NAMES", "TARGET_CHILD_FRAME", "TARGET_ERRORS", "TARGET_FUNNEL", "TARGET_ODOM",
    "TARGET_TRANSFORMED", "TOPIC_TYPES", "TRANSFORMED_NAMES", "SwayDemand", "errors_channel", "errors_from_message",
    "errors_message", "funnel_channel", "funnel_from_message", "funnel_message", "target_channel",
    "target_from_odometry", "target_odometry_from_ned", "transformed_channel", "transformed_from_message",
    "transformed_message", "wrench4_channel", "wrench4_from_message", "wrench_message_from_4",
]

TARGET_ERRORS = "target_tracking/errors"
TARGET_FUNNEL = "target_tracking/funnel"
TARGET_TRANSFORMED = "target_tracking/transformed"

ERROR_NAMES: tuple[str, ...] = (*CHANNELS, "x_e", "y_e", "z_e")
FUNNEL_NAMES: tuple[str, ...] = tuple(f"{c}_{side}" for c in CHANNELS for side in ("lower", "upper"))
TRANSFORMED_NAMES: tuple[str, ...] = (*(f"eps_{c}" for c in CHANNELS), *(f"zeta_{c}" for c in CHANNELS),
                                      "target_status")

#: ROS 2 type name of each topic the vehicle adds (beyond docs/PIPELINE.md's shared ones).
TOPIC_TYPES: dict[str, str] = {
    TARGET_ERRORS: "sensor_msgs/msg/JointState",
    TARGET_FUNNEL: "sensor_msgs/msg/JointState",
    TARGET_TRANSFORMED: "sensor_msgs/msg/JointState",
}

#: Child frame our target node writes (any non-empty child frame is accepted on input).
TARGET_CHILD_FRAME = "target_link"

Vector3 = tuple[float, float, float]
Vector4 = tuple[float, float, float, float]


class SwayDemand(MessageRejected):
    """A wrench command with a non-zero sway force: the vehicle has no sway actuator (T_v = 0)."""


# --- target/odom ---------------------------------------------------------------------------------
def target_odometry_from_ned(stamp_ns: int, position: Sequence[float], velocity: Sequence[float], *,
                             world_frame: str = WORLD_FRAME, serialized: bool = False) -> Odometry | bytes:
    """``target/odom`` of a target at NED ``position`` moving with NED ``velocity`` (identity orientation)."""
    if serialized:
        return cdr.encode_odometry(stamp_ns, world_frame, TARGET_CHILD_FRAME, ned_to_enu(position),
                                   (0.0, 0.0, 0.0, 1.0), ned_to_enu(velocity), (0.0, 0.0, 0.0))
    # serialized=False: a message, not CDR bytes
    msg = cast(Odometry, odometry_from_ned(stamp_ns, position, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0),
                                           frame_id=world_frame, child_frame_id=TARGET_CHILD_FRAME))
    o = msg.pose.pose.orientation
    o.w, o.x, o.y, o.z = 1.0, 0.0, 0.0, 0.0
    lin = msg.twist.twist.linear
    lin.x, lin.y, lin.z = ned_to_enu(velocity)
    return msg


def _rotate(q: Sequence[float], v: Sequence[float]) -> Vector3:
    """v rotated by the unit quaternion q = (w, x, y, z): v + 2 w (u x v) + 2 u x (u x v)."""
    w, x, y, z = q
    tx, ty, tz = 2.0 * (y * v[2] - z * v[1]), 2.0 * (z * v[0] - x * v[2]), 2.0 * (x * v[1] - y * v[0])
    return (v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx))


def target_from_odometry(msg: Odometry, *, world_frame: str = WORLD_FRAME) -> tuple[Vector3, Vector3]:
    """(position NED, velocity NED) of a validated ``target/odom`` (pose in ``world_frame``, any child frame)."""
    if msg.header.frame_id != world_frame:
        text = f"target odometry frame '{msg.header.frame_id}' is not '{world_frame}'"
        raise MessageRejected(text)
    if not msg.child_frame_id:
        text = "target odometry has an empty child_frame_id (the frame its twist is in)"
        raise MessageRejected(text)
    p, o, t = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist.linear
    finite_vector("target odometry", (p.x, p.y, p.z, o.w, o.x, o.y, o.z, t.x, t.y, t.z), 10)
    norm = math.sqrt(o.w * o.w + o.x * o.x + o.y * o.y + o.z * o.z)
    if abs(norm - 1.0) > 1e-6:
        text = f"target odometry orientation quaternion has norm {norm:.6g}, expected 1"
        raise MessageRejected(text)
    for part, what in ((msg.pose, "target pose covariance"), (msg.twist, "target twist covariance")):
        covariance = getattr(part, "covariance", None)
        if covariance is not None:
            check_covariance(covariance, what)
    velocity_enu = _rotate((o.w / norm, o.x / norm, o.y / norm, o.z / norm), (t.x, t.y, t.z))
    return enu_to_ned((p.x, p.y, p.z)), enu_to_ned(velocity_enu)


def target_channel(frames: FrameIds) -> Channel:
    """``target/odom``: (position, velocity) NED of the target, pose in ``frames.world``."""
    world = frames.world
    return Channel(
        TARGET_ODOM, Odometry,
        encode=lambda stamp, value: target_odometry_from_ned(stamp, value[0], value[1], world_frame=world,
                                                             serialized=True),
        decode=lambda msg: target_from_odometry(msg, world_frame=world),
    )


# --- the 4-DOF wrench ----------------------------------------------------------------------------
def wrench_message_from_4(stamp_ns: int, wrench: Sequence[float], *, frame_id: str = BODY_FRAME,
                          serialized: bool = False) -> WrenchStamped | bytes:
    """WrenchStamped (FLU) of the actuated wrench (X, Z, M, N) in FRD; Y = K = 0."""
    return wrench_stamped_from_frd(stamp_ns, (wrench[0], 0.0, wrench[1]), (0.0, wrench[2], wrench[3]),
                                   frame_id=frame_id, serialized=serialized)


def wrench4_from_message(msg: WrenchStamped, *, frame_id: str = BODY_FRAME) -> Vector4:
    """(X, Z, M, N) FRD of a validated WrenchStamped; :class:`SwayDemand` if Y != 0, MessageRejected if K != 0."""
    force, torque = frd_from_wrench_stamped(msg, frame_id=frame_id)
    if force[1] != 0.0:
        text = f"wrench command demands sway force Y = {force[1]:.6g} N: the vehicle has no sway actuator (T_v = 0)"
        raise SwayDemand(text)
    if torque[0] != 0.0:
        text = f"wrench command demands roll moment K = {torque[0]:.6g} N m: the vehicle has no roll DOF"
        raise MessageRejected(text)
    return (force[0], force[2], torque[1], torque[2])


def wrench4_channel(topic: str, frames: FrameIds) -> Channel:
    """The actuated wrench (X, Z, M, N) FRD as a WrenchStamped in ``frames.body``."""
    body = frames.body
    return Channel(
        topic, WrenchStamped,
        encode=lambda stamp, wrench: wrench_message_from_4(stamp, wrench, frame_id=body, serialized=True),
        decode=lambda msg: wrench4_from_message(msg, frame_id=body),
    )


# --- the guidance's outputs ----------------------------------------------------------------------
def errors_message(stamp_ns: int, values: Sequence[float], rates: Sequence[float], *,
                   serialized: bool = False) -> JointState | bytes:
    """``target_tracking/errors``: (delta, beta, alpha, Z_e, x_e, y_e, z_e) and their rates."""
    return joint_state_from_values(stamp_ns, ERROR_NAMES, positions=values, velocities=rates, serialized=serialized)


def funnel_message(stamp_ns: int, lower: Sequence[float], upper: Sequence[float], lower_rate: Sequence[float],
                   upper_rate: Sequence[float], *, serialized: bool = False) -> JointState | bytes:
    """``target_tracking/funnel``: per channel the lower and upper bound and their rates."""
    bounds = [b for pair in zip(lower, upper) for b in pair]
    rates = [b for pair in zip(lower_rate, upper_rate) for b in pair]
    return joint_state_from_values(stamp_ns, FUNNEL_NAMES, positions=bounds, velocities=rates, serialized=serialized)


def transformed_message(stamp_ns: int, eps: Sequence[float], eps_dot: Sequence[float], zeta: Sequence[float],
                        zeta_dot: Sequence[float], status: int, *, serialized: bool = False) -> JointState | bytes:
    """``target_tracking/transformed``: eps_j, zeta_j and their rates, and the target status code."""
    return joint_state_from_values(stamp_ns, TRANSFORMED_NAMES, positions=(*eps, *zeta, float(status)),
                                   velocities=(*eps_dot, *zeta_dot, 0.0), serialized=serialized)


def _complete(msg: JointState, names: Sequence[str], what: str) -> tuple[tuple[float, ...], tuple[float, ...]]:
    pos = joint_values_from_message(msg, "position", names)
    vel = joint_values_from_message(msg, "velocity", names)
    missing = [n for n in names if n not in pos or n not in vel]
    if missing:
        text = f"{what} lacks {missing}"
        raise MessageRejected(text)
    return tuple(pos[n] for n in names), tuple(vel[n] for n in names)


def errors_from_message(msg: JointState) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """(values, rates) of ``target_tracking/errors`` in :data:`ERROR_NAMES` order."""
    return _complete(msg, ERROR_NAMES, TARGET_ERRORS)


def funnel_from_message(msg: JointState) -> tuple[tuple[float, ...], ...]:
    """(lower bounds, upper bounds, lower rates, upper rates) of ``target_tracking/funnel`` per channel."""
    values, rates = _complete(msg, FUNNEL_NAMES, TARGET_FUNNEL)
    return values[0::2], values[1::2], rates[0::2], rates[1::2]


def transformed_from_message(msg: JointState) -> tuple[Any, ...]:
    """(eps, eps_dot, zeta, zeta_dot, target status) of ``target_tracking/transformed``."""
    values, rates = _complete(msg, TRANSFORMED_NAMES, TARGET_TRANSFORMED)
    status = values[8]
    if status not in TARGET_STATUS_CODES:
        text = f"{TARGET_TRANSFORMED} target_status = {status} is not one of {TARGET_STATUS_CODES}"
        raise MessageRejected(text)
    return values[:4], rates[:4], values[4:8], rates[4:8], int(status)


def errors_channel() -> Channel:
    """``target_tracking/errors``: (values, rates) of :data:`ERROR_NAMES`."""
    return Channel(TARGET_ERRORS, JointState,
                   encode=lambda stamp, value: errors_message(stamp, value[0], value[1], serialized=True),
                   decode=errors_from_message)


def funnel_channel() -> Channel:
    """``target_tracking/funnel``: (lower, upper, lower rates, upper rates) per channel."""
    return Channel(TARGET_FUNNEL, JointState,
                   encode=lambda stamp, value: funnel_message(stamp, *value, serialized=True),
                   decode=funnel_from_message)


def transformed_channel() -> Channel:
    """``target_tracking/transformed``: (eps, eps_dot, zeta, zeta_dot, target status)."""
    return Channel(TARGET_TRANSFORMED, JointState,
                   encode=lambda stamp, value: transformed_message(stamp, *value, serialized=True),
                   decode=transformed_from_message)
