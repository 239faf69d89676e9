"""Serret-Frenet tracking errors of seed 002, eq. (11)-(14), in plain floats.

Shared by the guidance (which closes the loop on them), the observers (attack and drift angles)
and the evaluation.  NED world, FRD body, eta = [x, y, z, theta, psi], nu = [u, v, w, q, r].

Conventions fixed here (seed 002's extraction lost the minus signs; marine_vehicles/xauv/README.md,
deviations):

* Path frame {F} = R_z(psi_d) R_y(theta_d) with psi_d = atan2(y_d_dot, x_d_dot) and
  theta_d = atan2(-z_d_dot, sqrt(x_d_dot^2 + y_d_dot^2)) (NED: positive theta_d climbs, so the
  paper's ``arctan(z_d_dot / ...)`` lost a minus).  p_F = R_y(theta_d)^T R_z(psi_d)^T (p - p_d):
  eq. (13) prints the two factors in the other order, which does not map p_d_dot onto the path
  tangent once theta_d and psi_d are both non-zero; with our order R^T p_d_dot = (U_p, 0, 0).
* theta_b = theta - alpha, alpha = atan(w / u) (flight-path angle in NED: the climb rate is
  u sin(theta) - w cos(theta)); psi_b = psi + beta, beta = atan(v / sqrt(u^2 + w^2)).
* cs1 U_p = psi_d_dot, cs2 U_p = theta_d_dot (eq. (14)), computed analytically from the
  reference's first and second derivatives.
* The error rates (x_e_dot, y_e_dot, z_e_dot) are exact: p_F_dot = R^T p_dot - (U_p, 0, 0)
  - omega_F x p_F with omega_F = (-sin(theta_d) psi_d_dot, theta_d_dot, cos(theta_d) psi_d_dot);
  for theta_d = 0 this is eq. (14) with the signs x_e_dot = ... - U_p (1 - cs1 y_e + cs2 z_e),
  y_e_dot = ... - cs1 x_e U_p, z_e_dot = -sin(theta_e) v_t + cs2 x_e U_p.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

from marine_msgs_py.mathutils import named_tuple, ssa

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = ["MIN_SURGE_FOR_ANGLES", "PathSample", "TrackingErrors", "path_angles", "tracking_errors"]

#: alpha = atan(w / u) and beta use max(u, MIN_SURGE_FOR_ANGLES) so u <= 0 never divides by zero.
MIN_SURGE_FOR_ANGLES = 1e-3


class PathSample(NamedTuple):
    """Reference position p_d (NED, m) and its first and second time derivatives at one stamp."""

    x: float
    y: float
    z: float
    x_dot: float
    y_dot: float
    z_dot: float
    x_ddot: float
    y_ddot: float
    z_ddot: float


class TrackingErrors(NamedTuple):
    """Everything eq. (11)-(15) define at one sample (SI, rad)."""

    x_e: float
    y_e: float
    z_e: float
    theta_e: float
    psi_e: float
    x_e_dot: float
    y_e_dot: float
    z_e_dot: float
    alpha: float
    beta: float
    theta_b: float
    psi_b: float
    v_t: float
    theta_d: float
    psi_d: float
    theta_d_dot: float
    psi_d_dot: float
    U_p: float
    cs1: float
    cs2: float
    position_error_norm: float   # |p - p_d|, the input of the allocator weight eq. (51)


def path_angles(ref: PathSample) -> tuple[float, float, float, float, float]:
    """(theta_d, psi_d, theta_d_dot, psi_d_dot, U_p) of the reference (eq. (12) and (14)).

    A stationary reference (U_p = 0) has no tangent: the angles and their rates are then 0.
    """
    xd, yd, zd = ref.x_dot, ref.y_dot, ref.z_dot
    h2 = xd * xd + yd * yd
    h = math.sqrt(h2)
    U2 = h2 + zd * zd
    U_p = math.sqrt(U2)
    theta_d = math.atan2(-zd, h)
    psi_d = math.atan2(yd, xd) if h2 > 0.0 else 0.0
    if h2 > 0.0:
        psi_d_dot = (xd * ref.y_ddot - yd * ref.x_ddot) / h2
        h_dot = (xd * ref.x_ddot + yd * ref.y_ddot) / h
    else:
        psi_d_dot = 0.0
        h_dot = 0.0
    theta_d_dot = (-h * ref.z_ddot + zd * h_dot) / U2 if U2 > 0.0 else 0.0
    return theta_d, psi_d, theta_d_dot, psi_d_dot, U_p


def tracking_errors(state: Sequence[float], ref: PathSample) -> TrackingErrors:
    """Tracking errors of the 5-DOF state [x, y, z, theta, psi, u, v, w, q, r] w.r.t. ``ref``."""
    x, y, z, theta, psi, u, v, w = (state[0], state[1], state[2], state[3], state[4],
                                    state[5], state[6], state[7])
    theta_d, psi_d, theta_d_dot, psi_d_dot, U_p = path_angles(ref)
    # eq. (11) then eq. (13): p_F = R_y(theta_d)^T R_z(psi_d)^T (p - p_d)
    ex, ey, ez = x - ref.x, y - ref.y, z - ref.z
    cps, sps = math.cos(psi_d), math.sin(psi_d)
    cth, sth = math.cos(theta_d), math.sin(theta_d)
    a0 = cps * ex + sps * ey
    a1 = -sps * ex + cps * ey
    x_e = cth * a0 - sth * ez
    y_e = a1
    z_e = sth * a0 + cth * ez
    # attack and drift angles, flight-path angles (eq. (12))
    u_pos = u if u > MIN_SURGE_FOR_ANGLES else MIN_SURGE_FOR_ANGLES
    alpha = math.atan(w / u_pos)
    beta = math.atan(v / math.sqrt(u_pos * u_pos + w * w))
    theta_b = theta - alpha
    psi_b = psi + beta
    theta_e = theta_b - theta_d
    psi_e = ssa(psi_b - psi_d)
    v_t = math.sqrt(u * u + v * v + w * w)
    # exact error rates: R^T p_dot - (U_p, 0, 0) - omega_F x p_F
    ct, st, cp, sp = math.cos(theta), math.sin(theta), math.cos(psi), math.sin(psi)
    px = u * ct * cp - v * sp + w * st * cp
    py = u * ct * sp + v * cp + w * st * sp
    pz = -u * st + w * ct
    b0 = cps * px + sps * py
    b1 = -sps * px + cps * py
    vx = cth * b0 - sth * pz - U_p
    vy = b1
    vz = sth * b0 + cth * pz
    w0, w1, w2 = -sth * psi_d_dot, theta_d_dot, cth * psi_d_dot
    x_e_dot = vx - (w1 * z_e - w2 * y_e)
    y_e_dot = vy - (w2 * x_e - w0 * z_e)
    z_e_dot = vz - (w0 * y_e - w1 * x_e)
    if U_p > 0.0:
        cs1 = psi_d_dot / U_p
        cs2 = theta_d_dot / U_p
    else:
        cs1 = cs2 = 0.0
    return named_tuple(
        TrackingErrors, x_e, y_e, z_e, theta_e, psi_e, x_e_dot, y_e_dot, z_e_dot, alpha, beta, theta_b, psi_b, v_t,
        theta_d, psi_d, theta_d_dot, psi_d_dot, U_p, cs1, cs2, math.sqrt(ex * ex + ey * ey + ez * ez),
    )
