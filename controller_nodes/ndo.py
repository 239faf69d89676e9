"""Nonlinear disturbance observer of seed 004, eq. (12)-(17), without acceleration measurement.

    epsilon_dot = -L epsilon + L (N(eta, nu) - tau - p),   p = L M nu,   tau_hat_d = epsilon + p   (17)

With M nu_dot = tau + tau_d - N (eq. (9b)) this gives tau_hat_d_dot = L (tau_d - tau_hat_d), so the
estimate follows the lumped disturbance tau_d = tau_ex - Delta C nu - Delta D nu - Delta g
(seed 004 eq. (9b)).  N is the nominal N(eta, nu) = C0 nu + D0 nu + g0 of eq. (13), the vehicle model's
(:class:`~controller_nodes.models.FullyActuatedModel`: the plant's own formulas at scale 1).

Discretisation: epsilon is advanced by forward Euler from one odometry sample to the next with the
wrench held over that interval.  Euler is the consistent choice here: the p part is differenced
exactly (p_k+1 - p_k = L M (nu_k+1 - nu_k)), so the cancellation of M nu_dot that makes the observer
acceleration-free survives discretisation and the fixed point is unbiased; an exact exponential
update of epsilon alone would scale the two halves differently and bias the estimate by
(L h / (1 - exp(-L h)) - 1) M nu_dot.  Stability needs l_i h < 2 (checked per step).

No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from controller_nodes.models import FullyActuatedModel
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.mathutils import finite_vector
from marine_msgs_py.parameters import (
    ParameterSpec,
    check_entries,
    resolve_parameters,
    vector_parameter,
)
from marine_msgs_py.stamps import StampOrder
from marine_msgs_py.state5 import Vector5

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = ["NDO", "NDOConfig", "NDO_PARAMETERS"]

class NDOOutput(NamedTuple):
    """The NDO's estimate at one stamp (seed 004 eq. (17))."""

    stamp_ns: int
    estimate: Vector5  # tau_hat_d (X, Y, Z, M, N) FRD -> disturbance/estimate


NDO_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("gain", [80.0] * 5, "L = diag(l1..l5) of eq. (12) (1/s), one value or five; seed 004: 80"),
    ParameterSpec("initial_estimate", [0.0] * 5, "tau_hat_d at the first sample (N, N m); sets epsilon(0)"),
)


@dataclass(frozen=True)
class NDOConfig:
    """Validated NDO parameters."""

    model: FullyActuatedModel
    gain: tuple[float, ...]               # 5 values each: the lengths are rules of __post_init__
    initial_estimate: tuple[float, ...]

    def __post_init__(self) -> None:
        """L positive definite (however the config is built)."""
        check_entries("gain", self.gain, 5, "> 0")

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: FullyActuatedModel) -> NDOConfig:
        """Build from a flat parameter mapping for ``model``; refuses l_i <= 0 (L must be positive definite)."""
        p = resolve_parameters(NDO_PARAMETERS, given)
        return cls(
            model=model,
            gain=vector_parameter(p, "gain", 5),
            initial_estimate=vector_parameter(p, "initial_estimate", 5),
        )


class NDO:
    """Observer state epsilon; one :meth:`step` per odometry sample."""

    def __init__(self, config: NDOConfig) -> None:
        self.config = config
        self.model = config.model
        self._stamps = StampOrder("observer")
        self.epsilon: Vector5 = (0.0, 0.0, 0.0, 0.0, 0.0)
        e = config.initial_estimate
        self.estimate: Vector5 = (e[0], e[1], e[2], e[3], e[4])
        self._last_rate: Vector5 | None = None   # L (N - p) at the previous sample, tau still to subtract

    def auxiliary(self, nu: Sequence[float]) -> Vector5:
        """p(nu) = L M nu of eq. (15)."""
        lg, m = self.config.gain, self.model.inertia
        return tuple([lg[i] * m[i] * nu[i] for i in range(5)])  # type: ignore[return-value]

    def step(
        self,
        stamp_ns: Any,
        *,
        eta: Sequence[float],
        nu: Sequence[float],
        wrench: Sequence[float],
    ) -> NDOOutput:
        """tau_hat_d at ``stamp_ns`` from the sample (eta, nu) and the wrench held since the previous sample.

        ``wrench`` = (X, Y, Z, M, N) applied over [previous stamp, stamp); ignored on the first call.
        Raises MessageRejected on a non-finite input or a stamp that is not after the previous one,
        leaving the observer unchanged (the stamp is typed Any because it is checked here, as in
        XAUVAllocator.allocate).
        """
        h = self._stamps.check(stamp_ns)
        eta = finite_vector("eta", eta, 5)
        nu = finite_vector("nu", nu, 5)
        lg = self.config.gain
        p = self.auxiliary(nu)
        if h is None:
            eps = tuple([self.config.initial_estimate[i] - p[i] for i in range(5)])
        else:
            tau = finite_vector("wrench", wrench, 5)
            worst = max(lg) * h
            if worst >= 2.0:
                msg = f"step {h} s gives l h = {worst:.3g} >= 2: the forward-Euler NDO would be unstable"
                raise MessageRejected(msg)
            rate = self._last_rate
            assert rate is not None
            e0 = self.epsilon
            eps = tuple([e0[i] + h * (rate[i] - lg[i] * (e0[i] + tau[i])) for i in range(5)])
        n = self.model.n_vector(eta, nu)
        self._stamps.accept(stamp_ns)
        self._last_rate = tuple([lg[i] * (n[i] - p[i]) for i in range(5)])  # type: ignore[assignment]
        self.epsilon = eps  # type: ignore[assignment]
        self.estimate = tuple([eps[i] + p[i] for i in range(5)])  # type: ignore[assignment]
        return NDOOutput(stamp_ns, self.estimate)
