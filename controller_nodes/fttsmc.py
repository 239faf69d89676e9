"""FTTSMC dynamics laws of seed 002 section 3.3 with the RBFNN thrust-saturation compensator.

Per control step (stamp t_k, integer ns) the core gets the state (``odom``), the guidance command
(u_d, q_d, r_d) with its derivatives, and the FTEDO estimates as forces (``disturbance/estimate``:
F_u = (m - X_udot) D_u, M_q = (I_yy - M_qdot) D_q, M_r = (I_zz - N_rdot) D_r; the law uses
D_hat = g F, g of eq. (9)).  Output: (X_T, tau_q_d, tau_r_d) for the allocator.

Yaw, eq. (29)-(33)::

    z_r = r - r_d,   s_r = z_r + c1 int z_r + c2 int sig^r6(z_r)
    tau_r_d = (1/g_r) (-f_r - D_r + r_d_dot - c1 z_r - c2 sig^r6(z_r) - k7 s_r - k8 sig^r7(s_r))

Pitch, eq. (41)-(43): the same with (q, c3, c4, r8, k9, k10, r9).  Surge, eq. (45)-(47)::

    X_T = (1/g_u) (-f_u - D_u + u_d_dot - c5 z_u - c6 sig^r10(z_u) - k11 s_u - k12 sig^r11(s_u))
          - DeltaX_hat

RBFNN compensator, eq. (48)-(49), DeltaX_hat = W^T phi(x) with Gaussian phi_j(x) =
exp(-(x - c_j)^2 / (2 b^2)) of the normalised nominal thrust x = X_nom / X_max (X_nom: X_T before
the compensator; the saturation error DeltaX_T = sat(X_T) - X_T is a function of the command).
Update (signs from the Lyapunov function V = s_u^2 / 2 + W_tilde^T W_tilde / (2 k13))::

    W_dot = k13 g_u s_u phi - k14 (DeltaX_hat - DeltaX_T) phi

the k14 term being the gradient step on the compensator's own error DeltaX_tilde_T (known to the
controller: it knows its last command and X_max).  Weights are clipped to |W_j| <= weight_limit
(projection), so the estimate cannot wind up while the propeller stays saturated.

Anti-windup (ours, ``marine_vehicles/xauv/README.md``), conditional integration: the integrals of a surface are
held while the previous |s| exceeds ``integration_band`` (reaching phase: the fins or the
propeller are saturated, and the integral would otherwise wind up and then decay at the
sliding-phase rate c1 + c2 ~ 0.02 1/s of Table 4), and the surge integrals also while the previous
command was beyond +-X_max and z_u asks for still more thrust of that sign.  In the sliding phase
(|s| small) the laws are the paper's.

Without the observer (``use_disturbance_estimate`` false, as the baselines have it) D_hat = 0 in all
three laws: the integral terms of the surfaces and the robust terms alone reject the disturbance.

Discretisation: dt from consecutive stamps; integrals and W by explicit (rectangle) steps with the
current error, dt = 0 on the first call (integrals start at 0).

f, g and the inertias come from the vehicle's model (:class:`~controller_nodes.auv_models.FinnedAUVModel`),
injected by its roles.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

from controller_nodes.auv_models import ControlOutput, FinnedAUVModel
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import finite_state, finite_vector, named_tuple, sig
from marine_msgs_py.parameters import (
    ParameterSpec,
    check_entries,
    check_in_open_unit_interval,
    check_positive,
    resolve_parameters,
    vector_parameter,
)
from marine_msgs_py.stamps import StampOrder

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = ["FTTSMCConfig", "FTTSMCLaw", "FTTSMC_PARAMETERS"]

_GAINS = ("c1", "c2", "c3", "c4", "c5", "c6", "k7", "k8", "k9", "k10", "k11", "k12", "k13", "k14")
_EXPONENTS = ("r6", "r7", "r8", "r9", "r10", "r11")

FTTSMC_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("c1", 0.01, "eq. (30) yaw surface: gain of int z_r (Table 4)"),
    ParameterSpec("c2", 0.008, "eq. (30) yaw surface: gain of int sig^r6(z_r) (Table 4)"),
    ParameterSpec("c3", 0.01, "eq. (41) pitch surface: gain of int z_q (Table 4)"),
    ParameterSpec("c4", 0.008, "eq. (41) pitch surface: gain of int sig^r8(z_q) (Table 4)"),
    ParameterSpec("c5", 0.01, "eq. (45) surge surface: gain of int z_u (Table 4)"),
    ParameterSpec("c6", 0.5, "eq. (45) surge surface: gain of int sig^r10(z_u) (Table 4)"),
    ParameterSpec("k7", 0.01, "eq. (33) yaw reaching: linear gain (Table 4)"),
    ParameterSpec("k8", 2.0, "eq. (33) yaw reaching: gain of sig^r7(s_r) (Table 4: 4.5; 2.0 for the fin rate limit)"),
    ParameterSpec("k9", 0.01, "eq. (43) pitch reaching: linear gain (Table 4)"),
    ParameterSpec("k10", 2.0,
                  "eq. (43) pitch reaching: gain of sig^r9(s_q) (Table 4: 4.5; 2.0 for the fin rate limit)"),
    ParameterSpec("k11", 0.01, "eq. (47) surge reaching: linear gain (Table 4)"),
    ParameterSpec("k12", 4.5, "eq. (47) surge reaching: gain of sig^r11(s_u) (Table 4)"),
    ParameterSpec("k13", 0.5, "eq. (49) RBFNN adaptation gain on s_u (Table 4)"),
    ParameterSpec("k14", 1.2, "eq. (49) RBFNN gain on the compensator error (Table 4)"),
    ParameterSpec("r6", 0.95, "eq. (30) exponent (Table 4)"),
    ParameterSpec("r7", 0.95, "eq. (33) exponent (Table 4)"),
    ParameterSpec("r8", 0.98, "eq. (41) exponent (Table 4)"),
    ParameterSpec("r9", 0.98, "eq. (43) exponent (Table 4)"),
    ParameterSpec("r10", 0.98, "eq. (45) exponent (Table 4)"),
    ParameterSpec("r11", 0.98, "eq. (47) exponent (Table 4)"),
    ParameterSpec("sigma1", 100.0, "eq. (36) Young constant of the yaw proof (rule k7 - 1/(2 sigma1) > 0)"),
    ParameterSpec("sigma2", 100.0, "Young constant of the pitch proof (rule k9 - 1/(2 sigma2) > 0)"),
    ParameterSpec("sigma3", 100.0, "Young constant of the surge proof (rule k11 - 1/(2 sigma3) > 0)"),
    ParameterSpec("rbf.centres", [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0], "eq. (48) centres c_j of X_nom / X_max"),
    ParameterSpec("rbf.width", 1.0, "eq. (48) Gaussian width b (units of X_nom / X_max)"),
    ParameterSpec("rbf.weight_limit", 6.48, "projection bound |W_j| (N)"),
    ParameterSpec("integration_band", [0.05, 0.02, 0.02],
                  "anti-windup (ours): integrate the surface integrals of (u, q, r) "
                  "only while the previous |s| <= band"),
    ParameterSpec("use_rbf", True, "enable the RBFNN compensator (DeltaX_hat = 0 when false)"),
    ParameterSpec("use_disturbance_estimate", True,
                  "feed the FTEDO estimate D_hat forward (D_hat = 0 when false: no observer needed)"),
)


class _Schema:
    """The node parameters a config is built from, which the law table reads (a base of its own: mypyc takes a
    class attribute of the dataclass itself for a field)."""

    PARAMETERS: ClassVar[tuple[ParameterSpec, ...]] = FTTSMC_PARAMETERS


@dataclass(frozen=True)
class FTTSMCConfig(_Schema):
    """Validated FTTSMC gains (Table 4) and the RBFNN set-up (ours, ``marine_vehicles/xauv/README.md``)."""

    model: FinnedAUVModel
    gains: Mapping[str, float]
    sigmas: tuple[float, float, float]   # Young constants of the yaw, pitch, surge proofs (eq. (36))
    centres: tuple[float, ...]
    width: float
    weight_limit: float
    integration_band: tuple[float, float, float]
    use_rbf: bool
    use_disturbance_estimate: bool = True

    def __post_init__(self) -> None:
        """Refuses gains that break the paper's conditions (however the config is built)."""
        g = self.gains
        for name in _GAINS:
            check_positive(name, g[name])                 # c_i > 0, k_i > 0
        for name in _EXPONENTS:
            check_in_open_unit_interval(name, g[name])    # 0 < r_i < 1
        for k, s, sigma in zip(("k7", "k9", "k11"), ("sigma1", "sigma2", "sigma3"), self.sigmas):
            check_positive(s, sigma)
            if not g[k] - 1.0 / (2.0 * sigma) > 0.0:
                msg = (f"parameters '{k}' = {g[k]}, '{s}' = {sigma} break the rule "
                       f"{k} - 1/(2 {s}) > 0 (eq. (36))")
                raise ParameterError(msg)
        if not self.centres:
            msg = "parameter 'rbf.centres' must hold at least one centre"
            raise ParameterError(msg)
        check_positive("rbf.width", self.width)
        check_positive("rbf.weight_limit", self.weight_limit)
        check_entries("integration_band", self.integration_band, 3, "> 0")

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: FinnedAUVModel) -> FTTSMCConfig:
        """Build from a flat parameter mapping for ``model`` (checked in ``__post_init__``)."""
        p = resolve_parameters(FTTSMC_PARAMETERS, given)
        return cls(
            model=model,
            gains={name: p[name] for name in (*_GAINS, *_EXPONENTS)},
            sigmas=(p["sigma1"], p["sigma2"], p["sigma3"]),
            centres=tuple(p["rbf.centres"]),
            width=p["rbf.width"],
            weight_limit=p["rbf.weight_limit"],
            integration_band=vector_parameter(p, "integration_band", ("u", "q", "r"), broadcast=False),
            use_rbf=p["use_rbf"],
            use_disturbance_estimate=p["use_disturbance_estimate"],
        )


class FTTSMCLaw:
    """Surge, pitch and yaw FTTSMC laws; keeps the surface integrals and the RBFNN weights."""

    def __init__(self, config: FTTSMCConfig) -> None:
        self.config = config
        self.model = config.model
        g = config.gains
        self._c = (g["c1"], g["c2"], g["c3"], g["c4"], g["c5"], g["c6"])
        self._k = (g["k7"], g["k8"], g["k9"], g["k10"], g["k11"], g["k12"], g["k13"], g["k14"])
        self._r = (g["r6"], g["r7"], g["r8"], g["r9"], g["r10"], g["r11"])
        self._inertias = config.model.inertias
        self._max_thrust = config.model.max_thrust
        self._inv_two_b2 = 1.0 / (2.0 * config.width * config.width)
        self.reset()

    def reset(self) -> None:
        """Zero the integrals and the RBFNN weights; forget the stamps."""
        self._stamps = StampOrder("controller")
        self._integrals = [0.0] * 6    # int z_u, int sig(z_u), int z_q, int sig(z_q), int z_r, int sig(z_r)
        self.weights = [0.0] * len(self.config.centres)
        self._prev_phi: list[float] | None = None
        self._prev_compensator_error = 0.0   # DeltaX_hat - DeltaX_T of the previous command
        self._prev_thrust = 0.0
        self._prev_surfaces = (0.0, 0.0, 0.0)

    def _phi(self, x: float) -> list[float]:
        k = self._inv_two_b2
        return [math.exp(-k * (x - c) * (x - c)) for c in self.config.centres]

    def step(
        self,
        stamp_ns: int,
        *,
        state: Sequence[float],
        command: Sequence[float],
        command_rates: Sequence[float],
        estimate_forces: Sequence[float],
    ) -> ControlOutput:
        """(X_T, tau_q_d, tau_r_d) at ``stamp_ns`` for command (u_d, q_d, r_d), its derivatives and
        the estimate (F_u, M_q, M_r).  Raises :class:`MessageRejected` (state unchanged) on
        non-finite inputs or a stamp not later than the previous one."""
        interval = self._stamps.check(stamp_ns)
        state = finite_vector("controller input state", state, 10)
        command = finite_vector("controller input command", command, 3)
        command_rates = finite_vector("controller input command rates", command_rates, 3)
        estimate_forces = finite_vector("controller input estimate", estimate_forces, 3)
        if not self.config.use_disturbance_estimate:
            estimate_forces = (0.0, 0.0, 0.0)
        dt = 0.0 if interval is None else interval
        c1, c2, c3, c4, c5, c6 = self._c
        k7, k8, k9, k10, k11, k12, k13, k14 = self._k
        r6, r7, r8, r9, r10, r11 = self._r
        u, q, r = state[5], state[8], state[9]
        f = self.model.drift(state[5:10])
        gu, _, _, gq, gr = self.model.input_gains
        iu, _, _, iq, ir = self._inertias
        integrals = self._integrals
        saved_integrals, saved_weights = list(integrals), list(self.weights)
        band_u, band_q, band_r = self.config.integration_band
        s_prev = self._prev_surfaces
        # yaw, eq. (29)-(33)
        z_r = r - command[2]
        sz_r = sig(z_r, r6)
        if abs(s_prev[2]) <= band_r:
            integrals[4] += dt * z_r
            integrals[5] += dt * sz_r
        s_r = z_r + c1 * integrals[4] + c2 * integrals[5]
        tau_r = ir * (-f[4] - gr * estimate_forces[2] + command_rates[2] - c1 * z_r - c2 * sz_r
                      - k7 * s_r - k8 * sig(s_r, r7))
        # pitch, eq. (40)-(43)
        z_q = q - command[1]
        sz_q = sig(z_q, r8)
        if abs(s_prev[1]) <= band_q:
            integrals[2] += dt * z_q
            integrals[3] += dt * sz_q
        s_q = z_q + c3 * integrals[2] + c4 * integrals[3]
        tau_q = iq * (-f[3] - gq * estimate_forces[1] + command_rates[1] - c3 * z_q - c4 * sz_q
                      - k9 * s_q - k10 * sig(s_q, r9))
        # surge, eq. (44)-(47)
        z_u = u - command[0]
        sz_u = sig(z_u, r10)
        # conditional integration (anti-windup, ours): hold the surge integrals while the last
        # command was saturated and z_u asks for more of the same sign
        prev = self._prev_thrust
        if abs(s_prev[0]) <= band_u and not (
                (prev >= self._max_thrust and z_u < 0.0) or (prev <= -self._max_thrust and z_u > 0.0)):
            integrals[0] += dt * z_u
            integrals[1] += dt * sz_u
        s_u = z_u + c5 * integrals[0] + c6 * integrals[1]
        x_nom = iu * (-f[0] - gu * estimate_forces[0] + command_rates[0] - c5 * z_u - c6 * sz_u
                      - k11 * s_u - k12 * sig(s_u, r11))
        # RBFNN compensator, eq. (48)-(49)
        if self.config.use_rbf:
            phi = self._phi(x_nom / self._max_thrust)
            lim = self.config.weight_limit
            prev_phi = self._prev_phi
            adapt = k13 * gu * s_u   # W_dot_j = adapt phi_j - correct prev_phi_j (eq. (49), grouped as written)
            # at the first step there is no previous error: correct 0 and prev_phi 0 leave adapt phi_j exactly
            if prev_phi is None:
                correct, prev_phi = 0.0, [0.0] * len(phi)
            else:
                correct = k14 * self._prev_compensator_error
            W = self.weights
            for j, pj in enumerate(phi):
                wj = W[j] + dt * (adapt * pj - correct * prev_phi[j])
                W[j] = lim if wj > lim else (-lim if wj < -lim else wj)
            dx_hat = sum([wj * pj for wj, pj in zip(W, phi)])
            thrust = x_nom - dx_hat
            sat_thrust = min(max(thrust, -self._max_thrust), self._max_thrust)
            compensator_error = dx_hat - (sat_thrust - thrust)
            new_phi: list[float] | None = phi
        else:
            dx_hat = 0.0
            thrust = x_nom
            compensator_error, new_phi = self._prev_compensator_error, self._prev_phi
        if not finite_state(thrust, tau_q, tau_r, s_u, s_q, s_r, dx_hat, integrals, self.weights):
            integrals[:] = saved_integrals          # finite inputs far outside any motion: refused, state kept
            self.weights[:] = saved_weights
            msg = f"controller state would not be finite at {stamp_ns} ns (a sample far outside any motion): refused"
            raise MessageRejected(msg)
        self._prev_compensator_error, self._prev_phi = compensator_error, new_phi
        self._prev_thrust = thrust
        self._prev_surfaces = (s_u, s_q, s_r)
        self._stamps.accept(stamp_ns)
        return named_tuple(ControlOutput, stamp_ns, thrust, tau_q, tau_r, s_u, s_q, s_r, dx_hat)
