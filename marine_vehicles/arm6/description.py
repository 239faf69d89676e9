"""The arm's parameter table (``arm6.yaml``, README.md "Model"), validated into a frozen dataclass.

Every number of the arm lives in that one file: the DH table, the link cylinders, the fluid, the
friction and disturbance coefficients, the torque limits and the nominal-model scale.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.untrusted import load_untrusted_yaml, read_untrusted_text

__all__ = ["ARM6_JOINTS", "Arm6Description", "load_arm6_description"]


#: Joint names (joint-space angles and efforts are named joint1 .. joint6).
ARM6_JOINTS: tuple[str, ...] = tuple(f"joint{i}" for i in range(1, 7))

Vector6 = tuple[float, float, float, float, float, float]
_AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def _number(value: Any, name: str, *, positive: bool = False, non_negative: bool = False) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        msg = f"arm description: '{name}' = {value!r} is not a number"
        raise ParameterError(msg) from None
    if not math.isfinite(x):
        msg = f"arm description: '{name}' = {value!r} must be finite"
        raise ParameterError(msg)
    if positive and x <= 0.0:
        msg = f"arm description: '{name}' = {x} breaks the rule {name} > 0"
        raise ParameterError(msg)
    if non_negative and x < 0.0:
        msg = f"arm description: '{name}' = {x} breaks the rule {name} >= 0"
        raise ParameterError(msg)
    return x


def _six(table: Mapping[str, Any], key: str, where: str, **rules: bool) -> Vector6:
    name = f"{where}{key}"
    if key not in table:
        msg = f"arm description: missing key '{name}'"
        raise ParameterError(msg)
    values = table[key]
    if not isinstance(values, (list, tuple)) or len(values) != 6:
        msg = f"arm description: '{name}' must be a list of 6 numbers, got {values!r}"
        raise ParameterError(msg)
    return tuple(_number(v, f"{name}[{i}]", **rules) for i, v in enumerate(values))  # type: ignore[return-value]


def _section(table: Mapping[str, Any], key: str) -> Mapping[str, Any]:
    value = table.get(key)
    if not isinstance(value, Mapping):
        msg = f"arm description: missing section '{key}'"
        raise ParameterError(msg)
    return value


@dataclass(frozen=True)
class Arm6Description:
    """The seed 000 arm as README.md defines it: DH table, cylinders, fluid, friction, disturbance, limits."""

    name: str
    joints: tuple[str, ...]
    dh_a: Vector6
    dh_alpha: Vector6
    dh_d: Vector6
    radius: Vector6
    length: Vector6
    axis: tuple[tuple[float, float, float], ...]      # unit axis of each cylinder in its joint frame
    centre: tuple[tuple[float, float, float], ...]    # cylinder centre in its joint frame (m)
    tool_offset: tuple[float, float, float]
    arm_density: float
    water_density: float
    gravity: float
    drag_coefficient: float
    added_mass_coefficient: float
    gauss_points: int
    armature: Vector6
    torque_limit: Vector6
    joint_limit: float
    coulomb: Vector6
    static_ratio: float
    viscous: Vector6
    stribeck_velocity: float
    tanh_velocity: float
    disturbance_amplitude: Vector6
    disturbance_phase_step: float
    disturbance_harmonic_ratio: float
    disturbance_harmonic_frequency: float
    nominal_scale: float

    @property
    def volumes(self) -> tuple[float, ...]:
        """Cylinder volumes pi r^2 L (m^3)."""
        return tuple(math.pi * r * r * length for r, length in zip(self.radius, self.length))

    @property
    def masses(self) -> tuple[float, ...]:
        """Link masses rho_a V (kg)."""
        return tuple(self.arm_density * v for v in self.volumes)

    @property
    def reduced_gravity(self) -> float:
        """g (1 - rho_w / rho_a): buoyancy folded into gravity (seed 000 eq. (11))."""
        return self.gravity * (1.0 - self.water_density / self.arm_density)


def _vectors(values: Any, name: str) -> tuple[tuple[float, float, float], ...]:
    if not isinstance(values, (list, tuple)) or len(values) != 6:
        msg = f"arm description: '{name}' must list 6 points"
        raise ParameterError(msg)
    out: list[tuple[float, float, float]] = []
    for i, v in enumerate(values):
        if not isinstance(v, (list, tuple)) or len(v) != 3:
            msg = f"arm description: '{name}[{i}]' must be 3 numbers"
            raise ParameterError(msg)
        x, y, z = (_number(c, f"{name}[{i}]") for c in v)
        out.append((x, y, z))
    return tuple(out)


def description_from_mapping(table: Mapping[str, Any]) -> Arm6Description:
    """Validate a parsed ``arm6.yaml`` table."""
    dh, links = _section(table, "dh"), _section(table, "links")
    friction, disturbance = _section(table, "friction"), _section(table, "disturbance")
    joints = tuple(str(j) for j in table.get("joints", ARM6_JOINTS))
    if len(joints) != 6 or len(set(joints)) != 6:
        msg = f"arm description: 'joints' must be 6 distinct names, got {joints}"
        raise ParameterError(msg)
    axes = links.get("axis")
    if not isinstance(axes, (list, tuple)) or len(axes) != 6 or any(a not in _AXES for a in axes):
        msg = f"arm description: 'links.axis' must be 6 of x, y, z, got {axes!r}"
        raise ParameterError(msg)
    tool = table.get("tool_offset")
    if not isinstance(tool, (list, tuple)) or len(tool) != 3:
        msg = f"arm description: 'tool_offset' must be 3 numbers, got {tool!r}"
        raise ParameterError(msg)
    points = int(_number(table.get("gauss_points"), "gauss_points", positive=True))
    scale = _number(table.get("nominal_scale"), "nominal_scale", positive=True)
    rho_a = _number(table.get("arm_density"), "arm_density", positive=True)
    rho_w = _number(table.get("water_density"), "water_density", non_negative=True)
    if rho_w >= rho_a:
        msg = f"arm description: water_density {rho_w} must be < arm_density {rho_a} (weight > buoyancy, seed 000)"
        raise ParameterError(msg)
    return Arm6Description(
        name=str(table.get("name", "arm6")),
        joints=joints,
        dh_a=_six(dh, "a", "dh."), dh_alpha=_six(dh, "alpha", "dh."), dh_d=_six(dh, "d", "dh."),
        radius=_six(links, "radius", "links.", positive=True),
        length=_six(links, "length", "links.", positive=True),
        axis=tuple(_AXES[a] for a in axes),
        centre=_vectors(links.get("centre"), "links.centre"),
        tool_offset=tuple(_number(x, "tool_offset") for x in tool),  # type: ignore[arg-type]
        arm_density=rho_a,
        water_density=rho_w,
        gravity=_number(table.get("gravity"), "gravity", positive=True),
        drag_coefficient=_number(table.get("drag_coefficient"), "drag_coefficient", non_negative=True),
        added_mass_coefficient=_number(table.get("added_mass_coefficient"), "added_mass_coefficient",
                                       non_negative=True),
        gauss_points=points,
        armature=_six(table, "armature", "", non_negative=True),
        torque_limit=_six(table, "torque_limit", "", positive=True),
        joint_limit=_number(table.get("joint_limit"), "joint_limit", positive=True),
        coulomb=_six(friction, "coulomb", "friction.", non_negative=True),
        static_ratio=_number(friction.get("static_ratio"), "friction.static_ratio", non_negative=True),
        viscous=_six(friction, "viscous", "friction.", non_negative=True),
        stribeck_velocity=_number(friction.get("stribeck_velocity"), "friction.stribeck_velocity", positive=True),
        tanh_velocity=_number(friction.get("tanh_velocity"), "friction.tanh_velocity", positive=True),
        disturbance_amplitude=_six(disturbance, "amplitude", "disturbance."),
        disturbance_phase_step=_number(disturbance.get("phase_step"), "disturbance.phase_step"),
        disturbance_harmonic_ratio=_number(disturbance.get("harmonic_ratio"), "disturbance.harmonic_ratio"),
        disturbance_harmonic_frequency=_number(disturbance.get("harmonic_frequency"),
                                               "disturbance.harmonic_frequency"),
        nominal_scale=scale,
    )


def load_arm6_description(path: str | Path | None = None) -> Arm6Description:
    """The shipped ``arm6.yaml`` (``path`` None or empty) or another table of the same layout."""
    if path:
        text = read_untrusted_text(path, "arm description")
    else:
        text = resources.files("marine_vehicles.arm6").joinpath("arm6.yaml").read_text()
    table = load_untrusted_yaml(text, f"arm description {path or 'arm6.yaml'}")
    if not isinstance(table, Mapping):
        msg = f"arm description {path or 'arm6.yaml'} is not a mapping"
        raise ParameterError(msg)
    return description_from_mapping(table)
