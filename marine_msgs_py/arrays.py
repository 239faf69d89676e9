"""Input check for numpy-vector cores: :func:`finite_array` is :func:`marine_msgs_py.mathutils.finite_vector`
for cores that compute on arrays (it accepts numpy arrays without a per-element Python loop)."""

from __future__ import annotations

from typing import Any

import numpy as np

from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.mathutils import finite_vector

__all__ = ["finite_array"]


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
