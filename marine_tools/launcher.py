"""Run a scenario as one OS process per node (what ``scripts/run_scenario.sh`` calls).

Each ``package/executable`` of the scenario starts with ``ros2 run`` when the ros2 CLI and an
ament install of the package exist, otherwise as the console script of this environment.  The
launcher sets ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` and a run-unique ``ROS_DOMAIN_ID``
(unless one is given), shows progress from ``/clock``, waits for the plant to finish, stops every
other node with SIGINT (the recorder last), and exits non-zero if any node failed.  A node that dies
stops a lock-step run at once; in real time the run goes on (the plant holds its fail-safe, a
restarted node can take over) and the death is reported at the end.  Children get
SIGTERM if the launcher itself dies, so no orphan is left.

CPU scheduling in lock-step (Linux; any user may choose it, no privilege needed): every node runs
under ``SCHED_BATCH``, so a node woken by a message waits for the running one to finish its
callback instead of preempting it (on a 2-core machine a woken reader used to interrupt the
publisher between two of its messages, and the control step waited for both).  In interleaved A/B
runs on the 2-vCPU machine (8 pairs of 20 s of seed 002 Case 2, six processes, ``use_sim_time``
false) it took the median step from 2.80 to 2.39 ms.  Lowering the priority (nice +10) of the
nodes off the critical path gained more (2.20 -> 1.91 ms) but starved their DDS threads: the
recorder then matched some publishers so late that a test bag lacked the first 263 estimates.
Real-time runs keep the default policy.

Composed (``--composed``, lock-step only): every node of the scenario in one process on one
executor (:mod:`marine_tools.composed`), still separate nodes with their own names, parameters and
topics; the bag's payloads are byte-identical to the multi-process run's.  Its log is
``composed.log``, its exit code the plant's; it replaces the per-node processes, not the protocol.

Lock-step start: the plant's step 0 waits for the readiness of the scenario's own nodes, named in
its ``start_after_nodes`` (the scenario's sections), not for a count of subscribers; in real time,
with a bag, for the recorder's only (at most the plant's ``realtime_start_timeout``).  The loop
nodes keep their default volatile subscriptions (an outside publisher with rclpy's default QoS
reaches them in either mode); the recorder of a lock-step run subscribes transient-local (see
:func:`run_scenario`), in real time volatile (its default).
"""

from __future__ import annotations

import argparse
import ctypes
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any

import yaml

from marine_msgs_py.errors import MarineError, ParameterError
from marine_tools.fleet import Fleet
from marine_tools.scenario import Scenario, load_scenario

__all__ = ["LaunchResult", "executable_command", "main", "run_fleet", "run_scenario", "ros_environment"]

RECORDER = "marine_bags/recorder"
STOP_TIMEOUT_S = 15.0
#: Python's ``-P``: a child started with ``-m`` or ``-c`` does not put the working directory first on its path.
#: Started from a source checkout (the repository root) it would otherwise import the checkout's pure modules
#: instead of the installed (compiled) ones the launcher runs, and a composed process would find the launcher's
#: Fast DDS profile at another path and fall back to DDS between its own nodes.
SAFE_PATH = ("-P",)


@dataclass
class LaunchResult:
    """What a run did: the launcher's exit code, each node's exit code, where the bag went."""

    returncode: int
    exit_codes: dict[str, int]
    bag_dir: Path | None
    log_dir: Path
    wall_time: float
    sim_time: float = 0.0
    failures: list[str] = field(default_factory=list)

    def explain(self, lines: int = 12) -> str:
        """The failures, then the last ``lines`` lines of every node's log (what a failed run or test
        prints: a step the plant waited for in vain is lost in another node's log)."""
        parts = list(self.failures)
        for log in sorted(self.log_dir.glob("*.log")):
            parts.append(f"--- {log.name}")
            parts += [f"    {line}" for line in log.read_text(errors="replace").splitlines()[-lines:]]
        return "\n".join(parts)


def ros_environment(domain_id: int | None = None) -> dict[str, str]:
    """The environment of every node: loopback discovery, a run-unique domain, Fast DDS with our
    XML defaults (:data:`~marine_msgs_py.qos.FASTDDS_PROFILES_FILE`) unless a profile file is set."""
    env = dict(os.environ)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
    if "FASTRTPS_DEFAULT_PROFILES_FILE" not in env:    # Fast DDS 2.x's name for it
        from marine_msgs_py.qos import FASTDDS_PROFILES_FILE  # imports rclpy: only when nodes start
        env["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(FASTDDS_PROFILES_FILE)
    if domain_id is not None:
        env["ROS_DOMAIN_ID"] = str(domain_id)
    elif "ROS_DOMAIN_ID" not in env:
        env["ROS_DOMAIN_ID"] = str(10 + os.getpid() % 90)
    env["PYTHONUNBUFFERED"] = "1"
    return env


def _ament_has(package: str) -> bool:
    try:
        from ament_index_python.packages import get_package_prefix
        get_package_prefix(package)
    except Exception:  # noqa: BLE001 - any failure means "not an ament install"
        return False
    return True


def executable_command(package: str, executable: str) -> list[str]:
    """The command that starts ``package/executable`` here."""
    if shutil.which("ros2") and _ament_has(package):
        return ["ros2", "run", package, executable]
    script = Path(sys.executable).parent / executable
    if script.is_file() and os.access(script, os.X_OK):
        return [str(script)]
    for ep in metadata.entry_points(group="console_scripts"):
        if ep.name == executable:
            module, _, func = ep.value.partition(":")
            return [sys.executable, *SAFE_PATH, "-c", f"import sys, {module} as m; sys.exit(m.{func}())"]
    msg = f"executable '{package}/{executable}' not found (no ros2 CLI, no console script '{executable}')"
    raise ParameterError(msg)


def _die_with_parent() -> None:
    """preexec_fn: SIGTERM this child when the launcher dies (Linux prctl PR_SET_PDEATHSIG)."""
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)
    except OSError:
        pass


def _lockstep_child() -> None:
    """preexec_fn of a lock-step node: die with the launcher, run under SCHED_BATCH."""
    _die_with_parent()
    try:
        os.sched_setscheduler(0, os.SCHED_BATCH, os.sched_param(0))
    except OSError:
        pass


def _channel_types(scenario: Scenario) -> list[str]:
    """``topic=pkg/msg/Type`` of every channel of the scenario's nodes whose type the recorder does not know."""
    from marine_msgs_py.cdr import ros_type_name
    from marine_msgs_py.topics import TOPIC_TYPES
    from marine_tools.components import channels_of_scenario

    out = []
    for topic, channel in channels_of_scenario(scenario).items():
        name = ros_type_name(channel.msg_type)
        if TOPIC_TYPES.get(topic) != name:
            out.append(f"{topic}={name}")
    return out


def _command_sources(scenario: Scenario) -> dict[str, list[str]]:
    """``{section: ["topic=writer", ...]}`` of the scenario's command inputs (docs/FAULTS.md, "Command
    arbitration"): the plant's command and every other node's (non-soft) input that a reference, guidance,
    controller or allocator node of the scenario writes, each with that writer."""
    from marine_msgs_py.arbitration import COMMAND_ROLES
    from marine_tools.components import build_components

    plant_section, plant, others = build_components(scenario)
    writers = {ch.topic: section for section, component in others.items()
               if scenario.nodes[section][1].role in COMMAND_ROLES for ch in component.outputs.values()}
    inputs = {plant_section: [plant.command.channel.topic],
              **{section: [p.channel.topic for p in c.inputs.values() if not p.soft] for section, c in others.items()}}
    return {section: [f"{t}={writers[t]}" for t in topics if writers.get(t, section) != section]
            for section, topics in inputs.items()}


def _merged_scenario(scenario: Scenario, overrides: Mapping[str, Mapping[str, Any]], directory: Path,
                     suffix: str = "") -> Path:
    data = yaml.safe_load(scenario.text)
    for node, params in overrides.items():
        section = data.setdefault(node, {"ros__parameters": {}})["ros__parameters"]
        for dotted, value in params.items():
            target = section
            *parents, leaf = dotted.split(".")
            for key in parents:
                target = target.setdefault(key, {})
            target[leaf] = value
    path = directory / f"{scenario.name}{suffix}.yaml"
    path.write_text(f"# scenario {scenario.name} with the run's overrides\n" + yaml.safe_dump(data, sort_keys=False))
    return path


class _Progress:
    """Follows ``/clock`` in a background thread and prints sim time reached and the sim/wall rate."""

    def __init__(self, name: str, total: float, env: Mapping[str, str], stream: Any) -> None:
        self.name, self.total, self.stream = name, total, stream
        self.sim_time = 0.0
        self._stop = threading.Event()
        self._env = env
        self._thread = threading.Thread(target=self._run, daemon=True)

    def start(self) -> None:
        self._thread.start()

    def _run(self) -> None:
        os.environ["ROS_DOMAIN_ID"] = self._env["ROS_DOMAIN_ID"]
        os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        import rclpy
        from rclpy.qos import qos_profile_sensor_data
        from rosgraph_msgs.msg import Clock

        context = rclpy.Context()
        rclpy.init(context=context, signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
        node = rclpy.create_node("run_scenario_progress", context=context)

        first_clock: list[float] = []   # (wall, sim) time of the first /clock received: start-up is not sim time
        next_print = [math.inf]          # the first line one wall second after the first /clock

        def on_clock(msg: Clock) -> None:
            self.sim_time = msg.clock.sec + msg.clock.nanosec * 1e-9
            if not first_clock:
                first_clock.extend((time.monotonic(), self.sim_time))
                next_print[0] = first_clock[0] + 1.0

        node.create_subscription(Clock, "/clock", on_clock, qos_profile_sensor_data)
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(node)
        while not self._stop.is_set():
            executor.spin_once(timeout_sec=0.1)
            now = time.monotonic()
            if now >= next_print[0]:
                next_print[0] = now + (1.0 if self.stream.isatty() else 5.0)
                share = 100.0 * self.sim_time / self.total if self.total > 0 else 0.0
                rate = (self.sim_time - first_clock[1]) / max(now - first_clock[0], 1e-3)
                print(f"[{self.name}] sim {self.sim_time:8.2f} / {self.total:.2f} s ({share:5.1f} %)  "
                      f"sim/wall {rate:6.2f}x", file=self.stream, flush=True)
        node.destroy_node()
        rclpy.try_shutdown(context=context)

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5.0)


def _stop(proc: subprocess.Popen[bytes], timeout: float) -> None:
    if proc.poll() is not None:
        return
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def run_scenario(
    scenario_name: str | os.PathLike[str] | Scenario,
    *,
    bag_dir: str | os.PathLike[str] | None = None,
    realtime: bool = False,
    overrides: Mapping[str, Mapping[str, Any]] | None = None,
    domain_id: int | None = None,
    log_dir: str | os.PathLike[str] | None = None,
    progress: bool = True,
    stream: Any = None,
    composed: bool = False,
) -> LaunchResult:
    """Start every node of the scenario as its own process (``composed``: all in one process on
    one executor), wait for the plant, stop the rest."""
    stream = stream or sys.stderr
    if composed and realtime:
        msg = "the composed mode is lock-step only (real-time nodes would share one thread's timing)"
        raise ParameterError(msg)
    scenario = scenario_name if isinstance(scenario_name, Scenario) else load_scenario(scenario_name)
    plant_section = scenario.spec.role("plant").section
    logs = Path(log_dir) if log_dir else Path(tempfile.mkdtemp(prefix=f"{scenario.name}-logs-"))
    logs.mkdir(parents=True, exist_ok=True)
    all_overrides: dict[str, dict[str, Any]] = {k: dict(v) for k, v in (overrides or {}).items()}
    executables = list(scenario.executables)
    if realtime:   # every node of the loop (not the recorder) switches: plant timer, watchdogs
        for section in scenario.nodes:
            all_overrides.setdefault(section, {})["mode"] = "realtime"
    bag = Path(bag_dir).resolve() if bag_dir else None
    if bag is None:
        executables = [e for e in executables if e != RECORDER]
    else:
        if bag.exists():
            msg = f"bag directory {bag} exists already: choose a new one"
            raise ParameterError(msg)
        bag.parent.mkdir(parents=True, exist_ok=True)
        if not realtime:
            all_overrides.setdefault("recorder", {}).setdefault("durability", "transient_local")   # see below
        if RECORDER not in executables:
            executables.append(RECORDER)
    # lock-step step 0 waits for the readiness of the scenario's own nodes, by name (not for a count
    # of subscribers, which an outside one would fill): the sections of the nodes that run.  In real
    # time the loop nodes report no readiness (they run from the first odom on); step 0 waits, at most
    # the plant's realtime_start_timeout, for the recorder, so the bag holds every step
    nodes = [k for k in scenario.nodes if k != plant_section]
    if bag is not None:
        nodes.append("recorder")
    awaited = (["recorder"] if bag is not None else [""]) if realtime else nodes
    all_overrides.setdefault(plant_section, {}).setdefault("start_after_nodes", awaited)
    for node in nodes:   # and each waits until it has discovered every other node of the run
        all_overrides.setdefault(node, {}).setdefault("start_peers", [n for n in [plant_section, *nodes] if n != node])
    if bag is not None:   # the recorder takes the type of every topic of the scenario's nodes from their channels
        run = scenario.with_overrides(overrides) if overrides else scenario   # the nodes as they will run
        given = [t for t in run.parameters("recorder").get("topic_types", []) if t]
        channel_types = _channel_types(run)
        all_overrides["recorder"]["topic_types"] = sorted(set(given) | set(channel_types)) or [""]
        if "topics" not in run.parameters("recorder"):
            # the default list is the standard topics: a node's own topic (a switched-on sensor) is added, so
            # the bag holds every input a node read
            from marine_msgs_py.topics import ALL_TOPICS
            extra = [entry.split("=", 1)[0] for entry in channel_types]
            if extra:
                all_overrides["recorder"]["topics"] = [*ALL_TOPICS, *sorted(set(extra) - set(ALL_TOPICS))]
        # the scenario the bag keeps: what to run again, or to play a node's inputs into
        recorded = _merged_scenario(scenario, all_overrides, logs, ".recorded")
        all_overrides["recorder"]["scenario_file"] = str(recorded)
        all_overrides["recorder"]["output_dir"] = str(bag)
    if not realtime:
        # lock-step: every publisher of the run is ours and transient-local, so every subscription
        # requests transient-local too: a reader DDS matches late under load (its writer's side of the
        # match lagging the reader's) still gets step 0 from the writer's history.  Volatile, the
        # recorder missed the first 229 commands in 1 of 4 runs of the lock-step test on 2 busy
        # cores, and a UVMS run once waited 20 s for the command of step 0.  Not in the bag's
        # scenario: a player offers the recorded (volatile) QoS, which a node started from it
        # must match; running it again here sets it again.
        for node in [plant_section, *nodes]:
            if node != "recorder":
                all_overrides.setdefault(node, {}).setdefault("qos_durability", "transient_local")
    # each command input takes the messages of the scenario's writer of its topic only (in either mode); not in
    # the bag's scenario either, so a node started from it takes the inputs a player publishes
    for node, sources in _command_sources(scenario).items():
        if sources:
            all_overrides.setdefault(node, {}).setdefault("command_sources", sources)
    params_file = _merged_scenario(scenario, all_overrides, logs)
    env = ros_environment(domain_id)
    vehicle_args = ["-p", f"vehicle:={scenario.vehicle}"]     # a generic role executable learns its vehicle
    commands = {exe: executable_command(*exe.split("/")) + ["--ros-args", *([] if exe == RECORDER else vehicle_args),
                                                            "--params-file", str(params_file)]
                for exe in executables}
    plants = [exe for exe, role, _ in scenario.nodes.values() if role.role == "plant"]
    if len(plants) != 1:
        msg = f"scenario {scenario.path}: needs exactly one plant executable, has {plants}"
        raise ParameterError(msg)
    plant = plants[0]
    order = [e for e in executables if e == RECORDER] + [e for e in executables if e not in (RECORDER, plant)] + [plant]
    if composed:   # one process of every node (the launcher's order), under the plant's name
        commands = {plant: [sys.executable, *SAFE_PATH, "-m", "marine_tools.composed", *order,
                            "--ros-args", "--params-file", str(params_file)]}
        order = [plant]
    duration = float(all_overrides.get(plant_section, {}).get("duration", scenario.duration))
    log_names = {exe: "composed" if composed else exe.replace("/", "__") for exe in order}
    return _supervise(scenario.name, commands, order, plant, env=env, logs=logs, log_names=log_names,
                      realtime=realtime, duration=duration, progress=progress, stream=stream, bag=bag)


def _supervise(name: str, commands: Mapping[str, list[str]], order: Sequence[str], plant: str, *,
               env: Mapping[str, str], logs: Path, log_names: Mapping[str, str], realtime: bool, duration: float,
               progress: bool, stream: Any, bag: Path | None) -> LaunchResult:
    """Start the processes of ``commands`` in ``order`` (each logging to ``logs/<log name>.log``), wait for
    the ``plant`` process, stop the others (the recorder last), and say how the run went (module docstring)."""
    procs: dict[str, subprocess.Popen[bytes]] = {}
    log_files = {}
    interrupted = False
    watcher = _Progress(name, duration, env, stream)
    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}

    def on_signal(signum: int, _frame: Any) -> None:
        nonlocal interrupted
        interrupted = True

    for s in previous:
        signal.signal(s, on_signal)
    start = time.monotonic()
    failures: list[str] = []
    try:
        if progress:
            watcher.start()
        for exe in order:
            log_files[exe] = (logs / f"{log_names[exe]}.log").open("wb")
            preexec = _die_with_parent if realtime else _lockstep_child
            procs[exe] = subprocess.Popen(commands[exe], env=env, stdout=log_files[exe], stderr=subprocess.STDOUT,
                                          stdin=subprocess.DEVNULL, preexec_fn=preexec)
        while not interrupted:
            if procs[plant].poll() is not None:
                break
            died = [e for e, p in procs.items() if e != plant and p.poll() is not None
                    and f"{e} exited early with code {p.returncode}" not in failures]
            if died:
                failures += [f"{e} exited early with code {procs[e].returncode}" for e in died]
                if not realtime:
                    break
                # real time: the plant holds its fail-safe and a restarted node may take over
                print(f"[{name}] {', '.join(died)} died: the plant goes fail-safe, the run goes on",
                      file=stream, flush=True)
            time.sleep(0.05)
        # stop: the plant first (if still running), then the loop nodes, the recorder last
        for exe in [plant] + [e for e in order if e not in (plant, RECORDER)]:
            _stop(procs[exe], STOP_TIMEOUT_S)
        if RECORDER in procs:
            time.sleep(0.3)   # let the recorder take what DDS has already delivered
            _stop(procs[RECORDER], STOP_TIMEOUT_S)
    finally:
        for p in procs.values():
            if p.poll() is None:
                p.kill()
                p.wait()
        for f in log_files.values():
            f.close()
        if progress:
            watcher.stop()
        for s, handler in previous.items():
            signal.signal(s, handler)
    codes = {e: p.returncode for e, p in procs.items()}
    ok_codes = (0, -signal.SIGINT, 130)
    if codes.get(plant) not in (0,) and not interrupted:
        failures.append(f"{plant} exited with code {codes.get(plant)}")
    failures += [f"{e} exited with code {c}" for e, c in codes.items() if e != plant and c not in ok_codes
                 and f"{e} exited early with code {c}" not in failures]
    returncode = 130 if interrupted else (1 if failures else 0)
    return LaunchResult(returncode=returncode, exit_codes=codes, bag_dir=bag, log_dir=logs,
                     wall_time=time.monotonic() - start, sim_time=watcher.sim_time, failures=failures)


def run_fleet(
    fleet: Fleet,
    *,
    bag_dir: str | os.PathLike[str] | None = None,
    overrides: Mapping[str, Mapping[str, Any]] | None = None,
    domain_id: int | None = None,
    log_dir: str | os.PathLike[str] | None = None,
    progress: bool = True,
    stream: Any = None,
) -> LaunchResult:
    """Run a fleet (docs/FLEETS.md) in lock-step: each member's nodes as processes under its namespace, every
    plant in one ``fleet_plants`` process on one clock, the recorder at the root; ``overrides`` =
    ``{"<namespace>/<section>": {name: value}}`` (``recorder`` for the recorder's)."""
    stream = stream or sys.stderr
    logs = Path(log_dir) if log_dir else Path(tempfile.mkdtemp(prefix=f"{fleet.name}-logs-"))
    logs.mkdir(parents=True, exist_ok=True)
    changes: dict[str, dict[str, Any]] = {k: dict(v) for k, v in (overrides or {}).items()}
    bag = Path(bag_dir).resolve() if bag_dir else None
    if bag is not None:
        if bag.exists():
            msg = f"bag directory {bag} exists already: choose a new one"
            raise ParameterError(msg)
        bag.parent.mkdir(parents=True, exist_ok=True)
    recorder = ["/recorder"] if bag is not None else []
    durable: dict[str, dict[str, Any]] = {}
    for member in fleet.members:
        scenario = member.scenario
        plant_section = scenario.spec.role("plant").section
        nodes = [k for k in scenario.nodes if k != plant_section]
        changes.setdefault(member.section(plant_section), {}).setdefault("start_after_nodes", [*nodes, *recorder])
        for node in nodes:
            peers = [n for n in [plant_section, *nodes] if n != node] + [r.lstrip("/") for r in recorder]
            changes.setdefault(member.section(node), {}).setdefault("start_peers", peers)
        for node in scenario.nodes:   # lock-step: transient-local, as run_scenario says (not in the bag's file)
            durable[member.section(node)] = {"qos_durability": "transient_local"}
        for node, sources in _command_sources(scenario).items():   # and the command arbitration, as there
            if sources:
                durable[member.section(node)]["command_sources"] = sources
    if bag is not None:
        from marine_msgs_py.cdr import ros_type_name
        from marine_tools.components import channels_of_scenario

        types = {f"{m.topic(t)}={ros_type_name(ch.msg_type)}" for m in fleet.members
                 for t, ch in channels_of_scenario(m.scenario).items()}
        recorder_changes = changes.setdefault("recorder", {})
        recorder_changes.setdefault("durability", "transient_local")
        recorder_changes["topic_types"] = sorted(types)
        recorded = logs / f"{fleet.name}.recorded.yaml"
        recorded.write_text(f"# fleet {fleet.name} with the run's overrides\n" + fleet.with_overrides(changes).text)
        recorder_changes["scenario_file"] = str(recorded)
        recorder_changes["output_dir"] = str(bag)
    for key, values in durable.items():
        changes.setdefault(key, {}).update(values)
    run = fleet.with_overrides(changes)
    params_file = logs / f"{fleet.name}.yaml"
    params_file.write_text(f"# fleet {fleet.name} with the run's overrides\n" + run.text)
    env = ros_environment(domain_id)
    commands: dict[str, list[str]] = {}
    plants: list[str] = []
    for member in run.members:
        scenario = member.scenario
        remaps = [arg for source, target in member.remaps for arg in ("-r", f"{source}:={target}")]
        for section, (exe, role, _) in scenario.nodes.items():
            if role.role == "plant":
                plants += ["--plant", member.namespace, scenario.vehicle, exe]
                plants += [arg for source, target in member.remaps
                           for arg in ("--remap", member.namespace, f"{source}:={target}")]
                continue
            commands[member.section(section)] = executable_command(*exe.split("/")) + [
                "--ros-args", "-r", f"__ns:=/{member.namespace}", *remaps, "-p", f"vehicle:={scenario.vehicle}",
                "--params-file", str(params_file)]
    commands["fleet_plants"] = executable_command("plant_sim_node", "fleet_plants") + [
        *plants, "--ros-args", "--params-file", str(params_file)]
    if bag is not None:
        commands[RECORDER] = executable_command(*RECORDER.split("/")) + ["--ros-args", "--params-file",
                                                                         str(params_file)]
    order = [k for k in commands if k == RECORDER] + [k for k in commands if k not in (RECORDER, "fleet_plants")] + \
        ["fleet_plants"]
    log_names = {key: key.replace("/", "__") for key in order}
    return _supervise(fleet.name, commands, order, "fleet_plants", env=env, logs=logs, log_names=log_names,
                      realtime=False, duration=run.duration, progress=progress, stream=stream, bag=bag)


def main(argv: list[str] | None = None) -> int:
    """``run_scenario.sh <scenario> [--bag DIR] [--realtime]``."""
    parser = argparse.ArgumentParser(prog="run_scenario.sh", description=__doc__.split("\n\n")[0])
    parser.add_argument("scenario", help="scenario name (e.g. xauv_case2) or path to a scenario YAML")
    parser.add_argument("--bag", help="record every topic into this new bag directory")
    parser.add_argument("--realtime", action="store_true", help="plant on a wall timer instead of lock-step")
    parser.add_argument("--duration", type=float, help="override the plant's duration (s)")
    parser.add_argument("--log-dir", help="where each node's log goes (default: a new temporary folder)")
    parser.add_argument("--domain-id", type=int, help="ROS_DOMAIN_ID (default: the environment's, else run-unique)")
    parser.add_argument("--composed", action="store_true",
                        help="lock-step: every node in one process on one executor (same bag payloads)")
    args = parser.parse_args(argv)
    try:
        overrides = {}
        if args.duration is not None:
            overrides[load_scenario(args.scenario).spec.role("plant").section] = {"duration": args.duration}
        result = run_scenario(args.scenario, bag_dir=args.bag, realtime=args.realtime, overrides=overrides,
                              domain_id=args.domain_id, log_dir=args.log_dir, composed=args.composed)
    except MarineError as exc:
        print(f"run_scenario: {exc}", file=sys.stderr)
        return 2
    print(f"run_scenario: {'ok' if result.returncode == 0 else 'FAILED'} in {result.wall_time:.1f} s wall; "
          f"node logs in {result.log_dir}" + (f"; bag {result.bag_dir}" if result.bag_dir else ""), file=sys.stderr)
    if result.failures:
        print(result.explain(), file=sys.stderr)
    return result.returncode


if __name__ == "__main__":
    sys.exit(main())
