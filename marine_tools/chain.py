"""The chain under the in-process runner: stages stepped without DDS, in the order of a lock-step run.

:mod:`marine_tools.runner` wraps each component of a scenario as a :class:`Stage` that declares the
topics it reads and writes, and the plant as the :class:`PlantStage`; :class:`Chain` orders the stages
so that every topic is written before it is read (the plant's outputs first), then per control step k

1. the plant publishes its outputs for t_k (``odom``, what it applied, ...) onto the bus;
2. every stage runs once, in that order, reading its inputs of t_k from the bus and its *held*
   inputs (lag-one: the value of step k-1, such as the wrench applied over [t_k-1, t_k)) from the
   previous step's bus, and writing its outputs;
3. the plant applies its command inputs over [t_k, t_k+1).

Bus values are what the consuming node's decoder returns for the message the writer encodes
(:meth:`marine_msgs_py.channel.Channel.read_back`), so a lock-step ROS run of the same scenario gives
the same numbers bit for bit (the conformance suite checks it for every vehicle).  No rclpy.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from marine_msgs_py.errors import ParameterError

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = ["Bus", "Chain", "PlantStage", "Stage", "StageTimes", "order_stages"]

#: topic -> value, as the consuming node's parser would return it (a dict: the compiled stages index it directly).
Bus = dict[str, Any]


class Stage(Protocol):
    """One node's core in the chain."""

    @property
    def name(self) -> str:
        """The node's name (its scenario section)."""

    @property
    def inputs(self) -> tuple[str, ...]:
        """Topics of this step, written by the plant or an earlier stage."""

    @property
    def held_inputs(self) -> tuple[str, ...]:
        """Topics read as they were at the previous step (lag-one)."""

    @property
    def outputs(self) -> tuple[str, ...]:
        """Topics this stage writes."""

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        """Read this step's inputs from ``bus`` and the held ones from ``held``; write the outputs to ``bus``."""


class PlantStage(Protocol):
    """The plant in the chain: it owns the clock (integer-ns stamps of its control period)."""

    @property
    def name(self) -> str:
        """The plant node's name."""

    @property
    def outputs(self) -> tuple[str, ...]:
        """What it publishes at t_k (or, like an applied wrench, when it applies the command of t_k)."""

    @property
    def inputs(self) -> tuple[str, ...]:
        """The commands it applies over [t_k, t_k+1)."""

    @property
    def time_ns(self) -> int:
        """The stamp t_k of the current step."""

    @property
    def finished(self) -> bool:
        """True once the scenario's duration is reached."""

    def publish(self, bus: Bus) -> None:
        """Write the outputs of the current step to ``bus``."""

    def apply(self, bus: Bus) -> None:
        """Integrate to the next step holding the command inputs read from ``bus``."""


def order_stages(plant: PlantStage, stages: Sequence[Stage]) -> list[Stage]:
    """``stages`` ordered so each topic is written before it is read (declared order among equals).

    ParameterError when a topic is read but nobody writes it, two stages write one topic, or the
    stages wait on each other (a cycle: one of them must take that input held).
    """
    writers: dict[str, str] = {topic: plant.name for topic in plant.outputs}
    for stage in stages:
        for topic in stage.outputs:
            if topic in writers:
                msg = f"chain: topic '{topic}' is written by both '{writers[topic]}' and '{stage.name}'"
                raise ParameterError(msg)
            writers[topic] = stage.name
    readers: list[tuple[str, tuple[str, ...]]] = [(s.name, (*s.inputs, *s.held_inputs)) for s in stages]
    for name, topics in (*readers, (plant.name, plant.inputs)):
        for topic in topics:
            if topic not in writers:
                msg = f"chain: '{name}' reads '{topic}', which no stage writes (writers: {sorted(writers)})"
                raise ParameterError(msg)
    done = set(plant.outputs)
    ordered: list[Stage] = []
    pending = list(stages)
    while pending:
        ready = next((s for s in pending if all(t in done for t in s.inputs)), None)
        if ready is None:
            msg = f"chain: the stages {[s.name for s in pending]} wait on each other (make one input held)"
            raise ParameterError(msg)
        ordered.append(ready)
        done.update(ready.outputs)
        pending.remove(ready)
    return ordered


@dataclass
class StageTimes:
    """Wall nanoseconds each stage (and the plant's integration) took, one entry per step."""

    per_stage: dict[str, list[int]] = field(default_factory=dict)

    def add(self, name: str, ns: int) -> None:
        """Append one step's time of ``name``."""
        self.per_stage.setdefault(name, []).append(ns)


class Chain:
    """Steps a plant and its stages in lock-step order (see the module docstring)."""

    def __init__(self, plant: PlantStage, stages: Sequence[Stage], *, times: StageTimes | None = None) -> None:
        self.plant = plant
        self.stages = order_stages(plant, stages)
        self.times = times
        self.bus: dict[str, Any] = {}
        self._held_topics = tuple(dict.fromkeys(t for s in self.stages for t in s.held_inputs))
        self.held: dict[str, Any] = {}
        #: the final stamp has been answered (:func:`~marine_tools.runner.step_chain` steps no more)
        self.ended = False

    def compute(self) -> dict[str, Any]:
        """Steps 1-2 of the module docstring for the current stamp; returns the bus."""
        stamp = self.plant.time_ns
        bus = self.bus
        held = self.held
        self.plant.publish(bus)
        times = self.times
        if times is None:
            for stage in self.stages:
                stage.step(stamp, bus, held)
        else:
            clock = time.perf_counter_ns
            for stage in self.stages:
                t0 = clock()
                stage.step(stamp, bus, held)
                times.add(stage.name, clock() - t0)
        return bus

    def apply(self) -> None:
        """Step 3: the plant integrates to the next stamp; held inputs keep this step's values."""
        if self.times is None:
            self.plant.apply(self.bus)
        else:
            t0 = time.perf_counter_ns()
            self.plant.apply(self.bus)
            self.times.add(self.plant.name, time.perf_counter_ns() - t0)
        for topic in self._held_topics:
            self.held[topic] = self.bus[topic]

    def step(self) -> None:
        """One control period: :meth:`compute` then :meth:`apply`."""
        self.compute()
        self.apply()
