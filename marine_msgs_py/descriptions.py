"""Vehicle description tables: reading a home's YAML file and checking its entries (no rclpy).

Each vehicle home (``marine_vehicles.<vehicle>``) ships its table as YAML beside its model and
builds its own frozen description dataclass from it with these helpers.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from importlib import resources
from pathlib import Path
from typing import Any

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.untrusted import load_untrusted_yaml, read_untrusted_text

__all__ = ["finite_entry", "positive_entry", "read_description_table", "required_entry"]


def required_entry(table: Mapping[str, Any], key: str, where: str) -> Any:
    """``table[key]``; ParameterError naming ``where + key`` when it is missing."""
    if key not in table:
        msg = f"vehicle description: missing key '{where}{key}'"
        raise ParameterError(msg)
    return table[key]


def finite_entry(value: Any, name: str) -> float:
    """A finite number of a description table; ParameterError naming the entry otherwise."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        msg = f"vehicle description: '{name}' = {value!r} is not a number"
        raise ParameterError(msg) from None
    if not math.isfinite(number):
        msg = f"vehicle description: '{name}' = {value!r} must be finite"
        raise ParameterError(msg)
    return number


def positive_entry(value: Any, name: str) -> float:
    """A finite number > 0 of a description table; ParameterError naming the entry otherwise."""
    number = finite_entry(value, name)
    if number <= 0.0:
        msg = f"vehicle description: '{name}' = {number} must be > 0"
        raise ParameterError(msg)
    return number


def read_description_table(path: str | Path | None, package: str | None, shipped: str) -> Mapping[str, Any]:
    """Parsed YAML of a vehicle description: ``shipped`` of the vehicle home ``package`` unless ``path`` is given."""
    if path is None or str(path) == "":
        if package is None:
            msg = f"vehicle description: no package to find the shipped '{shipped}' in"
            raise ParameterError(msg)
        text = resources.files(package).joinpath(shipped).read_text()
    else:
        text = read_untrusted_text(path, "vehicle description")
    table = load_untrusted_yaml(text, f"vehicle description '{path or shipped}'")
    if not isinstance(table, dict):
        msg = f"vehicle description '{path or shipped}' is not a mapping"
        raise ParameterError(msg)
    return table
