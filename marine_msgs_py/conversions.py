"""numpy/tuple <-> message converters for the standard types of docs/CONVENTIONS.md, with input validation.

Every ``*_from_*message`` reader checks what a core must never see: NaN/Inf, wrong frames,
non-unit quaternions, covariances that are not symmetric positive semidefinite (all zeros, "unknown",
is allowed), wrong sizes or unknown names.  It raises :class:`MessageRejected` with a
reason; nodes count and report it and keep their last valid input.

Every builder (``*_from_*`` returning a message) takes ``serialized=True`` to return the same
message as CDR bytes instead (:mod:`marine_msgs_py.cdr` encoders; ``Publisher.publish`` takes
them): the lock-step publishers use it, as it skips rclpy's message objects and serializer.

The ``*_as_read`` functions give, without building a message, what a reader returns for the
message a builder makes of the same values (the in-process chain uses them): a float64 field, in
a message object or in CDR bytes, carries its float exactly, and the NED/FRD <-> ENU/FLU maps only
swap and negate, which is exact both ways; the one arithmetic on the way, the attitude through the
ENU/FLU quaternion, is done by the same two helpers the builder and the reader call
(:func:`_enu_flu_quaternion`, :func:`_euler_ned_of_enu_flu_quaternion`), and the readers' checks
(finite values) are kept.  ``tests/test_conversions_as_read.py`` compares them bit for bit with the
message and CDR round trips.

Over 400 lines on purpose: the one home of every frame conversion of those types (builder,
reader and as-read path of each type side by side, sharing the frame and quaternion helpers).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import AccelStamped, TwistStamped, Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState

from marine_msgs_py import cdr
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.frames import (
    Quaternion,
    enu_to_ned,
    euler_from_quaternion,
    flu_to_frd,
    frd_to_flu,
    ned_to_enu,
    quaternion_enu_flu_to_ned_frd,
    quaternion_from_euler,
    quaternion_ned_frd_to_enu_flu,
)
from marine_msgs_py.mathutils import require_finite
from marine_msgs_py.timeutil import NS_PER_S, sec_nanosec_from_ns
from marine_msgs_py.topics import BODY_FRAME, WORLD_FRAME

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = [
    "check_covariance", "check_frame", "clock_from_ns", "frd_from_twist_stamped", "frd_from_wrench_stamped",
    "joint_state_from_values", "joint_values_from_message", "ned6_from_reference", "ned6_from_reference_acceleration",
    "ned_frd_quaternion_of_enu_flu", "ned_from_odometry", "ned_from_reference", "ned_from_reference_acceleration",
    "ns_from_time", "odometry_from_ned", "odometry_from_state5", "odometry_from_state6",
    "reference6_acceleration_as_read", "reference6_acceleration_from_ned", "reference6_as_read",
    "reference6_odometry_from_ned", "reference_acceleration_as_read", "reference_acceleration_from_ned",
    "reference_as_read", "reference_messages_from_ned", "reference_odometry_from_ned", "state5_as_read",
    "state5_from_odometry", "state6_as_read", "state6_from_odometry", "time_from_ns", "twist_stamped_from_frd",
    "values_from_vector3_stamped", "vector3_stamped_from_values", "wrench_stamped_from_frd",
]

#: (x, y, z) of a vector in the frame a function names.
Vec3 = tuple[float, float, float]

QUATERNION_NORM_TOLERANCE = 1e-3
#: Relative tolerance of the covariance checks (symmetry, smallest eigenvalue).
COVARIANCE_TOLERANCE = 1e-9


def time_from_ns(ns: int) -> Time:
    """Integer nanoseconds -> builtin_interfaces/Time."""
    sec, nanosec = sec_nanosec_from_ns(ns)
    return Time(sec=sec, nanosec=nanosec)


def ns_from_time(stamp: Time) -> int:
    """builtin_interfaces/Time -> integer nanoseconds."""
    return stamp.sec * NS_PER_S + stamp.nanosec


def clock_from_ns(stamp_ns: int, *, serialized: bool = False) -> Clock | bytes:
    """rosgraph_msgs/Clock of sim time ``stamp_ns``."""
    if serialized:
        return cdr.encode_clock(stamp_ns)
    return Clock(clock=time_from_ns(stamp_ns))


def check_frame(actual: str, expected: str, what: str) -> None:
    """MessageRejected unless a message's frame id is the one its reader expects."""
    if actual != expected:
        msg = f"{what} has frame_id '{actual}', expected '{expected}'"
        raise MessageRejected(msg)


def check_covariance(values: Sequence[float], what: str, size: int = 6) -> None:
    """Raise MessageRejected unless ``values`` is a symmetric positive semidefinite size x size matrix
    (row-major), or all zeros (unknown, REP 145)."""
    if len(values) == size * size and not any(values):
        return   # unknown (all zeros): the common case, decided without numpy
    m = np.asarray(values, dtype=float)
    if m.shape != (size * size,):
        msg = f"{what} has {m.size} values, expected {size * size}"
        raise MessageRejected(msg)
    if not np.isfinite(m).all():
        msg = f"{what} contains a non-finite value"
        raise MessageRejected(msg)
    m = m.reshape(size, size)
    scale = max(1.0, float(np.abs(m).max()))
    if float(np.abs(m - m.T).max()) > COVARIANCE_TOLERANCE * scale:
        msg = f"{what} is not symmetric"
        raise MessageRejected(msg)
    smallest = float(np.linalg.eigvalsh(m).min())
    if smallest < -COVARIANCE_TOLERANCE * scale:
        msg = f"{what} is not positive semidefinite (smallest eigenvalue {smallest:.6g})"
        raise MessageRejected(msg)


# --- Odometry ---------------------------------------------------------------------------------

def odometry_from_ned(
    stamp_ns: int,
    position_ned: Sequence[float],
    euler_ned: Sequence[float],
    linear_frd: Sequence[float],
    angular_frd: Sequence[float],
    *,
    frame_id: str = WORLD_FRAME,
    child_frame_id: str = BODY_FRAME,
    serialized: bool = False,
) -> Odometry | bytes:
    """Odometry with pose in ENU ``map`` and twist in FLU ``base_link`` from NED/FRD values."""
    return _odometry(stamp_ns, frame_id, child_frame_id, ned_to_enu(position_ned), _enu_flu_quaternion(*euler_ned),
                     frd_to_flu(linear_frd), frd_to_flu(angular_frd), serialized)


def _enu_flu_quaternion(roll: float, pitch: float, yaw: float) -> tuple[float, float, float, float]:
    """(w, x, y, z) of the ENU/FLU attitude an Odometry carries for NED/FRD zyx Euler angles."""
    return quaternion_ned_frd_to_enu_flu(quaternion_from_euler(roll, pitch, yaw))


def _euler_ned_of_enu_flu_quaternion(w: float, x: float, y: float, z: float, what: str) -> tuple[float, float, float]:
    """NED/FRD zyx Euler angles of a message's ENU/FLU quaternion (normalised first); MessageRejected
    unless its norm is 1 within :data:`QUATERNION_NORM_TOLERANCE`."""
    return euler_from_quaternion(ned_frd_quaternion_of_enu_flu(w, x, y, z, what))


def _euler_ned_through_enu_flu(roll: float, pitch: float, yaw: float, what: str) -> tuple[float, float, float]:
    """The NED/FRD zyx Euler angles a reader decodes from the ENU/FLU quaternion of ``(roll, pitch, yaw)``: an
    attitude's round trip through a message, without the message (the ``*_as_read`` shortcuts)."""
    w, x, y, z = _enu_flu_quaternion(roll, pitch, yaw)
    return _euler_ned_of_enu_flu_quaternion(w, x, y, z, what)


def ned_frd_quaternion_of_enu_flu(w: float, x: float, y: float, z: float, what: str) -> Quaternion:
    """The NED/FRD attitude (w, x, y, z) of a message's ENU/FLU quaternion (normalised first); MessageRejected
    unless its norm is 1 within :data:`QUATERNION_NORM_TOLERANCE`."""
    norm = math.sqrt(w * w + x * x + y * y + z * z)
    if abs(norm - 1.0) > QUATERNION_NORM_TOLERANCE:
        text = f"{what} orientation quaternion has norm {norm:.6g}, expected 1"
        raise MessageRejected(text)
    return quaternion_enu_flu_to_ned_frd((w / norm, x / norm, y / norm, z / norm))


def _odometry(stamp_ns: int, frame_id: str, child_frame_id: str, position: Vec3,
              quaternion_wxyz: Sequence[float], linear: Vec3, angular: Vec3,
              serialized: bool) -> Odometry | bytes:
    """Odometry (or its CDR bytes) with the given ENU/FLU values and zero covariances."""
    qw, qx, qy, qz = quaternion_wxyz
    if serialized:
        return cdr.encode_odometry(stamp_ns, frame_id, child_frame_id, position, (qx, qy, qz, qw), linear, angular)
    msg = Odometry()
    msg.header.stamp = time_from_ns(stamp_ns)
    msg.header.frame_id = frame_id
    msg.child_frame_id = child_frame_id
    p = msg.pose.pose.position
    p.x, p.y, p.z = position
    o = msg.pose.pose.orientation
    o.w, o.x, o.y, o.z = qw, qx, qy, qz
    t = msg.twist.twist
    t.linear.x, t.linear.y, t.linear.z = linear
    t.angular.x, t.angular.y, t.angular.z = angular
    return msg


def ned_from_odometry(
    msg: Odometry,
    *,
    frame_id: str = WORLD_FRAME,
    child_frame_id: str = BODY_FRAME,
) -> tuple[Vec3, Vec3, Vec3, Vec3]:
    """(position NED, Euler zyx in NED, linear FRD, angular FRD) of a validated Odometry."""
    check_frame(msg.header.frame_id, frame_id, "odometry")
    check_frame(msg.child_frame_id, child_frame_id, "odometry child")
    p = msg.pose.pose.position
    o = msg.pose.pose.orientation
    t = msg.twist.twist
    raw = (p.x, p.y, p.z, o.w, o.x, o.y, o.z, t.linear.x, t.linear.y, t.linear.z,
           t.angular.x, t.angular.y, t.angular.z)
    require_finite(raw, "odometry")
    euler = _euler_ned_of_enu_flu_quaternion(o.w, o.x, o.y, o.z, "odometry")
    for part, what in ((msg.pose, "odometry pose covariance"), (msg.twist, "odometry twist covariance")):
        covariance = getattr(part, "covariance", None)    # absent in column views of bags (evaluation)
        if covariance is not None:
            check_covariance(covariance, what)
    return (
        enu_to_ned((p.x, p.y, p.z)),
        euler,
        flu_to_frd((t.linear.x, t.linear.y, t.linear.z)),
        flu_to_frd((t.angular.x, t.angular.y, t.angular.z)),
    )


def odometry_from_state5(stamp_ns: int, state: Sequence[float], *, frame_id: str = WORLD_FRAME,
                             child_frame_id: str = BODY_FRAME, serialized: bool = False) -> Odometry | bytes:
    """Odometry of a 5-DOF state [x, y, z, theta, psi, u, v, w, q, r] (roll = p = 0)."""
    return odometry_from_ned(
        stamp_ns,
        state[0:3],
        (0.0, state[3], state[4]),
        state[5:8],
        (0.0, state[8], state[9]),
        frame_id=frame_id,
        child_frame_id=child_frame_id,
        serialized=serialized,
    )


def state5_from_odometry(msg: Odometry, *, frame_id: str = WORLD_FRAME,
                             child_frame_id: str = BODY_FRAME) -> tuple[float, ...]:
    """5-DOF state [x, y, z, theta, psi, u, v, w, q, r] of a validated Odometry (roll dropped)."""
    pos, euler, lin, ang = ned_from_odometry(msg, frame_id=frame_id, child_frame_id=child_frame_id)
    return (*pos, euler[1], euler[2], *lin, ang[1], ang[2])


def state5_as_read(state: Sequence[float]) -> tuple[float, ...]:
    """What :func:`state5_from_odometry` returns for ``odometry_from_state5(stamp, state)``
    (message or CDR bytes), without the message (module docstring): ``state`` with theta and psi
    through the Odometry's quaternion; MessageRejected on a NaN/Inf, as the reader."""
    require_finite(state, "odometry")
    _, theta, psi = _euler_ned_through_enu_flu(0.0, state[3], state[4], "odometry")
    return (state[0], state[1], state[2], theta, psi, state[5], state[6], state[7], state[8], state[9])


def odometry_from_state6(stamp_ns: int, state: Sequence[float], *, frame_id: str = WORLD_FRAME,
                         child_frame_id: str = BODY_FRAME, serialized: bool = False) -> Odometry | bytes:
    """Odometry of a 6-DOF state [x, y, z (NED), qw, qx, qy, qz (FRD in NED), u, v, w, p, q, r (FRD)]: the
    attitude goes as a quaternion, so no Euler angle (and no pitch singularity) is on the way."""
    q = quaternion_ned_frd_to_enu_flu((state[3], state[4], state[5], state[6]))
    return _odometry(stamp_ns, frame_id, child_frame_id, ned_to_enu(state[0:3]), q, frd_to_flu(state[7:10]),
                     frd_to_flu(state[10:13]), serialized)


def state6_from_odometry(msg: Odometry, *, frame_id: str = WORLD_FRAME,
                         child_frame_id: str = BODY_FRAME) -> tuple[float, ...]:
    """The 6-DOF state of :func:`odometry_from_state6` from a validated Odometry (frames, NaN/Inf, a unit
    quaternion within :data:`QUATERNION_NORM_TOLERANCE`, covariances as :func:`ned_from_odometry`)."""
    check_frame(msg.header.frame_id, frame_id, "odometry")
    check_frame(msg.child_frame_id, child_frame_id, "odometry child")
    p = msg.pose.pose.position
    o = msg.pose.pose.orientation
    t = msg.twist.twist
    require_finite((p.x, p.y, p.z, o.w, o.x, o.y, o.z, t.linear.x, t.linear.y, t.linear.z,
                   t.angular.x, t.angular.y, t.angular.z), "odometry")
    for part, what in ((msg.pose, "odometry pose covariance"), (msg.twist, "odometry twist covariance")):
        covariance = getattr(part, "covariance", None)
        if covariance is not None:
            check_covariance(covariance, what)
    q = ned_frd_quaternion_of_enu_flu(o.w, o.x, o.y, o.z, "odometry")
    return (*enu_to_ned((p.x, p.y, p.z)), *q, *flu_to_frd((t.linear.x, t.linear.y, t.linear.z)),
            *flu_to_frd((t.angular.x, t.angular.y, t.angular.z)))


def state6_as_read(state: Sequence[float]) -> tuple[float, ...]:
    """What :func:`state6_from_odometry` returns for ``odometry_from_state6(stamp, state)``, without the
    message: the attitude through the message's quaternion (both fixed rotations and the reader's
    normalisation); the position and the twist only swap axes and negate, exactly."""
    if len(state) != 13:
        msg = f"6-DOF state has {len(state)} values, expected 13"
        raise MessageRejected(msg)
    require_finite(state, "odometry")
    w, x, y, z = quaternion_ned_frd_to_enu_flu((state[3], state[4], state[5], state[6]))
    q = ned_frd_quaternion_of_enu_flu(w, x, y, z, "odometry")
    return (state[0], state[1], state[2], *q, *state[7:13])


# --- Wrench and twist -------------------------------------------------------------------------

def wrench_stamped_from_frd(
    stamp_ns: int, force_frd: Sequence[float], torque_frd: Sequence[float], *, frame_id: str = BODY_FRAME,
    serialized: bool = False,
) -> WrenchStamped | bytes:
    """WrenchStamped in FLU ``base_link`` from FRD force (N) and torque (N m)."""
    if serialized:
        return cdr.encode_wrench_stamped(stamp_ns, frame_id, frd_to_flu(force_frd), frd_to_flu(torque_frd))
    msg = WrenchStamped()
    msg.header.stamp = time_from_ns(stamp_ns)
    msg.header.frame_id = frame_id
    f, t = msg.wrench.force, msg.wrench.torque
    f.x, f.y, f.z = frd_to_flu(force_frd)
    t.x, t.y, t.z = frd_to_flu(torque_frd)
    return msg


def frd_from_wrench_stamped(
    msg: WrenchStamped, *, frame_id: str = BODY_FRAME
) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """(force FRD, torque FRD) of a validated WrenchStamped."""
    check_frame(msg.header.frame_id, frame_id, "wrench")
    f, t = msg.wrench.force, msg.wrench.torque
    require_finite((f.x, f.y, f.z, t.x, t.y, t.z), "wrench")
    return flu_to_frd((f.x, f.y, f.z)), flu_to_frd((t.x, t.y, t.z))


def twist_stamped_from_frd(
    stamp_ns: int, linear_frd: Sequence[float], angular_frd: Sequence[float], *, frame_id: str = BODY_FRAME,
    serialized: bool = False,
) -> TwistStamped | bytes:
    """TwistStamped in FLU ``base_link`` from FRD linear and angular velocities."""
    if serialized:
        return cdr.encode_twist_stamped(stamp_ns, frame_id, frd_to_flu(linear_frd), frd_to_flu(angular_frd))
    msg = TwistStamped()
    msg.header.stamp = time_from_ns(stamp_ns)
    msg.header.frame_id = frame_id
    lin, ang = msg.twist.linear, msg.twist.angular
    lin.x, lin.y, lin.z = frd_to_flu(linear_frd)
    ang.x, ang.y, ang.z = frd_to_flu(angular_frd)
    return msg


def frd_from_twist_stamped(
    msg: TwistStamped, *, frame_id: str = BODY_FRAME
) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """(linear FRD, angular FRD) of a validated TwistStamped."""
    check_frame(msg.header.frame_id, frame_id, "twist")
    lin, ang = msg.twist.linear, msg.twist.angular
    require_finite((lin.x, lin.y, lin.z, ang.x, ang.y, ang.z), "twist")
    return flu_to_frd((lin.x, lin.y, lin.z)), flu_to_frd((ang.x, ang.y, ang.z))


# --- Vector3Stamped ---------------------------------------------------------------------------

def vector3_stamped_from_values(stamp_ns: int, values: Sequence[float], *, frame_id: str = BODY_FRAME,
                                serialized: bool = False) -> Vector3Stamped | bytes:
    """Vector3Stamped carrying three raw values (no frame rotation: the topic documents them)."""
    vector = (float(values[0]), float(values[1]), float(values[2]))
    if serialized:
        return cdr.encode_vector3_stamped(stamp_ns, frame_id, vector)
    msg = Vector3Stamped()
    msg.header.stamp = time_from_ns(stamp_ns)
    msg.header.frame_id = frame_id
    msg.vector.x, msg.vector.y, msg.vector.z = vector
    return msg


def values_from_vector3_stamped(msg: Vector3Stamped, *, frame_id: str = BODY_FRAME) -> tuple[float, float, float]:
    """The three raw values of a validated Vector3Stamped."""
    check_frame(msg.header.frame_id, frame_id, "vector")
    v = (msg.vector.x, msg.vector.y, msg.vector.z)
    require_finite(v, "vector")
    return v


# --- JointState -------------------------------------------------------------------------------

def joint_state_from_values(
    stamp_ns: int,
    names: Sequence[str],
    *,
    positions: Sequence[float] = (),
    velocities: Sequence[float] = (),
    efforts: Sequence[float] = (),
    frame_id: str = "",
    serialized: bool = False,
) -> JointState | bytes:
    """JointState with the given names and fields (empty fields stay empty, as REP 105 allows)."""
    position = [float(x) for x in positions]
    velocity = [float(x) for x in velocities]
    effort = [float(x) for x in efforts]
    if serialized:
        return cdr.encode_joint_state(stamp_ns, frame_id, tuple(names), tuple(position), tuple(velocity), tuple(effort))
    msg = JointState()
    msg.header.stamp = time_from_ns(stamp_ns)
    msg.header.frame_id = frame_id
    msg.name = list(names)
    msg.position = position
    msg.velocity = velocity
    msg.effort = effort
    return msg


def joint_values_from_message(msg: JointState, field: str, names: Sequence[str]) -> dict[str, float]:
    """Values of ``field`` ('position', 'velocity' or 'effort') for the joints present in ``names``.

    Every name in the message must be known and appear once; the field must have one value per
    name; values must be finite.  Joints of ``names`` absent from the message are absent from the
    result (a partial command), so the caller decides what a missing joint means.
    """
    values = list(getattr(msg, field))
    if len(values) != len(msg.name):
        text = f"joint state '{field}' has {len(values)} values for {len(msg.name)} names"
        raise MessageRejected(text)
    known = set(names)
    out: dict[str, float] = {}
    for name, value in zip(msg.name, values):
        if name not in known:
            text = f"joint state names unknown joint '{name}' (expected some of {list(names)})"
            raise MessageRejected(text)
        if name in out:
            text = f"joint state names '{name}' twice"
            raise MessageRejected(text)
        if not math.isfinite(value):
            text = f"joint state '{field}' of '{name}' is not finite ({value})"
            raise MessageRejected(text)
        out[name] = float(value)
    return out


# --- Reference (desired pose, velocity, acceleration) ---------------------------------------

def _euler_rates_to_enu(rates: Sequence[float]) -> tuple[float, float, float]:
    """NED Euler-angle rates (roll, pitch, yaw) -> ENU ones: ENU pitch = -theta, ENU yaw = pi/2 - psi."""
    return (rates[0], -rates[1], -rates[2])


def reference_odometry_from_ned(stamp_ns: int, eta: Sequence[float], eta_dot: Sequence[float], *,
                                world_frame: str = WORLD_FRAME, serialized: bool = False) -> Odometry | bytes:
    """``reference`` Odometry of a 5-DOF reference sample (see :func:`reference_messages_from_ned`): the 6-DOF
    one with roll 0."""
    return reference6_odometry_from_ned(stamp_ns, (eta[0], eta[1], eta[2], 0.0, eta[3], eta[4]),
                                        (eta_dot[0], eta_dot[1], eta_dot[2], 0.0, eta_dot[3], eta_dot[4]),
                                        world_frame=world_frame, serialized=serialized)


def reference_messages_from_ned(
    stamp_ns: int, eta: Sequence[float], eta_dot: Sequence[float], eta_ddot: Sequence[float], *,
    world_frame: str = WORLD_FRAME, serialized: bool = False,
) -> tuple[Odometry | bytes, AccelStamped | bytes]:
    """(``reference`` Odometry, ``reference/acceleration``) of a 5-DOF reference sample.

    eta = [x, y, z, theta, psi] (NED); eta_dot and eta_ddot are its time derivatives.  Both
    messages are in ``map``: the Odometry pose is the desired pose (ENU/FLU), its twist the desired
    world velocity (ENU) and Euler-angle rates in the ENU convention; child_frame_id is ``map``
    to say so.  The AccelStamped carries the second derivatives the same way.
    """
    reference = reference_odometry_from_ned(stamp_ns, eta, eta_dot, world_frame=world_frame, serialized=serialized)
    return reference, reference_acceleration_from_ned(stamp_ns, eta_ddot, world_frame=world_frame,
                                                      serialized=serialized)


def reference_acceleration_from_ned(stamp_ns: int, eta_ddot: Sequence[float], *, world_frame: str = WORLD_FRAME,
                                    serialized: bool = False) -> AccelStamped | bytes:
    """``reference/acceleration`` of a 5-DOF reference acceleration (see :func:`reference_messages_from_ned`):
    the 6-DOF one with roll 0."""
    return reference6_acceleration_from_ned(stamp_ns, (eta_ddot[0], eta_ddot[1], eta_ddot[2], 0.0, eta_ddot[3],
                                                       eta_ddot[4]), world_frame=world_frame, serialized=serialized)


def ned_from_reference(msg: Odometry, *, world_frame: str = WORLD_FRAME) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """(eta, eta_dot) of a validated 5-DOF ``reference`` Odometry (see :func:`reference_messages_from_ned`): the
    6-DOF reading without the roll."""
    eta, eta_dot = ned6_from_reference(msg, world_frame=world_frame)
    return (eta[0], eta[1], eta[2], eta[4], eta[5]), (eta_dot[0], eta_dot[1], eta_dot[2], eta_dot[4], eta_dot[5])


def ned_from_reference_acceleration(msg: AccelStamped, *, world_frame: str = WORLD_FRAME) -> tuple[float, ...]:
    """eta_ddot of a validated 5-DOF ``reference/acceleration``: the 6-DOF reading without the roll."""
    a = ned6_from_reference_acceleration(msg, world_frame=world_frame)
    return (a[0], a[1], a[2], a[4], a[5])


def reference6_odometry_from_ned(stamp_ns: int, eta: Sequence[float], eta_dot: Sequence[float], *,
                                 world_frame: str = WORLD_FRAME, serialized: bool = False) -> Odometry | bytes:
    """``reference`` Odometry of a 6-DOF reference sample: eta = [x, y, z, phi, theta, psi] (NED, Euler
    zyx) and eta_dot, carried as the 5-DOF one (:func:`reference_messages_from_ned`) with the roll too."""
    return _odometry(stamp_ns, world_frame, world_frame, ned_to_enu(eta[0:3]),
                     _enu_flu_quaternion(eta[3], eta[4], eta[5]), ned_to_enu(eta_dot[0:3]),
                     _euler_rates_to_enu(eta_dot[3:6]), serialized)


def reference6_acceleration_from_ned(stamp_ns: int, eta_ddot: Sequence[float], *, world_frame: str = WORLD_FRAME,
                                     serialized: bool = False) -> AccelStamped | bytes:
    """``reference/acceleration`` of a 6-DOF reference acceleration (roll, pitch, yaw as Euler-angle rates)."""
    linear, angular = ned_to_enu(eta_ddot[0:3]), _euler_rates_to_enu(eta_ddot[3:6])
    if serialized:
        return cdr.encode_accel_stamped(stamp_ns, world_frame, linear, angular)
    accel = AccelStamped()
    accel.header.stamp = time_from_ns(stamp_ns)
    accel.header.frame_id = world_frame
    a = accel.accel
    a.linear.x, a.linear.y, a.linear.z = linear
    a.angular.x, a.angular.y, a.angular.z = angular
    return accel


def ned6_from_reference(msg: Odometry, *,
                        world_frame: str = WORLD_FRAME) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """(eta, eta_dot) of a validated 6-DOF ``reference`` Odometry (:func:`reference6_odometry_from_ned`);
    the angles come back through the quaternion (yaw in [-pi, pi])."""
    pos, euler, _, _ = ned_from_odometry(msg, frame_id=world_frame, child_frame_id=world_frame)
    t = msg.twist.twist
    vel = enu_to_ned((t.linear.x, t.linear.y, t.linear.z))
    rates = _euler_rates_to_enu((t.angular.x, t.angular.y, t.angular.z))  # the map is self-inverse
    return (*pos, *euler), (*vel, *rates)


def ned6_from_reference_acceleration(msg: AccelStamped, *, world_frame: str = WORLD_FRAME) -> tuple[float, ...]:
    """eta_ddot (6) of a validated 6-DOF ``reference/acceleration``."""
    check_frame(msg.header.frame_id, world_frame, "reference acceleration")
    a = msg.accel
    raw = (a.linear.x, a.linear.y, a.linear.z, a.angular.x, a.angular.y, a.angular.z)
    require_finite(raw, "reference acceleration")
    return (*enu_to_ned(raw[0:3]), *_euler_rates_to_enu(raw[3:6]))


def reference6_as_read(eta: Sequence[float], eta_dot: Sequence[float]) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """What :func:`ned6_from_reference` returns for ``reference6_odometry_from_ned(stamp, eta, eta_dot)``,
    without the message: the angles through the quaternion, the rest as given; MessageRejected on a NaN/Inf
    or a wrong size."""
    if len(eta) != 6 or len(eta_dot) != 6:
        msg = f"6-DOF reference has {len(eta)} + {len(eta_dot)} values, expected 6 + 6"
        raise MessageRejected(msg)
    require_finite(eta, "odometry")           # eta first: the first NaN/Inf of (*eta, *eta_dot), no tuple built
    require_finite(eta_dot, "odometry")
    euler = _euler_ned_through_enu_flu(eta[3], eta[4], eta[5], "odometry")
    return (eta[0], eta[1], eta[2], *euler), tuple(eta_dot)


def reference6_acceleration_as_read(eta_ddot: Sequence[float]) -> tuple[float, ...]:
    """What :func:`ned6_from_reference_acceleration` returns for the message of ``eta_ddot``: the same six
    values; MessageRejected on a NaN/Inf or a wrong size."""
    if len(eta_ddot) != 6:
        msg = f"6-DOF reference acceleration has {len(eta_ddot)} values, expected 6"
        raise MessageRejected(msg)
    require_finite(eta_ddot, "reference acceleration")
    return tuple(eta_ddot)


def reference_as_read(eta: Sequence[float], eta_dot: Sequence[float]) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """What :func:`ned_from_reference` returns for ``reference_odometry_from_ned(stamp, eta, eta_dot)``,
    without the message (module docstring): eta with theta and psi through the quaternion, eta_dot
    as given; MessageRejected on a NaN/Inf."""
    require_finite(eta, "odometry")           # eta first: the first NaN/Inf of (*eta, *eta_dot), no tuple built
    require_finite(eta_dot, "odometry")
    _, theta, psi = _euler_ned_through_enu_flu(0.0, eta[3], eta[4], "odometry")
    return (eta[0], eta[1], eta[2], theta, psi), (eta_dot[0], eta_dot[1], eta_dot[2], eta_dot[3], eta_dot[4])


def reference_acceleration_as_read(eta_ddot: Sequence[float]) -> tuple[float, ...]:
    """What :func:`ned_from_reference_acceleration` returns for the ``reference/acceleration`` of
    ``eta_ddot`` (:func:`reference_messages_from_ned`): the same five values; MessageRejected on a NaN/Inf."""
    require_finite(eta_ddot, "reference acceleration")
    return (eta_ddot[0], eta_ddot[1], eta_ddot[2], eta_ddot[3], eta_ddot[4])
