"""Ocean-current estimate for the finned-AUV laws: the steady current in NED and its body image (ours, beyond
seed 002).

Why (``marine_vehicles/xauv/README.md``, "Off the paper's script"): in a current the vehicle's hydrodynamics
act on the velocity relative to the water, nu_r = nu - nu_c (Fossen 2011, section 8.3), while ``odom`` gives
the ground velocity nu.  Holding a path across a current, the vehicle crabs: its ground sway v is the
current's image v_c, its water sway v_r about zero.  A law that cancels f(nu) of seed 002 eq. (9) on the
ground velocity then cancels a Munk moment N_uv u v and a sway damping the water never exerts (at 0.5 m/s
across a 1.5 m/s path, a yaw moment larger than the fins can give), and the FTEDO (eq. (17)) must
differentiate that error out, faster than its Lipschitz bound allows.  The Munk moments N_uv u_r v_r and
M_uw u_r w_r also go with the speed through the water u_r = u - u_c, so a head or following current matters
too.  This core estimates the current V = (V_N, V_E, V_D) in NED, where a steady current is constant, and
gives its body image nu_c = R^T V = (u_c, v_c, w_c) at each sample (R = R_z(psi) R_y(theta), no roll), so
that the observer evaluates the model on nu - (u_c, v_c, w_c, 0, 0) and the laws get that model through the
disturbance estimate.  A body-frame estimate (the first version of this core) must re-learn the current
each time the vehicle turns, and never learns u_c.

The sway and heave rows reveal the current: with the measured ground sway and heave x_i (i in v, w), the
model's accelerations a_i on the relative velocity with the fins' lift at the water speed (eq. (9)-(10),
4.82 u_r^2 delta as the water gives it)::

    x_hat_i_dot = a_i(nu - R^T V_hat, delta) + k e_i,     e_i = x_i - x_hat_i
    V_hat_dot = gamma (d_v dz(e_v) + d_w dz(e_w)),        dz(e) = e - sat(e, e0)

d_i is the unit NED direction of phi_i = d a_i / d V = -R grad_nu_r a_i: the normalised gradient of the
prediction.  In straight flight with the fins near 0 they are the body y and z axes (a_v depends on v_r
only), so V_hat moves as the former body-frame law moved (v_c, w_c); while the vehicle turns or its fins
are deflected, a_i also depends on u_r (Y_ur u_r r, Y_uv u_r v_r, the fins' u_r^2) and d_i tilts toward
the body x axis: the along-body current becomes observable, and once the heading has changed the NED
estimate holds every component.  Linearised, e_i_dot = phi_i . (V - V_hat) - k e_i, so V = sum e_i^2 / 2
+ |V_tilde|^2 / (2 gamma) decreases outside the dead zone (the normalisation only scales each row's step).
The dead zone e0 (a robust adaptive law's dead-zone modification) leaves V_hat exactly 0 while the
prediction error is what the modelled vehicle's own disturbances cause (seed 002's D_v, D_w of at most
about 0.015 m/s^2 give |e| <= D / k): the estimate moves only when the water does.

First sample: a streamlined vehicle in forward flight has no sideslip and no angle of attack through the
water to speak of (its sway and heave damping, Y_v|v| = -1310 kg/m, end any within a fraction of a
second), so the estimate starts as the ground sway and heave beyond the dead zone, V_hat = y_b dz(v) +
z_b dz(w) (0 when the vehicle starts with no ground sway and heave beyond e0: all the paper cases).

Measured instead (:meth:`CurrentObserver.measure`): a vehicle whose DVL also gives its water track, the body
velocity through the water nu_r, has the current itself, V = R (nu - nu_r) on the linear axes.  Without it the
along-body part u_c is learnt only while the vehicle turns or deflects its fins (above), and on a straight path
not at all: the surge row cannot tell a head or following current from a surge disturbance of the vehicle's
own (seed 002's D_u is as large as the drag change a 0.3 m/s current makes).

Discretisation: explicit Euler from the previous sample (dt from consecutive stamps; the first call only
initialises x_hat = x and V_hat as above).  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from controller_nodes.auv_models import FinnedAUVModel
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = ["CURRENT_OBSERVER_PARAMETERS", "CurrentObserver", "CurrentObserverConfig", "body_axes", "body_image",
           "dead_zone"]

CURRENT_OBSERVER_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("current_compensation", True,
                  "estimate the current's sway/heave image and evaluate the model on the water-relative "
                  "velocity (ours; exactly the paper's observer while the estimate is 0)"),
    ParameterSpec("current.predictor_gain", 2.0, "k (1/s): output injection of the sway/heave predictor",
                  0.0, 1000.0),
    ParameterSpec("current.adaptation_gain", 1.0, "gamma (1/s): adaptation of the current estimate", 0.0, 1000.0),
    ParameterSpec("current.dead_zone", 0.02,
                  "e0 (m/s): prediction errors below it leave the estimate unchanged (the vehicle's own "
                  "disturbances, not a current)", 0.0, 10.0),
)


def dead_zone(e: float, width: float) -> float:
    """e - sat(e, width): 0 inside [-width, width], continuous outside."""
    if e > width:
        return e - width
    if e < -width:
        return e + width
    return 0.0


def body_axes(theta: float, psi: float) -> tuple[tuple[float, float, float], tuple[float, float, float],
                                                 tuple[float, float, float]]:
    """The body x, y, z axes as unit NED vectors at pitch ``theta`` and yaw ``psi`` (R = R_z(psi) R_y(theta), no
    roll)."""
    ct, st, cp, sp = math.cos(theta), math.sin(theta), math.cos(psi), math.sin(psi)
    return (ct * cp, ct * sp, -st), (-sp, cp, 0.0), (st * cp, st * sp, ct)


def body_image(axes: Sequence[Sequence[float]], current: Sequence[float]) -> tuple[float, float, float]:
    """(u_c, v_c, w_c): the NED vector ``current`` on the body axes ``axes`` (each a unit NED vector)."""
    x, y, z = axes
    n, e, d = current
    return (x[0] * n + x[1] * e + x[2] * d, y[0] * n + y[1] * e + y[2] * d, z[0] * n + z[1] * e + z[2] * d)


@dataclass(frozen=True)
class CurrentObserverConfig:
    """Validated gains of :class:`CurrentObserver` (module docstring)."""

    model: FinnedAUVModel
    predictor_gain: float
    adaptation_gain: float
    dead_zone: float

    def __post_init__(self) -> None:
        """Refuses gains that stop the estimate from converging."""
        if not (self.predictor_gain > 0.0 and self.adaptation_gain > 0.0):
            msg = (f"parameters 'current.predictor_gain' = {self.predictor_gain}, 'current.adaptation_gain' = "
                   f"{self.adaptation_gain} break the rule both > 0")
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: FinnedAUVModel) -> CurrentObserverConfig | None:
        """The config of ``given`` for ``model``; None with ``current_compensation`` false."""
        p = resolve_parameters(CURRENT_OBSERVER_PARAMETERS, given)
        if not p["current_compensation"]:
            return None
        return cls(model, p["current.predictor_gain"], p["current.adaptation_gain"], p["current.dead_zone"])


class CurrentObserver:
    """Sway/heave predictor and the current estimate V_hat = (V_N, V_E, V_D) (NED, m/s) with its body image."""

    def __init__(self, config: CurrentObserverConfig) -> None:
        self.config = config
        self.model = config.model
        rows = config.model.fin_effectiveness_per_u2()
        self._bv, self._bw = rows[0], rows[1]
        self.reset()

    def reset(self) -> None:
        """Forget the predictor; the estimate back to 0."""
        self.estimate: tuple[float, float, float] = (0.0, 0.0, 0.0)           # V_hat, NED
        self.body: tuple[float, float, float] = (0.0, 0.0, 0.0)               # (u_c, v_c, w_c) at the last sample
        self.body_before: tuple[float, float, float] = (0.0, 0.0, 0.0)        # that of the estimate before it
        self._last: tuple[float, float, float, float] | None = None   # (v_hat, w_hat, v_hat_dot, w_hat_dot)

    def snapshot(self) -> tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float],
                                tuple[float, float, float, float] | None]:
        """The whole state (for a refused step)."""
        return self.estimate, self.body, self.body_before, self._last

    def restore(self, state: tuple[tuple[float, float, float], tuple[float, float, float],
                                   tuple[float, float, float], tuple[float, float, float, float] | None]) -> None:
        """Back to a :meth:`snapshot`."""
        self.estimate, self.body, self.body_before, self._last = state

    def active(self) -> bool:
        """Whether the estimate is not exactly 0 (then the observer is the paper's)."""
        e = self.estimate
        return e[0] != 0.0 or e[1] != 0.0 or e[2] != 0.0

    def relative(self, nu: Sequence[float]) -> tuple[float, float, float, float, float]:
        """nu - (u_c, v_c, w_c, 0, 0) with the body image of the estimate at the last sample (nu = [u, v, w, q, r]
        on the ground)."""
        uc, vc, wc = self.body
        return (nu[0] - uc, nu[1] - vc, nu[2] - wc, nu[3], nu[4])

    def _accelerations(self, nu_r: Sequence[float], fins: Sequence[float]) -> tuple[float, float]:
        """The model's sway and heave accelerations (eq. (9)-(10)) at the water-relative velocity ``nu_r``, the
        fins' lift with the speed through the water."""
        f = self.model.drift(nu_r)
        _, gv_in, gw_in, _, _ = self.model.input_gains
        u2 = nu_r[0] * nu_r[0]
        bv, bw = self._bv, self._bw
        tv = u2 * (bv[0] * fins[0] + bv[1] * fins[1] + bv[2] * fins[2] + bv[3] * fins[3])
        tw = u2 * (bw[0] * fins[0] + bw[1] * fins[1] + bw[2] * fins[2] + bw[3] * fins[3])
        return f[1] + gv_in * tv, f[2] + gw_in * tw

    def _directions(self, nu_r: Sequence[float], fins: Sequence[float], axes: Sequence[Sequence[float]]
                    ) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        """Unit NED directions in which a change of the current moves the predicted sway and heave accelerations
        (the normalised regressors phi_i = -R grad_nu_r a_i; central differences of 1e-4 m/s); a row with no
        sensitivity gets its body axis."""
        h = 1e-4
        grads: list[list[float]] = [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]
        for j in range(3):
            plus, minus = list(nu_r), list(nu_r)
            plus[j] += h
            minus[j] -= h
            ap, am = self._accelerations(plus, fins), self._accelerations(minus, fins)
            grads[0][j] = (ap[0] - am[0]) / (2.0 * h)
            grads[1][j] = (ap[1] - am[1]) / (2.0 * h)
        out: list[tuple[float, float, float]] = []
        for row, fallback in zip(grads, (axes[1], axes[2])):
            # phi = -R grad: NED vector -(g_u x_b + g_v y_b + g_w z_b)
            phi = [-(row[0] * axes[0][k] + row[1] * axes[1][k] + row[2] * axes[2][k]) for k in range(3)]
            norm = math.sqrt(phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2])
            out.append((phi[0] / norm, phi[1] / norm, phi[2] / norm) if norm > 1e-9
                       else (fallback[0], fallback[1], fallback[2]))
        return out[0], out[1]

    def measure(self, state: Sequence[float], water_velocity: Sequence[float]) -> tuple[float, float, float]:
        """The current of a water-track sample (module docstring): V_hat = R (nu - nu_r) for ``state`` ([x, y, z,
        theta, psi, u, v, w, q, r], ground velocity) and ``water_velocity`` (u_r, v_r, w_r), both at this sample;
        returns its body image (u_c, v_c, w_c) = nu - nu_r.  The predictor restarts at the next :meth:`step`."""
        axes = body_axes(state[3], state[4])
        self.body_before = body_image(axes, self.estimate)
        uc, vc, wc = state[5] - water_velocity[0], state[6] - water_velocity[1], state[7] - water_velocity[2]
        x, y, z = axes
        self.estimate = (x[0] * uc + y[0] * vc + z[0] * wc, x[1] * uc + y[1] * vc + z[1] * wc,
                         x[2] * uc + y[2] * vc + z[2] * wc)
        self.body = (uc, vc, wc)
        self._last = None
        return self.body

    def step(self, dt: float, state: Sequence[float], fins: Sequence[float]) -> tuple[float, float, float]:
        """Advance by ``dt`` (s; 0 on the first call) to the sample ``state`` ([x, y, z, theta, psi, u, v, w, q, r],
        ground velocity) with the fins applied now; returns the new body image (u_c, v_c, w_c)."""
        c = self.config
        v, w = state[6], state[7]
        axes = body_axes(state[3], state[4])
        last = self._last
        if self.active():
            self.body_before = self.body = body_image(axes, self.estimate)
        if last is None or dt <= 0.0:
            v_hat, w_hat = v, w
            if last is None:
                # the first sample: a streamlined vehicle in forward flight has no sideslip and no angle of
                # attack through the water worth the dead zone (its sway and heave damping end them within a
                # fraction of a second), so the ground sway and heave beyond it are the current's (module docstring)
                iv, iw = dead_zone(v, c.dead_zone), dead_zone(w, c.dead_zone)
                if iv != 0.0 or iw != 0.0:
                    ay, az = axes[1], axes[2]
                    self.estimate = (ay[0] * iv + az[0] * iw, ay[1] * iv + az[1] * iw, ay[2] * iv + az[2] * iw)
        else:
            v_hat, w_hat = last[0] + dt * last[2], last[1] + dt * last[3]
            e_v, e_w = v - v_hat, w - w_hat
            gain = dt * c.adaptation_gain
            dz_v, dz_w = dead_zone(e_v, c.dead_zone), dead_zone(e_w, c.dead_zone)
            if dz_v != 0.0 or dz_w != 0.0:
                # normalised gradient step of the NED estimate: each row's error along the direction in which the
                # current moves that row's prediction (module docstring); in straight flight with the fins near 0
                # these are the body y and z axes
                d_v, d_w = self._directions(self.relative(state[5:10]), fins, axes)
                n, e, d = self.estimate
                gv, gw = gain * dz_v, gain * dz_w
                self.estimate = (n + d_v[0] * gv + d_w[0] * gw, e + d_v[1] * gv + d_w[1] * gw,
                                 d + d_v[2] * gv + d_w[2] * gw)
        if self.active():
            self.body = body_image(axes, self.estimate)
        a_v, a_w = self._accelerations(self.relative(state[5:10]), fins)
        k = c.predictor_gain
        self._last = (v_hat, w_hat, a_v + k * (v - v_hat), a_w + k * (w - w_hat))
        return self.body
