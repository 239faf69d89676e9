"""Process faults of a multi-process run (docs/FAULTS.md), through ``scripts/run_scenario.sh`` (``marine run``,
which records a bag: each run's goes to the test's own folder):

* real time, seed 002 Case 2 closed loop: ``kill -9`` of the controller -> the plant applies zero
  thrust within the command timeout (measured in plant time), a restarted controller takes over again;
* lock-step: a hung controller (SIGSTOP) -> the plant aborts with exit code 3 after
  ``lockstep_timeout`` and the launcher reports it;
* lock-step: ``kill -9`` of the recorder -> the launcher reports it, and ``marine bag recover`` makes
  the bag readable up to its last flush (a contiguous prefix of steps);
* SIGINT to ``run_scenario.sh`` -> every process ends (checked in /proc by the run's unique log
  directory) and the bag is closed (metadata.yaml counts match the messages).

Every wait is for an event with a deadline (``tests/waiting.py``), and fails at once, with the run's
output, if the run ended before the event: on a loaded machine the processes start and step later, so
the waits are generous.  No run's length is a guess of how long the events take: the runs last far
longer than any wait (600 s of plant time) and are stopped with SIGINT once their checks are done.
The measured figures are printed (``-s``) and written up in docs/FAULTS.md.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import pytest
import rclpy
import yaml
from geometry_msgs.msg import WrenchStamped
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from waiting import wait_until

from marine_bags.reader import BagReader, check_bag
from marine_tools.scenario import find_scenario

pytestmark = pytest.mark.ros

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "run_scenario.sh"
MARINE = str(Path(sys.executable).parent / "marine")
DOMAIN = int(os.environ["ROS_DOMAIN_ID"])
PERIOD_NS = 20_000_000                      # the XAUV scenarios' control period


def processes_with(marker: str) -> dict[int, str]:
    """pid -> command line of every live process whose command line contains ``marker``."""
    found = {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            cmdline = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            state = (entry / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if marker in cmdline and state != "Z":
            found[int(entry.name)] = cmdline
    return found


def node_pid(marker: str, executable: str) -> int:
    pids = [p for p, c in processes_with(marker).items() if any(Path(a).name == executable for a in c.split(" ")[:2])]
    assert len(pids) == 1, pids
    return pids[0]


class Probe:
    """A node of the test process following ``actuators/applied``, ``actuators/command``, ``wrench/command``,
    ``/clock`` and the disturbance topics (wall time of arrival)."""

    def __init__(self) -> None:
        self.context = Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node("fault_probe", context=self.context)
        self.applied: list[tuple[float, float, int]] = []      # (wall, thrust, stamp ns)
        self.clock = 0.0
        self.last_command_ns = 0                # stamp of the newest wrench/command of a controller
        self.commands = 0                       # wrench/command messages received
        self.last_thrust_command_ns = 0         # stamp of the newest actuators/command with thrust (> 0.5 N)
        qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        self.node.create_subscription(JointState, "actuators/applied", self._on_applied, qos)
        self.node.create_subscription(WrenchStamped, "wrench/command", self._on_command, qos)
        self.node.create_subscription(JointState, "actuators/command", self._on_actuator_command, qos)
        self.node.create_subscription(Clock, "/clock", self._on_clock, qos)
        self.estimate: dict[int, float] = {}    # stamp ns -> estimated surge disturbance force (N)
        self.truth: dict[int, float] = {}       # stamp ns -> applied surge disturbance force (N)
        self.node.create_subscription(WrenchStamped, "disturbance/estimate", self._on_estimate, qos)
        self.node.create_subscription(WrenchStamped, "disturbance/truth", self._on_truth, qos)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()

    def _on_applied(self, msg: JointState) -> None:
        self.applied.append((time.monotonic(), msg.effort[-1], msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec))

    def _on_command(self, msg: WrenchStamped) -> None:
        self.commands += 1
        self.last_command_ns = max(self.last_command_ns, msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec)

    def _on_actuator_command(self, msg: JointState) -> None:
        if msg.effort and msg.effort[-1] > 0.5:
            stamp = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
            self.last_thrust_command_ns = max(self.last_thrust_command_ns, stamp)

    def _on_estimate(self, msg: WrenchStamped) -> None:
        self.estimate[msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec] = msg.wrench.force.x

    def _on_truth(self, msg: WrenchStamped) -> None:
        self.truth[msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec] = msg.wrench.force.x

    def _on_clock(self, msg: Clock) -> None:
        self.clock = msg.clock.sec + msg.clock.nanosec * 1e-9

    def _spin(self) -> None:
        while not self._stop.is_set():
            self.executor.spin_once(timeout_sec=0.05)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5)
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


def start(scenario: Path | str, logs: Path, bag: Path, *args: str) -> subprocess.Popen[str]:
    """``run_scenario.sh SCENARIO`` in this session's domain, its node logs in ``logs``, its bag in ``bag``."""
    return subprocess.Popen(["bash", str(SCRIPT), str(scenario), "--domain-id", str(DOMAIN), "--log-dir", str(logs),
                             "--out", str(bag), *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def running(proc: subprocess.Popen[str], predicate: Any) -> Any:
    """``predicate`` for :func:`wait_until` that fails at once, with the run's output, once the run has ended."""
    def check() -> Any:
        value = predicate()
        if not value and proc.poll() is not None:
            out = proc.stdout.read() if proc.stdout is not None else ""
            msg = f"the run ended (exit code {proc.returncode}) before the event:\n{out[-3000:]}"
            raise AssertionError(msg)
        return value
    return check


def scenario_copy(tmp_path: Path, name: str, changes: dict[str, dict[str, Any]]) -> Path:
    data = yaml.safe_load(find_scenario(name).read_text())
    for node, params in changes.items():
        data.setdefault(node, {"ros__parameters": {}})["ros__parameters"].update(params)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def first_applied(probe: Probe, since: float, test: Any) -> tuple[float, float, int] | None:
    """The first ``actuators/applied`` (wall, thrust, stamp) received after wall time ``since`` whose thrust
    passes ``test``."""
    return next((a for a in list(probe.applied) if a[0] > since and test(a[1])), None)


def estimated_after(probe: Probe, stamp_ns: int, count: int) -> list[int] | None:
    """Stamps after ``stamp_ns`` with both a disturbance estimate and its truth, once there are ``count``."""
    stamps = sorted(s for s in list(probe.estimate) if s in probe.truth and s > stamp_ns)
    return stamps if len(stamps) >= count else None


def thrusts_after(probe: Probe, since: float, count: int) -> list[float] | None:
    """Applied thrusts received after wall time ``since``, once there are ``count`` of them."""
    after = [t for w, t, _ in list(probe.applied) if w > since]
    return after if len(after) >= count else None


def thrust_run_after(probe: Probe, since: float, count: int) -> list[int] | None:
    """Stamps of the first ``count`` consecutive applied steps after wall time ``since`` that all carry
    thrust (> 0.5 N), once there are such."""
    run: list[int] = []
    for wall, thrust, stamp in list(probe.applied):
        if wall > since:
            run = [*run, stamp] if thrust > 0.5 else []
            if len(run) == count:
                return run
    return None


@pytest.fixture
def probe():
    p = Probe()
    yield p
    p.close()


#: Plant seconds of every run: longer than all its waits together; each run is stopped once its checks are done.
RUN_DURATION = 600.0


def test_realtime_controller_kill_fail_safe_and_restart(tmp_path, probe):
    logs = tmp_path / "logs"
    scenario = scenario_copy(tmp_path, "xauv_case2", {"plant": {"command_timeout": 0.5}})
    proc = start(scenario, logs, tmp_path / "bag", "--realtime", "--duration", str(RUN_DURATION))
    restarted: subprocess.Popen[bytes] | None = None
    try:
        # the loop runs and this probe follows the controller (matched with its publisher: a process that
        # starts late on a loaded machine is discovered late), so it has the controller's last command
        # and the allocator (each publisher is matched on its own: one can reach this probe seconds after another)
        wait_until(running(proc, lambda: sum(1 for _, thrust, _ in list(probe.applied) if thrust > 0.5) > 50
                           and probe.commands > 50 and probe.last_thrust_command_ns > 0), timeout=90,
                   what="closed-loop thrust, the controller's commands and the allocator's thrust commands")
        pid = node_pid(str(logs), "xauv_controller")
        cmdline = (Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0"))[:-1]
        environ = dict(kv.split(b"=", 1) for kv in Path(f"/proc/{pid}/environ").read_bytes().split(b"\0") if b"=" in kv)
        t_kill = time.monotonic()
        os.kill(pid, signal.SIGKILL)
        zero = wait_until(running(proc, lambda: first_applied(probe, t_kill, lambda thrust: thrust == 0.0)),
                          timeout=20, what="zero thrust after the kill")
        # the fail-safe holds: 50 more steps (1 s at 50 Hz) all at zero thrust before the restart
        held = wait_until(running(proc, lambda: thrusts_after(probe, zero[0], 50)), timeout=30,
                          what="50 steps after the fail-safe")
        assert all(t == 0.0 for t in held)
        # judged in plant time (the stamps), as the standalone client test does: on a loaded machine the wall
        # clock also counts the processes' and this probe's scheduling delays.  From the allocator's last
        # command with thrust, its answer to the last controller command that reached the loop (the plant's
        # command; a writer killed mid-send may not have reached this probe with its very last message, the
        # allocator lives on): 1 s of steps after the zero, every such message has arrived
        last_command = probe.last_command_ns
        last_thrust = probe.last_thrust_command_ns
        reaction = (zero[2] - PERIOD_NS - last_thrust) * 1e-9   # the zero holds from one period before its stamp
        print(f"\nfail-safe after kill -9 of the controller: zero thrust from {reaction * 1e3:.0f} ms plant time "
              f"after the last command with thrust {last_thrust * 1e-9:.2f} s (the controller's last seen here: "
              f"{last_command * 1e-9:.2f} s; arrived {(zero[0] - t_kill) * 1e3:.0f} ms wall after the kill); "
              f"command_timeout 0.5 s, period 0.02 s")
        assert last_thrust > 0
        assert reaction <= 0.5 + PERIOD_NS * 1e-9 + 1e-9
        t_restart = time.monotonic()
        restarted = subprocess.Popen(cmdline, env={k.decode(): v.decode() for k, v in environ.items()},
                                     stdout=(tmp_path / "restarted.log").open("wb"), stderr=subprocess.STDOUT)
        # judged once the restarted controller is up and matched: its first command has reached this probe
        wait_until(running(proc, lambda: probe.last_command_ns > last_command), timeout=90,
                   what="a command of the restarted controller")
        t_matched = time.monotonic()
        back = wait_until(running(proc, lambda: first_applied(probe, t_restart, lambda thrust: thrust > 0.5)),
                          timeout=30, what="thrust after the restart")
        print(f"restarted controller took over after {back[0] - t_restart:.2f} s (process start included; its "
              f"first command reached the probe after {t_matched - t_restart:.2f} s)")
        # the loop runs again: 25 consecutive steps (0.5 s) with thrust; a step late under load may still
        # go fail-safe for a moment, so this is an event with a deadline, not a share of a fixed window
        wait_until(running(proc, lambda: thrust_run_after(probe, back[0], 25)), timeout=60,
                   what="25 consecutive steps with thrust after the takeover")
        # the observer kept estimating through the fault: after the restart its surge estimate
        # matches the applied disturbance (about 1.5 N, swinging by 0.6 N) as closely as before
        after = wait_until(running(proc, lambda: estimated_after(probe, back[2], 20)), timeout=30,
                           what="20 disturbance estimates after the takeover")
        errors = [abs(probe.estimate[s] - probe.truth[s]) for s in after[-50:]]
        print(f"surge disturbance estimate error over the last {len(errors)} steps after the restart: "
              f"max {max(errors):.4f} N")
        assert max(errors) < 0.03
        # the launcher kept the run going through the death (the waits above fail once the run ends); stop it
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=60)
        assert proc.returncode == 130, out
        assert "controller_nodes/xauv_controller exited early with code -9" in out
        assert "the run goes on" in out
    finally:
        if restarted is not None:
            restarted.send_signal(signal.SIGINT)
            restarted.wait(timeout=15)
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_lockstep_hung_controller_aborts_plant_with_3(tmp_path, probe):
    logs = tmp_path / "logs"
    scenario = scenario_copy(tmp_path, "xauv_open_loop", {"plant": {"lockstep_timeout": 1.5, "duration": RUN_DURATION}})
    proc = start(scenario, logs, tmp_path / "bag")
    pid = None
    try:
        wait_until(running(proc, lambda: probe.clock > 2.0), timeout=60, what="the run to start")
        pid = node_pid(str(logs), "standin_controller")
        os.kill(pid, signal.SIGSTOP)
        t_stop = time.monotonic()
        plant = node_pid(str(logs), "xauv_plant")
        wait_until(lambda: plant not in processes_with(str(logs)), timeout=20, what="the plant to abort")
        print(f"\nlock-step abort {time.monotonic() - t_stop:.2f} s after the controller hung (timeout 1.5 s)")
        os.kill(pid, signal.SIGCONT)       # lets it take the launcher's SIGINT
        out, _ = proc.communicate(timeout=30)
        assert proc.returncode == 1
        assert "plant_sim_node/xauv_plant exited with code 3" in out, out
        plant_log = (logs / "plant_sim_node__xauv_plant.log").read_text()
        assert "no valid 'actuators/command'" in plant_log and "aborting the run" in plant_log
        assert not processes_with(str(logs))
    finally:
        if pid is not None and pid in processes_with(str(logs)):
            os.kill(pid, signal.SIGKILL)
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_recorder_sigkill_bag_recovers_to_last_flush(tmp_path, probe):
    logs, bag = tmp_path / "logs", tmp_path / "bag"
    scenario = scenario_copy(tmp_path, "xauv_open_loop", {"plant": {"duration": RUN_DURATION},
                                                          "recorder": {"chunk_size": 65536}})
    proc = start(scenario, logs, bag)
    try:
        wait_until(running(proc, lambda: probe.clock > 20.0), timeout=90, what="20 s of sim time")
        os.kill(node_pid(str(logs), "recorder"), signal.SIGKILL)
        steps_sent = int(probe.clock / 0.02) + 1
        out, _ = proc.communicate(timeout=30)
        assert proc.returncode == 1 and "marine_bags/recorder exited early with code -9" in out, out
        assert not processes_with(str(logs))
        rec = subprocess.run([MARINE, "bag", "recover", str(bag)], capture_output=True, text=True, timeout=60)
        assert rec.returncode == 0, rec.stdout + rec.stderr
        with BagReader(bag) as reader:
            stamps = [m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for _, m in reader.read_topic("/odom")]
        assert stamps == [k * 20_000_000 for k in range(len(stamps))]     # a contiguous prefix from step 0
        print(f"\nrecorder killed at ~{steps_sent} steps: {len(stamps)} odometry steps recovered "
              f"(lost {steps_sent - len(stamps)}, the unflushed tail)")
        assert len(stamps) > 0.5 * steps_sent
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_sigint_to_run_scenario_stops_everything_and_closes_the_bag(tmp_path, probe):
    logs, bag = tmp_path / "logs", tmp_path / "bag"
    scenario = scenario_copy(tmp_path, "xauv_open_loop", {"plant": {"duration": RUN_DURATION}})
    proc = start(scenario, logs, bag)
    try:
        wait_until(running(proc, lambda: probe.clock > 5.0), timeout=90, what="5 s of sim time")
        # run_scenario.sh (which execs marine run), plant, controller, recorder
        assert len(processes_with(str(logs))) >= 4
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=40)
        assert proc.returncode == 130, out
        assert not processes_with(str(logs))               # no orphan
        report = check_bag(bag)
        assert report.metadata_counts_match and report.messages > 0
        meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
        with BagReader(bag) as reader:
            odom = [m.header.stamp for _, m in reader.read_topic("/odom")]
        counts = {t["topic_metadata"]["name"]: t["message_count"] for t in meta["topics_with_message_count"]}
        assert counts["/odom"] == len(odom) > 200
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
