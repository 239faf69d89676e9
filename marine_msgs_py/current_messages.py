"""The ocean-current topics: ``current`` (input of a plant) and ``current/truth`` (what the
plant applied), geometry_msgs/TwistStamped in ``map`` (ENU): twist.linear = the water's velocity,
twist.angular = 0 (the current is irrotational).  The cores work in NED (docs/CONVENTIONS.md); the swap is the one
of :mod:`marine_msgs_py.frames`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from geometry_msgs.msg import TwistStamped

from marine_msgs_py import cdr
from marine_msgs_py.conversions import time_from_ns
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.frames import enu_to_ned, ned_to_enu
from marine_msgs_py.topics import WORLD_FRAME

__all__ = ["current_message_from_ned", "ned_current_from_message"]


def current_message_from_ned(stamp_ns: int, current_ned: Sequence[float], *,
                             serialized: bool = False) -> TwistStamped | bytes:
    """TwistStamped in ``map`` (ENU) carrying the current V_c given in NED (m/s)."""
    linear = ned_to_enu(current_ned)
    if serialized:
        return cdr.encode_twist_stamped(stamp_ns, WORLD_FRAME, linear, (0.0, 0.0, 0.0))
    msg = TwistStamped()
    msg.header.stamp = time_from_ns(stamp_ns)
    msg.header.frame_id = WORLD_FRAME
    msg.twist.linear.x, msg.twist.linear.y, msg.twist.linear.z = linear
    return msg


def ned_current_from_message(msg: TwistStamped) -> tuple[float, float, float]:
    """V_c in NED (m/s) of a ``current`` message; MessageRejected unless it is in ``map``, finite and
    irrotational (angular zero)."""
    if msg.header.frame_id != WORLD_FRAME:
        text = (f"current frame_id '{msg.header.frame_id}' is not '{WORLD_FRAME}' "
                "(the current is given in the world frame)")
        raise MessageRejected(text)
    lin, ang = msg.twist.linear, msg.twist.angular
    values = (lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
    if not all(math.isfinite(v) for v in values):
        text = f"current {values} has a non-finite value"
        raise MessageRejected(text)
    if any(v != 0.0 for v in values[3:]):
        text = f"current angular velocity {values[3:]} must be 0 (the model takes an irrotational current)"
        raise MessageRejected(text)
    return enu_to_ned((lin.x, lin.y, lin.z))
