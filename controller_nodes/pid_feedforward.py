"""PID baseline with feed-forward of the restoring forces (method ``pid``), for any fully actuated vehicle.

What BlueROV2 users run (ArduSub's depth and attitude hold are PIDs), in the MIMO form of [F] (PID control
with gravity compensation): a PID on the world-frame pose error mapped to the body by J(eta)^T, plus the
nominal restoring forces g_hat(eta) so the integral does not have to carry weight and buoyancy::

    e   = eta_r - eta                        (angles wrapped to [-pi, pi) by ``ssa``)
    z_k = z_k-1 + h e_k-1                    (forward Euler between stamps; entries held by the anti-windup)
    d   = c eta_r_dot - J(eta) nu            (c = rate_weight: 0 derivative on the measurement, 1 on the error)
    tau = J(eta)^T (Kp e + Ki z + Kd d) + g_hat(eta),    g_hat(eta) = N(eta, 0) = g(eta)

Kp, Ki, Kd are diagonal (one gain per DOF).  For a set point (c = 0, Ki = 0) this is the PD with gravity
compensation of [F], stable by V = 1/2 nu^T M nu + 1/2 e^T Kp e: V_dot = -nu^T (J^T Kd J + D) nu <= 0 for
any SPD M (C skew-symmetric).  J^T (not J^-1) is what makes that hold; its columns are J's, read from the
model's ``kinematics`` of the unit vectors (:class:`~controller_nodes.models.FullyActuatedModel` has no
J^T of its own).  The derivative acts on the measured velocity (eta_dot = J nu; nothing is differenced),
so a step of the reference gives no derivative kick; with c = 1 the reference rate is fed forward too.

Anti-windup (conditional integration, clamping): when the unclipped tau_i exceeds max_wrench_i, entry j of
z is held on the next step if its increment would push that axis further out, i.e. if
sign(tau_i) (J^T)_ij Ki_j e_j > 0 for a saturated axis i; the other entries integrate.  Without limits
(max_wrench 0 = none) z integrates always.

The default gains are sized for a BlueROV2-class vehicle (about 20-32 kg with added mass, 0.4-0.6 kg m^2:
about 1.5 rad/s on the translations, 2.8 rad/s on the angles; the integral takes a 15 N current in about
10 s); a heavier vehicle sets its own in its scenario.
``surface`` is e1 = eta - eta_r (a PID has no sliding variable).  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from controller_nodes.models import DOFS5, Vector, per_dof
from controller_nodes.tracking import TrackingConfig, TrackingLaw, TrackingSample, tracking_error
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, check_entries, vector_parameter

__all__ = ["PIDGains", "PIDLaw", "PID_PARAMETERS", "pid_parameters"]


def pid_parameters(dofs: Sequence[str]) -> tuple[ParameterSpec, ...]:
    """The ``pid.*`` parameters for a vehicle of DOFs ``dofs`` (gain vectors one value per DOF or one for all)."""
    return (
        ParameterSpec("pid.kp", per_dof(dofs, 50.0, 4.0), "Kp on e = eta_r - eta (N/m, N m/rad); > 0"),
        ParameterSpec("pid.ki", per_dof(dofs, 15.0, 1.0), "Ki on the integral of e (N/(m s), N m/(rad s)); >= 0"),
        ParameterSpec("pid.kd", per_dof(dofs, 60.0, 2.0), "Kd on c eta_r_dot - J nu (N s/m, N m s/rad); >= 0"),
        ParameterSpec("pid.rate_weight", 0.0, "c: weight of eta_r_dot in the derivative term; 0 = derivative on "
                      "the measurement only, 1 = on the error", 0.0, 1.0),
        ParameterSpec("pid.restoring_feedforward", True, "add the nominal restoring forces g(eta) = N(eta, 0)"),
    )


#: The parameters of the 5-DOF vehicles (rov5).
PID_PARAMETERS: tuple[ParameterSpec, ...] = pid_parameters(DOFS5)


@dataclass(frozen=True)
class PIDGains:
    """Diagonal PID gains (one entry per DOF), the reference-rate weight c and the restoring feed-forward switch."""

    kp: Vector
    ki: Vector
    kd: Vector
    rate_weight: float
    restoring_feedforward: bool

    PARAMETERS = PID_PARAMETERS

    def __post_init__(self) -> None:
        """Kp > 0, Ki >= 0, Kd >= 0, every vector of one length, 0 <= c <= 1 (however the gains are built)."""
        n = self.size
        check_entries("pid.kp", self.kp, n, "> 0")
        check_entries("pid.ki", self.ki, n, ">= 0")
        check_entries("pid.kd", self.kd, n, ">= 0")
        if not 0.0 <= self.rate_weight <= 1.0:
            msg = f"parameter 'pid.rate_weight' = {self.rate_weight} breaks the rule 0 <= pid.rate_weight <= 1"
            raise ParameterError(msg)

    @property
    def size(self) -> int:
        """Entries per gain vector (the DOF count)."""
        return len(self.kp)

    @staticmethod
    def parameters(dofs: Sequence[str]) -> tuple[ParameterSpec, ...]:
        """The parameters for a vehicle of DOFs ``dofs`` (:func:`pid_parameters`)."""
        return pid_parameters(dofs)

    @classmethod
    def from_resolved(cls, p: Mapping[str, Any], dofs: Sequence[str]) -> PIDGains:
        """From resolved ``pid.*`` parameters for a vehicle of DOFs ``dofs`` (lengths checked here, naming the
        DOFs; the rules in ``__post_init__``)."""
        axes = tuple(dofs)
        return cls(vector_parameter(p, "pid.kp", axes), vector_parameter(p, "pid.ki", axes),
                   vector_parameter(p, "pid.kd", axes), p["pid.rate_weight"], p["pid.restoring_feedforward"])


class PIDLaw(TrackingLaw):
    """tau = J^T (Kp e + Ki z + Kd (c eta_r_dot - J nu)) + g_hat(eta) with the integral z and its anti-windup
    (module docstring)."""

    STATE = ("integral", "held", "_last_error")

    def __init__(self, config: TrackingConfig) -> None:
        super().__init__(config)
        self.gains: PIDGains = config.gains
        n = self.n
        self._units = tuple(tuple(1.0 if k == i else 0.0 for k in range(n)) for i in range(n))
        self.integral: list[float] = [0.0] * n
        #: entries of the integral held on the next step (anti-windup), decided at the last step
        self.held: tuple[bool, ...] = (False,) * n
        self._last_error: Vector | None = None

    def compute(self, sample: TrackingSample) -> tuple[Vector, Vector]:
        """Advance the integral over ``sample.h`` (not on the first sample) and return tau (module docstring)."""
        g = self.gains
        n = self.n
        h = sample.h
        last = self._last_error
        if h is not None and last is not None:
            for j in range(n):
                if not self.held[j]:
                    self.integral[j] += h * last[j]
        eta, nu = sample.eta, sample.nu
        e1, _, eta_dot = tracking_error(self.model, eta, nu, sample.eta_r, sample.eta_r_dot)
        e = tuple([-x for x in e1])
        c = g.rate_weight
        z = self.integral
        w = [g.kp[j] * e[j] + g.ki[j] * z[j] + g.kd[j] * (c * sample.eta_r_dot[j] - eta_dot[j]) for j in range(n)]
        cols = [self.model.kinematics(eta, unit) for unit in self._units]     # cols[i][j] = J_ji = (J^T)_ij
        tau = [sum([cols[i][j] * w[j] for j in range(n)]) for i in range(n)]
        if g.restoring_feedforward:
            restoring = self.model.n_vector(eta, self._zero)
            tau = [tau[i] + restoring[i] for i in range(n)]
        lim = self.config.max_wrench
        out = [1.0 if tau[i] > lim[i] else (-1.0 if tau[i] < -lim[i] else 0.0) for i in range(n)]
        self.held = tuple([any(out[i] * cols[i][j] * g.ki[j] * e[j] > 0.0 for i in range(n)) for j in range(n)])
        self._last_error = e
        return tuple(tau), e1
