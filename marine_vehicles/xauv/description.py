"""XAUV description (seed 002): the validated, frozen parameter table of ``xauv.yaml`` beside this file.

The fin effectiveness matrix (seed 002 eq. (10)) is derived here from the fin geometry, so the
plant and the allocator share it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from marine_msgs_py.descriptions import finite_entry, positive_entry, read_description_table, required_entry
from marine_msgs_py.errors import ParameterError

__all__ = ["FinGeometry", "XAUVDescription", "load_xauv_description", "xauv_description_from_mapping"]

_HYDRO_KEYS = (
    "X_udot", "Y_vdot", "Z_wdot", "M_qdot", "N_rdot",
    "X_uabsu", "X_wq", "X_qq", "X_vr", "X_rr",
    "Y_vabsv", "Y_rabsr", "Y_ur", "Y_uv",
    "Z_wabsw", "Z_qabsq", "Z_uq", "Z_uw",
    "M_wabsw", "M_qabsq", "M_uq", "M_uw",
    "N_vabsv", "N_rabsr", "N_ur", "N_uv",
)


@dataclass(frozen=True)
class FinGeometry:
    """Four X-rudder fins: names, roll angles, lift coefficient and limits (README.md, "Fins")."""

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
    mass = positive_entry(required_entry(table, "mass", ""), "mass")
    iyy = positive_entry(required_entry(table, "inertia_yy", ""), "inertia_yy")
    izz = positive_entry(required_entry(table, "inertia_zz", ""), "inertia_zz")
    hydro_in = required_entry(table, "hydrodynamics", "")
    hydro = {k: finite_entry(required_entry(hydro_in, k, "hydrodynamics."), f"hydrodynamics.{k}") for k in _HYDRO_KEYS}
    unknown = sorted(set(hydro_in) - set(_HYDRO_KEYS))
    if unknown:
        msg = f"vehicle description: unknown hydrodynamic coefficients {unknown}"
        raise ParameterError(msg)
    fins_in = required_entry(table, "fins", "")
    names = tuple(str(n) for n in required_entry(fins_in, "names", "fins."))
    angles = tuple(math.radians(finite_entry(a, "fins.roll_angles_deg"))
                   for a in required_entry(fins_in, "roll_angles_deg", "fins."))
    if len(names) != 4 or len(angles) != 4 or len(set(names)) != 4:
        msg = f"vehicle description: 'fins' needs 4 distinct names and 4 roll angles, got {names} and {len(angles)}"
        raise ParameterError(msg)
    fins = FinGeometry(
        names=names,
        roll_angles=angles,
        x_position=finite_entry(required_entry(fins_in, "x_position", "fins."), "fins.x_position"),
        lift_coefficient=positive_entry(required_entry(fins_in, "lift_coefficient", "fins."), "fins.lift_coefficient"),
        max_angle=math.radians(positive_entry(required_entry(fins_in, "max_angle_deg", "fins."), "fins.max_angle_deg")),
        max_rate=math.radians(positive_entry(required_entry(fins_in, "max_rate_deg_s", "fins."),
                                             "fins.max_rate_deg_s")),
    )
    prop = required_entry(table, "propeller", "")
    description = XAUVDescription(
        mass=mass,
        inertia_yy=iyy,
        inertia_zz=izz,
        hydro=hydro,
        fins=fins,
        propeller_name=str(required_entry(prop, "name", "propeller.")),
        max_thrust=positive_entry(required_entry(prop, "max_thrust", "propeller."), "propeller.max_thrust"),
    )
    for name, inertia in zip("uvwqr", description.inertias):
        if inertia <= 0.0:
            msg = f"vehicle description: added-mass-inclusive inertia of {name} = {inertia} must be > 0"
            raise ParameterError(msg)
    return description


def load_xauv_description(path: str | Path | None = None) -> XAUVDescription:
    """Load the XAUV description: the shipped ``xauv.yaml`` unless ``path`` is given."""
    return xauv_description_from_mapping(read_description_table(path, __package__, "xauv.yaml"))
