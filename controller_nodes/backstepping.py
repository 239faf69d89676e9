"""Method 3 of seed 002 (Table 7): backstepping dynamics law, the family of ref. [41].

Miao et al. (ISA Trans. 2017, 67, 107-130) follow a spatial path with a two-step backstepping: step 1
(kinematics) gives virtual velocities, step 2 (dynamics) makes the velocities track them through
the vehicle model.  Seed 002 gives neither the law nor the gains.  Here step 1 is the guidance core
(classical LOS + kinematic law, ``guidance/command`` = (u_d, q_d, r_d) = alpha), and step 2, per axis
a in (u, q, r), with z_a = nu_a - alpha_a and f, g of eq. (9) from the vehicle's model
(:class:`~controller_nodes.auv_models.FinnedAUVModel`, injected by its roles)::

    V2      = V1 + 1/2 sum_a z_a^2
    a_cmd   = -f_a - D_hat_a + alpha_dot_a - k_a z_a - eta_a tanh(z_a / epsilon_a)
    tau_a   = inertia_a * a_cmd = (1/g_a) a_cmd

so z_a' = -k_a z_a - eta_a tanh(z_a / epsilon_a) + (D_a - D_hat_a).  The tanh term is the smooth
robust term the [41] family adds for the bounded uncertainty (|D - D_hat| <= eta gives ultimate
bound ~ epsilon).  The cross term of a full backstepping (-dV1/d nu, which cancels the coupling of
step 1) needs the guidance errors, which are not on the controller's inputs (``odom``,
``guidance/command``, ``disturbance/estimate``): the design is the cascade form, step 1 ISS in the
velocity error.  D_hat = the FTEDO estimate when ``use_disturbance_estimate`` is true, else 0.
Backstepping has no sliding surface: the ``s_*`` outputs are 0.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from controller_nodes.auv_models import ControlOutput, FinnedAUVModel
from controller_nodes.los_baseline import AXES, StepGate, Triple, axis_inputs
from marine_msgs_py.component import require_finite_state
from marine_msgs_py.parameters import (
    ParameterSpec,
    check_entries,
    resolve_parameters,
    vector_parameter,
)

__all__ = ["BACKSTEPPING_PARAMETERS", "BacksteppingConfig", "BacksteppingLaw"]

BACKSTEPPING_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("k", [1.0, 1.0, 1.0], "step-2 gain k of -k z (u, q, r) (1/s)"),
    ParameterSpec("eta", [0.0, 0.0, 0.0], "robust term gain eta of -eta tanh(z / epsilon) (u, q, r) (m/s^2, rad/s^2)"),
    ParameterSpec("epsilon", [0.05, 0.05, 0.05], "width epsilon of tanh(z / epsilon) (u, q, r) (m/s, rad/s)"),
    ParameterSpec("use_disturbance_estimate", True, "subtract the FTEDO estimate D_hat"),
)


@dataclass(frozen=True)
class BacksteppingConfig:
    """Validated backstepping gains (seed 002 prints none; ours, ``marine_vehicles/xauv/README.md``, baselines)."""

    PARAMETERS = BACKSTEPPING_PARAMETERS

    model: FinnedAUVModel
    k: Triple
    eta: Triple
    epsilon: Triple
    use_disturbance_estimate: bool

    def __post_init__(self) -> None:
        """Refuses gains that break the law's rules (however the config is built)."""
        check_entries("k", self.k, AXES, "> 0")                # V2' <= -k z^2 + ...: k > 0
        check_entries("eta", self.eta, AXES, ">= 0")           # robust term: eta >= 0
        check_entries("epsilon", self.epsilon, AXES, "> 0")    # tanh width: epsilon > 0

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: FinnedAUVModel) -> BacksteppingConfig:
        """Build from a flat parameter mapping for ``model`` (checked in ``__post_init__``)."""
        p = resolve_parameters(BACKSTEPPING_PARAMETERS, given)
        return cls(
            model,
            vector_parameter(p, "k", AXES),
            vector_parameter(p, "eta", AXES),
            vector_parameter(p, "epsilon", AXES),
            p["use_disturbance_estimate"],
        )


class BacksteppingLaw:
    """Step 2 of the backstepping design on (u, q, r); stateless apart from the stamp."""

    def __init__(self, config: BacksteppingConfig) -> None:
        self.config = config
        self.model = config.model
        self.reset()

    def reset(self) -> None:
        """Forget the stamps."""
        self._gate = StepGate()

    def step(
        self, stamp_ns: int, *, state: Sequence[float], command: Sequence[float],
        command_rates: Sequence[float], estimate_forces: Sequence[float],
    ) -> ControlOutput:
        """(X_T, tau_q_d, tau_r_d) at ``stamp_ns``; MessageRejected (state unchanged) on bad inputs."""
        self._gate.check(stamp_ns, state, command, command_rates, estimate_forces)
        c = self.config
        a = axis_inputs(self.model, state, command, command_rates, estimate_forces)
        z = a.z
        out = [0.0, 0.0, 0.0]
        for i in range(3):
            d_hat = a.d_hat[i] if c.use_disturbance_estimate else 0.0
            acc = (-a.f[i] - d_hat + a.nu_d_dot[i] - c.k[i] * z[i]
                   - c.eta[i] * math.tanh(z[i] / c.epsilon[i]))
            out[i] = a.inertia[i] * acc
        require_finite_state(f"controller output at {stamp_ns} ns", out)
        self._gate.accept(stamp_ns)
        return ControlOutput(stamp_ns, out[0], out[1], out[2], 0.0, 0.0, 0.0, 0.0)
