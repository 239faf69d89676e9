"""The one record of a run: every topic's stamps and the values its readers decode, from a bag or from memory.

An in-process run (:mod:`marine_tools.runner`) records each value a component writes, as the readers of
its topic would decode it (:meth:`~marine_msgs_py.channel.Channel.read_back`); a bag is read back
through the same channels' decoders (:func:`record_from_bag`: the channels of the scenario the bag
stores).  Both give a :class:`RunRecord`, which every vehicle's evaluation, report and campaign metrics
read, so a figure is the same from a bag and from memory.

Stamps are integer nanoseconds (sim time); :meth:`RunRecord.t` is in seconds.  A lock-step bag holds
every step of every topic up to the plant's last step t_N; the answers of the other nodes to the final
step (and an output published ahead of it) may be missing, as the recorder stops once the plant is done:
:meth:`RunRecord.until` cuts a record to what both paths hold.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from marine_msgs_py.cdr import decoder_for
from marine_msgs_py.channel import Channel
from marine_msgs_py.errors import MarineError, MessageRejected
from marine_msgs_py.registry import VehicleSpec, get_vehicle, known_vehicles

__all__ = ["IN_PROCESS", "WALL_TIME_NS", "RecordError", "RunRecord", "TopicSeries", "ns_of", "record_from_bag",
           "series_of_topic"]


class RecordError(MarineError):
    """A record that lacks what is asked of it (a topic it does not hold)."""


@dataclass
class TopicSeries:
    """One topic: its stamps (ns) and decoded values, in stamp order."""

    stamps: list[int] = field(default_factory=list)
    values: list[Any] = field(default_factory=list)

    def add(self, stamp_ns: int, value: Any) -> None:
        self.stamps.append(stamp_ns)
        self.values.append(value)


#: The ``source`` of a record made in process (not read from a bag).
IN_PROCESS = "in process"


@dataclass
class RunRecord:
    """What a run published, topic by topic (see the module docstring)."""

    vehicle: str
    scenario: str
    sections: Mapping[str, Mapping[str, Any]]          # flat parameters of each node section
    topics: dict[str, TopicSeries] = field(default_factory=dict)
    source: str = IN_PROCESS                            # IN_PROCESS or the bag's directory name
    truncated: bool = False                             # read from the readable part of a truncated bag
    stage_ns: dict[str, list[int]] = field(default_factory=dict)   # in process: wall ns of each stage's steps

    @property
    def spec(self) -> VehicleSpec:
        """The vehicle's registry entry."""
        return get_vehicle(self.vehicle)

    @property
    def method(self) -> str:
        """The controller's ``method`` (the vehicle's default when the scenario names none)."""
        return str(self.sections.get("controller", {}).get("method", self.spec.default_method))

    def add(self, topic: str, stamp_ns: int, value: Any) -> None:
        """Append one sample of ``topic``."""
        series = self.topics.get(topic)
        if series is None:
            series = self.topics[topic] = TopicSeries()
        series.add(stamp_ns, value)

    def has(self, topic: str) -> bool:
        """True if the record holds samples of ``topic``."""
        return bool(self.topics.get(topic, TopicSeries()).stamps)

    def series(self, topic: str) -> TopicSeries:
        """The samples of ``topic``; RecordError naming the topics held otherwise."""
        found = self.topics.get(topic)
        if found is None or not found.stamps:
            msg = f"the record of {self.scenario} ({self.source}) holds no '{topic}' (it has {sorted(self.topics)})"
            raise RecordError(msg)
        return found

    def stamps(self, topic: str) -> np.ndarray:
        """Stamps of ``topic`` (int64 ns)."""
        return np.asarray(self.series(topic).stamps, dtype=np.int64)

    def t(self, topic: str) -> np.ndarray:
        """Times of ``topic`` in seconds (stamp / 1e9)."""
        return np.asarray([s / 1e9 for s in self.series(topic).stamps])

    def values(self, topic: str) -> list[Any]:
        """The decoded values of ``topic``."""
        return self.series(topic).values

    def array(self, topic: str) -> np.ndarray:
        """The values of ``topic`` as a float array (one row per sample)."""
        return np.asarray(self.series(topic).values, dtype=float)

    def aligned(self, *topics: str) -> tuple[np.ndarray, list[np.ndarray]]:
        """(t in s, one float array per topic) on the stamps every one of ``topics`` has."""
        first = self.series(topics[0]).stamps
        if all(self.series(topic).stamps == first for topic in topics[1:]):
            return np.asarray([s / 1e9 for s in first]), [self.array(topic) for topic in topics]
        common = set(first)
        for topic in topics[1:]:
            common &= set(self.series(topic).stamps)
        stamps = sorted(common)
        out = []
        for topic in topics:
            series = self.series(topic)
            index = {s: i for i, s in enumerate(series.stamps)}
            out.append(np.asarray([series.values[index[s]] for s in stamps], dtype=float))
        return np.asarray([s / 1e9 for s in stamps]), out

    @property
    def primary_topic(self) -> str:
        """The plant's output every node reads (``odom``; ``joint_states`` for the manipulators)."""
        for topic in ("odom", "joint_states"):
            if self.has(topic):
                return topic
        return max(self.topics, key=lambda t: len(self.topics[t].stamps))

    @property
    def final_ns(self) -> int:
        """The stamp of the plant's last step t_N (the last stamp of its primary output)."""
        return self.series(self.primary_topic).stamps[-1]

    def until(self, end_ns: int, *, keep: Iterable[str] = ()) -> RunRecord:
        """A copy with the samples stamped before ``end_ns``, and those of the topics in ``keep`` up to and
        including it."""
        kept = set(keep)
        out = RunRecord(self.vehicle, self.scenario, self.sections, source=self.source)
        for topic, series in self.topics.items():
            limit = end_ns + 1 if topic in kept else end_ns
            n = sum(1 for s in series.stamps if s < limit)
            if n:
                out.topics[topic] = TopicSeries(series.stamps[:n], series.values[:n])
        return out


#: Stamps from this value on are wall time (a recording of a stack on the wall clock), not sim time.
WALL_TIME_NS = 3600 * 1_000_000_000


def _decode_all(channel: Channel, messages: Iterable[tuple[int, Any]], series: TopicSeries) -> int:
    """Decode ``messages`` (stamp, message) into ``series``; the count of undecodable ones."""
    refused = 0
    for stamp, msg in messages:
        try:
            series.add(stamp, channel.decode(msg))
        except MessageRejected:
            refused += 1
    return refused


def series_of_topic(reader: Any, name: str, channel: Channel) -> TopicSeries:
    """The samples of bag topic ``name`` as ``channel`` decodes them, in stamp order (refused messages left out)."""
    decode = decoder_for(channel.msg_type)
    messages = [decode(m.data) if decode is not None else m.deserialize() for m in reader.messages([name])]
    series = TopicSeries()
    _decode_all(channel, sorted(((ns_of(msg), msg) for msg in messages), key=lambda row: row[0]), series)
    return series


def record_from_bag(path: str | Path, *, vehicle: str | None = None, scenario: str | None = None,
                    topic_map: Mapping[str, str] | None = None, frames: tuple[str, str] | None = None,
                    allow_truncated: bool = False) -> RunRecord:
    """The record of a bag, read through the channels of its scenario, in stamp order.

    A recorder bag stores its scenario; a bag of another stack does not: then ``scenario`` (or the
    default scenario of ``vehicle``) gives the channels, ``frames`` (world, body) its frame ids and
    ``topic_map`` renames its topics ({"/auv/odom": "odom"}).  Stamps of a recording on the wall clock
    (the first at or after one hour) are taken relative to the first stamp of the plant's primary output.
    Messages a channel refuses (NaN, wrong frame) are left out.
    """
    from marine_bags import BagReader
    from marine_tools.components import channels_of_scenario
    from marine_tools.scenario import load_scenario, scenario_of_bag

    with BagReader(path, topic_map=topic_map, allow_truncated=allow_truncated) as reader:
        if scenario is None and vehicle is None and reader.custom_data.get("marine.scenario"):
            run = scenario_of_bag(reader)
        else:
            vehicle = vehicle or reader.custom_data.get("marine.vehicle", "")
            if not scenario and not vehicle:
                msg = (f"{path}: the bag does not say which vehicle it is of (a bag of another stack): give it "
                       f"with --vehicle (one of {list(known_vehicles())}) or a scenario with --scenario")
                raise RecordError(msg)
            name = scenario or get_vehicle(vehicle).default_scenario
            run = load_scenario(name)
            if frames is not None:
                run = run.with_overrides({section: {"world_frame": frames[0], "body_frame": frames[1]}
                                          for section in run.nodes})
        channels = channels_of_scenario(run)
        counts = reader.counts()
        record = RunRecord(run.vehicle, run.name, run.all_parameters(), source=Path(path).name,
                           truncated=reader.truncated)
        for topic, channel in channels.items():
            name = topic if topic.startswith("/") else "/" + topic
            if name not in counts:   # a bag of another stack (or a topic map) may name it without the '/'
                name = name[1:]
            if not counts.get(name):
                continue
            series = series_of_topic(reader, name, channel)
            if series.stamps:
                record.topics[topic] = series
    if record.topics and record.series(record.primary_topic).stamps[0] >= WALL_TIME_NS:
        start = record.series(record.primary_topic).stamps[0]
        for series in record.topics.values():
            series.stamps = [s - start for s in series.stamps]
    return record


def ns_of(msg: Any) -> int:
    """The header stamp of a message (integer ns)."""
    stamp = msg.header.stamp
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)

