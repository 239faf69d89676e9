"""The one home of NED/FRD <-> ENU/FLU conversions (docs/CONVENTIONS.md, REP 103/105).

Cores use world NED and body FRD; ROS topics use world ``map`` = ENU and body ``base_link`` = FLU.
Quaternions are (w, x, y, z) tuples here; messages store them as x, y, z, w.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = [
    "Quaternion",
    "euler_from_quaternion",
    "frd_to_flu",
    "flu_to_frd",
    "ned_to_enu",
    "enu_to_ned",
    "quaternion_from_euler",
    "quaternion_multiply",
    "quaternion_ned_frd_to_enu_flu",
    "quaternion_enu_flu_to_ned_frd",
]

Quaternion = tuple[float, float, float, float]  # (w, x, y, z)

_S = math.sqrt(0.5)
# The fixed rotations (w, x, y, z) of :func:`_between_fixed_rotations`: q_enu_ned = (0, S, S, 0), by pi
# about (x + y)/sqrt 2, and q_frd_flu = (0, 1, 0, 0), by pi about x.


def ned_to_enu(p: Sequence[float]) -> tuple[float, float, float]:
    """World point or vector NED (north, east, down) -> ENU (east, north, up)."""
    return (p[1], p[0], -p[2])


def enu_to_ned(p: Sequence[float]) -> tuple[float, float, float]:
    """World point or vector ENU -> NED (the map is its own inverse)."""
    return (p[1], p[0], -p[2])


def frd_to_flu(v: Sequence[float]) -> tuple[float, float, float]:
    """Body vector FRD (forward, right, down) -> FLU (forward, left, up)."""
    return (v[0], -v[1], -v[2])


def flu_to_frd(v: Sequence[float]) -> tuple[float, float, float]:
    """Body vector FLU -> FRD (the map is its own inverse)."""
    return (v[0], -v[1], -v[2])


def quaternion_multiply(a: Quaternion, b: Quaternion) -> Quaternion:
    """Hamilton product a * b."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def quaternion_from_euler(roll: float, pitch: float, yaw: float) -> Quaternion:
    """Unit quaternion of the zyx Euler angles (Fossen's Rzyx)."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    cy, sy = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    return (
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    )


def euler_from_quaternion(q: Quaternion) -> tuple[float, float, float]:
    """zyx Euler angles (roll, pitch, yaw) of a unit quaternion."""
    w, x, y, z = q
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    s = max(-1.0, min(1.0, 2.0 * (w * y - z * x)))
    pitch = math.asin(s)
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return (roll, pitch, yaw)


def _between_fixed_rotations(q: Quaternion) -> Quaternion:
    """q_enu_ned * q * q_frd_flu with w >= 0 (canonical sign): the two :func:`quaternion_multiply`
    products with the fixed quaternions written out, the same operations in the same order (a
    product by 1.0, exact, left out; those by 0.0 kept, as they decide the signs of zeros).  Every
    odometry builder and reader passes here."""
    bw, bx, by, bz = q
    s = _S
    w1 = 0.0 * bw - s * bx - s * by - 0.0 * bz          # q_enu_ned * q
    x1 = 0.0 * bx + s * bw + s * bz - 0.0 * by
    y1 = 0.0 * by - s * bz + s * bw + 0.0 * bx
    z1 = 0.0 * bz + s * by - s * bx + 0.0 * bw
    w2 = w1 * 0.0 - x1 - y1 * 0.0 - z1 * 0.0            # (...) * q_frd_flu
    x2 = w1 + x1 * 0.0 + y1 * 0.0 - z1 * 0.0
    y2 = w1 * 0.0 - x1 * 0.0 + y1 * 0.0 + z1
    z2 = w1 * 0.0 + x1 * 0.0 - y1 + z1 * 0.0
    return (w2, x2, y2, z2) if w2 >= 0.0 else (-w2, -x2, -y2, -z2)


def quaternion_ned_frd_to_enu_flu(q_ned_frd: Quaternion) -> Quaternion:
    """Attitude of FRD in NED -> attitude of FLU in ENU: q_enu_ned * q * q_frd_flu."""
    return _between_fixed_rotations(q_ned_frd)


def quaternion_enu_flu_to_ned_frd(q_enu_flu: Quaternion) -> Quaternion:
    """Inverse of :func:`quaternion_ned_frd_to_enu_flu` (both fixed rotations are self-inverse)."""
    return _between_fixed_rotations(q_enu_flu)
