"""The core contract of the laws and observers of this package: small Protocols and their named results.

Every law and observer core is a plain class with ``step(stamp_ns, *, ...)``: the stamp (integer ns)
positional, every input keyword-only, a NamedTuple returned.  A core raises
:class:`~marine_msgs_py.errors.MessageRejected` and keeps its state on NaN/Inf, wrong sizes or a stamp
not later than its previous one.  Nodes, the in-process loops, replay and tests program against these
Protocols, never against a concrete law:

* :class:`XAUVLaw` (seed 002 dynamics laws: fttsmc, ismc, fuzzy_pid, backstepping; registry
  :mod:`controller_nodes.xauv_laws`) -> :class:`ControlOutput`;
* :class:`XAUVDisturbanceObserver` (the FTEDOs, :mod:`controller_nodes.ftedo`) -> :class:`ObserverOutput`;
* :class:`Target5Law` (seed 001 PNTSMC, PTSMC, TSMC; registry :mod:`controller_nodes.target5_laws`)
  -> :class:`Target5ControlOutput`;
* :class:`Arm6Law` (seed 000 FT-PP-SMC-IS, NFTSMC, AFTSMC; registry :mod:`controller_nodes.arm6_laws`)
  -> :class:`Arm6ControlOutput`.

State layouts: XAUV ``state`` = [x, y, z, theta, psi, u, v, w, q, r] (NED/FRD); rov5 and target5 ``eta`` =
(x, y, z, theta, psi), ``nu`` = (u, v, w, q, r); wrenches (X, Y, Z, M, N) FRD, target5's (X, Z, M, N)
(no sway actuator).  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, NamedTuple, Protocol

__all__ = [
    "Arm6ControlOutput", "Arm6Law", "ControlOutput", "LawSpec", "ObserverOutput", "Target5ControlOutput",
    "Target5Law", "TrackingOutput", "XAUVDisturbanceObserver", "XAUVLaw",
]

Vector5 = tuple[float, float, float, float, float]
_ZERO5: Vector5 = (0.0, 0.0, 0.0, 0.0, 0.0)


class ControlOutput(NamedTuple):
    """One XAUV control step: the demanded thrust and rudder moments, and the surfaces (0 if the law has none)."""

    stamp_ns: int
    thrust: float      # X_T, N (unsaturated; the plant clips to +-X_max)
    tau_q: float       # tau_q_d, N m (FRD)
    tau_r: float       # tau_r_d, N m (FRD)
    s_u: float
    s_q: float
    s_r: float
    delta_thrust_hat: float   # DeltaX_hat of seed 002 eq. (48), N (0 without the RBFNN)


class ObserverOutput(NamedTuple):
    """FTEDO estimates at one stamp: accelerations D, the same as forces (inertia D), kinematic D."""

    stamp_ns: int
    d_u: float
    d_q: float
    d_r: float
    force_u: float     # (m - X_udot) D_u, N       -> disturbance/estimate force.x
    moment_q: float    # (I_yy - M_qdot) D_q, N m  -> disturbance/estimate torque.y (FRD)
    moment_r: float    # (I_zz - N_rdot) D_r, N m  -> disturbance/estimate torque.z (FRD)
    d_alpha: float     # -> disturbance/kinematic_estimate x
    d_beta: float      # -> disturbance/kinematic_estimate y
    d_u_dot: float
    d_q_dot: float
    d_r_dot: float
    d_alpha_dot: float
    d_beta_dot: float


class Target5ControlOutput(NamedTuple):
    """One control step of a seed 001 law (channels in the order delta, beta, alpha, Z_e)."""

    stamp_ns: int
    wrench: tuple[float, float, float, float]     # (X, Z, M, N) = (T_u, T_w, T_q, T_r) FRD, clipped
    demand: tuple[float, float, float, float]     # the same before clipping
    surfaces: tuple[float, float, float, float]   # S_1..S_4 of eq. (32)
    estimate: tuple[float, float, float, float]   # RBF Delta_hat (u, q, r, w) of eq. (38); 0 without RBF
    saturated: bool


class XAUVLaw(Protocol):
    """A seed 002 dynamics law: (X_T, tau_q_d, tau_r_d) from the state, guidance command and FTEDO forces."""

    def step(self, stamp_ns: int, *, state: Sequence[float], command: Sequence[float],
             command_rates: Sequence[float], estimate_forces: Sequence[float]) -> ControlOutput:
        """``command`` = (u_d, q_d, r_d), ``command_rates`` their derivatives, ``estimate_forces`` = (F_u, M_q, M_r)."""


class XAUVDisturbanceObserver(Protocol):
    """The seed 002 disturbance observers, driven by the state and the actuators the plant applied."""

    def step(self, stamp_ns: int, *, state: Sequence[float], fins: Sequence[float], thrust: float) -> ObserverOutput:
        """``fins`` applied at t_k (four angles, rad), ``thrust`` (N) held over the last period."""


class Target5Law(Protocol):
    """A seed 001 law: (T_u, T_w, T_q, T_r) from (eta, nu) and the guidance's LOS and transformed errors."""

    def step(self, stamp_ns: int, *, eta: Sequence[float], nu: Sequence[float], los: Sequence[float],
             los_rate: Sequence[float], eps: Sequence[float], eps_dot: Sequence[float], zeta: Sequence[float],
             zeta_dot: Sequence[float]) -> Target5ControlOutput:
        """``los`` = (delta, beta, alpha, Z_e, x_e, y_e, z_e) and rates; eps, zeta per channel with rates."""


class Arm6ControlOutput(NamedTuple):
    """One control step of a seed 000 arm law (joint1..joint6).  ``lower`` / ``upper`` / ``auxiliary`` are
    None for the laws without a funnel or an anti-windup state (the baselines)."""

    stamp_ns: int
    torque: tuple[float, ...]              # N m, clipped to the torque limits (what is published)
    demanded: tuple[float, ...]            # before clipping
    surface: tuple[float, ...]             # sliding variable s per joint
    lower: tuple[float, ...] | None        # funnel: e = q - q_d must stay above -lower (rad)
    upper: tuple[float, ...] | None        # funnel: e must stay below upper (rad)
    auxiliary: tuple[float, ...] | None    # anti-windup state zeta


class Arm6Law(Protocol):
    """A seed 000 arm law: joint torques from the joint state and the joint reference."""

    def step(self, stamp_ns: int, *, position: Sequence[float], velocity: Sequence[float],
             reference_position: Sequence[float], reference_velocity: Sequence[float],
             reference_acceleration: Sequence[float]) -> Arm6ControlOutput:
        """q, qdot (rad, rad/s) and q_d, qdot_d, qddot_d, six values each."""


class LawSpec(NamedTuple):
    """One entry of a law registry (``<vehicle>_laws.py``, keyed by ``method``): the config class
    (with ``PARAMETERS`` and ``from_parameters``), the core class and what the law is."""

    config_class: Any
    core_class: Any
    description: str

    @property
    def parameters(self) -> tuple[Any, ...]:
        """The law's parameter schema (ParameterSpec tuple)."""
        return tuple(self.config_class.PARAMETERS)
