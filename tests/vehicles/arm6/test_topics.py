"""The arm's channels (marine_vehicles/arm6/topics.py): what the in-process runner writes (``read_back``, the
``*_as_read`` shortcuts) is, bit for bit, what a node reads from the message the writer builds, through the
message object, the project's CDR decoder and rclpy's deserialisation; and the shortcuts reject what the
readers reject."""

from __future__ import annotations

import math
import random
import struct
from collections.abc import Sequence
from typing import Any

import pytest
from rclpy.serialization import deserialize_message, serialize_message
from sensor_msgs.msg import JointState

from marine_msgs_py.cdr import decode
from marine_msgs_py.errors import MessageRejected
from marine_vehicles.arm6 import topics as T
from marine_vehicles.arm6.topics import (
    joint_command_as_read,
    joint_command_from_message,
    joint_command_message,
    joint_reference_as_read,
    joint_reference_from_message,
    joint_reference_message,
    joint_states_as_read,
    joint_states_from_message,
    joint_states_message,
)

JOINT_STATE = "sensor_msgs/msg/JointState"


def bits(values: Sequence[Any]) -> tuple[bytes, ...]:
    """Values (nested tuples flattened) by their IEEE bits (so -0.0 != 0.0)."""
    flat: list[float] = []
    stack = list(values)
    while stack:
        v = stack.pop(0)
        if isinstance(v, (tuple, list)):
            stack[:0] = list(v)
        else:
            flat.append(v)
    return tuple(struct.pack("<d", v) for v in flat)


def value(rng: random.Random) -> float:
    pick = rng.random()
    if pick < 0.05:
        return rng.choice((0.0, -0.0))
    return rng.uniform(-10.0, 10.0) * 10.0 ** rng.randint(-300, 300) if pick < 0.1 else \
        rng.uniform(-10.0, 10.0) * 10.0 ** rng.randint(-12, 3)


def random_joint_fields(n: int, seed: int) -> list[tuple[tuple[float, ...], ...]]:
    """n triples of six-value JointState fields."""
    rng = random.Random(seed)
    return [tuple(tuple(value(rng) for _ in range(6)) for _ in range(3)) for _ in range(n)]


def test_joint_as_read_equal_every_joint_state_round_trip() -> None:
    for k, (a, b, c) in enumerate(random_joint_fields(2000, 4)):
        states = bits(joint_states_as_read(a, b, c))
        reference = bits(joint_reference_as_read(a, b, c))
        command = bits(joint_command_as_read(c))
        built = (joint_states_message(k, a, b, c), joint_reference_message(k, a, b, c), joint_command_message(k, c))
        for convert in (lambda msg: msg, lambda msg: decode(JOINT_STATE, serialize_message(msg)),
                        lambda msg: deserialize_message(serialize_message(msg), JointState)):
            read_states, read_reference, read_command = (convert(msg) for msg in built)
            assert states == bits(joint_states_from_message(read_states))
            assert reference == bits(joint_reference_from_message(read_reference))
            assert command == bits(joint_command_from_message(read_command))
        data = joint_states_message(k, a, b, c, serialized=True)
        assert states == bits(joint_states_from_message(decode(JOINT_STATE, data)))


def test_every_joint_channel_reads_back_what_its_readers_decode() -> None:
    channels = {
        "states": (T.joint_states_channel(), lambda a, b, c: (a, b, c)),
        "reference": (T.joint_reference_channel(), lambda a, b, c: (a, b, c)),
        "commands": (T.joint_commands_channel(), lambda a, b, c: c),
        "disturbance": (T.disturbance_channel(), lambda a, b, c: b),
        "funnel": (T.funnel_channel(), lambda a, b, c: (a, c)),
        "auxiliary": (T.auxiliary_channel(), lambda a, b, c: (b, a)),
    }
    for k, fields in enumerate(random_joint_fields(500, 7)):
        for name, (channel, pick) in channels.items():
            core = pick(*fields)
            shortcut = bits(channel.read_back(k, core))
            data = channel.encode(k, core)
            assert isinstance(data, bytes), name
            assert shortcut == bits(channel.decode(decode(JOINT_STATE, data))), name
            assert shortcut == bits(channel.decode(deserialize_message(data, JointState))), name


def test_pose_channels_read_back_the_pose_in_their_frame() -> None:
    from geometry_msgs.msg import PoseStamped

    rng = random.Random(3)
    channel = T.pose_channel(T.EE_POSE, "arm_base")
    for k in range(200):
        pose = ((value(rng), value(rng), value(rng)), (value(rng), value(rng), value(rng), value(rng)))
        msg = channel.encode(k, pose)
        assert channel.read_back(k, pose) == pose
        assert channel.decode(deserialize_message(serialize_message(msg), PoseStamped)) == pose
    with pytest.raises(MessageRejected, match="arm_base"):
        T.pose_channel(T.EE_POSE, "arm2_base").decode(channel.encode(0, ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))))


def test_joint_states_as_read_takes_an_empty_effort_as_the_reader_does() -> None:
    q, qdot = (0.1,) * 6, (-0.2,) * 6
    assert joint_states_as_read(q, qdot, ()) == joint_states_from_message(joint_states_message(0, q, qdot, ()))


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("field", [0, 1, 2])
def test_as_read_rejects_what_the_joint_readers_reject(bad: float, field: int) -> None:
    fields = [[0.1 * (i + 1) for i in range(6)] for _ in range(3)]
    fields[field][4] = bad
    with pytest.raises(MessageRejected):
        joint_states_from_message(joint_states_message(0, *fields))
    with pytest.raises(MessageRejected, match="not finite"):
        joint_states_as_read(*fields)
    with pytest.raises(MessageRejected, match="not finite"):
        joint_reference_as_read(*fields)
    if field == 2:
        with pytest.raises(MessageRejected, match="not finite"):
            joint_command_as_read(fields[2])
    with pytest.raises(MessageRejected, match="not finite"):
        T.funnel_channel().read_back(0, (fields[field], fields[field]))


def test_as_read_rejects_a_wrong_joint_count() -> None:
    with pytest.raises(MessageRejected, match="5 values"):
        joint_command_as_read((0.0,) * 5)
    with pytest.raises(MessageRejected, match="7 values"):
        joint_states_as_read((0.0,) * 6, (0.0,) * 7, ())
