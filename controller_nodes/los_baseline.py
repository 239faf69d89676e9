"""Pieces shared by the LOS baseline laws of seed 002 (Table 7: ISMC, fuzzy PID, backstepping).

One home each for what the three laws (:mod:`controller_nodes.ismc`, :mod:`controller_nodes.fuzzy_pid`,
:mod:`controller_nodes.backstepping`) have in common, so no law copies another:

* :data:`AXES`: the axis labels (u, q, r) of the per-axis gains, read with
  :func:`marine_msgs_py.parameters.vector_parameter`;
* :class:`AxisInputs` and :func:`axis_inputs`: the checked step inputs split per axis (surge, pitch,
  yaw) with the model terms of eq. (9), ``nu_dot = f(nu) + g tau + D``;
* :class:`StepGate`: MessageRejected on NaN/Inf inputs and on stamps not later than the previous
  accepted one (the existing cores' contract), step length from integer-ns stamps;
* :func:`actuator_limits`: the largest X_T, tau_q, tau_r the actuators can give at surge u (propeller
  limit; fins at their angle limit, one axis at a time, B(u) of eq. (10)), from the vehicle's model
  (:class:`~controller_nodes.auv_models.FinnedAUVModel`);
* :func:`winding_up` and :class:`RateErrorIntegral`: the integral of a rate-tracking error with
  conditional-integration anti-windup (the integral holds while the previous command was at the
  actuator limit and the error asks for more of that sign), clamped to +-limit.

Axis order is always (u, q, r); inertias are the added-mass-inclusive ones (m - X_udot, I_yy - M_qdot,
I_zz - N_rdot), so ``tau = inertia * acceleration``.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

from controller_nodes.auv_models import FinnedAUVModel
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.stamps import StampOrder

__all__ = [
    "AXES", "AxisInputs", "RateErrorIntegral", "StepGate", "Triple", "actuator_limits", "axis_inputs",
    "winding_up",
]

AXES = ("u", "q", "r")
Triple = tuple[float, float, float]


class AxisInputs(NamedTuple):
    """Per-axis (u, q, r) view of one step's inputs and the model split of eq. (9)."""

    nu: Triple          # measured u, q, r
    nu_d: Triple        # commanded u_d, q_d, r_d (guidance)
    nu_d_dot: Triple    # their time derivatives
    f: Triple           # f_u, f_q, f_r of eq. (9) (m/s^2, rad/s^2)
    d_hat: Triple       # estimate as accelerations g * (F_u, M_q, M_r)
    inertia: Triple     # 1 / g: m - X_udot, I_yy - M_qdot, I_zz - N_rdot

    @property
    def z(self) -> Triple:
        """Rate-tracking errors z = nu - nu_d."""
        return (self.nu[0] - self.nu_d[0], self.nu[1] - self.nu_d[1], self.nu[2] - self.nu_d[2])


def axis_inputs(
    model: FinnedAUVModel, state: Sequence[float], command: Sequence[float],
    command_rates: Sequence[float], estimate_forces: Sequence[float],
) -> AxisInputs:
    """Split the step inputs per axis; f and g from the vehicle's model (the one home of eq. (9))."""
    f = model.drift(state[5:10])
    gu, _, _, gq, gr = model.input_gains
    return AxisInputs(
        nu=(float(state[5]), float(state[8]), float(state[9])),
        nu_d=(float(command[0]), float(command[1]), float(command[2])),
        nu_d_dot=(float(command_rates[0]), float(command_rates[1]), float(command_rates[2])),
        f=(f[0], f[3], f[4]),
        d_hat=(gu * estimate_forces[0], gq * estimate_forces[1], gr * estimate_forces[2]),
        inertia=(1.0 / gu, 1.0 / gq, 1.0 / gr),
    )


class StepGate:
    """Input and stamp checks of a law's ``step`` (state untouched when a message is rejected)."""

    def __init__(self) -> None:
        self._stamps = StampOrder("controller")

    def check(
        self, stamp_ns: int, state: Sequence[float], command: Sequence[float],
        command_rates: Sequence[float], estimate_forces: Sequence[float],
    ) -> float:
        """Step length (s, 0 on the first call); MessageRejected on NaN/Inf, wrong sizes or types, stale stamps."""
        dt = self._stamps.check(stamp_ns)
        for name, values, size in (("state", state, 10), ("command", command, 3),
                                   ("command_rates", command_rates, 3), ("estimate_forces", estimate_forces, 3)):
            finite_vector(f"controller input {name}", values, size)
        return 0.0 if dt is None else dt

    def accept(self, stamp_ns: int) -> None:
        """Record the stamp once the step has been computed."""
        self._stamps.accept(stamp_ns)

    @property
    def last_ns(self) -> int | None:
        """The last accepted stamp (None before the first step)."""
        return self._stamps.last_ns


def actuator_limits(model: FinnedAUVModel, u: float) -> Triple:
    """(X_max, tau_q_max, tau_r_max) at surge ``u``: each moment with all the fins at +-max_angle.

    tau_max = u^2 sum_i |B_i| delta_max per axis (eq. (10)), the other axis left at zero; the fin rate
    limit is ignored (it bounds how fast, not how much).
    """
    bq, br = model.fin_moment_matrix(u)
    a = model.max_fin_angle
    return (model.max_thrust, a * sum(abs(b) for b in bq), a * sum(abs(b) for b in br))


def winding_up(previous_command: float, limit: float, z: float) -> bool:
    """True while the previous command sat at +-limit and z = nu - nu_d asks for more of that sign.

    Every law here pushes the command against z (a positive z lowers it), so a command at +limit
    with z < 0 (still too slow) or at -limit with z > 0 would wind an integral up.
    """
    return (previous_command >= limit and z < 0.0) or (previous_command <= -limit and z > 0.0)


class RateErrorIntegral:
    """int z dt per axis, by a rectangle step with the current z, with conditional-integration anti-windup.

    :meth:`advance` holds an axis while :func:`winding_up` says its previous command was saturated and z
    pushes further, and clamps |int z| <= ``limit`` (per axis; ``math.inf`` for no clamp).
    """

    def __init__(self, limit: Triple = (math.inf, math.inf, math.inf)) -> None:
        self.limit = limit
        self.reset()

    def reset(self) -> None:
        """Integrals to zero."""
        self.values: list[float] = [0.0, 0.0, 0.0]

    def advance(self, dt: float, z: Sequence[float], previous_commands: Sequence[float],
                command_limits: Sequence[float]) -> Triple:
        """Integrate one step (rectangle, current z) unless the axis winds up; returns the integrals."""
        v = self.values
        for i in range(3):
            if winding_up(previous_commands[i], command_limits[i], z[i]):
                continue
            lim = self.limit[i]
            x = v[i] + dt * z[i]
            v[i] = lim if x > lim else (-lim if x < -lim else x)
        return (v[0], v[1], v[2])
