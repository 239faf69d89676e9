"""The UVMS description (seed 003 Table 1; README.md, "Parameters and their sources"): geometry, masses,
thrusters, limits, and the one permutation between the model's coordinate order and the paper's.

Model order (Pinocchio's q): [x, y, theta0, theta1, theta2]; paper order (eq. (14), Tables 2-5,
set points): [theta0, theta1, theta2, x, y].  Gains, set points and reports use the paper order;
every conversion goes through :func:`paper_from_model` / :func:`model_from_paper`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from marine_msgs_py.descriptions import finite_entry, read_description_table
from marine_msgs_py.errors import ParameterError

__all__ = [
    "COORDINATE_NAMES",
    "MODEL_FROM_PAPER",
    "PAPER_COORDINATE_NAMES",
    "PAPER_FROM_MODEL",
    "BoxBody",
    "UVMSDescription",
    "load_uvms_description",
    "model_from_paper",
    "paper_from_model",
    "uvms_description_from_mapping",
]

#: Names of the model-order coordinates (Pinocchio q / v).
COORDINATE_NAMES = ("x", "y", "theta0", "theta1", "theta2")
#: paper[i] = model[PAPER_FROM_MODEL[i]]: the paper's [theta0, theta1, theta2, x, y].
PAPER_FROM_MODEL = (2, 3, 4, 0, 1)
#: model[i] = paper[MODEL_FROM_PAPER[i]].
MODEL_FROM_PAPER = (3, 4, 0, 1, 2)
PAPER_COORDINATE_NAMES = tuple(COORDINATE_NAMES[i] for i in PAPER_FROM_MODEL)


def paper_from_model(values: Sequence[float] | np.ndarray) -> np.ndarray:
    """Model-order vector (or rows ``[..., 5]``) -> paper order."""
    return np.asarray(values, dtype=float)[..., list(PAPER_FROM_MODEL)]


def model_from_paper(values: Sequence[float] | np.ndarray) -> np.ndarray:
    """Paper-order vector (or rows ``[..., 5]``) -> model order."""
    return np.asarray(values, dtype=float)[..., list(MODEL_FROM_PAPER)]


@dataclass(frozen=True)
class BoxBody:
    """A uniform box: mass, extents along its body x / y axes and out of the plane, centre on x."""

    name: str
    mass: float
    lx: float
    ly: float
    lz: float
    com_x: float  # centre of the box along the body x axis (0 for the base, a_i for a link)

    @property
    def volume(self) -> float:
        """lx ly lz (m^3)."""
        return self.lx * self.ly * self.lz

    @property
    def izz(self) -> float:
        """Uniform-box inertia about the out-of-plane axis through the centre (kg m^2)."""
        return self.mass * (self.lx**2 + self.ly**2) / 12.0


@dataclass(frozen=True)
class UVMSDescription:
    """Table 1 plus our choices (Cd, strips, thrusters, limits), validated."""

    gravity: float
    water_density: float
    drag_coefficient: float
    strips_per_face: int
    base: BoxBody
    links: tuple[BoxBody, BoxBody]
    link_lengths: tuple[float, float]
    joint1_offset: float
    joint_names: tuple[str, str]
    joint_ranges: tuple[float, float]   # |theta_i| limit of each joint (rad; ours, README.md "Pass criteria")
    thruster_names: tuple[str, str, str]
    thruster_lever: float
    max_thrust: float
    max_joint_torque: float

    @property
    def bodies(self) -> tuple[BoxBody, BoxBody, BoxBody]:
        """(base, link 1, link 2)."""
        return (self.base, *self.links)

    @property
    def total_mass(self) -> float:
        """m0 + m1 + m2 (31.52 kg)."""
        return sum(b.mass for b in self.bodies)

    @property
    def displaced_mass(self) -> float:
        """rho times the Table 1 volumes (70.44 kg)."""
        return self.water_density * sum(b.volume for b in self.bodies)

    @property
    def neutral_ballast(self) -> float:
        """Ballast at the base centre that makes the whole system neutrally buoyant (kg)."""
        return self.displaced_mass - self.total_mass

    @property
    def actuator_names(self) -> tuple[str, ...]:
        """Names on ``actuators/command``: thruster1..3, joint1, joint2."""
        return (*self.thruster_names, *self.joint_names)

    @property
    def actuator_limits(self) -> np.ndarray:
        """|effort| limits in actuator order (N, N, N, N m, N m)."""
        return np.array([self.max_thrust] * 3 + [self.max_joint_torque] * 2)

    def thruster_matrix(self) -> np.ndarray:
        """B: thrusts (T1, T2, T3) -> base-frame (F_xb, F_yb, M0) (README.md, "Inputs and limits").

        T1 at y_b = +R and T2 at y_b = -R push along x_b (moments -R T1 and +R T2); T3 pushes
        along y_b through the centre.
        """
        r = self.thruster_lever
        return np.array([[1.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-r, r, 0.0]])

    def actuation_matrix(self, theta0: float) -> np.ndarray:
        """A(theta0): actuator efforts (T1, T2, T3, tau1, tau2) -> generalized force (model order).

        The base force is B T in the base frame, turned into the world frame by R(theta0); the
        joint torques act on their own (relative) coordinates.  The allocator inverts it:
        thrusts = B^-1 R(theta0)^T tau_base.
        """
        c, s = math.cos(theta0), math.sin(theta0)
        a = np.zeros((5, 5))
        a[0:2, 0:3] = np.array([[c, -s], [s, c]]) @ self.thruster_matrix()[0:2]
        a[2, 0:3] = self.thruster_matrix()[2]
        a[3, 3] = a[4, 4] = 1.0
        return a

    def generalized_force(self, theta0: float, efforts: Sequence[float] | np.ndarray) -> np.ndarray:
        """A(theta0) @ efforts, in plain floats (the plant's inner loop)."""
        t1, t2, t3, j1, j2 = (float(e) for e in efforts)
        c, s = math.cos(theta0), math.sin(theta0)
        fxb, fyb = t1 + t2, t3
        return np.array([c * fxb - s * fyb, s * fxb + c * fyb, self.thruster_lever * (t2 - t1), j1, j2])


def _positive(table: Mapping[str, Any], key: str, where: str = "") -> float:
    if key not in table:
        msg = f"vehicle description: missing key '{where}{key}'"
        raise ParameterError(msg)
    value = finite_entry(table[key], f"{where}{key}")
    if value <= 0.0:
        msg = f"vehicle description: '{where}{key}' = {value} must be > 0"
        raise ParameterError(msg)
    return value


def uvms_description_from_mapping(table: Mapping[str, Any]) -> UVMSDescription:
    """Validate a parsed description table (ParameterError naming the broken entry)."""
    base_in = table.get("base")
    links_in = table.get("links")
    thr = table.get("thrusters")
    if not isinstance(base_in, Mapping) or not isinstance(thr, Mapping):
        msg = "vehicle description: 'base' and 'thrusters' must be mappings"
        raise ParameterError(msg)
    if not isinstance(links_in, list) or len(links_in) != 2:
        msg = "vehicle description: 'links' must list exactly 2 links"
        raise ParameterError(msg)
    base = BoxBody(
        "base",
        _positive(base_in, "mass", "base."),
        _positive(base_in, "lx", "base."),
        _positive(base_in, "ly", "base."),
        _positive(base_in, "lz", "base."),
        0.0,
    )
    links = []
    for i, link in enumerate(links_in):
        where = f"links[{i}]."
        length = _positive(link, "length", where)
        com = _positive(link, "com", where)
        if com > length:
            msg = f"vehicle description: '{where}com' = {com} must be <= its length {length}"
            raise ParameterError(msg)
        # The box is centred on the link's centre of gravity (a_i = L_i / 2 in Table 1).
        links.append(
            BoxBody(
                str(link.get("name", f"joint{i + 1}")),
                _positive(link, "mass", where),
                length,
                _positive(link, "width", where),
                _positive(link, "height", where),
                com,
            )
        )
    names = tuple(str(n) for n in thr.get("names", ()))
    if len(names) != 3 or len(set(names)) != 3:
        msg = f"vehicle description: 'thrusters.names' must be 3 distinct names, got {names}"
        raise ParameterError(msg)
    strips = table.get("strips_per_face")
    if not isinstance(strips, int) or isinstance(strips, bool) or strips < 1:
        msg = f"vehicle description: 'strips_per_face' = {strips!r} must be an integer >= 1"
        raise ParameterError(msg)
    joint_names = (links[0].name, links[1].name)
    if len(set(joint_names)) != 2:
        msg = f"vehicle description: link names {joint_names} must differ"
        raise ParameterError(msg)
    drag = finite_entry(table.get("drag_coefficient"), "drag_coefficient")
    if drag < 0.0:
        msg = f"vehicle description: 'drag_coefficient' = {drag} must be >= 0"
        raise ParameterError(msg)
    offset = finite_entry(table.get("joint1_offset"), "joint1_offset")
    if not math.isfinite(offset) or offset < 0.0:
        msg = f"vehicle description: 'joint1_offset' = {offset} must be >= 0"
        raise ParameterError(msg)
    return UVMSDescription(
        gravity=_positive(table, "gravity"),
        water_density=_positive(table, "water_density"),
        drag_coefficient=drag,
        strips_per_face=strips,
        base=base,
        links=(links[0], links[1]),
        link_lengths=(links[0].lx, links[1].lx),
        joint1_offset=offset,
        joint_names=joint_names,
        joint_ranges=(_positive(links_in[0], "range", "links[0]."), _positive(links_in[1], "range", "links[1].")),
        thruster_names=names,
        thruster_lever=_positive(thr, "lever", "thrusters."),
        max_thrust=_positive(thr, "max_thrust", "thrusters."),
        max_joint_torque=_positive(table, "max_joint_torque"),
    )


def load_uvms_description(path: str | Path | None = None) -> UVMSDescription:
    """The shipped ``uvms.yaml`` unless ``path`` is given."""
    return uvms_description_from_mapping(read_description_table(path, "marine_vehicles.uvms", "uvms.yaml"))
