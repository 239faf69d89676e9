"""The one fixed-step integrator of every plant core (docs/CONVENTIONS.md: RK4, input held over the control period).

A plant declares ``derivative(t, x, u, params) -> x_dot`` (python-control's ``update(t, x, u,
params)`` convention): ``x`` the state (a float sequence in the plant's named layout), ``u`` the
input held over the period (zero-order hold), ``params`` whatever fixed data the derivative needs.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, TypeVar

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = ["Derivative", "rk4_integrate"]

U = TypeVar("U")
P = TypeVar("P")

#: ``derivative(t, x, u, params) -> x_dot`` of a plant.
Derivative = Callable[[float, Sequence[float], Any, Any], Sequence[float]]


def rk4_integrate(derivative: Callable[[float, Sequence[float], U, P], Sequence[float]], t0: float,
                  x: Sequence[float], u: U, params: P, *, step: float, steps: int) -> tuple[float, ...]:
    """The state after ``steps`` classical RK4 steps of size ``step`` from (t0, x) with ``u`` held.

    Stage times are ``t0 + j * step`` plus 0, step/2, step/2 and step, so every plant that passes
    the same numbers gets the same floats (the lock-step and in-process runs rely on it).
    """
    h = step
    half = 0.5 * h      # the products 0.5 * h * k and h / 6.0 * (...) group left: the same floats
    sixth = h / 6.0
    for j in range(steps):
        t = t0 + j * h
        k1 = derivative(t, x, u, params)
        k2 = derivative(t + half, [xi + half * ki for xi, ki in zip(x, k1)], u, params)
        k3 = derivative(t + half, [xi + half * ki for xi, ki in zip(x, k2)], u, params)
        k4 = derivative(t + h, [xi + h * ki for xi, ki in zip(x, k3)], u, params)
        x = tuple([xi + sixth * (a + 2.0 * b + 2.0 * c + d) for xi, a, b, c, d in zip(x, k1, k2, k3, k4)])
    return tuple(x)
