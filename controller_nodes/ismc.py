"""Method 1 of seed 002 (Table 7): adaptive integral sliding mode control, the family of ref. [39].

Van (ISA Trans. 2019, 90, 30-40) tracks with an integral sliding surface, a reaching law whose
switching gain adapts to the surface size, a boundary layer against chattering and a disturbance
observer.  Seed 002 gives neither the law nor the gains (Table 7 calls it "integral terminal sliding
mode"; the reference is the adaptive integral SMC, which we follow).  Per axis a in (u, q, r), with
the rate error z_a = nu_a - nu_d,a from the guidance command and the model split of eq. (9)::

    s_a     = z_a + lambda_a int z_a dt                                      integral sliding surface
    rho_a'  = gamma_a (|s_a| - phi_a)    while |s_a| > phi_a, else 0,  0 <= rho_a <= rho_max,a
    a_cmd   = -f_a - D_hat_a + nu_d_dot,a - lambda_a z_a - k_a s_a - rho_a sat(s_a / phi_a)
    tau_a   = inertia_a * a_cmd        (X_T for u, tau_q_d, tau_r_d for q, r)

so that s_a' = -k_a s_a - rho_a sat(s_a / phi_a) + (D_a - D_hat_a).  The adaptation stops inside the
boundary layer (dead zone), so rho does not drift on the chatter-free residual; it is projected on
[0, rho_max].  D_hat is the FTEDO estimate on ``disturbance/estimate`` (Van's disturbance observer
role) when ``use_disturbance_estimate`` is true, else 0.

Discretisation (as in :mod:`controller_nodes.fttsmc`): dt from consecutive stamps, dt = 0 on
the first call; int z by a rectangle step with the current z (held by the shared conditional-
integration anti-windup of :mod:`controller_nodes.los_baseline` while the previous command
was at the actuator limit and z asks for more), then s, then rho by a rectangle step with the
current |s|, then tau with the updated rho.  f, g and the actuator limits come from the vehicle's
model (:class:`~controller_nodes.auv_models.FinnedAUVModel`), injected by its roles.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from controller_nodes.auv_models import ControlOutput, FinnedAUVModel
from controller_nodes.los_baseline import (
    AXES,
    AxisInputs,
    RateErrorIntegral,
    StepGate,
    Triple,
    actuator_limits,
    axis_inputs,
)
from marine_msgs_py.component import Checkpoint
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.mathutils import sat
from marine_msgs_py.parameters import (
    ParameterSpec,
    check_entries,
    resolve_parameters,
    vector_parameter,
)

__all__ = ["ISMCConfig", "ISMCLaw", "ISMC_PARAMETERS"]

ISMC_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("lambda", [0.2, 0.5, 0.5], "integral gain of s = z + lambda int z (u, q, r) (1/s)"),
    ParameterSpec("k", [1.0, 1.0, 1.0], "linear reaching gain k of -k s (u, q, r) (1/s)"),
    ParameterSpec("rho0", [0.0, 0.0, 0.0], "initial switching gain rho(0) (u, q, r) (m/s^2, rad/s^2)"),
    ParameterSpec("gamma", [0.5, 0.5, 0.5], "adaptation rate of rho' = gamma (|s| - phi) (u, q, r) (1/s)"),
    ParameterSpec("rho_max", [0.2, 0.2, 0.2], "projection bound of rho (u, q, r) (m/s^2, rad/s^2)"),
    ParameterSpec("phi", [0.02, 0.02, 0.02], "boundary layer width of sat(s / phi) (u, q, r) (m/s, rad/s)"),
    ParameterSpec("use_disturbance_estimate", True, "subtract the FTEDO estimate D_hat (Van 2019's observer role)"),
)


@dataclass(frozen=True)
class ISMCConfig:
    """Validated adaptive ISMC gains (seed 002 prints none; ours, ``marine_vehicles/xauv/README.md``, baselines)."""

    PARAMETERS = ISMC_PARAMETERS

    model: FinnedAUVModel
    lam: Triple
    k: Triple
    rho0: Triple
    gamma: Triple
    rho_max: Triple
    phi: Triple
    use_disturbance_estimate: bool

    def __post_init__(self) -> None:
        """Refuses gains that break the law's rules (however the config is built)."""
        check_entries("lambda", self.lam, AXES, "> 0")     # s = z + lambda int z: Hurwitz sliding dynamics
        check_entries("k", self.k, AXES, "> 0")            # exponential reaching
        check_entries("phi", self.phi, AXES, "> 0")        # boundary layer
        check_entries("rho0", self.rho0, AXES, ">= 0")
        check_entries("gamma", self.gamma, AXES, ">= 0")
        check_entries("rho_max", self.rho_max, AXES, ">= 0")
        for axis, r0, rm in zip(AXES, self.rho0, self.rho_max):
            if not r0 <= rm:
                msg = f"parameters 'rho0[{axis}]' = {r0}, 'rho_max[{axis}]' = {rm} break the rule rho0 <= rho_max"
                raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: FinnedAUVModel) -> ISMCConfig:
        """Build from a flat parameter mapping for ``model`` (checked in ``__post_init__``)."""
        p = resolve_parameters(ISMC_PARAMETERS, given)
        return cls(
            model, vector_parameter(p, "lambda", AXES),
            vector_parameter(p, "k", AXES), vector_parameter(p, "rho0", AXES), vector_parameter(p, "gamma", AXES),
            vector_parameter(p, "rho_max", AXES), vector_parameter(p, "phi", AXES), p["use_disturbance_estimate"],
        )


class ISMCLaw:
    """Adaptive integral SMC on (u, q, r); keeps the surface integrals and the adaptive gains."""

    def __init__(self, config: ISMCConfig) -> None:
        self.config = config
        self.model = config.model
        self.reset()

    def reset(self) -> None:
        """Integrals to 0, rho to rho0, forget the stamps."""
        self._gate = StepGate()
        self._integral = RateErrorIntegral()
        self.rho: list[float] = list(self.config.rho0)
        self._previous = (0.0, 0.0, 0.0)

    def step(
        self, stamp_ns: int, *, state: Sequence[float], command: Sequence[float],
        command_rates: Sequence[float], estimate_forces: Sequence[float],
    ) -> ControlOutput:
        """(X_T, tau_q_d, tau_r_d) at ``stamp_ns``; MessageRejected (state unchanged) on bad inputs, or a finite
        sample so far outside any motion that the output or the state would not be finite."""
        dt = self._gate.check(stamp_ns, state, command, command_rates, estimate_forces)
        c = self.config
        a: AxisInputs = axis_inputs(self.model, state, command, command_rates, estimate_forces)
        z = a.z
        limits = actuator_limits(self.model, a.nu[0])
        checkpoint = Checkpoint(self, ("rho", "_integral"))
        integral = self._integral.advance(dt, z, self._previous, limits)
        out = [0.0, 0.0, 0.0]
        surfaces = [0.0, 0.0, 0.0]
        for i in range(3):
            s = z[i] + c.lam[i] * integral[i]
            excess = abs(s) - c.phi[i]
            if excess > 0.0:
                rho = self.rho[i] + dt * c.gamma[i] * excess
                self.rho[i] = min(rho, c.rho_max[i])
            d_hat = a.d_hat[i] if c.use_disturbance_estimate else 0.0
            acc = (-a.f[i] - d_hat + a.nu_d_dot[i] - c.lam[i] * z[i] - c.k[i] * s
                   - self.rho[i] * sat(s / c.phi[i], 1.0))
            out[i] = a.inertia[i] * acc
            surfaces[i] = s
        checkpoint.keep_if_finite(f"controller output or state at {stamp_ns} ns", out, surfaces, integral)
        self._previous = (out[0], out[1], out[2])
        self._gate.accept(stamp_ns)
        return ControlOutput(stamp_ns, out[0], out[1], out[2], surfaces[0], surfaces[1], surfaces[2], 0.0)
