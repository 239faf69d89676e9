"""The channels of the navigation sensors and of an estimate with covariance (docs/NAVIGATION.md), on standard
messages in REP 103/105 frames; the values the cores see are NED/FRD tuples.

==================  =====================================  ===========================================
topic               message                                core value (NED / FRD)
==================  =====================================  ===========================================
``imu``             sensor_msgs/Imu (``frames.body``)       (stamp ns, q (w x y z), omega, f, var_att,
                                                           var_gyro, var_accel); f the specific force
``dvl``             geometry_msgs/TwistWithCovarianceStamped (stamp ns, valid, v over ground, var (3))
``pressure``        sensor_msgs/FluidPressure                (stamp ns, pressure Pa, variance Pa^2)
``position_fix``    geometry_msgs/PoseWithCovarianceStamped  (stamp ns, p, var (3))
``odometry/filtered`` nav_msgs/Odometry with covariance      the vehicle's state (state5 or state6)
==================  =====================================  ===========================================

Every decoder refuses (MessageRejected) a wrong frame, a NaN/Inf, a quaternion of norm off 1 and a covariance that
is not symmetric positive semidefinite.  A DVL sample without bottom lock is a message whose first covariance
entry is -1 (REP 145's "not available"); it decodes with ``valid`` False.  Covariances transform with the axes:
world ENU <-> NED swaps the first two axes and negates the third, body FLU <-> FRD negates the last two; the
attitude block of a pose covariance is of roll, pitch, yaw errors (as robot_localization reads it), which
FRD/NED <-> FLU/ENU keeps, negates and negates.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import FluidPressure, Imu

from marine_msgs_py.channel import Channel
from marine_msgs_py.conversions import (
    check_covariance,
    check_frame,
    ned_frd_quaternion_of_enu_flu,
    ns_from_time,
    odometry_from_state5,
    odometry_from_state6,
    state5_as_read,
    state5_from_odometry,
    state6_as_read,
    state6_from_odometry,
    time_from_ns,
)
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.frames import (
    enu_to_ned,
    flu_to_frd,
    frd_to_flu,
    ned_to_enu,
    quaternion_ned_frd_to_enu_flu,
)
from marine_msgs_py.mathutils import finite_vector, require_finite
from marine_msgs_py.topics import FrameIds

__all__ = [
    "DVL", "DVL_WATER_TRACK", "IMU", "ODOMETRY_FILTERED", "POSITION_FIX", "PRESSURE", "body_covariance", "dvl_channel",
    "filtered_odometry_channel", "imu_channel", "position_fix_channel", "pressure_channel", "water_velocity_of",
    "world_covariance",
]

IMU = "imu"
DVL = "dvl"
DVL_WATER_TRACK = "dvl/water_track"   # the body velocity through the water (a DVL's water-track mode)
PRESSURE = "pressure"
POSITION_FIX = "position_fix"
ODOMETRY_FILTERED = "odometry/filtered"

#: The frame changes as signed permutations (each its own inverse): axis i of the new frame is
#: sign[i] * axis perm[i] of the old one.  World NED <-> ENU swaps x and y and negates z; body FRD <-> FLU
#: negates y and z.
_WORLD = ((1, 0, 2), (1.0, 1.0, -1.0))
_BODY = ((0, 1, 2), (1.0, -1.0, -1.0))


def _transformed(cov: Sequence[float], *changes: tuple[tuple[int, ...], tuple[float, ...]]) -> tuple[float, ...]:
    """T C T^T of a row-major 3x3 or 6x6 covariance C, T the signed permutations ``changes`` on its 3-blocks
    (one per block): the entries moved and their signs flipped, exactly (no rounding)."""
    n = 3 * len(changes)
    if len(cov) != n * n:
        msg = f"covariance has {len(cov)} values, expected {n * n}"
        raise MessageRejected(msg)
    perm = [changes[i // 3][0][i % 3] + 3 * (i // 3) for i in range(n)]
    sign = [changes[i // 3][1][i % 3] for i in range(n)]
    return tuple(sign[i] * sign[j] * cov[perm[i] * n + perm[j]] for i in range(n) for j in range(n))


def world_covariance(cov: Sequence[float]) -> tuple[float, ...]:
    """A 3x3 world covariance NED <-> ENU, or a 6x6 pose covariance: position NED <-> ENU, then the roll, pitch,
    yaw errors of FRD in NED <-> FLU in ENU (roll kept, pitch and yaw negated: yaw_ENU = pi/2 - yaw_NED)."""
    return _transformed(cov, _WORLD, _BODY) if len(cov) == 36 else _transformed(cov, _WORLD)


def body_covariance(cov: Sequence[float]) -> tuple[float, ...]:
    """A 3x3 body covariance, or a 6x6 twist covariance (linear, angular), FRD <-> FLU."""
    return _transformed(cov, _BODY, _BODY) if len(cov) == 36 else _transformed(cov, _BODY)


def _diagonal(variances: Sequence[float], size: int) -> list[float]:
    out = [0.0] * (size * size)
    for i, v in enumerate(variances):
        out[i * size + i] = v
    return out


def _diagonal_of(cov: Sequence[float], size: int) -> tuple[float, ...]:
    return tuple(cov[i * size + i] for i in range(size))


# --- IMU ------------------------------------------------------------------------------------------

def _imu_message(stamp_ns: int, reading: Sequence[Any], body: str) -> Imu:
    _, q, omega, f, var_att, var_gyro, var_accel = reading
    msg = Imu()
    msg.header.stamp = time_from_ns(stamp_ns)
    msg.header.frame_id = body
    w, x, y, z = quaternion_ned_frd_to_enu_flu(tuple(q))
    msg.orientation.w, msg.orientation.x, msg.orientation.y, msg.orientation.z = w, x, y, z
    msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z = frd_to_flu(omega)
    msg.linear_acceleration.x, msg.linear_acceleration.y, msg.linear_acceleration.z = frd_to_flu(f)
    msg.orientation_covariance = list(body_covariance(_diagonal(var_att, 3)))    # roll, pitch, yaw errors
    msg.angular_velocity_covariance = list(body_covariance(_diagonal(var_gyro, 3)))
    msg.linear_acceleration_covariance = list(body_covariance(_diagonal(var_accel, 3)))
    return msg


def _imu_reading(msg: Imu, body: str) -> tuple[Any, ...]:
    check_frame(msg.header.frame_id, body, "imu")
    o, a, f = msg.orientation, msg.angular_velocity, msg.linear_acceleration
    require_finite((o.w, o.x, o.y, o.z, a.x, a.y, a.z, f.x, f.y, f.z), "imu")
    q = ned_frd_quaternion_of_enu_flu(o.w, o.x, o.y, o.z, "imu")
    covariances = []
    for values, what, transform in ((msg.orientation_covariance, "imu orientation covariance", body_covariance),
                                    (msg.angular_velocity_covariance, "imu angular velocity covariance",
                                     body_covariance),
                                    (msg.linear_acceleration_covariance, "imu acceleration covariance",
                                     body_covariance)):
        cov = tuple(float(v) for v in values)
        check_covariance(cov, what, 3)
        covariances.append(_diagonal_of(transform(cov), 3))
    return (ns_from_time(msg.header.stamp), q, flu_to_frd((a.x, a.y, a.z)), flu_to_frd((f.x, f.y, f.z)),
            *covariances)


def imu_channel(frames: FrameIds, topic: str = IMU) -> Channel:
    """``imu``: orientation (body FLU in world ENU), angular rate and specific force in the body frame."""
    body = frames.body
    return Channel(topic, Imu, encode=lambda stamp, reading: _imu_message(stamp, reading, body),
                   decode=lambda msg: _imu_reading(msg, body))


# --- DVL ------------------------------------------------------------------------------------------

def _dvl_covariance(variances: Sequence[float]) -> list[float]:
    """The 6x6 twist covariance (body FLU) of the FRD linear-velocity ``variances``."""
    return _diagonal(body_covariance(_diagonal(variances, 3))[::4], 6)


def _dvl_message(stamp_ns: int, reading: Sequence[Any], body: str) -> TwistWithCovarianceStamped:
    _, valid, v, var = reading
    msg = TwistWithCovarianceStamped()
    msg.header.stamp = time_from_ns(stamp_ns)
    msg.header.frame_id = body
    lin = msg.twist.twist.linear
    lin.x, lin.y, lin.z = frd_to_flu(v) if valid else (0.0, 0.0, 0.0)
    cov = _dvl_covariance(var) if valid else [0.0] * 36
    if not valid:
        cov[0] = -1.0                      # REP 145: "not available" (no bottom lock)
    msg.twist.covariance = cov
    return msg


def _dvl_reading(msg: TwistWithCovarianceStamped, body: str) -> tuple[Any, ...]:
    check_frame(msg.header.frame_id, body, "dvl")
    stamp = ns_from_time(msg.header.stamp)
    cov = tuple(float(c) for c in msg.twist.covariance)
    if cov and cov[0] == -1.0:
        return (stamp, False, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    lin = msg.twist.twist.linear
    require_finite((lin.x, lin.y, lin.z), "dvl velocity")
    check_covariance(cov, "dvl covariance")
    linear = body_covariance(tuple(cov[r * 6 + c] for r in range(3) for c in range(3)))
    return (stamp, True, flu_to_frd((lin.x, lin.y, lin.z)), _diagonal_of(linear, 3))


def _dvl_as_read(stamp_ns: int, reading: Sequence[Any]) -> tuple[Any, ...]:
    """What :func:`_dvl_reading` decodes from :func:`_dvl_message` of ``reading``, without the message: the frame
    changes only negate, so the velocity and the variances come back exactly (the same checks, the same floats)."""
    _, valid, v, var = reading
    if not valid or var[0] == -1.0:
        return (stamp_ns, False, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    require_finite(v, "dvl velocity")
    check_covariance(_dvl_covariance(var), "dvl covariance")
    return (stamp_ns, True, flu_to_frd(frd_to_flu(v)), (var[0], var[1], var[2]))


def dvl_channel(frames: FrameIds, topic: str = DVL) -> Channel:
    """``dvl``: the body velocity over ground, in the body frame (first covariance entry -1: no bottom lock); the
    same message on ``dvl/water_track`` (:data:`DVL_WATER_TRACK`): the body velocity through the water."""
    body = frames.body
    return Channel(topic, TwistWithCovarianceStamped, encode=lambda stamp, reading: _dvl_message(stamp, reading, body),
                   decode=lambda msg: _dvl_reading(msg, body), as_read=_dvl_as_read)


def water_velocity_of(reading: Sequence[Any]) -> Any:
    """(u_r, v_r, w_r) of a ``dvl/water_track`` reading (:func:`dvl_channel`), None without lock (valid false)."""
    return reading[2] if reading[1] else None


# --- pressure ---------------------------------------------------------------------------------------

def _pressure_message(stamp_ns: int, reading: Sequence[Any], body: str) -> FluidPressure:
    msg = FluidPressure()
    msg.header.stamp = time_from_ns(stamp_ns)
    msg.header.frame_id = body
    msg.fluid_pressure, msg.variance = float(reading[1]), float(reading[2])
    return msg


def _pressure_reading(msg: FluidPressure, body: str) -> tuple[Any, ...]:
    check_frame(msg.header.frame_id, body, "pressure")
    p, var = finite_vector("pressure (Pa, variance)", (msg.fluid_pressure, msg.variance), 2)
    if p <= 0.0 or var < 0.0:
        text = f"pressure {p} Pa with variance {var}: a pressure must be > 0 and a variance >= 0"
        raise MessageRejected(text)
    return (ns_from_time(msg.header.stamp), p, var)


def pressure_channel(frames: FrameIds, topic: str = PRESSURE) -> Channel:
    """``pressure``: the absolute pressure at the sensor (Pa) and its variance."""
    body = frames.body
    return Channel(topic, FluidPressure, encode=lambda stamp, reading: _pressure_message(stamp, reading, body),
                   decode=lambda msg: _pressure_reading(msg, body))


# --- position fix -----------------------------------------------------------------------------------

def _fix_message(stamp_ns: int, reading: Sequence[Any], world: str) -> PoseWithCovarianceStamped:
    _, p, var = reading
    msg = PoseWithCovarianceStamped()
    msg.header.stamp = time_from_ns(reading[0])          # the measurement time, before the release's latency
    msg.header.frame_id = world
    pos = msg.pose.pose.position
    pos.x, pos.y, pos.z = ned_to_enu(p)
    msg.pose.pose.orientation.w = 1.0                     # unknown: the attitude block of the covariance is 0
    cov = _diagonal(world_covariance(_diagonal(var, 3))[::4], 6)
    msg.pose.covariance = cov
    return msg


def _fix_reading(msg: PoseWithCovarianceStamped, world: str) -> tuple[Any, ...]:
    check_frame(msg.header.frame_id, world, "position fix")
    pos = msg.pose.pose.position
    require_finite((pos.x, pos.y, pos.z), "position fix")
    cov = tuple(float(c) for c in msg.pose.covariance)
    check_covariance(cov, "position fix covariance")
    position_cov = world_covariance(tuple(cov[r * 6 + c] for r in range(3) for c in range(3)))
    return (ns_from_time(msg.header.stamp), enu_to_ned((pos.x, pos.y, pos.z)), _diagonal_of(position_cov, 3))


def position_fix_channel(frames: FrameIds, topic: str = POSITION_FIX) -> Channel:
    """``position_fix``: a USBL or surface position in the world frame, stamped with its measurement time."""
    world = frames.world
    return Channel(topic, PoseWithCovarianceStamped, encode=lambda stamp, reading: _fix_message(stamp, reading, world),
                   decode=lambda msg: _fix_reading(msg, world), stamp_of=lambda reading: int(reading[0]))


# --- an estimate with covariance --------------------------------------------------------------------

def _filtered_message(stamp_ns: int, estimate: Sequence[Any], frames: FrameIds, six_dof: bool) -> Odometry:
    state, pose_cov, twist_cov = estimate
    build = odometry_from_state6 if six_dof else odometry_from_state5
    msg = build(stamp_ns, state, frame_id=frames.world, child_frame_id=frames.body)
    assert isinstance(msg, Odometry)
    msg.pose.covariance = list(world_covariance(pose_cov))
    msg.twist.covariance = list(body_covariance(twist_cov))
    return msg


def _filtered_as_read(estimate: Sequence[Any], six_dof: bool) -> tuple[float, ...]:
    state, pose_cov, twist_cov = estimate
    check_covariance(world_covariance(pose_cov), "odometry pose covariance")
    check_covariance(body_covariance(twist_cov), "odometry twist covariance")
    return state6_as_read(state) if six_dof else state5_as_read(state)


def filtered_odometry_channel(frames: FrameIds, *, six_dof: bool, topic: str = ODOMETRY_FILTERED) -> Channel:
    """``odometry/filtered``: an estimate as the vehicle's odometry (``state5`` or ``state6``) with its pose
    (position NED, attitude) and twist (body) covariances; a reader decodes the state as from ``odom``."""
    decode = state6_from_odometry if six_dof else state5_from_odometry
    world, body = frames.world, frames.body
    return Channel(topic, Odometry,
                   encode=lambda stamp, estimate: _filtered_message(stamp, estimate, frames, six_dof),
                   decode=lambda msg: decode(msg, frame_id=world, child_frame_id=body),
                   as_read=lambda stamp, estimate: _filtered_as_read(estimate, six_dof))
