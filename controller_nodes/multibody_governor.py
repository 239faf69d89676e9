"""Reference governor of the multibody laws (ours, not in seed 003; marine_vehicles/uvms/README.md, "Saturation
safeguards"): the reference a law tracks, limited in acceleration and velocity by what the actuators can give.

Per coordinate i the governed reference p_i starts at the state (p = q, p_dot = q_dot at the first step) and
follows the given reference r_i with |p_ddot| <= a_i and |p_dot| <= v_i:

* a_i = min(F_i / M0_ii, min_{j != i} F_j / ((n - 1) |M0_ji|)), F = share A: ``share`` of the coordinate's
  actuator authority A_i (:attr:`~controller_nodes.multibody_models.ActuatorAuthority.authority`) over its nominal
  inertia at the first state, and through the coupling at most an (n - 1)-th of every other coordinate's F_j,
  so that all coordinates accelerating at once ask coordinate j for at most 2 F_j (<= A_j for share <= 1/2);
* v_i: the speed of coordinate i alone at which the nominal model's velocity forces (drag, and the centrifugal
  forces on the other coordinates), |tau_j(q, v e_i, 0) - tau_j(q, 0, 0)| of the inverse dynamics, take that
  same share of some A_j (bisection at the first step; inf when they never do);
* p_ddot = clip(r_ddot + fhan(p - r, p_dot - r_dot, a, h), -a, a): Han's time-optimal synthesis function fhan of
  a double integrator with |u| <= a at the step h (the tracking differentiator of J. Han, "From PID to active
  disturbance rejection control", IEEE TIE 56(3), 2009, eq. (8)), integrated semi-implicitly between stamps
  with p_dot clipped to +-v.

A coordinate whose governed reference has met the given one (within one step's acceleration) while the given
one is within the limits is released: the law gets the given reference itself, bit for bit, until the given
one leaves the limits again.  A law that starts on its reference under a feasible one never sees the governor.
No rclpy here.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from controller_nodes.multibody_models import ActuatorAuthority, MultibodyModel
from marine_msgs_py.mathutils import sign

__all__ = ["GovernedReference", "ReferenceGovernor", "acceleration_limits", "fhan", "speed_limits"]

#: Bisection of the drag-limited speed: upper bracket (m/s, rad/s) and iterations.
_SPEED_BRACKET = 1e3
_BISECTIONS = 60


class GovernedReference(NamedTuple):
    """The reference the law tracks at one stamp (model order) and which coordinates the governor holds."""

    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    engaged: np.ndarray   # bool per coordinate: True where the governed reference differs from the given one


def fhan(x1: float, x2: float, r: float, h: float) -> float:
    """Han's fhan(x1, x2, r, h) (2009, eq. (8)): the acceleration, |u| <= r, that brings (x1, x2) of a sampled
    double integrator to the origin in the fewest steps of length h, without chattering there."""
    d = r * h * h
    a0 = h * x2
    y = x1 + a0
    a1 = math.sqrt(d * (d + 8.0 * abs(y)))
    a2 = a0 + sign(y) * (a1 - d) / 2.0
    sy = (sign(y + d) - sign(y - d)) / 2.0
    a = (a0 + y - a2) * sy + a2
    sa = (sign(a + d) - sign(a - d)) / 2.0
    return -r * (a / d - sign(a)) * sa - r * sign(a)


def acceleration_limits(model: MultibodyModel, q: np.ndarray, force: np.ndarray) -> np.ndarray:
    """Per coordinate i, min(force_i / M_ii, min_{j != i} force_j / ((n - 1) |M_ji|)) (module docstring)."""
    m = np.abs(model.mass_matrix(q))
    n = m.shape[0]
    with np.errstate(divide="ignore"):
        share = force[:, None] / ((n - 1) * m)
    np.fill_diagonal(share, np.inf)
    return np.minimum(force / np.diag(m), share.min(axis=0))


def speed_limits(model: MultibodyModel, q: np.ndarray, force: np.ndarray) -> np.ndarray:
    """Per coordinate, the speed of that coordinate alone at which the nominal model's velocity forces on some
    coordinate j reach ``force_j`` (bisection; inf where they never do below 1e3)."""
    n = model.nv
    zero = np.zeros(n)
    rest = model.inverse_dynamics(q, zero, zero)
    out = np.full(n, math.inf)

    def load(i: int, speed: float) -> float:
        v = zero.copy()
        v[i] = speed
        return float(np.max(np.abs(model.inverse_dynamics(q, v, zero) - rest) / force))

    for i in range(n):
        if not math.isfinite(force[i]) or load(i, _SPEED_BRACKET) < 1.0:
            continue
        lo, hi = 0.0, _SPEED_BRACKET
        for _ in range(_BISECTIONS):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if load(i, mid) < 1.0 else (lo, mid)
        out[i] = lo
    return out


class ReferenceGovernor:
    """The governed reference of one law (module docstring); state: p, p_dot, p_ddot of the last stamp and the
    limits, computed at the first."""

    def __init__(self, model: MultibodyModel, limits: ActuatorAuthority, share: float, step: float) -> None:
        self.model = model
        self.force = share * np.asarray(limits.authority, dtype=float)
        self.step_length = step
        self.speed: np.ndarray | None = None
        self.accel: np.ndarray | None = None
        self._state: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self._next: tuple[np.ndarray, np.ndarray, tuple[np.ndarray, np.ndarray, np.ndarray]] | None = None

    def govern(self, h: float | None, q: np.ndarray, q_dot: np.ndarray, position: np.ndarray, velocity: np.ndarray,
               acceleration: np.ndarray) -> GovernedReference:
        """The governed reference at this stamp (``h``: time since the last one, None at the first)."""
        if self.speed is None or self.accel is None:
            speed, accel = speed_limits(self.model, q, self.force), acceleration_limits(self.model, q, self.force)
        else:
            speed, accel = self.speed, self.accel
        if self._state is None or h is None:
            p, p_dot = q.copy(), q_dot.copy()
        else:
            p0, v0, a0 = self._state
            p_dot = np.clip(v0 + h * a0, -speed, speed)
            p = p0 + h * p_dot
        dt = self.step_length
        feasible = (np.abs(acceleration) <= accel) & (np.abs(velocity) <= speed)
        met = (np.abs(p - position) <= accel * dt * dt) & (np.abs(p_dot - velocity) <= accel * dt)
        engaged = ~(feasible & met)
        p_ddot = acceleration.copy()
        for i in np.flatnonzero(engaged):   # an unlimited coordinate is never engaged
            u = float(acceleration[i]) + fhan(float(p[i] - position[i]), float(p_dot[i] - velocity[i]), float(accel[i]),
                                              dt)
            p_ddot[i] = min(max(u, -accel[i]), accel[i])
        p = np.where(engaged, p, position)
        p_dot = np.where(engaged, p_dot, velocity)
        self._next = (speed, accel, (p, p_dot, p_ddot))
        return GovernedReference(p, p_dot, p_ddot, engaged)

    def accept(self) -> None:
        """Keep the governed reference of the step just taken (and the speed limits of the first)."""
        if self._next is not None:
            self.speed, self.accel, self._state = self._next
