"""The shared ``*_as_read`` conversions give, bit for bit, what a node reads from the message a builder makes.

The in-process runner writes them instead of building messages (a channel's ``read_back``,
docs/PIPELINE.md): here each is compared with the message-object round trip, the CDR bytes decoded by
:mod:`marine_msgs_py.cdr` and the same bytes deserialised by rclpy, on random values over many
magnitudes, signed zeros and attitudes up to the pitch singularity; and each rejects a NaN/Inf as the
reader does.  The arm's JointState channels are checked the same way in tests/vehicles/arm6/test_topics.py.
"""

from __future__ import annotations

import math
import random
import struct
from collections.abc import Sequence

import pytest
from geometry_msgs.msg import AccelStamped, WrenchStamped
from hypothesis import given, settings
from hypothesis import strategies as st
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message

from marine_msgs_py.cdr import decode
from marine_msgs_py.channels import wrench5_as_read, wrench5_from_message, wrench_message_from_5
from marine_msgs_py.conversions import (
    ned_from_reference,
    ned_from_reference_acceleration,
    odometry_from_state5,
    reference_acceleration_as_read,
    reference_as_read,
    reference_messages_from_ned,
    state5_as_read,
    state5_from_odometry,
)
from marine_msgs_py.errors import MessageRejected

ODOM, ACCEL, WRENCH = "nav_msgs/msg/Odometry", "geometry_msgs/msg/AccelStamped", "geometry_msgs/msg/WrenchStamped"


def bits(values: Sequence[float]) -> tuple[bytes, ...]:
    """Values by their IEEE bits (so -0.0 != 0.0)."""
    return tuple(struct.pack("<d", v) for v in values)


def value(rng: random.Random) -> float:
    pick = rng.random()
    if pick < 0.05:
        return rng.choice((0.0, -0.0))
    return rng.uniform(-10.0, 10.0) * 10.0 ** rng.randint(-300, 300) if pick < 0.1 else \
        rng.uniform(-10.0, 10.0) * 10.0 ** rng.randint(-12, 3)


def angle(rng: random.Random, limit: float) -> float:
    pick = rng.random()
    if pick < 0.1:
        return rng.choice((0.0, -0.0, limit, -limit, math.nextafter(limit, 0.0)))
    return rng.uniform(-limit, limit)


def random_states(n: int, seed: int) -> list[tuple[float, ...]]:
    rng = random.Random(seed)
    pitch = 0.5 * math.pi - 1e-9
    return [(value(rng), value(rng), value(rng), angle(rng, pitch), angle(rng, 4.0 * math.pi),
             *(value(rng) for _ in range(5))) for _ in range(n)]


def test_state5_as_read_equals_every_odometry_round_trip() -> None:
    for state in random_states(3000, 1):
        fast = bits(state5_as_read(state))
        data = odometry_from_state5(17, state, serialized=True)
        assert fast == bits(state5_from_odometry(odometry_from_state5(17, state)))
        assert fast == bits(state5_from_odometry(decode(ODOM, data)))
        assert fast == bits(state5_from_odometry(deserialize_message(data, Odometry)))


@settings(max_examples=300, deadline=None)
@given(st.lists(st.floats(allow_nan=False, allow_infinity=False, min_value=-1e300, max_value=1e300), min_size=10,
                max_size=10), st.floats(min_value=-1.5707, max_value=1.5707), st.floats(min_value=-1e3, max_value=1e3))
def test_state5_as_read_equals_the_cdr_round_trip_on_any_floats(values: list[float], theta: float,
                                                                    psi: float) -> None:
    state = (*values[0:3], theta, psi, *values[5:10])
    data = odometry_from_state5(3, state, serialized=True)
    assert bits(state5_as_read(state)) == bits(state5_from_odometry(decode(ODOM, data)))


def test_reference_as_read_equals_the_reference_messages_round_trip() -> None:
    for k, state in enumerate(random_states(2000, 2)):
        eta, eta_dot = state[0:5], state[5:10]
        eta_ddot = tuple(reversed(state[0:3])) + state[8:10]
        msg, accel = reference_messages_from_ned(k, eta, eta_dot, eta_ddot)
        data, accel_data = reference_messages_from_ned(k, eta, eta_dot, eta_ddot, serialized=True)
        fast = reference_as_read(eta, eta_dot)
        for read in (ned_from_reference(msg), ned_from_reference(decode(ODOM, data)),
                     ned_from_reference(deserialize_message(data, Odometry))):
            assert (bits(fast[0]), bits(fast[1])) == (bits(read[0]), bits(read[1]))
        fast_acc = bits(reference_acceleration_as_read(eta_ddot))
        assert fast_acc == bits(ned_from_reference_acceleration(accel))
        assert fast_acc == bits(ned_from_reference_acceleration(decode(ACCEL, accel_data)))
        assert fast_acc == bits(ned_from_reference_acceleration(deserialize_message(accel_data, AccelStamped)))


def test_wrench5_as_read_equals_the_wrench_round_trip() -> None:
    for k, state in enumerate(random_states(2000, 3)):
        tau = state[0:5]
        data = wrench_message_from_5(k, tau, serialized=True)
        fast = bits(wrench5_as_read(tau))
        assert fast == bits(wrench5_from_message(wrench_message_from_5(k, tau)))
        assert fast == bits(wrench5_from_message(decode(WRENCH, data)))
        assert fast == bits(wrench5_from_message(deserialize_message(data, WrenchStamped)))


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("index", [0, 3, 4, 9])
def test_as_read_rejects_what_the_readers_reject(bad: float, index: int) -> None:
    state = [0.1 * (i + 1) for i in range(10)]
    state[index] = bad
    with pytest.raises(MessageRejected, match="non-finite"):
        state5_as_read(state)
    with pytest.raises(MessageRejected, match="non-finite"):
        reference_as_read(state[0:5], state[5:10])
    with pytest.raises(MessageRejected, match="non-finite"):
        reference_acceleration_as_read(state[5:10] if index >= 5 else state[0:5])
    with pytest.raises(MessageRejected, match="non-finite"):
        wrench5_as_read(state[5:10] if index >= 5 else state[0:5])
    if index in (3, 4) and math.isinf(bad):
        return   # the builder cannot make an attitude of an infinite angle (math.cos raises)
    with pytest.raises(MessageRejected):
        state5_from_odometry(decode(ODOM, odometry_from_state5(3, state, serialized=True)))



def test_state6_round_trip_and_as_read_are_bit_identical() -> None:
    """The 6-DOF odometry (quaternion attitude) read back from the message, from its CDR bytes and by the
    as-read shortcut gives the same floats, and the attitude is the same rotation (any sign, any pitch)."""
    from marine_msgs_py.cdr import decoder_for
    from marine_msgs_py.conversions import odometry_from_state6, state6_as_read, state6_from_odometry
    from marine_msgs_py.frames import quaternion_from_euler

    rng = random.Random(6)
    for pitch in (0.3, math.pi / 2, -math.pi / 2, 2.5):
        q = quaternion_from_euler(rng.uniform(-3, 3), pitch, rng.uniform(-3, 3))
        state = (*(rng.uniform(-50, 50) for _ in range(3)), *q, *(rng.uniform(-2, 2) for _ in range(6)))
        from_msg = state6_from_odometry(odometry_from_state6(7, state))
        wire = odometry_from_state6(7, state, serialized=True)
        from_bytes = state6_from_odometry(decoder_for(Odometry)(wire))
        from_rclpy = state6_from_odometry(deserialize_message(wire, Odometry))
        assert from_msg == from_bytes == from_rclpy == state6_as_read(state)
        assert from_msg[0:3] == state[0:3] and from_msg[7:13] == state[7:13]
        dot = sum(a * b for a, b in zip(from_msg[3:7], q))
        assert abs(abs(dot) - 1.0) < 1e-12                           # the same rotation (q or -q)
    with pytest.raises(MessageRejected):
        state6_as_read((*state[:12], float("nan")))


def test_reference6_and_wrench6_as_read_equal_every_round_trip() -> None:
    """The 6-DOF reference (roll too), its acceleration and the 6-DOF wrench: the as-read shortcut gives the
    floats a reader decodes from the message, its CDR bytes and rclpy's deserialization, bit for bit."""
    from marine_msgs_py.channels import wrench6_as_read, wrench6_from_message, wrench_message_from_6
    from marine_msgs_py.conversions import (
        ned6_from_reference,
        ned6_from_reference_acceleration,
        reference6_acceleration_as_read,
        reference6_acceleration_from_ned,
        reference6_as_read,
        reference6_odometry_from_ned,
    )

    rng = random.Random(7)
    for k, state in enumerate(random_states(1500, 8)):
        eta = (*state[0:3], angle(rng, math.pi), state[3], state[4])
        eta_dot = state[5:10] + (value(rng),)
        fast = reference6_as_read(eta, eta_dot)
        data = reference6_odometry_from_ned(k, eta, eta_dot, serialized=True)
        for read in (ned6_from_reference(reference6_odometry_from_ned(k, eta, eta_dot)),
                     ned6_from_reference(decode(ODOM, data)), ned6_from_reference(deserialize_message(data, Odometry))):
            assert (bits(fast[0]), bits(fast[1])) == (bits(read[0]), bits(read[1]))
        assert bits(fast[1]) == bits(eta_dot) and bits(fast[0][0:3]) == bits(eta[0:3])
        accel = reference6_acceleration_from_ned(k, eta_dot, serialized=True)
        assert bits(reference6_acceleration_as_read(eta_dot)) == bits(ned6_from_reference_acceleration(
            deserialize_message(accel, AccelStamped))) == bits(ned6_from_reference_acceleration(decode(ACCEL, accel)))
        tau = eta_dot
        wire = wrench_message_from_6(k, tau, serialized=True)
        assert bits(wrench6_as_read(tau)) == bits(tau) == bits(wrench6_from_message(decode(WRENCH, wire))) == \
            bits(wrench6_from_message(deserialize_message(wire, WrenchStamped)))
    with pytest.raises(MessageRejected):
        reference6_as_read((0.0,) * 5, (0.0,) * 6)
    with pytest.raises(MessageRejected, match="non-finite"):
        reference6_acceleration_as_read((0.0, 0.0, math.nan, 0.0, 0.0, 0.0))


def test_dvl_as_read_equals_the_dvl_round_trip() -> None:
    # the channel of dvl and dvl/water_track: its shortcut against the message object and the CDR bytes, valid
    # readings with zero and random variances, readings without lock; a NaN is refused as the reader refuses it
    from marine_msgs_py.sensor_channels import DVL_WATER_TRACK, dvl_channel
    from marine_msgs_py.topics import FrameIds
    channel = dvl_channel(FrameIds("map", "base_link"), DVL_WATER_TRACK)
    assert channel.as_read is not None
    for k, state in enumerate(random_states(1000, 6)):
        variances = (0.0, 0.0, 0.0) if k % 3 == 0 else tuple(abs(v) for v in state[5:8])
        reading = (k, k % 7 != 0, state[0:3], variances)
        fast = channel.as_read(k, reading)
        for slow in (channel.decode(channel.encode(k, reading)), channel.decode(channel.message(k, reading))):
            assert (fast[0], fast[1]) == (slow[0], slow[1])
            assert bits(fast[2]) == bits(slow[2]) and bits(fast[3]) == bits(slow[3])
    bad = (0, True, (math.nan, 0.0, 0.0), (0.0, 0.0, 0.0))
    with pytest.raises(MessageRejected, match="non-finite"):
        channel.as_read(0, bad)
    with pytest.raises(MessageRejected, match="non-finite"):
        channel.decode(channel.encode(0, bad))
