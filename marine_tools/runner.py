"""The one in-process runner: any scenario's components stepped without DDS, in lock-step order.

The same components the nodes wrap (:mod:`marine_msgs_py.component`, built by the vehicle's roles from
the same resolved parameters) run as stages of :class:`~marine_tools.chain.Chain`; every value a stage
writes is what the readers of its topic decode (:meth:`~marine_msgs_py.channel.Channel.read_back`),
so a lock-step ROS run of the scenario gives the same numbers bit for bit.  Per control step k:

1. the plant publishes its outputs of t_k;
2. every other component steps once (ordered so each topic is written before it is read; a held
   input is the value of step k-1);
3. unless the run is over, the plant takes the command and integrates to t_k+1, and its applied
   outputs (stamped t_k) are written.

At the last stamp t_N the components answer the plant's final outputs too, as the nodes do.  Every
value goes into a :class:`~marine_tools.record.RunRecord`.  A soft input (``Port(..., soft=True)``) gets the
sample its writer wrote for the step, as the node of an on-time source does (none at a step its writer
skipped: a sensor slower than the loop, whose topic is cleared from the bus at the steps it does not
write; ``late`` if that step is one of the port's schedule, ``Port.expects``); when the scenario runs no
writer of its topic every step gets none (``SoftSamples(late=True, silent=True)``, as a lock-step node
whose source never answers, without the wait).  Samples a component refuses while its step runs
(:meth:`~marine_msgs_py.component.Component.rejections`) are kept on :attr:`ComponentStage.rejected`.  No rclpy.

A run without a record (``record=False``: batches, benchmarks) tells the plant which of its outputs no
component reads (:meth:`PlantStage.skip_unread`,
:meth:`~marine_msgs_py.component.PlantComponent.skip_outputs`), so it need not compute them (the XAUV's
disturbance truth) and they are not written; what the components read is the same bit for bit.  A
recorded run keeps every output.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping
from typing import Any

from marine_msgs_py.channel import Channel, SoftSamples
from marine_msgs_py.component import Component, PlantComponent, step_plant
from marine_msgs_py.errors import MessageRejected
from marine_tools.chain import Bus, Chain, StageTimes
from marine_tools.components import build_components
from marine_tools.record import RunRecord
from marine_tools.scenario import Scenario, load_scenario

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = ["ComponentStage", "InProcessRun", "PlantStage", "Views", "read_as", "run_chain", "run_scenario",
           "step_chain", "write_views"]


#: How a stage reads a port: this step's value, the previous step's, a soft input's sample, no sample.
_SAME, _HELD, _SOFT, _ABSENT = range(4)
_NO_SAMPLE = SoftSamples(late=True, silent=True)
#: Per output topic of a writer: (bus key, reader channel) of each reader of another vehicle (:func:`read_as`).
Views = Mapping[str, tuple[tuple[str, Channel], ...]]
#: Per output name: (bus key, the channel's reader: :attr:`~marine_msgs_py.channel.Channel.reader`).
Writers = dict[str, tuple[str, Callable[[int, Any], Any]]]


class ComponentStage:
    """A component as a chain stage (its topics from its ports and channels).  ``written``: the topics some
    stage or the plant writes (None: all), so a soft input nobody writes gets no samples (module docstring)."""

    def __init__(self, name: str, component: Component, record: RunRecord | None, *,
                 written: frozenset[str] | None = None, soft_read: frozenset[str] = frozenset(),
                 bus_names: Mapping[str, str] | None = None, views: Views | None = None) -> None:
        self.name = name
        self.component = component
        ports = component.inputs
        names = bus_names or {}

        def bus_name(topic: str) -> str:
            return names.get(topic, topic)

        def kind(port: Any) -> int:
            if port.held:
                return _HELD
            if port.soft:
                return _SOFT if written is None or bus_name(port.channel.topic) in written else _ABSENT
            return _SAME

        kinds = {name: kind(p) for name, p in ports.items()}
        self.inputs = tuple(bus_name(p.channel.topic) for name, p in ports.items() if kinds[name] in (_SAME, _SOFT))
        self.held_inputs = tuple(bus_name(p.channel.topic) for name, p in ports.items() if kinds[name] == _HELD)
        self._views = {name: views[ch.topic] for name, ch in component.outputs.items() if views and ch.topic in views}
        self.outputs = tuple((*(bus_name(ch.topic) for ch in component.outputs.values()),
                              *(key for found in self._views.values() for key, _ in found)))
        self._ports = tuple((name, bus_name(p.channel.topic), kinds[name], p.initial if kinds[name] != _SOFT else p)
                            for name, p in ports.items())
        #: every input read at its own stamp (the common case: one dict of the bus's values)
        self._plain = tuple((name, topic) for name, topic, how, _ in self._ports) \
            if all(how == _SAME for _, _, how, _ in self._ports) else None
        self._reports_rejections = type(component).rejections is not Component.rejections
        self._channels: Writers = {name: (bus_name(ch.topic), ch.reader) for name, ch in component.outputs.items()}
        #: outputs whose messages carry their own stamp (Channel.stamp_of): recorded at it, as a bag has them
        self._own_stamps = {bus_name(ch.topic): ch.stamp_of for ch in component.outputs.values()
                            if ch.stamp_of is not None}
        #: outputs some stage reads as a soft input: cleared (with their views) at a step this stage does not write them
        self._cleared = tuple((name, key) for name, ch in component.outputs.items()
                              for key in (bus_name(ch.topic), *(k for k, _ in self._views.get(name, ())))
                              if bus_name(ch.topic) in soft_read)
        self._writers = dict(component.outputs)
        self._record = record
        #: (stamp, topic, reason) of every sample the component refused while its step ran.
        self.rejected: list[tuple[int, str, str]] = []

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        plain = self._plain
        if plain is not None:
            values: dict[str, Any] = {}
            for name, topic in plain:
                values[name] = bus[topic]
        else:
            values = {name: (bus[topic] if how == _SAME else held.get(topic, extra) if how == _HELD
                             else _soft_samples(stamp_ns, bus, topic, extra) if how == _SOFT else _NO_SAMPLE)
                      for name, topic, how, extra in self._ports}
        record = self._record
        if self._reports_rejections:
            try:
                outputs = self.component.step(stamp_ns, values)
            finally:
                self.rejected.extend((stamp_ns, topic, reason) for topic, reason in self.component.rejections())
        else:
            outputs = self.component.step(stamp_ns, values)
        for name, value in outputs.items():
            topic, reader = self._channels[name]
            read = bus[topic] = reader(stamp_ns, value)
            if record is not None:
                own = self._own_stamps.get(topic)
                record.add(topic, stamp_ns if own is None else own(read), read)
            if self._views:
                write_views(self._writers[name], self._views.get(name, ()), stamp_ns, value, bus, record)
        for name, topic in self._cleared:
            if name not in outputs:
                bus.pop(topic, None)


def read_as(writer: Channel, reader: Channel, stamp_ns: int, value: Any) -> Any:
    """What ``reader`` decodes from the message ``writer`` encodes for ``value`` (a topic another vehicle's node
    writes through its own channel: the two decoders may differ, as on ROS)."""
    return reader.decode(writer.message(stamp_ns, value))


def write_views(writer: Channel, views: tuple[tuple[str, Channel], ...], stamp_ns: int, value: Any, bus: Bus,
                record: RunRecord | None) -> None:
    """Write (and record) each view of one output: ``bus[key]`` is what the reader channel of that key decodes."""
    for key, reader in views:
        try:
            read = bus[key] = read_as(writer, reader, stamp_ns, value)
        except MessageRejected:      # the reader's node refuses the message: no sample for it
            bus.pop(key, None)
            continue
        if record is not None:
            record.add(key, stamp_ns, read)


def _soft_samples(stamp_ns: int, bus: Bus, topic: str, port: Any) -> SoftSamples:
    """A soft input's samples of the step: the value its writer wrote for it, or none (``late`` at a step of the
    port's schedule)."""
    if topic in bus:
        return SoftSamples(((stamp_ns, bus[topic]),))
    return SoftSamples(late=port.expects(stamp_ns))


class PlantStage:
    """A plant component as the chain's plant (it owns the clock); ``bus_names`` and ``views`` as for
    :class:`ComponentStage`.  After :meth:`skip_unread` (no record) the outputs nobody reads are not written."""

    def __init__(self, name: str, core: PlantComponent, record: RunRecord | None, *,
                 bus_names: Mapping[str, str] | None = None, views: Views | None = None) -> None:
        self.name = name
        self.core = core
        self.clock = core.clock
        names = bus_names or {}
        self._views = {name: views[ch.topic] for name, ch in core.outputs.items() if views and ch.topic in views}
        self._writers = dict(core.outputs)
        channels = (*core.outputs.values(), *core.applied.values())
        self.outputs = tuple((*(names.get(ch.topic, ch.topic) for ch in channels),
                              *(key for found in self._views.values() for key, _ in found)))
        self.inputs = (names.get(core.command.channel.topic, core.command.channel.topic),)
        self._published: Writers = {name: (names.get(ch.topic, ch.topic), ch.reader)
                                    for name, ch in core.outputs.items()}
        self._applied: Writers = {name: (names.get(ch.topic, ch.topic), ch.reader) for name, ch in core.applied.items()}
        self._record = record
        #: the outputs nobody reads (:meth:`skip_unread`): not written, also when the plant still returns them
        self._unread: frozenset[str] = frozenset()

    @property
    def time_ns(self) -> int:
        return self.clock.time_ns

    @property
    def finished(self) -> bool:
        return self.clock.finished

    def skip_unread(self, read: Collection[str]) -> frozenset[str]:
        """Tell the plant (:meth:`~marine_msgs_py.component.PlantComponent.skip_outputs`) that nobody reads its
        outputs whose bus key is not in ``read`` (the topics the other stages read) and that no other vehicle
        views, and write them no more; the names skipped.  Only without a record (ValueError otherwise: a
        record keeps every output)."""
        if self._record is not None:
            msg = "a recorded run keeps every output of the plant"
            raise ValueError(msg)
        unread = frozenset(name for name, (key, _) in self._published.items()
                           if key not in read and name not in self._views)
        self.core.skip_outputs(unread)
        self._published = {name: found for name, found in self._published.items() if name not in unread}
        self._unread = unread
        return unread

    def _write(self, stamp_ns: int, values: Mapping[str, Any], channels: Writers, bus: Bus) -> None:
        record = self._record
        for name, value in values.items():
            found = channels.get(name)
            if found is None:
                if name in self._unread:   # an unread output the plant computed anyway: nobody reads it
                    continue
                raise KeyError(name)
            topic, reader = found
            read = bus[topic] = reader(stamp_ns, value)
            if record is not None:
                record.add(topic, stamp_ns, read)

    def publish(self, bus: Bus) -> None:
        stamp_ns = self.clock.time_ns
        outputs = self.core.publish()
        self._write(stamp_ns, outputs, self._published, bus)
        for name, views in self._views.items():
            write_views(self._writers[name], views, stamp_ns, outputs[name], bus, self._record)

    def apply(self, bus: Bus) -> None:
        stamp_ns = self.clock.time_ns
        self.core.hold(bus[self.inputs[0]])
        self._write(stamp_ns, step_plant(self.core), self._applied, bus)


def step_chain(chain: Chain) -> bool:
    """One control step of ``chain`` (module docstring); False once the final stamp has been answered, and
    from then on without stepping (the final stamp is answered once: its cores would refuse it again)."""
    if chain.ended:
        return False
    chain.compute()
    if chain.plant.finished:
        chain.ended = True
        return False
    chain.apply()
    return True


def run_chain(chain: Chain, record: RunRecord | None, vehicle: str, name: str) -> RunRecord:
    """Step ``chain`` to its plant's duration; ``record`` (an empty one labelled ``vehicle``, ``name`` when
    None), with the wall time of each stage's steps when the chain was built with ``times``: the one loop of
    a scenario's run and a fleet's."""
    while step_chain(chain):
        pass
    out = record if record is not None else RunRecord(vehicle, name, {})
    if chain.times is not None:
        out.stage_ns = {stage: list(values) for stage, values in chain.times.per_stage.items()}
    return out


class InProcessRun:
    """One scenario's components on the one chain; :meth:`run` steps it to the plant's end.  With ``record``
    false the plant is told which of its outputs no component reads (:meth:`PlantStage.skip_unread`)."""

    def __init__(self, scenario: Scenario, *, record: bool = True, times: StageTimes | None = None) -> None:
        self.scenario = scenario
        self.record: RunRecord | None = RunRecord(scenario.vehicle, scenario.name, scenario.all_parameters()) \
            if record else None
        recorded = self.record
        section, self.plant, self.components = build_components(scenario)
        self.plant_stage = PlantStage(section, self.plant, recorded)
        if recorded is None:   # nothing kept: the plant need not compute what no component reads (module docstring)
            self.plant_stage.skip_unread(frozenset(p.channel.topic for c in self.components.values()
                                                   for p in c.inputs.values()))
        written = frozenset((*self.plant_stage.outputs,
                             *(ch.topic for c in self.components.values() for ch in c.outputs.values())))
        soft_read = frozenset(p.channel.topic for c in self.components.values() for p in c.inputs.values() if p.soft)
        stages = [ComponentStage(name, component, recorded, written=written, soft_read=soft_read)
                  for name, component in self.components.items()]
        self.chain = Chain(self.plant_stage, stages, times=times)

    def step(self) -> bool:
        """One control step (:func:`step_chain`)."""
        return step_chain(self.chain)

    def run(self) -> RunRecord:
        """Step to the plant's duration (:func:`run_chain`)."""
        return run_chain(self.chain, self.record, self.scenario.vehicle, self.scenario.name)


def run_scenario(scenario: Scenario | str, *, overrides: Mapping[str, Mapping[str, Any]] | None = None,
                 duration: float | None = None, times: StageTimes | None = None) -> RunRecord:
    """Run a scenario (object, name or file) in process; ``overrides`` = {section: {name: value}}, ``duration``
    (s) the plant's."""
    loaded = load_scenario(scenario) if isinstance(scenario, str) else scenario
    changes = {section: dict(values) for section, values in (overrides or {}).items()}
    if duration is not None:
        changes.setdefault(loaded.spec.role("plant").section, {})["duration"] = float(duration)
    if changes:
        loaded = loaded.with_overrides(changes)
    return InProcessRun(loaded, times=times).run()
