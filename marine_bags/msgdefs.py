"""Message definitions, type hashes and Python classes of installed ROS 2 message types.

The PyPI ROS packages install the interface files where a colcon install would:
``<prefix>/share/<pkg>/msg/<Name>.msg`` (with ``.idl`` and the ``.json`` type description that
carries the RIHS01 hash) under the virtual environment's prefix, and the Python classes under
``site-packages/<pkg>/msg``.  ``AMENT_PREFIX_PATH`` is usually unset in such a venv, so
:func:`share_directories` searches ``AMENT_PREFIX_PATH``, ``sys.prefix`` and the prefix that
holds the package's Python module.

:func:`message_definition` builds the ``ros2msg`` text exactly as rosbag2's
``LocalMessageDefinitionSource`` does (Jazzy): the root ``.msg`` text, then every dependency
depth first in sorted order, each after ``"\\n" + "=" * 80 + "\\nMSG: <name as written>\\n"``.
"""

from __future__ import annotations

import importlib
import importlib.util
import json
import os
import re
import sys
from functools import cache
from pathlib import Path
from typing import Any

from marine_bags.errors import BagError

__all__ = ["import_message_type", "message_definition", "share_directories", "split_type_name", "type_hash"]

_PRIMITIVES = frozenset({
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
    "int32", "uint32", "int64", "uint64", "string", "wstring",
})
# same pattern as rosbag2_cpp (a field type at the start of a line, optional array suffix)
_FIELD_TYPE = re.compile(r"(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+")
_DELIMITER = "=" * 80 + "\n"


def split_type_name(type_name: str) -> tuple[str, str, str]:
    """``pkg/msg/Name`` or ``pkg/Name`` -> ``(pkg, "msg", Name)``; raise BagError otherwise."""
    parts = type_name.split("/")
    if len(parts) == 2:
        return parts[0], "msg", parts[1]
    if len(parts) == 3 and all(parts):
        return parts[0], parts[1], parts[2]
    msg = f"message type {type_name!r} is not of the form pkg/msg/Name"
    raise BagError(msg)


def share_directories(package: str) -> list[Path]:
    """Every existing ``share/<package>`` directory, in search order."""
    prefixes: list[Path] = [Path(p) for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    prefixes.append(Path(sys.prefix))
    try:
        spec = importlib.util.find_spec(package)
    except (ImportError, ValueError):
        spec = None
    if spec is not None:
        for location in spec.submodule_search_locations or ():
            # <prefix>/lib/pythonX.Y/site-packages/<package>
            prefixes.append(Path(location).resolve().parents[3])
    found: list[Path] = []
    for prefix in prefixes:
        share = prefix / "share" / package
        if share.is_dir() and share not in found:
            found.append(share)
    return found


def _interface_file(type_name: str, suffix: str) -> Path:
    package, namespace, name = split_type_name(type_name)
    for share in share_directories(package):
        path = share / namespace / f"{name}{suffix}"
        if path.is_file():
            return path
    msg = (f"unknown message type {type_name!r}: no {namespace}/{name}{suffix} under share/{package} "
           f"(searched AMENT_PREFIX_PATH, {sys.prefix} and the package's Python prefix)")
    raise BagError(msg)


def _dependencies(text: str, package: str) -> list[str]:
    deps: set[str] = set()
    for match in _FIELD_TYPE.finditer(text):
        field_type = match.group(1)
        if field_type in _PRIMITIVES:
            continue
        deps.add(field_type if "/" in field_type else f"{package}/{field_type}")
    return sorted(deps)


@cache
def message_definition(type_name: str) -> str:
    """The complete ``ros2msg`` definition of ``type_name`` as ``ros2 bag record`` stores it."""
    seen: set[tuple[str, str, str]] = set()

    def expand(name: str, depth: int) -> str:
        if depth <= 0:
            msg = f"message definition of {type_name!r} nests too deeply"
            raise BagError(msg)
        text = _interface_file(name, ".msg").read_text(encoding="utf-8")
        result = text
        for dep in _dependencies(text, split_type_name(name)[0]):
            key = split_type_name(dep)
            if key not in seen:
                seen.add(key)
                result += "\n" + _DELIMITER + f"MSG: {dep}\n" + expand(dep, depth - 1)
        return result

    return expand(type_name, 50)


@cache
def type_hash(type_name: str) -> str:
    """RIHS01 type hash of ``type_name`` from its installed ``.json`` type description ("" if absent)."""
    try:
        path = _interface_file(type_name, ".json")
    except BagError:
        return ""
    data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    full = "/".join(split_type_name(type_name))
    for entry in data.get("type_hashes", ()):
        if entry.get("type_name") == full:
            return str(entry.get("hash_string", ""))
    return ""


@cache
def import_message_type(type_name: str) -> Any:
    """The rclpy message class of ``type_name`` (``nav_msgs/msg/Odometry`` -> ``nav_msgs.msg.Odometry``)."""
    package, namespace, name = split_type_name(type_name)
    try:
        module = importlib.import_module(f"{package}.{namespace}")
        return getattr(module, name)
    except (ImportError, AttributeError):
        msg = f"unknown message type {type_name!r}: no Python class {package}.{namespace}.{name} is installed"
        raise BagError(msg) from None
