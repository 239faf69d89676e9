"""NFTSMC baseline of seed 000 (ref. [27] family: non-singular fast terminal SMC), a joint-space law on an
injected nominal model (:class:`~controller_nodes.arm_models.JointSpaceModel`), in the form
marine_vehicles/arm6/README.md gives (eq. (17)-(18)).

Per joint, e = q - q_d (wrapped), e_dot = qdot - qdot_d::

    s        = e + k1 sig^g1(e) + k2 sig^g2(e_dot)                  (k1 = 1, g1 = 2, k2 = 0.5, g2 = 1.5)
    e_ddot   = -sig^(2 - g2)(e_dot) (1 + k1 g1 |e|^(g1 - 1)) / (k2 g2) - c1 s - c2 sig^rho(s) - K sw(s)
    tau      = M0 (qddot_d + e_ddot) + n0,  clipped to the torque limits

so s_dot = k2 g2 |e_dot|^(g2 - 1) (e_ddot - e_ddot_eq) has the sign of the reaching terms.
sw(s) = tanh(s / eps) (eps = ``boundary`` > 0) or sign(s) (eps = 0).  The gains live in the
scenario files (the paper prints none); M0, n0 are the nominal model the law is given.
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

__all__ = ["NFTSMC", "NFTSMCConfig", "NFTSMC_PARAMETERS"]

_P = "nftsmc."
NFTSMC_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec(_P + "k1", 1.0, "k1 of k1 sig^g1(e)", 0.0, 1e4),
    ParameterSpec(_P + "g1", 2.0, "g1 > g2", 1.0, 10.0),
    ParameterSpec(_P + "k2", 0.5, "k2 of k2 sig^g2(e_dot)", 1e-6, 1e4),
    ParameterSpec(_P + "g2", 1.5, "g2 in (1, 2)", 1.001, 1.999),
    ParameterSpec(_P + "c1", [20.0] * 6, "linear reaching gain per joint (1/s^2 units of e_ddot per s)"),
    ParameterSpec(_P + "c2", [10.0] * 6, "power reaching gain per joint"),
    ParameterSpec(_P + "rho", 0.5, "power of the reaching term sig^rho(s)", 0.0, 1.0),
    ParameterSpec(_P + "switching", [5.0] * 6, "switching gain K per joint (rad/s^2)"),
    ParameterSpec(_P + "boundary", 0.0, "eps of tanh(s / eps); 0: sign(s)", 0.0, 10.0),
)


@dataclass(frozen=True)
class NFTSMCConfig:
    """Validated NFTSMC gains."""

    k1: float
    g1: float
    k2: float
    g2: float
    c1: np.ndarray
    c2: np.ndarray
    rho: float
    switching: np.ndarray
    boundary: float

    PARAMETERS = NFTSMC_PARAMETERS

    def __post_init__(self) -> None:
        """Refuses gains that break the law's rules (however the config is built)."""
        if not (self.g1 > self.g2 and 1.0 < self.g2 < 2.0 and self.k2 > 0.0 and self.k1 >= 0.0):
            msg = (f"parameters '{_P}g1/g2/k1/k2' = {self.g1}/{self.g2}/{self.k1}/{self.k2} break the rule "
                   "g1 > g2, 1 < g2 < 2, k1 >= 0, k2 > 0")
            raise ParameterError(msg)
        for name in ("c1", "c2", "switching"):
            check_six(_P + name, getattr(self, name), ">= 0")
        if not (0.0 <= self.rho <= 1.0 and self.boundary >= 0.0):
            msg = f"parameters '{_P}rho/boundary' = {self.rho}/{self.boundary} break 0 <= rho <= 1, boundary >= 0"
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> NFTSMCConfig:
        """Build from a flat mapping (checked in ``__post_init__``)."""
        p = resolve_parameters(NFTSMC_PARAMETERS, given)
        return cls(k1=p[_P + "k1"], g1=p[_P + "g1"], k2=p[_P + "k2"], g2=p[_P + "g2"],
                   c1=six(p, _P + "c1"), c2=six(p, _P + "c2"), rho=p[_P + "rho"],
                   switching=six(p, _P + "switching"), boundary=p[_P + "boundary"])


class NFTSMC(JointSpaceLaw):
    """The NFTSMC baseline; see the module docstring.  Per-joint arithmetic on plain floats."""

    def __init__(self, config: NFTSMCConfig, model: JointSpaceModel) -> None:
        super().__init__(model)
        self.config = config
        self._gains = tuple(zip(config.c1.tolist(), config.c2.tolist(), config.switching.tolist()))

    def step(self, stamp_ns: int, *, position: Sequence[float], velocity: Sequence[float],
             reference_position: Sequence[float], reference_velocity: Sequence[float],
             reference_acceleration: Sequence[float]) -> JointControlOutput:
        """One control step at ``stamp_ns``; MessageRejected (state unchanged) on bad inputs."""
        c = self.config
        self.clock.peek(stamp_ns)
        x = check_inputs(position, velocity, reference_position, reference_velocity, reference_acceleration)
        k1, g1, k2, g2, rho, eps = c.k1, c.g1, c.k2, c.g2, c.rho, c.boundary
        surface, eddot = [], []
        for q, qd, w, wd, (c1, c2, gain) in zip(x.q.tolist(), x.q_d.tolist(), x.qdot.tolist(), x.qdot_d.tolist(),
                                                self._gains):
            e, edot = ssa(q - qd), w - wd
            s = e + k1 * sig(e, g1) + k2 * sig(edot, g2)
            switch = math.tanh(s / eps) if eps > 0.0 else sign(s)
            equivalent = -sig(edot, 2.0 - g2) * (1.0 + k1 * g1 * abs(e) ** (g1 - 1.0)) / (k2 * g2)
            eddot.append(equivalent - c1 * s - c2 * sig(s, rho) - gain * switch)
            surface.append(s)
        return self.computed_torque(stamp_ns, x, eddot, surface, "NFTSMC")
