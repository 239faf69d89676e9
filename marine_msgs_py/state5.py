"""The 5-DOF state layout of the seed 001, 002 and 004 vehicles (docs/CONVENTIONS.md): x = [eta, nu] with
eta = [x, y, z, theta, psi] (NED) and nu = [u, v, w, q, r] (FRD), SI units, radians."""

from __future__ import annotations

import math
from collections.abc import Sequence

from marine_msgs_py.errors import ParameterError

__all__ = ["STATE_NAMES", "Vector5", "initial_state"]

#: A 5-vector (eta, nu or a 5-DOF wrench (X, Y, Z, M, N)) as a tuple of floats.
Vector5 = tuple[float, float, float, float, float]

STATE_NAMES = ("x", "y", "z", "theta", "psi", "u", "v", "w", "q", "r")


def initial_state(values: Sequence[float], *, singular: str) -> tuple[float, ...]:
    """The ``initial_state`` parameter checked: ten finite values and |theta| < pi/2 (``singular`` says
    which equation is singular there); ParameterError naming the rule otherwise."""
    if len(values) != len(STATE_NAMES):
        msg = f"parameter 'initial_state' has {len(values)} values, expected 10 [{' '.join(STATE_NAMES)}]"
        raise ParameterError(msg)
    if not all(map(math.isfinite, values)):
        msg = f"parameter 'initial_state' = {list(values)} must be finite"
        raise ParameterError(msg)
    if abs(values[3]) >= 0.5 * math.pi - 1e-3:
        msg = f"parameter 'initial_state' pitch {values[3]} must satisfy |theta| < pi/2 ({singular} is singular)"
        raise ParameterError(msg)
    return tuple(values)
