"""Fast decoding and encoding of serialized (CDR) messages of the types the lock-step loop exchanges.

rclpy turns every received message into generated Python message objects, whose constructors
and checked setters cost about 60 us for one ``nav_msgs/Odometry`` on the 2-vCPU machines this
project targets, and an Odometry reaches four nodes per control step.  The decoders here read the
same bytes with :mod:`struct` into plain attribute views (:class:`types.SimpleNamespace`) with
the field names of the message, so every ``*_from_*message`` reader of
:mod:`marine_msgs_py.conversions` takes a view exactly as it takes the message (about 6 us for
an Odometry).  Nodes subscribe raw and call :func:`decoder_for`; a type without a decoder here
goes through rclpy as before.

The encoders (``encode_*``) go the other way for the publishers of the loop: the conversions'
``serialized=True`` builders pass them the message's values and publish the bytes
(``Publisher.publish`` takes bytes), which skips building the message objects and rclpy's
conversion and serialization (about 40 us for an Odometry).  They write what rclpy writes, but
with zero padding bytes (rclpy leaves them uninitialised), so equal messages give equal bytes.

Format: the 4-byte encapsulation header then plain CDR (XCDR1) little endian, which is what
rmw_fastrtps writes on the machines we support: primitives aligned to their size relative to the
end of the header, strings as uint32 length (terminating NUL included) + bytes, sequences as
uint32 count + elements.  Any other encapsulation raises :class:`UnsupportedEncapsulation` (the
node then falls back to rclpy); truncated or malformed bytes raise
:class:`~marine_msgs_py.errors.MessageRejected`.  Arrays come back as tuples of floats.
"""

from __future__ import annotations

import struct
from collections.abc import Callable
from types import SimpleNamespace
from typing import Any

from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.timeutil import sec_nanosec_from_ns

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = [
    "CDR_LE", "DECODERS", "HEADER_SIZE", "UnsupportedEncapsulation", "aligned", "decode", "decoder_for",
    "encode_accel_stamped", "encode_clock", "encode_joint_state", "encode_odometry", "encode_twist_stamped",
    "encode_vector3_stamped", "encode_wrench_stamped", "ros_type_name",
]

#: Encapsulation identifier of plain CDR, little endian (followed by two option bytes).
CDR_LE = b"\x00\x01"
_ENCAPSULATION = CDR_LE + b"\x00\x00"
#: Bytes of the encapsulation header; CDR alignment counts from its end.
HEADER_SIZE = 4

_UINT32 = struct.Struct("<I")
_TIME = struct.Struct("<iI")
_VECTOR3 = struct.Struct("<3d")
_TWIST = struct.Struct("<6d")
_ODOMETRY_BODY = struct.Struct("<85d")   # pose 3 + 4, covariance 36, twist 6, covariance 36
_ZERO_COVARIANCE = (0.0,) * 36


class UnsupportedEncapsulation(ValueError):
    """The bytes are not little-endian plain CDR; decode them with rclpy instead."""


def aligned(pos: int, size: int) -> int:
    """``pos`` (counted from the end of the encapsulation header) rounded up to a ``size``-byte primitive's alignment.

    XCDR1 aligns a primitive to ``min(size, 8)`` bytes.  The one home of this rule: the columnar bag
    reader (:mod:`marine_bags.cdr_columns`) uses it too.
    """
    size = min(size, 8)
    return (pos + size - 1) // size * size


def _string(data: bytes, pos: int) -> tuple[str, int]:
    pos = aligned(pos, 4)
    (length,) = _UINT32.unpack_from(data, HEADER_SIZE + pos)
    start = HEADER_SIZE + pos + 4
    end = start + length
    if end > len(data):
        msg = f"string of {length} bytes runs past the end of the {len(data)}-byte message"
        raise MessageRejected(msg)
    text = data[start:end - 1].decode("utf-8") if length else ""
    return text, pos + 4 + length


def _header(data: bytes, pos: int) -> tuple[SimpleNamespace, int]:
    sec, nanosec = _TIME.unpack_from(data, HEADER_SIZE + pos)
    frame_id, pos = _string(data, pos + 8)
    return SimpleNamespace(stamp=SimpleNamespace(sec=sec, nanosec=nanosec), frame_id=frame_id), pos


def _vector3(x: float, y: float, z: float) -> SimpleNamespace:
    return SimpleNamespace(x=x, y=y, z=z)


def _double_sequence(data: bytes, pos: int) -> tuple[tuple[float, ...], int]:
    pos = aligned(pos, 4)
    (count,) = _UINT32.unpack_from(data, HEADER_SIZE + pos)
    pos += 4
    if count:
        pos = aligned(pos, 8)
        if HEADER_SIZE + pos + 8 * count > len(data):
            msg = f"sequence of {count} doubles runs past the end of the {len(data)}-byte message"
            raise MessageRejected(msg)
        values = struct.unpack_from(f"<{count}d", data, HEADER_SIZE + pos)
        return values, pos + 8 * count
    return (), pos


def _odometry(data: bytes) -> SimpleNamespace:
    header, pos = _header(data, 0)
    child_frame_id, pos = _string(data, pos)
    v = _ODOMETRY_BODY.unpack_from(data, HEADER_SIZE + aligned(pos, 8))
    pose = SimpleNamespace(position=_vector3(v[0], v[1], v[2]),
                           orientation=SimpleNamespace(x=v[3], y=v[4], z=v[5], w=v[6]))
    twist = SimpleNamespace(linear=_vector3(v[43], v[44], v[45]), angular=_vector3(v[46], v[47], v[48]))
    return SimpleNamespace(header=header, child_frame_id=child_frame_id,
                           pose=SimpleNamespace(pose=pose, covariance=v[7:43]),
                           twist=SimpleNamespace(twist=twist, covariance=v[49:85]))


def _six(data: bytes) -> tuple[SimpleNamespace, tuple[float, ...]]:
    header, pos = _header(data, 0)
    return header, _TWIST.unpack_from(data, HEADER_SIZE + aligned(pos, 8))


def _twist_stamped(data: bytes) -> SimpleNamespace:
    header, v = _six(data)
    return SimpleNamespace(header=header, twist=SimpleNamespace(linear=_vector3(*v[0:3]), angular=_vector3(*v[3:6])))


def _accel_stamped(data: bytes) -> SimpleNamespace:
    header, v = _six(data)
    return SimpleNamespace(header=header, accel=SimpleNamespace(linear=_vector3(*v[0:3]), angular=_vector3(*v[3:6])))


def _wrench_stamped(data: bytes) -> SimpleNamespace:
    header, v = _six(data)
    return SimpleNamespace(header=header, wrench=SimpleNamespace(force=_vector3(*v[0:3]), torque=_vector3(*v[3:6])))


def _vector3_stamped(data: bytes) -> SimpleNamespace:
    header, pos = _header(data, 0)
    return SimpleNamespace(header=header, vector=_vector3(*_VECTOR3.unpack_from(data, HEADER_SIZE + aligned(pos, 8))))


def _clock(data: bytes) -> SimpleNamespace:
    sec, nanosec = _TIME.unpack_from(data, HEADER_SIZE)
    return SimpleNamespace(clock=SimpleNamespace(sec=sec, nanosec=nanosec))


def _joint_state(data: bytes) -> SimpleNamespace:
    header, pos = _header(data, 0)
    pos = aligned(pos, 4)
    (count,) = _UINT32.unpack_from(data, HEADER_SIZE + pos)
    pos += 4
    if count > len(data):
        msg = f"joint state claims {count} names in a {len(data)}-byte message"
        raise MessageRejected(msg)
    names = []
    for _ in range(count):
        name, pos = _string(data, pos)
        names.append(name)
    position, pos = _double_sequence(data, pos)
    velocity, pos = _double_sequence(data, pos)
    effort, pos = _double_sequence(data, pos)
    return SimpleNamespace(header=header, name=names, position=position, velocity=velocity, effort=effort)


#: Decoder of each supported ROS 2 type name.
DECODERS: dict[str, Callable[[bytes], SimpleNamespace]] = {
    "nav_msgs/msg/Odometry": _odometry,
    "geometry_msgs/msg/TwistStamped": _twist_stamped,
    "geometry_msgs/msg/AccelStamped": _accel_stamped,
    "geometry_msgs/msg/WrenchStamped": _wrench_stamped,
    "geometry_msgs/msg/Vector3Stamped": _vector3_stamped,
    "sensor_msgs/msg/JointState": _joint_state,
    "rosgraph_msgs/msg/Clock": _clock,
}


def ros_type_name(msg_type: Any) -> str:
    """'pkg/msg/Name' of a generated message class (its module is ``pkg.msg._name``)."""
    package = msg_type.__module__.split(".", 1)[0]
    return f"{package}/msg/{msg_type.__name__}"


def decode(type_name: str, data: bytes) -> SimpleNamespace:
    """View of serialized message ``data`` of ROS 2 type ``type_name`` (one of :data:`DECODERS`)."""
    if data[:2] != CDR_LE:
        msg = f"encapsulation {bytes(data[:2]).hex()} is not little-endian plain CDR"
        raise UnsupportedEncapsulation(msg)
    try:
        return DECODERS[type_name](data)
    except (struct.error, UnicodeDecodeError) as exc:
        msg = f"malformed {type_name} ({len(data)} bytes): {exc}"
        raise MessageRejected(msg) from exc


def decoder_for(msg_type: Any) -> Callable[[bytes], SimpleNamespace] | None:
    """``data -> view`` for the generated message class ``msg_type``, or None if it has no fast decoder."""
    name = ros_type_name(msg_type)
    if name not in DECODERS:
        return None
    return lambda data: decode(name, data)


# --- encoders -------------------------------------------------------------------------------------

def _pad(buf: bytearray, size: int) -> None:
    """Zero bytes up to the next multiple of ``size`` (relative to the end of the encapsulation header)."""
    buf += bytes(-(len(buf) - HEADER_SIZE) % size)


def _put_string(buf: bytearray, text: str) -> None:
    data = text.encode("utf-8").partition(b"\x00")[0]   # a C string, as rclpy sends it
    _pad(buf, 4)
    buf += _UINT32.pack(len(data) + 1)
    buf += data
    buf += b"\x00"


def _put_time(buf: bytearray, stamp_ns: int) -> None:
    buf += _TIME.pack(*sec_nanosec_from_ns(stamp_ns))


def _start(stamp_ns: int, frame_id: str) -> bytearray:
    """Encapsulation header and std_msgs/Header."""
    buf = bytearray(_ENCAPSULATION)
    _put_time(buf, stamp_ns)
    _put_string(buf, frame_id)
    return buf


def _put_double_sequence(buf: bytearray, values: tuple[float, ...]) -> None:
    _pad(buf, 4)
    buf += _UINT32.pack(len(values))
    if values:
        _pad(buf, 8)
        buf += struct.pack(f"<{len(values)}d", *values)


def encode_odometry(stamp_ns: int, frame_id: str, child_frame_id: str, position: tuple[float, float, float],
                    orientation_xyzw: tuple[float, float, float, float], linear: tuple[float, float, float],
                    angular: tuple[float, float, float], pose_covariance: tuple[float, ...] = _ZERO_COVARIANCE,
                    twist_covariance: tuple[float, ...] = _ZERO_COVARIANCE) -> bytes:
    """nav_msgs/Odometry (quaternion in the message's x, y, z, w order; covariances of 36)."""
    buf = _start(stamp_ns, frame_id)
    _put_string(buf, child_frame_id)
    _pad(buf, 8)
    buf += _ODOMETRY_BODY.pack(*position, *orientation_xyzw, *pose_covariance, *linear, *angular, *twist_covariance)
    return bytes(buf)


def _encode_six(stamp_ns: int, frame_id: str, first: tuple[float, float, float],
                second: tuple[float, float, float]) -> bytes:
    buf = _start(stamp_ns, frame_id)
    _pad(buf, 8)
    buf += _TWIST.pack(*first, *second)
    return bytes(buf)


def encode_twist_stamped(stamp_ns: int, frame_id: str, linear: tuple[float, float, float],
                         angular: tuple[float, float, float]) -> bytes:
    """geometry_msgs/TwistStamped."""
    return _encode_six(stamp_ns, frame_id, linear, angular)


def encode_accel_stamped(stamp_ns: int, frame_id: str, linear: tuple[float, float, float],
                         angular: tuple[float, float, float]) -> bytes:
    """geometry_msgs/AccelStamped."""
    return _encode_six(stamp_ns, frame_id, linear, angular)


def encode_wrench_stamped(stamp_ns: int, frame_id: str, force: tuple[float, float, float],
                          torque: tuple[float, float, float]) -> bytes:
    """geometry_msgs/WrenchStamped."""
    return _encode_six(stamp_ns, frame_id, force, torque)


def encode_vector3_stamped(stamp_ns: int, frame_id: str, vector: tuple[float, float, float]) -> bytes:
    """geometry_msgs/Vector3Stamped."""
    buf = _start(stamp_ns, frame_id)
    _pad(buf, 8)
    buf += _VECTOR3.pack(*vector)
    return bytes(buf)


def encode_joint_state(stamp_ns: int, frame_id: str, names: tuple[str, ...], position: tuple[float, ...],
                       velocity: tuple[float, ...], effort: tuple[float, ...]) -> bytes:
    """sensor_msgs/JointState."""
    buf = _start(stamp_ns, frame_id)
    _pad(buf, 4)
    buf += _UINT32.pack(len(names))
    for name in names:
        _put_string(buf, name)
    for values in (position, velocity, effort):
        _put_double_sequence(buf, values)
    return bytes(buf)


def encode_clock(stamp_ns: int) -> bytes:
    """rosgraph_msgs/Clock."""
    buf = bytearray(_ENCAPSULATION)
    _put_time(buf, stamp_ns)
    return bytes(buf)
