"""Plant core of a 6-DOF Fossen vehicle from its description file (README.md, "Plant").

State x = (p, q, nu): position p (NED, m), unit quaternion q = (eta, eps1, eps2, eps3) body -> NED, scalar first,
and nu = (u, v, w, p, q, r) over ground (FRD); Euler angles are an output only, so any attitude (90 deg pitch, a
loop) is a valid state.  The kinetics act on the velocity relative to the water ([F] section 8.3):

    M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r + g(R) = tau - M_RB [a_c; 0]
    nu_r = nu - [v_c; 0],  v_c = R^T V_c,  a_c = R^T V_c_dot,  nu_dot = nu_r_dot + [a_c - w x v_c; 0]

with V_c(t) the ocean current of :mod:`plant_sim_node.ocean_current` (NED; a_c = 0 for a constant one).  The
thrusters (:mod:`marine_vehicles.fossen6.thrusters`) take one thrust command per thruster (N, or a normalised
command through each thrust curve with ``thruster_input: command``), saturate it to [min_thrust, max_thrust],
then, where a time constant T_i > 0 is given, lag it: f_i(t) = f_s,i + (f_i(t_k) - f_s,i) exp(-(t - t_k) / T_i)
over the period, the exact solution of T_i f_i_dot = f_s,i - f_i with the command held (the lag state is
f_i(t_k)).  tau(t) = T f(t).  A payload (``payload.*``: a point mass at a body position, from ``payload.time``)
adds to M_RB and the weight from the first control period that starts at or after that time; ``model_error.*``
scale the true plant's added mass and damping and shift its buoyancy from the description's (what the laws
know) for campaigns over model error.  Fixed-step RK4
(:func:`plant_sim_node.integration.rk4_integrate`), the quaternion renormalised after every step.

:meth:`Fossen6Plant.external_disturbance` is the generalised disturbance the nominal model misses (the
observers' truth): tau_d = M0 nu_dot + N0(eta, nu) - tau, with M0, N0 the description's model on the ground
velocity (no payload, no current), nu_dot the true acceleration and tau the thrusters' wrench (README.md,
"Disturbance truth").  Time is an integer count of nanoseconds.  No rclpy here.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.frames import euler_from_quaternion, quaternion_from_euler
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters, vector_parameter
from marine_msgs_py.timeutil import ns_from_seconds
from marine_vehicles.fossen6.description import FossenDescription, load_description
from marine_vehicles.fossen6.model import Fossen6Model, Rotation, quaternion_rate, rotation_of_quaternion
from marine_vehicles.fossen6.thrusters import configuration_matrix, saturate, thrust_from_command, wrench_of
from plant_sim_node.integration import rk4_integrate
from plant_sim_node.ocean_current import CURRENT_PARAMETERS, WATER_TRACK_PARAMETER, OceanCurrent, OceanCurrentConfig
from plant_sim_node.sim_clock import SimClock, check_step_timing, substeps_per_period

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = [
    "DEFAULT_VEHICLE", "INITIAL_STATE_NAMES", "PLANT_PARAMETERS", "STATE_NAMES", "THRUSTER_INPUTS", "Fossen6Plant",
    "Fossen6PlantConfig", "Fossen6PlantParams", "HeldWrench", "derivative", "in_body",
]

Vector6 = tuple[float, float, float, float, float, float]

DEFAULT_VEHICLE = "bluerov2_heavy"
#: The plant state x, in order.
STATE_NAMES = ("x", "y", "z", "qw", "qx", "qy", "qz", "u", "v", "w", "p", "q", "r")
#: The ``initial_state`` parameter, in order (Euler ZYX; converted to the quaternion).
INITIAL_STATE_NAMES = ("x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")
THRUSTER_INPUTS = ("thrust", "command")

PLANT_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("vehicle_file", DEFAULT_VEHICLE, "vehicle description: a name of marine_vehicles/fossen6/vehicles/ "
                  "or a path to a YAML file (empty: the default)", read_only=True),
    ParameterSpec("control_period", 0.01, "control period (s): the thrust commands are held over it", 1e-4, 10.0,
                  read_only=True),
    ParameterSpec("integration_step", 0.005, "RK4 step (s); must divide the control period", 1e-5, 10.0,
                  read_only=True),
    ParameterSpec("duration", 60.0, "simulated time (s) after which the run ends", 0.0, 1e7),
    ParameterSpec("initial_state", [0.0] * 12,
                  "[x y z phi theta psi u v w p q r]: NED position (m), Euler ZYX (rad, any pitch), FRD velocity"),
    ParameterSpec("thruster_input", "thrust", "'thrust': one thrust (N) per thruster; 'command': a normalised "
                  "command in [-1, 1] per thruster, mapped through its thrust_curve", read_only=True),
    ParameterSpec("payload.mass", 0.0, "payload point mass (kg) added to M_RB and the weight; 0 = none",
                  0.0, 1e6),
    ParameterSpec("payload.position", [0.0, 0.0, 0.0], "payload position (m, body FRD, from the body origin CO)"),
    ParameterSpec("payload.time", 0.0, "sim time (s) from which the payload is carried", 0.0, 1e7),
    ParameterSpec("model_error.added_mass", 1.0, "the true plant's added mass M_A is the description's times this "
                  "(the laws keep the described one)", 0.0, 10.0),
    ParameterSpec("model_error.damping", 1.0, "the true plant's linear and quadratic damping are the description's "
                  "times this", 0.0, 10.0),
    ParameterSpec("model_error.buoyancy", 0.0, "the true plant's buoyancy error, kg of water: B_true = B + "
                  "model_error.buoyancy g0 (+: lighter than described)", -1e6, 1e6),
    *CURRENT_PARAMETERS,
    WATER_TRACK_PARAMETER,
)

_ZERO6: Vector6 = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Fossen6PlantConfig:
    """Validated plant parameters (``initial_state`` as the 13-value plant state x)."""

    description: FossenDescription
    control_period_ns: int
    substeps: int
    duration_ns: int
    initial_state: tuple[float, ...]
    thruster_input: str = "thrust"
    payload_mass: float = 0.0
    payload_position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    payload_time_ns: int = 0
    current: OceanCurrentConfig | None = None
    added_mass_scale: float = 1.0
    damping_scale: float = 1.0
    buoyancy_error_kg: float = 0.0
    water_track: bool = False    # publish dvl/water_track (the plant component's output)

    def __post_init__(self) -> None:
        """The plant's rules, however the config is built (ParameterError naming the rule)."""
        check_step_timing(self.control_period_ns, self.substeps, self.duration_ns)
        x = self.initial_state
        if len(x) != len(STATE_NAMES) or not all(map(math.isfinite, x)):
            msg = f"plant initial state {list(x)} must be {len(STATE_NAMES)} finite values [{' '.join(STATE_NAMES)}]"
            raise ParameterError(msg)
        if abs(math.sqrt(x[3] ** 2 + x[4] ** 2 + x[5] ** 2 + x[6] ** 2) - 1.0) > 1e-9:
            msg = f"plant initial quaternion {list(x[3:7])} breaks the rule |q| = 1"
            raise ParameterError(msg)
        if self.thruster_input not in THRUSTER_INPUTS:
            msg = (f"parameter 'thruster_input' = {self.thruster_input!r} breaks the rule thruster_input in "
                   f"{THRUSTER_INPUTS}")
            raise ParameterError(msg)
        if self.thruster_input == "command":
            missing = [t.name for t in self.description.thrusters if not t.thrust_curve]
            if missing:
                msg = (f"parameter 'thruster_input' = 'command' needs a thrust_curve for every thruster; "
                       f"{', '.join(missing)} of '{self.description.source}' have none")
                raise ParameterError(msg)
        if not (math.isfinite(self.payload_mass) and self.payload_mass >= 0.0):
            msg = f"parameter 'payload.mass' = {self.payload_mass} breaks the rule payload.mass >= 0"
            raise ParameterError(msg)
        if len(self.payload_position) != 3 or not all(map(math.isfinite, self.payload_position)):
            msg = f"parameter 'payload.position' = {list(self.payload_position)} must be 3 finite values (m, FRD)"
            raise ParameterError(msg)
        if self.payload_time_ns < 0:
            msg = f"parameter 'payload.time' = {self.payload_time_ns * 1e-9} s breaks the rule payload.time >= 0"
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> Fossen6PlantConfig:
        """Build from a flat parameter mapping (node parameters or a scenario section)."""
        p = resolve_parameters(PLANT_PARAMETERS, given)
        description = load_description(p["vehicle_file"] or DEFAULT_VEHICLE)
        period_ns, substeps = substeps_per_period(p["control_period"], p["integration_step"])
        init = vector_parameter(p, "initial_state", INITIAL_STATE_NAMES, broadcast=False)
        q = quaternion_from_euler(init[3], init[4], init[5])
        current = OceanCurrentConfig.from_parameters(p)
        site = description.current_velocity_ned
        if any(v != 0.0 for v in site):   # the description's current adds to the parameter's constant part
            velocity = (current.velocity[0] + site[0], current.velocity[1] + site[1], current.velocity[2] + site[2])
            current = dataclasses.replace(current, velocity=velocity)
        return cls(
            description=description,
            control_period_ns=period_ns,
            substeps=substeps,
            duration_ns=ns_from_seconds(p["duration"]),
            initial_state=(init[0], init[1], init[2], *q, *init[6:12]),
            thruster_input=p["thruster_input"],
            payload_mass=p["payload.mass"],
            payload_position=vector_parameter(p, "payload.position", ("x", "y", "z"), broadcast=False),
            payload_time_ns=ns_from_seconds(p["payload.time"]),
            current=current,
            added_mass_scale=p["model_error.added_mass"],
            damping_scale=p["model_error.damping"],
            buoyancy_error_kg=p["model_error.buoyancy"],
            water_track=p["water_track"],
        )

    def true_description(self) -> FossenDescription:
        """The description of the true plant: the file's, with the ``model_error.*`` changes (the same object
        when there are none)."""
        d = self.description
        if self.added_mass_scale == 1.0 and self.damping_scale == 1.0 and self.buoyancy_error_kg == 0.0:
            return d
        a, c = self.added_mass_scale, self.damping_scale
        return dataclasses.replace(
            d, added_mass=tuple(tuple(a * x for x in row) for row in d.added_mass),
            linear_damping=tuple(tuple(c * x for x in row) for row in d.linear_damping),
            quadratic_damping=tuple(c * x for x in d.quadratic_damping),
            buoyancy=d.buoyancy + self.buoyancy_error_kg * d.gravity)


class HeldWrench(NamedTuple):
    """The thrusters' wrench over one control period from t_k = ``start``: tau(t) = base + sum over the lag
    groups (1/T, G) of G exp(-(t - t_k) / T) (module docstring); no groups: a constant wrench."""

    base: Vector6
    start: float = 0.0
    groups: tuple[tuple[float, Vector6], ...] = ()

    def at(self, t: float) -> Vector6:
        """tau(t)."""
        if not self.groups:
            return self.base
        b0, b1, b2, b3, b4, b5 = self.base
        for rate, g in self.groups:
            e = math.exp(-(t - self.start) * rate)
            b0, b1, b2 = b0 + g[0] * e, b1 + g[1] * e, b2 + g[2] * e
            b3, b4, b5 = b3 + g[3] * e, b4 + g[4] * e, b5 + g[5] * e
        return (b0, b1, b2, b3, b4, b5)


class Fossen6PlantParams(NamedTuple):
    """The fixed data of :func:`derivative`: the true model of the period and the ocean current.

    ``current_velocity``: V_c (NED) when the current is constant over the period (no variation term: the
    plant's step decides), so :func:`derivative` reads it once and drops the a_c terms, which are zero."""

    model: Fossen6Model
    current: OceanCurrent | None = None
    current_velocity: tuple[float, float, float] | None = None


def in_body(rotation: Rotation, v: Sequence[float]) -> tuple[float, float, float]:
    """R^T v: a world (NED) vector in the body frame, R the body -> NED rotation given row by row."""
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = rotation
    return (r0 * v[0] + r3 * v[1] + r6 * v[2], r1 * v[0] + r4 * v[1] + r7 * v[2], r2 * v[0] + r5 * v[1] + r8 * v[2])


def derivative(t: float, x: Sequence[float], u: HeldWrench, params: Fossen6PlantParams) -> tuple[float, ...]:
    """x_dot = (p_dot, q_dot, nu_dot) of the true plant at time t, state x, wrench u (module docstring)."""
    model = params.model
    qw, qx, qy, qz = x[3], x[4], x[5], x[6]
    u_, v_, w_, p, q, r = x[7], x[8], x[9], x[10], x[11], x[12]
    rotation = rotation_of_quaternion(qw, qx, qy, qz)
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = rotation
    tau = u.at(t) if u.groups else u.base
    current = params.current
    vc = params.current_velocity
    if vc is None and (current is None or not current.active):
        a0, a1, a2, a3, a4, a5 = model.acceleration((r6, r7, r8), (u_, v_, w_, p, q, r), tau)
    else:
        if vc is None:
            assert current is not None
            depth_rate = r6 * u_ + r7 * v_ + r8 * w_
            vc = current.velocity_at(t, x[2])
            ac = current.acceleration_at(t, x[2], depth_rate)
            e0, e1, e2 = in_body(rotation, ac)
            c0, c1, c2 = in_body(rotation, vc)
            n = model.generalized_forces((r6, r7, r8), (u_ - c0, v_ - c1, w_ - c2, p, q, r))
            m = model.rigid_body_times((e0, e1, e2, 0.0, 0.0, 0.0))
            a0, a1, a2, a3, a4, a5 = model.inverse_inertia_times(
                (tau[0] - n[0] - m[0], tau[1] - n[1] - m[1], tau[2] - n[2] - m[2], tau[3] - n[3] - m[3],
                 tau[4] - n[4] - m[4], tau[5] - n[5] - m[5]))
        else:
            e0 = e1 = e2 = 0.0
            c0, c1, c2 = in_body(rotation, vc)
            a0, a1, a2, a3, a4, a5 = model.acceleration((r6, r7, r8), (u_ - c0, v_ - c1, w_ - c2, p, q, r), tau)
        a0 += e0 - (q * c2 - r * c1)
        a1 += e1 - (r * c0 - p * c2)
        a2 += e2 - (p * c1 - q * c0)
    d0, d1, d2, d3 = quaternion_rate(qw, qx, qy, qz, p, q, r)
    return (r0 * u_ + r1 * v_ + r2 * w_, r3 * u_ + r4 * v_ + r5 * w_, r6 * u_ + r7 * v_ + r8 * w_,
            d0, d1, d2, d3, a0, a1, a2, a3, a4, a5)


def _normalized(x: Sequence[float]) -> tuple[float, ...]:
    """x with its quaternion scaled to unit norm."""
    s = 1.0 / math.sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6])
    return (x[0], x[1], x[2], x[3] * s, x[4] * s, x[5] * s, x[6] * s, *x[7:13])


class Fossen6Plant(SimClock):
    """The true vehicle (module docstring): the description's model, its thrusters, the current, the payload."""

    def __init__(self, config: Fossen6PlantConfig) -> None:
        super().__init__(config.control_period_ns, config.duration_ns)
        self.config = config
        description = config.description
        self.description = description
        #: The controller's nominal model (no payload): the same one the laws get from the description.
        self.nominal = Fossen6Model(description)
        truth = config.true_description()
        #: The true model before the payload (the nominal one unless ``model_error.*`` changes it), and with it.
        self.unloaded = self.nominal if truth is description else Fossen6Model(truth)
        self.loaded = (Fossen6Model(truth, payload_mass=config.payload_mass, payload_position=config.payload_position)
                       if config.payload_mass > 0.0 else self.unloaded)
        self.current = OceanCurrent(config.current or OceanCurrentConfig.from_parameters({}))
        self.thrusters = description.thrusters
        #: T (6 rows x n thrusters), from the geometry.
        self.configuration = configuration_matrix(self.thrusters)
        self._columns = tuple(tuple(row[i] for row in self.configuration) for i in range(len(self.thrusters)))
        self._period = config.control_period_ns * 1e-9
        self._step_size = self._period / config.substeps
        groups: dict[float, list[int]] = {}
        for i, t in enumerate(self.thrusters):
            if t.time_constant > 0.0:
                groups.setdefault(t.time_constant, []).append(i)
        h = self._period
        #: (1/T, exp(-h/T), (T/h)(1 - exp(-h/T)), thruster indices) per distinct time constant.
        self._lag = tuple((1.0 / tc, math.exp(-h / tc), tc / h * (1.0 - math.exp(-h / tc)), tuple(idx))
                          for tc, idx in groups.items())
        self._x: tuple[float, ...] = config.initial_state
        n = len(self.thrusters)
        self._thrust_end: tuple[float, ...] = (0.0,) * n
        #: Mean thrust of each thruster over the last period (after saturation and lag), N.
        self.applied_thrust: tuple[float, ...] = (0.0,) * n
        #: T applied_thrust: the mean wrench of the last period (X, Y, Z, K, M, N) FRD.
        self.applied_wrench: Vector6 = _ZERO6

    # --- state ------------------------------------------------------------------------------------------

    @property
    def state(self) -> tuple[float, ...]:
        """x = (x, y, z, qw, qx, qy, qz, u, v, w, p, q, r): NED position, quaternion body -> NED, FRD velocity."""
        return self._x

    @state.setter
    def state(self, x: Sequence[float]) -> None:
        values = finite_vector("plant state", x, len(STATE_NAMES))
        norm = math.sqrt(sum(v * v for v in values[3:7]))
        if not norm > 0.0:
            msg = "plant state: the quaternion is zero"
            raise ParameterError(msg)
        self._x = _normalized(values)

    @property
    def eta(self) -> tuple[float, ...]:
        """(x, y, z, phi, theta, psi): position and Euler ZYX angles (atan2, clamped asin) of the state."""
        x = self._x
        return (x[0], x[1], x[2], *euler_from_quaternion((x[3], x[4], x[5], x[6])))

    @property
    def nu(self) -> Vector6:
        """(u, v, w, p, q, r) over ground, FRD."""
        x = self._x
        return (x[7], x[8], x[9], x[10], x[11], x[12])

    @property
    def thrust_state(self) -> tuple[float, ...]:
        """f(t_k^-): each thruster's force at the end of the last period (the lag state; the saturated command
        of a thruster without lag), N."""
        return self._thrust_end

    def model_at(self, time_ns: int) -> Fossen6Model:
        """The true model of the control period starting at ``time_ns`` (with the payload from its time on)."""
        return self.loaded if time_ns >= self.config.payload_time_ns else self.unloaded

    # --- outputs ----------------------------------------------------------------------------------------

    def current_velocity(self) -> tuple[float, float, float]:
        """V_c (NED, m/s) at the current time: what ``current/truth`` carries."""
        return self.current.velocity_at(self.time, self._x[2])

    def water_velocity(self) -> tuple[float, float, float]:
        """(u_r, v_r, w_r) (m/s, FRD): the body velocity relative to the water at the current time, nu - R^T V_c
        (the ground velocity itself without a current)."""
        x = self._x
        if not self.current.active:
            return x[7], x[8], x[9]
        c0, c1, c2 = in_body(rotation_of_quaternion(x[3], x[4], x[5], x[6]), self.current_velocity())
        return x[7] - c0, x[8] - c1, x[9] - c2

    def external_disturbance(self) -> Vector6:
        """tau_d at the current time and state, with the thrusters' wrench T f(t_k^-) (README.md,
        "Disturbance truth"); body FRD, N and N m."""
        return self.external_disturbance_at(self.time_ns, self._x, self._thrust_end)

    def external_disturbance_at(self, time_ns: int, state: Sequence[float], thrust: Sequence[float]) -> Vector6:
        """tau_d = M0 nu_dot + N0(eta, nu) - tau at ``time_ns``, plant ``state`` and thruster forces ``thrust``
        (tau = T thrust): what the nominal model on the ground velocity misses.  Without a payload M0 is the
        true M and this is N0(eta, nu) - N(eta, nu_r) - M_RB [a_c; 0] + M0 [a_c - w x v_c; 0], which does not
        depend on tau (zero with no current)."""
        t = time_ns * 1e-9
        model = self.model_at(time_ns)
        nominal = self.nominal
        nu = (state[7], state[8], state[9], state[10], state[11], state[12])
        r = rotation_of_quaternion(state[3], state[4], state[5], state[6])
        k = (r[6], r[7], r[8])
        n0 = nominal.generalized_forces(k, nu)
        if model is nominal:
            if not self.current.active:
                return _ZERO6
            params = Fossen6PlantParams(nominal, self.current)
            accel = derivative(t, state, HeldWrench(_ZERO6), params)[7:13]
            ma = nominal.inertia_times(accel)          # = -N(nu_r) - M_RB [a_c; 0] + M0 [a_c - w x v_c; 0]
            return (ma[0] + n0[0], ma[1] + n0[1], ma[2] + n0[2], ma[3] + n0[3], ma[4] + n0[4], ma[5] + n0[5])
        tau = wrench_of(self.configuration, thrust)
        params = Fossen6PlantParams(model, self.current)
        w = (tau[0], tau[1], tau[2], tau[3], tau[4], tau[5])
        accel = derivative(t, state, HeldWrench(w), params)[7:13]
        ma = nominal.inertia_times(accel)
        return tuple([ma[i] + n0[i] - w[i] for i in range(6)])  # type: ignore[return-value]

    # --- stepping ---------------------------------------------------------------------------------------

    def thrust_demand(self, command: Sequence[float]) -> tuple[float, ...]:
        """The saturated thrust f_s of a command (``thruster_input``: N, or normalised through the curves);
        MessageRejected for a wrong size or a NaN/Inf."""
        values = finite_vector("thruster command", command, len(self.thrusters))
        if self.config.thruster_input == "command":
            values = tuple([thrust_from_command(t, u) for t, u in zip(self.thrusters, values)])
        return saturate(values, self.thrusters)

    def step(self, command: Sequence[float]) -> None:
        """Advance one control period holding ``command`` (one entry per thruster, the description's order)."""
        f_s = self.thrust_demand(command)
        f_0 = self._thrust_end
        columns = self._columns
        t_k = self.time
        end = list(f_s)
        mean = list(f_s)
        groups: list[tuple[float, Vector6]] = []
        for rate, decay, mean_factor, indices in self._lag:
            g0 = g1 = g2 = g3 = g4 = g5 = 0.0
            for i in indices:
                d = f_0[i] - f_s[i]
                end[i] = f_s[i] + d * decay
                mean[i] = f_s[i] + d * mean_factor
                if d != 0.0:
                    c = columns[i]
                    g0, g1, g2 = g0 + c[0] * d, g1 + c[1] * d, g2 + c[2] * d
                    g3, g4, g5 = g3 + c[3] * d, g4 + c[4] * d, g5 + c[5] * d
            if g0 != 0.0 or g1 != 0.0 or g2 != 0.0 or g3 != 0.0 or g4 != 0.0 or g5 != 0.0:
                groups.append((rate, (g0, g1, g2, g3, g4, g5)))
        b = wrench_of(self.configuration, f_s)
        held = HeldWrench((b[0], b[1], b[2], b[3], b[4], b[5]), t_k, tuple(groups))
        params = Fossen6PlantParams(self.model_at(self.time_ns), self.current,
                                    self.current.velocity(t_k) if self.current.steady and self.current.active
                                    else None)
        x = self._x
        h = self._step_size
        for j in range(self.config.substeps):
            x = _normalized(rk4_integrate(derivative, t_k + j * h, x, held, params, step=h, steps=1))
        self._x = x
        self._thrust_end = tuple(end)
        self.applied_thrust = tuple(mean)
        a = wrench_of(self.configuration, mean) if groups else b   # no lag left: mean = f_s
        self.applied_wrench = (a[0], a[1], a[2], a[3], a[4], a[5])
        self.advance()
