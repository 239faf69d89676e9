"""Scalar helpers shared by laws and observers (seed 002 section 2.1 notation), the input
checks every core applies before it computes (:func:`finite_vector`, :func:`finite_scalar`,
:func:`stamp_ns_of`: anything else than finite numbers of the right count is a MessageRejected), and the
check of a step's new state before a core keeps it (:func:`finite_state`, the role contract's rule:
:mod:`marine_msgs_py.component`, which re-exports it; it lives here because every core calls it at every
step and this module compiles)."""

from __future__ import annotations

import math
from collections.abc import Collection, Iterable, Mapping
from typing import Any, Final, SupportsFloat, TypeVar

from marine_msgs_py.errors import MessageRejected

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = [
    "MAX_STATE_MAGNITUDE", "all_finite", "finite_scalar", "finite_state", "finite_vector", "first_non_finite",
    "named_tuple", "require_finite", "sat", "sig", "sign", "ssa", "stamp_ns_of",
]

T = TypeVar("T", bound="tuple[Any, ...]")   # a NamedTuple class (named_tuple)

#: The largest |value| of a state (or of the truth a sensor model takes) that is not far outside any motion:
#: a product of two such values stays finite, so a core's next step from it cannot overflow by one product.
MAX_STATE_MAGNITUDE: Final = 1e150


def sign(x: float) -> float:
    """The signum of every paper here: 1 for x > 0, -1 for x < 0 and sign(0) = 0.

    Seed 004 writes it sgn (eq. (31)); seed 002's sig^r(x) = |x|^r sign(x) (section 2.1) has
    sig^r(0) = 0 with it.  The one home of the sign function (no other sgn in the project).
    """
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


def sig(x: float, r: float) -> float:
    """sig^r(x) = |x|^r sign(x) (seed 002 section 2.1); sig(0) = 0."""
    if x == 0.0:
        return 0.0
    try:
        return math.copysign(abs(x) ** r, x)
    except OverflowError:     # |x|^r beyond the doubles: infinite, for the caller's finiteness check to refuse
        return math.copysign(math.inf, x)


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


def named_tuple(cls: type[T], *fields: Any) -> T:
    """``cls(*fields)`` for a NamedTuple class ``cls``, every field given in order, without the interpreted
    ``__new__`` every NamedTuple class has (one C call instead of a Python frame when compiled: a core's
    per-step output).  TypeError unless there is one value per field."""
    if len(fields) != len(cls._fields):  # type: ignore[attr-defined]
        msg = f"{cls.__name__} takes {len(cls._fields)} fields, got {len(fields)}"  # type: ignore[attr-defined]
        raise TypeError(msg)
    return tuple.__new__(cls, fields)


# --- input validation shared by every core (NaN/Inf, wrong sizes, wrong types -> MessageRejected) ---

def all_finite(values: Iterable[float]) -> bool:
    """True when no value is a NaN or an Inf (an empty ``values`` included).  One typed loop when compiled:
    x * 0.0 is zero for every finite x and NaN for a NaN or an Inf, so the sum stays zero only if all are
    finite (``math.isfinite`` per value is a generic call from compiled code, several times slower); a tuple
    or a list is indexed directly, anything else iterated."""
    total = 0.0
    if isinstance(values, tuple):
        exact: tuple[float, ...] = values
        for x in exact:
            total += x * 0.0
    elif isinstance(values, list):
        listed: list[float] = values
        for x in listed:
            total += x * 0.0
    else:
        for x in values:
            total += x * 0.0
    return total == 0.0


def first_non_finite(values: Collection[float]) -> float | None:
    """The first NaN or Inf of ``values``; None when every value is finite (the common case, one typed loop)."""
    if all_finite(values):
        return None
    return next(v for v in values if not math.isfinite(v))


def require_finite(values: Collection[float], what: str) -> None:
    """MessageRejected naming the first NaN/Inf of ``values`` (``what`` contains a non-finite value)."""
    bad = first_non_finite(values)
    if bad is not None:
        msg = f"{what} contains a non-finite value ({bad})"
        raise MessageRejected(msg)


def finite_state(*values: Any) -> bool:
    """True when every float of ``values`` (numbers, sequences, mappings and arrays, nested) is finite and at most
    :data:`MAX_STATE_MAGNITUDE` in magnitude: a finite value beyond it is as unusable as an infinite one.
    Anything else (an int, a string, None, an object) is not a float of the state and passes."""
    return bounded_state(values)


def bounded_state(values: Iterable[Any]) -> bool:
    """:func:`finite_state` of the items of ``values``: one typed loop when compiled (a float is unboxed and
    compared, ``not abs(x) <= MAX_STATE_MAGNITUDE`` also for a NaN); tuples and lists (NamedTuples too) are
    checked item by item, mappings by their values, numpy arrays and scalars by the largest |element|."""
    for value in values:
        if isinstance(value, float):
            x: float = value
            if not abs(x) <= MAX_STATE_MAGNITUDE:      # also a NaN
                return False
        elif isinstance(value, (tuple, list)):
            if not bounded_state(value):
                return False
        elif isinstance(value, Mapping):
            if not bounded_state(value.values()):
                return False
        elif hasattr(value, "dtype"):    # a numpy array (a NaN makes the max a NaN)
            if value.size and not float(abs(value).max()) <= MAX_STATE_MAGNITUDE:
                return False
    return True


def finite_vector(name: str, values: Any, size: int) -> tuple[float, ...]:
    """``values`` as a float tuple of length ``size``; MessageRejected on a wrong size or type, or a NaN/Inf."""
    try:
        n = len(values)
    except TypeError:
        msg = f"{name} = {values!r} is not a sequence of {size} numbers"
        raise MessageRejected(msg) from None
    if n != size:
        msg = f"{name} has {n} values, expected {size}"
        raise MessageRejected(msg)
    if type(values) is list:
        values = tuple(values)    # a list (a core's held command) takes the tuple's fast path: the same floats
    if type(values) is tuple:
        # the common case: a tuple of finite Python floats is returned as it is (all_finite's sum, typed)
        exact: tuple[Any, ...] = values
        total = 0.0
        for v in exact:
            if type(v) is not float:
                break
            x: float = v
            total += x * 0.0
        else:
            if total == 0.0:
                return exact
    return tuple(finite_scalar(f"{name}[{i}]", v) for i, v in enumerate(values))


def finite_scalar(name: str, value: Any) -> float:
    """``value`` as a finite float; MessageRejected on a NaN/Inf or a value that is not a real number."""
    if type(value) is float and math.isfinite(value):
        return value   # the common case
    if isinstance(value, (bool, str, bytes)) or not isinstance(value, (int, float, SupportsFloat)):
        msg = f"{name} = {value!r} is not a number"
        raise MessageRejected(msg)
    try:
        out = float(value)
    except (TypeError, ValueError, OverflowError):
        msg = f"{name} = {value!r} is not a number"
        raise MessageRejected(msg) from None
    if not math.isfinite(out):
        msg = f"{name} contains a non-finite value ({out})"
        raise MessageRejected(msg)
    return out


def stamp_ns_of(value: Any) -> int:
    """``value`` as a stamp in integer nanoseconds >= 0; MessageRejected otherwise."""
    if type(value) is int and value >= 0:
        return value   # the common case
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        msg = f"stamp {value!r} is not a non-negative integer of nanoseconds"
        raise MessageRejected(msg)
    return int(value)
