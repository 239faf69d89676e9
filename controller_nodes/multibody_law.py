"""Pieces shared by the multibody laws (seed 003's MS-ISMC and SMC): the law parameters every one has,
the gain-vector rule (parameter order in, model order out), the law output, the input checks, the config
rules (:func:`check_law_gains`) and the step every law shares (:class:`MultibodyLaw`: stamp order, input
checks, e = q_d - q, the nominal inverse dynamics of the law's commanded acceleration).

The model is the vehicle's nominal model (:class:`~controller_nodes.multibody_models.MultibodyModel`,
injected: seed 003's is the plant's model at 85 % of the true masses, inertias, volumes and Cd); the
laws use it through ``inverse_dynamics`` (M0 a + C0 q_dot + g0 + D0 + B0 in one call) and ``mass_matrix``.

Saturation safeguards (ours, not in seed 003; marine_vehicles/uvms/README.md, "Saturation safeguards"), active
when the actuators' limits are injected (:class:`~controller_nodes.multibody_models.ActuatorAuthority`):

* ``governor``: the law tracks the governed reference of :mod:`controller_nodes.multibody_governor` (limited in
  acceleration and speed by ``governor_share`` of the actuators' authority) instead of the given one;
* ``joint_saturation``: where a directly driven coordinate's demand (a joint torque) exceeds its limit, the
  demand is the limit and the other coordinates' forces are solved for the acceleration that limited torque
  gives (:func:`resolve_direct_limits`): the base's moment reacts to the joint acceleration it gets, not to the
  one the law asked for;
* every step keeps the force the limits refused (:attr:`MultibodyLaw.refused`), for a law's anti-windup.

No rclpy here.
"""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from controller_nodes.multibody_governor import ReferenceGovernor
from controller_nodes.multibody_models import ActuatorAuthority, MultibodyModel
from marine_msgs_py.arrays import finite_array
from marine_msgs_py.component import require_finite_state
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.parameters import ParameterSpec, check_entries
from marine_msgs_py.stamps import StampOrder

__all__ = [
    "LAW_PARAMETERS",
    "MultibodyLaw",
    "MultibodyLawInputs",
    "MultibodyLawOutput",
    "Safeguards",
    "check_inputs",
    "check_law_gains",
    "ordered_gains",
    "resolve_direct_limits",
]

#: What every multibody law declares besides its gains.
LAW_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("control_period", 0.001, "control period dt (s), for the rule dt rho / phi <= 0.5", 1e-6, 1.0),
    ParameterSpec("governor", True, "safeguard (ours): track a reference limited by the actuators' authority; "
                  "false = the given reference (the paper's)"),
    ParameterSpec("governor_share", 0.5, "share of each coordinate's actuator authority the governed reference may "
                  "use (acceleration and drag-limited speed)", 1e-3, 1.0),
    ParameterSpec("joint_saturation", True, "safeguard (ours): the other forces react to the limited joint torque, "
                  "not to the demanded one; false = the paper's inverse dynamics"),
)


@dataclass(frozen=True)
class Safeguards:
    """The saturation safeguards of one law (module docstring); ``limits`` None: the actuators are unknown
    and none acts."""

    limits: ActuatorAuthority | None
    governor: bool
    governor_share: float
    joint_saturation: bool

    @classmethod
    def from_parameters(cls, p: Mapping[str, Any], limits: ActuatorAuthority | None) -> Safeguards:
        """From a law's resolved parameters and the injected limits."""
        return cls(limits, p["governor"], p["governor_share"], p["joint_saturation"])


class MultibodyLawOutput(NamedTuple):
    """Generalized force demand (model order; seed 003: F_x, F_y world, M0, tau1, tau2) and the sliding surfaces."""

    tau: np.ndarray
    surface: np.ndarray  # s per coordinate, model order


class MultibodyLawInputs(NamedTuple):
    """Checked inputs of one step (model order)."""

    position: np.ndarray
    velocity: np.ndarray
    reference_position: np.ndarray
    reference_velocity: np.ndarray
    reference_acceleration: np.ndarray


def ordered_gains(p: Mapping[str, Any], prefix: str, names: Sequence[str], model: MultibodyModel
                  ) -> dict[str, np.ndarray]:
    """Gain vectors ``prefix.name`` given in the parameter order (1 value broadcast), in model order."""
    n = model.nv
    out = {}
    for name in names:
        value = tuple(p[f"{prefix}.{name}"])
        if len(value) == 1:
            value = value * n
        if len(value) != n:
            msg = (f"parameter '{prefix}.{name}' has {len(value)} values, expected 1 or {n} "
                   "(one per coordinate, in the vehicle's parameter order)")
            raise ParameterError(msg)
        out[name] = model.from_parameter_order(value)
    return out


def check_law_gains(prefix: str, gains: Mapping[str, np.ndarray], *, control_period: float, rate: tuple[str, str],
                    model: MultibodyModel) -> None:
    """Every gain a positive vector (model order inside, named in the parameter order), and the discrete
    reaching rule dt gain / width <= 0.5 per coordinate for ``rate`` = (gain, width) (seed 003's tanh
    boundary layer sampled at dt)."""
    for name, value in gains.items():
        check_entries(f"{prefix}.{name}", tuple(model.to_parameter_order(value).tolist()), model.nv, "> 0")
    gain, width = rate
    worst = float(np.max(control_period * gains[gain] / gains[width]))
    if not worst <= 0.5:
        msg = (f"parameters '{prefix}.{gain}/{prefix}.{width}' break the rule control_period * {prefix}.{gain} / "
               f"{prefix}.{width} <= 0.5 (worst {worst:.3g}; shorten dt or widen the boundary layer)")
        raise ParameterError(msg)


def check_inputs(
    size: int,
    position: Sequence[float] | np.ndarray,
    velocity: Sequence[float] | np.ndarray,
    reference_position: Sequence[float] | np.ndarray,
    reference_velocity: Sequence[float] | np.ndarray,
    reference_acceleration: Sequence[float] | np.ndarray,
) -> MultibodyLawInputs:
    """Every input as a finite vector of ``size`` entries (MessageRejected otherwise)."""
    return MultibodyLawInputs(
        *(
            finite_array(n, v, size)
            for n, v in (
                ("position", position),
                ("velocity", velocity),
                ("reference position", reference_position),
                ("reference velocity", reference_velocity),
                ("reference acceleration", reference_acceleration),
            )
        )
    )


def resolve_direct_limits(model: MultibodyModel, q: np.ndarray, a: np.ndarray, tau: np.ndarray, limit: np.ndarray
                          ) -> np.ndarray:
    """The demand ``tau`` = M0 a + h0 with each directly driven coordinate S whose |tau_i| exceeds ``limit`` held at
    its limit, and the others F given the acceleration that torque produces (seed 003 eq. (7) split in S, F):
    a_S = M_SS^-1 (sat(tau_S) - h_S - M_SF a_F), tau_F = M_FF a_F + M_FS a_S + h_F."""
    over = np.abs(tau) > limit
    if not over.any():
        return tau
    m = model.mass_matrix(q)
    bias = tau - m @ a
    free = ~over
    held = np.clip(tau[over], -limit[over], limit[over])
    got = a.copy()
    got[over] = np.linalg.solve(m[np.ix_(over, over)], held - bias[over] - m[np.ix_(over, free)] @ a[free])
    out = m @ got + bias
    out[over] = held
    return out


class MultibodyLaw(abc.ABC):
    """The step every multibody law shares: a law gives the commanded acceleration and its surfaces.

    ``config`` has the nominal ``model``.  ``step`` checks the stamp order and the inputs (MessageRejected,
    state unchanged), forms e = q_d - q and e_dot, asks :meth:`acceleration` for (a, s), returns
    tau = M0 a + C0 q_dot + g0 + D0 + B0 (one nominal inverse-dynamics call) and, when tau, the surfaces and
    the new state (:meth:`pending`) are finite, lets the law keep that state (:meth:`accept`); a finite sample
    so far outside any motion that they would not be is refused, the state as it was.
    """

    def __init__(self, config: Any) -> None:
        self.config = config
        self._clock = StampOrder("controller")
        guard: Safeguards = config.safeguards
        self.governor = (ReferenceGovernor(config.model, guard.limits, guard.governor_share, config.control_period)
                         if guard.limits is not None and guard.governor else None)
        #: Per coordinate, the force the limits refused at the last step (demanded - delivered; model order).
        self.refused = np.zeros(config.model.nv)
        self._next_refused = self.refused

    @abc.abstractmethod
    def acceleration(self, h: float | None, reference_acceleration: np.ndarray, e: np.ndarray, e_dot: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """(commanded acceleration, sliding surfaces) for step length ``h`` (None at the first step)."""

    @abc.abstractmethod
    def accept(self) -> None:
        """Keep the state :meth:`acceleration` computed (called once the step has succeeded)."""

    def pending(self) -> Any:
        """The state :meth:`accept` would keep (checked finite first; default: none)."""
        return ()

    def step(
        self,
        stamp_ns: int,
        *,
        position: Sequence[float] | np.ndarray,
        velocity: Sequence[float] | np.ndarray,
        reference_position: Sequence[float] | np.ndarray,
        reference_velocity: Sequence[float] | np.ndarray,
        reference_acceleration: Sequence[float] | np.ndarray,
    ) -> MultibodyLawOutput:
        """Generalized force for the state and reference at ``stamp_ns`` (all model order)."""
        h = self._clock.check(stamp_ns)
        model = self.config.model
        x = check_inputs(model.nv, position, velocity, reference_position, reference_velocity, reference_acceleration)
        reference = (x.reference_position, x.reference_velocity, x.reference_acceleration)
        try:
            if self.governor is not None:
                reference = self.governor.govern(h, x.position, x.velocity, *reference)[:3]
            e = reference[0] - x.position
            e_dot = reference[1] - x.velocity
            a, s = self.acceleration(h, reference[2], e, e_dot)
            tau = model.inverse_dynamics(x.position, x.velocity, a)
            limits = self.config.safeguards.limits
            if limits is not None:
                demand = tau
                if self.config.safeguards.joint_saturation:
                    tau = resolve_direct_limits(model, x.position, a, tau, np.asarray(limits.direct, dtype=float))
                self._next_refused = np.where(tau != demand, demand - tau, tau - limits.deliver(x.position, tau))
        except (ArithmeticError, ValueError) as exc:   # math's domain error: a state of angles gone to infinity
            msg = f"the nominal model cannot be evaluated at the state of {stamp_ns} ns ({exc}): refused"
            raise MessageRejected(msg) from exc
        require_finite_state(f"controller force or state at {stamp_ns} ns", tau, s, self.pending(),
                             *reference, self._next_refused)
        self._clock.accept(stamp_ns)
        if self.governor is not None:
            self.governor.accept()
        self.refused = self._next_refused
        self.accept()
        return MultibodyLawOutput(tau, s)
