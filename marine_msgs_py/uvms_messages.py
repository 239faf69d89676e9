"""sensor_msgs/JointState and nav_msgs/Odometry of the seed 003 UVMS, both directions.

One home for the plant, reference, controller and allocator nodes and the in-process chain, so all of
them see the same numbers after the same conversion (JointState carries float64 arrays: a round trip
is exact).  Readers reject (MessageRejected) what a core must never see: NaN/Inf, unknown or repeated
names, a missing entry, a field whose length does not match the names.  Entries may come in any
order; values come back in :data:`~marine_msgs_py.uvms_topics.UVMS_COORDINATES` (model) or
:data:`~marine_msgs_py.uvms_topics.UVMS_ACTUATORS` order.  The topics are described in
:mod:`marine_msgs_py.uvms_topics`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from sensor_msgs.msg import JointState

from marine_msgs_py import cdr
from marine_msgs_py.conversions import joint_state_from_values, joint_values_from_message
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.uvms_topics import UVMS_ACTUATORS, UVMS_COORDINATES

__all__ = [
    "Vector5", "actuator_efforts_from_message", "actuator_efforts_message", "coordinate_efforts_from_message",
    "coordinate_efforts_message", "coordinate_states_from_message", "coordinate_states_message", "odometry_message",
    "reference_from_message", "reference_message", "surface_from_message", "surface_message", "values_as_read",
]

Vector5 = tuple[float, ...]
#: What the builders take: a float sequence or a numpy vector (model or actuator order).
Values = Sequence[float] | np.ndarray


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
    (the in-process chain's path): the five floats exactly (a JointState field is float64), MessageRejected
    on a NaN/Inf or a wrong size, as the reader would."""
    return finite_vector(what, _floats(values), 5)


def coordinate_states_message(stamp_ns: int, position: Values, velocity: Values, *,
                              serialized: bool = False) -> JointState | bytes:
    """``joint_states``: q (m, rad) and q_dot (m/s, rad/s) of the five coordinates, model order."""
    return joint_state_from_values(stamp_ns, UVMS_COORDINATES, positions=_floats(position),
                                   velocities=_floats(velocity),
                                   serialized=serialized)


def coordinate_states_from_message(msg: JointState) -> tuple[Vector5, Vector5]:
    """(q, q_dot) of a ``joint_states`` message (effort, if any, is validated and not returned)."""
    what = "joint state"
    q, qdot = _field(msg, "position", UVMS_COORDINATES, what), _field(msg, "velocity", UVMS_COORDINATES, what)
    _empty_or_valid(msg, "effort", UVMS_COORDINATES, what)
    return q, qdot


def reference_message(stamp_ns: int, position: Values, velocity: Values,
                      acceleration: Values, *, serialized: bool = False) -> JointState | bytes:
    """``joint_reference``: q_d, q_d_dot and q_d_ddot (acceleration in ``effort``, SPEC 3)."""
    return joint_state_from_values(stamp_ns, UVMS_COORDINATES, positions=_floats(position),
                                   velocities=_floats(velocity),
                                   efforts=_floats(acceleration), serialized=serialized)


def reference_from_message(msg: JointState) -> tuple[Vector5, Vector5, Vector5]:
    """(q_d, q_d_dot, q_d_ddot) of a ``joint_reference`` message."""
    what = "joint reference"
    return tuple(_field(msg, f, UVMS_COORDINATES, what) for f in ("position", "velocity", "effort"))  # type: ignore[return-value]


def coordinate_efforts_message(stamp_ns: int, values: Values, *, serialized: bool = False
                               ) -> JointState | bytes:
    """A generalized force in ``effort`` (``generalized_force/command``, ``allocator/unallocated``,
    ``disturbance/truth``)."""
    return joint_state_from_values(stamp_ns, UVMS_COORDINATES, efforts=_floats(values), serialized=serialized)


def _efforts(msg: JointState, names: tuple[str, ...], what: str) -> Vector5:
    _empty_or_valid(msg, "position", names, what)
    _empty_or_valid(msg, "velocity", names, what)
    return _field(msg, "effort", names, what)


def coordinate_efforts_from_message(msg: JointState) -> Vector5:
    """The generalized force in ``effort`` (position / velocity, if any, must be valid)."""
    return _efforts(msg, UVMS_COORDINATES, "generalized force")


def surface_message(stamp_ns: int, surface: Values, *, serialized: bool = False) -> JointState | bytes:
    """``controller/surface``: the sliding surfaces s in ``position``."""
    return joint_state_from_values(stamp_ns, UVMS_COORDINATES, positions=_floats(surface), serialized=serialized)


def surface_from_message(msg: JointState) -> Vector5:
    """The sliding surfaces of a ``controller/surface`` message."""
    return _field(msg, "position", UVMS_COORDINATES, "sliding surface")


def actuator_efforts_message(stamp_ns: int, efforts: Values, *, serialized: bool = False
                             ) -> JointState | bytes:
    """``actuators/command`` / ``actuators/applied``: thruster1..3 (N), joint1, joint2 (N m) in ``effort``."""
    return joint_state_from_values(stamp_ns, UVMS_ACTUATORS, efforts=_floats(efforts), serialized=serialized)


def actuator_efforts_from_message(msg: JointState) -> Vector5:
    """Efforts of an ``actuators/command`` message, actuator order (position / velocity, if any, must be valid)."""
    return _efforts(msg, UVMS_ACTUATORS, "actuator command")


def odometry_message(stamp_ns: int, position: Values, velocity: Values, *, world_frame: str,
                     body_frame: str) -> bytes:
    """``odom`` (CDR bytes) of the base in ``map``'s x-z plane (SPEC 8.5).

    Paper x -> map x, paper y (up) -> map z, map y = 0; the orientation is a rotation of theta0 about
    map's -y axis, q = (0, -sin(theta0 / 2), 0, cos(theta0 / 2)); the twist is in ``base_link`` (FLU:
    the base's x axis, out of the plane, the base's y axis): linear (u_b, 0, w_b) with
    [u_b, w_b] = R(theta0)^T [x_dot, y_dot], angular (0, -theta0_dot, 0).
    """
    x, y, theta = (float(v) for v in _floats(position)[:3])
    xd, yd, w = (float(v) for v in _floats(velocity)[:3])
    values = (x, y, theta, xd, yd, w)
    if not all(math.isfinite(v) for v in values):
        text = f"base state {values} is not finite"
        raise MessageRejected(text)
    c, s = math.cos(theta), math.sin(theta)
    return cdr.encode_odometry(stamp_ns, world_frame, body_frame, (x, 0.0, y),
                               (0.0, -math.sin(0.5 * theta), 0.0, math.cos(0.5 * theta)),
                               (c * xd + s * yd, 0.0, -s * xd + c * yd), (0.0, -w, 0.0))
