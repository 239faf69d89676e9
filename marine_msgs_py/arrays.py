"""Helpers of the cores that compute on numpy arrays.

* :func:`finite_array` is :func:`marine_msgs_py.mathutils.finite_vector` for array cores (it accepts
  numpy arrays without a per-element Python loop).
* :func:`exp_of` is ``np.exp`` with the same bits on every x86-64 machine: numpy picks its float64
  exp kernel at run time (AVX-512F or AVX2), and the two give results one ULP apart for some
  arguments (seen: a seed 001 thrust differed in its last bit between two machines), so a run would
  not give the same bag on every machine.  It applies the C library's ``exp`` (:mod:`math`) element by
  element instead.  (numpy's float64 ``tanh`` kernels give the same bits on both; measured on the
  seed 003 golden bags.)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.mathutils import finite_vector

__all__ = ["exp_of", "finite_array"]


def finite_array(name: str, values: Any, size: int) -> np.ndarray:
    """``values`` as a fresh float array of shape (size,); MessageRejected on a wrong size or type, or a NaN/Inf."""
    if isinstance(values, np.ndarray) and values.dtype.kind == "f":
        if values.shape != (size,):
            msg = f"{name} has shape {values.shape}, expected ({size},)"
            raise MessageRejected(msg)
        if not np.isfinite(values).all():
            msg = f"{name} contains a non-finite value ({values.tolist()})"
            raise MessageRejected(msg)
        return values.copy()
    return np.array(finite_vector(name, values, size))


def exp_of(values: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """exp of every element, by the C library (the same bits on every CPU); into ``out`` if given."""
    result = np.fromiter(map(math.exp, values.ravel().tolist()), dtype=float, count=values.size).reshape(values.shape)
    if out is None:
        return result
    out[...] = result
    return out

