"""GA gain tuning of the seed 003 laws (seed 003 section 4; README.md, "GA tuning"): the vehicle's
:class:`~marine_tools.campaign.tuning.TuningSpec` (:data:`TUNING`, ``marine tune uvms``).

Cost: J = int (e^T eta e + u^T gamma u) dt, eta = 1e3 I, gamma = 1e-6 I
(:func:`~marine_vehicles.uvms.evaluation.ga_cost`), over a horizon of the scenario (10 s: 15 % mismatch,
disturbance and actuator limits as in the scenario); a run that diverges (|e_i| > 50 m or rad at some step)
costs 1e9 (1 + the fraction of the horizon it did not reach: the whole horizon when the steady-error term is
on, as the loop that stopped at the divergence recorded it). With ``steady_weight`` w > 0 (ours, not the
paper's; 0 = J alone) the GA minimises J + J_s, the steady-error term J_s = w int_{t_s}^{T} sum_i (e_i /
b_i)^2 dt from t_s = ``steady_from`` x horizon, b_i the 2 % settling band of
:func:`~marine_vehicles.uvms.evaluation.settling_bands`: J is dominated by the 3 m position transient (about
12 000 whatever the gains), so without J_s the GA ranks the transient and ignores a steady joint error (0.47
rad over the last 5 s costs about 1 100); with J_s an error at the band's edge on one coordinate over the
window costs w x 5 s. Both laws are tuned with the same cost and budget; the shipped gains with w = 100 from
half the 10 s horizon (:data:`TUNING`).

Genes (each in [0, 1], decoded log-uniformly between the bounds of :data:`GENES`), one set per group of
:data:`GROUPS` (base pitch; joint 1; joint 2; x and y: 80 evaluations cannot tune 25 free gains):

* MS-ISMC: Kd = 1 (s, rho and phi scale together with Kd, so Kd is not a free gain), Kp = 2 zeta
  omega and Ki = omega^2 (surface dynamics e_ddot + 2 zeta omega e_dot + omega^2 e = 0), rho, and
  the boundary-layer rate rho / phi, bounded by 0.5 / dt (the rule dt rho / phi <= 0.5);
* SMC: lambda, K, and the rate K / phi with the same bound.
rho and K share their bounds, so the two laws get the same reaching authority and one budget.

Everything here is picklable (the campaign engine ships the spec and its bound methods to its workers).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import resolve_parameters
from marine_tools.record import RunRecord
from marine_vehicles.uvms.description import paper_from_model
from marine_vehicles.uvms.evaluation import (
    DIVERGENCE_ERROR,
    EFFORT_WEIGHT,
    ERROR_WEIGHT,
    UVMSRun,
    ga_cost,
    run_of,
    settling_bands,
)
from marine_vehicles.uvms.plant import PLANT_PARAMETERS

__all__ = ["DIVERGED_COST", "GENES", "GROUPS", "TUNING", "UVMSTuning", "decode_genes", "diverged_at",
           "encode_gains", "gene_bounds", "steady_error_cost"]

DIVERGED_COST = 1e9

#: Per method: (gene name, low, high); every gene is decoded log-uniformly. ``rate`` highs are
#: replaced by 0.5 / dt of the scenario.  The surface bandwidths omega and lambda share their bounds;
#: their high is 100 1/s, not 20: in the boundary layer the SMC's steady error is at least
#: Delta / (rate lambda), Delta the acceleration its tanh must supply against the mismatch and the
#: disturbance (58 rad/s^2 on joint 2), so at rate <= 250 1/s and lambda <= 20 joint 2 cannot enter its
#: 2 % band (0.0117 rad against 0.0105 rad, measured).
GENES: dict[str, tuple[tuple[str, float, float], ...]] = {
    "msismc": (("omega", 0.5, 100.0), ("zeta", 0.4, 2.0), ("rho", 0.5, 200.0), ("rate", 5.0, 500.0)),
    "smc": (("lambda", 0.5, 100.0), ("k", 0.5, 200.0), ("rate", 5.0, 500.0)),
}
GROUPS = (("base", (0,)), ("joint1", (1,)), ("joint2", (2,)), ("positions", (3, 4)))  # paper-order indices
_KEYS = {"msismc": ("kp", "ki", "kd", "rho", "phi"), "smc": ("lambda", "k", "phi")}


def gene_bounds(method: str, control_period: float) -> list[tuple[str, float, float]]:
    """(``group.gene``, low, high) of every gene of ``method`` at the control period ``control_period`` (s)."""
    if method not in GENES:
        msg = f"parameter 'method' = {method!r} breaks the rule method in {tuple(GENES)}"
        raise ParameterError(msg)
    out = []
    for group, _ in GROUPS:
        for name, low, high in GENES[method]:
            if name == "rate":
                high = min(high, 0.5 / control_period)
            out.append((f"{group}.{name}", low, high))
    return out


def decode_genes(genes: Sequence[float], *, method: str, control_period: float) -> dict[str, list[float]]:
    """Genes in [0, 1] -> the law's gain parameters (paper order), e.g. ``{'msismc.kp': [...], ...}``."""
    bounds = gene_bounds(method, control_period)
    if len(genes) != len(bounds):
        msg = f"{method} takes {len(bounds)} genes ({[b[0] for b in bounds]}), got {len(genes)}"
        raise ParameterError(msg)
    values: dict[str, float] = {}
    for g, (name, low, high) in zip(genes, bounds):
        u = min(max(float(g), 0.0), 1.0)
        values[name] = math.exp(math.log(low) + u * (math.log(high) - math.log(low)))
    gains: dict[str, list[float]] = {}
    for key in _KEYS[method]:
        gains[f"{method}.{key}"] = [0.0] * 5
    for group, indices in GROUPS:
        v = {name.split(".")[1]: x for name, x in values.items() if name.startswith(group + ".")}
        if method == "msismc":
            per = {
                "kp": 2.0 * v["zeta"] * v["omega"],
                "ki": v["omega"] ** 2,
                "kd": 1.0,
                "rho": v["rho"],
                "phi": v["rho"] / v["rate"],
            }
        else:
            per = {"lambda": v["lambda"], "k": v["k"], "phi": v["k"] / v["rate"]}
        for key, x in per.items():
            for i in indices:
                gains[f"{method}.{key}"][i] = x
    return gains


def encode_gains(gains: Mapping[str, Sequence[float]], *, method: str, control_period: float) -> list[float] | None:
    """The genes (clipped to [0, 1]) whose :func:`decode_genes` are ``gains`` (``{'smc.k': [...], ...}``, paper
    order); None when the gains are not of the genes' form (MS-ISMC Kd != 1, or x and y differing)."""
    bounds = dict((name, (low, high)) for name, low, high in gene_bounds(method, control_period))
    full = {key: [float(x) for x in gains[f"{method}.{key}"]] for key in _KEYS[method]}
    full = {key: value * 5 if len(value) == 1 else value for key, value in full.items()}
    if any(len(value) != 5 for value in full.values()):
        return None
    if method == "msismc" and any(x != 1.0 for x in full["kd"]):
        return None
    genes: list[float] = []
    for group, indices in GROUPS:
        per = {key: [full[key][i] for i in indices] for key in _KEYS[method]}
        if any(len(set(values)) != 1 for values in per.values()):
            return None
        g = {key: values[0] for key, values in per.items()}
        if method == "msismc":
            omega = math.sqrt(g["ki"])
            named = {"omega": omega, "zeta": g["kp"] / (2.0 * omega), "rho": g["rho"], "rate": g["rho"] / g["phi"]}
        else:
            named = {"lambda": g["lambda"], "k": g["k"], "rate": g["k"] / g["phi"]}
        for name, _, _ in GENES[method]:
            low, high = bounds[f"{group}.{name}"]
            u = (math.log(named[name]) - math.log(low)) / (math.log(high) - math.log(low))
            genes.append(min(max(u, 0.0), 1.0))
    return genes


def steady_error_cost(run: UVMSRun, *, weight: float, start: float) -> float:
    """J_s = weight sum_k dt sum_i (e_i(t_k) / b_i)^2 over the steps but the last with t_k >= ``start``
    (rectangle rule at the control period, like J), b_i the 2 % settling bands of the run (paper order)."""
    if weight == 0.0 or len(run.t) < 2:
        return 0.0
    bands = settling_bands(run)
    e = paper_from_model(run.error[:-1][run.t[:-1] >= start]) / bands
    return weight * float(run.t[1] - run.t[0]) * float(np.sum(e * e))


def diverged_at(run: UVMSRun, bound: float = DIVERGENCE_ERROR) -> int | None:
    """The first step whose max |e_i| exceeds ``bound`` (m, rad), or None."""
    worst = np.max(np.abs(run.error), axis=1) if run.t.size else np.zeros(0)
    beyond = np.flatnonzero(~(worst <= bound))
    return int(beyond[0]) if beyond.size else None


@dataclass(frozen=True)
class UVMSTuning:
    """The seed 003 GA spec (module docstring): ``horizon`` (s, the runs' duration; None: the scenario's),
    the cost's weights, its divergence bound and steady-error term, and whether the population starts
    from the start scenario's own gains (``start_from_scenario``, encoded by :func:`encode_gains`)."""

    horizon: float | None = 10.0
    error_weight: float = ERROR_WEIGHT
    effort_weight: float = EFFORT_WEIGHT
    steady_weight: float = 100.0
    steady_from: float = 0.5
    divergence_error: float = DIVERGENCE_ERROR
    start_from_scenario: bool = False
    objectives: int = 1

    def methods(self) -> tuple[str, ...]:
        """The tunable laws."""
        return tuple(GENES)

    def start_scenario(self, method: str) -> str:
        """The set point (seed 003 tunes both laws on it; the overrides set the method)."""
        return "uvms_setpoint"

    @staticmethod
    def _period(scenario: Any) -> float:
        return float(scenario.resolved("plant")["control_period"])

    def genes(self, scenario: Any, method: str) -> list[tuple[str, float, float]]:
        """(name, low, high) of every gene (the rates' high is 0.5 / dt of the scenario's plant)."""
        return gene_bounds(method, self._period(scenario))

    def overrides(self, scenario: Any, method: str, genes: Sequence[float]) -> dict[str, dict[str, Any]]:
        """The law's gains (and the method) on the controller; the plant's duration when ``horizon`` differs."""
        gains = decode_genes(genes, method=method, control_period=self._period(scenario))
        out: dict[str, dict[str, Any]] = {"controller": {"method": method, **gains}}
        if self.horizon is not None and float(scenario.duration) != float(self.horizon):
            out["plant"] = {"duration": float(self.horizon)}
        return out

    def initial(self, scenario: Any, method: str) -> list[list[float]]:
        """The start scenario's gains, encoded, when ``start_from_scenario`` and they are of the genes' form."""
        if not self.start_from_scenario:
            return []
        controller = scenario.resolved("controller")
        if controller["method"] != method:
            return []
        genes = encode_gains(controller, method=method, control_period=self._period(scenario))
        return [] if genes is None else [genes]

    def cost(self, record: RunRecord) -> float:
        """J (+ J_s when ``steady_weight`` > 0) of a run's record, or the divergence cost."""
        run = run_of(record)
        horizon = float(resolve_parameters(PLANT_PARAMETERS, record.sections.get("plant", {}))["duration"])
        k = diverged_at(run, self.divergence_error)
        if k is not None:
            reached = 0.0 if self.steady_weight > 0.0 or k == 0 else float(run.t[k - 1])
            return DIVERGED_COST * (1.0 + max(0.0, 1.0 - reached / horizon))
        cost = ga_cost(run, error_weight=self.error_weight, effort_weight=self.effort_weight)
        return cost + steady_error_cost(run, weight=self.steady_weight, start=self.steady_from * horizon)

    def fitness(self, scenario: Any, method: str, genes: Sequence[float]) -> float:
        """The cost of ``genes`` run in process from ``scenario`` (the divergence cost, doubled, when the run
        raises): what one GA evaluation does, picklable for the campaign engine."""
        from marine_tools.runner import run_scenario

        try:
            record = run_scenario(scenario.with_overrides(self.overrides(scenario, method, genes)))
        except Exception:  # noqa: BLE001 - a run that raises is a bad individual, not the end of the search
            return 2.0 * DIVERGED_COST
        return self.cost(record)


#: The spec the shipped gains were tuned with: 10 s horizon, J + J_s with w = 100 from 5 s, random start.
TUNING = UVMSTuning()
