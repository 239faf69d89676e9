"""The plant's unread outputs (:meth:`~marine_msgs_py.component.PlantComponent.skip_outputs`): an in-process run
without a record tells the plant which of its outputs no component reads, so it need not compute them (the XAUV's
disturbance truth); with a record, and in a ROS node, every output is published.  What the components read is the
same bit for bit either way, and an output some component reads is never skipped."""

from __future__ import annotations

import struct
from collections.abc import Mapping
from typing import Any

import numpy as np
import pytest

from marine_msgs_py import topics as T
from marine_msgs_py.build_info import compiled_modules
from marine_msgs_py.channel import Port
from marine_msgs_py.channels import wrench5_channel
from marine_msgs_py.component import Component, Outputs
from marine_msgs_py.registry import get_vehicle, known_vehicles
from marine_msgs_py.topics import FrameIds
from marine_tools import runner
from marine_tools.runner import InProcessRun
from marine_tools.scenario import Scenario, load_scenario
from marine_vehicles.xauv.plant import XAUVPlant
from marine_vehicles.xauv.roles import XAUVPlantComponent


def _short(name: str, duration: float) -> Scenario:
    scenario = load_scenario(name)
    return scenario.with_overrides({scenario.spec.role("plant").section: {"duration": duration}})


def _bits(value: Any) -> Any:
    """``value`` with every float as its bytes (so -0.0 != 0.0 and NaN == NaN: a bit-exact comparison)."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, float):
        return struct.pack("<d", value)
    if isinstance(value, (tuple, list)):
        return tuple(_bits(v) for v in value)
    return value


def _buses(run: InProcessRun) -> list[dict[str, Any]]:
    """The bus after each control step's steps 1-2 (what every component read and wrote), to the plant's end."""
    chain = run.chain
    out = []
    while True:
        out.append({topic: _bits(value) for topic, value in chain.compute().items()})
        if chain.plant.finished:
            return out
        chain.apply()


def _count_truth(monkeypatch: pytest.MonkeyPatch) -> list[int] | None:
    """A counter of the calls of ``XAUVPlant.disturbance_forces``; None when the plant or its component runs
    compiled (a compiled caller calls the method directly: a patch would not see the calls), where the tests
    check what :meth:`publish` returns and what the bus holds only."""
    if {XAUVPlant.__module__, XAUVPlantComponent.__module__} & set(compiled_modules()):
        return None
    calls = [0]
    original = XAUVPlant.disturbance_forces

    def counted(self: XAUVPlant) -> Any:
        calls[0] += 1
        return original(self)

    monkeypatch.setattr(XAUVPlant, "disturbance_forces", counted)
    return calls


def _called(calls: list[int] | None, expected: int) -> bool:
    """``calls`` counted ``expected`` calls (always true without a counter: compiled)."""
    return calls is None or calls[0] == expected


def test_without_a_record_the_xauv_truth_is_not_computed(monkeypatch: pytest.MonkeyPatch) -> None:
    calls = _count_truth(monkeypatch)
    scenario = _short("xauv_case2", 0.2)                        # 10 control steps, 11 publications
    run = InProcessRun(scenario, record=False)
    assert run.plant.unread_outputs == frozenset({"truth"})
    buses = _buses(run)
    assert _called(calls, 0)
    assert all(T.DISTURBANCE_TRUTH not in bus for bus in buses)
    recorded = InProcessRun(scenario)
    assert recorded.plant.unread_outputs == frozenset()
    record = recorded.run()
    assert _called(calls, 11)
    assert len(record.values(T.DISTURBANCE_TRUTH)) == 11


def test_a_plant_outside_a_runner_publishes_every_output(monkeypatch: pytest.MonkeyPatch) -> None:
    """The default (a ROS node, a fuzzer, a replay): nothing skipped; skip_outputs(()) undoes a skip."""
    calls = _count_truth(monkeypatch)
    plant = InProcessRun(_short("xauv_case2", 0.2)).plant
    assert isinstance(plant, XAUVPlantComponent)
    assert set(plant.publish()) == set(plant.outputs) and _called(calls, 1)
    plant.skip_outputs(["truth"])
    assert set(plant.publish()) == set(plant.outputs) - {"truth"} and _called(calls, 1)
    plant.skip_outputs(())
    assert set(plant.publish()) == set(plant.outputs) and _called(calls, 2)
    with pytest.raises(ValueError, match="not outputs"):
        plant.skip_outputs(["no_such_output"])
    with pytest.raises(ValueError, match="recorded run"):
        InProcessRun(_short("xauv_case2", 0.2)).plant_stage.skip_unread(frozenset())


def test_the_skip_changes_no_value_any_component_reads_xauv_case2() -> None:
    """xauv_case2, 2 s: the odometry, the command and every other topic on the bus, bit for bit, without a
    record (truth skipped), with a record, and without a record with the plant computing truth again."""
    scenario = _short("xauv_case2", 2.0)
    skipped = InProcessRun(scenario, record=False)
    computed = InProcessRun(scenario, record=False)
    computed.plant.skip_outputs(())                              # the plant computes it; the runner writes it not
    recorded = InProcessRun(scenario)
    buses = [_buses(run) for run in (skipped, computed, recorded)]
    assert len(buses[0]) == 101
    assert buses[0] == buses[1]
    assert buses[0] == [{k: v for k, v in bus.items() if k != T.DISTURBANCE_TRUTH} for bus in buses[2]]
    record = recorded.record
    assert record is not None
    for topic in (T.ODOM, T.ACTUATORS_COMMAND):
        series = [bus[topic] for bus in buses[0]]
        assert series == list(_bits(record.values(topic)))
    assert _bits(skipped.plant.plant.state) == _bits(recorded.plant.plant.state)


@pytest.mark.parametrize("vehicle", known_vehicles())
def test_every_vehicle_skips_only_what_no_component_reads(vehicle: str) -> None:
    """The default scenario of each vehicle: the skipped outputs are those whose topic no port reads, and the
    bus of a run without a record is that of a recorded run without them, bit for bit."""
    spec = get_vehicle(vehicle)
    scenario = _short(spec.default_scenario, min(spec.golden_duration, 0.4))
    run = InProcessRun(scenario, record=False)
    read = {p.channel.topic for c in run.components.values() for p in c.inputs.values()}
    unread = run.plant.unread_outputs
    assert unread == {name for name, ch in run.plant.outputs.items() if ch.topic not in read}
    assert run.plant.primary_output not in unread
    skipped_topics = {run.plant.outputs[name].topic for name in unread}
    recorded = InProcessRun(scenario)
    without, full = _buses(run), _buses(recorded)
    assert without == [{k: v for k, v in bus.items() if k not in skipped_topics} for bus in full]


class _TruthReader(Component):
    """A component that reads the disturbance truth (as an evaluation node might) and writes nothing."""

    def __init__(self) -> None:
        self.inputs = {"truth": Port(wrench5_channel(T.DISTURBANCE_TRUTH, FrameIds()))}
        self.outputs = {}
        self.seen: list[Any] = []

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        self.seen.append(inputs["truth"])
        return {}


def test_an_output_some_component_reads_is_never_skipped(monkeypatch: pytest.MonkeyPatch) -> None:
    calls = _count_truth(monkeypatch)
    build = runner.build_components

    def with_reader(scenario: Scenario) -> Any:
        section, plant, components = build(scenario)
        return section, plant, {**components, "truth_reader": _TruthReader()}

    monkeypatch.setattr(runner, "build_components", with_reader)
    scenario = _short("xauv_case2", 0.2)
    run = InProcessRun(scenario, record=False)
    assert "truth" not in run.plant.unread_outputs
    assert run.plant.unread_outputs == frozenset()
    run.run()
    assert _called(calls, 11)
    reader = run.components["truth_reader"]
    assert isinstance(reader, _TruthReader)
    recorded = InProcessRun(scenario).run()
    assert _bits(reader.seen) == _bits(recorded.values(T.DISTURBANCE_TRUTH))
