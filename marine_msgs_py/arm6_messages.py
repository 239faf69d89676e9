"""sensor_msgs/JointState and geometry_msgs/PoseStamped of the seed 000 arm, both directions.

One home for the plant, reference and controller nodes and the in-process loop, so all of them see
the same numbers after the same conversion.  Readers reject (MessageRejected) what a core must
never see: NaN/Inf, unknown or repeated joint names, a missing joint, a field whose length does not
match the names.  Joints may come in any order; values come back in ``joint1`` .. ``joint6`` order.

The ``*_as_read`` functions give what the matching reader returns for the message its builder
makes of the same values, without the message (the in-process chain uses them): a float64 field
carries its float exactly through a message object and through CDR, so the values are the builder's
``float(x)`` in joint order, and the reader's checks (six finite values per field) are kept.
``tests/test_conversions_as_read.py`` compares them bit for bit with the message and CDR round trips.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import JointState

from marine_msgs_py.arm6_topics import ARM6_BASE_FRAME
from marine_msgs_py.conversions import joint_state_from_values, joint_values_from_message, time_from_ns
from marine_msgs_py.errors import MessageRejected

__all__ = [
    "ARM6_JOINTS", "Vector6", "funnel_from_message", "joint_command_as_read", "joint_reference_as_read",
    "joint_states_as_read", "funnel_message", "joint_command_from_message",
    "joint_command_message", "joint_effort_message", "joint_efforts_from_message", "joint_reference_from_message",
    "joint_reference_message", "joint_states_from_message", "joint_states_message", "pose_from_message",
    "pose_message",
]

#: Joint names of SPEC 2.
ARM6_JOINTS: tuple[str, ...] = tuple(f"joint{i}" for i in range(1, 7))

Vector6 = tuple[float, ...]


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
    """``joint_reference``: q_d, qdot_d and qddot_d (acceleration in ``effort``, SPEC 3)."""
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


def funnel_message(stamp_ns: int, lower: Sequence[float], upper: Sequence[float], *,
                   serialized: bool = False) -> JointState | bytes:
    """``controller/funnel``: -b_L in ``position``, b_U in ``effort`` (funnel -b_L < e < b_U)."""
    return joint_state_from_values(stamp_ns, ARM6_JOINTS, positions=[-x for x in lower], efforts=upper,
                                   serialized=serialized)


def funnel_from_message(msg: JointState) -> tuple[Vector6, Vector6]:
    """(b_L, b_U) of a ``controller/funnel`` message."""
    return tuple(-x for x in _field(msg, "position")), _field(msg, "effort")


def pose_message(stamp_ns: int, position: Sequence[float], orientation: Sequence[float], *,
                 frame_id: str = ARM6_BASE_FRAME) -> PoseStamped:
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


def pose_from_message(msg: PoseStamped, *, frame_id: str = ARM6_BASE_FRAME,
                      ) -> tuple[tuple[float, float, float], tuple[float, float, float, float]]:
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
