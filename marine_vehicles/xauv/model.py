"""XAUV 5-DOF model of seed 002, eq. (7)-(10), with the lost signs restored (README.md, "Model").

Written with plain floats: one RK4 step costs about a fifth of a numpy small-array version.
The plant integrates :meth:`XAUVModel.state_derivative`; the laws, the FTEDOs and the allocation get
this model injected by the roles (:class:`~controller_nodes.auv_models.FinnedAUVModel`,
:class:`~allocator_node.x_rudder.XRudderModel`) and use the split ``nu_dot = f(nu) + g * tau + D`` of
eq. (9) through :meth:`XAUVModel.drift` and :attr:`XAUVModel.input_gains`, the fin rows of eq. (10) and
the actuator limits, all read from the one description.

:meth:`XAUVModel.state_derivative` is the plant's inner loop (four calls per RK4 step), so it is
written out in one body: the terms of :meth:`~XAUVModel.kinematics`, :meth:`~XAUVModel.drift` and
:meth:`~XAUVModel.fin_forces` with the same operations in the same order, the coefficients bound
once in ``__init__`` (2.3 instead of 3.3 us per call on the project VM);
``tests/vehicles/xauv/test_xauv_written_out.py`` checks it against the three parts bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from marine_vehicles.xauv.description import XAUVDescription
from plant_sim_node.ocean_current import body_current, body_current_rate, current_transport, relative_velocity

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = ["XAUVModel"]

State = Sequence[float]  # [x, y, z, theta, psi, u, v, w, q, r]


class XAUVModel:
    """Kinematics eq. (7), dynamics eq. (8)/(9) and X-rudder forces eq. (10) of the XAUV."""

    def __init__(self, description: XAUVDescription) -> None:
        self.description = description
        h = description.hydro
        m = description.mass
        self._m = m
        i_u, i_v, i_w, i_q, i_r = description.inertias
        self.input_gains: tuple[float, float, float, float, float] = (1.0 / i_u, 1.0 / i_v, 1.0 / i_w, 1.0 / i_q,
                                                                    1.0 / i_r)  # g_u .. g_r of eq. (9)
        self._x_wq = h["X_wq"] - m
        self._x_vr = h["X_vr"] + m
        self._y_ur = h["Y_ur"] - m
        self._z_uq = h["Z_uq"] + m
        self._fin_rows = description.fins.effectiveness_per_u2()
        self._coefficients = tuple(h[k] for k in (
            "X_uabsu", "X_qq", "X_rr", "Y_vabsv", "Y_rabsr", "Y_uv", "Z_wabsw", "Z_qabsq", "Z_uw",
            "M_wabsw", "M_qabsq", "M_uq", "M_uw", "N_vabsv", "N_rabsr", "N_ur", "N_uv"))
        self._derivative_constants = (*self.input_gains, *self._coefficients, self._x_wq, self._x_vr, self._y_ur,
                                      self._z_uq, *(c for row in self._fin_rows for c in row))

    # --- what the laws, the observers and the allocation read (the one description's values) -------
    @property
    def inertias(self) -> tuple[float, float, float, float, float]:
        """Added-mass-inclusive inertias of (u, v, w, q, r) (kg, kg m^2): 1 / :attr:`input_gains`."""
        return self.description.inertias

    @property
    def max_thrust(self) -> float:
        """Propeller limit |X_T| <= 6.48 N."""
        return self.description.max_thrust

    @property
    def max_fin_angle(self) -> float:
        """Fin angle limit (rad): 35 deg."""
        return self.description.fins.max_angle

    @property
    def max_fin_rate(self) -> float:
        """Fin rate limit (rad/s): 10 deg/s."""
        return self.description.fins.max_rate

    def fin_effectiveness_per_u2(self) -> tuple[tuple[float, ...], ...]:
        """Rows (tau_v, tau_w, tau_q, tau_r) of eq. (10) per unit u^2 and unit fin angle."""
        return self._fin_rows

    def drift(self, nu: State) -> tuple[float, float, float, float, float]:
        """f(nu) of eq. (9): the accelerations with no actuator and no disturbance."""
        u, v, w, q, r = nu[0], nu[1], nu[2], nu[3], nu[4]
        gu, gv, gw, gq, gr = self.input_gains
        (x_uu, x_qq, x_rr, y_vv, y_rr, y_uv, z_ww, z_qq, z_uw,
         m_ww, m_qq, m_uq, m_uw, n_vv, n_rr, n_ur, n_uv) = self._coefficients
        f_u = gu * (x_uu * u * abs(u) + self._x_wq * w * q + x_qq * q * q
                    + x_rr * r * r + self._x_vr * v * r)
        f_v = gv * (y_vv * v * abs(v) + y_rr * r * abs(r) + self._y_ur * u * r
                    + y_uv * u * v)
        f_w = gw * (z_ww * w * abs(w) + z_qq * q * abs(q) + self._z_uq * u * q
                    + z_uw * u * w)
        f_q = gq * (m_ww * w * abs(w) + m_qq * q * abs(q) + m_uq * u * q
                    + m_uw * u * w)
        f_r = gr * (n_vv * v * abs(v) + n_rr * r * abs(r) + n_ur * u * r
                    + n_uv * u * v)
        return (f_u, f_v, f_w, f_q, f_r)

    def fin_forces(self, u: float, fins: Sequence[float]) -> tuple[float, float, float, float]:
        """(tau_v, tau_w, tau_q, tau_r) of eq. (10) for fin angles ``fins`` (rad) at surge ``u``."""
        u2 = u * u
        d1, d2, d3, d4 = fins[0], fins[1], fins[2], fins[3]
        (v1, v2, v3, v4), (w1, w2, w3, w4), (q1, q2, q3, q4), (r1, r2, r3, r4) = self._fin_rows
        return (u2 * (v1 * d1 + v2 * d2 + v3 * d3 + v4 * d4), u2 * (w1 * d1 + w2 * d2 + w3 * d3 + w4 * d4),
                u2 * (q1 * d1 + q2 * d2 + q3 * d3 + q4 * d4), u2 * (r1 * d1 + r2 * d2 + r3 * d3 + r4 * d4))

    def fin_moment_matrix(self, u: float) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """Rows (tau_q, tau_r) of eq. (10) at surge ``u``: the allocator's 2x4 matrix B(u)."""
        u2 = u * u
        (q1, q2, q3, q4), (r1, r2, r3, r4) = self._fin_rows[2], self._fin_rows[3]
        return ((u2 * q1, u2 * q2, u2 * q3, u2 * q4), (u2 * r1, u2 * r2, u2 * r3, u2 * r4))

    @staticmethod
    def kinematics(eta: State, nu: State) -> tuple[float, float, float, float, float]:
        """eta_dot of eq. (7) (NED, roll neglected)."""
        th, ps = eta[3], eta[4]
        u, v, w, q, r = nu[0], nu[1], nu[2], nu[3], nu[4]
        ct, st, cp, sp = math.cos(th), math.sin(th), math.cos(ps), math.sin(ps)
        return (
            u * ct * cp - v * sp + w * st * cp,
            u * ct * sp + v * cp + w * st * sp,
            -u * st + w * ct,
            q,
            r / ct,
        )

    def state_derivative(
        self,
        state: State,
        thrust: float,
        fins: Sequence[float],
        disturbance: Sequence[float],
    ) -> tuple[float, ...]:
        """Time derivative of [eta, nu] for thrust X_T, fin angles and disturbance D (accelerations):
        ``(*kinematics(eta, nu), f + g * (X_T, tau_v, tau_w, tau_q, tau_r) + D)``, in one body."""
        (gu, gv, gw, gq, gr, x_uu, x_qq, x_rr, y_vv, y_rr, y_uv, z_ww, z_qq, z_uw, m_ww, m_qq, m_uq, m_uw,
         n_vv, n_rr, n_ur, n_uv, x_wq, x_vr, y_ur, z_uq, v1, v2, v3, v4, w1, w2, w3, w4, q1, q2, q3, q4,
         r1, r2, r3, r4) = self._derivative_constants
        th, ps, u, v, w, q, r = state[3], state[4], state[5], state[6], state[7], state[8], state[9]
        d1, d2, d3, d4 = fins[0], fins[1], fins[2], fins[3]
        ct, st, cp, sp = math.cos(th), math.sin(th), math.cos(ps), math.sin(ps)
        u2 = u * u
        v_abs, w_abs, q_abs, r_abs = abs(v), abs(w), abs(q), abs(r)
        return (
            u * ct * cp - v * sp + w * st * cp,
            u * ct * sp + v * cp + w * st * sp,
            -u * st + w * ct,
            q,
            r / ct,
            gu * (x_uu * u * abs(u) + x_wq * w * q + x_qq * q * q + x_rr * r * r + x_vr * v * r)
            + gu * thrust + disturbance[0],
            gv * (y_vv * v * v_abs + y_rr * r * r_abs + y_ur * u * r + y_uv * u * v)
            + gv * (u2 * (v1 * d1 + v2 * d2 + v3 * d3 + v4 * d4)) + disturbance[1],
            gw * (z_ww * w * w_abs + z_qq * q * q_abs + z_uq * u * q + z_uw * u * w)
            + gw * (u2 * (w1 * d1 + w2 * d2 + w3 * d3 + w4 * d4)) + disturbance[2],
            gq * (m_ww * w * w_abs + m_qq * q * q_abs + m_uq * u * q + m_uw * u * w)
            + gq * (u2 * (q1 * d1 + q2 * d2 + q3 * d3 + q4 * d4)) + disturbance[3],
            gr * (n_vv * v * v_abs + n_rr * r * r_abs + n_ur * u * r + n_uv * u * v)
            + gr * (u2 * (r1 * d1 + r2 * d2 + r3 * d3 + r4 * d4)) + disturbance[4],
        )

    def state_derivative_in_current(
        self,
        state: State,
        thrust: float,
        fins: Sequence[float],
        disturbance: Sequence[float],
        current: Sequence[float],
        current_rate: Sequence[float],
    ) -> tuple[float, ...]:
        """:meth:`state_derivative` in an ocean current V_c (NED, m/s; its rate V_c_dot): eq. (8)'s
        hydrodynamics and the fins' lift 4.82 u_r^2 delta on the velocity relative to the water
        (Fossen's relative-velocity model, :mod:`plant_sim_node.ocean_current`), kinematics on nu."""
        nu = state[5:10]
        nu_r = relative_velocity(state, nu, current)
        f = self.drift(nu_r)
        g = self.input_gains
        tv, tw, tq, tr = self.fin_forces(nu_r[0], fins)
        extra = current_transport(body_current_rate(state, nu, current, current_rate),
                                  body_current(state, current_rate), self._m, self.description.inertias)
        return (
            *self.kinematics(state, nu),
            f[0] + g[0] * thrust + disturbance[0] + extra[0],
            f[1] + g[1] * tv + disturbance[1] + extra[1],
            f[2] + g[2] * tw + disturbance[2] + extra[2],
            f[3] + g[3] * tq + disturbance[3],
            f[4] + g[4] * tr + disturbance[4],
        )
