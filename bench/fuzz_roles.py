"""Fuzz every role of every vehicle at scale: generated inputs into each component and each input channel.

    python bench/fuzz_roles.py [--inputs 100000] [--messages 10000] [--seed 1] [--vehicle NAME ...]

For each registered vehicle, the scenarios that between them run every role it has and every method of its
nodes (:func:`coverage_scenarios`) run in process for a few steps to get one valid value of every topic; then,
per component (a role with one method):

* **core inputs** (``--inputs`` per component): the valid input set with one float set to NaN, +-Inf,
  +-1e308, +-1e-308, 0 or -0 (the shape stays what the channels decode: a decoder refuses any other) and the
  stamp moved (the next period, repeated, backwards; a node refuses a far-future stamp before its core sees
  it), into ``Component.step``, all into one component (no restart: a refused step must leave it working);
  after each refusal the valid input set of the next period goes in too, and whether it is accepted is counted
  (``recovered``).  The plant gets a tenth as many commands into ``hold`` + ``step`` (each integrates a control
  period), a fresh plant every 200 commands and after each divergence (the run's clean end);
* **one extreme finite sample** (:func:`extreme_samples`): at step 20 of the run, each input of each component
  with all its floats, or one of them, set to +-1e308 (and every input at once), then the next five recorded
  normal steps: a refused sample must leave the next five accepted with the outputs of a twin that never saw it,
  an accepted one the next five accepted;
* **messages** (``--messages`` per input channel): the valid message with one field mutated (floats as above,
  a frame id or a joint name changed, a sequence field cut, emptied or given a bad last entry, an integer
  field moved), serialized as DDS would deliver it and decoded as a node's raw subscription does (the
  project's CDR decoder, then the channel's ``decode``: the node's input handler).

Every outcome must be a clean rejection (MessageRejected) or a finite output; an exception of another type or a
NaN or Inf in an output is a failure, and the first few are printed.  Prints tried, accepted, rejected,
exceptions and non-finite outputs per target (and recovered refusals per component); exits 1 when any failure
was found.  The unit tests run a small sample of the same generators (tests/test_fuzz_roles.py).
"""

from __future__ import annotations

import argparse
import copy
import math
import random
import sys
import traceback
import warnings
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import yaml
from rclpy.serialization import deserialize_message, serialize_message

from marine_msgs_py.cdr import decoder_for
from marine_msgs_py.channel import Channel, SoftSamples
from marine_msgs_py.component import Component, PlantDiverged, step_plant
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.registry import get_vehicle, known_vehicles
from marine_tools.runner import InProcessRun
from marine_tools.scenario import Scenario, known_scenarios, load_scenario, scenario_from_tree

SPECIAL = (math.nan, math.inf, -math.inf, 1e308, -1e308, 1e-308, -1e-308, 0.0, -0.0)
WARMUP_STEPS = 5
#: Commands into one plant before a fresh one is built.
RESTART_EVERY = 200
#: The step of a run at which :func:`extreme_samples` puts its sample, and the normal steps it checks after.
EXTREME_AT, EXTREME_AFTER = 20, 5
EXTREME = (1e308, -1e308)


@dataclass
class Tally:
    """Outcomes of one target."""

    tried: int = 0
    accepted: int = 0
    rejected: int = 0
    exceptions: list[str] = field(default_factory=list)
    non_finite: list[str] = field(default_factory=list)
    refusals_probed: int = 0       # refusals after which the valid input set of the next period went in
    recovered: int = 0             # ... and was accepted

    @property
    def failures(self) -> list[str]:
        """Exceptions and non-finite outputs."""
        return self.exceptions + self.non_finite

    def add(self, other: Tally) -> None:
        """Sum ``other`` into this tally."""
        self.tried += other.tried
        self.accepted += other.accepted
        self.rejected += other.rejected
        self.exceptions += other.exceptions
        self.non_finite += other.non_finite
        self.refusals_probed += other.refusals_probed
        self.recovered += other.recovered

    def line(self, name: str) -> str:
        recovered = f" {self.recovered:7d}/{self.refusals_probed:<7d} recovered" if self.refusals_probed else ""
        return (f"  {name:44s} {self.tried:8d} tried {self.accepted:8d} accepted {self.rejected:8d} rejected "
                f"{len(self.exceptions):3d} exceptions {len(self.non_finite):3d} non-finite{recovered}")


# --- which scenarios -------------------------------------------------------------------------------------

def _key(scenario: Scenario, section: str) -> tuple[str, str]:
    """(role, method) of a node: what one component of the fuzzing is."""
    return scenario.nodes[section][1].role, str(scenario.resolved(section).get("method", ""))


def _with_navigation(scenario: Scenario) -> Scenario:
    """``scenario`` with the sensors and estimator nodes added (at their defaults, the IMU at the control rate)
    beside its nodes, which still read the plant's odometry: for a vehicle none of whose scenarios runs them."""
    data = yaml.safe_load(scenario.path.read_text())
    head = data["scenario"]["ros__parameters"]
    plant = scenario.nodes["plant"][0] if "plant" in scenario.nodes else head["executables"][0]
    rate = 1.0 / float(scenario.resolved("plant")["control_period"])
    head["executables"] = [plant, "plant_sim_node/sensors", "controller_nodes/estimator",
                           *(e for e in head["executables"] if e != plant)]
    data["sensors"] = {"ros__parameters": {"sensors": {"imu": {"rate": rate}}}}
    data["estimator"] = {"ros__parameters": {}}
    return scenario_from_tree(data, path=scenario.path)


def coverage_scenarios(name: str) -> list[tuple[Scenario, tuple[str, ...]]]:
    """(scenario, its sections to fuzz) for vehicle ``name``: its shipped scenarios, each kept for the nodes
    whose (role, method) no scenario before it ran, and, for the sensors and estimator roles when none of them
    runs those, its default scenario with them added (:func:`_with_navigation`)."""
    spec = get_vehicle(name)
    seen: set[tuple[str, str]] = set()
    out: list[tuple[Scenario, tuple[str, ...]]] = []
    names = sorted(n for n, path in known_scenarios().items() if path.parent.name == name)
    for scenario_name in [spec.default_scenario, *(n for n in names if n != spec.default_scenario)]:
        scenario = load_scenario(scenario_name)
        new = tuple(s for s in scenario.nodes if _key(scenario, s) not in seen)
        seen.update(_key(scenario, s) for s in new)
        if new:
            out.append((scenario, new))
    missing = {"sensors", "estimator"} & set(spec.roles) - {role for role, _ in seen}
    if missing:
        scenario = _with_navigation(load_scenario(spec.default_scenario))
        out.append((scenario, tuple(s for s in scenario.nodes if scenario.nodes[s][1].role in missing)))
    return out


# --- generated values ------------------------------------------------------------------------------------

def _leaves(value: Any, path: tuple[int, ...] = ()) -> Iterator[tuple[tuple[int, ...], Any]]:
    if isinstance(value, SoftSamples):
        for i, (_, sample) in enumerate(value.samples):
            yield from _leaves(sample, (*path, i))
    elif isinstance(value, (tuple, list)):
        for i, item in enumerate(value):
            yield from _leaves(item, (*path, i))
    else:
        yield path, value


def _replace(value: Any, path: tuple[int, ...], new: Any) -> Any:
    if not path:
        return new
    if isinstance(value, SoftSamples):
        samples = list(value.samples)
        stamp, sample = samples[path[0]]
        samples[path[0]] = (stamp, _replace(sample, path[1:], new))
        return SoftSamples(tuple(samples), value.late, value.silent)
    items = list(value)
    items[path[0]] = _replace(items[path[0]], path[1:], new)
    if hasattr(value, "_fields"):
        return type(value)(*items)
    return tuple(items) if isinstance(value, tuple) else items


def _float_paths(value: Any) -> list[tuple[int, ...]]:
    return [p for p, v in _leaves(value) if isinstance(v, float)]


def mutate_value(value: Any, rng: random.Random) -> Any:
    """One float of a core value set to a special value (module docstring); the shape stays the decoded one."""
    paths = _float_paths(value)
    return _replace(value, rng.choice(paths), rng.choice(SPECIAL)) if paths else value


def every_float(value: Any, new: float) -> Any:
    """``value`` with every float set to ``new``."""
    for path in _float_paths(value):
        value = _replace(value, path, new)
    return value


def _message_fields(msg: Any, prefix: str = "") -> Iterator[tuple[Any, str, Any]]:
    """(owner, field name, value) of every leaf field of a ROS message."""
    for name in msg.get_fields_and_field_types():
        value = getattr(msg, name)
        if hasattr(value, "get_fields_and_field_types"):
            yield from _message_fields(value, f"{prefix}{name}.")
        else:
            yield msg, name, value


def mutate_message(msg: Any, rng: random.Random) -> Any:
    """One mutation of a ROS message (module docstring); the input is left unchanged."""
    out = copy.deepcopy(msg)
    leaves = list(_message_fields(out))
    owner, name, value = rng.choice(leaves)
    if isinstance(value, float):
        setattr(owner, name, rng.choice(SPECIAL))
    elif isinstance(value, str):
        setattr(owner, name, rng.choice(("", "odom", "base_link_frd", "world", "x" * 300)))
    elif isinstance(value, int) and not isinstance(value, bool):
        setattr(owner, name, rng.choice((0, 2**31 - 1, 1)))
    elif hasattr(value, "__len__"):
        items = list(value)
        choice = rng.random()
        if not items or choice < 0.3:
            new: list[Any] = []
        elif choice < 0.6:
            new = items[:-1]
        elif isinstance(items[0], str):
            new = [*items[:-1], "no_such_joint"]
        else:
            new = [*items[:-1], rng.choice(SPECIAL)]
        try:
            setattr(owner, name, new)
        except (TypeError, ValueError, AssertionError):
            return out
    return out


# --- a run's valid values --------------------------------------------------------------------------------

@dataclass
class RecordedRun:
    """A run of a scenario stepped ``steps`` times: each stage's inputs per step, the values written per topic
    and each component as it was before step :data:`EXTREME_AT`."""

    run: InProcessRun
    steps: dict[str, list[tuple[int, dict[str, Any]]]]
    written: dict[str, Any]
    before: dict[str, Component]


def record_run(scenario: Scenario, steps: int) -> RecordedRun:
    """Step ``scenario`` in process ``steps`` times, recording (module docstring of :class:`RecordedRun`)."""
    run = InProcessRun(scenario.with_overrides({scenario.spec.role("plant").section: {"duration": 10.0}}),
                       record=False)
    calls: dict[str, list[tuple[int, dict[str, Any]]]] = {}
    written: dict[str, Any] = {}
    for stage in run.chain.stages:
        stage.component.step = _recording(stage.name, stage.component, calls, written)   # type: ignore[method-assign]
    plant = run.plant_stage.core
    for method, channels in (("publish", plant.outputs), ("step", plant.applied)):
        setattr(plant, method, _recording_plant(getattr(plant, method), channels, written))
    before: dict[str, Component] = {}
    for k in range(steps):
        if k == EXTREME_AT:
            before = {stage.name: _unwrapped_copy(stage.component) for stage in run.chain.stages}
        run.step()
    return RecordedRun(run, calls, written, before)


def _recording(name: str, component: Component, calls: dict[str, list[tuple[int, dict[str, Any]]]],
               written: dict[str, Any]) -> Any:
    step = component.step

    def recorded(stamp_ns: int, inputs: Any) -> Any:
        calls.setdefault(name, []).append((stamp_ns, dict(inputs)))
        outputs = step(stamp_ns, inputs)
        written.update({component.outputs[k].topic: v for k, v in outputs.items()})
        return outputs
    return recorded


def _recording_plant(method: Any, channels: Any, written: dict[str, Any]) -> Any:
    def recorded() -> Any:
        outputs = method()
        written.update({channels[k].topic: v for k, v in outputs.items()})
        return outputs
    return recorded


def _unwrapped_copy(component: Component) -> Component:
    """A deep copy of a component whose ``step`` :func:`record_run` wrapped, without the wrapper."""
    wrapper = component.__dict__.pop("step")
    try:
        return copy.deepcopy(component)
    finally:
        component.step = wrapper   # type: ignore[method-assign]


def _where(exc: BaseException) -> str:
    """``Type: message at file:line`` of the innermost frame of an escaped exception."""
    frame = traceback.extract_tb(exc.__traceback__)[-1]
    return f"{type(exc).__name__}: {exc} at {frame.filename.rsplit('/', 2)[-2:]}:{frame.lineno}"[:240]


def finite(outputs: Any) -> bool:
    """Every float of ``outputs`` (a step's mapping, nested sequences and arrays) is finite."""
    if isinstance(outputs, dict):
        return all(finite(v) for v in outputs.values())
    if hasattr(outputs, "tolist"):
        return finite(outputs.tolist())
    if isinstance(outputs, (tuple, list)):
        return all(finite(v) for v in outputs)
    return not isinstance(outputs, float) or math.isfinite(outputs)


# --- the fuzzing -----------------------------------------------------------------------------------------

def fuzz_component(build: Any, valid: dict[str, Any], count: int, rng: random.Random, start_ns: int,
                   period_ns: int) -> Tally:
    """``count`` mutated input sets into the step of one component ``build()`` makes (module docstring)."""
    tally = Tally()
    component = build()
    stamp = newest = start_ns
    for _ in range(count):
        values = dict(valid)
        if values:
            key = rng.choice(list(values))
            values[key] = mutate_value(values[key], rng)
        move = rng.random()   # backwards, repeated or the next period (a node refuses a far-future stamp itself)
        stamp = stamp - period_ns if move < 0.05 else stamp if move < 0.1 else stamp + period_ns
        tally.tried += 1
        if _step(component, stamp, values, tally):
            newest = max(newest, stamp)
            continue
        stamp = newest = max(newest, stamp) + period_ns     # a refusal: the valid set of the next period
        tally.refusals_probed += 1
        try:
            component.step(stamp, valid)
            tally.recovered += 1
        except MessageRejected:
            pass
    return tally


def _step(component: Component, stamp: int, values: dict[str, Any], tally: Tally) -> bool:
    """One step into ``tally``; True if accepted."""
    try:
        outputs = component.step(stamp, values)
    except MessageRejected:
        tally.rejected += 1
        return False
    except Exception as exc:   # noqa: BLE001 - counting what escapes is the point
        tally.exceptions.append(_where(exc))
        return False
    if finite(outputs):
        tally.accepted += 1
        return True
    tally.non_finite.append(f"non-finite output {outputs}"[:200])
    return False


def fuzz_plant(build: Any, command: Any, count: int, rng: random.Random) -> Tally:
    """``count`` mutated commands into ``hold`` and ``step`` of the plant ``build()`` makes, a fresh one every
    :data:`RESTART_EVERY` commands and after each divergence (the run's clean end)."""
    tally = Tally()
    plant = build()
    for k in range(count):
        if k and k % RESTART_EVERY == 0:
            plant = build()
        tally.tried += 1
        try:
            plant.hold(mutate_value(command, rng))
            step_plant(plant)
            outputs = plant.publish()
        except PlantDiverged:       # the plant's own clean stop, as the node's: the run ends
            tally.rejected += 1
            plant = build()
            continue
        except MessageRejected:
            tally.rejected += 1
            continue
        except Exception as exc:   # noqa: BLE001
            tally.exceptions.append(_where(exc))
            continue
        if plant.clock.finished:
            plant = build()
        if finite(outputs):
            tally.accepted += 1
        else:
            tally.non_finite.append("non-finite plant output")
    return tally


def fuzz_channel(channel: Channel, value: Any, count: int, rng: random.Random) -> Tally:
    """``count`` mutated messages of ``channel`` into its decoder (module docstring)."""
    tally = Tally()
    encoded = channel.encode(123_000_000, value)
    message = deserialize_message(encoded, channel.msg_type) if isinstance(encoded, bytes) else encoded
    decoder = decoder_for(channel.msg_type)
    for _ in range(count):
        tally.tried += 1
        try:
            mutated = mutate_message(message, rng)
            wire = serialize_message(mutated)   # what arrives; a raw subscription decodes the bytes
            decoded = channel.decode(decoder(wire) if decoder is not None else mutated)
        except MessageRejected:
            tally.rejected += 1
            continue
        except Exception as exc:   # noqa: BLE001
            tally.exceptions.append(_where(exc))
            continue
        if finite(decoded):
            tally.accepted += 1
        else:
            tally.non_finite.append(f"non-finite decoded value {decoded}"[:200])
    return tally


@dataclass
class ExtremeTally:
    """Outcomes of :func:`extreme_samples` for one component."""

    cases: int = 0
    refused: int = 0
    accepted: int = 0
    kept_working: int = 0          # the next normal steps all accepted
    as_twin: int = 0               # refused, and the next normal steps gave the twin's outputs
    failures: list[str] = field(default_factory=list)

    def line(self, name: str) -> str:
        return (f"  {name:44s} {self.cases:5d} samples {self.refused:5d} refused ({self.as_twin:5d} then as the twin) "
                f"{self.accepted:5d} accepted; {self.kept_working:5d} kept working")


def extreme_samples(recorded: RecordedRun, section: str) -> ExtremeTally:
    """One extreme finite sample (+-1e308 in every float of one input, in one float of it, or in every input)
    into the component of ``section`` at step :data:`EXTREME_AT`, then the next :data:`EXTREME_AFTER` recorded
    normal steps, against a twin that never saw it (refused) or took the normal sample (accepted)."""
    tally = ExtremeTally()
    calls = recorded.steps[section]
    stamp, values = calls[EXTREME_AT]
    cases: list[tuple[str, dict[str, Any]]] = []
    for x in EXTREME:
        for name, value in values.items():
            cases.append((f"{name}=all {x:g}", {**values, name: every_float(value, x)}))
            cases += [(f"{name}{list(p)} {x:g}", {**values, name: _replace(value, p, x)}) for p in _float_paths(value)]
        cases.append((f"every input {x:g}", {n: every_float(v, x) for n, v in values.items()}))
    for label, sample in cases:
        core, twin = copy.deepcopy(recorded.before[section]), copy.deepcopy(recorded.before[section])
        tally.cases += 1
        try:
            outputs = core.step(stamp, sample)
        except MessageRejected:
            refused = True
        except Exception as exc:   # noqa: BLE001
            tally.failures.append(f"{label}: {_where(exc)}")
            continue
        else:
            refused = False
            if not finite(outputs):
                tally.failures.append(f"{label}: non-finite output")
            twin.step(stamp, values)
        tally.refused += refused
        tally.accepted += not refused
        same = working = True
        for later, normal in calls[EXTREME_AT + 1:EXTREME_AT + 1 + EXTREME_AFTER]:
            expected = twin.step(later, normal)
            try:
                got = core.step(later, normal)
            except MessageRejected as exc:
                working = same = False
                why = str(exc)[:120]
                break
            same = same and repr(got) == repr(expected)
        tally.kept_working += working
        tally.as_twin += refused and same
        if not working:
            tally.failures.append(f"{label}: {'refused' if refused else 'accepted'}, then a normal step refused: {why}")
        elif refused and not same:
            tally.failures.append(f"{label}: refused, then outputs other than the twin's")
    return tally


def fuzz_vehicle(name: str, inputs: int, messages: int, seed: int) -> dict[str, Tally | ExtremeTally]:
    """Every component and input channel of ``name``'s coverage scenarios (module docstring)."""
    rng = random.Random(f"{seed}:{name}")
    results: dict[str, Tally | ExtremeTally] = {}
    plant_done = False
    for scenario, sections in coverage_scenarios(name):
        recorded = record_run(scenario, EXTREME_AT + 1 + EXTREME_AFTER)
        run = recorded.run
        period = run.plant_stage.core.clock.control_period_ns
        for stage in run.chain.stages:
            if stage.name not in sections:
                continue
            role, method = _key(scenario, stage.name)
            label = f"{role}[{method}]" if method else role
            build = _builder(scenario, stage.name)
            stamp, valid = recorded.steps[stage.name][WARMUP_STEPS]
            results[f"{label} step"] = fuzz_component(build, valid, inputs, rng, stamp, period)
            results[f"{label} extreme sample"] = extreme_samples(recorded, stage.name)
            for port in stage.component.inputs.values():
                topic = port.channel.topic
                if topic in recorded.written and f"{topic} decode" not in results:
                    results[f"{topic} decode"] = fuzz_channel(port.channel, recorded.written[topic], messages, rng)
        plant = run.plant_stage.core
        command = plant.command.channel.topic
        if not plant_done and command in recorded.written:
            plant_done = True
            command_value = plant.command.channel.read_back(0, recorded.written[command])
            results["plant hold+step"] = fuzz_plant(_builder(scenario, run.plant_stage.name), command_value,
                                                    max(1, inputs // 10), rng)
            results[f"{command} decode"] = fuzz_channel(plant.command.channel, recorded.written[command], messages,
                                                        rng)
    return results


def _builder(scenario: Scenario, section: str) -> Any:
    role = scenario.nodes[section][1]
    return lambda: role.build(scenario.resolved(section))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--inputs", type=int, default=100_000, help="mutated input sets per component")
    parser.add_argument("--messages", type=int, default=10_000, help="mutated messages per input channel")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--vehicle", action="append", help="only these vehicles (repeatable)")
    args = parser.parse_args()
    warnings.simplefilter("ignore", RuntimeWarning)     # numpy's overflow warnings: the outcomes are counted
    total, extreme, failed = Tally(), ExtremeTally(), False
    for name in args.vehicle or known_vehicles():
        results = fuzz_vehicle(name, args.inputs, args.messages, args.seed)
        print(name, flush=True)
        for target, tally in results.items():
            print(tally.line(target))
            for failure in tally.failures[:3]:
                print(f"      {failure}")
            failed = failed or bool(tally.failures)
            if isinstance(tally, Tally):
                total.add(tally)
            else:
                extreme.cases += tally.cases
                extreme.refused += tally.refused
                extreme.accepted += tally.accepted
                extreme.kept_working += tally.kept_working
                extreme.as_twin += tally.as_twin
    print(total.line("all"))
    print(extreme.line("all extreme samples"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
