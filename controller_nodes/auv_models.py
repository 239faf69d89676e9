"""The model interface and the results of this package's finned-AUV laws (seed 002's class of vehicles).

A finned AUV here is a 5-DOF vehicle (roll neglected, eta = [x, y, z, theta, psi] NED, nu = [u, v, w,
q, r] FRD) driven by one propeller (surge force X_T) and control fins whose lift gives the pitch and yaw
moments (tau_q, tau_r); its velocities split as nu_dot = f(nu) + g tau + D (seed 002 eq. (9)), the fin
moments are B(u) delta with B proportional to u^2 (eq. (10)).  The laws (:mod:`controller_nodes.fttsmc`,
:mod:`controller_nodes.ismc`, :mod:`controller_nodes.fuzzy_pid`, :mod:`controller_nodes.backstepping`)
and the FTEDOs (:mod:`controller_nodes.ftedo`) take the vehicle's model as a :class:`FinnedAUVModel`;
the vehicle's roles (``marine_vehicles/<name>/roles.py``) build it from its description and hand the
same one to each.  Every law returns a :class:`ControlOutput` and follows :class:`FinnedAUVLaw`.
Nothing here knows a particular vehicle.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple, Protocol

from marine_msgs_py.state5 import Vector5

__all__ = ["ControlOutput", "FinnedAUVLaw", "FinnedAUVModel"]


class FinnedAUVModel(Protocol):
    """f, g of seed 002 eq. (9), the fin moment matrix of eq. (10) and the actuator limits of a finned AUV."""

    @property
    def input_gains(self) -> Vector5:
        """g_u, g_v, g_w, g_q, g_r of eq. (9): the inverses of :attr:`inertias`."""

    @property
    def inertias(self) -> Vector5:
        """Added-mass-inclusive inertias of (u, v, w, q, r): m - X_udot, m - Y_vdot, m - Z_wdot,
        I_yy - M_qdot, I_zz - N_rdot (kg, kg m^2)."""

    @property
    def max_thrust(self) -> float:
        """Propeller limit |X_T| <= max_thrust (N)."""

    @property
    def max_fin_angle(self) -> float:
        """Fin angle limit |delta_i| <= max_fin_angle (rad)."""

    def drift(self, nu: Sequence[float]) -> Vector5:
        """f(nu) of eq. (9): the accelerations with no actuator and no disturbance."""

    def fin_moment_matrix(self, u: float) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """Rows (tau_q, tau_r) of eq. (10) at surge ``u``: the 2 x n_fins matrix B(u)."""

    def fin_effectiveness_per_u2(self) -> tuple[tuple[float, ...], ...]:
        """Rows (tau_v, tau_w, tau_q, tau_r) of eq. (10) per unit u^2 and unit fin angle."""


class ControlOutput(NamedTuple):
    """One control step: the demanded thrust and fin moments, and the sliding surfaces (0 if the law has none)."""

    stamp_ns: int
    thrust: float      # X_T, N (unsaturated; the plant clips to +-X_max)
    tau_q: float       # tau_q_d, N m (FRD)
    tau_r: float       # tau_r_d, N m (FRD)
    s_u: float
    s_q: float
    s_r: float
    delta_thrust_hat: float   # DeltaX_hat of seed 002 eq. (48), N (0 without the RBFNN)


class FinnedAUVLaw(Protocol):
    """A dynamics law: (X_T, tau_q_d, tau_r_d) from the state, the guidance command and the disturbance estimate.

    ``state`` = [x, y, z, theta, psi, u, v, w, q, r] (NED/FRD), ``command`` = (u_d, q_d, r_d),
    ``command_rates`` their time derivatives, ``estimate_forces`` = (F_u, M_q, M_r) of the FTEDOs
    (inertia times D).  MessageRejected (state unchanged) on NaN/Inf inputs or a stamp not later than
    the previous one.
    """

    def step(self, stamp_ns: int, *, state: Sequence[float], command: Sequence[float],
             command_rates: Sequence[float], estimate_forces: Sequence[float]) -> ControlOutput:
        """One control step at ``stamp_ns``."""
