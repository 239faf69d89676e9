"""5-DOF body wrench (X, Y, Z, M, N) <-> geometry_msgs/WrenchStamped, for the seed 004 nodes and loop.

The seed 004 vehicle has no roll: its wrench is (X, Y, Z, M, N) in FRD.  On the wire it is a
WrenchStamped in FLU ``base_link`` (SPEC 3) with the roll moment K = torque.x written as 0 and
ignored when read.  One home for the plant node, the observer, the controller and the in-process
loop, so all of them see the same numbers after the same conversion.
"""

from __future__ import annotations

from collections.abc import Sequence

from geometry_msgs.msg import WrenchStamped

from marine_msgs_py.conversions import frd_from_wrench_stamped, wrench_stamped_from_frd
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.topics import BODY_FRAME

__all__ = ["wrench5_as_read", "wrench5_from_message", "wrench_message_from_5"]


def wrench_message_from_5(stamp_ns: int, tau: Sequence[float], *, frame_id: str = BODY_FRAME,
                          serialized: bool = False) -> WrenchStamped | bytes:
    """WrenchStamped (FLU) of a 5-DOF body wrench (X, Y, Z, M, N) in FRD; roll moment K = 0."""
    return wrench_stamped_from_frd(stamp_ns, (tau[0], tau[1], tau[2]), (0.0, tau[3], tau[4]), frame_id=frame_id,
                                   serialized=serialized)


def wrench5_from_message(msg: WrenchStamped, *, frame_id: str = BODY_FRAME) -> tuple[float, float, float, float, float]:
    """(X, Y, Z, M, N) in FRD of a validated WrenchStamped (NaN/Inf, wrong frame rejected; K dropped)."""
    force, torque = frd_from_wrench_stamped(msg, frame_id=frame_id)
    return (force[0], force[1], force[2], torque[1], torque[2])


def wrench5_as_read(tau: Sequence[float]) -> tuple[float, float, float, float, float]:
    """What :func:`wrench5_from_message` returns for ``wrench_message_from_5(stamp, tau)``, without the
    message: ``tau`` itself (FRD <-> FLU only negates, exactly), MessageRejected on a NaN/Inf or a wrong size."""
    x, y, z, m, n = finite_vector("wrench (X Y Z M N)", tau, 5)
    return (x, y, z, m, n)
