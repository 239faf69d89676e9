"""Seeded sensor models of an underwater vehicle: IMU/AHRS, DVL, pressure depth, position fix (USBL / GNSS).

The plant gives the true kinematics every control step (:class:`TrueKinematics`: position NED (m), attitude
q (w, x, y, z) rotating body FRD vectors into NED, v_ned = R(q) v_frd, body velocity over ground FRD (m/s), body
angular rate FRD (rad/s)); :class:`SensorSuite` turns them into measurements.  World NED, body FRD, stamps integer
nanoseconds, gravity g_ned = (0, 0, g) (down), g = ``sensors.gravity`` = 9.81 m/s^2.

Sample timing (every model): a model of rate f samples on the grid t_0 + k T, T = round(1e9 / f) ns, t_0 the
stamp of the first step it is given.  A step whose stamp reaches the next grid time gives one sample (stamped
with the step's stamp) and the grid moves on past that stamp: at most one sample per step, grid times that
fell between two steps are skipped (never made up), so a rate above the step rate gives one sample per step.
With a rate equal to the control rate every step samples; a 5 Hz model at 50 Hz steps samples every 10th step.

Noise: white noise is Gaussian, one independent ``random.Random`` per model, seeded ``seed * 4 + i`` (i = 0 IMU,
1 DVL, 2 pressure, 3 position fix), so enabling, disabling or retuning one sensor leaves the others' noise
the same.  Standard normals are the Box-Muller transform of ``random()`` (the part of the module Python keeps
the same across versions; not ``random.gauss``), and every sample draws the same count of numbers whatever the
parameters (a zero sigma scales its draw to zero), so the output is bit for bit a function of the seed and
of the input sequence.

IMU / AHRS (:class:`ImuModel`; tactical MEMS IMU, Xsens MTi-300 AHRS class), at sample k, stamp t_k, dt_k =
t_k - t_k-1 (s)::

    gyro bias      b_g,k = b_g,k-1 + s_bg sqrt(dt_k) n        (rad/s; b_g,0 = sensors.imu.gyro_initial_bias)
    angular rate   w_m   = w + b_g,k + N_g sqrt(f) n          (rad/s, FRD)
    accel bias     b_a,k = b_a,k-1 + s_ba sqrt(dt_k) n        (m/s^2; b_a,0 = sensors.imu.accel_initial_bias)
    specific force f_m   = dv/dt + w x v - R(q)^T g_ned + b_a,k + N_a sqrt(f) n    (m/s^2, FRD)
    orientation    q_m   = Exp(d) * q,  d = (s_rp n, s_rp n, s_h n)    (d a rotation vector in NED, rad)

(n a fresh standard normal per axis and term, N_g / N_a the noise densities, s_bg / s_ba the bias random walks,
f the configured rate).  dv/dt is the model's own backward difference of the body velocity between its last two
samples, (v_k - v_k-1) / dt_k (0 at the first sample): a level IMU at rest reads f = (0, 0, -g) (the
accelerometer's "reaction to gravity" reading, f = a - g), one accelerating forward at a m/s^2 reads f_x = a.
The AHRS error d is applied in the world frame: d_z is the heading error, d_x, d_y the tilt errors (about north
and east; for a level vehicle they are the roll and pitch errors in the heading-rotated frame, of the same
statistics whatever the heading); q_m is renormalised.

DVL (:class:`DvlModel`; Nortek DVL1000 / Teledyne Pathfinder 600 kHz class), bottom lock::

    v_m = v + sigma n          (m/s, FRD, over ground, one sigma per axis)

no sample (None) when the altitude h = seabed_depth - z (m) lies outside [min_altitude, max_altitude], and none
with probability ``dropout_probability`` per sample (the noise and the dropout draw are made either way).

Pressure (:class:`PressureModel`; Keller 33X / Blue Robotics Bar30 (MS5837-30BA) class)::

    P_m = P_atm + rho g z + sigma n        (Pa; z the NED depth, m, not clipped at the surface)

and :func:`depth_from_pressure`, the inverse z = (P - P_atm) / (rho g), for the estimator.

Position fix (:class:`PositionFixModel`; USBL, Evologics S2C R USBL / Sonardyne Scout class, or a surface GNSS
fix): measured at the grid times t_m (rate 0: none), p_m = p(t_m) + (s_h n, s_h n, s_v n) (m, NED), carrying the
stamp t_m, and released (returned by ``step``) at the first step whose stamp >= t_m + latency; several pending
fixes are released one per step, oldest first.

Defaults (datasheet sources; the bias instabilities B of a datasheet, an Allan-deviation floor, are turned into
the random walks here as s_b = B / sqrt(100 s): the random walk that drifts by B in 100 s, an approximation):

======================================  ==========================  =================================================
parameter                               default                     source
======================================  ==========================  =================================================
sensors.seed                            0                           (noise seed)
sensors.gravity                         9.81 m/s^2                  project convention
sensors.imu.rate                        50 Hz                       MTi-300 class, output up to 400 Hz (control rate)
sensors.imu.gyro_noise_density          1.745e-4 rad/s/sqrt(Hz)     MTi-300: 0.01 deg/s/sqrt(Hz)
sensors.imu.gyro_bias_random_walk       4.848e-6 rad/s/sqrt(s)      MTi-300: in-run bias stability 10 deg/h
sensors.imu.gyro_initial_bias           (0, 0, 0) rad/s             (calibrated at start)
sensors.imu.accel_noise_density         5.884e-4 m/s^2/sqrt(Hz)     MTi-300: 60 ug/sqrt(Hz)
sensors.imu.accel_bias_random_walk      1.471e-5 m/s^2/sqrt(s)      MTi-300: in-run bias stability 15 ug
sensors.imu.accel_initial_bias          (0, 0, 0) m/s^2             (calibrated at start)
sensors.imu.roll_pitch_sigma            5.236e-3 rad                MTi-300 AHRS: roll/pitch 0.3 deg RMS dynamic
sensors.imu.heading_sigma               1.745e-2 rad                MTi-300 AHRS: heading 1.0 deg RMS
sensors.dvl.rate                        5 Hz                        DVL1000: internal trigger 1-8 Hz
sensors.dvl.noise_sigma                 (0.01, 0.01, 0.01) m/s      single-ping precision ~1 cm/s (DVL1000 /
                                                                    Pathfinder 600 kHz class)
sensors.dvl.min_altitude                0.3 m                       Pathfinder 600 kHz / DVL1000 minimum altitude
sensors.dvl.max_altitude                75 m                        DVL1000 bottom-track range ~75 m (Pathfinder ~89)
sensors.dvl.seabed_depth                60 m                        (scene: bottom lock from 0 to 59.7 m depth)
sensors.dvl.dropout_probability         0                           (scene)
sensors.pressure.rate                   10 Hz                       Keller 33X / Bar30 class
sensors.pressure.noise_sigma            20 Pa (~2 mm of water)      Bar30 (MS5837-30BA): 0.2 mbar resolution;
                                                                    Keller 33X 10 bar: 0.002 %FS = 20 Pa
sensors.pressure.water_density          1025 kg/m^3                 sea water
sensors.pressure.atmospheric            101325 Pa                   standard atmosphere
sensors.fix.rate                        0.2 Hz (0: none)            USBL ping interval ~5 s
sensors.fix.latency                     1.0 s                       USBL: acoustic travel, processing, telemetry
sensors.fix.horizontal_sigma            1.0 m                       USBL ~1 % of slant range at 100 m
sensors.fix.vertical_sigma              1.0 m                       USBL ~1 % of slant range at 100 m
======================================  ==========================  =================================================

Input checks: a stamp not later than the previous one, a non-finite value or a quaternion whose norm is not
1 within 1e-3 is a MessageRejected, raised before anything changes (the next good step gives what it would have
given).  No rclpy here.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from marine_msgs_py.component import MAX_STATE_MAGNITUDE
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.frames import Quaternion, quaternion_from_euler, quaternion_multiply
from marine_msgs_py.mathutils import finite_vector, stamp_ns_of
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters, vector_parameter
from plant_sim_node.noise import SeededNormals

__all__ = [
    "DvlConfig", "DvlModel", "DvlSample", "ImuConfig", "ImuModel", "ImuSample", "PositionFixConfig",
    "PositionFixModel", "PositionFixSample", "PressureConfig", "PressureModel", "PressureSample", "SENSOR_PARAMETERS",
    "SensorOutputs", "SensorSuite", "SensorSuiteConfig", "TrueKinematics", "depth_from_pressure", "grid_period_ns",
    "kinematics_from_state5", "kinematics_from_state6",
]

Vector3 = tuple[float, float, float]

_ZERO3: Vector3 = (0.0, 0.0, 0.0)
_G0 = 9.80665                       # standard gravity: the "g" of the datasheets' ug
_BIAS_TIME = 100.0                  # s: bias instability B -> random walk B / sqrt(_BIAS_TIME)
_QUATERNION_TOLERANCE = 1e-3        # | |q| - 1 | allowed on the true attitude

_DEFAULT_GRAVITY = 9.81
_DEFAULT_IMU_RATE = 50.0
_DEFAULT_GYRO_NOISE_DENSITY = math.radians(0.01)                                   # 0.01 deg/s/sqrt(Hz)
_DEFAULT_GYRO_BIAS_RANDOM_WALK = math.radians(10.0) / 3600.0 / math.sqrt(_BIAS_TIME)   # 10 deg/h in 100 s
_DEFAULT_ACCEL_NOISE_DENSITY = 60e-6 * _G0                                         # 60 ug/sqrt(Hz)
_DEFAULT_ACCEL_BIAS_RANDOM_WALK = 15e-6 * _G0 / math.sqrt(_BIAS_TIME)              # 15 ug in 100 s
_DEFAULT_ROLL_PITCH_SIGMA = math.radians(0.3)
_DEFAULT_HEADING_SIGMA = math.radians(1.0)
_DEFAULT_DVL_RATE = 5.0
_DEFAULT_DVL_SIGMA = 0.01
_DEFAULT_DVL_MIN_ALTITUDE = 0.3
_DEFAULT_DVL_MAX_ALTITUDE = 75.0
_DEFAULT_SEABED_DEPTH = 60.0
_DEFAULT_PRESSURE_RATE = 10.0
_DEFAULT_PRESSURE_SIGMA = 20.0
_DEFAULT_WATER_DENSITY = 1025.0
_DEFAULT_ATMOSPHERIC = 101325.0
_DEFAULT_FIX_RATE = 0.2
_DEFAULT_FIX_LATENCY = 1.0
_DEFAULT_FIX_HORIZONTAL_SIGMA = 1.0
_DEFAULT_FIX_VERTICAL_SIGMA = 1.0

SENSOR_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("sensors.seed", 0, "seed of the sensor noise (model i draws from random.Random(seed * 4 + i))",
                  0, 2**31 - 1),
    ParameterSpec("sensors.gravity", _DEFAULT_GRAVITY, "gravity g (m/s^2) of the accelerometers and of the pressure "
                  "depth (project convention 9.81)", 0.0, 100.0),
    # IMU / AHRS: tactical MEMS IMU (Xsens MTi-300 class)
    ParameterSpec("sensors.imu.rate", _DEFAULT_IMU_RATE, "IMU sample rate (Hz); tactical MEMS IMU (Xsens MTi-300 "
                  "class) outputs up to 400 Hz, default the 50 Hz control rate", 1e-3, 1e4),
    ParameterSpec("sensors.imu.gyro_noise_density", _DEFAULT_GYRO_NOISE_DENSITY,
                  "gyro white noise density (rad/s/sqrt(Hz)); discrete sigma = density sqrt(rate); tactical MEMS "
                  "IMU (Xsens MTi-300 class): 0.01 deg/s/sqrt(Hz)", 0.0, 1.0),
    ParameterSpec("sensors.imu.gyro_bias_random_walk", _DEFAULT_GYRO_BIAS_RANDOM_WALK,
                  "gyro bias random walk sigma_bw (rad/s/sqrt(s)), b += sigma_bw sqrt(dt) n; tactical MEMS IMU (Xsens "
                  "MTi-300 class): in-run bias stability 10 deg/h, taken as the drift in 100 s", 0.0, 1.0),
    ParameterSpec("sensors.imu.gyro_initial_bias", list(_ZERO3), "gyro bias at the first sample (rad/s, FRD)"),
    ParameterSpec("sensors.imu.accel_noise_density", _DEFAULT_ACCEL_NOISE_DENSITY,
                  "accelerometer white noise density (m/s^2/sqrt(Hz)); tactical MEMS IMU (Xsens MTi-300 class): "
                  "60 ug/sqrt(Hz)", 0.0, 10.0),
    ParameterSpec("sensors.imu.accel_bias_random_walk", _DEFAULT_ACCEL_BIAS_RANDOM_WALK,
                  "accelerometer bias random walk (m/s^2/sqrt(s)); tactical MEMS IMU (Xsens MTi-300 class): in-run "
                  "bias stability 15 ug, taken as the drift in 100 s", 0.0, 10.0),
    ParameterSpec("sensors.imu.accel_initial_bias", list(_ZERO3),
                  "accelerometer bias at the first sample (m/s^2, FRD)"),
    ParameterSpec("sensors.imu.roll_pitch_sigma", _DEFAULT_ROLL_PITCH_SIGMA,
                  "AHRS orientation: tilt error sigma (rad) about north and east; tactical MEMS AHRS (Xsens MTi-300 "
                  "class): roll/pitch 0.3 deg RMS dynamic", 0.0, 1.0),
    ParameterSpec("sensors.imu.heading_sigma", _DEFAULT_HEADING_SIGMA,
                  "AHRS orientation: heading error sigma (rad) about down; tactical MEMS AHRS (Xsens MTi-300 class): "
                  "heading 1.0 deg RMS", 0.0, 1.0),
    # DVL: Nortek DVL1000 / Teledyne Pathfinder class
    ParameterSpec("sensors.dvl.rate", _DEFAULT_DVL_RATE,
                  "DVL ping rate (Hz); Nortek DVL1000 / Teledyne Pathfinder class: 1-8 Hz", 1e-3, 100.0),
    ParameterSpec("sensors.dvl.noise_sigma", [_DEFAULT_DVL_SIGMA] * 3,
                  "DVL velocity white noise sigma per FRD axis (m/s; one value: every axis); Nortek DVL1000 / "
                  "Teledyne Pathfinder class: single-ping precision ~1 cm/s"),
    ParameterSpec("sensors.dvl.min_altitude", _DEFAULT_DVL_MIN_ALTITUDE,
                  "DVL bottom lock: minimum altitude above the seabed (m); Nortek DVL1000 / Teledyne Pathfinder "
                  "class: 0.3 m", 0.0, 1e4),
    ParameterSpec("sensors.dvl.max_altitude", _DEFAULT_DVL_MAX_ALTITUDE,
                  "DVL bottom lock: maximum altitude above the seabed (m); Nortek DVL1000 class: ~75 m (Teledyne "
                  "Pathfinder 600 kHz ~89 m)", 0.0, 1e4),
    ParameterSpec("sensors.dvl.seabed_depth", _DEFAULT_SEABED_DEPTH,
                  "depth of a flat seabed (m, NED z); altitude = seabed_depth - z; default: bottom lock from 0 to "
                  "59.7 m depth with the default altitude window", 0.0, 12000.0),
    ParameterSpec("sensors.dvl.dropout_probability", 0.0,
                  "probability that a DVL sample in bottom lock is lost anyway", 0.0, 1.0),
    # pressure: Keller 33X / Bar30 class
    ParameterSpec("sensors.pressure.rate", _DEFAULT_PRESSURE_RATE,
                  "pressure sample rate (Hz); Keller 33X / Bar30 class pressure sensor", 1e-3, 1000.0),
    ParameterSpec("sensors.pressure.noise_sigma", _DEFAULT_PRESSURE_SIGMA,
                  "pressure white noise sigma (Pa); Keller 33X / Bar30 class pressure sensor: 0.2 mbar = 20 Pa "
                  "(~2 mm of water)", 0.0, 1e5),
    ParameterSpec("sensors.pressure.water_density", _DEFAULT_WATER_DENSITY, "water density rho (kg/m^3) of "
                  "P = P_atm + rho g z; sea water 1025", 1.0, 2000.0),
    ParameterSpec("sensors.pressure.atmospheric", _DEFAULT_ATMOSPHERIC,
                  "atmospheric pressure P_atm at the surface (Pa); standard atmosphere 101325", 0.0, 2e5),
    # position fix: USBL (Evologics / Sonardyne Scout class) or surface GNSS
    ParameterSpec("sensors.fix.rate", _DEFAULT_FIX_RATE,
                  "position fix rate (Hz), 0 = none; USBL (Evologics / Sonardyne Scout class): a ping every ~5 s",
                  0.0, 100.0),
    ParameterSpec("sensors.fix.latency", _DEFAULT_FIX_LATENCY,
                  "position fix latency (s): released this long after its measurement time, which it carries; USBL "
                  "(Evologics / Sonardyne Scout class): acoustic travel, processing and telemetry ~1 s", 0.0, 600.0),
    ParameterSpec("sensors.fix.horizontal_sigma", _DEFAULT_FIX_HORIZONTAL_SIGMA,
                  "position fix white noise sigma north and east (m); USBL (Evologics / Sonardyne Scout class): ~1 % "
                  "of a 100 m slant range", 0.0, 1e4),
    ParameterSpec("sensors.fix.vertical_sigma", _DEFAULT_FIX_VERTICAL_SIGMA,
                  "position fix white noise sigma down (m); USBL (Evologics / Sonardyne Scout class): ~1 % of a 100 m "
                  "slant range", 0.0, 1e4),
)


# --- validation helpers -------------------------------------------------------------------------------------

def _rule_error(name: str, value: object, rule: str) -> ParameterError:
    return ParameterError(f"parameter '{name}' = {value} must be {rule}")


def _check_rate(name: str, value: float, *, allow_zero: bool = False) -> None:
    ok = math.isfinite(value) and (value >= 0.0 if allow_zero else value > 0.0)
    if not ok:
        raise _rule_error(name, value, ">= 0 (0: none)" if allow_zero else "> 0")


def _check_nonnegative(name: str, value: float) -> None:
    if not (math.isfinite(value) and value >= 0.0):
        raise _rule_error(name, value, ">= 0")


def _check_positive(name: str, value: float) -> None:
    if not (math.isfinite(value) and value > 0.0):
        raise _rule_error(name, value, "> 0")


def _check_vector(name: str, values: tuple[float, ...], rule: str) -> None:
    if len(values) != 3:
        msg = f"parameter '{name}' has {len(values)} values, expected 3"
        raise ParameterError(msg)
    for x in values:
        if not math.isfinite(x) or (rule == ">= 0" and x < 0.0):
            raise _rule_error(name, list(values), "finite" if rule == "finite" else "finite and >= 0 per axis")


def grid_period_ns(rate: float) -> int:
    """round(1e9 / rate) ns, the grid spacing of a model (at least 1 ns); 0 for rate 0 (no samples)."""
    return max(1, round(1e9 / rate)) if rate > 0.0 else 0


# --- configs ------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ImuConfig:
    """IMU / AHRS parameters (``sensors.imu.*``; module docstring), checked in ``__post_init__``."""

    rate: float = _DEFAULT_IMU_RATE                                   # Hz
    gyro_noise_density: float = _DEFAULT_GYRO_NOISE_DENSITY           # rad/s/sqrt(Hz)
    gyro_bias_random_walk: float = _DEFAULT_GYRO_BIAS_RANDOM_WALK     # rad/s/sqrt(s)
    gyro_initial_bias: Vector3 = _ZERO3                              # rad/s, FRD
    accel_noise_density: float = _DEFAULT_ACCEL_NOISE_DENSITY         # m/s^2/sqrt(Hz)
    accel_bias_random_walk: float = _DEFAULT_ACCEL_BIAS_RANDOM_WALK   # m/s^2/sqrt(s)
    accel_initial_bias: Vector3 = _ZERO3                             # m/s^2, FRD
    roll_pitch_sigma: float = _DEFAULT_ROLL_PITCH_SIGMA               # rad
    heading_sigma: float = _DEFAULT_HEADING_SIGMA                     # rad
    gravity: float = _DEFAULT_GRAVITY                                 # m/s^2

    def __post_init__(self) -> None:
        """Refuses values that break the model's rules, naming the parameter."""
        _check_rate("sensors.imu.rate", self.rate)
        for name in ("gyro_noise_density", "gyro_bias_random_walk", "accel_noise_density", "accel_bias_random_walk",
                     "roll_pitch_sigma", "heading_sigma"):
            _check_nonnegative(f"sensors.imu.{name}", getattr(self, name))
        _check_vector("sensors.imu.gyro_initial_bias", self.gyro_initial_bias, "finite")
        _check_vector("sensors.imu.accel_initial_bias", self.accel_initial_bias, "finite")
        _check_nonnegative("sensors.gravity", self.gravity)

    @property
    def gyro_sigma(self) -> float:
        """Discrete gyro white noise sigma (rad/s): gyro_noise_density sqrt(rate)."""
        return self.gyro_noise_density * math.sqrt(self.rate)

    @property
    def accel_sigma(self) -> float:
        """Discrete accelerometer white noise sigma (m/s^2): accel_noise_density sqrt(rate)."""
        return self.accel_noise_density * math.sqrt(self.rate)


@dataclass(frozen=True)
class DvlConfig:
    """DVL parameters (``sensors.dvl.*``), checked in ``__post_init__``."""

    rate: float = _DEFAULT_DVL_RATE                                   # Hz
    noise_sigma: Vector3 = (_DEFAULT_DVL_SIGMA, _DEFAULT_DVL_SIGMA, _DEFAULT_DVL_SIGMA)   # m/s per FRD axis
    min_altitude: float = _DEFAULT_DVL_MIN_ALTITUDE                   # m
    max_altitude: float = _DEFAULT_DVL_MAX_ALTITUDE                   # m
    seabed_depth: float = _DEFAULT_SEABED_DEPTH                       # m, NED z of the seabed
    dropout_probability: float = 0.0

    def __post_init__(self) -> None:
        """Refuses values that break the model's rules, naming the parameter."""
        _check_rate("sensors.dvl.rate", self.rate)
        _check_vector("sensors.dvl.noise_sigma", self.noise_sigma, ">= 0")
        _check_nonnegative("sensors.dvl.min_altitude", self.min_altitude)
        _check_nonnegative("sensors.dvl.max_altitude", self.max_altitude)
        if not self.min_altitude <= self.max_altitude:
            msg = (f"parameters 'sensors.dvl.min_altitude' = {self.min_altitude}, 'sensors.dvl.max_altitude' = "
                   f"{self.max_altitude} break the rule min_altitude <= max_altitude")
            raise ParameterError(msg)
        if not math.isfinite(self.seabed_depth):
            raise _rule_error("sensors.dvl.seabed_depth", self.seabed_depth, "finite")
        if not 0.0 <= self.dropout_probability <= 1.0:
            raise _rule_error("sensors.dvl.dropout_probability", self.dropout_probability, "in [0, 1]")


@dataclass(frozen=True)
class PressureConfig:
    """Pressure-depth parameters (``sensors.pressure.*`` and ``sensors.gravity``), checked in ``__post_init__``."""

    rate: float = _DEFAULT_PRESSURE_RATE                  # Hz
    noise_sigma: float = _DEFAULT_PRESSURE_SIGMA          # Pa
    water_density: float = _DEFAULT_WATER_DENSITY         # kg/m^3
    atmospheric: float = _DEFAULT_ATMOSPHERIC             # Pa
    gravity: float = _DEFAULT_GRAVITY                     # m/s^2

    def __post_init__(self) -> None:
        """Refuses values that break the model's rules, naming the parameter."""
        _check_rate("sensors.pressure.rate", self.rate)
        _check_nonnegative("sensors.pressure.noise_sigma", self.noise_sigma)
        _check_positive("sensors.pressure.water_density", self.water_density)
        _check_nonnegative("sensors.pressure.atmospheric", self.atmospheric)
        _check_positive("sensors.gravity", self.gravity)     # depth_from_pressure divides by rho g


@dataclass(frozen=True)
class PositionFixConfig:
    """Position-fix parameters (``sensors.fix.*``), checked in ``__post_init__``; rate 0 = no fixes."""

    rate: float = _DEFAULT_FIX_RATE                               # Hz, 0: none
    latency: float = _DEFAULT_FIX_LATENCY                         # s
    horizontal_sigma: float = _DEFAULT_FIX_HORIZONTAL_SIGMA       # m
    vertical_sigma: float = _DEFAULT_FIX_VERTICAL_SIGMA           # m

    def __post_init__(self) -> None:
        """Refuses values that break the model's rules, naming the parameter."""
        _check_rate("sensors.fix.rate", self.rate, allow_zero=True)
        _check_nonnegative("sensors.fix.latency", self.latency)
        _check_nonnegative("sensors.fix.horizontal_sigma", self.horizontal_sigma)
        _check_nonnegative("sensors.fix.vertical_sigma", self.vertical_sigma)


@dataclass(frozen=True)
class SensorSuiteConfig:
    """The four sensor configs and the noise seed."""

    imu: ImuConfig = field(default_factory=ImuConfig)
    dvl: DvlConfig = field(default_factory=DvlConfig)
    pressure: PressureConfig = field(default_factory=PressureConfig)
    fix: PositionFixConfig = field(default_factory=PositionFixConfig)
    seed: int = 0

    def __post_init__(self) -> None:
        """Refuses a seed that is not an integer >= 0 (seeds -s and s would give the same noise)."""
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise _rule_error("sensors.seed", self.seed, "an integer >= 0")

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> SensorSuiteConfig:
        """Build from a flat parameter mapping (``sensors.*`` of :data:`SENSOR_PARAMETERS`, defaults for the
        missing ones); ParameterError names the parameter and the rule."""
        p = resolve_parameters(SENSOR_PARAMETERS, given)
        frd = ("forward", "right", "down")
        g = p["sensors.gravity"]
        return cls(
            imu=ImuConfig(
                rate=p["sensors.imu.rate"],
                gyro_noise_density=p["sensors.imu.gyro_noise_density"],
                gyro_bias_random_walk=p["sensors.imu.gyro_bias_random_walk"],
                gyro_initial_bias=vector_parameter(p, "sensors.imu.gyro_initial_bias", frd, broadcast=False,
                                                   rule="finite"),
                accel_noise_density=p["sensors.imu.accel_noise_density"],
                accel_bias_random_walk=p["sensors.imu.accel_bias_random_walk"],
                accel_initial_bias=vector_parameter(p, "sensors.imu.accel_initial_bias", frd, broadcast=False,
                                                    rule="finite"),
                roll_pitch_sigma=p["sensors.imu.roll_pitch_sigma"],
                heading_sigma=p["sensors.imu.heading_sigma"],
                gravity=g,
            ),
            dvl=DvlConfig(
                rate=p["sensors.dvl.rate"],
                noise_sigma=vector_parameter(p, "sensors.dvl.noise_sigma", frd, rule=">= 0"),
                min_altitude=p["sensors.dvl.min_altitude"],
                max_altitude=p["sensors.dvl.max_altitude"],
                seabed_depth=p["sensors.dvl.seabed_depth"],
                dropout_probability=p["sensors.dvl.dropout_probability"],
            ),
            pressure=PressureConfig(
                rate=p["sensors.pressure.rate"],
                noise_sigma=p["sensors.pressure.noise_sigma"],
                water_density=p["sensors.pressure.water_density"],
                atmospheric=p["sensors.pressure.atmospheric"],
                gravity=g,
            ),
            fix=PositionFixConfig(
                rate=p["sensors.fix.rate"],
                latency=p["sensors.fix.latency"],
                horizontal_sigma=p["sensors.fix.horizontal_sigma"],
                vertical_sigma=p["sensors.fix.vertical_sigma"],
            ),
            seed=p["sensors.seed"],
        )


# --- truth and samples --------------------------------------------------------------------------------------

@dataclass(frozen=True)
class TrueKinematics:
    """The plant's true state at a step: position NED (m), attitude q (w, x, y, z; v_ned = R(q) v_frd), body
    velocity over ground FRD (m/s), body angular rate FRD (rad/s).  Not checked here: ``step`` checks it."""

    position: Vector3
    attitude: Quaternion
    velocity: Vector3
    angular_rate: Vector3


def _floats(name: str, state: Any, size: int) -> tuple[float, ...]:
    try:
        n = len(state)
    except TypeError:
        msg = f"{name} = {state!r} is not a sequence of {size} numbers"
        raise MessageRejected(msg) from None
    if n != size:
        msg = f"{name} has {n} values, expected {size}"
        raise MessageRejected(msg)
    try:
        return tuple(float(x) for x in state)
    except (TypeError, ValueError):
        msg = f"{name} = {state!r} is not a sequence of {size} numbers"
        raise MessageRejected(msg) from None


def kinematics_from_state5(state: Any) -> TrueKinematics:
    """The 5-DOF state [x, y, z, theta, psi, u, v, w, q, r] as :class:`TrueKinematics`: roll = 0, attitude
    quaternion_from_euler(0, theta, psi), and the body roll rate p = -r tan(theta) that keeps roll at 0 (the
    5-DOF models have theta_dot = q, psi_dot = r / cos(theta); a rigid body turning so has phi_dot = p + r tan(theta)
    = 0, Fossen 2011 eq. 2.28), so a gyro measures the rate of the motion the plant integrates.  MessageRejected on
    a wrong size or an infinite angle (NaNs pass, for ``step``)."""
    x, y, z, theta, psi, u, v, w, q, r = _floats("5-DOF state", state, 10)
    try:
        attitude = quaternion_from_euler(0.0, theta, psi)
    except ValueError:     # math's domain error: an infinite angle
        msg = f"5-DOF state angles ({theta}, {psi}) are not finite"
        raise MessageRejected(msg) from None
    return TrueKinematics((x, y, z), attitude, (u, v, w), (-r * math.tan(theta), q, r))


def kinematics_from_state6(state: Any) -> TrueKinematics:
    """The 6-DOF state [x, y, z, qw, qx, qy, qz, u, v, w, p, q, r] as :class:`TrueKinematics`.
    MessageRejected on a wrong size (NaNs pass, for ``step``)."""
    s = _floats("6-DOF state", state, 13)
    return TrueKinematics((s[0], s[1], s[2]), (s[3], s[4], s[5], s[6]), (s[7], s[8], s[9]), (s[10], s[11], s[12]))


@dataclass(frozen=True)
class ImuSample:
    """One IMU/AHRS sample: orientation q_m (w, x, y, z; NED <- FRD, unit), angular rate (rad/s, FRD), specific
    force (m/s^2, FRD)."""

    stamp_ns: int
    orientation: Quaternion
    angular_rate: Vector3
    specific_force: Vector3


@dataclass(frozen=True)
class DvlSample:
    """One DVL sample: body velocity over ground (m/s, FRD) and its noise sigma per axis (m/s)."""

    stamp_ns: int
    velocity: Vector3
    sigma: Vector3


@dataclass(frozen=True)
class PressureSample:
    """One pressure sample: absolute pressure (Pa) and its noise variance (Pa^2)."""

    stamp_ns: int
    pressure_pa: float
    variance: float


@dataclass(frozen=True)
class PositionFixSample:
    """One position fix: stamp = measurement time (ns), position NED (m), covariance diagonal (m^2)."""

    stamp_ns: int
    position: Vector3
    covariance: Vector3


@dataclass(frozen=True)
class SensorOutputs:
    """What one :meth:`SensorSuite.step` gives: a sample of each sensor, or None."""

    imu: ImuSample | None = None
    dvl: DvlSample | None = None
    pressure: PressureSample | None = None
    fix: PositionFixSample | None = None


def depth_from_pressure(pressure_pa: float, rho: float = _DEFAULT_WATER_DENSITY, g: float = _DEFAULT_GRAVITY,
                        atmospheric: float = _DEFAULT_ATMOSPHERIC) -> float:
    """z = (P - P_atm) / (rho g): the depth (m, NED down) of an absolute pressure (Pa), the inverse of the
    pressure model (rho kg/m^3, g m/s^2, P_atm Pa)."""
    return (pressure_pa - atmospheric) / (rho * g)


# --- the models ---------------------------------------------------------------------------------------------

def _checked_truth(truth: Any) -> TrueKinematics:
    """``truth`` with finite floats of at most :data:`~marine_msgs_py.component.MAX_STATE_MAGNITUDE` and a
    renormalised attitude; MessageRejected otherwise (before any model draws its noise: a refused step changes
    nothing)."""
    if not isinstance(truth, TrueKinematics):
        msg = f"truth {truth!r} is not a TrueKinematics"
        raise MessageRejected(msg)
    position = finite_vector("truth.position", truth.position, 3)
    attitude = finite_vector("truth.attitude", truth.attitude, 4)
    velocity = finite_vector("truth.velocity", truth.velocity, 3)
    rate = finite_vector("truth.angular_rate", truth.angular_rate, 3)
    if not max(map(abs, (*position, *velocity, *rate))) <= MAX_STATE_MAGNITUDE:
        msg = (f"truth {position} {velocity} {rate} is far outside any motion (beyond {MAX_STATE_MAGNITUDE:g}): "
               "the sensor models' products of two values would not be finite")
        raise MessageRejected(msg)
    norm = math.sqrt(sum(c * c for c in attitude))
    if not abs(norm - 1.0) <= _QUATERNION_TOLERANCE:
        msg = f"truth.attitude {attitude} is not a unit quaternion (norm {norm})"
        raise MessageRejected(msg)
    w, x, y, z = (c / norm for c in attitude)
    return TrueKinematics((position[0], position[1], position[2]), (w, x, y, z),
                          (velocity[0], velocity[1], velocity[2]), (rate[0], rate[1], rate[2]))


class _Model:
    """Schedule (module docstring: the grid t_0 + k round(1e9 / rate) ns) and stamp order of one model."""

    def __init__(self, rate: float, seed: int) -> None:
        self.grid_period_ns = grid_period_ns(rate)
        self._next_ns: int | None = None
        self.last_stamp_ns: int | None = None
        self._noise = SeededNormals(seed)

    def _check(self, stamp_ns: Any, truth: Any) -> tuple[int, TrueKinematics]:
        stamp = stamp_ns_of(stamp_ns)
        if self.last_stamp_ns is not None and stamp <= self.last_stamp_ns:
            msg = f"stamp {stamp} ns is not later than the previous one ({self.last_stamp_ns} ns)"
            raise MessageRejected(msg)
        return stamp, _checked_truth(truth)

    def _due(self, stamp_ns: int) -> bool:
        """True if this step samples; moves the grid past ``stamp_ns`` then (checked input only)."""
        self.last_stamp_ns = stamp_ns
        period = self.grid_period_ns
        if period == 0:
            return False
        if self._next_ns is None:
            self._next_ns = stamp_ns + period
            return True
        if stamp_ns < self._next_ns:
            return False
        self._next_ns += period * ((stamp_ns - self._next_ns) // period + 1)
        return True


def _cross(a: Vector3, b: Vector3) -> Vector3:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _exp_rotation(d: Vector3) -> Quaternion:
    """The unit quaternion of the rotation vector d (rad)."""
    angle = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
    if angle < 1e-12:
        return (1.0, 0.5 * d[0], 0.5 * d[1], 0.5 * d[2])
    s = math.sin(0.5 * angle) / angle
    return (math.cos(0.5 * angle), s * d[0], s * d[1], s * d[2])


class ImuModel(_Model):
    """IMU / AHRS (module docstring): gyro and accelerometer with random-walk biases and white noise, and an
    AHRS orientation with white attitude errors."""

    def __init__(self, config: ImuConfig, seed: int) -> None:
        super().__init__(config.rate, seed)
        self.config = config
        self.gyro_bias: Vector3 = config.gyro_initial_bias
        self.accel_bias: Vector3 = config.accel_initial_bias
        self._previous: tuple[int, Vector3] | None = None     # (stamp, body velocity) of the last sample

    def step(self, stamp_ns: int, truth: TrueKinematics) -> ImuSample | None:
        """The sample of this step, or None; MessageRejected (nothing changed) on bad input."""
        stamp, checked = self._check(stamp_ns, truth)
        return self._advance(stamp, checked)

    def _advance(self, stamp: int, truth: TrueKinematics) -> ImuSample | None:
        if not self._due(stamp):
            return None
        c, noise = self.config, self._noise
        previous = self._previous
        dt = 0.0 if previous is None else (stamp - previous[0]) * 1e-9
        root_dt = math.sqrt(dt)
        # fixed draw order: gyro bias walk, accel bias walk, gyro noise, accel noise, attitude error
        sbg, sba = c.gyro_bias_random_walk * root_dt, c.accel_bias_random_walk * root_dt
        dbg = noise.vector(sbg, sbg, sbg)
        dba = noise.vector(sba, sba, sba)
        sg, sa = c.gyro_sigma, c.accel_sigma
        ng = noise.vector(sg, sg, sg)
        na = noise.vector(sa, sa, sa)
        d = noise.vector(c.roll_pitch_sigma, c.roll_pitch_sigma, c.heading_sigma)
        bg, ba = self.gyro_bias, self.accel_bias
        bg = (bg[0] + dbg[0], bg[1] + dbg[1], bg[2] + dbg[2])
        ba = (ba[0] + dba[0], ba[1] + dba[1], ba[2] + dba[2])
        self.gyro_bias, self.accel_bias = bg, ba
        omega, v = truth.angular_rate, truth.velocity
        if previous is None:
            dv: Vector3 = _ZERO3
        else:
            v0 = previous[1]
            dv = ((v[0] - v0[0]) / dt, (v[1] - v0[1]) / dt, (v[2] - v0[2]) / dt)
        self._previous = (stamp, v)
        w, x, y, z = truth.attitude
        g = c.gravity
        gb = (2.0 * (x * z - w * y) * g, 2.0 * (y * z + w * x) * g, (1.0 - 2.0 * (x * x + y * y)) * g)  # R^T g_ned
        wxv = _cross(omega, v)
        force = tuple(dv[i] + wxv[i] - gb[i] + ba[i] + na[i] for i in range(3))
        rate = tuple(omega[i] + bg[i] + ng[i] for i in range(3))
        qm = quaternion_multiply(_exp_rotation(d), truth.attitude)
        n = math.sqrt(qm[0] * qm[0] + qm[1] * qm[1] + qm[2] * qm[2] + qm[3] * qm[3])
        return ImuSample(stamp, (qm[0] / n, qm[1] / n, qm[2] / n, qm[3] / n),
                         (rate[0], rate[1], rate[2]), (force[0], force[1], force[2]))


class DvlModel(_Model):
    """DVL in bottom lock (module docstring): body velocity over ground + white noise, None outside the altitude
    window or on a random dropout."""

    def __init__(self, config: DvlConfig, seed: int) -> None:
        super().__init__(config.rate, seed)
        self.config = config

    def step(self, stamp_ns: int, truth: TrueKinematics) -> DvlSample | None:
        """The sample of this step, or None; MessageRejected (nothing changed) on bad input."""
        stamp, checked = self._check(stamp_ns, truth)
        return self._advance(stamp, checked)

    def _advance(self, stamp: int, truth: TrueKinematics) -> DvlSample | None:
        if not self._due(stamp):
            return None
        c = self.config
        n = self._noise.vector(*c.noise_sigma)
        lost = self._noise.uniform() < c.dropout_probability
        altitude = c.seabed_depth - truth.position[2]
        if lost or not c.min_altitude <= altitude <= c.max_altitude:
            return None
        v = truth.velocity
        return DvlSample(stamp, (v[0] + n[0], v[1] + n[1], v[2] + n[2]), c.noise_sigma)


class PressureModel(_Model):
    """Absolute pressure P = P_atm + rho g z + white noise (Pa; module docstring)."""

    def __init__(self, config: PressureConfig, seed: int) -> None:
        super().__init__(config.rate, seed)
        self.config = config

    def step(self, stamp_ns: int, truth: TrueKinematics) -> PressureSample | None:
        """The sample of this step, or None; MessageRejected (nothing changed) on bad input."""
        stamp, checked = self._check(stamp_ns, truth)
        return self._advance(stamp, checked)

    def _advance(self, stamp: int, truth: TrueKinematics) -> PressureSample | None:
        if not self._due(stamp):
            return None
        c = self.config
        n = self._noise.normal()
        pressure = c.atmospheric + c.water_density * c.gravity * truth.position[2] + c.noise_sigma * n
        return PressureSample(stamp, pressure, c.noise_sigma * c.noise_sigma)


class PositionFixModel(_Model):
    """Position fix with latency (module docstring): measured at the grid times, released ``latency`` later
    with the measurement stamp, one per step, oldest first."""

    def __init__(self, config: PositionFixConfig, seed: int) -> None:
        super().__init__(config.rate, seed)
        self.config = config
        self._latency_ns = round(config.latency * 1e9)
        self._pending: deque[tuple[int, PositionFixSample]] = deque()    # (release stamp, fix)

    @property
    def pending(self) -> int:
        """Fixes measured and not released yet."""
        return len(self._pending)

    def step(self, stamp_ns: int, truth: TrueKinematics) -> PositionFixSample | None:
        """The fix released at this step, or None; MessageRejected (nothing changed) on bad input."""
        stamp, checked = self._check(stamp_ns, truth)
        return self._advance(stamp, checked)

    def _advance(self, stamp: int, truth: TrueKinematics) -> PositionFixSample | None:
        if self._due(stamp):
            c = self.config
            n = self._noise.vector(c.horizontal_sigma, c.horizontal_sigma, c.vertical_sigma)
            p = truth.position
            sh2, sv2 = c.horizontal_sigma * c.horizontal_sigma, c.vertical_sigma * c.vertical_sigma
            fix = PositionFixSample(stamp, (p[0] + n[0], p[1] + n[1], p[2] + n[2]), (sh2, sh2, sv2))
            self._pending.append((stamp + self._latency_ns, fix))
        if self._pending and self._pending[0][0] <= stamp:
            return self._pending.popleft()[1]
        return None


class SensorSuite:
    """The four models, each with its own noise stream ``random.Random(seed * 4 + i)`` (i = 0 IMU, 1 DVL,
    2 pressure, 3 fix); ``seed`` None: ``config.seed``."""

    def __init__(self, config: SensorSuiteConfig | None = None, seed: int | None = None) -> None:
        self.config = config if config is not None else SensorSuiteConfig()
        seed = self.config.seed if seed is None else seed
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise _rule_error("sensors.seed", seed, "an integer >= 0")
        self.seed = seed
        self.imu = ImuModel(self.config.imu, seed * 4)
        self.dvl = DvlModel(self.config.dvl, seed * 4 + 1)
        self.pressure = PressureModel(self.config.pressure, seed * 4 + 2)
        self.fix = PositionFixModel(self.config.fix, seed * 4 + 3)
        self.last_stamp_ns: int | None = None

    def step(self, stamp_ns: int, truth: TrueKinematics) -> SensorOutputs:
        """The samples of one control step (each None when that sensor gives none).  MessageRejected, with
        nothing changed, on a stamp not later than the previous one or non-finite truth."""
        stamp = stamp_ns_of(stamp_ns)
        if self.last_stamp_ns is not None and stamp <= self.last_stamp_ns:
            msg = f"stamp {stamp} ns is not later than the previous one ({self.last_stamp_ns} ns)"
            raise MessageRejected(msg)
        checked = _checked_truth(truth)
        self.last_stamp_ns = stamp
        return SensorOutputs(
            imu=self.imu._advance(stamp, checked),
            dvl=self.dvl._advance(stamp, checked),
            pressure=self.pressure._advance(stamp, checked),
            fix=self.fix._advance(stamp, checked),
        )
