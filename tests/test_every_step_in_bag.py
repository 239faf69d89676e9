"""Every plant step is in the bag exactly once, in every run mode (docs/BAGS.md, "Recording").

One short launcher run per mode, each recorded: lock-step and real-time closed loop (the ROV's sliding
mode control, four processes), the XAUV open loop (the stand-in controller) in real time, and the
composed lock-step run.  The bag's
``odom`` stamps must read 0, T, 2T, ... up to the plant's last step, each once: no step before the
recorder matched is lost, none is recorded twice.  In real time this holds because the plant's step 0
waits for the recorder's readiness (docs/CONVENTIONS.md, "Time and determinism"); the wait is in the
plant's log and its diagnostics (flag ``start_wait_s``), and is printed (``-s``).  In process, the
real-time start gate itself: it opens on the recorder's confirmed readiness, and without it at the
timeout anyway (flag ``start_gate``).
"""

from __future__ import annotations

import os
import re
import signal
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import QoSProfile
from sensor_msgs.msg import JointState
from test_node_faults import XAUV_PLANT, capture_all, make, xauv
from waiting import wait_until

from marine_bags.reader import BagReader
from marine_msgs_py.node_base import READINESS_KEY
from marine_msgs_py.topics import ACTUATORS_COMMAND
from marine_tools.launcher import run_scenario
from marine_tools.record import record_from_bag
from marine_tools.scenario import load_scenario

pytestmark = pytest.mark.ros

#: (scenario, mode, sim seconds): short runs, the start-up is what is under test.
RUNS = [
    ("rov5_smc", "lockstep", 1.0),
    ("rov5_smc", "realtime", 1.0),
    ("xauv_open_loop", "realtime", 1.0),
    ("xauv_open_loop", "composed", 1.0),
]
WAIT = re.compile(r"real-time: step 0 after ([0-9.]+) s")
#: Wall seconds a run may take before its processes are killed (a lock-step start that never comes).
DEADLINE_S = 120.0


def kill_processes_of(marker: str) -> None:
    """SIGKILL every process whose command line contains ``marker`` (the run's own log folder)."""
    for entry in Path("/proc").iterdir():
        try:
            if entry.name.isdigit() and marker.encode() in (entry / "cmdline").read_bytes():
                os.kill(int(entry.name), signal.SIGKILL)
        except OSError:
            continue


def plant_start_wait(bag: Path) -> str | None:
    """The ``start_wait_s`` flag of the plant's first diagnostics status in the bag (None: not there)."""
    with BagReader(bag) as reader:
        for _, array in reader.read_topic("/diagnostics"):
            for status in array.status:
                if status.name == "/plant":
                    return next((kv.value for kv in status.values if kv.key == "start_wait_s"), None)
    return None


@pytest.mark.parametrize(("scenario", "mode", "duration"), RUNS, ids=[f"{s}-{m}" for s, m, _ in RUNS])
def test_every_plant_step_is_in_the_bag_exactly_once(tmp_path: Path, scenario: str, mode: str,
                                                      duration: float) -> None:
    watchdog = threading.Timer(DEADLINE_S, kill_processes_of, (str(tmp_path / "logs"),))
    watchdog.start()
    try:
        result = run_scenario(scenario, bag_dir=tmp_path / "bag", realtime=mode == "realtime",
                              composed=mode == "composed", overrides={"plant": {"duration": duration}},
                              domain_id=int(os.environ["ROS_DOMAIN_ID"]), log_dir=tmp_path / "logs", progress=False)
    finally:
        watchdog.cancel()
    assert result.returncode == 0, result.explain()
    period_ns = round(float(load_scenario(scenario).parameters("plant")["control_period"]) * 1e9)
    steps = round(duration * 1e9 / period_ns)
    stamps = record_from_bag(tmp_path / "bag").stamps("odom")
    expected = np.arange(steps + 1, dtype=np.int64) * period_ns
    missing = sorted(set(expected.tolist()) - set(stamps.tolist()))
    print(f"\n{scenario} {mode}: {len(stamps)} odom steps in the bag of {steps + 1}, missing {missing[:5]}")
    assert stamps.tolist() == expected.tolist(), f"missing {missing[:10]}, {len(stamps)} of {steps + 1} recorded"
    if mode == "realtime":
        log = next(tmp_path.joinpath("logs").glob("plant_sim_node__*.log")).read_text()
        waited = WAIT.search(log)
        assert waited is not None and "starting anyway" not in log, log[-2000:]
        assert plant_start_wait(tmp_path / "bag") == waited.group(1)
        print(f"the plant's step 0 waited {waited.group(1)} s for the recorder")


def recorder_ready() -> DiagnosticArray:
    """The recorder's readiness status, ready."""
    return DiagnosticArray(status=[DiagnosticStatus(name="/recorder/start", hardware_id="/recorder",
                                                    values=[KeyValue(key=READINESS_KEY, value="true")])])


@pytest.mark.parametrize("recorder", [True, False], ids=["recorder-ready", "no-recorder"])
def test_realtime_step_0_waits_for_the_named_recorder_at_most_its_timeout(context, recorder: bool) -> None:
    timeout_s = 30.0 if recorder else 1.0      # ready: long enough for discovery on a loaded machine
    node = make(XAUV_PLANT, context, {**xauv("plant"), "mode": "realtime", "start_after_nodes": ["recorder"],
                                      "realtime_start_timeout": timeout_s})
    outside = rclpy.create_node("recorder" if recorder else "outside", context=context)   # stand-in, and the command
    outside.create_publisher(JointState, ACTUATORS_COMMAND, QoSProfile(depth=10))
    executor = SingleThreadedExecutor(context=context)
    for n in (node, outside):
        executor.add_node(n)
    sent = capture_all(node)
    try:
        if recorder:     # ready, and ready again once every named node is up (as in lock-step)
            node.on_readiness(recorder_ready())
            all_up = node._all_ready_wall
            wait_until(lambda: time.monotonic() > all_up, timeout=1.0, what="the wall clock to pass the all-up time")
            node.on_readiness(recorder_ready())
        wait_until(lambda: any(topic.endswith("/odom") for topic, _ in sent), timeout=timeout_s + 10.0, what="step 0",
                   spin=lambda s: executor.spin_once(timeout_sec=s))
    finally:
        executor.shutdown()
        outside.destroy_node()
        node.destroy_node()
    waited = float(node.health.flags["start_wait_s"])
    assert (waited < timeout_s) == recorder, waited
    assert ("start_gate" in node.health.flags) != recorder
    if not recorder:
        assert node.health.flags["start_gate"] == "timed out: nodes ['recorder'] not ready"
        assert waited >= timeout_s
