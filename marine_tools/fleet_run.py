"""A fleet in process: every member's components on the one chain, in lock-step order, on one clock.

The stages are those of :mod:`marine_tools.runner` (one per node, named ``<namespace>/<section>``) on bus
topics named as ROS names them (``/auv1/odom``, a member's remap rules applied); the plants form one
:class:`FleetPlants` stage, which publishes every plant's step t_k before any node steps and integrates
them all to t_k+1, as the plants of a lock-step fleet run do (docs/FLEETS.md, "One clock").  A topic one
member writes and another reads is decoded by the reader's own channel from the writer's message
(:func:`~marine_tools.runner.read_as`), as over DDS.  The record holds every topic under its fully
qualified name; :func:`member_record` cuts out one member's, under the names its evaluation knows.  No rclpy.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from marine_msgs_py.channel import Channel
from marine_tools.chain import Bus, Chain, StageTimes
from marine_tools.components import BuiltComponents, build_components, channels_of_scenario
from marine_tools.fleet import Fleet, Member
from marine_tools.record import RunRecord, series_of_topic
from marine_tools.runner import ComponentStage, PlantStage, run_chain, step_chain

__all__ = ["FleetPlants", "FleetRun", "fleet_record_from_bag", "member_record", "run_fleet", "view_key", "writers"]


class FleetPlants:
    """Every member's plant as the chain's one plant: they publish and integrate together."""

    def __init__(self, plants: list[PlantStage]) -> None:
        self.name = "plants"
        self.plants = tuple(plants)
        self.outputs = tuple(t for p in plants for t in p.outputs)
        self.inputs = tuple(t for p in plants for t in p.inputs)

    @property
    def time_ns(self) -> int:
        return self.plants[0].time_ns

    @property
    def finished(self) -> bool:
        return self.plants[0].finished

    def publish(self, bus: Bus) -> None:
        for plant in self.plants:
            plant.publish(bus)

    def apply(self, bus: Bus) -> None:
        for plant in self.plants:
            plant.apply(bus)


class FleetRun:
    """One fleet's components on the one chain; :meth:`run` steps it to the plants' end."""

    def __init__(self, fleet: Fleet, *, record: bool = True, times: StageTimes | None = None) -> None:
        self.fleet = fleet
        sections = {m.section(s): p for m in fleet.members for s, p in m.scenario.all_parameters().items()}
        self.record: RunRecord | None = RunRecord("", fleet.name, sections) if record else None
        recorded = self.record
        built = {m.namespace: build_components(m.scenario) for m in fleet.members}
        writer_of = writers(fleet, built)
        views: dict[str, dict[str, list[tuple[str, Channel]]]] = {m.namespace: {} for m in fleet.members}
        names: dict[str, dict[str, str]] = {}   # stage -> {channel topic: bus key}
        for member in fleet.members:
            _, _, others = built[member.namespace]
            for section, component in others.items():
                stage = member.section(section)
                names[stage] = {}
                for port in component.inputs.values():
                    topic = member.topic(port.channel.topic)
                    writer = writer_of.get(topic)
                    if writer is not None and writer != member.namespace:   # read through its own channel
                        key = view_key(topic, member.namespace)
                        found = views[writer].setdefault(_local_topic(fleet.member(writer), topic), [])
                        if all(k != key for k, _ in found):
                            found.append((key, port.channel))
                        names[stage][port.channel.topic] = key
        plants = []
        stages = []
        soft_read = frozenset(names.get(m.section(s), {}).get(p.channel.topic, m.topic(p.channel.topic))
                              for m in fleet.members for s, c in built[m.namespace][2].items()
                              for p in c.inputs.values() if p.soft)
        written = frozenset((*writer_of, *(k for v in views.values() for found in v.values() for k, _ in found)))
        for member in fleet.members:
            section, plant, others = built[member.namespace]
            own = {t: member.topic(t) for t in channels_of_scenario(member.scenario)}
            member_views = {t: tuple(found) for t, found in views[member.namespace].items()}
            plants.append(PlantStage(member.section(section), plant, recorded, bus_names=own, views=member_views))
            for name, component in others.items():
                stage = member.section(name)
                stages.append(ComponentStage(stage, component, recorded, written=written, soft_read=soft_read,
                                             bus_names={**own, **names[stage]}, views=member_views))
        self.plants = FleetPlants(plants)
        self.chain = Chain(self.plants, stages, times=times)

    def step(self) -> bool:
        """One control step of every member (:func:`~marine_tools.runner.step_chain`)."""
        return step_chain(self.chain)

    def run(self) -> RunRecord:
        """Step to the plants' duration (:func:`~marine_tools.runner.run_chain`)."""
        return run_chain(self.chain, self.record, "", self.fleet.name)


def writers(fleet: Fleet, built: Mapping[str, BuiltComponents] | None = None) -> dict[str, str]:
    """``{bus topic: namespace of the member whose node writes it}``; ``built`` = each member's
    :func:`~marine_tools.components.build_components` by namespace (built here when not given)."""
    out: dict[str, str] = {}
    for member in fleet.members:
        _, plant, others = built[member.namespace] if built is not None else build_components(member.scenario)
        for ch in (*plant.outputs.values(), *plant.applied.values(),
                   *(ch for c in others.values() for ch in c.outputs.values())):
            out[member.topic(ch.topic)] = member.namespace
    return out


def fleet_record_from_bag(path: str | Path, fleet: Fleet) -> RunRecord:
    """The record of a fleet's bag, as :class:`FleetRun` makes it: every topic decoded by its writer's channel
    under its name, and by each other member that reads it under :func:`view_key`."""
    from marine_bags import BagReader

    writer_of = writers(fleet)
    sections = {m.section(s): p for m in fleet.members for s, p in m.scenario.all_parameters().items()}
    with BagReader(path) as reader:
        record = RunRecord("", fleet.name, sections, source=Path(path).name, truncated=reader.truncated)
        counts = reader.counts()
        for member in fleet.members:
            for local, channel in channels_of_scenario(member.scenario).items():
                topic = member.topic(local)
                writer = writer_of.get(topic, member.namespace)
                key = topic if writer == member.namespace else view_key(topic, member.namespace)
                if counts.get(topic) and key not in record.topics:
                    series = series_of_topic(reader, topic, channel)
                    if series.stamps:
                        record.topics[key] = series
    return record


def _local_topic(member: Member, topic: str) -> str:
    """The channel topic of ``member`` that its nodes use as bus topic ``topic``."""
    for local in channels_of_scenario(member.scenario):
        if member.topic(local) == topic:
            return local
    msg = f"member '{member.namespace}' has no topic that resolves to {topic}"
    raise KeyError(msg)


def view_key(topic: str, namespace: str) -> str:
    """The record's name of ``topic`` as the nodes of member ``namespace`` decode it (another member writes it)."""
    return f"{topic}@{namespace}"


def member_record(record: RunRecord, fleet: Fleet, namespace: str) -> RunRecord:
    """The record of one member, its topics under the names its own nodes use (``odom``, ``target/odom``),
    which its vehicle's evaluation reads."""
    member = fleet.member(namespace)
    scenario = member.scenario
    out = RunRecord(scenario.vehicle, scenario.name, scenario.all_parameters(), source=record.source,
                    truncated=record.truncated)
    for local in channels_of_scenario(scenario):
        topic = member.topic(local)
        series = record.topics.get(view_key(topic, namespace), record.topics.get(topic))
        if series is not None:
            out.topics[local] = series
    return out


def run_fleet(fleet: Fleet, *, overrides: Mapping[str, Mapping[str, Any]] | None = None,
              duration: float | None = None, times: StageTimes | None = None) -> RunRecord:
    """Run a fleet in process; ``overrides`` = {"<namespace>/<section>": {name: value}}, ``duration`` (s) every
    plant's."""
    changes = {key: dict(values) for key, values in (overrides or {}).items()}
    if duration is not None:
        for member in fleet.members:
            changes.setdefault(member.section(member.scenario.spec.role("plant").section), {})["duration"] = duration
    if changes:
        fleet = fleet.with_overrides(changes)
    return FleetRun(fleet, times=times).run()
