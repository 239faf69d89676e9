"""Scenario files: ROS 2 params-file YAML with one section per node (docs/PIPELINE.md, scenarios).

A scenario is found by path, or by name anywhere below the shipped ``scenarios/`` folder (grouped by
vehicle: ``scenarios/<vehicle>/<name>.yaml``; the source tree's, or ``share/marine_tools/scenarios`` of
the install prefix; ``MARINE_SCENARIO_PATH`` adds folders first).  The ``scenario`` section names it,
its vehicle (a registered name) and lists its executables as ``package/executable``: the generic role
executables (``controller_nodes/controller``) or the vehicle's aliases (``controller_nodes/xauv_controller``),
and ``marine_bags/recorder``.  Every other section configures one started node with parameters that
node declares; anything else is a :class:`~marine_msgs_py.errors.ParameterError` naming the section and
the names, before any node starts.  The file is read and parsed within the limits of
:mod:`marine_msgs_py.untrusted` (size, aliases expanded, nesting), and its name must be a plain file name
(outputs are named after it).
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
from marine_msgs_py.parameters import ParameterSpec, flatten_parameters, resolve_parameters, unknown_parameters
from marine_msgs_py.registry import Role, VehicleSpec, get_vehicle, known_vehicles, resolve
from marine_msgs_py.untrusted import load_untrusted_yaml, plain_name, read_untrusted_text

__all__ = [
    "RECORDER_EXECUTABLE", "Scenario", "check_scenario", "check_section_parameters", "files_by_name", "find_scenario",
    "known_scenarios", "load_scenario", "scenario_dirs", "scenario_from_text", "scenario_from_tree", "scenario_of_bag",
    "search_path", "section_parameters",
]

#: The recorder every scenario may start beside its vehicle's nodes.
RECORDER_EXECUTABLE = "marine_bags/recorder"


def search_path(variable: str, folder: str) -> list[Path]:
    """Where names of one kind of file are looked up, in order: the folders of the environment ``variable``
    (``os.pathsep``-separated), then the source tree's ``folder`` (an editable install), then the install
    prefix's ``share/marine_tools/<folder>``."""
    dirs = [Path(p) for p in os.environ.get(variable, "").split(os.pathsep) if p]
    dirs.append(Path(__file__).resolve().parents[1] / folder)
    dirs.append(Path(sys.prefix) / "share" / "marine_tools" / folder)
    return dirs


def files_by_name(dirs: list[Path], *, recursive: bool) -> dict[str, Path]:
    """Every ``*.yaml`` file in ``dirs`` (and their subfolders if ``recursive``), by name without the suffix
    (the first folder wins)."""
    found: dict[str, Path] = {}
    for directory in dirs:
        if directory.is_dir():
            for path in sorted(directory.rglob("*.yaml") if recursive else directory.glob("*.yaml")):
                found.setdefault(path.stem, path)
    return found


def scenario_dirs() -> list[Path]:
    """Where scenario names are looked up, in order (``MARINE_SCENARIO_PATH`` first, then ``scenarios/``)."""
    return search_path("MARINE_SCENARIO_PATH", "scenarios")


def known_scenarios() -> dict[str, Path]:
    """Every scenario name found in :func:`scenario_dirs` (vehicle subfolders included) -> its file."""
    return files_by_name(scenario_dirs(), recursive=True)


def find_scenario(name_or_path: str | os.PathLike[str]) -> Path:
    """Resolve a scenario name (``xauv_case2``) or a path to its YAML file."""
    path = Path(name_or_path)
    if path.is_file():
        return path.resolve()
    known = known_scenarios()
    found = known.get(path.name.removesuffix(".yaml"))
    if found is not None:
        return found.resolve()
    msg = f"unknown scenario '{name_or_path}': not a file, and not one of {sorted(known)}"
    raise ParameterError(msg)


@dataclass(frozen=True)
class Scenario:
    """A parsed, checked scenario file."""

    path: Path
    name: str
    vehicle: str
    executables: tuple[str, ...]
    sections: Mapping[str, Mapping[str, Any]]   # node name -> nested ros__parameters
    text: str = ""                              # the file's YAML (what a bag stores)

    @property
    def spec(self) -> VehicleSpec:
        """The vehicle's registry entry."""
        return get_vehicle(self.vehicle)

    def parameters(self, node: str) -> dict[str, Any]:
        """Flat ``{dotted.name: value}`` parameters of one node section ('/**' applied first)."""
        flat = flatten_parameters(self.sections.get("/**", {}))
        flat.update(flatten_parameters(self.sections.get(node, {})))
        return flat

    def all_parameters(self) -> dict[str, dict[str, Any]]:
        """The resolved parameters of every node it starts (:meth:`resolved`: defaults and alias defaults
        included), and the flat ones of any other section (the recorder's)."""
        out = {s: self.parameters(s) for s in self.sections if s not in ("scenario", "/**")}
        out.update({section: self.resolved(section) for section in self.nodes})
        return out

    @property
    def nodes(self) -> dict[str, tuple[str, Role, Mapping[str, Any]]]:
        """``{section: (executable, role, alias defaults)}`` of every vehicle node it starts (recorder excepted)."""
        spec = self.spec
        out = {}
        for exe in self.executables:
            if exe != RECORDER_EXECUTABLE:
                role, defaults = spec.executable(exe)
                out[role.section] = (exe, role, defaults)
        return out

    def resolved(self, section: str) -> dict[str, Any]:
        """The resolved parameters of node ``section`` (every one it declares, type- and range-checked)."""
        exe, _, _ = self.nodes[section]
        values = self.parameters(section)
        return resolve_parameters(self.spec.node_parameters(exe, values), values)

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
        text = yaml.safe_dump({s: {"ros__parameters": b} for s, b in sections.items()}, sort_keys=False)
        scenario = dataclasses.replace(self, name=name or self.name, sections=sections, text=text)
        check_scenario(scenario)
        return scenario

    @property
    def duration(self) -> float:
        """The plant's ``duration`` parameter (s)."""
        return float(self.resolved(self.spec.role("plant").section)["duration"])


def _nested_copy(body: Mapping[str, Any]) -> dict[str, Any]:
    return {k: _nested_copy(v) if isinstance(v, Mapping) else v for k, v in body.items()}


def load_scenario(name_or_path: str | os.PathLike[str]) -> Scenario:
    """Load and check a scenario file."""
    path = find_scenario(name_or_path)
    return scenario_from_text(read_untrusted_text(path, f"scenario {path}"), path=path)


def scenario_from_text(text: str, *, path: Path) -> Scenario:
    """Parse and check a scenario's YAML (``path`` names it in errors; the limits of
    :mod:`marine_msgs_py.untrusted`)."""
    tree = load_untrusted_yaml(text, f"scenario {path}")
    return dataclasses.replace(scenario_from_tree(tree, path=path), text=text)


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
        msg = f"scenario {path}: missing section 'scenario' (name, vehicle, executables)"
        raise ParameterError(msg)
    if "vehicle" not in meta:
        msg = f"scenario {path}: 'scenario.vehicle' is missing (one of {list(known_vehicles())})"
        raise ParameterError(msg)
    vehicle = get_vehicle(str(meta["vehicle"]))
    executables = tuple(meta.get("executables", ()))
    for exe in executables:
        if not isinstance(exe, str) or exe.count("/") != 1:
            msg = f"scenario {path}: executable {exe!r} must be written 'package/executable'"
            raise ParameterError(msg)
    try:
        roles = [vehicle.executable(exe)[0] for exe in executables if exe != RECORDER_EXECUTABLE]
    except ParameterError as exc:
        msg = f"scenario {path}: {exc}"
        raise ParameterError(msg) from None
    if "plant" not in [r.role for r in roles]:
        msg = f"scenario {path}: starts no plant (executables {list(executables)})"
        raise ParameterError(msg)
    name = plain_name(str(meta.get("name", path.stem)), f"scenario {path}: name")   # outputs are named after it
    scenario = Scenario(path=path, name=name, vehicle=vehicle.name,
                        executables=executables, sections=sections)
    check_scenario(scenario)
    return scenario


def check_scenario(scenario: Scenario) -> None:
    """Every check of a scenario: its sections' parameters, then the vehicle's rules across its sections and
    those of its nodes' roles (:attr:`~marine_msgs_py.registry.Role.check_scenario`, each once)."""
    check_section_parameters(scenario)
    rules = [resolve(scenario.spec.check_scenario)] if scenario.spec.check_scenario else []
    rules += dict.fromkeys(role.check_scenario for _, role, _ in scenario.nodes.values() if role.check_scenario)
    for rule in rules:
        try:
            rule(scenario)
        except ParameterError as exc:
            msg = f"scenario {scenario.path}: {exc}"
            raise ParameterError(msg) from None


def section_parameters(scenario: Scenario) -> dict[str, tuple[ParameterSpec, ...]]:
    """``{section: parameters its node declares}`` for every node the scenario starts."""
    out: dict[str, tuple[ParameterSpec, ...]] = {}
    for section, (exe, _, _) in scenario.nodes.items():
        out[section] = scenario.spec.node_parameters(exe, scenario.parameters(section))
    if RECORDER_EXECUTABLE in scenario.executables:
        from marine_bags.recorder_node import RECORDER_PARAMETERS
        out["recorder"] = RECORDER_PARAMETERS
    return out


def check_section_parameters(scenario: Scenario) -> None:
    """ParameterError naming the section and the names unless every section configures a started node
    with parameters that node declares (``/**`` may hold names any node declares), and every value has
    the type and range its parameter allows."""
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
    for section in scenario.nodes:
        try:
            scenario.resolved(section)
        except ParameterError as exc:
            msg = f"scenario {scenario.path}: section '{section}': {exc}"
            raise ParameterError(msg) from None


def scenario_of_bag(reader: Any) -> Scenario:
    """The scenario a recorder bag stores (``custom_data['marine.scenario']``); ParameterError if none."""
    text = reader.custom_data.get("marine.scenario", "")
    if not text.strip():
        msg = f"{reader.path}: the bag stores no scenario (custom_data 'marine.scenario'): not a recorder bag"
        raise ParameterError(msg)
    name = reader.custom_data.get("marine.scenario_name", "") or Path(reader.path).name
    try:   # the file name gives the scenario's name when its text names none
        path = Path(reader.path) / f"{plain_name(name, 'scenario name')}.yaml"
        scenario = scenario_from_text(text, path=path)
    except ParameterError as exc:
        msg = f"{reader.path}: stored scenario: {exc}"
        raise ParameterError(msg) from None
    return dataclasses.replace(scenario, path=Path(reader.path) / "scenario.yaml")
