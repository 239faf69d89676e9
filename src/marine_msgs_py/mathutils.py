"""Scalar helpers shared by laws and observers (seed 002 section 2.1 notation)."""

from __future__ import annotations

import math

__all__ = ["sat", "sig", "sign", "ssa"]


def sign(x: float) -> float:
    """Seed 002's sign: 1 for x >= 0, -1 for x < 0."""
    return 1.0 if x >= 0.0 else -1.0


def sig(x: float, r: float) -> float:
    """sig^r(x) = |x|^r sign(x) (seed 002 section 2.1); sig(0) = 0."""
    if x == 0.0:
        return 0.0
    return math.copysign(abs(x) ** r, x)


def sat(x: float, limit: float) -> float:
    """Clip x to [-limit, limit]."""
    if x > limit:
        return limit
    if x < -limit:
        return -limit
    return x


def ssa(angle: float) -> float:
    """Smallest signed angle: wrap to [-pi, pi) (Fossen's ``ssa``)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
