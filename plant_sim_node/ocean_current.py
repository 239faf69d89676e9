"""Ocean current for the 5-DOF plants: Fossen's relative-velocity model (Fossen 2011, section 8.3).

The current is a velocity V_c of the water in the world frame (NED inside the cores; the ``current``
and ``current/truth`` topics carry it in ``map``, ENU), irrotational.  Its body-frame image
nu_c = (R^T V_c, 0, 0) (R = Rz(psi) Ry(theta), roll neglected as in seed 002 eq. (7) and seed 004
eq. (2)) gives the velocity relative to the water nu_r = nu - nu_c, on which the hydrodynamic terms
(added mass, damping, lift, the fins) act; kinematics stay on the ground velocity nu (what ``odom``
and a DVL in bottom lock give).  With Fossen's Property 8.1 (the rigid-body Coriolis term
m (omega x v) does not depend on the linear velocity in the form used, CG at the origin)::

    M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r + g = tau - M_RB [R^T V_c_dot; 0]

so, with nu_dot = nu_r_dot + nu_c_dot and f_r the vehicle's usual accelerations (its dynamics with
every hydrodynamic term) evaluated at nu_r, per linear axis i (inertia M_i = m - X_udot, ...)::

    nu_dot_i = f_r,i + nu_c_dot_i - (m / M_i) (R^T V_c_dot)_i          (:func:`current_transport`)

nu_c_dot is the exact time derivative of R^T(theta, psi) V_c along theta_dot = q, psi_dot =
r / cos(theta) (the 5-DOF kinematics the plants integrate) plus R^T V_c_dot, so nu - nu_c stays the
nu_r the hydrodynamics see, and in a constant current the motion relative to the water is the
current-free motion exactly (a vehicle at rest in the water drifts with it; position = current-free
position + V_c t).  Fossen's form writes nu_c_dot = -omega x v_c + R^T V_c_dot; the two differ only
by the roll the 5-DOF models neglect.

:func:`relative_velocity` maps (eta, nu, V_c) to nu_r, and :func:`relative_motion` gives a plant's
derivative both terms it needs: the one home every 5-DOF plant uses (the XAUV, the seed 004
vehicle; the seed 001 robot built on that model can call it the same way).  :class:`OceanCurrent` is
the current of a scenario: constant, plus a slow sinusoidal variation per axis, plus a first-order
Gauss-Markov term per axis (below), or the last value received on the ``current`` topic (held until the
next one, so V_c_dot = 0 between messages).

Gauss-Markov term ([F] section 8.3: a first-order Gauss-Markov process for the current speed): per NED
axis i, samples g_i,k at t_k = k h (h = ``current.gauss_markov.step``) with g_i,0 = 0 and

    g_i,k+1 = a g_i,k + sigma_i sqrt(1 - a^2) w_i,k,   a = exp(-h / T)

(T = ``current.gauss_markov.time_constant``, sigma_i the stationary standard deviation, w_i,k standard
normal), the exact discretisation of T g_dot = -g + sigma sqrt(2 T) white noise; V_c(t) interpolates the
samples linearly, so it is continuous and V_c_dot is the slope of the segment.  The w_i,k come from
``random.Random(current.gauss_markov.seed)`` by the Box-Muller transform of its ``random()`` stream (the
part of the module Python keeps the same across versions), drawn in sample order, so a run gives the same
current on every machine and in every run mode.

Depth profile: V_c(t, z) = f(z) V(t), f piecewise linear in the depth z (NED down) through the points
(``current.profile.depths``, ``current.profile.factors``), constant beyond the first and the last (none: f = 1,
the uniform current, float for float).  The vehicle sees the current where it is, so the V_c_dot of the model is
the rate along its path, f(z) V_dot(t) + f'(z) z_dot V(t) (:meth:`OceanCurrent.acceleration_at`); the shear's
vorticity is left out (the relative-velocity model takes an irrotational current), so keep f' small against
the vehicle's length.  :func:`current_at` gives (V_c, V_c_dot) at a 5-DOF state (z_dot = -sin(theta) u +
cos(theta) w, roll neglected as above).
No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters, vector_parameter
from plant_sim_node.noise import SeededNormals

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = [
    "CURRENT_PARAMETERS", "WATER_TRACK_PARAMETER", "GaussMarkov", "OceanCurrent", "OceanCurrentConfig", "body_current",
    "body_current_rate", "current_at", "current_transport", "relative_motion", "relative_velocity",
]

Vector3 = tuple[float, float, float]

CURRENT_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("current.velocity", [0.0, 0.0, 0.0],
                  "ocean current V_c in the world frame, NED (m/s): constant part"),
    ParameterSpec("current.variation_amplitude", [0.0, 0.0, 0.0],
                  "slow variation of V_c: amplitude per NED axis (m/s) of a_i sin(w t + phi_i)"),
    ParameterSpec("current.variation_frequency", 0.0, "slow variation of V_c: angular frequency w (rad/s)", 0.0, 10.0),
    ParameterSpec("current.variation_phase", [0.0, 0.0, 0.0], "slow variation of V_c: phase phi_i per NED axis (rad)"),
    ParameterSpec("current.gauss_markov.sigma", [0.0, 0.0, 0.0],
                  "Gauss-Markov term of V_c: stationary standard deviation per NED axis (m/s); 0 = none"),
    ParameterSpec("current.gauss_markov.time_constant", 60.0, "Gauss-Markov term of V_c: correlation time T (s)",
                  1e-3, 1e7),
    ParameterSpec("current.gauss_markov.step", 1.0, "Gauss-Markov term of V_c: sample spacing h (s), linear "
                  "between samples", 1e-3, 1e5),
    ParameterSpec("current.gauss_markov.seed", 0, "Gauss-Markov term of V_c: seed of its noise", 0, 2**31 - 1),
    ParameterSpec("current.profile.depths", [], "depth profile: depths z (m, NED down, increasing) of the factors; "
                  "empty = a uniform current"),
    ParameterSpec("current.profile.factors", [], "depth profile: f(z) at those depths (V_c = f(z) V(t), linear "
                  "between, constant beyond)"),
    ParameterSpec("current.from_topic", False,
                  "plant node: take V_c from the 'current' topic (TwistStamped, linear in map ENU), "
                  "held between messages"),
)

#: A plant's switch for ``dvl/water_track``: the body velocity through the water nu_r = nu - R^T V_c (linear part),
#: as a DVL's water-track mode measures it (noise-free, always in lock).
WATER_TRACK_PARAMETER = ParameterSpec(
    "water_track", False,
    "publish dvl/water_track: the body velocity through the water (u_r, v_r, w_r), as a DVL's water track "
    "measures it (noise-free, always in lock)")


def body_current(eta: Sequence[float], current_ned: Sequence[float]) -> Vector3:
    """v_c = R^T(theta, psi) V_c: the current in the body frame (FRD), roll neglected."""
    ct, st, cp, sp = math.cos(eta[3]), math.sin(eta[3]), math.cos(eta[4]), math.sin(eta[4])
    a, b, c = current_ned[0], current_ned[1], current_ned[2]
    return (cp * ct * a + sp * ct * b - st * c, -sp * a + cp * b, cp * st * a + sp * st * b + ct * c)


def body_current_rate(eta: Sequence[float], nu: Sequence[float], current_ned: Sequence[float],
                      current_rate_ned: Sequence[float]) -> Vector3:
    """d/dt R^T V_c along theta_dot = q, psi_dot = r / cos(theta), plus R^T V_c_dot."""
    ct, st, cp, sp = math.cos(eta[3]), math.sin(eta[3]), math.cos(eta[4]), math.sin(eta[4])
    td, pd = nu[3], nu[4] / ct
    a, b, c = current_ned[0], current_ned[1], current_ned[2]
    da, db, dc = body_current(eta, current_rate_ned)
    return (
        td * (-cp * st * a - sp * st * b - ct * c) + pd * (-sp * ct * a + cp * ct * b) + da,
        pd * (-cp * a - sp * b) + db,
        td * (cp * ct * a + sp * ct * b - st * c) + pd * (-sp * st * a + cp * st * b) + dc,
    )


def relative_velocity(eta: Sequence[float], nu: Sequence[float], current_ned: Sequence[float]) -> tuple[float, ...]:
    """nu_r = nu - (R^T V_c, 0, 0): the 5-DOF velocity [u, v, w, q, r] relative to the water."""
    uc, vc, wc = body_current(eta, current_ned)
    return (nu[0] - uc, nu[1] - vc, nu[2] - wc, nu[3], nu[4])


def current_transport(current_body_rate: Sequence[float], current_accel_body: Sequence[float], mass: float,
                      inertias: Sequence[float]) -> Vector3:
    """nu_dot - f(nu_r) on the linear axes: nu_c_dot - (m / M_i) R^T V_c_dot (module docstring)."""
    return tuple(current_body_rate[i] - mass / inertias[i] * current_accel_body[i] for i in range(3))  # type: ignore[return-value]


@dataclass(frozen=True)
class OceanCurrentConfig:
    """Validated current parameters (NED)."""

    velocity: Vector3
    variation_amplitude: Vector3
    variation_frequency: float
    variation_phase: Vector3
    from_topic: bool
    gauss_markov_sigma: Vector3 = (0.0, 0.0, 0.0)
    gauss_markov_time_constant: float = 60.0
    gauss_markov_step: float = 1.0
    gauss_markov_seed: int = 0
    profile_depths: tuple[float, ...] = ()
    profile_factors: tuple[float, ...] = ()

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> OceanCurrentConfig:
        """Build from a flat parameter mapping (the plant section); ParameterError names the rule."""
        p = resolve_parameters(CURRENT_PARAMETERS, given)
        axes = ("north", "east", "down")
        cfg = cls(
            velocity=vector_parameter(p, "current.velocity", axes, broadcast=False),
            variation_amplitude=vector_parameter(p, "current.variation_amplitude", axes, broadcast=False),
            variation_frequency=p["current.variation_frequency"],
            variation_phase=vector_parameter(p, "current.variation_phase", axes, broadcast=False),
            from_topic=p["current.from_topic"],
            gauss_markov_sigma=vector_parameter(p, "current.gauss_markov.sigma", axes, broadcast=False),
            gauss_markov_time_constant=p["current.gauss_markov.time_constant"],
            gauss_markov_step=p["current.gauss_markov.step"],
            gauss_markov_seed=p["current.gauss_markov.seed"],
            profile_depths=tuple(float(v) for v in p["current.profile.depths"]),
            profile_factors=tuple(float(v) for v in p["current.profile.factors"]),
        )
        for name, values in (("current.velocity", cfg.velocity),
                             ("current.variation_amplitude", cfg.variation_amplitude),
                             ("current.variation_phase", cfg.variation_phase),
                             ("current.gauss_markov.sigma", cfg.gauss_markov_sigma)):
            if not all(math.isfinite(v) for v in values):
                msg = f"parameter '{name}' = {list(values)} must be finite"
                raise ParameterError(msg)
        depths, factors = cfg.profile_depths, cfg.profile_factors
        if len(depths) != len(factors) or len(depths) == 1 or not all(map(math.isfinite, (*depths, *factors))) \
                or any(b <= a for a, b in zip(depths, depths[1:])):
            msg = (f"parameters 'current.profile.depths' = {list(depths)}, 'current.profile.factors' = "
                   f"{list(factors)} break the rule: none, or two or more finite points of increasing depth, one "
                   "factor each")
            raise ParameterError(msg)
        if any(v < 0.0 for v in cfg.gauss_markov_sigma):
            msg = f"parameter 'current.gauss_markov.sigma' = {list(cfg.gauss_markov_sigma)} breaks the rule sigma >= 0"
            raise ParameterError(msg)
        return cfg


class GaussMarkov:
    """The Gauss-Markov term of V_c (module docstring): samples made on demand, in order, and kept."""

    def __init__(self, sigma: Vector3, time_constant: float, step: float, seed: int) -> None:
        self.step = step
        self._a = math.exp(-step / time_constant)
        self._scale = tuple(s * math.sqrt(1.0 - self._a * self._a) for s in sigma)
        self._noise = SeededNormals(seed)
        self._samples: list[Vector3] = [(0.0, 0.0, 0.0)]

    def _sample(self, k: int) -> Vector3:
        samples = self._samples
        while len(samples) <= k:
            g = samples[-1]
            a, s = self._a, self._scale
            normal = self._noise.normal
            samples.append((a * g[0] + s[0] * normal(), a * g[1] + s[1] * normal(), a * g[2] + s[2] * normal()))
        return samples[k]

    def segment(self, t: float) -> tuple[Vector3, Vector3]:
        """(value, slope) of the linear interpolation at t (s, clamped at 0)."""
        x = max(t, 0.0) / self.step
        k = int(x)
        g0, g1 = self._sample(k), self._sample(k + 1)
        f = x - k
        h = self.step
        return ((g0[0] + f * (g1[0] - g0[0]), g0[1] + f * (g1[1] - g0[1]), g0[2] + f * (g1[2] - g0[2])),
                ((g1[0] - g0[0]) / h, (g1[1] - g0[1]) / h, (g1[2] - g0[2]) / h))


class OceanCurrent:
    """V_c(t) = velocity + amplitude sin(w t + phase) + the Gauss-Markov term (NED), or the last topic value
    once one arrived."""

    def __init__(self, config: OceanCurrentConfig) -> None:
        self.config = config
        self._received: Vector3 | None = None
        self._gauss_markov = (GaussMarkov(config.gauss_markov_sigma, config.gauss_markov_time_constant,
                                          config.gauss_markov_step, config.gauss_markov_seed)
                              if any(v > 0.0 for v in config.gauss_markov_sigma) else None)
        self._active = self._gauss_markov is not None or any(
            v != 0.0 for v in (*config.velocity, *config.variation_amplitude))

    @property
    def steady(self) -> bool:
        """True when V_c cannot change within a control period: no sinusoidal and no Gauss-Markov term, no depth
        profile (a received topic value is held)."""
        c = self.config
        return not c.profile_depths and (self._received is not None or (self._gauss_markov is None and (
            c.variation_frequency == 0.0 or not any(c.variation_amplitude))))

    def profile(self, depth: float) -> tuple[float, float]:
        """(f(z), f'(z)) of the depth profile at ``depth`` (module docstring); (1, 0) without one."""
        depths, factors = self.config.profile_depths, self.config.profile_factors
        if not depths:
            return 1.0, 0.0
        if depth <= depths[0]:
            return factors[0], 0.0
        if depth >= depths[-1]:
            return factors[-1], 0.0
        k = 0
        while depth > depths[k + 1]:
            k += 1
        slope = (factors[k + 1] - factors[k]) / (depths[k + 1] - depths[k])
        return factors[k] + slope * (depth - depths[k]), slope

    def velocity_at(self, t: float, depth: float) -> Vector3:
        """V_c at time t (s) and ``depth`` (m, NED down): f(z) V(t); exactly :meth:`velocity` without a profile."""
        v = self.velocity(t)
        if not self.config.profile_depths:
            return v
        f = self.profile(depth)[0]
        return (f * v[0], f * v[1], f * v[2])

    def acceleration_at(self, t: float, depth: float, depth_rate: float) -> Vector3:
        """The rate of V_c along a path at ``depth`` moving down at ``depth_rate`` (m/s): f V_dot + f' z_dot V;
        exactly :meth:`acceleration` without a profile."""
        a = self.acceleration(t)
        if not self.config.profile_depths:
            return a
        f, slope = self.profile(depth)
        v = self.velocity(t)
        g = slope * depth_rate
        return (f * a[0] + g * v[0], f * a[1] + g * v[1], f * a[2] + g * v[2])

    @property
    def active(self) -> bool:
        """False when every term of V_c is zero: the plant then runs its current-free model, float for float.

        Decided when the terms change (here and in :meth:`set_velocity`): a plant asks at every RK4 stage."""
        return self._active

    def set_velocity(self, current_ned: Sequence[float]) -> None:
        """Hold a received current (NED, m/s) from now on; MessageRejected (unchanged) if not 3 finite values."""
        v = finite_vector("current velocity", current_ned, 3)
        self._received = (float(v[0]), float(v[1]), float(v[2]))
        self._active = any(x != 0.0 for x in self._received)

    def velocity(self, t: float) -> Vector3:
        """V_c at time t (s), NED."""
        if self._received is not None:
            return self._received
        c = self.config
        w = c.variation_frequency
        base = tuple(v + a * math.sin(w * t + ph) for v, a, ph in zip(c.velocity, c.variation_amplitude,
                                                                    c.variation_phase))
        if self._gauss_markov is None:
            return base  # type: ignore[return-value]
        g = self._gauss_markov.segment(t)[0]
        return (base[0] + g[0], base[1] + g[1], base[2] + g[2])

    def acceleration(self, t: float) -> Vector3:
        """V_c_dot at time t (s), NED (zero for a held topic value)."""
        if self._received is not None:
            return (0.0, 0.0, 0.0)
        c = self.config
        w = c.variation_frequency
        base = tuple(a * w * math.cos(w * t + ph) for a, ph in zip(c.variation_amplitude, c.variation_phase))
        if self._gauss_markov is None:
            return base  # type: ignore[return-value]
        g = self._gauss_markov.segment(t)[1]
        return (base[0] + g[0], base[1] + g[1], base[2] + g[2])


def current_at(current: OceanCurrent, t: float, eta: Sequence[float], nu: Sequence[float]) -> tuple[Vector3, Vector3]:
    """(V_c, V_c_dot) at time t where a 5-DOF vehicle (eta = x y z theta psi, nu = u v w q r) is: the depth
    rate z_dot = -sin(theta) u + cos(theta) w (roll neglected) for a depth profile (module docstring)."""
    if not current.config.profile_depths:
        return current.velocity(t), current.acceleration(t)
    depth_rate = -math.sin(eta[3]) * nu[0] + math.cos(eta[3]) * nu[2]
    return current.velocity_at(t, eta[2]), current.acceleration_at(t, eta[2], depth_rate)


def relative_motion(current: OceanCurrent, t: float, eta: Sequence[float], nu: Sequence[float], mass: float,
                    inertias: Sequence[float]) -> tuple[tuple[float, ...], Vector3]:
    """(nu_r, linear nu_dot - f(nu_r)) at time t: what a 5-DOF plant's derivative needs in ``current``.

    A plant evaluates its hydrodynamics (C, D, added mass, lift) at nu_r and adds the second term to
    its linear accelerations; ``mass`` is the rigid-body mass, ``inertias`` the added-mass-inclusive
    (m - X_udot, m - Y_vdot, m - Z_wdot, ...)."""
    v_c, v_c_dot = current_at(current, t, eta, nu)
    extra = current_transport(body_current_rate(eta, nu, v_c, v_c_dot), body_current(eta, v_c_dot), mass, inertias)
    return relative_velocity(eta, nu, v_c), extra
