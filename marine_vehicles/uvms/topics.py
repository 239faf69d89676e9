"""The UVMS's own channels: sensor_msgs/JointState and nav_msgs/Odometry of seed 003's planar vehicle-manipulator.

One home for the plant, reference, controller and allocator components, the in-process runner and the
record of a bag, so all of them see the same numbers after the same conversion (a JointState carries
float64 arrays: a round trip is exact, and :func:`values_as_read` is the round trip without the
message).  Readers reject (MessageRejected) what a core must never see: NaN/Inf, unknown or repeated
names, a missing entry, a field whose length does not match the names.  Entries may come in any order;
values come back in :data:`COORDINATES` (model) or :data:`ACTUATORS` order.  README.md, "Nodes and
topics", lists every topic with its type and content:

* ``joint_states`` (plant -> all): q and q_dot of all five coordinates, model order (the base's planar
  joints too, so the loop reads the exact state, not a quaternion round trip);
* ``odom`` (plant -> outside tools): the base in ``map``'s x-z plane, not read by the loop;
* ``joint_reference`` (reference -> controller): q_d, q_d_dot, q_d_ddot (acceleration in ``effort``);
* ``generalized_force/command`` (controller -> allocator): tau = [F_x, F_y (world), M0, tau1, tau2] in ``effort``;
* ``controller/surface`` (controller -> recorder): the sliding surfaces s in ``position``;
* ``actuators/command`` (allocator -> plant): efforts in ``effort`` (N, N m), limited;
* ``allocator/unallocated`` (allocator -> recorder): the generalized force the limits refused, ``effort``;
* ``actuators/applied`` (plant -> recorder): the efforts applied over [t_k, t_k+1), stamped t_k;
* ``disturbance/truth`` (plant -> recorder): d(t_k) on every coordinate in ``effort``.

No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from marine_msgs_py import cdr
from marine_msgs_py import topics as T
from marine_msgs_py.channel import Channel
from marine_msgs_py.conversions import joint_state_from_values, joint_values_from_message
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.topics import FrameIds

__all__ = [
    "ACTUATORS", "COORDINATES", "GENERALIZED_FORCE", "SURFACE", "TOPIC_TYPES", "UNALLOCATED", "OdometryValues",
    "Vector5", "actuator_efforts_channel", "actuator_efforts_from_message", "actuator_efforts_message",
    "coordinate_efforts_channel", "coordinate_efforts_from_message", "coordinate_efforts_message",
    "coordinate_states_from_message", "coordinate_states_message", "joint_reference_channel", "joint_states_channel",
    "odometry_channel", "odometry_from_message", "odometry_message", "odometry_values", "reference_from_message",
    "reference_message", "surface_channel", "surface_from_message", "surface_message", "values_as_read",
]

#: Generalized coordinates on the wire, model order (the Pinocchio joint names).
COORDINATES: tuple[str, ...] = ("base_x", "base_y", "base_pitch", "joint1", "joint2")
#: Actuators on ``actuators/command`` / ``actuators/applied``.
ACTUATORS: tuple[str, ...] = ("thruster1", "thruster2", "thruster3", "joint1", "joint2")

GENERALIZED_FORCE = "generalized_force/command"
SURFACE = "controller/surface"
UNALLOCATED = "allocator/unallocated"

_JOINT_STATE = "sensor_msgs/msg/JointState"
#: Topic -> ROS 2 type of every UVMS topic the recorder cannot infer (and the shared names whose type changes):
#: what the recorder's ``topic_types`` parameter takes for a UVMS run.
TOPIC_TYPES: dict[str, str] = {
    GENERALIZED_FORCE: _JOINT_STATE,
    SURFACE: _JOINT_STATE,
    UNALLOCATED: _JOINT_STATE,
    T.DISTURBANCE_TRUTH: _JOINT_STATE,
}

Vector5 = tuple[float, ...]
#: What the builders take: a float sequence or a numpy vector (model or actuator order).
Values = Sequence[float] | np.ndarray
#: ``odom`` as read: position (x, y, z), orientation (x, y, z, w), linear (x, y, z), angular (x, y, z), 13 floats.
OdometryValues = tuple[float, ...]


def _floats(values: Values) -> Sequence[Any]:
    return values.tolist() if isinstance(values, np.ndarray) else values


def _field(msg: JointState, field: str, names: tuple[str, ...], what: str) -> Vector5:
    if len(msg.name) != len(names):
        text = f"{what} has {len(msg.name)} names, expected the {len(names)} of {list(names)}"
        raise MessageRejected(text)
    values = getattr(msg, field)
    if tuple(msg.name) == names and len(values) == len(names) and all(math.isfinite(v) for v in values):
        return tuple(float(v) for v in values)   # in order and valid: what the checks below would return
    by_name = joint_values_from_message(msg, field, names)
    return tuple(by_name[n] for n in names)   # all present: as many distinct known names as expected


def _empty_or_valid(msg: JointState, field: str, names: tuple[str, ...], what: str) -> None:
    if len(getattr(msg, field)):
        _field(msg, field, names, what)


def values_as_read(values: Values, what: str) -> Vector5:
    """What a reader here returns for one field of a message built from ``values``, without the message
    (the in-process runner's path): the five floats exactly (a JointState field is float64), MessageRejected
    on a NaN/Inf or a wrong size, as the reader would."""
    return finite_vector(what, _floats(values), 5)


# --- joint_states -------------------------------------------------------------------------------

def coordinate_states_message(stamp_ns: int, position: Values, velocity: Values, *,
                              serialized: bool = False) -> JointState | bytes:
    """``joint_states``: q (m, rad) and q_dot (m/s, rad/s) of the five coordinates, model order."""
    return joint_state_from_values(stamp_ns, COORDINATES, positions=_floats(position), velocities=_floats(velocity),
                                   serialized=serialized)


def coordinate_states_from_message(msg: JointState) -> tuple[Vector5, Vector5]:
    """(q, q_dot) of a ``joint_states`` message (effort, if any, is validated and not returned)."""
    what = "joint state"
    q, qdot = _field(msg, "position", COORDINATES, what), _field(msg, "velocity", COORDINATES, what)
    _empty_or_valid(msg, "effort", COORDINATES, what)
    return q, qdot


def joint_states_channel() -> Channel:
    """``joint_states``: core value (q, q_dot), model order."""
    return Channel(
        T.JOINT_STATES, JointState,
        encode=lambda stamp, x: coordinate_states_message(stamp, x[0], x[1], serialized=True),
        decode=coordinate_states_from_message,
        as_read=lambda stamp, x: (values_as_read(x[0], "joint state position"),
                                  values_as_read(x[1], "joint state velocity")),
    )


# --- joint_reference ----------------------------------------------------------------------------

def reference_message(stamp_ns: int, position: Values, velocity: Values, acceleration: Values, *,
                      serialized: bool = False) -> JointState | bytes:
    """``joint_reference``: q_d, q_d_dot and q_d_ddot (the acceleration in ``effort``)."""
    return joint_state_from_values(stamp_ns, COORDINATES, positions=_floats(position), velocities=_floats(velocity),
                                   efforts=_floats(acceleration), serialized=serialized)


def reference_from_message(msg: JointState) -> tuple[Vector5, Vector5, Vector5]:
    """(q_d, q_d_dot, q_d_ddot) of a ``joint_reference`` message."""
    what = "joint reference"
    return (_field(msg, "position", COORDINATES, what), _field(msg, "velocity", COORDINATES, what),
            _field(msg, "effort", COORDINATES, what))


def joint_reference_channel() -> Channel:
    """``joint_reference``: core value (q_d, q_d_dot, q_d_ddot), model order."""
    return Channel(
        T.JOINT_REFERENCE, JointState,
        encode=lambda stamp, r: reference_message(stamp, r[0], r[1], r[2], serialized=True),
        decode=reference_from_message,
        as_read=lambda stamp, r: (values_as_read(r[0], "joint reference position"),
                                  values_as_read(r[1], "joint reference velocity"),
                                  values_as_read(r[2], "joint reference acceleration")),
    )


# --- generalized forces, surfaces ---------------------------------------------------------------

def coordinate_efforts_message(stamp_ns: int, values: Values, *, serialized: bool = False) -> JointState | bytes:
    """A generalized force in ``effort`` (``generalized_force/command``, ``allocator/unallocated``,
    ``disturbance/truth``)."""
    return joint_state_from_values(stamp_ns, COORDINATES, efforts=_floats(values), serialized=serialized)


def _efforts(msg: JointState, names: tuple[str, ...], what: str) -> Vector5:
    _empty_or_valid(msg, "position", names, what)
    _empty_or_valid(msg, "velocity", names, what)
    return _field(msg, "effort", names, what)


def coordinate_efforts_from_message(msg: JointState) -> Vector5:
    """The generalized force in ``effort`` (position / velocity, if any, must be valid)."""
    return _efforts(msg, COORDINATES, "generalized force")


def coordinate_efforts_channel(topic: str) -> Channel:
    """A generalized force (model order) in ``effort`` on ``topic``."""
    return Channel(
        topic, JointState,
        encode=lambda stamp, v: coordinate_efforts_message(stamp, v, serialized=True),
        decode=coordinate_efforts_from_message,
        as_read=lambda stamp, v: values_as_read(v, "generalized force"),
    )


def surface_message(stamp_ns: int, surface: Values, *, serialized: bool = False) -> JointState | bytes:
    """``controller/surface``: the sliding surfaces s in ``position``."""
    return joint_state_from_values(stamp_ns, COORDINATES, positions=_floats(surface), serialized=serialized)


def surface_from_message(msg: JointState) -> Vector5:
    """The sliding surfaces of a ``controller/surface`` message."""
    return _field(msg, "position", COORDINATES, "sliding surface")


def surface_channel() -> Channel:
    """``controller/surface``: the sliding surfaces, model order."""
    return Channel(
        SURFACE, JointState,
        encode=lambda stamp, s: surface_message(stamp, s, serialized=True),
        decode=surface_from_message,
        as_read=lambda stamp, s: values_as_read(s, "sliding surface"),
    )


# --- actuators ----------------------------------------------------------------------------------

def actuator_efforts_message(stamp_ns: int, efforts: Values, *, serialized: bool = False) -> JointState | bytes:
    """``actuators/command`` / ``actuators/applied``: thruster1..3 (N), joint1, joint2 (N m) in ``effort``."""
    return joint_state_from_values(stamp_ns, ACTUATORS, efforts=_floats(efforts), serialized=serialized)


def actuator_efforts_from_message(msg: JointState) -> Vector5:
    """Efforts of an ``actuators/command`` message, actuator order (position / velocity, if any, must be valid)."""
    return _efforts(msg, ACTUATORS, "actuator command")


def actuator_efforts_channel(topic: str) -> Channel:
    """Actuator efforts (thruster1..3, joint1, joint2) in ``effort`` on ``topic``."""
    return Channel(
        topic, JointState,
        encode=lambda stamp, u: actuator_efforts_message(stamp, u, serialized=True),
        decode=actuator_efforts_from_message,
        as_read=lambda stamp, u: values_as_read(u, "actuator command"),
    )


# --- odom ---------------------------------------------------------------------------------------

def odometry_values(position: Values, velocity: Values) -> OdometryValues:
    """The 13 floats of ``odom`` for the base state: the plane is map's x-z plane.

    Paper x -> map x, paper y (up) -> map z, map y = 0; the orientation is a rotation of theta0 about
    map's -y axis, q = (0, -sin(theta0 / 2), 0, cos(theta0 / 2)); the twist is in ``base_link`` (FLU:
    the base's x axis, out of the plane, the base's y axis): linear (u_b, 0, w_b) with
    [u_b, w_b] = R(theta0)^T [x_dot, y_dot], angular (0, -theta0_dot, 0).  MessageRejected if not finite.
    """
    x, y, theta = (float(v) for v in _floats(position)[:3])
    xd, yd, w = (float(v) for v in _floats(velocity)[:3])
    values = (x, y, theta, xd, yd, w)
    if not all(math.isfinite(v) for v in values):
        text = f"base state {values} is not finite"
        raise MessageRejected(text)
    c, s = math.cos(theta), math.sin(theta)
    return (x, 0.0, y, 0.0, -math.sin(0.5 * theta), 0.0, math.cos(0.5 * theta),
            c * xd + s * yd, 0.0, -s * xd + c * yd, 0.0, -w, 0.0)


def odometry_message(stamp_ns: int, position: Values, velocity: Values, *, world_frame: str,
                     body_frame: str) -> bytes:
    """``odom`` (CDR bytes) of the base (:func:`odometry_values`)."""
    v = odometry_values(position, velocity)
    return cdr.encode_odometry(stamp_ns, world_frame, body_frame, (v[0], v[1], v[2]), (v[3], v[4], v[5], v[6]),
                               (v[7], v[8], v[9]), (v[10], v[11], v[12]))


def odometry_from_message(msg: Odometry, *, world_frame: str, body_frame: str) -> OdometryValues:
    """The 13 floats of an ``odom`` message (:data:`OdometryValues`); MessageRejected for other frames or
    a NaN/Inf."""
    if msg.header.frame_id != world_frame or msg.child_frame_id != body_frame:
        text = (f"odometry in frames '{msg.header.frame_id}' / '{msg.child_frame_id}', expected "
                f"'{world_frame}' / '{body_frame}'")
        raise MessageRejected(text)
    pose, twist = msg.pose.pose, msg.twist.twist
    values = (pose.position.x, pose.position.y, pose.position.z, pose.orientation.x, pose.orientation.y,
              pose.orientation.z, pose.orientation.w, twist.linear.x, twist.linear.y, twist.linear.z,
              twist.angular.x, twist.angular.y, twist.angular.z)
    return finite_vector("odometry", [float(v) for v in values], 13)


def odometry_channel(frames: FrameIds) -> Channel:
    """``odom``: core value (q, q_dot) of the plant (model order); read as :data:`OdometryValues`."""
    world, body = frames.world, frames.body
    return Channel(
        T.ODOM, Odometry,
        encode=lambda stamp, x: odometry_message(stamp, x[0], x[1], world_frame=world, body_frame=body),
        decode=lambda msg: odometry_from_message(msg, world_frame=world, body_frame=body),
        as_read=lambda stamp, x: odometry_values(x[0], x[1]),
    )
