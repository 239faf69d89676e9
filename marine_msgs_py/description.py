"""Vehicle descriptions: one validated, frozen parameter table per vehicle.

The XAUV table is read from ``vehicles/xauv.yaml``.  The fin effectiveness matrix (seed 002
eq. (10)) is derived here from the fin geometry, so the plant and the allocator share it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

import yaml

from marine_msgs_py.errors import ParameterError

__all__ = ["FinGeometry", "XAUVDescription", "load_xauv_description", "finite_entry", "read_description_table"]

_HYDRO_KEYS = (
    "X_udot", "Y_vdot", "Z_wdot", "M_qdot", "N_rdot",
    "X_uabsu", "X_wq", "X_qq", "X_vr", "X_rr",
    "Y_vabsv", "Y_rabsr", "Y_ur", "Y_uv",
    "Z_wabsw", "Z_qabsq", "Z_uq", "Z_uw",
    "M_wabsw", "M_qabsq", "M_uq", "M_uw",
    "N_vabsv", "N_rabsr", "N_ur", "N_uv",
)


def _require(table: Mapping[str, Any], key: str, where: str) -> Any:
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


def _positive(value: Any, name: str) -> float:
    number = finite_entry(value, name)
    if number <= 0.0:
        msg = f"vehicle description: '{name}' = {number} must be > 0"
        raise ParameterError(msg)
    return number


@dataclass(frozen=True)
class FinGeometry:
    """Four X-rudder fins: names, roll angles, lift coefficient and limits (SPEC 8.1)."""

    names: tuple[str, ...]
    roll_angles: tuple[float, ...]   # rad
    x_position: float                # m
    lift_coefficient: float          # N / ((m/s)^2 rad)
    max_angle: float                 # rad
    max_rate: float                  # rad/s

    def effectiveness_per_u2(self) -> tuple[tuple[float, ...], ...]:
        """Rows (tau_v, tau_w, tau_q, tau_r) per unit u^2 and unit fin angle (eq. (10)).

        Fin i's lift c u^2 delta_i acts along (0, -sin phi_i, cos phi_i) at x = x_fin, so
        tau_v = -c sin phi, tau_w = c cos phi, tau_q = -x_fin tau_w, tau_r = x_fin tau_v.
        """
        c = self.lift_coefficient
        row_v = tuple(-c * math.sin(phi) for phi in self.roll_angles)
        row_w = tuple(c * math.cos(phi) for phi in self.roll_angles)
        row_q = tuple(-self.x_position * f for f in row_w)
        row_r = tuple(self.x_position * f for f in row_v)
        return (row_v, row_w, row_q, row_r)


@dataclass(frozen=True)
class XAUVDescription:
    """Mass, inertias, hydrodynamic coefficients and actuators of the XAUV (seed 002 Table 2)."""

    mass: float
    inertia_yy: float
    inertia_zz: float
    hydro: Mapping[str, float]
    fins: FinGeometry
    propeller_name: str
    max_thrust: float

    @property
    def inertia_u(self) -> float:
        """m - X_udot (31.41 kg)."""
        return self.mass - self.hydro["X_udot"]

    @property
    def inertia_v(self) -> float:
        """m - Y_vdot (65.98 kg)."""
        return self.mass - self.hydro["Y_vdot"]

    @property
    def inertia_w(self) -> float:
        """m - Z_wdot (65.98 kg)."""
        return self.mass - self.hydro["Z_wdot"]

    @property
    def inertia_q(self) -> float:
        """I_yy - M_qdot (8.33 kg m^2)."""
        return self.inertia_yy - self.hydro["M_qdot"]

    @property
    def inertia_r(self) -> float:
        """I_zz - N_rdot (8.33 kg m^2)."""
        return self.inertia_zz - self.hydro["N_rdot"]

    @property
    def inertias(self) -> tuple[float, float, float, float, float]:
        """Added-mass-inclusive inertias of (u, v, w, q, r)."""
        return (self.inertia_u, self.inertia_v, self.inertia_w, self.inertia_q, self.inertia_r)

    @property
    def actuator_names(self) -> tuple[str, ...]:
        """Joint names of ``actuators/command``: the fins, then the propeller."""
        return (*self.fins.names, self.propeller_name)


def xauv_description_from_mapping(table: Mapping[str, Any]) -> XAUVDescription:
    """Validate a parsed description table and build the frozen description."""
    mass = _positive(_require(table, "mass", ""), "mass")
    iyy = _positive(_require(table, "inertia_yy", ""), "inertia_yy")
    izz = _positive(_require(table, "inertia_zz", ""), "inertia_zz")
    hydro_in = _require(table, "hydrodynamics", "")
    hydro = {k: finite_entry(_require(hydro_in, k, "hydrodynamics."), f"hydrodynamics.{k}") for k in _HYDRO_KEYS}
    unknown = sorted(set(hydro_in) - set(_HYDRO_KEYS))
    if unknown:
        msg = f"vehicle description: unknown hydrodynamic coefficients {unknown}"
        raise ParameterError(msg)
    fins_in = _require(table, "fins", "")
    names = tuple(str(n) for n in _require(fins_in, "names", "fins."))
    angles = tuple(math.radians(finite_entry(a, "fins.roll_angles_deg")) for a in _require(fins_in, "roll_angles_deg", "fins."))
    if len(names) != 4 or len(angles) != 4 or len(set(names)) != 4:
        msg = f"vehicle description: 'fins' needs 4 distinct names and 4 roll angles, got {names} and {len(angles)}"
        raise ParameterError(msg)
    fins = FinGeometry(
        names=names,
        roll_angles=angles,
        x_position=finite_entry(_require(fins_in, "x_position", "fins."), "fins.x_position"),
        lift_coefficient=_positive(_require(fins_in, "lift_coefficient", "fins."), "fins.lift_coefficient"),
        max_angle=math.radians(_positive(_require(fins_in, "max_angle_deg", "fins."), "fins.max_angle_deg")),
        max_rate=math.radians(_positive(_require(fins_in, "max_rate_deg_s", "fins."), "fins.max_rate_deg_s")),
    )
    prop = _require(table, "propeller", "")
    description = XAUVDescription(
        mass=mass,
        inertia_yy=iyy,
        inertia_zz=izz,
        hydro=hydro,
        fins=fins,
        propeller_name=str(_require(prop, "name", "propeller.")),
        max_thrust=_positive(_require(prop, "max_thrust", "propeller."), "propeller.max_thrust"),
    )
    for name, inertia in zip("uvwqr", description.inertias):
        if inertia <= 0.0:
            msg = f"vehicle description: added-mass-inclusive inertia of {name} = {inertia} must be > 0"
            raise ParameterError(msg)
    return description


def read_description_table(path: str | Path | None, shipped: str) -> Mapping[str, Any]:
    """Parsed YAML of a vehicle description: the shipped ``vehicles/<shipped>`` unless ``path`` is given."""
    if path is None or str(path) == "":
        text = resources.files("marine_msgs_py.vehicles").joinpath(shipped).read_text()
    else:
        try:
            text = Path(path).read_text()
        except OSError as exc:
            msg = f"vehicle description: cannot read '{path}': {exc}"
            raise ParameterError(msg) from None
    table = yaml.safe_load(text)
    if not isinstance(table, dict):
        msg = f"vehicle description '{path or shipped}' is not a mapping"
        raise ParameterError(msg)
    return table


def load_xauv_description(path: str | Path | None = None) -> XAUVDescription:
    """Load the XAUV description: the shipped ``vehicles/xauv.yaml`` unless ``path`` is given."""
    return xauv_description_from_mapping(read_description_table(path, "xauv.yaml"))
