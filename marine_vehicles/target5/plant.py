"""Plant core of the seed 001 underactuated 5-DOF vehicle, eq. (1)-(9), (46), (47).

The true vehicle is the seed 004 nominal model (``marine_msgs_py.rov5_model``, SPEC 8.3) with

    M0 nu_dot + C0(nu) nu + D0(nu) nu + G(eta) + Delta(nu) = tau_ex(t, nu) + tau_v,   eq. (4)

where tau_v = (T_u, 0, T_w, T_q, T_r) (no sway thruster, T_v = 0), each component clipped to
+-6000 N (N m), Delta_i = 5 i + 2.5 |i| i + 1.5 i^3 (eq. (47)) and
tau_ex,i = 0.25 sign(i) + 0.5 sin(0.1 t) (eq. (46)), i = u, v, w, q, r.  The coefficients are the
vehicle description ``target5.yaml``.

Contract (SPEC / vehicle homes): ``derivative(t, x, u, params)`` with the named layouts
:data:`STATE_NAMES` and :data:`INPUT_NAMES`, stepped by :func:`rk4_step` with the input held over
the control period (zero-order hold).  Time is an integer count of nanoseconds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import yaml

from marine_msgs_py.description import finite_entry
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters, vehicle_file_parameter
from marine_msgs_py.rov5_model import ROV5Model, Vector5, load_rov5_description
from marine_msgs_py.timeutil import ns_from_seconds

__all__ = [
    "INPUT_NAMES", "PLANT_PARAMETERS", "STATE_NAMES", "Target5Description", "Target5Plant", "Target5PlantConfig",
    "Target5PlantParams", "derivative", "load_target5_description", "rk4_step",
]

#: State layout x: NED position, pitch, yaw, then FRD body velocities (seed 001 eq. (6)).
STATE_NAMES = ("x", "y", "z", "theta", "psi", "u", "v", "w", "q", "r")
#: Input layout u: the actuated body wrench (T_u, T_w, T_q, T_r) = (X, Z, M, N) in FRD; T_v = 0.
INPUT_NAMES = ("X", "Z", "M", "N")

PLANT_PARAMETERS: tuple[ParameterSpec, ...] = (
    vehicle_file_parameter("rov5.yaml", "the nominal model M0, C0, D0, G (SPEC 8.3)"),
    ParameterSpec("description_file", "", "seed 001 description YAML (limits, eq. (46)-(47)); empty: the shipped target5.yaml"),
    ParameterSpec("control_period", 0.01, "control period (s): the wrench is held over it", 1e-4, 10.0),
    ParameterSpec("integration_step", 0.005, "RK4 step (s); must divide the control period", 1e-5, 10.0),
    ParameterSpec("duration", 60.0, "simulated time (s) after which the run ends (SPEC 8.3b: 60 s)", 0.0, 1e7),
    ParameterSpec("initial_state", [1.25, 1.25, 100.1, 0.0, 0.5 * math.pi, 0.0, 0.0, 0.0, 0.0, 0.0],
                  "[x y z theta psi u v w q r] NED/FRD, SI (seed 001 section 4)"),
)


def _sign(x: float) -> float:
    """sign(x) of eq. (46) with sign(0) = 0 (a Coulomb-like term that vanishes at rest)."""
    return (x > 0.0) - (x < 0.0)


@dataclass(frozen=True)
class Target5Description:
    """What seed 001 adds to the nominal model: the thrust limit and eq. (46)-(47) coefficients."""

    max_wrench: float
    uncertainty_linear: float
    uncertainty_quadratic: float
    uncertainty_cubic: float
    disturbance_coulomb: float
    disturbance_amplitude: float
    disturbance_frequency: float

    def uncertainty(self, nu: Sequence[float]) -> Vector5:
        """Delta(nu) of eq. (47), per DOF u v w q r (N, N m)."""
        a, b, c = self.uncertainty_linear, self.uncertainty_quadratic, self.uncertainty_cubic
        return tuple(a * x + b * abs(x) * x + c * x * x * x for x in nu[0:5])  # type: ignore[return-value]

    def disturbance(self, t: float, nu: Sequence[float]) -> Vector5:
        """tau_ex(t, nu) of eq. (46), per DOF u v w q r (N, N m)."""
        wave = self.disturbance_amplitude * math.sin(self.disturbance_frequency * t)
        c = self.disturbance_coulomb
        return tuple(c * _sign(x) + wave for x in nu[0:5])  # type: ignore[return-value]


def load_target5_description(path: str | Path | None = None) -> Target5Description:
    """Load and validate ``target5.yaml`` (the shipped one unless ``path`` is given)."""
    if path is None or str(path) == "":
        text = resources.files("marine_vehicles.target5").joinpath("target5.yaml").read_text()
    else:
        try:
            text = Path(path).read_text()
        except OSError as exc:
            msg = f"target5 description: cannot read '{path}': {exc}"
            raise ParameterError(msg) from None
    table = yaml.safe_load(text)
    if not isinstance(table, Mapping):
        msg = "target5 description is not a mapping"
        raise ParameterError(msg)

    def entry(section: str, key: str) -> float:
        body = table.get(section)
        if not isinstance(body, Mapping) or key not in body:
            msg = f"target5 description: missing '{section}.{key}'"
            raise ParameterError(msg)
        return finite_entry(body[key], f"{section}.{key}")

    if "max_wrench" not in table:
        msg = "target5 description: missing 'max_wrench'"
        raise ParameterError(msg)
    limit = finite_entry(table["max_wrench"], "max_wrench")
    if limit <= 0.0:
        msg = f"target5 description: 'max_wrench' = {limit} must be > 0"
        raise ParameterError(msg)
    return Target5Description(
        max_wrench=limit,
        uncertainty_linear=entry("uncertainty", "linear"),
        uncertainty_quadratic=entry("uncertainty", "quadratic"),
        uncertainty_cubic=entry("uncertainty", "cubic"),
        disturbance_coulomb=entry("disturbance", "coulomb"),
        disturbance_amplitude=entry("disturbance", "amplitude"),
        disturbance_frequency=entry("disturbance", "frequency"),
    )


@dataclass(frozen=True)
class Target5PlantParams:
    """The ``params`` of :func:`derivative`: nominal model and seed 001 description."""

    model: ROV5Model
    description: Target5Description


def derivative(t: float, x: Sequence[float], u: Sequence[float], params: Target5PlantParams) -> tuple[float, ...]:
    """x_dot = [J(eta) nu, M0^-1 (tau_v + tau_ex - C0 nu - D0 nu - G - Delta)], eq. (1), (4)."""
    model = params.model
    eta, nu = x[0:5], x[5:10]
    n = model.n_vector(eta, nu)
    delta = params.description.uncertainty(nu)
    ex = params.description.disturbance(t, nu)
    tau = (u[0], 0.0, u[1], u[2], u[3])
    minv = model.inverse_inertia
    return (*model.kinematics(eta, nu), *((tau[i] + ex[i] - n[i] - delta[i]) * minv[i] for i in range(5)))


def rk4_step(f: Callable[..., Sequence[float]], t: float, x: Sequence[float], u: Sequence[float], h: float,
             params: Any) -> tuple[float, ...]:
    """One classical RK4 step of x_dot = f(t, x, u, params) with u held (the shared integrator's signature)."""
    k1 = f(t, x, u, params)
    k2 = f(t + 0.5 * h, [xi + 0.5 * h * ki for xi, ki in zip(x, k1)], u, params)
    k3 = f(t + 0.5 * h, [xi + 0.5 * h * ki for xi, ki in zip(x, k2)], u, params)
    k4 = f(t + h, [xi + h * ki for xi, ki in zip(x, k3)], u, params)
    return tuple(xi + h / 6.0 * (a + 2.0 * b + 2.0 * c + d) for xi, a, b, c, d in zip(x, k1, k2, k3, k4))


@dataclass(frozen=True)
class Target5PlantConfig:
    """Validated plant parameters."""

    params: Target5PlantParams
    control_period_ns: int
    substeps: int
    duration_ns: int
    initial_state: tuple[float, ...]

    PARAMETERS = PLANT_PARAMETERS

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> "Target5PlantConfig":
        """Build from a flat parameter mapping (node parameters or a scenario section)."""
        p = resolve_parameters(PLANT_PARAMETERS, given)
        period_ns = ns_from_seconds(p["control_period"])
        step_ns = ns_from_seconds(p["integration_step"])
        if step_ns <= 0 or period_ns % step_ns != 0:
            msg = f"parameter 'integration_step' = {p['integration_step']} must divide 'control_period' = {p['control_period']}"
            raise ParameterError(msg)
        state = p["initial_state"]
        if len(state) != len(STATE_NAMES):
            msg = f"parameter 'initial_state' has {len(state)} values, expected 10 {list(STATE_NAMES)}"
            raise ParameterError(msg)
        if abs(state[3]) >= 0.5 * math.pi - 1e-3:
            msg = f"parameter 'initial_state' pitch {state[3]} must satisfy |theta| < pi/2 (J of eq. (1) is singular)"
            raise ParameterError(msg)
        params = Target5PlantParams(ROV5Model(load_rov5_description(p["vehicle_file"] or None)),
                                    load_target5_description(p["description_file"] or None))
        return cls(params=params, control_period_ns=period_ns, substeps=period_ns // step_ns,
                   duration_ns=ns_from_seconds(p["duration"]), initial_state=tuple(float(v) for v in state))


class Target5Plant:
    """The true vehicle stepped one control period at a time (integer-ns clock, ZOH input, RK4)."""

    def __init__(self, config: Target5PlantConfig) -> None:
        self.config = config
        self.params = config.params
        self.limit = config.params.description.max_wrench
        self.state: tuple[float, ...] = config.initial_state
        self.applied_wrench: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
        self._step = 0

    @property
    def time_ns(self) -> int:
        """Sim time of the current state (integer ns)."""
        return self._step * self.config.control_period_ns

    @property
    def time(self) -> float:
        """Sim time of the current state (s)."""
        return self.time_ns * 1e-9

    @property
    def finished(self) -> bool:
        """True once the scenario duration is reached."""
        return self.time_ns >= self.config.duration_ns

    def external_disturbance(self) -> Vector5:
        """tau_ex of eq. (46) at the current time and state (N, N m; the sway entry acts on the hull)."""
        return self.params.description.disturbance(self.time, self.state[5:10])

    def model_uncertainty(self) -> Vector5:
        """Delta(nu) of eq. (47) at the current state (N, N m)."""
        return self.params.description.uncertainty(self.state[5:10])

    def saturate(self, command: Sequence[float]) -> tuple[float, float, float, float]:
        """(X, Z, M, N) validated (finite, 4 values) and clipped to +-max_wrench."""
        values = finite_vector("wrench command (X Z M N)", command, len(INPUT_NAMES))
        lim = self.limit
        return tuple(min(max(v, -lim), lim) for v in values)  # type: ignore[return-value]

    def step(self, command: Sequence[float]) -> None:
        """Advance one control period holding ``command`` = (X, Z, M, N), clipped to +-max_wrench."""
        u = self.saturate(command)
        cfg = self.config
        h = cfg.control_period_ns * 1e-9 / cfg.substeps
        t0 = self.time
        x = self.state
        for j in range(cfg.substeps):
            x = rk4_step(derivative, t0 + j * h, x, u, h, self.params)
        self.state = x
        self.applied_wrench = u
        self._step += 1
