"""The description file of a 6-DOF Fossen vehicle, schema version 1 (README.md, "Description file").

:func:`load_description` reads a YAML file given by path, or by a bare name from this folder's
``vehicles/<name>.yaml``; :func:`description_from_mapping` validates a parsed mapping.  Both give a
:class:`FossenDescription`, a frozen dataclass of plain floats and tuples, in SI units, body FRD, from the
body origin CO (a ``frame: flu`` file is converted on load).  Every refusal is a ParameterError naming the
key and the rule: an unknown or missing key, a non-finite number, M = M_RB + M_A not symmetric positive
definite, D_l not positive semi-definite, inertia triangle inequalities, min_thrust <= 0 < max_thrust,
thrusters that do not span the controlled degrees of freedom, not exactly one of displaced_volume /
buoyancy.  The load checks use numpy (eigenvalues); nothing of the per-step path does.  No rclpy here.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.untrusted import load_untrusted_yaml, read_untrusted_text
from marine_vehicles.fossen6.thrusters import Thruster, configuration_matrix, matrix_rank

__all__ = [
    "DOF_NAMES", "SCHEMA_VERSION", "FossenDescription", "Matrix6", "Vector3", "description_from_mapping",
    "load_description", "point_mass_matrix", "rigid_body_matrix", "shipped_vehicles", "skew",
]

SCHEMA_VERSION = 1
#: The degrees of freedom in the order of eta = (x, y, z, phi, theta, psi) and of the wrench (X, Y, Z, K, M, N).
DOF_NAMES = ("x", "y", "z", "phi", "theta", "psi")

Vector3 = tuple[float, float, float]
Matrix3 = tuple[Vector3, Vector3, Vector3]
Matrix6 = tuple[tuple[float, ...], ...]

#: FLU -> FRD: a rotation by pi about x; linear and angular components alike change sign on y and z.
_FLU_SIGNS = (1.0, -1.0, -1.0, 1.0, -1.0, -1.0)
_NAME = re.compile(r"^[A-Za-z0-9_]+$")
_TOP_KEYS = ("schema_version", "name", "frame", "environment", "rigid_body", "hydrostatics", "hydrodynamics",
             "thrusters", "controlled_dofs", "current", "sources")
_THRUSTER_KEYS = ("name", "position", "direction", "max_thrust", "min_thrust", "time_constant", "thrust_curve")
_DEFAULT_GRAVITY = 9.81
_DEFAULT_WATER_DENSITY = 1025.0
_SYMMETRY_TOLERANCE = 1e-9   # relative to the largest entry


@dataclass(frozen=True)
class FossenDescription:
    """A validated 6-DOF vehicle (SI units, rad; body FRD, vectors from the body origin CO).

    ``inertia`` is the 3x3 inertia about the centre of gravity; ``added_mass`` M_A and ``linear_damping``
    D_l are 6x6 (rows), ``quadratic_damping`` the diagonal of D_q (>= 0); ``buoyancy`` B = rho g0 V (N);
    ``sources`` pairs (key, provenance) as the file gives them."""

    name: str
    source: str
    gravity: float
    water_density: float
    mass: float
    inertia: Matrix3
    center_of_gravity: Vector3
    buoyancy: float
    displaced_volume: float
    center_of_buoyancy: Vector3
    added_mass: Matrix6
    linear_damping: Matrix6
    quadratic_damping: tuple[float, ...]
    thrusters: tuple[Thruster, ...]
    controlled_dofs: tuple[str, ...] = DOF_NAMES
    current_velocity_ned: Vector3 = (0.0, 0.0, 0.0)
    sources: tuple[tuple[str, str], ...] = ()

    @property
    def weight(self) -> float:
        """W = m g0 (N)."""
        return self.mass * self.gravity

    @property
    def rigid_body_matrix(self) -> Matrix6:
        """M_RB of :func:`rigid_body_matrix`."""
        return rigid_body_matrix(self.mass, self.inertia, self.center_of_gravity)

    @property
    def mass_matrix(self) -> Matrix6:
        """M = M_RB + M_A."""
        rb = self.rigid_body_matrix
        return tuple(tuple(a + b for a, b in zip(r1, r2)) for r1, r2 in zip(rb, self.added_mass))

    @property
    def thrust_configuration(self) -> Matrix6:
        """T (6 rows, one column per thruster) of :func:`~marine_vehicles.fossen6.thrusters.configuration_matrix`."""
        return configuration_matrix(self.thrusters)

    def source_of(self, key: str) -> str:
        """The provenance the file gives for ``key`` ('' if none)."""
        return dict(self.sources).get(key, "")


def skew(a: Sequence[float]) -> Matrix3:
    """S(a), with S(a) b = a x b ([F] section 2.1)."""
    return ((0.0, -a[2], a[1]), (a[2], 0.0, -a[0]), (-a[1], a[0], 0.0))


def rigid_body_matrix(mass: float, inertia_cg: Sequence[Sequence[float]], r_g: Sequence[float]) -> Matrix6:
    """M_RB = [[m I, -m S(r_g)], [m S(r_g), I_g - m S(r_g)^2]] about CO ([F] section 3.3), I_g about the CG."""
    s = skew(r_g)
    s2 = tuple(tuple(sum(s[i][k] * s[k][j] for k in range(3)) for j in range(3)) for i in range(3))
    rows: list[tuple[float, ...]] = []
    for i in range(3):
        rows.append(tuple([mass if i == j else 0.0 for j in range(3)] + [-mass * s[i][j] for j in range(3)]))
    for i in range(3):
        rows.append(tuple([mass * s[i][j] for j in range(3)]
                          + [float(inertia_cg[i][j]) - mass * s2[i][j] for j in range(3)]))
    return tuple(rows)


def point_mass_matrix(mass: float, position: Sequence[float]) -> Matrix6:
    """M_RB of a point mass at ``position`` (a payload): :func:`rigid_body_matrix` with no inertia of its own."""
    return rigid_body_matrix(mass, ((0.0, 0.0, 0.0),) * 3, position)


# --- reading -------------------------------------------------------------------------------------------


class _Reader:
    """Validation helpers that name the file and the key in every error."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, rule: str) -> ParameterError:
        return ParameterError(f"vehicle description '{self.source}': '{key}' {rule}")

    def section(self, table: Mapping[str, Any], key: str, allowed: Sequence[str], *,
                required: bool = True) -> Mapping[str, Any]:
        if key not in table:
            if required:
                raise self.fail(key, "is missing (a mapping is required)")
            return {}
        value = table[key]
        if not isinstance(value, Mapping):
            raise self.fail(key, f"= {value!r} must be a mapping")
        self.known(value, allowed, f"{key}.")
        return value

    def known(self, table: Mapping[str, Any], allowed: Sequence[str], prefix: str) -> None:
        unknown = sorted(str(k) for k in table if k not in allowed)
        if unknown:
            raise self.fail(f"{prefix}{unknown[0]}", f"is an unknown key (allowed: {', '.join(allowed)})")

    def number(self, value: Any, key: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(key, f"= {value!r} must be a number")
        number = float(value)
        if not math.isfinite(number):
            raise self.fail(key, f"= {value!r} must be finite")
        return number

    def required(self, table: Mapping[str, Any], key: str, prefix: str, unit: str) -> Any:
        if key not in table:
            raise self.fail(f"{prefix}{key}", f"is missing (a value in {unit} is required)")
        return table[key]

    def positive(self, value: Any, key: str) -> float:
        number = self.number(value, key)
        if not number > 0.0:
            raise self.fail(key, f"= {number} breaks the rule {key} > 0")
        return number

    def vector(self, value: Any, key: str, size: int) -> tuple[float, ...]:
        if not isinstance(value, (list, tuple)) or len(value) != size:
            raise self.fail(key, f"= {value!r} must be a list of {size} numbers")
        return tuple(self.number(x, f"{key}[{i}]") for i, x in enumerate(value))

    def vector3(self, value: Any, key: str) -> Vector3:
        v = self.vector(value, key, 3)
        return (v[0], v[1], v[2])

    def square(self, value: Any, key: str, size: int, *, nonnegative_diagonal: bool) -> tuple[tuple[float, ...], ...]:
        """A diagonal (``size`` numbers) or a full ``size`` x ``size`` matrix (rows)."""
        if isinstance(value, (list, tuple)) and len(value) == size and all(isinstance(r, (list, tuple)) for r in value):
            rows = tuple(self.vector(r, f"{key}[{i}]", size) for i, r in enumerate(value))
            diagonal = tuple(rows[i][i] for i in range(size))
        else:
            if not isinstance(value, (list, tuple)) or len(value) != size:
                raise self.fail(key, f"= {value!r} must be {size} numbers (a diagonal) or {size} rows of {size}")
            diagonal = self.vector(value, key, size)
            rows = tuple(tuple(diagonal[i] if i == j else 0.0 for j in range(size)) for i in range(size))
        if nonnegative_diagonal:
            for i, d in enumerate(diagonal):
                if not d >= 0.0:
                    raise self.fail(f"{key}[{i}]", f"= {d} breaks the rule: diagonal entries >= 0 (stored positive)")
        return rows

    def symmetric(self, rows: Sequence[Sequence[float]], key: str) -> None:
        scale = max((abs(x) for r in rows for x in r), default=0.0)
        for i, r in enumerate(rows):
            for j in range(i + 1, len(r)):
                if abs(r[j] - rows[j][i]) > _SYMMETRY_TOLERANCE * scale:
                    raise self.fail(f"{key}[{i}][{j}]", f"= {r[j]} breaks the rule: symmetric ({key}[{j}][{i}] = "
                                                        f"{rows[j][i]})")


def _flu_to_frd_vector(v: Vector3) -> Vector3:
    return (v[0], -v[1], -v[2])


def _flu_to_frd_matrix(rows: Sequence[Sequence[float]]) -> tuple[tuple[float, ...], ...]:
    """S A S with S = diag of :data:`_FLU_SIGNS` (its first 3 for a 3x3)."""
    n = len(rows)
    s = _FLU_SIGNS[:n] if n == 6 else _FLU_SIGNS[:3]
    return tuple(tuple(s[i] * s[j] * rows[i][j] for j in range(n)) for i in range(n))


def _cholesky_ok(rows: Sequence[Sequence[float]]) -> bool:
    """True if the symmetric ``rows`` is positive definite (a Cholesky factorisation exists)."""
    n = len(rows)
    low = [[0.0] * n for _ in range(n)]
    for i in range(n):
        for j in range(i + 1):
            s = rows[i][j] - sum(low[i][k] * low[j][k] for k in range(j))
            if i == j:
                if not s > 0.0:
                    return False
                low[i][i] = math.sqrt(s)
            else:
                low[i][j] = s / low[j][j]
    return True


def _thrust_curve(reader: _Reader, value: Any, key: str) -> tuple[tuple[float, float], ...]:
    if not isinstance(value, Mapping):
        raise reader.fail(key, f"= {value!r} must be a mapping {{command: [...], thrust: [...]}}")
    reader.known(value, ("command", "thrust"), f"{key}.")
    commands = value.get("command")
    thrusts = value.get("thrust")
    if not isinstance(commands, (list, tuple)) or not isinstance(thrusts, (list, tuple)) \
            or len(commands) != len(thrusts) or len(commands) < 2:
        raise reader.fail(key, "must give 'command' and 'thrust' lists of the same length >= 2")
    u = reader.vector(commands, f"{key}.command", len(commands))
    f = reader.vector(thrusts, f"{key}.thrust", len(thrusts))
    if not (-1.0 <= u[0] and u[-1] <= 1.0 and all(a < b for a, b in zip(u, u[1:]))):
        raise reader.fail(f"{key}.command", f"= {list(u)} breaks the rule: strictly increasing within [-1, 1]")
    if not all(a <= b for a, b in zip(f, f[1:])):
        raise reader.fail(f"{key}.thrust", f"= {list(f)} breaks the rule: non-decreasing (N)")
    return tuple(zip(u, f))


def _thrusters(reader: _Reader, value: Any, frd: bool) -> tuple[Thruster, ...]:
    if not isinstance(value, (list, tuple)):
        raise reader.fail("thrusters", f"= {value!r} must be a list (its order is the command index)")
    out: list[Thruster] = []
    for i, entry in enumerate(value):
        where = f"thrusters[{i}]"
        if not isinstance(entry, Mapping):
            raise reader.fail(where, f"= {entry!r} must be a mapping")
        reader.known(entry, _THRUSTER_KEYS, f"{where}.")
        name = entry.get("name")
        if not isinstance(name, str) or not _NAME.match(name):
            raise reader.fail(f"{where}.name", f"= {name!r} must be a name of letters, digits and '_'")
        if any(t.name == name for t in out):
            raise reader.fail(f"{where}.name", f"= {name!r} breaks the rule: thruster names are unique")
        position = reader.vector3(reader.required(entry, "position", f"{where}.", "m"), f"{where}.position")
        direction = reader.vector3(reader.required(entry, "direction", f"{where}.", "a direction"),
                                   f"{where}.direction")
        norm = math.sqrt(direction[0] ** 2 + direction[1] ** 2 + direction[2] ** 2)
        if not norm > 1e-9:
            raise reader.fail(f"{where}.direction", f"= {list(direction)} breaks the rule: a non-zero vector")
        unit = (direction[0] / norm, direction[1] / norm, direction[2] / norm)
        if not frd:
            position, unit = _flu_to_frd_vector(position), _flu_to_frd_vector(unit)
        max_thrust = reader.number(reader.required(entry, "max_thrust", f"{where}.", "N"), f"{where}.max_thrust")
        min_thrust = reader.number(reader.required(entry, "min_thrust", f"{where}.", "N"), f"{where}.min_thrust")
        if not (min_thrust <= 0.0 < max_thrust):
            raise reader.fail(f"{where}", f"min_thrust = {min_thrust}, max_thrust = {max_thrust} break the rule "
                                          "min_thrust <= 0 < max_thrust")
        time_constant = reader.number(entry.get("time_constant", 0.0), f"{where}.time_constant")
        if not time_constant >= 0.0:
            raise reader.fail(f"{where}.time_constant", f"= {time_constant} breaks the rule time_constant >= 0 "
                                                        "(s; 0 = no lag)")
        curve = _thrust_curve(reader, entry["thrust_curve"], f"{where}.thrust_curve") \
            if "thrust_curve" in entry else ()
        out.append(Thruster(name, position, unit, max_thrust, min_thrust, time_constant, curve))
    return tuple(out)


def _key_paths(table: Any, prefix: str = "") -> set[str]:
    """Every dotted key path and leaf key name of the file (thrusters by index and by name)."""
    paths: set[str] = set()
    if isinstance(table, Mapping):
        for key, value in table.items():
            path = f"{prefix}{key}"
            paths |= {path, str(key)} | _key_paths(value, f"{path}.")
    elif isinstance(table, (list, tuple)):
        for i, value in enumerate(table):
            name = value.get("name") if isinstance(value, Mapping) else None
            for label in (str(i), *([str(name)] if name is not None else [])):
                paths |= {f"{prefix}{label}"} | _key_paths(value, f"{prefix}{label}.")
    return paths


def _controlled_dofs(reader: _Reader, value: Any) -> tuple[str, ...]:
    if not isinstance(value, (list, tuple)) or not all(isinstance(x, str) for x in value):
        raise reader.fail("controlled_dofs", f"= {value!r} must be a list of names among {', '.join(DOF_NAMES)}")
    unknown = [x for x in value if x not in DOF_NAMES]
    if unknown or len(set(value)) != len(value):
        raise reader.fail("controlled_dofs", f"= {list(value)} breaks the rule: distinct names among "
                                             f"{', '.join(DOF_NAMES)}")
    return tuple(d for d in DOF_NAMES if d in value)


def description_from_mapping(mapping: Mapping[str, Any], source: str = "<mapping>", *,
                             controlled_dofs: Sequence[str] | None = None) -> FossenDescription:
    """Validate a parsed description (schema version 1) and build the frozen :class:`FossenDescription`.

    ``source`` names the file in errors; ``controlled_dofs`` (names of :data:`DOF_NAMES`) overrides the
    file's ``controlled_dofs`` (default: all six) for the span check of the thrusters."""
    r = _Reader(source)
    if not isinstance(mapping, Mapping):
        raise r.fail("<top>", f"= {mapping!r} must be a mapping")
    r.known(mapping, _TOP_KEYS, "")
    version = mapping.get("schema_version")
    if version != SCHEMA_VERSION or isinstance(version, bool):
        raise r.fail("schema_version", f"= {version!r} breaks the rule schema_version == {SCHEMA_VERSION}")
    name = mapping.get("name")
    if not isinstance(name, str) or not _NAME.match(name):
        raise r.fail("name", f"= {name!r} must be a name of letters, digits and '_'")
    frame = mapping.get("frame", "frd")
    if frame not in ("frd", "flu"):
        raise r.fail("frame", f"= {frame!r} breaks the rule frame in (frd, flu)")
    frd = frame == "frd"
    vec = (lambda v: v) if frd else _flu_to_frd_vector
    mat = (lambda m: m) if frd else _flu_to_frd_matrix

    env = r.section(mapping, "environment", ("gravity", "water_density"), required=False)
    gravity = r.positive(env.get("gravity", _DEFAULT_GRAVITY), "environment.gravity")
    rho = r.positive(env.get("water_density", _DEFAULT_WATER_DENSITY), "environment.water_density")

    rb = r.section(mapping, "rigid_body", ("mass", "inertia", "center_of_gravity"))
    mass = r.positive(r.required(rb, "mass", "rigid_body.", "kg"), "rigid_body.mass")
    inertia_rows = r.square(r.required(rb, "inertia", "rigid_body.", "kg m^2"), "rigid_body.inertia", 3,
                            nonnegative_diagonal=False)
    r.symmetric(inertia_rows, "rigid_body.inertia")
    inertia = mat(inertia_rows)
    principal = sorted(float(x) for x in np.linalg.eigvalsh(np.array(inertia)))
    if not principal[0] > 0.0:
        raise r.fail("rigid_body.inertia", f"has principal moments {principal}: breaks the rule I > 0")
    tol = 1e-9 * principal[2]
    if principal[0] + principal[1] < principal[2] - tol:
        raise r.fail("rigid_body.inertia", f"has principal moments {principal}: breaks the triangle inequality "
                                           "I_1 + I_2 >= I_3")
    r_g = vec(r.vector3(rb.get("center_of_gravity", [0.0, 0.0, 0.0]), "rigid_body.center_of_gravity"))

    hs = r.section(mapping, "hydrostatics", ("displaced_volume", "buoyancy", "center_of_buoyancy"))
    if ("displaced_volume" in hs) == ("buoyancy" in hs):
        raise r.fail("hydrostatics", "breaks the rule: exactly one of displaced_volume (m^3) | buoyancy (N)")
    if "displaced_volume" in hs:
        volume = r.positive(hs["displaced_volume"], "hydrostatics.displaced_volume")
        buoyancy = rho * gravity * volume
    else:
        buoyancy = r.positive(hs["buoyancy"], "hydrostatics.buoyancy")
        volume = buoyancy / (rho * gravity)
    r_b = vec(r.vector3(r.required(hs, "center_of_buoyancy", "hydrostatics.", "m"),
                        "hydrostatics.center_of_buoyancy"))

    hd = r.section(mapping, "hydrodynamics", ("added_mass", "linear_damping", "quadratic_damping"))
    added = mat(r.square(r.required(hd, "added_mass", "hydrodynamics.", "kg, kg m, kg m^2"),
                         "hydrodynamics.added_mass", 6, nonnegative_diagonal=True))
    r.symmetric(added, "hydrodynamics.added_mass")
    linear = mat(r.square(r.required(hd, "linear_damping", "hydrodynamics.", "N s/m, N m s"),
                          "hydrodynamics.linear_damping", 6, nonnegative_diagonal=True))
    lin_sym = np.array(linear)
    lowest = float(np.linalg.eigvalsh(0.5 * (lin_sym + lin_sym.T)).min())
    if lowest < -1e-9 * max(1.0, float(np.abs(lin_sym).max())):
        raise r.fail("hydrodynamics.linear_damping", f"breaks the rule: positive semi-definite (its symmetric "
                                                     f"part has the eigenvalue {lowest:.6g})")
    quadratic = r.vector(r.required(hd, "quadratic_damping", "hydrodynamics.", "N s^2/m^2, N m s^2"),
                         "hydrodynamics.quadratic_damping", 6)
    for i, d in enumerate(quadratic):
        if not d >= 0.0:
            raise r.fail(f"hydrodynamics.quadratic_damping[{i}]", f"= {d} breaks the rule: >= 0 (stored positive)")

    rigid = rigid_body_matrix(mass, inertia, r_g)
    total = tuple(tuple(a + b for a, b in zip(r1, r2)) for r1, r2 in zip(rigid, added))
    if not _cholesky_ok(total):
        raise r.fail("hydrodynamics.added_mass", "breaks the rule: M = M_RB + M_A symmetric positive definite")

    thrusters = _thrusters(r, r.required(mapping, "thrusters", "", "a list"), frd)
    dofs = _controlled_dofs(r, controlled_dofs if controlled_dofs is not None
                            else mapping.get("controlled_dofs", list(DOF_NAMES)))
    rows = configuration_matrix(thrusters) if thrusters else tuple(() for _ in range(6))
    restricted = [rows[DOF_NAMES.index(d)] for d in dofs]
    rank = matrix_rank(restricted) if thrusters else 0
    if rank < len(dofs):
        raise r.fail("thrusters", f"span rank {rank} of the controlled_dofs ({', '.join(dofs)}): breaks the rule "
                                  "rank of T restricted to controlled_dofs == their count")

    cur = r.section(mapping, "current", ("velocity_ned",), required=False)
    current = r.vector3(cur.get("velocity_ned", [0.0, 0.0, 0.0]), "current.velocity_ned")

    given_sources = mapping.get("sources", {})
    if not isinstance(given_sources, Mapping):
        raise r.fail("sources", f"= {given_sources!r} must be a mapping key -> provenance")
    paths = _key_paths({k: v for k, v in mapping.items() if k != "sources"})
    sources: list[tuple[str, str]] = []
    for key, text in given_sources.items():
        if str(key) not in paths:
            raise r.fail(f"sources.{key}", "names no key of the file (rule: a provenance per existing key)")
        if not isinstance(text, str):
            raise r.fail(f"sources.{key}", f"= {text!r} must be a string")
        sources.append((str(key), text))

    return FossenDescription(
        name=name, source=source, gravity=gravity, water_density=rho, mass=mass,
        inertia=(inertia[0], inertia[1], inertia[2]),  # type: ignore[arg-type]
        center_of_gravity=r_g, buoyancy=buoyancy, displaced_volume=volume, center_of_buoyancy=r_b,
        added_mass=added, linear_damping=linear, quadratic_damping=quadratic, thrusters=thrusters,
        controlled_dofs=dofs, current_velocity_ned=current, sources=tuple(sources),
    )


def shipped_vehicles() -> tuple[str, ...]:
    """The names of the descriptions in ``marine_vehicles/fossen6/vehicles/``."""
    folder = resources.files(__package__).joinpath("vehicles")
    return tuple(sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml")))


def load_description(path_or_name: str | Path, *, controlled_dofs: Sequence[str] | None = None) -> FossenDescription:
    """Load a description: a path to a YAML file (anywhere), or a bare name (letters, digits, '_') of
    ``marine_vehicles/fossen6/vehicles/<name>.yaml``; ParameterError if it cannot be read or is invalid."""
    given = str(path_or_name)
    if isinstance(path_or_name, str) and _NAME.match(given):
        resource = resources.files(__package__).joinpath("vehicles", f"{given}.yaml")
        if not resource.is_file():
            msg = (f"vehicle description '{given}': no shipped description of that name "
                   f"(shipped: {', '.join(shipped_vehicles())}; or give a path to a YAML file)")
            raise ParameterError(msg)
        text, source = resource.read_text(), given
    else:
        text, source = read_untrusted_text(path_or_name, "vehicle description"), given
    return _parsed(text, source, None if controlled_dofs is None else tuple(controlled_dofs))


@lru_cache(maxsize=32)
def _parsed(text: str, source: str, controlled_dofs: tuple[str, ...] | None) -> FossenDescription:
    """The description of a file's text (cached by content: every node of a run and every run of a campaign
    loads the same file, and a changed file is parsed anew)."""
    table = load_untrusted_yaml(text, f"vehicle description '{source}'")
    return description_from_mapping(table, source, controlled_dofs=controlled_dofs)
