"""XAUV plant core: seed 002 model, fin angle/rate limits, thrust saturation, scenario
disturbances (seed 002 Table 5 and Case 2), an optional ocean current (parameters ``current.*``:
hydrodynamics on the velocity relative to the water, :mod:`plant_sim_node.ocean_current`),
fixed-step RK4 with zero-order-hold commands.

No rclpy here: the plant component of :mod:`marine_vehicles.xauv.roles` drives this class, in the generic
plant node and in the in-process runner alike.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any, NamedTuple

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.mathutils import finite_scalar, finite_vector, named_tuple
from marine_msgs_py.parameters import ParameterSpec, check_entries, resolve_parameters, vehicle_file_parameter
from marine_msgs_py.state5 import initial_state
from marine_msgs_py.timeutil import ns_from_seconds
from marine_vehicles.xauv.description import XAUVDescription, load_xauv_description
from marine_vehicles.xauv.model import XAUVModel
from plant_sim_node.integration import rk4_integrate
from plant_sim_node.ocean_current import (
    CURRENT_PARAMETERS,
    WATER_TRACK_PARAMETER,
    OceanCurrent,
    OceanCurrentConfig,
    current_at,
    relative_velocity,
)
from plant_sim_node.sim_clock import SimClock, check_step_timing, substeps_per_period

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = [
    "DisturbanceChannel", "HeldCommand", "PLANT_PARAMETERS", "XAUVDisturbance", "XAUVPlant", "XAUVPlantConfig",
    "XAUVPlantParams", "derivative",
]

CHANNELS = ("u", "v", "w", "q", "r")


def _channel_specs(ch: str) -> tuple[ParameterSpec, ...]:
    p = f"disturbance.{ch}."
    return (
        ParameterSpec(p + "coefficient", [0.0], f"force coefficient of D_{ch} per segment (N or N m per unit bracket)"),
        ParameterSpec(p + "constant", 0.0, f"constant term of the D_{ch} bracket"),
        ParameterSpec(p + "sin_amplitude", 0.0, f"amplitude of the sin term of the D_{ch} bracket"),
        ParameterSpec(p + "sin_frequency", 0.0, f"angular frequency of the sin term of D_{ch} (rad/s)"),
        ParameterSpec(p + "sin_phase", 0.0, f"phase of the sin term of D_{ch} (rad; seed 002: 0)"),
        ParameterSpec(p + "cos_amplitude", 0.0, f"amplitude of the cos term of the D_{ch} bracket"),
        ParameterSpec(p + "cos_frequency", 0.0, f"angular frequency of the cos term of D_{ch} (rad/s)"),
        ParameterSpec(p + "cos_phase", 0.0, f"phase of the cos term of D_{ch} (rad; seed 002: 0)"),
        ParameterSpec(p + "square_amplitude", 0.0, f"gain of the state-squared term of the D_{ch} bracket"),
        ParameterSpec(p + "square_state", ch, f"velocity squared in the D_{ch} bracket (one of u v w q r)"),
    )


PLANT_PARAMETERS: tuple[ParameterSpec, ...] = (
    vehicle_file_parameter("xauv.yaml"),
    ParameterSpec("control_period", 0.02, "control period (s): commands are held over it", 1e-4, 10.0,
                  read_only=True),
    ParameterSpec("integration_step", 0.02, "RK4 step (s); must divide the control period", 1e-5, 10.0, read_only=True),
    ParameterSpec("duration", 300.0, "simulated time (s) after which the run ends", 0.0, 1e6),
    ParameterSpec("initial_state", [0.0] * 10, "[x y z theta psi u v w q r] in NED/FRD, SI", read_only=True),
    ParameterSpec("initial_fins", [0.0] * 4, "initial fin angles (rad)"),
    ParameterSpec("disturbance.segment_ends", [1e9], "end time (s) of each disturbance segment; the last holds after"),
    *(spec for ch in CHANNELS for spec in _channel_specs(ch)),
    *CURRENT_PARAMETERS,
    WATER_TRACK_PARAMETER,
)


@dataclass(frozen=True)
class DisturbanceChannel:
    """D_i(t) = coefficient[seg(t)] / inertia_i * (c0 + a_s sin(w_s t + phi_s) + a_c cos(w_c t + phi_c) + a_q x^2).

    The phases are not in seed 002 (0 there; adding 0.0 leaves every product bit-identical): they let a
    campaign draw the disturbance's phase (``marine_tools.campaign``)."""

    coefficients: tuple[float, ...]
    constant: float
    sin_amplitude: float
    sin_frequency: float
    sin_phase: float
    cos_amplitude: float
    cos_frequency: float
    cos_phase: float
    square_amplitude: float
    square_index: int   # index of the squared velocity in nu = [u v w q r]

    def __post_init__(self) -> None:
        """At least one coefficient, finite terms, a squared velocity of nu (however the channel is built)."""
        if not self.coefficients:
            msg = "disturbance channel: 'coefficient' must hold at least one value"
            raise ParameterError(msg)
        terms = (*self.coefficients, self.constant, self.sin_amplitude, self.sin_frequency, self.sin_phase,
                 self.cos_amplitude, self.cos_frequency, self.cos_phase, self.square_amplitude)
        if not all(map(math.isfinite, terms)):
            msg = f"disturbance channel: every term must be finite, got {terms}"
            raise ParameterError(msg)
        if self.square_index not in range(len(CHANNELS)):
            msg = f"disturbance channel: square_index {self.square_index} must index nu = {CHANNELS}"
            raise ParameterError(msg)


@dataclass(frozen=True)
class XAUVDisturbance:
    """The five lumped disturbance accelerations (D_u, D_v, D_w, D_q, D_r) of a scenario."""

    segment_ends: tuple[float, ...]
    channels: tuple[DisturbanceChannel, ...]
    inertias: tuple[float, ...]

    def __post_init__(self) -> None:
        """Increasing segment ends, one channel and one positive inertia per velocity (however it is built)."""
        ends = self.segment_ends
        if not ends or any(b <= a for a, b in zip(ends, ends[1:])):
            msg = f"parameter 'disturbance.segment_ends' = {list(ends)} must be non-empty and increasing"
            raise ParameterError(msg)
        if len(self.channels) != len(CHANNELS):
            msg = f"disturbance: {len(self.channels)} channels, expected one per {CHANNELS}"
            raise ParameterError(msg)
        check_entries("disturbance inertias", self.inertias, CHANNELS, "> 0")

    def segment(self, t: float) -> int:
        """Index of the segment that holds at time t (0 < t <= end_0 is segment 0, ...)."""
        if len(self.segment_ends) == 1:
            return 0
        for i, end in enumerate(self.segment_ends):
            if t <= end:
                return i
        return len(self.segment_ends) - 1

    @cached_property
    def _terms_per_segment(self) -> tuple[tuple[tuple[Any, ...] | None, ...], ...]:
        """Per segment and channel: (coefficient / inertia, c0, a_s, w_s, phi_s, a_c, w_c, phi_c, a_q,
        square index), None where the coefficient is 0 (the plant's RK4 asks for D four times a step)."""
        segments = []
        for seg in range(len(self.segment_ends)):
            terms = []
            for ch, inertia in zip(self.channels, self.inertias):
                coefficient = ch.coefficients[min(seg, len(ch.coefficients) - 1)]
                terms.append(None if coefficient == 0.0 else (
                    coefficient / inertia, ch.constant, ch.sin_amplitude, ch.sin_frequency, ch.sin_phase,
                    ch.cos_amplitude, ch.cos_frequency, ch.cos_phase, ch.square_amplitude, ch.square_index))
            segments.append(tuple(terms))
        return tuple(segments)

    def brackets(self, t: float) -> tuple[tuple[float, float, float, int] | None, ...]:
        """The time part of each channel at time t: (coefficient / inertia, c0 + a_s sin(w_s t + phi_s)
        + a_c cos(w_c t + phi_c), a_q, square index), None for a zero coefficient.  The plant's RK4
        evaluates it once per distinct stage time (:meth:`accelerations_of`)."""
        sin, cos = math.sin, math.cos
        out: list[tuple[float, float, float, int] | None] = []
        for term in self._terms_per_segment[self.segment(t)]:
            if term is None:
                out.append(None)
                continue
            (gain, constant, sin_amplitude, sin_frequency, sin_phase, cos_amplitude, cos_frequency, cos_phase,
             square_amplitude, i) = term
            out.append((gain, constant + sin_amplitude * sin(sin_frequency * t + sin_phase)
                        + cos_amplitude * cos(cos_frequency * t + cos_phase), square_amplitude, i))
        return tuple(out)

    @staticmethod
    def accelerations_of(brackets: Sequence[tuple[float, float, float, int] | None],
                         nu: Sequence[float]) -> tuple[float, ...]:
        """(D_u, D_v, D_w, D_q, D_r) at velocity nu from the :meth:`brackets` of a time: gain times
        (time part + a_q x^2), the sum of :class:`DisturbanceChannel` in its order."""
        return tuple([0.0 if b is None else b[0] * (b[1] + b[2] * nu[b[3]] * nu[b[3]]) for b in brackets])

    def accelerations(self, t: float, nu: Sequence[float]) -> tuple[float, ...]:
        """(D_u, D_v, D_w, D_q, D_r) at time t and velocity nu."""
        return self.accelerations_of(self.brackets(t), nu)

    def forces_of(self, accelerations: Sequence[float]) -> tuple[float, ...]:
        """The disturbance ``accelerations`` as body forces and moments (N, N m): inertia times acceleration."""
        return tuple(a * i for a, i in zip(accelerations, self.inertias))


@dataclass(frozen=True)
class XAUVPlantConfig:
    """Validated plant parameters."""

    description: XAUVDescription
    control_period_ns: int
    substeps: int
    duration_ns: int
    initial_state: tuple[float, ...]
    initial_fins: tuple[float, ...]
    disturbance: XAUVDisturbance
    current: OceanCurrentConfig | None = None
    water_track: bool = False    # publish dvl/water_track (the plant component's output)

    def __post_init__(self) -> None:
        """The plant's rules, however the config is built (ParameterError naming the rule): a positive
        control period split into whole RK4 substeps, a duration >= 0, ten finite initial values
        with |theta| < pi/2, four initial fins within the angle limit."""
        check_step_timing(self.control_period_ns, self.substeps, self.duration_ns)
        initial_state(self.initial_state, singular="eq. (7)")
        fins, max_angle = self.initial_fins, self.description.fins.max_angle
        if len(fins) != 4 or not all(abs(f) <= max_angle for f in fins):
            msg = f"parameter 'initial_fins' = {list(fins)} must be 4 angles within +-{max_angle:.4f} rad"
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> XAUVPlantConfig:
        """Build from a flat parameter mapping (node parameters or a scenario section)."""
        p = resolve_parameters(PLANT_PARAMETERS, given)
        description = load_xauv_description(p["vehicle_file"] or None)
        period_ns, substeps = substeps_per_period(p["control_period"], p["integration_step"])
        channels = []
        for ch in CHANNELS:
            q = f"disturbance.{ch}."
            square_state = p[q + "square_state"]
            if square_state not in CHANNELS:
                msg = f"parameter '{q}square_state' = {square_state!r} must be one of {CHANNELS}"
                raise ParameterError(msg)
            if not p[q + "coefficient"]:
                msg = f"parameter '{q}coefficient' must hold at least one value"
                raise ParameterError(msg)
            channels.append(DisturbanceChannel(
                coefficients=tuple(p[q + "coefficient"]),
                constant=p[q + "constant"],
                sin_amplitude=p[q + "sin_amplitude"],
                sin_frequency=p[q + "sin_frequency"],
                sin_phase=p[q + "sin_phase"],
                cos_amplitude=p[q + "cos_amplitude"],
                cos_frequency=p[q + "cos_frequency"],
                cos_phase=p[q + "cos_phase"],
                square_amplitude=p[q + "square_amplitude"],
                square_index=CHANNELS.index(square_state),
            ))
        return cls(
            description=description,
            control_period_ns=period_ns,
            substeps=substeps,
            duration_ns=ns_from_seconds(p["duration"]),
            initial_state=tuple(p["initial_state"]),
            initial_fins=tuple(p["initial_fins"]),
            disturbance=XAUVDisturbance(tuple(p["disturbance.segment_ends"]), tuple(channels), description.inertias),
            current=OceanCurrentConfig.from_parameters(p),
            water_track=p["water_track"],
        )


class HeldCommand(NamedTuple):
    """The XAUV input over one control period: fins clipped to the angle limit, moving from their
    applied angles toward it at no more than the rate limit, and the clipped thrust (zero-order hold)."""

    start_time: float                 # s: sim time at which the command took effect
    fins_start: tuple[float, ...]     # rad: applied fin angles then
    fin_deltas: tuple[float, ...]     # rad: clipped command minus fins_start
    max_rate: float                   # rad/s
    thrust: float                     # N

    def fins_at(self, tau: float) -> list[float]:
        """Applied fin angles ``tau`` seconds after the command took effect (piecewise linear)."""
        reach = self.max_rate * tau
        low = -reach
        s0, s1, s2, s3 = self.fins_start
        d0, d1, d2, d3 = self.fin_deltas
        copysign = math.copysign
        return [s0 + (d0 if low <= d0 <= reach else copysign(reach, d0)),
                s1 + (d1 if low <= d1 <= reach else copysign(reach, d1)),
                s2 + (d2 if low <= d2 <= reach else copysign(reach, d2)),
                s3 + (d3 if low <= d3 <= reach else copysign(reach, d3))]


class XAUVPlantParams(NamedTuple):
    """The fixed data of :func:`derivative`: the model, the scenario's disturbance and ocean current."""

    model: XAUVModel
    disturbance: XAUVDisturbance
    current: OceanCurrent | None = None


def derivative(tau: float, x: Sequence[float], u: HeldCommand, params: XAUVPlantParams) -> tuple[float, ...]:
    """x_dot of eq. (7)-(10) ``tau`` seconds into the period of the held command ``u``.

    Time is counted from the command's start so the fin ramp is exact at every RK4 stage; the
    disturbance and the current are evaluated at the absolute time ``u.start_time + tau``.  Without a
    current (all its terms zero) this is the paper's model, float for float.
    """
    t = u.start_time + tau
    current = params.current
    if current is None or not current.active:
        return params.model.state_derivative(x, u.thrust, u.fins_at(tau), params.disturbance.accelerations(t, x[5:10]))
    v_c, v_c_dot = current_at(current, t, x[0:5], x[5:10])
    return params.model.state_derivative_in_current(x, u.thrust, u.fins_at(tau),
                                                    params.disturbance.accelerations(t, x[5:10]), v_c, v_c_dot)


class XAUVPlant(SimClock):
    """Integrates the XAUV one control period at a time with the command held (zero-order hold).

    Commanded fin angles are clipped to the angle limit; each applied fin then moves toward its
    command at no more than the rate limit, so within a period it is piecewise linear in time and
    RK4 sees its exact value at every stage.  Thrust is clipped to +-max_thrust.
    """

    def __init__(self, config: XAUVPlantConfig) -> None:
        super().__init__(config.control_period_ns, config.duration_ns)
        self.config = config
        self.model = XAUVModel(config.description)
        self.current = OceanCurrent(config.current or OceanCurrentConfig.from_parameters({}))
        self.params = XAUVPlantParams(self.model, config.disturbance, self.current)
        self._fins_limits = config.description.fins
        self._max_thrust = config.description.max_thrust
        self._period = config.control_period_ns * 1e-9          # s
        self._substep = self._period / config.substeps           # s, the RK4 step
        self.state: tuple[float, ...] = config.initial_state
        self.fins: tuple[float, ...] = config.initial_fins
        self.thrust: float = 0.0
        self._last_brackets: tuple[float, tuple[Any, ...]] = (math.nan, ())   # (time, brackets) of the last stage

    def disturbance_accelerations(self) -> tuple[float, ...]:
        """(D_u, D_v, D_w, D_q, D_r) of the current time and state; the time part is the last RK4
        stage's when that stage's time is this one (the same float), computed otherwise."""
        return self.config.disturbance.accelerations_of(self._brackets_at(self.time), self.state[5:10])

    def disturbance_forces(self) -> tuple[float, ...]:
        """Disturbance of the current time and state as forces/moments (N, N m)."""
        return self.config.disturbance.forces_of(self.disturbance_accelerations())

    def current_velocity(self) -> tuple[float, float, float]:
        """The ocean current V_c (NED, m/s) at the current time and the vehicle's depth: what ``current/truth``
        carries."""
        return self.current.velocity_at(self.time, self.state[2])

    def water_velocity(self) -> tuple[float, float, float]:
        """(u_r, v_r, w_r) (m/s, FRD): the body velocity relative to the water at the current time, nu - R^T V_c
        (the ground velocity itself without a current)."""
        state = self.state
        if not self.current.active:
            return state[5], state[6], state[7]
        nu_r = relative_velocity(state, state[5:10], self.current_velocity())
        return nu_r[0], nu_r[1], nu_r[2]

    def step(self, fin_commands: Sequence[float], thrust_command: Any) -> None:
        """Advance one control period holding ``fin_commands`` (rad) and ``thrust_command`` (N).

        MessageRejected (state unchanged) unless there are 4 finite fin commands and a finite thrust
        (typed Any because it is checked here, as in XRudderAllocator.allocate)."""
        commands = finite_vector("fin commands", fin_commands, 4)
        thrust = finite_scalar("thrust command", thrust_command)
        limits = self._fins_limits
        max_angle, max_thrust = limits.max_angle, self._max_thrust
        start = self.fins
        held = named_tuple(HeldCommand, self.time, start,   # start time, fins then, clipped commands minus them,
                           tuple([min(max(c, -max_angle), max_angle) - s for c, s in zip(commands, start)]),
                           limits.max_rate, min(max(thrust, -max_thrust), max_thrust))   # rate, thrust
        if self.current.active:
            self.state = rk4_integrate(derivative, 0.0, self.state, held, self.params,
                                       step=self._substep, steps=self.config.substeps)
            self.fins = tuple(held.fins_at(self._period))
        else:
            self.state, self.fins = self._integrate_without_current(held)
        self.thrust = held.thrust
        self.advance()

    def _integrate_without_current(self, held: HeldCommand) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """(state, fins) at the end of the period: ``rk4_integrate(derivative, 0.0, ...)`` for the
        paper's model, fused (for speed): the same stage times and operations, with the fin angles and
        the disturbance's :meth:`~XAUVDisturbance.brackets` of a stage time computed once for every
        stage at that time (the two midpoint stages; the end of a period and the start of the next
        when their times are equal floats).  ``tests/vehicles/xauv/test_xauv_written_out.py`` checks it against
        :func:`rk4_integrate` of :func:`derivative` bit for bit."""
        state_derivative = self.model.state_derivative
        disturbance = self.config.disturbance
        brackets, accelerations_of = disturbance.brackets, disturbance.accelerations_of
        thrust, start = held.thrust, held.start_time
        h = self._substep
        half = 0.5 * h      # the constants of rk4_integrate
        sixth = h / 6.0
        x = self.state
        fins_end = None
        for j in range(self.config.substeps):
            t = 0.0 + j * h
            t_mid = t + half
            t_end = t + h
            fins_mid = held.fins_at(t_mid)
            b_mid = brackets(start + t_mid)
            k1 = state_derivative(x, thrust, held.fins_at(t), accelerations_of(self._brackets_at(start + t), x[5:10]))
            x2 = [xi + half * ki for xi, ki in zip(x, k1)]
            k2 = state_derivative(x2, thrust, fins_mid, accelerations_of(b_mid, x2[5:10]))
            x3 = [xi + half * ki for xi, ki in zip(x, k2)]
            k3 = state_derivative(x3, thrust, fins_mid, accelerations_of(b_mid, x3[5:10]))
            x4 = [xi + h * ki for xi, ki in zip(x, k3)]
            t_abs = start + t_end
            b_end = brackets(t_abs)
            self._last_brackets = (t_abs, b_end)
            fins_end = held.fins_at(t_end)
            k4 = state_derivative(x4, thrust, fins_end, accelerations_of(b_end, x4[5:10]))
            x = tuple([xi + sixth * (a + 2.0 * b + 2.0 * c + d) for xi, a, b, c, d in zip(x, k1, k2, k3, k4)])
        if fins_end is None or t_end != self._period:
            fins_end = held.fins_at(self._period)
        return x, tuple(fins_end)

    def _brackets_at(self, t: float) -> tuple[tuple[float, float, float, int] | None, ...]:
        """The disturbance's brackets at t, reusing the last stage's when t is the same float."""
        last_t, last = self._last_brackets
        return last if t == last_t else self.config.disturbance.brackets(t)
