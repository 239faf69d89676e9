"""The in-process delivery of the composed mode (marine_msgs_py/intra_process.py), without DDS.

Endpoints are stand-ins with what the bus reads of rclpy's (topic name, type, QoS, ``publish``):
deliveries wait for a drain and come in publish order, breadth first (a message's subscriptions
before what their callbacks publish); the DDS side still gets every publish, a message object
serialized once into the bytes both sides get; QoS DDS would not match is not delivered; a
destroyed subscription gets nothing; a drain stops at its budget and re-arms its wake timer; the
profile that makes the participant ignore its own endpoints keeps the project's writer defaults
and is refused for a user's profile file or another RMW.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message, serialize_message
from std_msgs.msg import String

from marine_msgs_py.intra_process import PROFILES_ENV, IntraProcessBus, ignore_local_endpoints
from marine_msgs_py.qos import FASTDDS_PROFILES_FILE

RELIABLE_LOCAL = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                            durability=DurabilityPolicy.TRANSIENT_LOCAL)
BEST_EFFORT = QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)


class FakePublisher:
    def __init__(self, topic: str, qos: QoSProfile = RELIABLE_LOCAL) -> None:
        self.topic_name, self.msg_type, self.qos_profile = topic, String, qos
        self.on_dds: list[bytes | String] = []

    def publish(self, msg: bytes | String) -> None:
        if not isinstance(msg, (bytes, String)):
            raise TypeError(type(msg).__name__)
        self.on_dds.append(msg)


class FakeSubscription:
    def __init__(self, topic: str, qos: QoSProfile = RELIABLE_LOCAL) -> None:
        self.topic_name, self.msg_type, self.qos_profile = topic, String, qos


class FakeTimer:
    def __init__(self) -> None:
        self.armed = 0

    def reset(self) -> None:
        self.armed += 1


def _text(data: bytes) -> str:
    return deserialize_message(data, String).data


def test_deliveries_wait_for_the_drain_and_follow_publish_order_breadth_first():
    bus = IntraProcessBus()
    odom, command = FakePublisher("/odom"), FakePublisher("/command")
    log: list[str] = []
    bus.add_publisher(odom)
    bus.add_publisher(command)

    def controller(data: bytes) -> None:          # answers every odom with a command
        log.append("controller " + _text(data))
        command.publish(serialize_message(String(data="cmd-" + _text(data))))
    bus.add_subscription(FakeSubscription("/odom"), controller, raw=True)
    bus.add_subscription(FakeSubscription("/odom"), lambda d: log.append("recorder " + _text(d)), raw=True)
    bus.add_subscription(FakeSubscription("/command"), lambda m: log.append("plant " + m.data), raw=False)
    odom.publish(String(data="t0"))
    odom.publish(serialize_message(String(data="t1")))
    assert log == []                               # nothing inside the publishing callback
    bus.drain()
    assert log == ["controller t0", "recorder t0", "controller t1", "recorder t1", "plant cmd-t0", "plant cmd-t1"]
    assert bus.delivered == 6
    # DDS got every publish, the message object as the bytes the bus delivered
    assert [_text(m) for m in odom.on_dds] == ["t0", "t1"]
    assert all(isinstance(m, bytes) for m in odom.on_dds + command.on_dds)


def test_only_subscriptions_whose_qos_matches_get_it_and_counts_say_so():
    bus = IntraProcessBus()
    fast = FakePublisher("/odom", BEST_EFFORT)
    bus.add_publisher(fast)
    got: list[str] = []
    reliable_sub = FakeSubscription("/odom")
    bus.add_subscription(reliable_sub, lambda d: got.append("reliable"), raw=True)
    best_effort_sub = FakeSubscription("/odom", BEST_EFFORT)
    bus.add_subscription(best_effort_sub, lambda d: got.append("best effort"), raw=True)
    bus.add_subscription(FakeSubscription("/other"), lambda d: got.append("other topic"), raw=True)
    fast.publish(String(data="x"))
    bus.drain()
    assert got == ["best effort"]                  # a reliable reader does not match a best-effort writer
    assert bus.matched_subscriptions(fast) == 1
    assert bus.matched_publishers(reliable_sub) == 0
    assert bus.matched_publishers(best_effort_sub) == 1


def test_a_removed_subscription_gets_nothing_and_an_object_without_readers_is_not_serialized():
    bus = IntraProcessBus()
    pub = FakePublisher("/diagnostics")
    bus.add_publisher(pub)
    sub = FakeSubscription("/diagnostics")
    got: list[str] = []
    bus.add_subscription(sub, lambda m: got.append(m.data), raw=False)
    bus.remove(sub)
    message = String(data="status")
    pub.publish(message)
    bus.drain()
    assert got == []
    assert pub.on_dds == [message]                 # DDS got the object itself: nobody in the process reads it
    with pytest.raises(TypeError):
        pub.publish(3.0)


def test_a_drain_stops_at_its_budget_and_rearms_the_wake_timer():
    bus = IntraProcessBus(drain_budget_s=0.0)      # one message per drain
    pub = FakePublisher("/clock")
    bus.add_publisher(pub)
    got: list[str] = []
    bus.add_subscription(FakeSubscription("/clock"), lambda d: got.append(_text(d)), raw=True)
    timer = FakeTimer()
    bus._wake = timer                              # what wake_on creates on a node
    for k in range(3):
        pub.publish(String(data=str(k)))
    bus.drain()
    assert got == ["0"]
    assert timer.armed == 1
    bus.drain()
    bus.drain()
    assert got == ["0", "1", "2"]
    assert timer.armed == 2                        # not re-armed once the queue is empty


def test_the_profile_ignores_local_endpoints_on_top_of_the_project_defaults(tmp_path):
    environ = {"RMW_IMPLEMENTATION": "rmw_fastrtps_cpp", PROFILES_ENV: str(FASTDDS_PROFILES_FILE)}
    assert ignore_local_endpoints(environ) == ""
    text = Path(environ[PROFILES_ENV]).read_text()
    assert "<name>fastdds.ignore_local_endpoints</name><value>true</value>" in text
    assert "marine_default_writer" in text         # the heartbeat period of the writers stays
    assert ignore_local_endpoints({}) == ""        # the launcher's defaults when nothing is set
    copy = tmp_path / "checkout" / "fastdds_profiles.xml"      # the same file of another copy of the project
    copy.parent.mkdir()
    copy.write_text(FASTDDS_PROFILES_FILE.read_text())
    assert ignore_local_endpoints({PROFILES_ENV: str(copy)}) == ""
    edited = tmp_path / "edited.xml"
    edited.write_text(FASTDDS_PROFILES_FILE.read_text().replace("</profiles>", "<!-- mine --></profiles>"))
    assert "user's profile" in ignore_local_endpoints({PROFILES_ENV: str(edited)})
    users = {PROFILES_ENV: "/etc/mine.xml"}
    assert "user's profile" in ignore_local_endpoints(users)
    assert users[PROFILES_ENV] == "/etc/mine.xml"
    assert "not Fast DDS" in ignore_local_endpoints({"RMW_IMPLEMENTATION": "rmw_cyclonedds_cpp"})
