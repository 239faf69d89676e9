"""Scenario files: ROS 2 params-file YAML with one section per node (SPEC 5).

A scenario is found by path, or by name in the shipped ``scenarios/`` folder (the source tree's,
or ``share/marine_tools/scenarios`` of the install prefix).  The ``scenario`` section names it, its
vehicle (a :mod:`marine_tools.registry` name) and lists its executables as ``package/executable``.
"""

from __future__ import annotations

import dataclasses
import os
import sys
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, flatten_parameters, unknown_parameters
from marine_tools.registry import get_vehicle, known_vehicles

__all__ = [
    "RECORDER_EXECUTABLE", "Scenario", "check_section_parameters", "find_scenario", "load_scenario", "scenario_dirs",
    "scenario_from_tree",
    "section_parameters",
]

#: The recorder every scenario may start beside its vehicle's nodes.
RECORDER_EXECUTABLE = "marine_bags/recorder"


def scenario_dirs() -> list[Path]:
    """Where scenario names are looked up, in order."""
    dirs = []
    if os.environ.get("MARINE_SCENARIO_PATH"):
        dirs += [Path(p) for p in os.environ["MARINE_SCENARIO_PATH"].split(os.pathsep) if p]
    dirs.append(Path(__file__).resolve().parents[1] / "scenarios")   # source tree / editable install
    dirs.append(Path(sys.prefix) / "share" / "marine_tools" / "scenarios")
    return dirs


def find_scenario(name_or_path: str | os.PathLike[str]) -> Path:
    """Resolve a scenario name (``xauv_case2``) or a path to its YAML file."""
    path = Path(name_or_path)
    if path.is_file():
        return path.resolve()
    for directory in scenario_dirs():
        candidate = directory / f"{path.name.removesuffix('.yaml')}.yaml"
        if candidate.is_file():
            return candidate.resolve()
    known = sorted({p.stem for d in scenario_dirs() if d.is_dir() for p in d.glob("*.yaml")})
    msg = f"unknown scenario '{name_or_path}': not a file, and not one of {known}"
    raise ParameterError(msg)


@dataclass(frozen=True)
class Scenario:
    """A parsed scenario file."""

    path: Path
    name: str
    vehicle: str
    executables: tuple[str, ...]
    sections: Mapping[str, Mapping[str, Any]]   # node name -> nested ros__parameters

    def parameters(self, node: str) -> dict[str, Any]:
        """Flat ``{dotted.name: value}`` parameters of one node section ('/**' applied first)."""
        flat = flatten_parameters(self.sections.get("/**", {}))
        flat.update(flatten_parameters(self.sections.get(node, {})))
        return flat

    def with_overrides(self, overrides: Mapping[str, Mapping[str, Any]], *, name: str | None = None) -> Scenario:
        """A copy with ``{section: {dotted.name: value}}`` set on top (and renamed), checked like a file."""
        sections = {section: _nested_copy(body) for section, body in self.sections.items()}
        for section, values in overrides.items():
            body = sections.setdefault(section, {})
            for dotted, value in values.items():
                *parents, leaf = dotted.split(".")
                node = body
                for key in parents:
                    node = node.setdefault(key, {})
                node[leaf] = value
        scenario = dataclasses.replace(self, name=name or self.name, sections=sections)
        check_section_parameters(scenario)
        return scenario

    @property
    def in_process_only(self) -> bool:
        """True when the scenario starts no ROS nodes (its vehicle has none yet): in-process runs only."""
        return not self.executables

    @property
    def duration(self) -> float:
        """The plant's ``duration`` parameter (s)."""
        return float(self.parameters("plant").get("duration", 0.0))


def _nested_copy(body: Mapping[str, Any]) -> dict[str, Any]:
    return {k: _nested_copy(v) if isinstance(v, Mapping) else v for k, v in body.items()}


def load_scenario(name_or_path: str | os.PathLike[str]) -> Scenario:
    """Load and check a scenario file."""
    path = find_scenario(name_or_path)
    return scenario_from_tree(yaml.safe_load(path.read_text()), path=path)


def scenario_from_tree(data: Any, *, path: Path) -> Scenario:
    """Check a parsed params-file tree ``{node: {ros__parameters: {...}}}`` (``path`` names it in errors)."""
    if not isinstance(data, dict):
        msg = f"scenario {path}: not a mapping of node sections"
        raise ParameterError(msg)
    sections: dict[str, Mapping[str, Any]] = {}
    for node, body in data.items():
        if not isinstance(body, dict) or "ros__parameters" not in body:
            msg = f"scenario {path}: section '{node}' has no 'ros__parameters'"
            raise ParameterError(msg)
        sections[node] = body["ros__parameters"] or {}
    meta = sections.get("scenario")
    if meta is None:
        msg = f"scenario {path}: missing section 'scenario' (name, executables)"
        raise ParameterError(msg)
    executables = tuple(meta.get("executables", ()))
    for exe in executables:
        if not isinstance(exe, str) or exe.count("/") != 1:
            msg = f"scenario {path}: executable {exe!r} must be written 'package/executable'"
            raise ParameterError(msg)
    if "vehicle" not in meta:
        msg = f"scenario {path}: 'scenario.vehicle' is missing (one of {list(known_vehicles())})"
        raise ParameterError(msg)
    vehicle = get_vehicle(str(meta["vehicle"]))
    if not executables and not vehicle.in_process_sections:
        msg = f"scenario {path}: 'scenario.executables' is empty (vehicle {vehicle.name!r} runs as ROS nodes)"
        raise ParameterError(msg)
    foreign = [exe for exe in executables if exe not in vehicle.nodes and exe != RECORDER_EXECUTABLE]
    if foreign:
        msg = (f"scenario {path}: executables {foreign} are not nodes of vehicle {vehicle.name!r} "
               f"(its nodes: {sorted(vehicle.nodes)}, and {RECORDER_EXECUTABLE})")
        raise ParameterError(msg)
    scenario = Scenario(path=path, name=str(meta.get("name", path.stem)), vehicle=vehicle.name,
                        executables=executables, sections=sections)
    check_section_parameters(scenario)
    return scenario


def section_parameters(scenario: Scenario) -> dict[str, tuple[ParameterSpec, ...]]:
    """``{section: parameters its node declares}`` for every node the scenario starts (for an
    in-process-only scenario, no executables: the sections its vehicle's in-process run reads)."""
    vehicle = get_vehicle(scenario.vehicle)
    if scenario.in_process_only:
        return {section: specs(scenario.parameters(section)) for section, specs in vehicle.in_process_sections.items()}
    out: dict[str, tuple[ParameterSpec, ...]] = {}
    for exe in scenario.executables:
        if exe == RECORDER_EXECUTABLE:
            from marine_bags.recorder_node import RECORDER_PARAMETERS
            out["recorder"] = RECORDER_PARAMETERS
        else:
            entry = vehicle.node(exe)
            out[entry.section] = entry.parameters(scenario.parameters(entry.section))
    return out


def check_section_parameters(scenario: Scenario) -> None:
    """ParameterError naming the section and the names unless every section configures a started node
    with parameters that node declares (``/**`` may hold names any node declares)."""
    declared = section_parameters(scenario)
    for section, body in scenario.sections.items():
        if section in ("scenario", "/**"):
            continue
        if section not in declared:
            msg = (f"scenario {scenario.path}: section '{section}' configures no node of the scenario "
                   f"(its nodes: {sorted(declared)})")
            raise ParameterError(msg)
        extra = unknown_parameters(flatten_parameters(body), declared[section])
        if extra:
            msg = f"scenario {scenario.path}: section '{section}' has unknown parameters {extra}"
            raise ParameterError(msg)
    everyone = {spec.name for specs in declared.values() for spec in specs}
    extra = sorted(set(flatten_parameters(scenario.sections.get("/**", {}))) - everyone - {"use_sim_time"})
    if extra:
        msg = f"scenario {scenario.path}: section '/**' has parameters no node declares: {extra}"
        raise ParameterError(msg)
