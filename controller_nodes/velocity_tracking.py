"""Body-velocity tracking of LOS guidance commands (method ``los_velocity``), for any vehicle of the model
interface :class:`~controller_nodes.models.FullyActuatedModel` that acts on some of its body velocities only,
such as an AUV with surge and yaw thrust (no paper; the inner loop an LOS / FTLOS guidance drives).

The guidance gives the surge speed, pitch rate and yaw rate commands nu_c = (u_d, q_d, r_d) and their time
derivatives (:mod:`guidance_node.ftlos`).  With nu_d the body velocity that is nu_c on u, q, r and 0 on v, w, p
(and nu_dot_d likewise), the law is inverse dynamics with a PI on the velocity error, on the controlled
velocities only::

    e   = nu_d - nu
    z_k = z_k-1 + h e_k-1                        (held while the axis is at max_wrench and e pushes it out)
    tau = S (M (nu_dot_d + Kp e + Ki z) + N(eta, nu))

With a water-track reading (the body velocity through the water (u_r, v_r, w_r), ``water_velocity``) the model
is taken on the velocity through the water, as the plant's is (the model's coefficients are for it): with
nu_r = (u_r, v_r, w_r, p, q, r) and the current in the body v_c = (u, v, w) - (u_r, v_r, w_r), constant in the
world, whose body rate is -omega x v_c,

    tau = S (M (nu_dot_d + Kp e + Ki z + (omega x v_c, 0)) + N(eta, nu_r))

which is the inverse of M nu_r_dot + N(eta, nu_r) = tau (Fossen 2011, Property 8.1) for nu to follow nu_d.  On
the ground velocity instead, the model's Munk moment and damping are those of the wrong water speed: the error
the PI must take changes with the heading, and in a 0.2 m/s current the REMUS twin's heading loop goes unstable
(marine_vehicles/fossen6/README.md, "Currents").

S the diagonal selection of the controlled DOFs (``los_velocity.controlled``: names of the body velocities,
``u``, ``v``, ``w``, ``p``, ``q``, ``r``; the others' entries of tau are 0, so the allocation is asked for no
force it has no thruster for).  On a controlled axis, with the model exact and no coupling through M from the
uncontrolled ones, e_dot = -Kp e - Ki z: the error decays with the PI's poles; the integral takes a constant
disturbance.  A vehicle whose restoring moments keep roll and pitch (BG > 0) and whose damping keeps the
uncontrolled sway and heave bounded needs nothing more.  Gains per controlled DOF: ``los_velocity.kp`` (1/s),
``los_velocity.ki`` (1/s^2).  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from controller_nodes.models import FullyActuatedModel, Vector
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import finite_vector, stamp_ns_of
from marine_msgs_py.parameters import ParameterSpec, check_entries, resolve_parameters, vector_parameter
from marine_msgs_py.stamps import StampOrder

__all__ = ["BODY_VELOCITIES", "VELOCITY_TRACKING_PARAMETERS", "VelocityTracking", "VelocityTrackingConfig",
           "VelocityTrackingOutput"]

#: The body velocities of a 6-DOF vehicle, in the order of nu.
BODY_VELOCITIES = ("u", "v", "w", "p", "q", "r")
#: Where the guidance's (u_d, q_d, r_d) sit in nu.
_COMMANDED = (0, 4, 5)

VELOCITY_TRACKING_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("los_velocity.controlled", ["u", "q", "r"],
                  f"body velocities the law acts on (some of {' '.join(BODY_VELOCITIES)}); the others' wrench is 0",
                  read_only=True),
    ParameterSpec("los_velocity.kp", [2.0], "Kp on e = nu_d - nu, one per controlled velocity or one for all "
                  "(1/s); > 0"),
    ParameterSpec("los_velocity.ki", [0.5], "Ki on the integral of e, one per controlled velocity or one for all "
                  "(1/s^2); >= 0"),
)


class VelocityTrackingOutput(NamedTuple):
    """One step: the body wrench (X, Y, Z, K, M, N) FRD and the velocity error e = nu_d - nu."""

    stamp_ns: int
    wrench: Vector
    error: Vector


@dataclass(frozen=True)
class VelocityTrackingConfig:
    """Validated parameters and the nominal model."""

    model: FullyActuatedModel
    controlled: tuple[int, ...]
    kp: tuple[float, ...]
    ki: tuple[float, ...]
    max_wrench: tuple[float, ...]

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: FullyActuatedModel,
                        max_wrench: Sequence[float]) -> VelocityTrackingConfig:
        """From a flat parameter mapping; ParameterError naming the key and the rule."""
        if len(model.dofs) != len(BODY_VELOCITIES):
            msg = f"los_velocity needs a 6-DOF model (nu = {' '.join(BODY_VELOCITIES)}), this one has {model.dofs}"
            raise ParameterError(msg)
        p = resolve_parameters(VELOCITY_TRACKING_PARAMETERS, given)
        names = list(p["los_velocity.controlled"])
        unknown = [n for n in names if n not in BODY_VELOCITIES]
        if unknown or not names or len(set(names)) != len(names):
            msg = (f"parameter 'los_velocity.controlled' = {names} breaks the rule: distinct names among "
                   f"{list(BODY_VELOCITIES)}, at least one")
            raise ParameterError(msg)
        controlled = tuple(sorted(BODY_VELOCITIES.index(n) for n in names))
        axes = tuple(BODY_VELOCITIES[i] for i in controlled)
        kp = vector_parameter(p, "los_velocity.kp", axes)
        ki = vector_parameter(p, "los_velocity.ki", axes)
        check_entries("los_velocity.kp", kp, axes, "> 0")
        check_entries("los_velocity.ki", ki, axes, ">= 0")
        return cls(model, controlled, kp, ki, tuple(math.inf if x == 0.0 else x for x in max_wrench))


class VelocityTracking:
    """tau = S (M (nu_dot_d + Kp e + Ki z) + N(eta, nu)) with the anti-windup integral (module docstring)."""

    def __init__(self, config: VelocityTrackingConfig) -> None:
        self.config = config
        self.model = config.model
        self._order = StampOrder("velocity tracking")
        self._integral = [0.0] * len(config.controlled)
        self._held = [False] * len(config.controlled)
        self._last_error: tuple[float, ...] | None = None

    def step(self, stamp_ns: Any, *, eta: Sequence[float], nu: Sequence[float], command: Sequence[float],
             command_rate: Sequence[float], water_velocity: Sequence[float] | None = None) -> VelocityTrackingOutput:
        """The wrench for the sample at ``stamp_ns``: pose eta (x y z phi theta psi), body velocity nu over
        ground, ``command`` (u_d, q_d, r_d), ``command_rate`` (their time derivatives) and, if measured, the body
        velocity through the water (u_r, v_r, w_r) (module docstring).  MessageRejected (state unchanged) on a
        non-finite input, a wrong size or a stamp not after the previous one."""
        eta6, nu6 = finite_vector("eta", eta, 6), finite_vector("nu", nu, 6)
        c, cr = finite_vector("velocity command", command, 3), finite_vector("velocity command rate", command_rate, 3)
        water = None if water_velocity is None else finite_vector("water velocity", water_velocity, 3)
        h = self._order.check(stamp_ns)
        stamp = stamp_ns_of(stamp_ns)
        nu_d = [0.0] * 6
        nu_dot_d = [0.0] * 6
        for k, i in enumerate(_COMMANDED):
            nu_d[i], nu_dot_d[i] = c[k], cr[k]
        cfg = self.config
        z = list(self._integral)
        if self._last_error is not None and h is not None:
            for k in range(len(cfg.controlled)):
                if not self._held[k]:
                    z[k] += h * self._last_error[k]
        error = tuple(nu_d[i] - nu6[i] for i in cfg.controlled)
        a = list(nu_dot_d)
        for k, i in enumerate(cfg.controlled):
            a[i] += cfg.kp[k] * error[k] + cfg.ki[k] * z[k]
        if water is None:
            nu_model = nu6
        else:   # the current's transport: v_c = nu_linear - water, its body rate -omega x v_c
            p, q, r = nu6[3], nu6[4], nu6[5]
            c0, c1, c2 = nu6[0] - water[0], nu6[1] - water[1], nu6[2] - water[2]
            a[0] += q * c2 - r * c1
            a[1] += r * c0 - p * c2
            a[2] += p * c1 - q * c0
            nu_model = (water[0], water[1], water[2], p, q, r)
        m_a = self.model.inertia_times(a)
        n = self.model.n_vector(eta6, nu_model)
        tau = [0.0] * 6
        for i in cfg.controlled:
            tau[i] = m_a[i] + n[i]
        lim = cfg.max_wrench
        held = [False] * len(cfg.controlled)
        for k, i in enumerate(cfg.controlled):
            held[k] = (tau[i] > lim[i] and error[k] > 0.0) or (tau[i] < -lim[i] and error[k] < 0.0)
            tau[i] = min(max(tau[i], -lim[i]), lim[i])
        if not all(math.isfinite(x) for x in tau):
            msg = f"velocity tracking wrench is not finite at {stamp} ns: not published"
            raise MessageRejected(msg)
        self._order.accept(stamp)
        self._last_error, self._held, self._integral = error, held, z
        return VelocityTrackingOutput(stamp, tuple(tau), tuple(nu_d[i] - nu6[i] for i in range(6)))
