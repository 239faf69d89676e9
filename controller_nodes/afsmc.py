"""Adaptive fuzzy SMC of the seed 004 comparison (method ``afsmc``; seed 004 prints neither gains nor rules).

tau = G^-1 (-F + alpha_dot - K s + u_f) on s = e2 = nu - alpha (linear virtual input, as the SMC);
the switching term u_f,i = theta_i . xi(s_i / scale_i) is a single-input fuzzy system whose rule
base and membership functions are data (parameters ``afsmc.*``) and whose rule consequents theta
adapt online: theta_dot = -Gamma (s xi(s) + leakage (theta - theta0)), forward Euler between
stamps.  Any fully actuated vehicle (n DOF, full M): every gain vector has one entry per DOF, the rule base
is shared by the DOFs.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from controller_nodes.models import DOFS5, Vector, per_dof
from controller_nodes.tracking import (
    TrackingConfig,
    TrackingLaw,
    TrackingSample,
    inverse_dynamics,
    linear_virtual_input,
)
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, check_entries, check_positive, vector_parameter

__all__ = ["AFSMCGains", "AFSMCLaw", "AFSMC_PARAMETERS", "FuzzyRuleBase", "afsmc_parameters"]


def afsmc_parameters(dofs: Sequence[str]) -> tuple[ParameterSpec, ...]:
    """The ``afsmc.*`` parameters for a vehicle of DOFs ``dofs`` (the gain vectors one value per DOF or one for
    all, the rule base shared; the rov5 baseline by default, Lambda 2 on the translations, 1.1 on the angles)."""
    n = len(dofs)
    return tuple(
        ParameterSpec("afsmc." + name, default, text) for name, default, text in (
            ("lambda", per_dof(dofs, 2.0, 1.1), "slope Lambda of the linear virtual input (1/s)"),
            ("k", [3.0] * n, "proportional reaching gain on s = e2 (1/s)"),
            ("input_scale", [0.05] * n, "s value (m/s, rad/s) that maps to the normalised input 1 of the fuzzy sets"),
            ("input_labels", ["NB", "NS", "ZE", "PS", "PB"], "fuzzy sets of the normalised s, one rule each"),
            ("input_centres", [-1.0, -0.5, 0.0, 0.5, 1.0], "Gaussian membership centres (normalised, increasing)"),
            ("input_widths", [0.25] * 5, "Gaussian membership standard deviations (normalised, > 0)"),
            ("rule_consequents", ["PB", "PS", "ZE", "NS", "NB"],
             "rule j: IF s is input_labels[j] THEN u_f is rule_consequents[j] (an output label)"),
            ("output_labels", ["NB", "NS", "ZE", "PS", "PB"], "output fuzzy singletons"),
            ("output_values", [-1.0, -0.5, 0.0, 0.5, 1.0], "singleton value of each output label, times rho"),
            ("rho", [0.1] * n, "output scale of the fuzzy switching term (m/s^2, rad/s^2)"),
            ("adaptation_rate", [2.0] * n,
             "Gamma of theta_dot = -Gamma (s xi(s) + leakage (theta - theta0)) (1/m)"),
            ("leakage", 0.1, "sigma-modification leakage toward the initial consequents (1/s); >= 0"),
        )
    )


#: The parameters of the 5-DOF vehicles (rov5).
AFSMC_PARAMETERS: tuple[ParameterSpec, ...] = afsmc_parameters(DOFS5)


@dataclass(frozen=True)
class FuzzyRuleBase:
    """Single-input rule base: Gaussian sets on s / input_scale, singleton consequents (data)."""

    labels: tuple[str, ...]
    centres: tuple[float, ...]
    widths: tuple[float, ...]
    consequents: tuple[float, ...]   # initial singleton of each rule, before the rho scale

    def __post_init__(self) -> None:
        """At least two distinct sets, one centre, width and consequent each, increasing centres, widths > 0."""
        n = len(self.labels)
        if (n < 2 or len(set(self.labels)) != n or len(self.centres) != n or len(self.widths) != n
                or len(self.consequents) != n):
            msg = ("parameters 'afsmc.input_labels/input_centres/input_widths/rule_consequents' break the rule: "
                   f"at least 2 distinct labels and one centre, width and consequent each (got {n}, "
                   f"{len(self.centres)}, {len(self.widths)}, {len(self.consequents)})")
            raise ParameterError(msg)
        if any(b <= a for a, b in zip(self.centres, self.centres[1:])):
            msg = f"parameter 'afsmc.input_centres' = {self.centres} breaks the rule: strictly increasing"
            raise ParameterError(msg)
        for j, w in enumerate(self.widths):
            check_positive(f"afsmc.input_widths[{j}]", w)

    def basis(self, x: float) -> list[float]:
        """Normalised firing strengths xi_j(x) (fuzzy basis functions; they sum to 1)."""
        try:
            w = [math.exp(-0.5 * ((x - c) / s) ** 2) for c, s in zip(self.centres, self.widths)]
        except OverflowError:   # ((x - c) / s)^2 beyond the doubles: no set fires
            w = [0.0] * len(self.centres)
        total = sum(w)
        if total < 1e-300:   # far outside the grid: the outermost set fires alone
            w = [0.0] * len(w)
            w[0 if x < self.centres[0] else -1] = 1.0
            total = 1.0
        return [wi / total for wi in w]


@dataclass(frozen=True)
class AFSMCGains:
    """AFSMC gains and rule base (seed 004 prints neither; see marine_vehicles/rov5/README.md, "Baselines")."""

    lam: Vector
    k: Vector
    input_scale: Vector
    rho: Vector
    adaptation_rate: Vector
    leakage: float
    rules: FuzzyRuleBase

    PARAMETERS = AFSMC_PARAMETERS

    def __post_init__(self) -> None:
        """Positive gains, every vector of one length, non-negative leakage (however the gains are built; the rule
        base checks itself)."""
        for field, name in _FIELDS:
            check_entries(name, getattr(self, field), self.size, "> 0")
        if not self.leakage >= 0.0:
            msg = f"parameter 'afsmc.leakage' = {self.leakage} breaks the rule leakage >= 0"
            raise ParameterError(msg)

    @property
    def size(self) -> int:
        """Entries per gain vector (the DOF count)."""
        return len(self.lam)

    @staticmethod
    def parameters(dofs: Sequence[str]) -> tuple[ParameterSpec, ...]:
        """The parameters for a vehicle of DOFs ``dofs`` (:func:`afsmc_parameters`)."""
        return afsmc_parameters(dofs)

    @classmethod
    def from_resolved(cls, p: Mapping[str, Any], dofs: Sequence[str]) -> AFSMCGains:
        """From resolved ``afsmc.*`` parameters for a vehicle of DOFs ``dofs``: consequent labels must name output
        labels, gain vectors have one value per DOF (or one for all)."""
        consequent_labels = tuple(p["afsmc.rule_consequents"])
        out_labels = tuple(p["afsmc.output_labels"])
        out_values = tuple(p["afsmc.output_values"])
        if len(out_labels) != len(out_values) or len(set(out_labels)) != len(out_labels):
            msg = "parameters 'afsmc.output_labels/output_values' break the rule: distinct labels, one value each"
            raise ParameterError(msg)
        table = dict(zip(out_labels, out_values))
        unknown = [c for c in consequent_labels if c not in table]
        if unknown:
            msg = f"parameter 'afsmc.rule_consequents' names unknown output labels {unknown} (known {out_labels})"
            raise ParameterError(msg)
        rules = FuzzyRuleBase(tuple(p["afsmc.input_labels"]), tuple(p["afsmc.input_centres"]),
                              tuple(p["afsmc.input_widths"]), tuple(table[c] for c in consequent_labels))
        vectors = {field: vector_parameter(p, name, tuple(dofs)) for field, name in _FIELDS}
        return cls(leakage=p["afsmc.leakage"], rules=rules, **vectors)


#: (field, parameter) of the gain vectors.
_FIELDS = (("lam", "afsmc.lambda"), ("k", "afsmc.k"), ("input_scale", "afsmc.input_scale"),
           ("rho", "afsmc.rho"), ("adaptation_rate", "afsmc.adaptation_rate"))


class AFSMCLaw(TrackingLaw):
    """tau = G^-1 (-F + alpha_dot - K s + u_f), u_f,i = theta_i . xi(s_i / scale_i), consequents theta adapt."""

    STATE = ("theta", "_rates")

    def __init__(self, config: TrackingConfig) -> None:
        super().__init__(config)
        gains: AFSMCGains = config.gains
        self.gains = gains
        self.theta0 = tuple(tuple(g * c for c in gains.rules.consequents) for g in gains.rho)
        self.theta: list[list[float]] = [list(row) for row in self.theta0]
        self._rates: list[list[float]] | None = None

    def compute(self, sample: TrackingSample) -> tuple[Vector, Vector]:
        """Advance the consequents over ``sample.h`` (not on the first sample) and return tau."""
        g = self.gains
        h = sample.h
        if h is not None and self._rates is not None:
            for row, rate in zip(self.theta, self._rates):
                for j, d in enumerate(rate):
                    row[j] += h * d
        s, alpha_dot = linear_virtual_input(self.model, sample, g.lam)
        v = []
        rates = []
        for i in range(self.n):
            xi = g.rules.basis(s[i] / g.input_scale[i])
            theta, theta0 = self.theta[i], self.theta0[i]
            u_f = sum(t * x for t, x in zip(theta, xi))
            v.append(-g.k[i] * s[i] + u_f)
            gam = g.adaptation_rate[i]
            rates.append([-gam * (s[i] * x + g.leakage * (t - t0)) for x, t, t0 in zip(xi, theta, theta0)])
        self._rates = rates
        return inverse_dynamics(self.model, sample.eta, sample.nu, alpha_dot, v), s
