"""Reference trajectories of seed 002 section 4 with analytic first and second derivatives.

Two kinds, chosen by ``reference.type``:

* ``parametric``: per NED axis i, p_i(t) = origin_i + velocity_i t + amplitude_i sin(frequency_i t
  + phase_i).  Case 1 (x_d = 1.2 t, y_d = 10, z_d = 20): origin [0, 10, 20], velocity [1.2, 0, 0].
  Case 2 (x_d = 1.5 t, y_d = 20 sin(0.023562 t), z_d = 10 + 9 t / 120): origin [0, 0, 10],
  velocity [1.5, 0, 0.075], amplitude [0, 20, 0], frequency [0, 0.023562, 0].
* ``path``: a list of NED waypoints (parameter ``reference.waypoints`` as a flat list x0 y0 z0
  x1 ..., or a nav_msgs/Path converted by the node and given to :meth:`XAUVReference.set_path`),
  passed at constant nominal speed ``reference.path_speed``: waypoint k is reached at the time
  t_k = t_start + (chord length up to k) / speed, and between waypoints the position is a cubic
  Hermite curve with Catmull-Rom tangents (continuous position and velocity, piecewise-linear
  acceleration; the end tangents are one-sided differences).  Before t_start the reference
  waits at the first waypoint moving along the first tangent (so the path tangent is defined);
  after the last waypoint it continues along the last tangent at constant velocity.

No rclpy here.  The guidance node samples :meth:`XAUVReference.sample` at each odometry stamp.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.parameters import ParameterSpec, check_positive, resolve_parameters, vector_parameter
from marine_msgs_py.serret_frenet import PathSample

__all__ = ["REFERENCE_PARAMETERS", "REFERENCE_TYPES", "XAUVReference", "XAUVReferenceConfig"]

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
)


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
class XAUVReferenceConfig:
    """Validated reference parameters."""

    PARAMETERS = REFERENCE_PARAMETERS

    kind: str
    origin: tuple[float, float, float]
    velocity: tuple[float, float, float]
    amplitude: tuple[float, float, float]
    frequency: tuple[float, float, float]
    phase: tuple[float, float, float]
    waypoints: tuple[tuple[float, float, float], ...]
    path_speed: float
    path_start_time: float

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> XAUVReferenceConfig:
        """Build from a flat parameter mapping; refuses invalid values naming the rule."""
        p = resolve_parameters(REFERENCE_PARAMETERS, given)
        kind = p["reference.type"]
        if kind not in REFERENCE_TYPES:
            msg = f"parameter 'reference.type' = {kind!r} breaks the rule reference.type in {REFERENCE_TYPES}"
            raise ParameterError(msg)
        flat = p["reference.waypoints"]
        if len(flat) % 3 != 0:
            msg = f"parameter 'reference.waypoints' has {len(flat)} values, not a multiple of 3"
            raise ParameterError(msg)
        points = [flat[i:i + 3] for i in range(0, len(flat), 3)]
        waypoints = _check_waypoints(points, "parameter 'reference.waypoints'") if kind == "path" else tuple(
            (float(q[0]), float(q[1]), float(q[2])) for q in points)
        speed = p["reference.path_speed"]
        if kind == "path":
            check_positive("reference.path_speed", speed)
        cfg = cls(
            kind=kind,
            origin=vector_parameter(p, "reference.origin", ("x", "y", "z"), broadcast=False),
            velocity=vector_parameter(p, "reference.velocity", ("x", "y", "z"), broadcast=False),
            amplitude=vector_parameter(p, "reference.amplitude", ("x", "y", "z"), broadcast=False),
            frequency=vector_parameter(p, "reference.frequency", ("x", "y", "z"), broadcast=False),
            phase=vector_parameter(p, "reference.phase", ("x", "y", "z"), broadcast=False),
            waypoints=waypoints,
            path_speed=speed,
            path_start_time=p["reference.path_start_time"],
        )
        if kind == "parametric":
            # The path tangent must exist at every time: U_p > 0 (eq. (12) divides by it).
            vx, vy, vz = cfg.velocity
            if math.sqrt(vx * vx + vy * vy + vz * vz) <= sum(
                    abs(a * w) for a, w in zip(cfg.amplitude, cfg.frequency)):
                msg = ("parameters 'reference.velocity', 'reference.amplitude', 'reference.frequency' break "
                       "the rule |velocity| > sum |amplitude_i frequency_i| (U_p > 0 at every time)")
                raise ParameterError(msg)
        return cfg


class XAUVReference:
    """Samples p_d(t), p_d_dot(t), p_d_ddot(t) (NED).  Stateless apart from the current path."""

    def __init__(self, config: XAUVReferenceConfig) -> None:
        self.config = config
        self._knots: tuple[float, ...] = ()
        self._points: tuple[tuple[float, float, float], ...] = ()
        self._tangents: tuple[tuple[float, float, float], ...] = ()
        if config.kind == "path":
            self.set_path(config.waypoints)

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
        self._knots = tuple(knots)
        self._points = pts
        self._tangents = tuple(tangents)  # type: ignore[arg-type]

    def sample(self, t: float) -> PathSample:
        """Reference position, velocity and acceleration at time t (s)."""
        if not math.isfinite(t):
            msg = f"reference time {t} is not finite"
            raise MessageRejected(msg)
        if self.config.kind == "parametric":
            return self._parametric(t)
        return self._path(t)

    def _parametric(self, t: float) -> PathSample:
        c = self.config
        pos = [0.0, 0.0, 0.0]
        vel = [0.0, 0.0, 0.0]
        acc = [0.0, 0.0, 0.0]
        for i in range(3):
            a, w = c.amplitude[i], c.frequency[i]
            pos[i] = c.origin[i] + c.velocity[i] * t
            vel[i] = c.velocity[i]
            if a != 0.0:
                arg = w * t + c.phase[i]
                s, co = math.sin(arg), math.cos(arg)
                pos[i] += a * s
                vel[i] += a * w * co
                acc[i] = -a * w * w * s
        return PathSample(pos[0], pos[1], pos[2], vel[0], vel[1], vel[2], acc[0], acc[1], acc[2])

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
