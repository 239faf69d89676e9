"""Navigation EKF of an underwater vehicle: strapdown IMU propagation, AHRS / DVL / depth / USBL updates.

Conventions (docs/CONVENTIONS.md): world NED, body FRD, zyx Euler angles (roll phi, pitch theta, yaw psi),
quaternions (w, x, y, z) rotating body vectors into NED, stamps in integer nanoseconds, gravity g_ned =
(0, 0, g).  The ROS layer converts the output to ENU/FLU.  No rclpy here.

State (15, :data:`STATE_NAMES`)::

    x = [p (NED, m), Theta = (phi, theta, psi) (rad), v (body FRD over ground, m/s), b_g (rad/s), b_a (m/s^2)]

Process model, driven by each IMU sample (omega_m, f_m) (measured rate and specific force, FRD)::

    omega = omega_m - b_g
    Theta_dot = T(phi, theta) omega                         (Fossen 2011, eq. 2.28)
    v_dot     = (f_m - b_a) - omega x v + R(Theta)^T g_ned  (f = R^T (a_ned - g_ned))
    p_dot     = R(Theta) v                                  (R = Rz(psi) Ry(theta) Rx(phi))
    b_g_dot = w_bg,  b_a_dot = w_ba                          (random walks)

The sample at t_k is held over (t_k-1, t_k] and one forward-Euler step x_k = x_k-1 + dt f(x_k-1, u_k) is
taken (an interval longer than :data:`MAX_STEP_S` in equal sub-steps); the covariance with the analytic
Jacobians A = df/dx and G = df/dn (noise n = [n_g, n_a, w_bg, w_ba]; the unit test checks them against
finite differences)::

    F = I + A dt,   P <- F P F^T + G Qc G^T dt,   Qc = diag(s_g^2 I, s_a^2 I, s_bg^2 I, s_ba^2 I)

The first IMU sample of a filter without a time only sets its time (there is no interval to integrate).

Euler angles: the state is singular at pitch +-90 deg (T has 1/cos(theta)); the vehicles here never go
there.  A state (initial, propagated or updated) or an AHRS measurement with |theta| within
:data:`PITCH_MARGIN` (1e-3 rad) of pi/2 is refused (ParameterError for the initial state, MessageRejected
otherwise, the state untouched).  Roll and yaw are kept in [-pi, pi).

Measurement updates (H selects state entries; Joseph form P = (I-KH) P (I-KH)^T + K R K^T, symmetrised)::

    orientation  z = Theta(q) (AHRS),  y = ssa(z - Theta)  R = diag(s_rp^2, s_rp^2, s_yaw^2)
    dvl          z = v (FRD),          y = z - v           R = diag(sigma^2)
    depth        z = p_z,              y = z - p_z         R = sigma^2 (pressure converted by the integrator)
    position     z = p (NED, USBL),    y = z - p           R = diag(variances) or a full 3x3 covariance

Gate: a measurement with y^T S^-1 y > chi2_m^-1(``estimator.gate_probability``) (m its dimension, S = H P H^T
+ R; 0.999 by default, 0 disables) is refused with MessageRejected, counted in
:attr:`NavigationEKF.gate_rejections` per kind, the state untouched.

Time: IMU stamps must increase strictly.  The filter's time is that of its last IMU sample.  A measurement
stamped at or after it is applied at the filter's time (before the IMU reaches its stamp: the error is at
most one IMU interval of motion).  A measurement stamped before it (a late USBL fix; any kind is handled
the same way) is applied at the state of its time and the later history replayed: the filter keeps the
events of the last ``estimator.max_delay_s`` (IMU samples with their inputs, accepted measurements, each
with the state and covariance before it); the late one is inserted after every stored event stamped at
or before its stamp, and the events after it are applied again in order, so the result equals what the
same measurement given on time would have given.  Replayed measurements keep their gate decision (no
second gate: a late fix never retroactively drops data).  A measurement older than the history (more than
``max_delay_s`` before the filter's time, or before its start) is refused with MessageRejected.

Noise defaults: the EuRoC MAV dataset's ``imu0/sensor.yaml`` (Burri et al., IJRR 2016; the VI-Sensor's
ADIS16448, a tactical-grade MEMS IMU), in Kalibr's continuous-time units: gyro noise density 1.6968e-4
rad/s/sqrt(Hz), gyro bias random walk 1.9393e-5 rad/s^2/sqrt(Hz), accelerometer noise density 2.0e-3
m/s^2/sqrt(Hz), accelerometer bias random walk 3.0e-3 m/s^3/sqrt(Hz) (the walks are generous there, a
conservative choice).  A sample of a white noise of density s at interval dt has the variance s^2 / dt (the
twist covariance's angular block uses it): an IMU driver's per-sample sigma is s / sqrt(dt).

Why an own implementation: robot_localization is C++ (a node, not a library; not on PyPI) and filterpy is
unmaintained and would add a dependency for what is ~300 lines of numpy here, with this project's input
checks, stamps and late-fix handling.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from marine_msgs_py.component import require_finite_state
from marine_msgs_py.errors import MarineError, MessageRejected, ParameterError
from marine_msgs_py.frames import euler_from_quaternion, quaternion_from_euler
from marine_msgs_py.mathutils import finite_scalar, finite_vector, ssa, stamp_ns_of
from marine_msgs_py.parameters import ParameterSpec, check_entries, resolve_parameters, vector_parameter

__all__ = [
    "ESTIMATOR_PARAMETERS", "MAX_STEP_S", "MEASUREMENT_KINDS", "PITCH_MARGIN", "STATE_NAMES", "NavigationEKF",
    "NavigationEKFConfig", "NavigationEstimate", "chi2_quantile", "process_jacobians", "state_derivative",
]

FloatArray = npt.NDArray[np.float64]
Vector3 = tuple[float, float, float]

#: The 15 state entries in order (keys of :meth:`NavigationEKF.nees`).
STATE_NAMES = ("x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w",
               "gyro_bias_x", "gyro_bias_y", "gyro_bias_z", "accel_bias_x", "accel_bias_y", "accel_bias_z")
#: The measurement kinds (keys of :attr:`NavigationEKF.gate_rejections`).
MEASUREMENT_KINDS = ("orientation", "dvl", "depth", "position")
#: Closest approach of |pitch| to pi/2 (rad) a state or an AHRS measurement may have.
PITCH_MARGIN = 1e-3
#: Longest single Euler step (s); a longer IMU interval is integrated in equal sub-steps, the sample held.
MAX_STEP_S = 0.05

_ANGLES = (3, 4, 5)
_INDEX = {name: i for i, name in enumerate(STATE_NAMES)}
_SELECT = {"orientation": slice(3, 6), "dvl": slice(6, 9), "depth": slice(2, 3), "position": slice(0, 3)}
_EYE15 = np.eye(15)
_EYE15_FLAT = _EYE15.ravel().copy()
_TWO_PI = 2.0 * math.pi

# Defaults (module docstring for the sources).
_GYRO_NOISE = 1.6968e-4
_GYRO_WALK = 1.9393e-5
_ACCEL_NOISE = 2.0e-3
_ACCEL_WALK = 3.0e-3

ESTIMATOR_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("estimator.initial_state", [0.0] * 9,
                  "initial [x y z (NED, m) roll pitch yaw (rad) u v w (FRD, m/s)]; biases start at 0"),
    ParameterSpec("estimator.initial_position_std", [1.0, 1.0, 1.0], "initial std of the position (m), per NED axis"),
    ParameterSpec("estimator.initial_attitude_std", [0.05, 0.05, 0.2],
                  "initial std of roll, pitch, yaw (rad)"),
    ParameterSpec("estimator.initial_velocity_std", [0.1, 0.1, 0.1], "initial std of the body velocity (m/s)"),
    ParameterSpec("estimator.initial_gyro_bias_std", 1e-3, "initial std of each gyro bias (rad/s)", 1e-12, 1.0),
    ParameterSpec("estimator.initial_accel_bias_std", 0.05, "initial std of each accelerometer bias (m/s^2)",
                  1e-12, 10.0),
    ParameterSpec("estimator.gyro_noise_density", _GYRO_NOISE,
                  "gyro white noise density (rad/s/sqrt(Hz)); EuRoC ADIS16448 (tactical MEMS)", 1e-12, 1.0),
    ParameterSpec("estimator.accel_noise_density", _ACCEL_NOISE,
                  "accelerometer white noise density (m/s^2/sqrt(Hz)); EuRoC ADIS16448", 1e-12, 10.0),
    ParameterSpec("estimator.gyro_bias_walk", _GYRO_WALK,
                  "gyro bias random walk (rad/s^2/sqrt(Hz)); EuRoC ADIS16448; 0 = constant bias", 0.0, 1.0),
    ParameterSpec("estimator.accel_bias_walk", _ACCEL_WALK,
                  "accelerometer bias random walk (m/s^3/sqrt(Hz)); EuRoC ADIS16448; 0 = constant bias", 0.0, 10.0),
    ParameterSpec("estimator.gate_probability", 0.999,
                  "chi-square innovation gate: probability of the quantile (per measurement dimension); 0 = no gate",
                  0.0, 1.0 - 1e-12),
    ParameterSpec("estimator.max_delay_s", 3.0,
                  "longest delay (s) of a late measurement (USBL fix) before the filter's time: history length",
                  0.0, 60.0),
    ParameterSpec("estimator.gravity", 9.81, "gravity g along +z NED (m/s^2)", 0.1, 100.0),
)


# --- chi-square quantile (the gate), without scipy ---

def _gamma_p(a: float, x: float) -> float:
    """Regularised lower incomplete gamma P(a, x): series for x < a + 1, Lentz's continued fraction else."""
    if x <= 0.0:
        return 0.0
    log_front = -x + a * math.log(x) - math.lgamma(a)
    if x < a + 1.0:
        ap, term = a, 1.0 / a
        total = term
        for _ in range(10000):
            ap += 1.0
            term *= x / ap
            total += term
            if abs(term) < abs(total) * 1e-16:
                break
        return total * math.exp(log_front)
    tiny = 1e-300
    b = x + 1.0 - a
    c, d = 1.0 / tiny, 1.0 / b
    h = d
    for i in range(1, 10000):
        an = -i * (i - a)
        b += 2.0
        d = an * d + b
        d = tiny if abs(d) < tiny else d
        c = b + an / c
        c = tiny if abs(c) < tiny else c
        d = 1.0 / d
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < 1e-16:
            break
    return 1.0 - math.exp(log_front) * h


def chi2_quantile(probability: float, dof: int) -> float:
    """x with P(chi^2_dof <= x) = probability, 0 < probability < 1: bisection on P(dof/2, x/2)."""
    if not 0.0 < probability < 1.0 or dof < 1:
        msg = f"chi2_quantile needs 0 < probability < 1 and dof >= 1, got {probability}, {dof}"
        raise ValueError(msg)
    a = 0.5 * dof
    lo, hi = 0.0, max(1.0, float(dof))
    while _gamma_p(a, 0.5 * hi) < probability:
        lo, hi = hi, 2.0 * hi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _gamma_p(a, 0.5 * mid) < probability:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-13 * hi:
            break
    return 0.5 * (lo + hi)


# --- configuration ---

def _check_pitch(name: str, pitch: float) -> None:
    if not abs(pitch) < 0.5 * math.pi - PITCH_MARGIN:
        msg = (f"parameter '{name}' = {pitch} breaks the rule |pitch| < pi/2 - {PITCH_MARGIN} "
               "(Euler angles are singular at +-90 deg)")
        raise ParameterError(msg)


@dataclass(frozen=True)
class NavigationEKFConfig:
    """Validated estimator parameters (:data:`ESTIMATOR_PARAMETERS`; module docstring for the defaults)."""

    initial_state: tuple[float, ...] = (0.0,) * 9
    initial_position_std: Vector3 = (1.0, 1.0, 1.0)
    initial_attitude_std: Vector3 = (0.05, 0.05, 0.2)
    initial_velocity_std: Vector3 = (0.1, 0.1, 0.1)
    initial_gyro_bias_std: float = 1e-3
    initial_accel_bias_std: float = 0.05
    gyro_noise_density: float = _GYRO_NOISE
    accel_noise_density: float = _ACCEL_NOISE
    gyro_bias_walk: float = _GYRO_WALK
    accel_bias_walk: float = _ACCEL_WALK
    gate_probability: float = 0.999
    max_delay_s: float = 3.0
    gravity: float = 9.81

    def __post_init__(self) -> None:
        """Every rule, however the config is built: sizes, finiteness, std > 0, noises, gate, pitch."""
        check_entries("estimator.initial_state", self.initial_state,
                      ("x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w"), "finite")
        _check_pitch("estimator.initial_state[pitch]", self.initial_state[4])
        for name, values in (("estimator.initial_position_std", self.initial_position_std),
                             ("estimator.initial_attitude_std", self.initial_attitude_std),
                             ("estimator.initial_velocity_std", self.initial_velocity_std)):
            check_entries(name, values, 3, "> 0")
            check_entries(name, values, 3, "finite")
        for name, value, positive in (
                ("estimator.initial_gyro_bias_std", self.initial_gyro_bias_std, True),
                ("estimator.initial_accel_bias_std", self.initial_accel_bias_std, True),
                ("estimator.gyro_noise_density", self.gyro_noise_density, True),
                ("estimator.accel_noise_density", self.accel_noise_density, True),
                ("estimator.gyro_bias_walk", self.gyro_bias_walk, False),
                ("estimator.accel_bias_walk", self.accel_bias_walk, False),
                ("estimator.max_delay_s", self.max_delay_s, False),
                ("estimator.gravity", self.gravity, True)):
            rule = "> 0" if positive else ">= 0"
            if not math.isfinite(value) or not (value > 0.0 if positive else value >= 0.0):
                msg = f"parameter '{name}' = {value} breaks the rule {name} {rule} (finite)"
                raise ParameterError(msg)
        if not 0.0 <= self.gate_probability < 1.0:
            msg = (f"parameter 'estimator.gate_probability' = {self.gate_probability} breaks the rule "
                   "0 <= estimator.gate_probability < 1 (0: no gate)")
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> NavigationEKFConfig:
        """Build from a flat parameter mapping; ParameterError names the parameter and the rule."""
        p = resolve_parameters(ESTIMATOR_PARAMETERS, given)
        return cls(
            initial_state=vector_parameter(p, "estimator.initial_state",
                                           ("x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w"), broadcast=False),
            initial_position_std=vector_parameter(p, "estimator.initial_position_std", ("x", "y", "z"), rule="> 0"),
            initial_attitude_std=vector_parameter(p, "estimator.initial_attitude_std", ("roll", "pitch", "yaw"),
                                                  rule="> 0"),
            initial_velocity_std=vector_parameter(p, "estimator.initial_velocity_std", ("u", "v", "w"), rule="> 0"),
            initial_gyro_bias_std=p["estimator.initial_gyro_bias_std"],
            initial_accel_bias_std=p["estimator.initial_accel_bias_std"],
            gyro_noise_density=p["estimator.gyro_noise_density"],
            accel_noise_density=p["estimator.accel_noise_density"],
            gyro_bias_walk=p["estimator.gyro_bias_walk"],
            accel_bias_walk=p["estimator.accel_bias_walk"],
            gate_probability=p["estimator.gate_probability"],
            max_delay_s=p["estimator.max_delay_s"],
            gravity=p["estimator.gravity"],
        )

    def initial_covariance(self) -> FloatArray:
        """P0 = diag(std^2) of the initial standard deviations (15 x 15)."""
        std = (*self.initial_position_std, *self.initial_attitude_std, *self.initial_velocity_std,
               *(self.initial_gyro_bias_std,) * 3, *(self.initial_accel_bias_std,) * 3)
        return np.diag(np.square(np.array(std, dtype=np.float64)))

    def noise_psd(self) -> FloatArray:
        """diag(Qc): the 12 continuous-time noise densities squared [n_g, n_a, w_bg, w_ba]."""
        return np.repeat(np.square(np.array([self.gyro_noise_density, self.accel_noise_density,
                                             self.gyro_bias_walk, self.accel_bias_walk], dtype=np.float64)), 3)


# --- process model ---

# Positions (row, col) of the state-dependent entries of A, in the order :func:`_model` lists their values.
_A_POSITIONS = (
    [(i, 3) for i in range(3)] + [(i, 4) for i in range(3)] + [(0, 5), (1, 5)]          # d(R v)/dTheta
    + [(i, 6 + j) for i in range(3) for j in range(3)]                                    # R
    + [(3, 3), (4, 3), (5, 3), (3, 4), (5, 4)]                                           # d(T omega)/dTheta
    + [(3 + i, 9 + j) for i in range(3) for j in range(3)]                                # -T
    + [(7, 3), (8, 3), (6, 4), (7, 4), (8, 4)]                                           # d(R^T g)/dTheta
    + [(6, 7), (6, 8), (7, 6), (7, 8), (8, 6), (8, 7)]                                   # -[omega]x
    + [(6, 10), (6, 11), (7, 9), (7, 11), (8, 9), (8, 10)]                               # -[v]x
    + [(6, 12), (7, 13), (8, 14)]                                                        # -I
)
_A_FLAT = np.array([15 * r + c for r, c in _A_POSITIONS])


def _model(xs: list[float], om: list[float], fm: list[float], g: float) -> tuple[list[float], list[float],
                                                                                  list[float]]:
    """(f(x, u) (15), the values of A at :data:`_A_POSITIONS`, M = [T; [v]x] (6 x 3, row-major)): the one
    home of the model's formulas (module docstring).  Plain floats: 15 x 15 numpy building is slower."""
    phi, theta, psi = xs[3], xs[4], xs[5]
    u, v, w = xs[6], xs[7], xs[8]
    p, q, r = om[0] - xs[9], om[1] - xs[10], om[2] - xs[11]
    ax, ay, az = fm[0] - xs[12], fm[1] - xs[13], fm[2] - xs[14]
    cf, sf, ct, st = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    tt, sec = st / ct, 1.0 / ct
    # R = Rz(psi) Ry(theta) Rx(phi) (Fossen's Rzyx), body FRD -> NED
    r00, r01, r02 = cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st
    r10, r11, r12 = sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf
    r20, r21, r22 = -st, ct * sf, ct * cf
    rv0, rv1, rv2 = r00 * u + r01 * v + r02 * w, r10 * u + r11 * v + r12 * w, r20 * u + r21 * v + r22 * w
    # T(phi, theta)
    t01, t02, t11, t12, t21, t22 = sf * tt, cf * tt, cf, -sf, sf * sec, cf * sec
    a1, a2 = cf * q - sf * r, sf * q + cf * r
    xdot = [rv0, rv1, rv2, p + t01 * q + t02 * r, t11 * q + t12 * r, t21 * q + t22 * r,
            ax - (q * w - r * v) + g * r20, ay - (r * u - p * w) + g * r21, az - (p * v - q * u) + g * r22,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    # d(R v)/dphi = R (e1 x v); d(R v)/dtheta = Rz (e2 x Ry Rx v); d(R v)/dpsi = e3 x R v
    xv2 = sf * v + cf * w                                    # Rx v = (u, cf v - sf w, xv2)
    ex, ez = -st * u + ct * xv2, -(ct * u + st * xv2)       # e2 x Ry Rx v = (ex, 0, ez)
    values = [-r01 * w + r02 * v, -r11 * w + r12 * v, -r21 * w + r22 * v,
              cp * ex, sp * ex, ez, -rv1, rv0,
              r00, r01, r02, r10, r11, r12, r20, r21, r22,
              tt * a1, -a2, a1 * sec, a2 * sec * sec, a2 * st * sec * sec,
              -1.0, -t01, -t02, 0.0, -t11, -t12, 0.0, -t21, -t22,
              g * ct * cf, -g * ct * sf, -g * ct, -g * st * sf, -g * st * cf,
              r, -q, -r, p, q, -p,
              w, -v, -w, u, v, -u,
              -1.0, -1.0, -1.0]
    m = [1.0, t01, t02, 0.0, t11, t12, 0.0, t21, t22,       # d(Theta_dot)/dn_g = T
         0.0, -w, v, w, 0.0, -u, -v, u, 0.0]                  # d(v_dot)/dn_g = [v]x
    return xdot, values, m


def state_derivative(x: Sequence[float] | FloatArray, omega_m: Sequence[float] | FloatArray,
                     f_m: Sequence[float] | FloatArray, gravity: float) -> FloatArray:
    """f(x, u) of the process model (module docstring): [R v, T omega, f - omega x v + R^T g, 0, 0]."""
    xdot, _, _ = _model([float(a) for a in x], [float(a) for a in omega_m], [float(a) for a in f_m], gravity)
    return np.array(xdot)


def process_jacobians(x: Sequence[float] | FloatArray, omega_m: Sequence[float] | FloatArray,
                      f_m: Sequence[float] | FloatArray, gravity: float) -> tuple[FloatArray, FloatArray]:
    """(A = df/dx (15 x 15), G = df/dn (15 x 12)), analytic, n = [n_g, n_a, w_bg, w_ba] (module docstring)."""
    _, values, m = _model([float(a) for a in x], [float(a) for a in omega_m], [float(a) for a in f_m], gravity)
    a_mat = np.zeros(225)
    a_mat[_A_FLAT] = values
    g_mat = np.zeros((15, 12))
    g_mat[3:9, 0:3] = np.array(m).reshape(6, 3)
    g_mat[6:9, 3:6] = np.eye(3)
    g_mat[9:15, 6:12] = np.eye(6)
    return a_mat.reshape(15, 15), g_mat


def _wrap(angle: FloatArray) -> FloatArray:
    """ssa elementwise: [-pi, pi)."""
    return np.asarray((angle + math.pi) % _TWO_PI - math.pi, dtype=np.float64)


# --- output ---

@dataclass(frozen=True)
class NavigationEstimate:
    """The estimate at ``stamp_ns`` (NED / FRD; covariances row-major 6 x 6, 36 floats).

    ``pose_covariance``: position NED and roll, pitch, yaw (the Euler angles, not rotation-vector errors).
    ``twist_covariance``: body velocity FRD and body angular rate FRD; the angular block is the gyro bias
    covariance plus the white noise of one sample, s_g^2 / dt of the last IMU interval; the cross block is
    -P_v,bg."""

    stamp_ns: int
    position: Vector3
    quaternion: tuple[float, float, float, float]
    euler: Vector3
    velocity: Vector3
    angular_rate: Vector3
    gyro_bias: Vector3
    accel_bias: Vector3
    pose_covariance: tuple[float, ...]
    twist_covariance: tuple[float, ...]


class _Event:
    """One stored step of the history: an IMU sample or an accepted measurement, with the state before it."""

    __slots__ = ("data", "kind", "noise", "p_before", "stamp_ns", "t_before", "x_before")

    def __init__(self, kind: str, stamp_ns: int, data: FloatArray, noise: FloatArray, t_before: int,
                 x_before: FloatArray, p_before: FloatArray) -> None:
        self.kind = kind              # "imu" or a MEASUREMENT_KINDS entry
        self.stamp_ns = stamp_ns      # the IMU sample's or the measurement's stamp
        self.data = data              # imu: [omega_m, f_m] (6); measurement: z
        self.noise = noise            # measurement: R; imu: unused (empty)
        self.t_before = t_before      # the filter's time before the event
        self.x_before = x_before      # never changed in place (the filter makes new arrays each step)
        self.p_before = p_before

    def time_after(self) -> int:
        return self.stamp_ns if self.kind == "imu" else self.t_before


class NavigationEKF:
    """The EKF of the module docstring.  Not thread-safe; every method leaves the state untouched when it
    raises."""

    def __init__(self, config: NavigationEKFConfig | None = None, stamp_ns: int | None = None) -> None:
        """A filter at the configured initial state; its time is ``stamp_ns`` (None: the first IMU sample's)."""
        self.config = config if config is not None else NavigationEKFConfig()
        c = self.config
        qc = c.noise_psd()
        self._gyro_psd = float(qc[0])
        self._q_fixed = np.concatenate((np.zeros(6), qc[3:12]))   # diag of G Qc G^T without the gyro noise
        self._gravity = c.gravity
        self._max_delay_ns = round(c.max_delay_s * 1e9)
        p = c.gate_probability
        #: Gate thresholds on the squared Mahalanobis distance, per measurement dimension (inf: no gate).
        self.gate_thresholds: dict[int, float] = {m: (chi2_quantile(p, m) if p > 0.0 else math.inf) for m in (1, 3)}
        #: Measurements refused by the gate, per kind.
        self.gate_rejections: dict[str, int] = dict.fromkeys(MEASUREMENT_KINDS, 0)
        self._omega_m = np.zeros(3)
        self._last_dt = 0.0
        x0 = np.zeros(15)
        x0[0:9] = c.initial_state
        x0[3:6:2] = _wrap(x0[3:6:2])
        self._reset(None if stamp_ns is None else stamp_ns_of(stamp_ns), x0, c.initial_covariance())

    def _reset(self, stamp_ns: int | None, x: FloatArray, cov: FloatArray) -> None:
        self._x = x
        self._P = cov
        self._t_ns = stamp_ns
        self._base_ns = stamp_ns
        self._history: list[_Event] = []

    # --- read-only views ---

    @property
    def stamp_ns(self) -> int | None:
        """The filter's time (its last IMU sample's stamp, or the start); None before any."""
        return self._t_ns

    @property
    def state(self) -> FloatArray:
        """A copy of the 15 state entries (:data:`STATE_NAMES`)."""
        return self._x.copy()

    @property
    def covariance(self) -> FloatArray:
        """A copy of the 15 x 15 covariance."""
        return self._P.copy()

    @property
    def history_length(self) -> int:
        """Events (IMU samples and measurements) kept for late measurements."""
        return len(self._history)

    # --- start ---

    def initialise(self, stamp_ns: int, *, position: Sequence[float] | None = None,
                   q_wxyz: Sequence[float] | None = None, velocity: Sequence[float] | None = None) -> None:
        """Restart at ``stamp_ns`` from the configured initial state, overridden by first measurements (position
        NED, attitude quaternion, body velocity FRD), with the configured initial covariance; biases 0, the
        history cleared (the gate counts kept).  MessageRejected (unchanged) on a bad value."""
        stamp = stamp_ns_of(stamp_ns)
        x = np.zeros(15)
        x[0:9] = self.config.initial_state
        if position is not None:
            x[0:3] = finite_vector("initial position", position, 3)
        if q_wxyz is not None:
            x[3:6] = _euler_of(q_wxyz)
        if velocity is not None:
            x[6:9] = finite_vector("initial velocity", velocity, 3)
        x[3:6:2] = _wrap(x[3:6:2])
        self._omega_m = np.zeros(3)
        self._last_dt = 0.0
        self._reset(stamp, x, self.config.initial_covariance())

    # --- IMU ---

    def predict(self, stamp_ns: int, omega_m: Sequence[float], f_m: Sequence[float]) -> None:
        """The IMU step to ``stamp_ns``: omega_m (rad/s) and f_m (specific force, m/s^2) in FRD, held over the
        interval since the last sample.  MessageRejected (unchanged) on a stamp not after the filter's time, a
        NaN/Inf, a propagated pitch within PITCH_MARGIN of +-90 deg, or a sample so far outside any motion that the
        propagated state or covariance would not be finite (:func:`~marine_msgs_py.component.finite_state`)."""
        stamp = stamp_ns_of(stamp_ns)
        u = np.array(finite_vector("omega_m", omega_m, 3) + finite_vector("f_m", f_m, 3), dtype=np.float64)
        if self._t_ns is None:
            self._t_ns = self._base_ns = stamp
            self._omega_m = u[0:3]
            return
        if stamp <= self._t_ns:
            msg = f"IMU stamp {stamp} ns is not after the filter's time {self._t_ns} ns"
            raise MessageRejected(msg)
        event = _Event("imu", stamp, u, np.empty(0), self._t_ns, self._x, self._P)
        x, cov = self._apply_imu(event, self._x, self._P)
        require_finite_state(f"the propagated state at {stamp} ns", x, cov)
        self._x, self._P = x, cov
        self._history.append(event)
        self._t_ns = stamp
        self._omega_m = u[0:3]
        self._last_dt = (stamp - event.t_before) * 1e-9
        self._prune()

    def _apply_imu(self, event: _Event, x: FloatArray, cov: FloatArray) -> tuple[FloatArray, FloatArray]:
        dt_total = (event.stamp_ns - event.t_before) * 1e-9
        steps = max(1, math.ceil(dt_total / MAX_STEP_S - 1e-9))
        dt = dt_total / steps
        u = event.data.tolist()
        omega_m, f_m = u[0:3], u[3:6]
        for _ in range(steps):
            x, cov = self._step(x, cov, dt, omega_m, f_m)
        return x, cov

    def _step(self, x: FloatArray, cov: FloatArray, dt: float, omega_m: list[float],
              f_m: list[float]) -> tuple[FloatArray, FloatArray]:
        """x <- x + dt f(x, u); P <- F P F^T + G Qc G^T dt, F = I + A dt."""
        xs = x.tolist()
        xdot, values, m = _model(xs, omega_m, f_m, self._gravity)
        nxt = [a + dt * b for a, b in zip(xs, xdot)]
        nxt[3], nxt[5] = ssa(nxt[3]), ssa(nxt[5])
        _refuse_singular(nxt[4], "the propagated state")
        f_flat = _EYE15_FLAT.copy()
        f_flat[_A_FLAT] += dt * np.array(values)
        f_mat = f_flat.reshape(15, 15)
        g_att = np.array(m).reshape(6, 3)
        cov_new = f_mat @ cov @ f_mat.T
        cov_new[3:9, 3:9] += (self._gyro_psd * dt) * (g_att @ g_att.T)
        cov_new.flat[::16] += self._q_fixed * dt
        return np.array(nxt), 0.5 * (cov_new + cov_new.T)

    def _prune(self) -> None:
        """Drop the events no late measurement can reach (those ending before now - max_delay)."""
        assert self._t_ns is not None
        cutoff = self._t_ns - self._max_delay_ns
        history = self._history
        k = 0
        while k < len(history) and history[k].stamp_ns <= cutoff:
            k += 1
        if k:
            self._base_ns = history[k - 1].time_after()
            del history[:k]

    # --- measurements ---

    def update_orientation(self, stamp_ns: int, q_wxyz: Sequence[float], sigma_roll_pitch: float,
                           sigma_yaw: float) -> float:
        """AHRS attitude (w, x, y, z), body FRD -> NED; innovation ssa(Theta(q) - Theta).  Returns the squared
        Mahalanobis distance; MessageRejected (unchanged) on a bad input, a gated or too old measurement."""
        z = _euler_of(q_wxyz)
        s_rp = _positive("sigma_roll_pitch", sigma_roll_pitch)
        s_y = _positive("sigma_yaw", sigma_yaw)
        return self._measure("orientation", stamp_ns, z, np.diag([s_rp * s_rp, s_rp * s_rp, s_y * s_y]))

    def update_dvl(self, stamp_ns: int, v_frd: Sequence[float], sigma: float | Sequence[float]) -> float:
        """Body velocity over ground (FRD, m/s), std ``sigma`` (one for all axes or one per axis)."""
        z = np.array(finite_vector("DVL velocity", v_frd, 3), dtype=np.float64)
        if isinstance(sigma, (int, float)):
            sigmas = [_positive("DVL sigma", sigma)] * 3
        else:
            sigmas = [_positive(f"DVL sigma[{i}]", v) for i, v in enumerate(finite_vector("DVL sigma", sigma, 3))]
        return self._measure("dvl", stamp_ns, z, np.diag([s * s for s in sigmas]))

    def update_depth(self, stamp_ns: int, z: float, sigma: float) -> float:
        """Depth p_z (m, NED down; the integrator converts pressure), std ``sigma`` (m)."""
        value = finite_scalar("depth", z)
        s = _positive("depth sigma", sigma)
        return self._measure("depth", stamp_ns, np.array([value]), np.array([[s * s]]))

    def update_position(self, stamp_ns: int, p_ned: Sequence[float], variances: Sequence[float]) -> float:
        """A position fix (USBL, NED, m) stamped at its measurement time, possibly late (up to max_delay_s):
        ``variances`` the 3 per-axis variances (m^2) or a row-major 3 x 3 covariance (9 values)."""
        z = np.array(finite_vector("position fix", p_ned, 3), dtype=np.float64)
        try:
            n = len(variances)
        except TypeError:
            n = 0
        if n == 9:
            cov = np.array(finite_vector("position fix covariance", variances, 9), dtype=np.float64).reshape(3, 3)
            if not np.array_equal(cov, cov.T) or np.any(np.linalg.eigvalsh(cov) <= 0.0):
                msg = f"position fix covariance {list(variances)} is not symmetric positive definite"
                raise MessageRejected(msg)
        else:
            diag = finite_vector("position fix variances", variances, 3)
            cov = np.diag([_positive(f"position fix variances[{i}]", v) for i, v in enumerate(diag)])
        return self._measure("position", stamp_ns, z, cov)

    def _measure(self, kind: str, stamp_ns: int, z: FloatArray, noise: FloatArray) -> float:
        """Gate and apply one measurement at the state of its time, then replay the later history."""
        stamp = stamp_ns_of(stamp_ns)
        if self._t_ns is None or self._base_ns is None:
            msg = f"{kind} measurement before the filter has a time (no IMU sample, no initialise())"
            raise MessageRejected(msg)
        if stamp < self._t_ns and (self._t_ns - stamp > self._max_delay_ns or stamp < self._base_ns):
            msg = (f"{kind} measurement stamped {stamp} ns is older than the history ({self._t_ns - stamp} ns "
                   f"before the filter's time {self._t_ns} ns; max_delay_s = {self.config.max_delay_s})")
            raise MessageRejected(msg)
        history = self._history
        index = len(history)
        while index > 0 and history[index - 1].stamp_ns > stamp:
            index -= 1
        if index < len(history):
            at = history[index]
            x, cov, t_at = at.x_before, at.p_before, at.t_before
        else:
            x, cov, t_at = self._x, self._P, self._t_ns
        event = _Event(kind, stamp, z, noise, t_at, x, cov)
        x, cov, d2 = self._correct(kind, x, cov, z, noise, gate=True)
        replayed = [event]
        for old in history[index:]:
            again = _Event(old.kind, old.stamp_ns, old.data, old.noise, old.t_before, x, cov)
            if old.kind == "imu":
                x, cov = self._apply_imu(again, x, cov)
            else:
                x, cov, _ = self._correct(old.kind, x, cov, old.data, old.noise, gate=False)
            replayed.append(again)
        require_finite_state(f"the state after the {kind} update at {stamp} ns", x, cov)
        if index == len(history):
            history.append(event)
        else:
            self._history = history[:index] + replayed
        self._x, self._P = x, cov
        return d2

    def _correct(self, kind: str, x: FloatArray, cov: FloatArray, z: FloatArray, noise: FloatArray, *,
                 gate: bool) -> tuple[FloatArray, FloatArray, float]:
        """(x, P, d2): S = H P H^T + R, d2 = y^T S^-1 y (gated: MessageRejected, counted), K = P H^T S^-1;
        x <- x + K y; P <- (I - K H) P (I - K H)^T + K R K^T, symmetrised."""
        sel = _SELECT[kind]
        y = z - x[sel]
        if kind == "orientation":
            y = np.array([ssa(a) for a in y.tolist()])
        pht = cov[:, sel]
        s_inv = _inverse(pht[sel] + noise)
        s_inv_y = s_inv @ y
        d2 = float(y @ s_inv_y)
        dim = len(y)
        if gate and not d2 <= self.gate_thresholds[dim]:
            self.gate_rejections[kind] += 1
            msg = (f"{kind} measurement gated: squared Mahalanobis distance {d2:.4g} > "
                   f"{self.gate_thresholds[dim]:.4g} (gate probability {self.config.gate_probability})")
            raise MessageRejected(msg)
        nxt = (x + pht @ s_inv_y).tolist()
        nxt[3], nxt[5] = ssa(nxt[3]), ssa(nxt[5])
        _refuse_singular(nxt[4], f"the state after the {kind} update")
        gain = pht @ s_inv
        ikh = _EYE15.copy()
        ikh[:, sel] -= gain
        cov_new = ikh @ cov @ ikh.T + gain @ noise @ gain.T
        return np.array(nxt), 0.5 * (cov_new + cov_new.T), d2

    # --- output ---

    def estimate(self) -> NavigationEstimate:
        """The current estimate (module docstring, :class:`NavigationEstimate`); MarineError before a time."""
        if self._t_ns is None:
            msg = "no estimate before the first IMU sample or initialise()"
            raise MarineError(msg)
        x, cov = self._x, self._P
        phi, theta, psi = (float(a) for a in x[3:6])
        q = quaternion_from_euler(phi, theta, psi)
        if q[0] < 0.0:
            q = (-q[0], -q[1], -q[2], -q[3])
        twist = np.zeros((6, 6))
        twist[0:3, 0:3] = cov[6:9, 6:9]
        twist[0:3, 3:6] = -cov[6:9, 9:12]
        twist[3:6, 0:3] = -cov[9:12, 6:9]
        white = self.config.gyro_noise_density ** 2 / self._last_dt if self._last_dt > 0.0 else 0.0
        twist[3:6, 3:6] = cov[9:12, 9:12] + white * np.eye(3)
        rate = self._omega_m - x[9:12]
        return NavigationEstimate(
            stamp_ns=self._t_ns,
            position=_vec3(x[0:3]),
            quaternion=q,
            euler=(phi, theta, psi),
            velocity=_vec3(x[6:9]),
            angular_rate=_vec3(rate),
            gyro_bias=_vec3(x[9:12]),
            accel_bias=_vec3(x[12:15]),
            pose_covariance=tuple(float(a) for a in cov[0:6, 0:6].ravel()),
            twist_covariance=tuple(float(a) for a in twist.ravel()),
        )

    def nees(self, truth: Mapping[str, float]) -> float:
        """Normalised estimation error squared e^T P_ss^-1 e of the sub-state named by ``truth``'s keys
        (:data:`STATE_NAMES`), e = estimate - truth (angles wrapped); chi-square with len(truth) dof if the
        filter is consistent."""
        unknown = [k for k in truth if k not in _INDEX]
        if unknown or not truth:
            msg = f"nees: unknown or no state names {unknown} (use {STATE_NAMES})"
            raise ValueError(msg)
        idx = np.array([_INDEX[k] for k in truth])
        e = self._x[idx] - np.array([float(v) for v in truth.values()])
        angles = np.isin(idx, _ANGLES)
        e[angles] = _wrap(e[angles])
        return float(e @ np.linalg.solve(self._P[np.ix_(idx, idx)], e))


def _inverse(s: FloatArray) -> FloatArray:
    """S^-1 of an innovation covariance (1 x 1 or 3 x 3 symmetric positive definite): the adjugate formula
    for 3 x 3 (numpy's inv costs more than the rest of a small update)."""
    if s.shape[0] == 1:
        return np.array([[1.0 / float(s[0, 0])]])
    (a, b, c), (_, d, e), (_, _, f) = s.tolist()
    c00, c01, c02 = d * f - e * e, c * e - b * f, b * e - c * d
    det = a * c00 + b * c01 + c * c02
    if not det > 0.0:
        msg = f"innovation covariance is not positive definite (det {det})"
        raise MessageRejected(msg)
    return np.array([[c00, c01, c02], [c01, a * f - c * c, b * c - a * e], [c02, b * c - a * e, a * d - b * b]]) / det


def _euler_of(q_wxyz: Sequence[float]) -> FloatArray:
    """zyx Euler angles of a (nearly) unit quaternion; MessageRejected if not unit within 1e-3 or at +-90 deg."""
    q = finite_vector("quaternion", q_wxyz, 4)
    norm = math.sqrt(sum(v * v for v in q))
    if not abs(norm - 1.0) <= 1e-3:
        msg = f"quaternion {list(q)} is not a unit quaternion (norm {norm})"
        raise MessageRejected(msg)
    unit = (q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm)
    euler = np.array(euler_from_quaternion(unit), dtype=np.float64)
    _refuse_singular(float(euler[1]), "the quaternion")
    return euler


def _refuse_singular(pitch: float, what: str) -> None:
    if not abs(pitch) < 0.5 * math.pi - PITCH_MARGIN:
        msg = (f"{what} has pitch {pitch} rad within {PITCH_MARGIN} rad of +-90 deg, where the Euler-angle "
               "state is singular")
        raise MessageRejected(msg)


def _positive(name: str, value: Any) -> float:
    out = finite_scalar(name, value)
    if not out > 0.0:
        msg = f"{name} = {out} must be > 0"
        raise MessageRejected(msg)
    return out


def _vec3(a: FloatArray) -> Vector3:
    return (float(a[0]), float(a[1]), float(a[2]))
