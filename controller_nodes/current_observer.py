"""Ocean-current estimate for the finned-AUV laws: the sway and heave image of the current (ours, beyond seed 002).

Why (``marine_vehicles/xauv/README.md``, "Beyond the paper cases"): in a current the vehicle's hydrodynamics
act on the velocity relative to the water, nu_r = nu - nu_c (Fossen 2011, section 8.3), while ``odom`` gives
the ground velocity nu.  Holding a path across a current, the vehicle crabs: its ground sway v is the
current's image v_c, its water sway v_r about zero.  A law that cancels f(nu) of seed 002 eq. (9) on the
ground velocity then cancels a Munk moment N_uv u v and a sway damping the water never exerts (at 0.5 m/s
across a 1.5 m/s path, a yaw moment larger than the fins can give), and the FTEDO (eq. (17)) must
differentiate that error out, faster than its Lipschitz bound allows.  This core estimates the current's
body image c = (v_c, w_c) on the two axes whose dynamics reveal it, so that the observer evaluates the
model on nu - (0, v_c, w_c, 0, 0) and the laws get that model through the disturbance estimate.

Per axis i in (v, w), with the measured ground velocity x_i, the model's accelerations on the relative
velocity and the applied fins (eq. (9)-(10), ground surge in the fins' u^2 as in the laws)::

    x_hat_i_dot = f_i(nu - c_hat) + g_i tau_i(u, delta) + k e_i,     e_i = x_i - x_hat_i
    c_hat_i_dot = gamma dz(e_i),     dz(e) = e - sat(e, e0)

Linearised, e_i_dot = a_i (c_i - c_hat_i) - k e_i with a_i = -df_i/dx_i > 0 (sway and heave damping), so
V = e^2 / 2 + a c_tilde^2 / (2 gamma) decreases outside the dead zone.  The dead zone e0 (a robust
adaptive law's dead-zone modification) leaves c_hat exactly 0 while the prediction error is what the
modelled vehicle's own disturbances cause (seed 002's D_v, D_w of at most about 0.015 m/s^2 give
|e| <= D / k): the estimate moves only when the water does.  The along-body component u_c is not
estimated: its only effect is the surge drag, which the surge FTEDO absorbs together with the paper's D_u.

Discretisation: explicit Euler from the previous sample (dt from consecutive stamps; the first call only
initialises x_hat = x, c_hat = 0).  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from controller_nodes.auv_models import FinnedAUVModel
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters

__all__ = ["CURRENT_OBSERVER_PARAMETERS", "CurrentObserver", "CurrentObserverConfig", "dead_zone"]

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
    """Sway/heave predictor and the current estimate c_hat = (v_c, w_c) (body FRD, m/s)."""

    def __init__(self, config: CurrentObserverConfig) -> None:
        self.config = config
        self.model = config.model
        rows = config.model.fin_effectiveness_per_u2()
        self._bv, self._bw = rows[0], rows[1]
        self.reset()

    def reset(self) -> None:
        """Forget the predictor; the estimate back to 0."""
        self.estimate: tuple[float, float] = (0.0, 0.0)
        self._last: tuple[float, float, float, float] | None = None   # (v_hat, w_hat, v_hat_dot, w_hat_dot)

    def snapshot(self) -> tuple[tuple[float, float], tuple[float, float, float, float] | None]:
        """The whole state (for a refused step)."""
        return self.estimate, self._last

    def restore(self, state: tuple[tuple[float, float], tuple[float, float, float, float] | None]) -> None:
        """Back to a :meth:`snapshot`."""
        self.estimate, self._last = state

    def relative(self, nu: Sequence[float]) -> tuple[float, float, float, float, float]:
        """nu - (0, v_c, w_c, 0, 0) with the current estimate (nu = [u, v, w, q, r] on the ground)."""
        vc, wc = self.estimate
        return (nu[0], nu[1] - vc, nu[2] - wc, nu[3], nu[4])

    def step(self, dt: float, nu: Sequence[float], fins: Sequence[float]) -> tuple[float, float]:
        """Advance by ``dt`` (s; 0 on the first call) to the sample ``nu`` (ground [u, v, w, q, r]) with the
        fins applied now; returns the new estimate (v_c, w_c)."""
        c = self.config
        v, w = nu[1], nu[2]
        last = self._last
        if last is None or dt <= 0.0:
            v_hat, w_hat = v, w
        else:
            v_hat, w_hat = last[0] + dt * last[2], last[1] + dt * last[3]
            e_v, e_w = v - v_hat, w - w_hat
            gain = dt * c.adaptation_gain
            dz_v, dz_w = dead_zone(e_v, c.dead_zone), dead_zone(e_w, c.dead_zone)
            if dz_v != 0.0 or dz_w != 0.0:
                self.estimate = (self.estimate[0] + gain * dz_v, self.estimate[1] + gain * dz_w)
        f = self.model.drift(self.relative(nu))
        _, gv, gw, _, _ = self.model.input_gains
        u2 = nu[0] * nu[0]
        bv, bw = self._bv, self._bw
        tv = u2 * (bv[0] * fins[0] + bv[1] * fins[1] + bv[2] * fins[2] + bv[3] * fins[3])
        tw = u2 * (bw[0] * fins[0] + bw[1] * fins[1] + bw[2] * fins[2] + bw[3] * fins[3])
        k = c.predictor_gain
        self._last = (v_hat, w_hat, f[1] + gv * tv + k * (v - v_hat), f[2] + gw * tw + k * (w - w_hat))
        return self.estimate
