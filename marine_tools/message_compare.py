"""Field-by-field comparison of two ROS messages, bit for bit or within a relative tolerance.

Floats are compared by their IEEE-754 bits by default (NaN equals NaN, -0.0 differs from 0.0);
with ``tolerance`` T > 0, ``|actual - expected| <= T * max(1, |expected|)``.  Used by replay and
by the tests that compare a lock-step run with the in-process one.
"""

from __future__ import annotations

import array
import math
import struct
from typing import Any

import numpy as np

__all__ = ["compare_messages"]

_DOUBLE = struct.Struct("<d")


def _float_equal(a: float, b: float, tolerance: float) -> bool:
    if tolerance > 0.0:
        if a == b:
            return True
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        return abs(a - b) <= tolerance * max(1.0, abs(b))
    return _DOUBLE.pack(a) == _DOUBLE.pack(b)


_FIELDS: dict[type, tuple[str, ...]] = {}


def _fields(cls: Any) -> tuple[str, ...]:   # a generated ROS message class (untyped)
    names = _FIELDS.get(cls)
    if names is None:
        names = tuple(cls.get_fields_and_field_types())
        _FIELDS[cls] = names
    return names


def _compare(expected: Any, actual: Any, path: str, tolerance: float) -> tuple[str, Any, Any] | None:
    if hasattr(expected, "get_fields_and_field_types"):
        if type(expected) is not type(actual):
            return path, type(expected).__name__, type(actual).__name__
        for name in _fields(type(expected)):
            found = _compare(getattr(expected, name), getattr(actual, name), f"{path}.{name}" if path else name,
                             tolerance)
            if found is not None:
                return found
        return None
    if isinstance(expected, float) or isinstance(actual, float):
        if not isinstance(expected, (int, float)) or not isinstance(actual, (int, float)):
            return path, expected, actual
        return None if _float_equal(float(expected), float(actual), tolerance) else (path, expected, actual)
    if isinstance(expected, (array.array, np.ndarray, list, tuple)):
        if len(expected) != len(actual):
            return f"{path} (length)", len(expected), len(actual)
        if tolerance == 0.0 and isinstance(expected, (array.array, np.ndarray)) and \
                isinstance(actual, (array.array, np.ndarray)) and expected.tobytes() == actual.tobytes():
            return None
        for i, (e, a) in enumerate(zip(expected, actual)):
            item = e.item() if isinstance(e, np.generic) else e
            got = a.item() if isinstance(a, np.generic) else a
            found = _compare(item, got, f"{path}[{i}]", tolerance)
            if found is not None:
                return found
        return None
    if isinstance(expected, np.generic):
        return _compare(expected.item(), actual.item() if isinstance(actual, np.generic) else actual, path, tolerance)
    return None if expected == actual else (path, expected, actual)


def compare_messages(expected: Any, actual: Any, *, tolerance: float = 0.0) -> tuple[str, Any, Any] | None:
    """``(field path, expected, actual)`` of the first differing field, or None if they agree."""
    return _compare(expected, actual, "", tolerance)
