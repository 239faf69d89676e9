"""Several vehicles in one run: a fleet file, its members and their topic names (docs/FLEETS.md).

A fleet file is a ROS 2 params file.  Its ``scenario`` section names the run and lists ``vehicles``, the
namespaces of its members; each namespace holds a nested single-vehicle scenario (its own ``scenario``
section with ``vehicle``, ``executables`` and optionally ``remap``, then one section per node), which is
read and checked like a scenario file of its own, and the top-level ``recorder`` section records the run.
ROS resolves the nested layout to the fully qualified node names (``/auv1/plant``), so the file is the
params file every node reads.

Every member runs under its namespace, on the one clock the plants share (docs/FLEETS.md, "One clock"):
all plants have the same control period and duration.  A member's topic ``odom`` is ``/<namespace>/odom``;
a ``remap`` rule ``from:=to`` (ROS's own syntax, applied to every node of the member) makes it read another
member's topic, such as a tracker's ``target/odom:=/target/odom``.  No rclpy here.
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import flatten_parameters, unknown_parameters
from marine_msgs_py.untrusted import load_untrusted_yaml, plain_name, read_untrusted_text
from marine_tools.scenario import RECORDER_EXECUTABLE, Scenario, files_by_name, scenario_from_tree, search_path

__all__ = ["FLEET_KEYS", "Fleet", "Member", "fleet_dirs", "fleet_from_text", "fleet_of_bag", "is_fleet", "known_fleets",
           "load_fleet", "resolve_topic"]

#: The keys of a fleet's ``scenario`` section.
FLEET_KEYS = frozenset({"name", "description", "vehicles", "executables"})
#: The keys of a member's ``scenario`` section.
MEMBER_KEYS = frozenset({"vehicle", "description", "executables", "remap"})
_NAMESPACE = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")


def resolve_topic(namespace: str, topic: str) -> str:
    """The fully qualified name of ``topic`` for a node of ``namespace`` (ROS name resolution, no ``~``)."""
    if topic.startswith("/"):
        return topic
    return f"/{namespace}/{topic}" if namespace else f"/{topic}"


@dataclass(frozen=True)
class Member:
    """One vehicle of a fleet: its namespace, its scenario and its remap rules ``(from, to)``."""

    namespace: str
    scenario: Scenario
    remaps: tuple[tuple[str, str], ...] = ()

    def topic(self, name: str) -> str:
        """The fully qualified topic a node of this member uses for ``name`` (its remap rules applied)."""
        resolved = resolve_topic(self.namespace, name)
        for source, target in self.remaps:
            if resolve_topic(self.namespace, source) == resolved:
                return resolve_topic(self.namespace, target)
        return resolved

    def section(self, node: str) -> str:
        """The fleet-wide name of one of its node sections: ``<namespace>/<node>``."""
        return f"{self.namespace}/{node}"


@dataclass(frozen=True)
class Fleet:
    """A parsed, checked fleet file (module docstring)."""

    path: Path
    name: str
    members: tuple[Member, ...]
    executables: tuple[str, ...]                 # of the fleet itself: the recorder, if any
    sections: Mapping[str, Mapping[str, Any]]    # its own sections beside the members (the recorder's)
    description: str = ""
    text: str = ""

    @property
    def duration(self) -> float:
        """The plants' ``duration`` (s): the same for every member."""
        return self.members[0].scenario.duration

    def member(self, namespace: str) -> Member:
        """The member of ``namespace``; ParameterError naming the members otherwise."""
        for member in self.members:
            if member.namespace == namespace:
                return member
        msg = f"fleet {self.name}: no member '{namespace}' (members {[m.namespace for m in self.members]})"
        raise ParameterError(msg)

    def with_overrides(self, overrides: Mapping[str, Mapping[str, Any]], *, name: str | None = None) -> Fleet:
        """A copy with ``{"<namespace>/<section>": {dotted.name: value}}`` set on top (``recorder`` for the
        fleet's own), checked like a file."""
        tree = load_untrusted_yaml(self.text, f"fleet {self.path}") if self.text else {}
        for key, values in overrides.items():
            namespace, _, node = key.rpartition("/")
            body = (tree.setdefault(namespace, {}) if namespace else tree).setdefault(node, {})
            params = body.setdefault("ros__parameters", {})
            for dotted, value in values.items():
                *parents, leaf = dotted.split(".")
                target = params
                for part in parents:
                    target = target.setdefault(part, {})
                target[leaf] = value
        if name is not None:
            tree["scenario"]["ros__parameters"]["name"] = name
        return fleet_from_text(yaml.safe_dump(tree, sort_keys=False), path=self.path)


def fleet_dirs() -> list[Path]:
    """Where fleet names are looked up, in order (``MARINE_FLEET_PATH`` first, then the shipped ``fleets/``)."""
    return search_path("MARINE_FLEET_PATH", "fleets")


def known_fleets() -> dict[str, Path]:
    """Every fleet name found in :func:`fleet_dirs` -> its file (the first folder wins)."""
    return files_by_name(fleet_dirs(), recursive=False)


def is_fleet(name_or_path: str | os.PathLike[str]) -> bool:
    """True for a known fleet name or a YAML file whose ``scenario`` section lists ``vehicles``."""
    path = Path(name_or_path)
    if not path.is_file():
        return path.name.removesuffix(".yaml") in known_fleets()
    try:
        tree = load_untrusted_yaml(read_untrusted_text(path, f"file {path}"), f"file {path}")
    except ParameterError:
        return False
    meta = tree.get("scenario", {}) if isinstance(tree, dict) else {}
    return isinstance(meta, dict) and "vehicles" in (meta.get("ros__parameters") or {})


def load_fleet(name_or_path: str | os.PathLike[str]) -> Fleet:
    """Load and check a fleet file (a name of :func:`known_fleets` or a path)."""
    path = Path(name_or_path)
    if not path.is_file():
        found = known_fleets().get(path.name.removesuffix(".yaml"))
        if found is None:
            msg = f"unknown fleet '{name_or_path}': not a file, and not one of {sorted(known_fleets())}"
            raise ParameterError(msg)
        path = found
    return fleet_from_text(read_untrusted_text(path, f"fleet {path}"), path=path.resolve())


def _parameters_of(tree: Any, key: str, path: Path) -> dict[str, Any]:
    body = tree.get(key)
    if not isinstance(body, dict) or not isinstance(body.get("ros__parameters", {}), dict):
        msg = f"fleet {path}: section '{key}' has no 'ros__parameters' mapping"
        raise ParameterError(msg)
    return dict(body.get("ros__parameters") or {})


def _remaps(rules: Any, where: str) -> tuple[tuple[str, str], ...]:
    if not isinstance(rules, list):
        msg = f"{where}: 'remap' must be a list of 'from:=to' rules, not {rules!r}"
        raise ParameterError(msg)
    out = []
    for rule in rules:
        source, sep, target = str(rule).partition(":=")
        if not sep or not source or not target or source.startswith("__"):
            msg = f"{where}: remap rule {rule!r} must read 'topic:=topic'"
            raise ParameterError(msg)
        out.append((source, target))
    return tuple(out)


def fleet_from_text(text: str, *, path: Path) -> Fleet:
    """Parse and check a fleet file's YAML (``path`` names it in errors)."""
    tree = load_untrusted_yaml(text, f"fleet {path}")
    if not isinstance(tree, dict) or "scenario" not in tree:
        msg = f"fleet {path}: missing section 'scenario' (name, vehicles)"
        raise ParameterError(msg)
    meta = _parameters_of(tree, "scenario", path)
    unknown = sorted(set(meta) - FLEET_KEYS)
    if unknown:
        msg = f"fleet {path}: section 'scenario' has unknown keys {unknown} (allowed {sorted(FLEET_KEYS)})"
        raise ParameterError(msg)
    name = plain_name(str(meta.get("name", path.stem)), f"fleet {path}: name")   # outputs are named after it
    namespaces = meta.get("vehicles")
    if not isinstance(namespaces, list) or not namespaces:
        msg = f"fleet {path}: 'scenario.vehicles' must list the members' namespaces"
        raise ParameterError(msg)
    if len(set(namespaces)) != len(namespaces) or not all(isinstance(n, str) and _NAMESPACE.match(n)
                                                         for n in namespaces):
        msg = f"fleet {path}: 'scenario.vehicles' {namespaces} must be distinct ROS name tokens"
        raise ParameterError(msg)
    executables = tuple(meta.get("executables", ()))
    if set(executables) - {RECORDER_EXECUTABLE}:
        msg = f"fleet {path}: the fleet itself starts only {RECORDER_EXECUTABLE}; a member's nodes are its own"
        raise ParameterError(msg)
    members = []
    for namespace in namespaces:
        block = tree.get(namespace)
        if not isinstance(block, dict):
            msg = f"fleet {path}: member '{namespace}' has no sections"
            raise ParameterError(msg)
        where = f"fleet {path}: member '{namespace}'"
        member_meta = _parameters_of(block, "scenario", path)
        extra = sorted(set(member_meta) - MEMBER_KEYS)
        if extra:
            msg = f"{where}: its 'scenario' section has unknown keys {extra} (allowed {sorted(MEMBER_KEYS)})"
            raise ParameterError(msg)
        remaps = _remaps(member_meta.pop("remap", []), where)
        if RECORDER_EXECUTABLE in member_meta.get("executables", ()):
            msg = f"{where}: the recorder is the fleet's (its top-level 'scenario.executables'), not a member's"
            raise ParameterError(msg)
        member_tree = {**block, "scenario": {"ros__parameters": {**member_meta, "name": f"{name}-{namespace}"}}}
        try:
            scenario = scenario_from_tree(member_tree, path=path)
        except ParameterError as exc:
            msg = f"{where}: {exc}"
            raise ParameterError(msg) from None
        members.append(Member(namespace, scenario, remaps))
    others = {k: v for k, v in tree.items() if k not in ("scenario", *namespaces)}
    sections = {k: _parameters_of(others, k, path) for k in others}
    if set(sections) - {"recorder"}:
        msg = f"fleet {path}: sections {sorted(set(sections) - {'recorder'})} belong to no member"
        raise ParameterError(msg)
    if "recorder" in sections:
        from marine_bags.recorder_node import RECORDER_PARAMETERS
        if RECORDER_EXECUTABLE not in executables:
            msg = f"fleet {path}: a 'recorder' section but no {RECORDER_EXECUTABLE} in 'scenario.executables'"
            raise ParameterError(msg)
        extra = unknown_parameters(flatten_parameters(sections["recorder"]), RECORDER_PARAMETERS)
        if extra:
            msg = f"fleet {path}: section 'recorder' has unknown parameters {extra}"
            raise ParameterError(msg)
    fleet = Fleet(path=path, name=name, members=tuple(members), executables=executables, sections=sections,
                  description=str(meta.get("description", "")), text=text)
    _check_one_clock(fleet)
    _check_remaps(fleet)
    return fleet


def _plant_timing(member: Member) -> tuple[float, float]:
    scenario = member.scenario
    plant = scenario.resolved(scenario.spec.role("plant").section)
    return float(plant["control_period"]), float(plant["duration"])


def _check_one_clock(fleet: Fleet) -> None:
    """ParameterError unless every member's plant has the first one's control period and duration."""
    first = _plant_timing(fleet.members[0])
    for member in fleet.members[1:]:
        if _plant_timing(member) != first:
            msg = (f"fleet {fleet.path}: member '{member.namespace}' steps {_plant_timing(member)} "
                   f"(control_period, duration) where '{fleet.members[0].namespace}' steps {first}: one clock "
                   f"needs the same for every plant")
            raise ParameterError(msg)


def _check_remaps(fleet: Fleet) -> None:
    """ParameterError for a remap rule no node of its member uses."""
    from marine_tools.components import channels_of_scenario

    for member in fleet.members:
        used = {resolve_topic(member.namespace, t) for t in channels_of_scenario(member.scenario)}
        for source, _ in member.remaps:
            if resolve_topic(member.namespace, source) not in used:
                msg = (f"fleet {fleet.path}: member '{member.namespace}': remap of '{source}', which none of "
                       f"its nodes reads or writes")
                raise ParameterError(msg)



def fleet_of_bag(reader: Any) -> Fleet | None:
    """The fleet a recorder bag stores (``custom_data['marine.scenario']``), or None for a single vehicle's bag."""
    text = reader.custom_data.get("marine.scenario", "")
    try:
        tree = load_untrusted_yaml(text, f"{reader.path}: stored scenario") if text.strip() else None
    except ParameterError:
        return None
    meta = tree.get("scenario", {}) if isinstance(tree, dict) else {}
    if not isinstance(meta, dict) or "vehicles" not in (meta.get("ros__parameters") or {}):
        return None
    try:
        return fleet_from_text(text, path=Path(reader.path) / "fleet.yaml")
    except ParameterError as exc:
        msg = f"{reader.path}: stored fleet: {exc}"
        raise ParameterError(msg) from None
