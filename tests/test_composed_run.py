"""The composed mode (every node of a scenario in one process on one executor, messages between
them delivered in-process) against the default multi-process run: the same bag; and every
message still reaches a subscriber outside the process.

Seed 002 Case 2, 2 s (100 control steps), recorded once as six processes and once composed: every
topic except ``diagnostics`` (its statuses carry readiness texts and wall-time counters) holds
byte-identical payloads in both bags, at least one message per control step.  Each topic's
payloads are compared as sorted lists (the stamp is inside every payload; how the two recorders
interleave topics at one log time is not part of the run).  During the composed run a second
recorder runs in its own process (``outside_recorder``): its bag holds the same payloads as the
in-process recorder's, so DDS still carries every message out of the process while the nodes of
the process get theirs in-process (the log counts the in-process deliveries, and no node rejected
a message: nothing arrived twice).  Also: the composed run's nodes keep their own names and
parameters, and the launcher refuses a composed real-time run.
"""

from __future__ import annotations

import functools
import os
import re
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from waiting import wait_until

from marine_bags.reader import BagReader
from marine_msgs_py.errors import ParameterError
from marine_tools.composed import node_entry
from marine_tools.launcher import ros_environment, run_scenario

pytestmark = pytest.mark.ros

DURATION = 2.0
STEPS = 100
NODES = ("/plant", "/guidance", "/observer", "/controller", "/allocator", "/recorder")


def _payloads(bag_dir) -> dict[str, list[bytes]]:
    reader = BagReader(bag_dir)
    payloads: dict[str, list[bytes]] = {}
    for message in reader.messages():
        payloads.setdefault(message.topic, []).append(bytes(message.data))
    reader.close()
    return payloads


def _start_outside_recorder(base: Path, domain_id: int) -> tuple[subprocess.Popen[bytes], Path]:
    """A recorder in its own process, subscribed before the run starts (its log says when)."""
    log = base / "outside.log"
    peers = ",".join(n.lstrip("/") for n in NODES)
    command = [sys.executable, "-m", "marine_bags.recorder_node", "--ros-args", "-r", "__node:=outside_recorder",
               "-p", f"output_dir:={base / 'outside'}", "-p", "durability:=transient_local",
               "-p", f"start_peers:=[{peers}]"]
    with log.open("wb") as out:
        proc = subprocess.Popen(command, env=ros_environment(domain_id), stdout=out, stderr=subprocess.STDOUT)

    def recording() -> bool:
        assert proc.poll() is None, log.read_text()
        return b"recording" in log.read_bytes()
    wait_until(recording, timeout=60.0, what="the outside recorder to start recording", poll=0.1)
    return proc, log


def _record(base, name: str, *, composed: bool):
    domain_id = int(os.environ["ROS_DOMAIN_ID"])      # the session's (tests/conftest.py)
    outside = _start_outside_recorder(base, domain_id) if composed else None
    plant: dict[str, object] = {"duration": DURATION}
    if outside is not None:   # step 0 waits for the outside recorder too (matched before the run, not after it)
        plant["start_after_nodes"] = [n.lstrip("/") for n in NODES if n != "/plant"] + ["outside_recorder"]
    result = run_scenario("xauv_case2", bag_dir=base / name, overrides={"plant": plant},
                          domain_id=domain_id, log_dir=base / f"{name}-logs", progress=False, composed=composed)
    outside_payloads = None
    if outside is not None:
        proc, log = outside
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=30) == 0, log.read_text()
        outside_payloads = _payloads(base / "outside")
    assert result.returncode == 0, result.explain()
    assert result.bag_dir is not None
    return result, _payloads(result.bag_dir), outside_payloads


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("composed")
    return _record(base, "multi", composed=False), _record(base, "composed", composed=True)


def test_composed_bag_has_the_multi_process_payloads(runs):
    (_, multi, _), (_, composed, _) = runs
    loop_topics = sorted(t for t in multi if not t.endswith("/diagnostics"))
    assert sorted(t for t in composed if not t.endswith("/diagnostics")) == loop_topics
    assert {"/odom", "/actuators/command", "/wrench/command", "/disturbance/estimate", "/clock"} <= set(loop_topics)
    for topic in loop_topics:
        assert len(multi[topic]) >= STEPS, topic
        assert sorted(composed[topic]) == sorted(multi[topic]), topic


def test_composed_run_is_one_process_of_separately_named_nodes(runs):
    _, (result, composed, _) = runs
    assert list(result.exit_codes) == ["plant_sim_node/xauv_plant"]       # one process
    assert [log.name for log in result.log_dir.glob("*.log")] == ["composed.log"]
    statuses = composed["/diagnostics"]
    for node in NODES:       # every node reports its own health under its own name
        assert any(node.encode() in payload for payload in statuses), node


def test_a_subscriber_outside_the_composed_process_gets_every_message(runs):
    _, (result, inside, outside) = runs
    loop_topics = sorted(t for t in inside if not t.endswith("/diagnostics"))
    assert sorted(t for t in outside if not t.endswith("/diagnostics")) == loop_topics
    for topic in loop_topics:
        assert len(outside[topic]) >= STEPS, topic
        assert sorted(outside[topic]) == sorted(inside[topic]), topic
    log = (result.log_dir / "composed.log").read_text()
    deliveries = re.findall(r"in-process deliveries: (\d+)", log)
    assert deliveries and int(deliveries[0]) >= 10 * STEPS, log[-2000:]    # the loop ran in-process
    assert "rejected" not in log and "no in-process delivery" not in log, log[-2000:]


def test_composed_entry_of_the_recorder_is_its_shared_executor_variant():
    entry = node_entry("marine_bags/recorder")
    assert isinstance(entry.composed_factory, functools.partial)
    assert entry.composed_factory.keywords == {"polled": False}
    plant = node_entry("plant_sim_node/xauv_plant")
    assert plant.composed_factory is plant.factory


def test_composed_real_time_run_is_refused(tmp_path):
    with pytest.raises(ParameterError, match="lock-step only"):
        run_scenario("xauv_case2", realtime=True, composed=True, log_dir=tmp_path, progress=False)


def test_a_composed_run_started_in_a_source_checkout_runs_the_launchers_modules(tmp_path, monkeypatch):
    # the composed process is started with -m: from a directory holding the project's packages (a checkout's
    # root) it imported those instead of the installed ones, so an installed compiled build ran pure, and its
    # Fast DDS profile path differed from the launcher's, so its nodes talked through DDS
    checkout = tmp_path / "checkout"
    decoy = checkout / "marine_tools"
    decoy.mkdir(parents=True)
    (decoy / "__init__.py").write_text("")
    (decoy / "composed.py").write_text("raise SystemExit(7)\n")
    monkeypatch.chdir(checkout)
    result = run_scenario("xauv_case2", composed=True, overrides={"plant": {"duration": 0.2}},
                          log_dir=tmp_path / "logs", bag_dir=tmp_path / "bag", progress=False)
    assert result.returncode == 0, result.explain()
    log = (result.log_dir / "composed.log").read_text()
    assert re.findall(r"in-process deliveries: (\d+)", log) and "no in-process delivery" not in log, log[-2000:]
