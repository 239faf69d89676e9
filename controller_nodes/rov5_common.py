"""Pieces shared by the seed 004 cores of this package (NDO and tracking laws).

Input checks that turn bad messages into :class:`MessageRejected`, the stamp clock that gives
each step its length from integer-nanosecond stamps, and the gain-vector rules of the configs.
"""

from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import finite_vector as _finite_vector
from marine_msgs_py.parameters import check_positive
from marine_vehicles.rov5.model import Vector5

__all__ = ["StampClock", "finite_vector", "positive_vector", "vector5"]


def finite_vector(name: str, values: Sequence[float], size: int = 5) -> tuple[float, ...]:
    """``values`` as a float tuple of length ``size`` (default 5); see :func:`marine_msgs_py.mathutils.finite_vector`."""
    return _finite_vector(name, values, size)


def vector5(p: Mapping[str, Any], name: str) -> Vector5:
    """Parameter ``name`` of a resolved mapping as a 5-vector (a single value is broadcast)."""
    value = p[name]
    if len(value) == 1:
        value = tuple(value) * 5
    if len(value) != 5:
        msg = f"parameter '{name}' has {len(value)} values, expected 1 or 5 (one per DOF)"
        raise ParameterError(msg)
    return tuple(float(x) for x in value)  # type: ignore[return-value]


def positive_vector(p: Mapping[str, Any], name: str) -> Vector5:
    """A 5-vector gain whose every entry must be > 0 (a positive definite diagonal matrix)."""
    value = vector5(p, name)
    for i, x in enumerate(value):
        check_positive(f"{name}[{i}]", x)
    return value


class StampClock:
    """Checks that stamps are integer nanoseconds and strictly increasing; yields step lengths (s)."""

    def __init__(self) -> None:
        self.last_ns: int | None = None

    def check(self, stamp_ns: int) -> float | None:
        """Step length since the previous accepted stamp (None on the first); does not accept the stamp."""
        if isinstance(stamp_ns, bool) or not isinstance(stamp_ns, int) or stamp_ns < 0:
            msg = f"stamp {stamp_ns!r} must be a non-negative integer of nanoseconds"
            raise MessageRejected(msg)
        if self.last_ns is None:
            return None
        if stamp_ns <= self.last_ns:
            msg = f"stamp {stamp_ns} ns is not after the previous stamp {self.last_ns} ns (out of order or repeated)"
            raise MessageRejected(msg)
        return (stamp_ns - self.last_ns) * 1e-9

    def accept(self, stamp_ns: int) -> None:
        """Record ``stamp_ns`` as the latest accepted stamp (after every input check passed)."""
        self.last_ns = stamp_ns
