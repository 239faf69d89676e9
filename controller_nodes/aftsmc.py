"""AFTSMC baseline of seed 000 (ref. [28] family: adaptive fast terminal SMC), a joint-space law on an
injected nominal model (:class:`~controller_nodes.arm_models.JointSpaceModel`), in the form
marine_vehicles/arm6/README.md gives (eq. (19)-(21)).

Per joint, e = q - q_d (wrapped)::

    s        = e_dot + l1 f(e) + l2 sig^g(e)                        (l1 = 3, l2 = 1, g = 1.5)
    f(e)     = sig^r(e) for |e| >= eps_f, else a1 e + a2 e|e|  (C1 non-singular patch:
               a1 = (2 - r) eps_f^(r - 1), a2 = (r - 1) eps_f^(r - 2))
    K_hat'   = gamma |s|, clipped to [0, K_max]                     (adaptive switching gain)
    e_ddot   = -l1 f'(e) e_dot - l2 g |e|^(g - 1) e_dot - c s - K_hat sw(s)
    tau      = M0 (qddot_d + e_ddot) + n0,  clipped to the torque limits

sw(s) = sign(s) (``boundary`` = 0, the [28] family's discontinuous switching: it chatters) or
tanh(s / boundary).  K_hat advances by an explicit Euler step of dt with the previous |s|.
The paper gives neither f, r nor the gains: ours (marine_vehicles/arm6/README.md, "Deviations").
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from controller_nodes.arm_models import JointSpaceModel
from controller_nodes.joint_space_law import JointControlOutput, JointSpaceLaw, check_inputs, check_six, six
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.mathutils import sig, sign, ssa
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters

__all__ = ["AFTSMC", "AFTSMCConfig", "AFTSMC_PARAMETERS"]

_P = "aftsmc."
AFTSMC_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec(_P + "l1", 3.0, "l1 of l1 f(e)", 0.0, 1e4),
    ParameterSpec(_P + "r", 0.5, "r of f(e) = sig^r(e), in (0, 1)", 0.01, 0.99),
    ParameterSpec(_P + "eps_f", 0.01, "|e| below which f is the C1 patch (rad)", 1e-6, 1.0),
    ParameterSpec(_P + "l2", 1.0, "l2 of l2 sig^g(e)", 0.0, 1e4),
    ParameterSpec(_P + "g", 1.5, "g of sig^g(e), > 1", 1.0, 10.0),
    ParameterSpec(_P + "c", [10.0] * 6, "linear reaching gain per joint (1/s)"),
    ParameterSpec(_P + "gamma", [50.0] * 6, "adaptation rate of K_hat' = gamma |s| per joint"),
    ParameterSpec(_P + "initial_gain", [1.0] * 6, "K_hat(0) per joint (rad/s^2)"),
    ParameterSpec(_P + "max_gain", [50.0] * 6, "K_max per joint (rad/s^2)"),
    ParameterSpec(_P + "boundary", 0.0, "eps of tanh(s / eps); 0: sign(s)", 0.0, 10.0),
)


@dataclass(frozen=True)
class AFTSMCConfig:
    """Validated AFTSMC gains."""

    l1: float
    r: float
    eps_f: float
    l2: float
    g: float
    c: np.ndarray
    gamma: np.ndarray
    initial_gain: np.ndarray
    max_gain: np.ndarray
    boundary: float

    PARAMETERS = AFTSMC_PARAMETERS

    def __post_init__(self) -> None:
        """Refuses gains that break the law's rules (however the config is built)."""
        if not (0.0 < self.r < 1.0 and self.eps_f > 0.0 and self.g >= 1.0 and self.l1 >= 0.0 and self.l2 >= 0.0):
            msg = (f"parameters '{_P}r/eps_f/g/l1/l2' = {self.r}/{self.eps_f}/{self.g}/{self.l1}/{self.l2} break "
                   "the rule 0 < r < 1, eps_f > 0, g >= 1, l1, l2 >= 0")
            raise ParameterError(msg)
        for name in ("c", "gamma", "initial_gain", "max_gain"):
            check_six(_P + name, getattr(self, name), ">= 0")
        if self.boundary < 0.0:
            msg = f"parameter '{_P}boundary' = {self.boundary} breaks the rule boundary >= 0"
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> AFTSMCConfig:
        """Build from a flat mapping (checked in ``__post_init__``)."""
        p = resolve_parameters(AFTSMC_PARAMETERS, given)
        return cls(l1=p[_P + "l1"], r=p[_P + "r"], eps_f=p[_P + "eps_f"],
                   l2=p[_P + "l2"], g=p[_P + "g"], c=six(p, _P + "c"), gamma=six(p, _P + "gamma"),
                   initial_gain=six(p, _P + "initial_gain"), max_gain=six(p, _P + "max_gain"),
                   boundary=p[_P + "boundary"])


class AFTSMC(JointSpaceLaw):
    """The AFTSMC baseline; see the module docstring.  Per-joint arithmetic on plain floats."""

    def __init__(self, config: AFTSMCConfig, model: JointSpaceModel) -> None:
        super().__init__(model)
        self.config = config
        self.gain: tuple[float, ...] = tuple(np.minimum(config.initial_gain, config.max_gain).tolist())
        self._last_abs_s: tuple[float, ...] = (0.0,) * 6
        eps, r = config.eps_f, config.r
        self._a1, self._a2 = (2.0 - r) * eps ** (r - 1.0), (r - 1.0) * eps ** (r - 2.0)
        self._gains = tuple(zip(config.c.tolist(), config.gamma.tolist(), config.max_gain.tolist()))

    def fast_term(self, e: float) -> tuple[float, float]:
        """(f(e), f'(e)) with the non-singular patch below eps_f."""
        c = self.config
        ae = abs(e)
        if ae < c.eps_f:
            return self._a1 * e + self._a2 * e * ae, self._a1 + 2.0 * self._a2 * ae
        return math.copysign(ae ** c.r, e), c.r * ae ** (c.r - 1.0)

    def step(self, stamp_ns: int, *, position: Sequence[float], velocity: Sequence[float],
             reference_position: Sequence[float], reference_velocity: Sequence[float],
             reference_acceleration: Sequence[float]) -> JointControlOutput:
        """One control step at ``stamp_ns``; MessageRejected (state unchanged) on bad inputs."""
        c = self.config
        _, dt = self.clock.peek(stamp_ns)
        x = check_inputs(position, velocity, reference_position, reference_velocity, reference_acceleration)
        l1, l2, g, eps = c.l1, c.l2, c.g, c.boundary
        surface, eddot, gains = [], [], []
        for q, qd, w, wd, previous, last_abs_s, (c_s, gamma, max_gain) in zip(
                x.q.tolist(), x.q_d.tolist(), x.qdot.tolist(), x.qdot_d.tolist(), self.gain, self._last_abs_s,
                self._gains):
            e, edot = ssa(q - qd), w - wd
            gain = min(max(previous + dt * gamma * last_abs_s, 0.0), max_gain)
            f, df = self.fast_term(e)
            s = edot + l1 * f + l2 * sig(e, g)
            switch = math.tanh(s / eps) if eps > 0.0 else sign(s)
            eddot.append(-l1 * df * edot - l2 * g * abs(e) ** (g - 1.0) * edot - c_s * s - gain * switch)
            surface.append(s)
            gains.append(gain)
        out = self.computed_torque(stamp_ns, x, eddot, surface, "AFTSMC")
        self.gain, self._last_abs_s = tuple(gains), tuple(abs(s) for s in surface)
        return out
