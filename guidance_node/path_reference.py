"""Reference trajectories of seed 002 section 4 with analytic first and second derivatives.

Two kinds, chosen by ``reference.type``:

* ``parametric``: per NED axis i, p_i(t) = origin_i + velocity_i t + amplitude_i sin(frequency_i t
  + phase_i).  Case 1 (x_d = 1.2 t, y_d = 10, z_d = 20): origin [0, 10, 20], velocity [1.2, 0, 0].
  Case 2 (x_d = 1.5 t, y_d = 20 sin(0.023562 t), z_d = 10 + 9 t / 120): origin [0, 0, 10],
  velocity [1.5, 0, 0.075], amplitude [0, 20, 0], frequency [0, 0.023562, 0].
* ``path``: a list of NED waypoints (parameter ``reference.waypoints`` as a flat list x0 y0 z0
  x1 ..., or a nav_msgs/Path converted by the node and given to :meth:`PathReference.set_path`),
  passed at constant nominal speed ``reference.path_speed``: waypoint k is reached at the time
  t_k = t_start + (chord length up to k) / speed, and between waypoints the position is a cubic
  Hermite curve with Catmull-Rom tangents (continuous position and velocity, piecewise-linear
  acceleration; the end tangents are one-sided differences).  Before t_start the reference
  waits at the first waypoint moving along the first tangent (so the path tangent is defined);
  after the last waypoint it continues along the last tangent at constant velocity.

Either kind is accepted only if its speed |p_d_dot| stays above ``reference.min_speed`` along the
curve (eq. (12) divides by U_p): :func:`minimum_speed` samples it over ``reference.speed_check_horizon``
seconds (the whole waypoint path) at a step fine against the fastest sine, and subtracts the most the
speed can dip between samples (max |p_d_ddot| dt / 2), so the check is a certified lower bound, not the
old sum-of-amplitudes bound that refused circles and helices.  :func:`circle`, :func:`helix` and
:func:`lawnmower` build the parameter sets of those survey patterns (``marine_vehicles/xauv/README.md``,
beyond the paper cases).

No rclpy here.  The guidance node samples :meth:`PathReference.sample` at each odometry stamp.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import named_tuple
from marine_msgs_py.parameters import ParameterSpec, check_positive, resolve_parameters, vector_parameter
from marine_msgs_py.serret_frenet import PathSample

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = [
    "REFERENCE_PARAMETERS", "REFERENCE_TYPES", "PathReference", "PathReferenceConfig", "circle", "helix", "lawnmower",
    "minimum_speed",
]

REFERENCE_TYPES = ("parametric", "path")

REFERENCE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("reference.type", "parametric", "reference kind: 'parametric' or 'path' (waypoints)",
                  read_only=True),
    ParameterSpec("reference.origin", [0.0, 10.0, 20.0], "parametric: NED position at t = 0 (m)"),
    ParameterSpec("reference.velocity", [1.2, 0.0, 0.0], "parametric: constant NED velocity (m/s)"),
    ParameterSpec("reference.amplitude", [0.0, 0.0, 0.0], "parametric: sine amplitude per NED axis (m)"),
    ParameterSpec("reference.frequency", [0.0, 0.0, 0.0], "parametric: sine angular frequency per axis (rad/s)"),
    ParameterSpec("reference.phase", [0.0, 0.0, 0.0], "parametric: sine phase per axis (rad)"),
    ParameterSpec("reference.waypoints", [0.0, 0.0, 0.0, 10.0, 0.0, 0.0],
                  "path: NED waypoints as a flat list x0 y0 z0 x1 y1 z1 ... (m), at least two"),
    ParameterSpec("reference.path_speed", 1.5, "path: nominal speed along the waypoints (m/s)", 0.0, 100.0),
    ParameterSpec("reference.path_start_time", 0.0, "path: time (s) at which the first waypoint is passed", 0.0, 1e9),
    ParameterSpec("reference.min_speed", 0.1, "the reference speed |p_d_dot| must stay above this (m/s)", 1e-6, 100.0),
    ParameterSpec("reference.speed_check_horizon", 3600.0,
                  "parametric: time span (s) from 0 over which the speed is checked", 1.0, 1e6),
)

#: Samples per radian of the fastest sine in the speed check (step = 1 / (this * w_max)).
SPEED_CHECK_SAMPLES_PER_RADIAN = 20.0


def minimum_speed(velocity: Callable[[np.ndarray], np.ndarray], acceleration_bound: float,
                  t0: float, t1: float, step: float) -> float:
    """Certified lower bound of |p_dot(t)| on [t0, t1]: the sampled minimum less ``acceleration_bound``
    times half the sample step (|p_dot| is Lipschitz with constant max |p_ddot|).  ``velocity`` maps
    an array of times to an (n, 3) array of velocities."""
    n = max(2, int(math.ceil((t1 - t0) / step)) + 1)
    t = np.linspace(t0, t1, n)
    speed = np.sqrt((velocity(t) ** 2).sum(axis=1))
    return float(speed.min()) - acceleration_bound * 0.5 * (t[1] - t[0])


def _check_waypoints(points: Sequence[Sequence[float]], what: str) -> tuple[tuple[float, float, float], ...]:
    pts = tuple((float(p[0]), float(p[1]), float(p[2])) for p in points)
    if len(pts) < 2:
        msg = f"{what}: a path needs at least two waypoints, got {len(pts)}"
        raise ParameterError(msg)
    for p in pts:
        if not all(math.isfinite(c) for c in p):
            msg = f"{what}: waypoint {p} is not finite"
            raise ParameterError(msg)
    for a, b in zip(pts, pts[1:]):
        if math.dist(a, b) <= 1e-9:
            msg = f"{what}: consecutive waypoints {a} and {b} coincide (the path tangent is undefined)"
            raise ParameterError(msg)
    return pts


@dataclass(frozen=True)
class PathReferenceConfig:
    """Validated reference parameters."""

    kind: str
    origin: tuple[float, ...]   # 3 values each (NED): the lengths are rules of __post_init__
    velocity: tuple[float, ...]
    amplitude: tuple[float, ...]
    frequency: tuple[float, ...]
    phase: tuple[float, ...]
    waypoints: tuple[tuple[float, float, float], ...]
    path_speed: float
    path_start_time: float
    min_speed: float = 0.1
    speed_check_horizon: float = 3600.0

    def __post_init__(self) -> None:
        """Refuses invalid values naming the rule (however the config is built)."""
        if self.kind not in REFERENCE_TYPES:
            msg = f"parameter 'reference.type' = {self.kind!r} breaks the rule reference.type in {REFERENCE_TYPES}"
            raise ParameterError(msg)
        if self.kind == "path":
            _check_waypoints(self.waypoints, "parameter 'reference.waypoints'")
            check_positive("reference.path_speed", self.path_speed)
        if self.kind == "parametric":
            # The path tangent must exist at every time: U_p > 0 (eq. (12) divides by it).
            lowest = self.parametric_minimum_speed()
            if not lowest > self.min_speed:
                msg = ("parameters 'reference.velocity', 'reference.amplitude', 'reference.frequency', "
                       "'reference.phase' break the rule |p_d_dot| > reference.min_speed = "
                       f"{self.min_speed} along the curve (certified minimum over "
                       f"{self.speed_check_horizon} s: {lowest:.4g} m/s)")
                raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> PathReferenceConfig:
        """Build from a flat parameter mapping (checked in ``__post_init__``)."""
        p = resolve_parameters(REFERENCE_PARAMETERS, given)
        flat = p["reference.waypoints"]
        if len(flat) % 3 != 0:
            msg = f"parameter 'reference.waypoints' has {len(flat)} values, not a multiple of 3"
            raise ParameterError(msg)
        return cls(
            kind=p["reference.type"],
            origin=vector_parameter(p, "reference.origin", ("x", "y", "z"), broadcast=False),
            velocity=vector_parameter(p, "reference.velocity", ("x", "y", "z"), broadcast=False),
            amplitude=vector_parameter(p, "reference.amplitude", ("x", "y", "z"), broadcast=False),
            frequency=vector_parameter(p, "reference.frequency", ("x", "y", "z"), broadcast=False),
            phase=vector_parameter(p, "reference.phase", ("x", "y", "z"), broadcast=False),
            waypoints=tuple((float(flat[i]), float(flat[i + 1]), float(flat[i + 2])) for i in range(0, len(flat), 3)),
            path_speed=p["reference.path_speed"],
            path_start_time=p["reference.path_start_time"],
            min_speed=p["reference.min_speed"],
            speed_check_horizon=p["reference.speed_check_horizon"],
        )

    def parametric_minimum_speed(self) -> float:
        """Certified lower bound of the parametric curve's speed over [0, speed_check_horizon]."""
        v0 = np.asarray(self.velocity)
        aw = np.asarray(self.amplitude) * np.asarray(self.frequency)
        w = np.asarray(self.frequency)
        phase = np.asarray(self.phase)
        w_max = float(np.abs(w[aw != 0.0]).max()) if np.any(aw != 0.0) else 0.0
        if w_max == 0.0:
            return float(np.sqrt((v0 ** 2).sum()))
        acc_bound = float(np.sqrt(((aw * w) ** 2).sum()))
        step = 1.0 / (SPEED_CHECK_SAMPLES_PER_RADIAN * w_max)
        return minimum_speed(lambda t: v0 + aw * np.cos(np.outer(t, w) + phase), acc_bound,
                             0.0, self.speed_check_horizon, step)


class PathReference:
    """Samples p_d(t), p_d_dot(t), p_d_ddot(t) (NED).  Stateless apart from the current path."""

    def __init__(self, config: PathReferenceConfig) -> None:
        self.config = config
        # per NED axis: (origin, velocity, amplitude, frequency, phase) of the parametric reference
        self._axes = tuple(zip(config.origin, config.velocity, config.amplitude, config.frequency, config.phase))
        self._knots: tuple[float, ...] = ()
        self._points: tuple[tuple[float, float, float], ...] = ()
        self._tangents: tuple[tuple[float, float, float], ...] = ()
        if config.kind == "path":
            try:
                self.set_path(config.waypoints)
            except MessageRejected as exc:
                raise ParameterError(f"parameter 'reference.waypoints': {exc}") from None

    def reset(self) -> None:
        """Restore the configured path (a path received at run time is dropped)."""
        if self.config.kind == "path":
            self.set_path(self.config.waypoints)

    def set_path(self, waypoints: Sequence[Sequence[float]], *, start_time: float | None = None) -> None:
        """Replace the waypoint path (NED points; from nav_msgs/Path via the node's conversion).

        Raises :class:`MessageRejected` (path unchanged) on fewer than two, repeated or non-finite
        points.
        """
        try:
            pts = _check_waypoints(waypoints, "path")
        except ParameterError as exc:
            raise MessageRejected(str(exc)) from None
        t0 = self.config.path_start_time if start_time is None else float(start_time)
        speed = self.config.path_speed
        knots = [t0]
        for a, b in zip(pts, pts[1:]):
            knots.append(knots[-1] + math.dist(a, b) / speed)
        n = len(pts)
        tangents = []
        for k in range(n):
            i0, i1 = max(k - 1, 0), min(k + 1, n - 1)
            dt = knots[i1] - knots[i0]
            tangents.append(tuple((pts[i1][j] - pts[i0][j]) / dt for j in range(3)))
        previous = (self._knots, self._points, self._tangents)
        self._knots = tuple(knots)
        self._points = pts
        self._tangents = tuple(tangents)  # type: ignore[arg-type]
        lowest = self.path_minimum_speed()
        if not lowest > self.config.min_speed:
            self._knots, self._points, self._tangents = previous
            msg = (f"path: the speed along the waypoint curve dips to {lowest:.4g} m/s, breaking the rule "
                   f"|p_d_dot| > reference.min_speed = {self.config.min_speed} (waypoints too close at a sharp turn)")
            raise MessageRejected(msg)

    def path_minimum_speed(self) -> float:
        """Certified lower bound of the waypoint curve's speed: per segment, the sampled minimum less
        max |p_d_ddot| (at the segment's ends: it is linear in between) times half the sample step."""
        knots = self._knots
        lowest = math.inf
        for k in range(len(knots) - 1):
            a, b = knots[k], knots[k + 1]
            inner = 0.5 * (1e-9 * (b - a))
            ends = (self._path(a + inner), self._path(b - inner))
            acc = max(math.sqrt(e.x_ddot ** 2 + e.y_ddot ** 2 + e.z_ddot ** 2) for e in ends)
            n = int(SPEED_CHECK_SAMPLES_PER_RADIAN)
            for j in range(n + 1):
                s = self._path(a + inner + (b - a - 2 * inner) * j / n)
                lowest = min(lowest, math.sqrt(s.x_dot ** 2 + s.y_dot ** 2 + s.z_dot ** 2) - acc * 0.5 * (b - a) / n)
        return lowest

    def sample(self, t: float) -> PathSample:
        """Reference position, velocity and acceleration at time t (s)."""
        if not math.isfinite(t):
            msg = f"reference time {t} is not finite"
            raise MessageRejected(msg)
        if self.config.kind == "parametric":
            return self._parametric(t)
        return self._path(t)

    def _parametric(self, t: float) -> PathSample:
        pos: list[float] = []
        vel: list[float] = []
        acc: list[float] = []
        for origin, velocity, a, w, phase in self._axes:
            if a != 0.0:
                arg = w * t + phase
                s = math.sin(arg)
                pos.append(origin + velocity * t + a * s)
                vel.append(velocity + a * w * math.cos(arg))
                acc.append(-a * w * w * s)
            else:
                pos.append(origin + velocity * t)
                vel.append(velocity)
                acc.append(0.0)
        return named_tuple(PathSample, pos[0], pos[1], pos[2], vel[0], vel[1], vel[2], acc[0], acc[1], acc[2])

    def _path(self, t: float) -> PathSample:
        knots, pts, tan = self._knots, self._points, self._tangents
        if t <= knots[0] or t >= knots[-1]:
            k = 0 if t <= knots[0] else len(pts) - 1
            v = tan[k]
            dt = t - knots[k]
            return PathSample(pts[k][0] + v[0] * dt, pts[k][1] + v[1] * dt, pts[k][2] + v[2] * dt,
                              v[0], v[1], v[2], 0.0, 0.0, 0.0)
        lo, hi = 0, len(knots) - 1
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if knots[mid] <= t:
                lo = mid
            else:
                hi = mid
        h = knots[lo + 1] - knots[lo]
        s = (t - knots[lo]) / h
        s2, s3 = s * s, s * s * s
        # cubic Hermite basis and its first two derivatives in s
        h00, h10, h01, h11 = 2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, -2 * s3 + 3 * s2, s3 - s2
        d00, d10, d01, d11 = 6 * s2 - 6 * s, 3 * s2 - 4 * s + 1, -6 * s2 + 6 * s, 3 * s2 - 2 * s
        e00, e10, e01, e11 = 12 * s - 6, 6 * s - 4, -12 * s + 6, 6 * s - 2
        p0, p1, m0, m1 = pts[lo], pts[lo + 1], tan[lo], tan[lo + 1]
        out = []
        for j in range(3):
            out.append(h00 * p0[j] + h10 * h * m0[j] + h01 * p1[j] + h11 * h * m1[j])
        for j in range(3):
            out.append((d00 * p0[j] + d10 * h * m0[j] + d01 * p1[j] + d11 * h * m1[j]) / h)
        for j in range(3):
            out.append((e00 * p0[j] + e10 * h * m0[j] + e01 * p1[j] + e11 * h * m1[j]) / (h * h))
        return PathSample(*out)


# --- survey-pattern helpers: parameter sets of the reference section ------------------------------

def circle(centre: Sequence[float], radius: float, speed: float, *, clockwise: bool = True,
           start_bearing: float = 0.0, climb_rate: float = 0.0) -> dict[str, Any]:
    """Parametric reference of a horizontal circle about ``centre`` (NED x, y, z; m) at ``speed`` (m/s
    along the circle), starting at bearing ``start_bearing`` (rad, from north, clockwise seen from
    above) from the centre; ``climb_rate`` (m/s, NED z: positive descends) makes it a helix.

    Position: x = c_x + R cos(w t + b), y = c_y + R sin(w t + b), z = c_z + climb_rate t, with
    w = +-speed / R (+ clockwise in NED).
    """
    if not (radius > 0.0 and speed > 0.0):
        msg = f"circle: radius = {radius} and speed = {speed} break the rule radius > 0, speed > 0"
        raise ParameterError(msg)
    w = (1.0 if clockwise else -1.0) * speed / radius
    return {
        "reference.type": "parametric",
        "reference.origin": [float(centre[0]), float(centre[1]), float(centre[2])],
        "reference.velocity": [0.0, 0.0, float(climb_rate)],
        "reference.amplitude": [float(radius), float(radius), 0.0],
        "reference.frequency": [w, w, 0.0],
        "reference.phase": [start_bearing + 0.5 * math.pi, start_bearing, 0.0],
    }


def helix(centre: Sequence[float], radius: float, speed: float, climb_rate: float, *, clockwise: bool = True,
          start_bearing: float = 0.0) -> dict[str, Any]:
    """:func:`circle` with a constant vertical rate ``climb_rate`` (m/s, NED: positive descends)."""
    return circle(centre, radius, speed, clockwise=clockwise, start_bearing=start_bearing, climb_rate=climb_rate)


def lawnmower(start: Sequence[float], heading: float, leg_length: float, spacing: float, legs: int, speed: float,
              *, turn_points: int = 8, turn_to_starboard: bool = True) -> dict[str, Any]:
    """Waypoint reference of a lawnmower survey: ``legs`` parallel legs of ``leg_length`` m along
    ``heading`` (rad, NED), ``spacing`` m apart, joined by half circles of radius spacing / 2 drawn
    with ``turn_points`` points each, flown at ``speed`` m/s from ``start`` (NED; constant depth)."""
    if not (leg_length > 0.0 and spacing > 0.0 and legs >= 1 and speed > 0.0 and turn_points >= 2):
        msg = (f"lawnmower: leg_length = {leg_length}, spacing = {spacing}, legs = {legs}, speed = {speed}, "
               f"turn_points = {turn_points} break the rule leg_length, spacing, speed > 0, legs >= 1, "
               "turn_points >= 2")
        raise ParameterError(msg)
    along = (math.cos(heading), math.sin(heading))
    side = 1.0 if turn_to_starboard else -1.0
    across = (-side * math.sin(heading), side * math.cos(heading))   # starboard of ``heading`` (NED) when side = +1
    points: list[tuple[float, float, float]] = []
    x0, y0, z0 = float(start[0]), float(start[1]), float(start[2])
    radius = 0.5 * spacing
    for leg in range(legs):
        direction = 1.0 if leg % 2 == 0 else -1.0
        offset = leg * spacing
        base = (x0 + across[0] * offset, y0 + across[1] * offset)
        a = base if direction > 0 else (base[0] + along[0] * leg_length, base[1] + along[1] * leg_length)
        b = (a[0] + direction * along[0] * leg_length, a[1] + direction * along[1] * leg_length)
        points.append((a[0], a[1], z0))
        points.append((b[0], b[1], z0))
        if leg == legs - 1:
            break
        centre = (b[0] + across[0] * radius, b[1] + across[1] * radius)
        for j in range(1, turn_points):
            angle = math.pi * j / turn_points
            # from b (at -across) through +direction*along to the next leg's start (at +across)
            c, s_ = math.cos(angle), math.sin(angle)
            points.append((centre[0] - across[0] * radius * c + direction * along[0] * radius * s_,
                           centre[1] - across[1] * radius * c + direction * along[1] * radius * s_, z0))
    return {
        "reference.type": "path",
        "reference.waypoints": [c for p in points for c in p],
        "reference.path_speed": float(speed),
    }
