"""A plain rclpy client that imports nothing of this project joins a real-time run of seed 002 Case 2
(``scripts/run_scenario.sh xauv_case2 --realtime``: docs/FAULTS.md), the way a user's existing
stack would: every publisher and subscription of the client uses rclpy's default QoS (reliable,
volatile, depth 10), and it reads the plant's parameters through the standard parameter service.

1. It publishes bad odometry on ``odom`` -- NaN position, zero quaternion, backward stamp, wrong
   frame -- and sees each one counted on ``diagnostics`` (``/controller``: ``rejected/odom`` one
   higher, ``last_rejection`` naming the reason).
2. It kills the controller (``kill -9``) and sees zero thrust on ``actuators/applied`` within the
   command timeout plus one control period of the controller's last ``wrench/command`` (plant
   stamps: the client's own arrival times lag under load; the wall-clock figure is printed), and
   an ERROR on ``diagnostics`` from the plant (``fail_safe`` true) within 100 ms of that zero thrust.
"""

from __future__ import annotations

import copy
import math
import os
import signal
import subprocess
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from rcl_interfaces.srv import GetParameters
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import QoSProfile
from sensor_msgs.msg import JointState
from waiting import wait_until

pytestmark = pytest.mark.ros

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "run_scenario.sh"
DEFAULT_QOS = QoSProfile(depth=10)       # rclpy's default profile: reliable, volatile, keep-last 10


def stamp_ns(stamp: Any) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def wait_for(predicate: Callable[[], Any], timeout: float, what: str) -> Any:
    """The first truthy value of ``predicate()`` within ``timeout`` s (tests/waiting.py)."""
    return wait_until(predicate, timeout=timeout, what=what, poll=0.01)


class Client:
    """The outside stack: follows odom, actuators/applied and diagnostics (wall time of arrival)."""

    def __init__(self) -> None:
        self.context = Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node("outside_client", context=self.context)
        self.odom: Odometry | None = None
        self.applied: list[tuple[float, float, int]] = []                 # (wall, thrust, stamp ns)
        self.statuses: list[tuple[float, int, DiagnosticStatus]] = []     # (wall, stamp ns, status)
        self._lock = threading.Lock()
        self.node.create_subscription(Odometry, "odom", self._on_odom, DEFAULT_QOS)
        self.node.create_subscription(JointState, "actuators/applied", self._on_applied, DEFAULT_QOS)
        self.last_command_ns = 0      # stamp of the newest wrench/command of the controller
        self.commands = 0             # wrench/command messages received
        self.node.create_subscription(WrenchStamped, "wrench/command", self._on_command, QoSProfile(depth=100))
        self.node.create_subscription(DiagnosticArray, "diagnostics", self._on_diagnostics, QoSProfile(depth=100))
        self.odom_pub = self.node.create_publisher(Odometry, "odom", DEFAULT_QOS)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()

    def _on_odom(self, msg: Odometry) -> None:
        """Keep the plant's latest odometry (the client's own, bad by design, are skipped)."""
        o = msg.pose.pose.orientation
        unit = abs(o.x * o.x + o.y * o.y + o.z * o.z + o.w * o.w - 1.0) < 1e-3
        later = self.odom is None or stamp_ns(msg.header.stamp) > stamp_ns(self.odom.header.stamp)
        if msg.header.frame_id == "map" and math.isfinite(msg.pose.pose.position.x) and unit and later:
            self.odom = msg

    def _on_command(self, msg: WrenchStamped) -> None:
        self.commands += 1
        self.last_command_ns = max(self.last_command_ns, stamp_ns(msg.header.stamp))

    def _on_applied(self, msg: JointState) -> None:
        with self._lock:
            self.applied.append((time.monotonic(), msg.effort[-1], stamp_ns(msg.header.stamp)))

    def _on_diagnostics(self, msg: DiagnosticArray) -> None:
        with self._lock:
            self.statuses += [(time.monotonic(), stamp_ns(msg.header.stamp), s) for s in msg.status]

    def _spin(self) -> None:
        while not self._stop.is_set():
            self.executor.spin_once(timeout_sec=0.02)

    def latest(self, name: str) -> dict[str, str] | None:
        """Key values of the newest status of node ``name`` (readiness statuses excepted)."""
        with self._lock:
            found = [s for _, _, s in self.statuses if s.name == name]
        return {kv.key: kv.value for kv in found[-1].values} if found else None

    def parameters(self, node: str, names: list[str]) -> list[Any]:
        client = self.node.create_client(GetParameters, f"/{node}/get_parameters")
        assert client.wait_for_service(timeout_sec=20.0), f"no parameter service of /{node}"
        future = client.call_async(GetParameters.Request(names=names))
        wait_for(future.done, 10.0, f"/{node} parameters")
        values = future.result().values
        return [v.double_value if v.type == 3 else v.integer_value for v in values]

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5)
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


def child_pid(marker: str, executable: str) -> int:
    """pid of the run's node process ``executable`` (its command line holds the run's log directory)."""
    pids = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            args = (entry / "cmdline").read_bytes().decode(errors="replace").split("\0")
        except OSError:
            continue
        if any(marker in a for a in args) and any(Path(a).name == executable for a in args[:2]):
            pids.append(int(entry.name))
    assert len(pids) == 1, pids
    return pids[0]


def test_outside_client_bad_odometry_counted_and_controller_death_fails_safe(tmp_path):
    logs = tmp_path / "logs"
    domain = os.environ["ROS_DOMAIN_ID"]
    run = subprocess.Popen(["bash", str(SCRIPT), "xauv_case2", "--realtime", "--duration", "40",
                            "--domain-id", domain, "--log-dir", str(logs), "--out", str(tmp_path / "bag")],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    client = Client()
    try:
        # the loop runs and the client follows the controller's commands (discovered: it needs the last one)
        wait_for(lambda: sum(1 for _, thrust, _ in list(client.applied) if thrust > 0.5) > 25 and client.commands > 25,
                 60, "closed-loop thrust and the controller's commands")
        wait_for(lambda: client.latest("/controller") and client.odom, 10, "controller diagnostics and odom")
        timeout, period = client.parameters("plant", ["command_timeout", "control_period"])
        wait_for(lambda: client.odom_pub.get_subscription_count() >= 4, 10, "the loop nodes subscribing our odom")

        # 1. bad odometry with default QoS: each one counted by the controller
        def nan_position(m: Odometry) -> None:
            m.pose.pose.position.x = float("nan")

        def zero_quaternion(m: Odometry) -> None:
            o = m.pose.pose.orientation
            o.x = o.y = o.z = o.w = 0.0

        def backward_stamp(m: Odometry) -> None:
            t = stamp_ns(m.header.stamp) - 1_000_000_000
            m.header.stamp.sec, m.header.stamp.nanosec = divmod(t, 1_000_000_000)

        def wrong_frame(m: Odometry) -> None:
            m.header.frame_id = "odom"

        cases = [(nan_position, "non-finite"), (zero_quaternion, "quaternion has norm 0"),
                 (backward_stamp, "is not after the last completed step"), (wrong_frame, "frame_id 'odom'")]
        for make_bad, reason in cases:
            before = int((client.latest("/controller") or {}).get("rejected/odom", "0"))
            bad = copy.deepcopy(client.odom)
            make_bad(bad)
            client.odom_pub.publish(bad)
            def counted(before: int = before, reason: str = reason) -> dict[str, str] | None:
                v = client.latest("/controller")
                if v and int(v.get("rejected/odom", "0")) > before and reason in v.get("last_rejection", ""):
                    return v
                return None
            seen = wait_for(counted, 5, f"the {make_bad.__name__} rejection")
            assert int(seen["rejected/odom"]) == before + 1, (make_bad.__name__, seen)
            print(f"{make_bad.__name__}: counted ({seen['last_rejection']})")

        # 2. kill the controller: zero thrust within command_timeout + one period, ERROR within 100 ms
        pid = child_pid(str(logs), "xauv_controller")
        t_kill = time.monotonic()
        os.kill(pid, signal.SIGKILL)
        zero = wait_for(lambda: next((a for a in list(client.applied) if a[0] > t_kill and a[1] == 0.0), None), 5,
                        "zero thrust after the kill")

        def fail_safe_error() -> Any:
            """The ERROR of whichever fail-safe engaged first: the plant's (command timeout) or the
            allocator's safe output (its wrench input went silent), which then keeps the plant fed."""
            with client._lock:
                for x in client.statuses:
                    if x[0] <= t_kill or x[2].level != DiagnosticStatus.ERROR:
                        continue
                    values = {kv.key: kv.value for kv in x[2].values}
                    if (x[2].name == "/plant" and values.get("fail_safe") == "true") or \
                            (x[2].name == "/allocator" and values.get("stale_inputs")):
                        return x
            return None
        error = wait_for(fail_safe_error, 5, "an ERROR of the plant's or the allocator's fail-safe on diagnostics")
        # any late delivery of the dead controller's last commands: 10 more plant steps applied after the zero
        wait_for(lambda: max((a[2] for a in list(client.applied)), default=0) >= zero[2] + 10 * round(period * 1e9),
                 10, "10 plant steps after the zero thrust")
        kill_stamp = client.last_command_ns              # the controller's last step, in plant time
        zero_from_ns = zero[2] - round(period * 1e9)    # the zero thrust holds from one period before its stamp
        reaction = (zero_from_ns - kill_stamp) * 1e-9
        print(f"zero thrust from {reaction * 1e3:.0f} ms plant time after the controller's last command (arrived "
              f"{(zero[0] - t_kill) * 1e3:.0f} ms wall after it); command_timeout {timeout} s, period {period} s; "
              f"{error[2].name} ERROR arrived {(error[0] - zero[0]) * 1e3:+.0f} ms after the zero thrust")
        assert reaction <= timeout + period
        assert error[0] - zero[0] <= 0.1
    finally:
        client.close()
        if run.poll() is None:
            run.send_signal(signal.SIGINT)
        try:
            out, _ = run.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            run.kill()
            out, _ = run.communicate()
    assert "controller_nodes/xauv_controller exited early with code -9" in out, out[-3000:]
