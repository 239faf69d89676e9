"""The conformance suite: one list of checks run over every registered vehicle (docs/PIPELINE.md).

A vehicle added as a folder is checked by everything here without a line of this file changing: its
registry entry and roles, its scenarios, the bit-exact replay of its golden bags through the generic
nodes, a lock-step ROS run equal to the in-process run (the same record, bit for bit), its evaluation
and report on its golden bags, and the command family's answers and errors on it.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from marine_bags import BagReader
from marine_msgs_py.component import Component, PlantComponent
from marine_msgs_py.registry import ROLE_EXECUTABLES, ROLES, get_vehicle, known_vehicles, resolve
from marine_tools.components import build_components
from marine_tools.evaluate import evaluate_bag, evaluate_record
from marine_tools.golden import BAGS_DIR, golden_duration
from marine_tools.record import RunRecord, record_from_bag
from marine_tools.replay import replay_node, replayable_nodes
from marine_tools.runner import InProcessRun, run_scenario
from marine_tools.scenario import known_scenarios, load_scenario, scenario_of_bag

VEHICLES = known_vehicles()
SCENARIOS = {name: path for name, path in known_scenarios().items()}
BY_VEHICLE = {v: sorted(n for n, p in SCENARIOS.items() if p.parent.name == v) for v in VEHICLES}
GOLDEN = sorted(p.name for p in BAGS_DIR.iterdir() if (p / "metadata.yaml").is_file())


def _golden_of(vehicle: str) -> list[str]:
    return [n for n in GOLDEN if n in BY_VEHICLE[vehicle]]


def test_every_vehicle_folder_is_registered() -> None:
    folders = sorted(p.parent.name for p in Path(resolve("marine_vehicles:__file__")).parent.glob("*/vehicle.py"))
    assert list(VEHICLES) == folders and len(VEHICLES) >= 5


@pytest.mark.parametrize("vehicle", VEHICLES)
def test_registry_entry_and_roles(vehicle: str) -> None:
    spec = get_vehicle(vehicle)
    assert spec.name == vehicle and spec.title and "plant" in spec.roles
    sections = [spec.role(role).section for role in spec.roles]
    assert len(set(sections)) == len(sections), "two roles share a node name"
    for role in spec.roles:
        assert role in ROLES and spec.role(role).role == role
        assert spec.role(role).parameters({}), f"{role} declares no parameter"
    for exe, alias in spec.aliases.items():
        assert exe not in ROLE_EXECUTABLES and alias.role in spec.roles
    assert spec.default_method in spec.methods and spec.default_scenario in BY_VEHICLE[vehicle]
    for column, scenario in spec.paper_runs.items():
        assert scenario in BY_VEHICLE[vehicle], (column, scenario)
    for hook in (spec.evaluate, spec.report, spec.campaign_metrics, spec.tuning, spec.check_scenario):
        assert not hook or resolve(hook) is not None
    assert 0.0 < spec.golden_duration <= 10.0


@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_every_scenario_loads_and_builds_its_components(name: str) -> None:
    scenario = load_scenario(name)
    assert scenario.vehicle in VEHICLES and SCENARIOS[name].parent.name == scenario.vehicle
    _, plant, others = build_components(scenario)
    assert isinstance(plant, PlantComponent) and all(isinstance(c, Component) for c in others.values())
    assert plant.command.channel.topic and plant.outputs


@pytest.mark.parametrize("vehicle", VEHICLES)
def test_every_scenario_of_the_vehicle_has_a_golden_bag(vehicle: str) -> None:
    assert set(BY_VEHICLE[vehicle]) <= set(GOLDEN), "record it: scripts/regenerate_golden_bags.sh NAME"


@pytest.mark.ros
@pytest.mark.parametrize("name", GOLDEN)
def test_golden_bag_replays_bit_exact_through_the_generic_nodes(name: str) -> None:
    with BagReader(BAGS_DIR / name) as reader:
        scenario = scenario_of_bag(reader)
        nodes = sorted(replayable_nodes(scenario))
        results = [replay_node(reader, node) for node in nodes]
    failed = [r.summary() for r in results if not r.ok]
    assert not failed, "\n".join(failed)
    assert {scenario.spec.role("plant").section} <= set(nodes)
    for r in results:
        assert sum(n for t, n in r.compared.items() if t != "/diagnostics") > 0, r.summary()
    with BagReader(BAGS_DIR / name) as reader:     # no path of the machine that recorded it
        assert not any("/tmp/" in v or "/home/" in v or "/work/" in v for v in reader.custom_data.values())


def _assert_same_record(bag: RunRecord, memory: RunRecord) -> None:
    """Equal stamps and values on every topic before the final stamp, and on the plant's topics up to it."""
    final = memory.final_ns
    plant_topics = {memory.primary_topic}
    assert bag.final_ns == final
    a = bag.until(final, keep=plant_topics)
    b = memory.until(final, keep=plant_topics)
    assert sorted(a.topics) == sorted(b.topics)
    for topic in b.topics:
        assert a.topics[topic].stamps == b.topics[topic].stamps, topic
        assert a.topics[topic].values == b.topics[topic].values, topic


@pytest.mark.ros
@pytest.mark.parametrize("vehicle", VEHICLES)
def test_lockstep_run_equals_the_in_process_run(vehicle: str, tmp_path: Path) -> None:
    from marine_tools.launcher import run_scenario as launch

    name = get_vehicle(vehicle).default_scenario
    scenario = load_scenario(name)
    duration = golden_duration(name)
    result = launch(scenario, bag_dir=tmp_path / "bag", overrides={scenario.spec.role("plant").section:
                                                                    {"duration": duration}}, progress=False)
    assert result.returncode == 0, result.explain()
    _assert_same_record(record_from_bag(tmp_path / "bag"), run_scenario(scenario, duration=duration))


@pytest.mark.parametrize("vehicle", VEHICLES)
def test_an_in_process_run_stepped_past_its_end_stays_at_its_end(vehicle: str) -> None:
    """Once ``step`` has said False, further calls say False again and record nothing (no core sees the final
    stamp twice, which it would refuse as not later than the last)."""
    scenario = load_scenario(BY_VEHICLE[vehicle][0])
    run = InProcessRun(scenario.with_overrides({scenario.spec.role("plant").section: {"duration": 0.5}}))
    steps = 0
    while run.step():
        steps += 1
    assert steps > 0 and run.record is not None
    ended_at = run.chain.plant.time_ns
    samples = sum(len(series.stamps) for series in run.record.topics.values())
    assert [run.step() for _ in range(3)] == [False, False, False]
    assert run.chain.plant.time_ns == ended_at
    assert sum(len(series.stamps) for series in run.record.topics.values()) == samples


@pytest.mark.parametrize("vehicle", VEHICLES)
def test_evaluation_from_a_bag_equals_the_evaluation_in_process(vehicle: str) -> None:
    name = get_vehicle(vehicle).default_scenario
    bag = record_from_bag(BAGS_DIR / name)
    memory = run_scenario(name, duration=golden_duration(name))
    final = memory.final_ns
    keep = {memory.primary_topic}
    a, b = evaluate_record(bag.until(final, keep=keep)), evaluate_record(memory.until(final, keep=keep))
    assert a.channels.keys() == b.channels.keys() and a.channels
    for channel in a.channels:
        assert a.channels[channel].as_dict() == b.channels[channel].as_dict(), channel
    assert a.evaluation.actuators == b.evaluation.actuators


@pytest.mark.parametrize("name", GOLDEN)
def test_every_golden_bag_is_evaluated(name: str) -> None:
    result = evaluate_bag(BAGS_DIR / name)
    assert result.channels and result.evaluation.paper_label
    assert all(len(e) == len(result.evaluation.t) for e in result.evaluation.errors.values())


def marine(*args: str) -> subprocess.CompletedProcess[str]:
    """The installed ``marine`` command (what a user types)."""
    return subprocess.run([str(Path(sys.executable).parent / "marine"), *args], capture_output=True, text=True,
                          timeout=600)


@pytest.mark.parametrize("vehicle", VEHICLES)
def test_report_on_the_golden_bags(vehicle: str, tmp_path: Path) -> None:
    spec = get_vehicle(vehicle)
    if not spec.report:
        done = marine("report", vehicle, "--out", str(tmp_path))
        assert done.returncode == 2 and "has no paper report" in done.stderr
        return
    bags = [str(BAGS_DIR / scenario) for scenario in dict.fromkeys(spec.paper_runs.values())]
    done = marine("report", vehicle, *bags, "--out", str(tmp_path / "report"))
    assert done.returncode == 0, done.stderr
    for label in {spec.method_label(load_scenario(s).resolved("controller")["method"]) for s in spec.paper_runs.values()
                  if "controller" in load_scenario(s).nodes}:
        assert label in done.stdout, label
    assert not re.search(r"\bnan\b", done.stdout), done.stdout   # a figure a short run lacks reads '-'


@pytest.mark.parametrize("vehicle", VEHICLES)
def test_command_family_on_the_vehicle(vehicle: str, tmp_path: Path) -> None:
    golden = _golden_of(vehicle)
    bag = str(BAGS_DIR / golden[0])
    done = marine("eval", bag, "--out", str(tmp_path / "eval"))
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "eval" / "results.csv").is_file() and list((tmp_path / "eval").glob("*.png"))
    done = marine("compare", *[str(BAGS_DIR / g) for g in golden[:2]], "--out", str(tmp_path / "compare"))
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "compare" / "table.md").is_file()
    done = marine("bag", "check", bag)
    assert done.returncode == 0 and "OK" in done.stdout
    name = get_vehicle(vehicle).default_scenario
    done = marine("run", name, "--in-process", "--duration", str(golden_duration(name)))
    assert done.returncode == 0 and "us per step" in done.stdout, done.stderr


@pytest.mark.parametrize(("args", "says"), [
    (("eval", "no/such/bag"), "is neither a bag nor a scenario"),
    (("run", "no_such_scenario", "--in-process"), "unknown scenario 'no_such_scenario'"),
    (("compare", "no/such/bag"), "record it with 'marine run"),
    (("report", "rov5", "--set", "controller.no_such_gain=1"), "unknown parameters ['no_such_gain']"),
    (("run", "rov5_ndob", "--in-process", "--set", "plant.duration=-1"), "must be >= 0"),
    (("run", "rov5_ndob", "--set", "plant"), "must read SECTION.NAME=VALUE"),
    (("replay", "no/such/bag"), "no such bag"),
    (("bag", "check", "no/such/bag"), "no such bag"),
])
def test_user_errors_are_one_line_and_exit_2(args: tuple[str, ...], says: str) -> None:
    done = marine(*args)
    assert done.returncode == 2, (done.stdout, done.stderr)
    assert says in done.stderr and "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1, done.stderr


def test_compare_refuses_runs_of_two_vehicles(tmp_path: Path) -> None:
    first = [_golden_of(v)[0] for v in VEHICLES[:2]]
    done = marine("compare", *[str(BAGS_DIR / n) for n in first], "--out", str(tmp_path))
    assert done.returncode == 2 and "runs of one vehicle" in done.stderr


def test_a_damaged_bag_is_one_line_naming_the_fix(tmp_path: Path) -> None:
    import shutil
    bag = tmp_path / "bag"
    shutil.copytree(BAGS_DIR / GOLDEN[0], bag)
    mcap = next(bag.glob("*.mcap"))
    mcap.write_bytes(mcap.read_bytes()[:-200])
    done = marine("eval", str(bag))
    assert done.returncode == 2 and "marine bag recover" in done.stderr, done.stderr
    assert marine("bag", "recover", str(bag)).returncode == 0
    assert marine("eval", str(bag), "--out", str(tmp_path / "eval")).returncode == 0


def test_every_verb_answers_help_and_version() -> None:
    verbs = [["run"], ["eval"], ["report"], ["compare"], ["campaign"], ["tune"], ["replay"], ["play"],
             ["bag", "check"], ["bag", "recover"]]
    for verb in verbs:
        assert marine(*verb, "--help").returncode == 0, verb
        done = marine(*verb, "--version")
        assert done.returncode == 0 and "compiled modules" in done.stdout, verb


def _node_executables() -> list[str]:
    from importlib import metadata
    packages = ("plant_sim_node", "guidance_node", "controller_nodes", "allocator_node", "marine_bags")
    return sorted(ep.name for ep in metadata.entry_points(group="console_scripts")
                  if ep.value.split(".")[0] in packages)


@pytest.mark.parametrize("exe", _node_executables())
def test_every_node_executable_answers_help_without_starting(exe: str, tmp_path: Path) -> None:
    path = Path(sys.executable).parent / exe
    for args in (["--help"], ["--ros-args", "-p", "use_sim_time:=true", "--help"]):   # before or among ROS args
        done = subprocess.run([str(path), *args], capture_output=True, text=True, timeout=60, cwd=tmp_path)
        assert done.returncode == 0 and done.stdout.startswith("usage: ros2 run"), done.stderr
        assert "parameters" in done.stdout and "[INFO]" not in done.stdout + done.stderr
    done = subprocess.run([str(path), "--version"], capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert done.returncode == 0 and "compiled modules" in done.stdout
    assert not any(tmp_path.iterdir())                                         # nothing recorded or written
