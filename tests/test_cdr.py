"""marine_msgs_py.cdr: the fast decoders read rclpy's serialized bytes field for field like rclpy does."""

from __future__ import annotations

import math
import struct
from typing import Any

import pytest
from geometry_msgs.msg import AccelStamped, TwistStamped, Vector3Stamped, WrenchStamped
from hypothesis import given, settings
from hypothesis import strategies as st
from nav_msgs.msg import Odometry, Path
from rclpy.serialization import deserialize_message, serialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState

from marine_msgs_py.cdr import DECODERS, UnsupportedEncapsulation, decode, decoder_for, ros_type_name
from marine_msgs_py.conversions import state5_from_odometry
from marine_msgs_py.errors import MessageRejected

TYPES = (Odometry, TwistStamped, AccelStamped, WrenchStamped, Vector3Stamped, JointState, Clock)

doubles = st.floats(allow_nan=True, allow_infinity=True, width=64)
texts = st.text(max_size=12)   # any unicode: lengths shift every later field's alignment


def _fields(msg: Any) -> Any:
    """Nested plain values of a message or a view (floats compared by their bits, so NaN == NaN)."""
    if isinstance(msg, float):
        return struct.pack("<d", msg)
    if isinstance(msg, (str, int)):
        return msg
    if hasattr(msg, "get_fields_and_field_types"):
        return {k: _fields(getattr(msg, k)) for k in msg.get_fields_and_field_types()}
    if hasattr(msg, "__dict__"):
        return {k: _fields(v) for k, v in vars(msg).items()}
    return [_fields(float(v) if not isinstance(v, str) else v) for v in msg]


def _fill(msg: Any, draw: Any) -> Any:
    """Every field of ``msg`` from hypothesis (recursively)."""
    for name, kind in msg.get_fields_and_field_types().items():
        value = getattr(msg, name)
        if hasattr(value, "get_fields_and_field_types"):
            _fill(value, draw)
        elif kind == "string":
            setattr(msg, name, draw(texts))
        elif kind == "double":
            setattr(msg, name, draw(doubles))
        elif kind == "int32":
            setattr(msg, name, draw(st.integers(-2**31, 2**31 - 1)))
        elif kind == "uint32":
            setattr(msg, name, draw(st.integers(0, 2**32 - 1)))
        elif kind.startswith("double["):
            setattr(msg, name, [draw(doubles) for _ in range(len(value))])
        elif kind == "sequence<double>":
            setattr(msg, name, draw(st.lists(doubles, max_size=5)))
        elif kind == "sequence<string>":
            setattr(msg, name, draw(st.lists(texts, max_size=5)))
        else:
            raise AssertionError(f"unhandled field type {kind}")
    return msg


def test_every_decoder_is_named_after_its_type() -> None:
    assert sorted(DECODERS) == sorted(ros_type_name(t) for t in TYPES)
    assert decoder_for(Path) is None


@pytest.mark.parametrize("msg_type", TYPES, ids=lambda t: t.__name__)
@settings(max_examples=150, deadline=None)
@given(data=st.data())
def test_decode_equals_rclpy(msg_type: Any, data: Any) -> None:
    msg = _fill(msg_type(), data.draw)
    raw = serialize_message(msg)
    view = decoder_for(msg_type)(raw)
    assert _fields(view) == _fields(deserialize_message(raw, msg_type))


def test_conversions_read_a_view_as_the_message() -> None:
    from marine_msgs_py.conversions import odometry_from_state5
    msg = odometry_from_state5(1_234_567_890, (1.0, -2.0, 3.0, 0.1, -0.2, 1.5, 0.01, -0.02, 0.03, -0.04))
    msg.pose.covariance[0] = 0.5
    view = decode("nav_msgs/msg/Odometry", serialize_message(msg))
    assert state5_from_odometry(view) == state5_from_odometry(msg)


def test_truncated_bytes_are_rejected_not_misread() -> None:
    js = JointState(name=["fin1", "fin2"], position=[0.1, 0.2], effort=[1.0])
    raw = serialize_message(js)
    parsed = []
    for cut in range(4, len(raw)):
        try:
            view = decode("sensor_msgs/msg/JointState", raw[:cut])
        except MessageRejected:
            continue
        parsed.append(cut)   # only a cut into the bytes rclpy leaves after the message may parse, and then fully
        assert _fields(view) == _fields(js)
    assert len(parsed) <= 8 and all(cut > parsed[0] for cut in parsed[1:])
    raw = serialize_message(Odometry())
    with pytest.raises(MessageRejected, match="malformed"):
        decode("nav_msgs/msg/Odometry", raw[:100])


def test_a_huge_claimed_length_is_rejected() -> None:
    raw = bytearray(serialize_message(JointState(name=["a"])))
    struct.pack_into("<I", raw, 4 + 16, 2**31)          # the name count, after stamp and frame_id ""
    with pytest.raises(MessageRejected):
        decode("sensor_msgs/msg/JointState", bytes(raw))


def test_other_encapsulations_are_left_to_rclpy() -> None:
    raw = bytearray(serialize_message(Vector3Stamped()))
    raw[1] = 0   # big-endian CDR
    with pytest.raises(UnsupportedEncapsulation):
        decode("geometry_msgs/msg/Vector3Stamped", bytes(raw))


def test_nan_survives_decoding_so_validation_sees_it() -> None:
    w = WrenchStamped()
    w.wrench.torque.z = math.nan
    view = decode("geometry_msgs/msg/WrenchStamped", serialize_message(w))
    assert math.isnan(view.wrench.torque.z)


# --- encoders: every builder's serialized=True bytes are the message rclpy would publish ---------

stamps = st.integers(0, 2**31 * 10**9 - 1)
finite = st.floats(allow_nan=False, allow_infinity=False, width=64)   # the builders take a core's finite output
triples = st.tuples(finite, finite, finite)
names = st.lists(texts, max_size=5)


def _builders(draw: Any) -> list[tuple[str, Any, tuple[Any, ...], dict[str, Any]]]:
    from marine_msgs_py import conversions as c
    stamp, frame = draw(stamps), draw(texts)
    joints = draw(names)
    sequences = [tuple(draw(st.lists(doubles, min_size=n, max_size=n))) for n in   # NaN/Inf: passed through
                 (draw(st.sampled_from([0, len(joints)])), draw(st.integers(0, 3)), len(joints))]
    return [
        ("nav_msgs/msg/Odometry", c.odometry_from_ned,
         (stamp, draw(triples), draw(triples), draw(triples), draw(triples)),
         {"frame_id": frame, "child_frame_id": draw(texts)}),
        ("nav_msgs/msg/Odometry", c.odometry_from_state5,
         (stamp, tuple(draw(st.lists(finite, min_size=10, max_size=10)))), {}),
        ("nav_msgs/msg/Odometry", c.reference_odometry_from_ned,
         (stamp, tuple(draw(st.lists(finite, min_size=5, max_size=5))),
          tuple(draw(st.lists(finite, min_size=5, max_size=5)))), {}),
        ("geometry_msgs/msg/WrenchStamped", c.wrench_stamped_from_frd, (stamp, draw(triples), draw(triples)),
         {"frame_id": frame}),
        ("geometry_msgs/msg/TwistStamped", c.twist_stamped_from_frd, (stamp, draw(triples), draw(triples)),
         {"frame_id": frame}),
        ("geometry_msgs/msg/Vector3Stamped", c.vector3_stamped_from_values, (stamp, draw(triples)),
         {"frame_id": frame}),
        ("sensor_msgs/msg/JointState", c.joint_state_from_values, (stamp, joints),
         {"positions": sequences[0], "velocities": sequences[1], "efforts": sequences[2], "frame_id": frame}),
        ("rosgraph_msgs/msg/Clock", c.clock_from_ns, (stamp,), {}),
        ("geometry_msgs/msg/AccelStamped", _reference_acceleration,
         (stamp, *(tuple(draw(st.lists(finite, min_size=5, max_size=5))) for _ in range(3))), {}),
    ]


def _reference_acceleration(*args: Any, **kwargs: Any) -> Any:
    """The AccelStamped of ``reference_messages_from_ned`` (its Odometry goes the way of the others)."""
    from marine_msgs_py.conversions import reference_messages_from_ned
    return reference_messages_from_ned(*args, **kwargs)[1]


@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_serialized_builders_write_the_message_rclpy_writes_with_zero_padding(data: Any) -> None:
    for type_name, build, args, kwargs in _builders(data.draw):
        msg = build(*args, **kwargs)
        raw = build(*args, **kwargs, serialized=True)
        assert isinstance(raw, bytes) and raw[:4] == b"\x00\x01\x00\x00"
        reference = serialize_message(msg)     # rclpy: same field bytes, padding left uninitialised
        delivered = _fields(deserialize_message(reference, type(msg)))   # what a subscriber of msg gets
        assert _fields(deserialize_message(raw, type(msg))) == delivered, build.__name__
        assert _fields(decode(type_name, raw)) == delivered, build.__name__
        assert len(raw) <= len(reference)
        assert all(ours == theirs or ours == 0 for ours, theirs in zip(raw, reference)), build.__name__


def test_serialized_builders_reject_a_negative_stamp_like_the_message_builders() -> None:
    from marine_msgs_py.conversions import clock_from_ns, twist_stamped_from_frd
    for serialized in (False, True):
        with pytest.raises(MessageRejected, match="negative"):
            twist_stamped_from_frd(-1, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), serialized=serialized)
        with pytest.raises(MessageRejected, match="negative"):
            clock_from_ns(-5, serialized=serialized)
