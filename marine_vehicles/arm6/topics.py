"""The arm's topics as channels: sensor_msgs/JointState and geometry_msgs/PoseStamped, both directions.

One home for the plant, reference and controller components, the in-process runner and the record of a
bag, so all of them see the same numbers after the same conversion (README.md, "Nodes and topics").
Readers reject (MessageRejected) what a core must never see: NaN/Inf, unknown or repeated joint names, a
missing joint, a field whose length does not match the names, a pose in another frame.  Joints may come
in any order; values come back in ``joint1`` .. ``joint6`` order.

* ``joint_states`` (JointState): q (rad) in ``position``, qdot (rad/s) in ``velocity``, in ``effort`` the
  torque the plant applied over the last step (N m); read as (q, qdot).
* ``joint_reference`` (JointState): q_d, qdot_d and qddot_d (the acceleration in ``effort``).
* ``joint_commands`` (JointState): joint torques in ``effort`` (N m).
* ``disturbance/truth`` (JointState): ``effort`` = d(t_k) per joint (N m), the disturbance of seed 000
  section 4 as README.md defines it; a JointState for the arm, not the vehicles' WrenchStamped.
* ``ee_pose`` / ``ee_pose/desired`` (PoseStamped in the arm's base frame, parameter ``base_frame``,
  default ``arm_base``: z up along the joint-1 axis): the tool pose of the plant and of the reference.
* ``controller/funnel`` (JointState): the prescribed-performance funnel of FT-PP-SMC-IS per joint,
  ``position`` = -b_L, ``effort`` = b_U (rad; -b_L < e < b_U), ``velocity`` empty; read as (b_L, b_U).
* ``controller/auxiliary`` (JointState): ``position`` = the sliding variable s, ``effort`` = the
  anti-windup state zeta of FT-PP-SMC-IS, ``velocity`` empty; read as (s, zeta).

The ``*_as_read`` functions give what the matching reader returns for the message its builder makes of
the same values, without the message (the channels' ``as_read``): a float64 field carries its float
exactly through a message object and through CDR, so the values are the builder's ``float(x)`` in joint
order, and the reader's checks (six finite values per field) are kept.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import JointState

from marine_msgs_py.channel import Channel
from marine_msgs_py.conversions import joint_state_from_values, joint_values_from_message, time_from_ns
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.topics import DISTURBANCE_TRUTH, JOINT_COMMANDS, JOINT_REFERENCE, JOINT_STATES
from marine_vehicles.arm6.description import ARM6_JOINTS

__all__ = [
    "ARM6_JOINTS", "ARM6_TOPIC_TYPES", "AUXILIARY", "BASE_FRAME", "BASE_FRAME_PARAMETER", "DISTURBANCE_TRUTH",
    "EE_POSE", "EE_POSE_DESIRED", "FUNNEL", "JOINT_COMMANDS", "JOINT_REFERENCE", "JOINT_STATES", "Pose", "Vector6",
    "auxiliary_as_read", "auxiliary_channel", "auxiliary_from_message", "auxiliary_message", "base_frame_of",
    "disturbance_channel", "funnel_as_read", "funnel_channel", "funnel_from_message", "funnel_message",
    "joint_command_as_read", "joint_command_from_message", "joint_command_message", "joint_commands_channel",
    "joint_effort_message", "joint_efforts_as_read", "joint_efforts_from_message", "joint_reference_as_read",
    "joint_reference_channel", "joint_reference_from_message", "joint_reference_message", "joint_states_as_read",
    "joint_states_channel", "joint_states_from_message", "joint_states_message", "pose_channel",
    "pose_from_message", "pose_message",
]

Vector6 = tuple[float, ...]
#: (position (x, y, z) in m, quaternion (x, y, z, w)) of a tool pose.
Pose = tuple[tuple[float, float, float], tuple[float, float, float, float]]

BASE_FRAME = "arm_base"
BASE_FRAME_PARAMETER = ParameterSpec("base_frame", BASE_FRAME,
                                     "frame id of the arm base (z up along joint 1) of the end-effector poses")

EE_POSE = "ee_pose"
EE_POSE_DESIRED = "ee_pose/desired"
FUNNEL = "controller/funnel"
AUXILIARY = "controller/auxiliary"

#: Topic -> ROS 2 type of every arm topic beyond the shared table (and ``disturbance/truth``, whose type
#: the arm changes): what the recorder's ``topic_types`` parameter takes for an arm run.
ARM6_TOPIC_TYPES: dict[str, str] = {
    EE_POSE: "geometry_msgs/msg/PoseStamped",
    EE_POSE_DESIRED: "geometry_msgs/msg/PoseStamped",
    FUNNEL: "sensor_msgs/msg/JointState",
    AUXILIARY: "sensor_msgs/msg/JointState",
    DISTURBANCE_TRUTH: "sensor_msgs/msg/JointState",
}


def base_frame_of(parameters: Mapping[str, Any] | None) -> str:
    """The ``base_frame`` of a node's parameters (default ``arm_base``); ParameterError if empty or padded."""
    value = str((parameters or {}).get("base_frame", BASE_FRAME))
    if not value or value != value.strip():
        msg = f"parameter 'base_frame' = {value!r} must be a non-empty frame id without spaces around it"
        raise ParameterError(msg)
    return value


# --- JointState fields ---------------------------------------------------------------------------
def _field(msg: JointState, field: str) -> Vector6:
    if len(msg.name) != 6:
        text = f"joint state has {len(msg.name)} names, expected the 6 of {list(ARM6_JOINTS)}"
        raise MessageRejected(text)
    values = joint_values_from_message(msg, field, ARM6_JOINTS)
    return tuple(values[name] for name in ARM6_JOINTS)   # all 6 present: 6 distinct known names


def _optional_field(msg: JointState, field: str) -> Vector6 | None:
    return _field(msg, field) if len(getattr(msg, field)) else None


def _field_as_read(values: Sequence[float], field: str) -> Vector6:
    """What :func:`_field` returns for ``values`` written into ``field`` by the builder."""
    out = tuple(float(x) for x in values)
    if len(out) != 6:
        text = f"joint state '{field}' has {len(out)} values for the 6 names of {list(ARM6_JOINTS)}"
        raise MessageRejected(text)
    for name, value in zip(ARM6_JOINTS, out):
        if not math.isfinite(value):
            text = f"joint state '{field}' of '{name}' is not finite ({value})"
            raise MessageRejected(text)
    return out


def joint_states_message(stamp_ns: int, position: Sequence[float], velocity: Sequence[float],
                         effort: Sequence[float], *, serialized: bool = False) -> JointState | bytes:
    """``joint_states``: q (rad), qdot (rad/s), applied (saturated) torque (N m)."""
    return joint_state_from_values(stamp_ns, ARM6_JOINTS, positions=position, velocities=velocity, efforts=effort,
                                   serialized=serialized)


def joint_states_from_message(msg: JointState) -> tuple[Vector6, Vector6]:
    """(q, qdot) of a ``joint_states`` message (effort, if any, is validated and not returned)."""
    q, qdot = _field(msg, "position"), _field(msg, "velocity")
    _optional_field(msg, "effort")
    return q, qdot


def joint_states_as_read(position: Sequence[float], velocity: Sequence[float],
                         effort: Sequence[float]) -> tuple[Vector6, Vector6]:
    """What :func:`joint_states_from_message` returns for ``joint_states_message(.., position, velocity,
    effort)``, without the message (module docstring)."""
    q, qdot = _field_as_read(position, "position"), _field_as_read(velocity, "velocity")
    if len(effort):
        _field_as_read(effort, "effort")
    return q, qdot


def joint_reference_message(stamp_ns: int, position: Sequence[float], velocity: Sequence[float],
                            acceleration: Sequence[float], *, serialized: bool = False) -> JointState | bytes:
    """``joint_reference``: q_d, qdot_d and qddot_d (acceleration in ``effort``)."""
    return joint_state_from_values(stamp_ns, ARM6_JOINTS, positions=position, velocities=velocity,
                                   efforts=acceleration, serialized=serialized)


def joint_reference_from_message(msg: JointState) -> tuple[Vector6, Vector6, Vector6]:
    """(q_d, qdot_d, qddot_d) of a ``joint_reference`` message."""
    return _field(msg, "position"), _field(msg, "velocity"), _field(msg, "effort")


def joint_reference_as_read(position: Sequence[float], velocity: Sequence[float],
                            acceleration: Sequence[float]) -> tuple[Vector6, Vector6, Vector6]:
    """What :func:`joint_reference_from_message` returns for ``joint_reference_message(..)`` of the
    same values, without the message."""
    return (_field_as_read(position, "position"), _field_as_read(velocity, "velocity"),
            _field_as_read(acceleration, "effort"))


def joint_command_message(stamp_ns: int, torque: Sequence[float], *, serialized: bool = False) -> JointState | bytes:
    """``joint_commands``: joint torques in ``effort`` (N m)."""
    return joint_state_from_values(stamp_ns, ARM6_JOINTS, efforts=torque, serialized=serialized)


def joint_command_from_message(msg: JointState) -> Vector6:
    """Joint torques of a ``joint_commands`` message (positions / velocities, if any, must be finite)."""
    _optional_field(msg, "position")
    _optional_field(msg, "velocity")
    return _field(msg, "effort")


def joint_command_as_read(torque: Sequence[float]) -> Vector6:
    """What :func:`joint_command_from_message` returns for ``joint_command_message(.., torque)``."""
    return _field_as_read(torque, "effort")


def joint_effort_message(stamp_ns: int, values: Sequence[float], *, position: Sequence[float] = (),
                         serialized: bool = False) -> JointState | bytes:
    """A per-joint value in ``effort`` (``disturbance/truth``, ``controller/auxiliary``)."""
    return joint_state_from_values(stamp_ns, ARM6_JOINTS, positions=position, efforts=values, serialized=serialized)


def joint_efforts_from_message(msg: JointState) -> Vector6:
    """The per-joint ``effort`` values of a message."""
    return _field(msg, "effort")


def joint_efforts_as_read(values: Sequence[float]) -> Vector6:
    """What :func:`joint_efforts_from_message` returns for ``joint_effort_message(.., values)``."""
    return _field_as_read(values, "effort")


def funnel_message(stamp_ns: int, lower: Sequence[float], upper: Sequence[float], *,
                   serialized: bool = False) -> JointState | bytes:
    """``controller/funnel``: -b_L in ``position``, b_U in ``effort`` (funnel -b_L < e < b_U)."""
    return joint_state_from_values(stamp_ns, ARM6_JOINTS, positions=[-x for x in lower], efforts=upper,
                                   serialized=serialized)


def funnel_from_message(msg: JointState) -> tuple[Vector6, Vector6]:
    """(b_L, b_U) of a ``controller/funnel`` message."""
    return tuple(-x for x in _field(msg, "position")), _field(msg, "effort")


def funnel_as_read(lower: Sequence[float], upper: Sequence[float]) -> tuple[Vector6, Vector6]:
    """What :func:`funnel_from_message` returns for ``funnel_message(.., lower, upper)``."""
    return tuple(-x for x in _field_as_read([-x for x in lower], "position")), _field_as_read(upper, "effort")


def auxiliary_message(stamp_ns: int, surface: Sequence[float], zeta: Sequence[float], *,
                      serialized: bool = False) -> JointState | bytes:
    """``controller/auxiliary``: s in ``position``, zeta in ``effort``."""
    return joint_effort_message(stamp_ns, zeta, position=surface, serialized=serialized)


def auxiliary_from_message(msg: JointState) -> tuple[Vector6, Vector6]:
    """(s, zeta) of a ``controller/auxiliary`` message."""
    return _field(msg, "position"), _field(msg, "effort")


def auxiliary_as_read(surface: Sequence[float], zeta: Sequence[float]) -> tuple[Vector6, Vector6]:
    """What :func:`auxiliary_from_message` returns for ``auxiliary_message(.., surface, zeta)``."""
    return _field_as_read(surface, "position"), _field_as_read(zeta, "effort")


# --- PoseStamped -----------------------------------------------------------------------------------
def pose_message(stamp_ns: int, position: Sequence[float], orientation: Sequence[float], *,
                 frame_id: str = BASE_FRAME) -> PoseStamped:
    """PoseStamped in the arm's base frame ``frame_id``; orientation as quaternion (x, y, z, w)."""
    values = (*position, *orientation)
    if len(values) != 7 or not all(math.isfinite(v) for v in values):
        text = f"pose {values} is not 3 + 4 finite values"
        raise MessageRejected(text)
    msg = PoseStamped()
    msg.header.stamp = time_from_ns(stamp_ns)
    msg.header.frame_id = frame_id
    p, o = msg.pose.position, msg.pose.orientation
    p.x, p.y, p.z = (float(x) for x in position)
    o.x, o.y, o.z, o.w = (float(x) for x in orientation)
    return msg


def pose_from_message(msg: PoseStamped, *, frame_id: str = BASE_FRAME) -> Pose:
    """(position, quaternion (x, y, z, w)) of a PoseStamped in the arm's base frame ``frame_id``."""
    if msg.header.frame_id != frame_id:
        text = f"pose frame '{msg.header.frame_id}' is not '{frame_id}'"
        raise MessageRejected(text)
    p, o = msg.pose.position, msg.pose.orientation
    values = (p.x, p.y, p.z, o.x, o.y, o.z, o.w)
    if not all(math.isfinite(v) for v in values):
        text = f"pose {values} is not finite"
        raise MessageRejected(text)
    return (p.x, p.y, p.z), (o.x, o.y, o.z, o.w)


# --- channels ----------------------------------------------------------------------------------------
def joint_states_channel() -> Channel:
    """``joint_states``: core value (q, qdot, applied torque) written, (q, qdot) read."""
    return Channel(JOINT_STATES, JointState,
                   encode=lambda stamp, v: joint_states_message(stamp, v[0], v[1], v[2], serialized=True),
                   decode=joint_states_from_message,
                   as_read=lambda stamp, v: joint_states_as_read(v[0], v[1], v[2]))


def joint_reference_channel() -> Channel:
    """``joint_reference``: (q_d, qdot_d, qddot_d)."""
    return Channel(JOINT_REFERENCE, JointState,
                   encode=lambda stamp, v: joint_reference_message(stamp, v[0], v[1], v[2], serialized=True),
                   decode=joint_reference_from_message,
                   as_read=lambda stamp, v: joint_reference_as_read(v[0], v[1], v[2]))


def joint_commands_channel() -> Channel:
    """``joint_commands``: the six joint torques."""
    return Channel(JOINT_COMMANDS, JointState,
                   encode=lambda stamp, torque: joint_command_message(stamp, torque, serialized=True),
                   decode=joint_command_from_message,
                   as_read=lambda stamp, torque: joint_command_as_read(torque))


def disturbance_channel() -> Channel:
    """``disturbance/truth``: d(t_k) per joint."""
    return Channel(DISTURBANCE_TRUTH, JointState,
                   encode=lambda stamp, d: joint_effort_message(stamp, d, serialized=True),
                   decode=joint_efforts_from_message,
                   as_read=lambda stamp, d: joint_efforts_as_read(d))


def pose_channel(topic: str, frame_id: str) -> Channel:
    """A tool pose (position, quaternion) as PoseStamped in ``frame_id`` (``ee_pose``, ``ee_pose/desired``)."""
    return Channel(topic, PoseStamped,
                   encode=lambda stamp, pose: pose_message(stamp, pose[0], pose[1], frame_id=frame_id),
                   decode=lambda msg: pose_from_message(msg, frame_id=frame_id))


def funnel_channel() -> Channel:
    """``controller/funnel``: (b_L, b_U)."""
    return Channel(FUNNEL, JointState,
                   encode=lambda stamp, v: funnel_message(stamp, v[0], v[1], serialized=True),
                   decode=funnel_from_message,
                   as_read=lambda stamp, v: funnel_as_read(v[0], v[1]))


def auxiliary_channel() -> Channel:
    """``controller/auxiliary``: (s, zeta)."""
    return Channel(AUXILIARY, JointState,
                   encode=lambda stamp, v: auxiliary_message(stamp, v[0], v[1], serialized=True),
                   decode=auxiliary_from_message,
                   as_read=lambda stamp, v: auxiliary_as_read(v[0], v[1]))
