"""Zero-copy numpy views over the per-joint storage of a Pinocchio ``Data`` (or a ``StdVec_Force``).

Pinocchio keeps ``data.v``, ``data.a``, ``data.oMi`` and ``StdVec_Force`` in ``std::vector``s of
fixed-size elements, and eigenpy's ``.vector`` / ``.rotation`` of one element is a view into it.
Reading six link twists element by element costs six wrapper objects and a concatenation per call
(about 20 us on this VM); :func:`packed_elements` builds, once, one flat view over consecutive
elements, which then follows every Pinocchio call that rewrites them (and writes through, for
external forces).  The layout is checked when the view is built (consecutive elements, each field
contiguous and right after the previous one), not assumed.

The views do not keep the owner alive: hold the ``Data`` / force vector as long as the view.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = ["packed_elements"]

_DOUBLE = 8


def _address(view: np.ndarray) -> int:
    return int(view.__array_interface__["data"][0])


def packed_elements(fields: Sequence[Sequence[np.ndarray]]) -> np.ndarray:
    """One flat float64 view over consecutive Pinocchio elements, their fields in memory order.

    ``fields[k]``: the views of element k's fields in memory order, e.g. ``[data.v[i].vector]`` or
    ``[data.oMi[i].rotation, data.oMi[i].translation]`` (a rotation reads column-major).  Raises
    ``RuntimeError`` unless each element's fields follow each other without a gap and each element
    starts where the previous one ends.
    """
    if not fields or not fields[0]:
        msg = "packed_elements needs at least one element with one field"
        raise RuntimeError(msg)
    start = _address(fields[0][0])
    offset = start
    for element in fields:
        for field in element:
            contiguous = field.flags.c_contiguous or field.flags.f_contiguous
            if field.dtype != np.float64 or not contiguous or _address(field) != offset:
                msg = (f"Pinocchio element storage is not packed float64 fields (field at {_address(field)}, "
                       f"expected {offset}): the zero-copy view cannot be built")
                raise RuntimeError(msg)
            offset += field.size * _DOUBLE
    return np.lib.stride_tricks.as_strided(fields[0][0], shape=((offset - start) // _DOUBLE,), strides=(_DOUBLE,))
