"""Command arbitration in a real-time run of seed 002 Case 2 (docs/FAULTS.md, "Command arbitration"),
against clients that import nothing of this project (rclpy and the standard message packages only):

1. ``outside_intruder`` creates a publisher with rclpy's default QoS on every command topic of the run
   (``actuators/command`` of the plant, ``wrench/command`` and ``reference`` of the allocator,
   ``guidance/command`` and ``guidance/command_rate`` of the controller).  Before it sends anything, each
   node reports it on ``/diagnostics`` (``foreign_publishers/<topic>``).  It then publishes copies of the
   loop's own messages, stamped as the loop stamps (the newest ``odom`` stamp), with zero thrust: every one
   is refused and counted (``refused/<topic>``), each node reports an ERROR naming ``/outside_intruder``
   within one diagnostics period, and the plant goes on applying the allocator's commands (thrust above
   0.5 N at every step, none of the allocator's commands refused as out of order, no fail-safe).  Once its
   publishers are gone the ERROR ends.
2. ``outside_teleop``, the plant's priority source (``priority_sources``, ``priority_timeout`` 0.3 s),
   publishes zero thrust for 1.5 s: the plant applies it (the allocator's commands are overridden, counted,
   no ERROR); after it stops, the allocator has the fins and the propeller again once the timeout has run.

And per node (``MarineNode.create_decoded_subscription``, publishers of another Context): only the source's
messages reach the callback; a message handed to the callback directly (``marine replay``, a composed bus)
counts as the source's only while the graph matches no other node.
"""

from __future__ import annotations

import copy
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import rclpy
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import TwistStamped, WrenchStamped
from nav_msgs.msg import Odometry
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.experimental import EventsExecutor
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from waiting import wait_until

from marine_msgs_py.intra_process import IntraProcessBus, using_bus
from marine_msgs_py.node_base import MarineNode
from marine_msgs_py.parameters import ARBITRATION_PARAMETERS

pytestmark = pytest.mark.ros

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_QOS = QoSProfile(depth=10)          # rclpy's default: reliable, volatile, keep-last 10
INTRUDER, TELEOP = "/outside_intruder", "/outside_teleop"
PRIORITY_TIMEOUT = 0.3
TELEOP_S = 1.5                               # wall seconds the teleop publishes
#: command topic -> (type, the node that refuses a stranger's messages on it)
COMMANDS: dict[str, tuple[Any, str]] = {
    "actuators/command": (JointState, "/plant"), "wrench/command": (WrenchStamped, "/allocator"),
    "reference": (Odometry, "/allocator"), "guidance/command": (TwistStamped, "/controller"),
    "guidance/command_rate": (TwistStamped, "/controller"),
}
SENT = 25                                    # messages per topic from the intruder (0.5 s at 50 Hz)


def stamp_ns(stamp: Any) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


class Outside:
    """The outside stack: follows odom, the applied actuators, the command topics and diagnostics."""

    def __init__(self) -> None:
        self.context = Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(INTRUDER.lstrip("/"), context=self.context)
        self.teleop = rclpy.create_node(TELEOP.lstrip("/"), context=self.context)
        self.lock = threading.Lock()
        self.spinning = threading.Lock()      # held while spinning: endpoints change only between spins
        self.odom_ns = 0
        self.applied: list[tuple[float, float, int]] = []                 # (wall, thrust, stamp)
        self.statuses: list[tuple[float, DiagnosticStatus]] = []         # (wall, status)
        self.loop: dict[str, Any] = {}                                    # topic -> the loop's latest message
        self.frozen = False                                               # no more loop messages kept
        self.node.create_subscription(Odometry, "odom", self._on_odom, DEFAULT_QOS)
        self.node.create_subscription(JointState, "actuators/applied", self._on_applied, DEFAULT_QOS)
        self.node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diagnostics, QoSProfile(depth=100))
        for topic, (msg_type, _) in COMMANDS.items():
            self.node.create_subscription(msg_type, topic, self._keeper(topic), DEFAULT_QOS)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.executor.add_node(self.teleop)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()

    def _keeper(self, topic: str) -> Callable[[Any], None]:
        def keep(msg: Any) -> None:
            if not self.frozen:
                self.loop[topic] = msg
        return keep

    def _on_odom(self, msg: Odometry) -> None:
        self.odom_ns = max(self.odom_ns, stamp_ns(msg.header.stamp))

    def _on_applied(self, msg: JointState) -> None:
        with self.lock:
            self.applied.append((time.monotonic(), msg.effort[-1], stamp_ns(msg.header.stamp)))

    def _on_diagnostics(self, msg: DiagnosticArray) -> None:
        with self.lock:
            self.statuses += [(time.monotonic(), s) for s in msg.status]

    def _spin(self) -> None:
        while not self._stop.is_set():
            with self.spinning:
                self.executor.spin_once(timeout_sec=0.02)

    def first_status(self, name: str, since: float, test: Callable[[DiagnosticStatus, dict[str, str]], bool]) -> Any:
        """(wall, status, key values) of the first status of node ``name`` after ``since`` that passes ``test``."""
        with self.lock:
            for wall, s in self.statuses:
                if wall > since and s.name == name and test(s, values := {kv.key: kv.value for kv in s.values}):
                    return wall, s, values
        return None

    def status_of(self, name: str, since: float,
                  test: Callable[[DiagnosticStatus, dict[str, str]], bool]) -> Callable[[], Any]:
        """What ``wait_until`` polls for :meth:`first_status`."""
        return lambda: self.first_status(name, since, test)

    def latest(self, name: str) -> dict[str, str]:
        with self.lock:
            found = [s for _, s in self.statuses if s.name == name]
        return {kv.key: kv.value for kv in found[-1].values} if found else {}

    def thrusts(self, since: float, until: float = float("inf")) -> list[float]:
        with self.lock:
            return [t for w, t, _ in self.applied if since < w <= until]

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5)
        self.node.destroy_node()
        self.teleop.destroy_node()
        rclpy.try_shutdown(context=self.context)


def value_test(key: str, test: Callable[[str], bool],
               level: bytes | None = None) -> Callable[[DiagnosticStatus, dict[str, str]], bool]:
    """A status test: ``test`` of the value of ``key`` ("" when absent), at ``level`` if given."""
    def check(status: DiagnosticStatus, values: dict[str, str]) -> bool:
        return (level is None or status.level == level) and test(values.get(key, ""))
    return check


def newer_odom(outside: Outside, than_ns: int) -> int:
    """The first odom stamp after ``than_ns`` (what the loop stamps its next commands with)."""
    return wait_until(lambda: outside.odom_ns if outside.odom_ns > than_ns else 0, timeout=5,
                      what="a new odom stamp")


def stamped(msg: Any, ns: int) -> Any:
    out = copy.deepcopy(msg)
    out.header.stamp.sec, out.header.stamp.nanosec = divmod(ns, 1_000_000_000)
    return out


def zero_thrust(msg: JointState) -> JointState:
    out = copy.deepcopy(msg)
    out.effort = [0.0] * len(out.effort)
    return out


def test_outside_publishers_refused_and_a_priority_source_overrides_then_hands_back(tmp_path: Path) -> None:
    data = yaml.safe_load((ROOT / "scenarios" / "xauv" / "xauv_case2.yaml").read_text())
    data["plant"]["ros__parameters"].update(priority_sources=[f"actuators/command={TELEOP.lstrip('/')}"],
                                            priority_timeout=PRIORITY_TIMEOUT)
    scenario = tmp_path / "xauv_case2.yaml"
    scenario.write_text(yaml.safe_dump(data, sort_keys=False))
    run = subprocess.Popen([sys.executable, "-m", "marine_tools.launcher", str(scenario), "--realtime",
                            "--duration", "60", "--domain-id", os.environ["ROS_DOMAIN_ID"],
                            "--log-dir", str(tmp_path / "logs")],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    outside = Outside()
    try:
        def alive(predicate: Callable[[], Any]) -> Callable[[], Any]:
            def check() -> Any:
                assert run.poll() is None, run.communicate()[0][-3000:]
                return predicate()
            return check
        wait_until(alive(lambda: sum(t > 0.5 for t in outside.thrusts(0.0)) > 25 and len(outside.loop) == len(COMMANDS)
                         and all(outside.latest(n) for _, n in COMMANDS.values())), timeout=90,
                   what="the closed loop, its command topics and every node's diagnostics")
        outside.frozen = True
        rejected_before = int(outside.latest("/plant").get("rejected/actuators/command", "0"))

        # 1. a stranger: reported once matched, before it sends; refused, counted, ERROR naming it
        t_pub = time.monotonic()
        with outside.spinning:
            pubs = {t: outside.node.create_publisher(m, t, DEFAULT_QOS) for t, (m, _) in COMMANDS.items()}
        for topic, (_, name) in COMMANDS.items():
            foreign = value_test(f"foreign_publishers/{topic}", lambda v: INTRUDER in v)
            seen = wait_until(outside.status_of(name, t_pub, foreign), timeout=5,
                              what=f"{name} reporting the matched stranger on {topic}")
            assert seen[1].level == DiagnosticStatus.WARN, seen
            print(f"{name}: stranger on {topic} reported {seen[0] - t_pub:.2f} s after its publisher was created")
        t_send = time.monotonic()
        last_ns = 0
        for _ in range(SENT):
            last_ns = newer_odom(outside, last_ns)
            for topic, pub in pubs.items():
                msg = outside.loop[topic]
                pub.publish(stamped(zero_thrust(msg) if topic == "actuators/command" else msg, last_ns))
        t_sent = time.monotonic()
        for topic, (_, name) in COMMANDS.items():
            named = value_test(f"intruders/{topic}", lambda v: INTRUDER in v, DiagnosticStatus.ERROR)
            error = wait_until(outside.status_of(name, t_send, named), timeout=5,
                               what=f"{name} reporting an ERROR naming the stranger on {topic}")
            delay = error[0] - t_send
            print(f"{name}: ERROR naming {INTRUDER} on {topic} {delay * 1e3:.0f} ms after its first message")
            assert delay <= 1.0                                              # one diagnostics period
            every = value_test(f"refused/{topic}", lambda v: v == str(SENT))
            counted = wait_until(outside.status_of(name, t_send, every), timeout=5,
                                 what=f"{name} counting all {SENT} messages on {topic}")
            assert counted[2][f"intruders/{topic}"] == f"{INTRUDER} ({SENT})"
        during = outside.thrusts(t_send, t_sent + 0.2)
        assert len(during) > 10 and min(during) > 0.5, during             # the allocator's commands were applied
        plant = outside.latest("/plant")
        assert int(plant.get("rejected/actuators/command", "0")) == rejected_before, plant
        assert plant.get("fail_safe", "false") == "false", plant
        with outside.spinning:
            for pub in pubs.values():
                outside.node.destroy_publisher(pub)
        t_gone = time.monotonic()
        wait_until(lambda: outside.first_status("/plant", t_gone, lambda s, v: s.level != DiagnosticStatus.ERROR
                                                and "foreign_publishers/actuators/command" not in v), timeout=5,
                   what="the plant's ERROR ending once the stranger's publisher is gone")

        # 2. the priority source takes the input while it publishes, then hands it back
        with outside.spinning:
            teleop = outside.teleop.create_publisher(JointState, "actuators/command", DEFAULT_QOS)
        stop = zero_thrust(outside.loop["actuators/command"])
        wait_until(lambda: teleop.get_subscription_count() >= outside.node.count_subscribers("actuators/command"),
                   timeout=5, what="the teleop's publisher matched by every subscription")
        t_teleop = time.monotonic()
        while time.monotonic() - t_teleop < TELEOP_S:
            last_ns = newer_odom(outside, last_ns)
            teleop.publish(stamped(stop, last_ns))
        t_stopped = time.monotonic()
        # its first commands may be stamped before the allocator's last (this client sees odom late under
        # load): refused as going backwards, the plant holds the allocator's; from its first applied on, it holds
        first = next((w for w, t, _ in list(outside.applied) if t_teleop < w <= t_stopped and t == 0.0), None)
        assert first is not None, outside.thrusts(t_teleop, t_stopped)
        held = outside.thrusts(first, t_stopped)
        assert sum(t == 0.0 for t in held) >= 0.9 * len(held), held    # the teleop's zero thrust applied
        assert not outside.first_status("/plant", t_teleop, lambda s, v: v.get("fail_safe") == "true")
        back = wait_until(lambda: next((w for w, t, _ in list(outside.applied) if w > t_stopped and t > 0.5), 0.0),
                          timeout=5, what="the allocator's thrust again after the teleop stopped")
        print(f"teleop override: {len(held)} steps at its zero thrust; the allocator had the input again "
              f"{(back - t_stopped) * 1e3:.0f} ms wall after the teleop's last message (priority_timeout "
              f"{PRIORITY_TIMEOUT} s)")
        assert back - t_stopped >= PRIORITY_TIMEOUT - 0.05
        overridden = wait_until(lambda: outside.first_status("/plant", back, lambda s, v: v.get(
            "active_source/actuators/command") == "/allocator" and int(v.get("overridden/actuators/command", "0")) > 0),
            timeout=5, what="the plant reporting the allocator in control again and the overridden commands")
        assert overridden[1].level != DiagnosticStatus.ERROR
        assert outside.first_status("/plant", t_teleop, lambda s, v: v.get("active_source/actuators/command") == TELEOP)
        print(f"plant: {overridden[2]['overridden/actuators/command']} allocator commands overridden by the teleop")
    finally:
        outside.close()
        if run.poll() is None:
            run.send_signal(signal.SIGINT)
        try:
            run.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            run.kill()
            run.communicate()


def test_node_passes_on_the_sources_messages_only(context: Context) -> None:
    node = MarineNode("taker", ARBITRATION_PARAMETERS, context=context,
                      parameter_overrides=[Parameter("command_sources", value=["cmd=source"])])
    others = Context()
    rclpy.init(context=others)
    source = rclpy.create_node("source", context=others)
    stranger = rclpy.create_node("stranger", namespace="/elsewhere", context=others)
    got: list[str] = []
    sub = node.create_decoded_subscription(String, "cmd", lambda m: got.append(m.data), DEFAULT_QOS)
    executor = EventsExecutor(context=context)
    executor.add_node(node)
    command = node.command_inputs["/cmd"]
    try:
        pubs = {n: n.create_publisher(String, "/cmd", DEFAULT_QOS) for n in (source, stranger)}
        wait_until(lambda: command.arbiter.foreign == ("/elsewhere/stranger",) and all(
            p.get_subscription_count() >= 2 for p in pubs.values()), timeout=10, what="both publishers matched",
            spin=lambda t: executor.spin_once(timeout_sec=t))
        for n, text in ((source, "s1"), (stranger, "x1"), (source, "s2")):
            pubs[n].publish(String(data=text))
        wait_until(lambda: len(got) == 2 and command.arbiter.total_refused == 1, timeout=10,
                   what="two messages passed on, one refused", spin=lambda t: executor.spin_once(timeout_sec=t))
        assert got == ["s1", "s2"]
        assert command.arbiter.refused == {"/elsewhere/stranger": 1}
        level, text = node.health_level()
        assert level == DiagnosticStatus.ERROR and "/elsewhere/stranger" in text
        # a message the second reader has no sample of (as one it dropped): whose? not the source's for sure: refused
        sub.callback(serialize_message(String(data="direct")))
        assert got == ["s1", "s2"] and command.arbiter.refused["an unidentified publisher"] == 1
        stranger.destroy_publisher(pubs[stranger])
        wait_until(lambda: not command.arbiter.foreign, timeout=10, what="the stranger gone from the graph",
                   spin=lambda t: executor.spin_once(timeout_sec=t))
        assert node.health_level()[0] == DiagnosticStatus.WARN          # the counts stay
        sub.callback(serialize_message(String(data="direct")))     # only the source matched: it is the source's
        assert got == ["s1", "s2", "direct"]
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=others)


def test_the_second_reader_is_best_effort_and_volatile_with_the_inputs_history(context: Context) -> None:
    """The input's own subscription keeps its QoS; the second reader asks for no delivery guarantee (no protocol
    traffic of its own with the writer) and no history, so it matches every writer the input matches."""
    node = MarineNode("taker", ARBITRATION_PARAMETERS, context=context,
                      parameter_overrides=[Parameter("command_sources", value=["cmd=source"])])
    try:
        asked = QoSProfile(depth=37, reliability=ReliabilityPolicy.RELIABLE,
                           durability=DurabilityPolicy.TRANSIENT_LOCAL)
        node.create_decoded_subscription(String, "cmd", lambda m: None, asked)
        profiles = sorted(((i.qos_profile.reliability, i.qos_profile.durability)      # the graph has no depth
                           for i in node.get_subscriptions_info_by_topic("/cmd")), key=str)
        assert profiles == sorted([(ReliabilityPolicy.RELIABLE, DurabilityPolicy.TRANSIENT_LOCAL),
                                   (ReliabilityPolicy.BEST_EFFORT, DurabilityPolicy.VOLATILE)], key=str)
        second = node.command_inputs["/cmd"].reader.qos_profile
        assert (second.history, second.depth) == (asked.history, 37)
    finally:
        node.destroy_node()


def test_in_process_messages_of_the_source_are_decided_only_with_a_priority_source(context: Context) -> None:
    """Composed, an in-process message is the source's: it passes at once while no command input of the node has
    a priority source, and goes through the arbiter otherwise (overridden while the teleop holds the input)."""
    bus = IntraProcessBus()
    with using_bus(bus):
        fixed = MarineNode("fixed", ARBITRATION_PARAMETERS, context=context,
                           parameter_overrides=[Parameter("command_sources", value=["cmd=source"])])
        held = MarineNode("held", ARBITRATION_PARAMETERS, context=context,
                          parameter_overrides=[Parameter("command_sources", value=["cmd=source"]),
                                               Parameter("priority_sources", value=["cmd=teleop"])])
        source = MarineNode("source", (), context=context)
    got: dict[str, list[str]] = {"fixed": [], "held": []}

    def collect(taken: list[str]) -> Callable[[Any], None]:
        return lambda msg: taken.append(msg.data)
    fixed.create_decoded_subscription(String, "cmd", collect(got["fixed"]), DEFAULT_QOS)
    held.create_decoded_subscription(String, "cmd", collect(got["held"]), DEFAULT_QOS)
    publisher = source.create_publisher(String, "/cmd", DEFAULT_QOS)
    try:
        publisher.publish(String(data="s1"))
        bus.drain()
        assert got == {"fixed": ["s1"], "held": ["s1"]}
        held.command_inputs["/cmd"].arbiter.admit("/teleop", time.monotonic())    # the teleop takes the input
        publisher.publish(String(data="s2"))
        bus.drain()
        assert got == {"fixed": ["s1", "s2"], "held": ["s1"]}
        assert held.command_inputs["/cmd"].arbiter.overridden == 1
    finally:
        for node in (fixed, held, source):
            node.destroy_node()
