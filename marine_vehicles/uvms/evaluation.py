"""Evaluation of the seed 003 runs from their record (README.md, "Evaluation"), per coordinate in the paper's order.

Everything is read from the topics of a :class:`~marine_tools.record.RunRecord` (an in-process run's or a
bag's, the same numbers): :func:`run_of` aligns ``joint_states``, ``joint_reference``,
``generalized_force/command``, ``controller/surface``, ``actuators/command`` and ``allocator/unallocated``
on their common stamps and takes the limits and the control period from the plant's parameters.  Figures:

* settling time (2 %): first time after which |e_i| stays within 2 % of the coordinate's excursion,
  max(|e_i(0)|, half the reference's peak-to-peak) (:func:`settling_bands`), NaN if it never settles;
* steady error: mean |e_i| over the last ``tail`` seconds;
* peak thruster and joint efforts, time with any actuator at its limit;
* control total variation per second, each effort divided by its limit (1/s; chattering measure);
* the GA cost J = int (e^T eta e + u^T gamma u) dt, eta = 1e3 I, gamma = 1e-6 I (seed 003 section 4 with our
  reading of the lost exponents), rectangle rule at the control period, e = q_d - q, u the efforts on
  ``actuators/applied`` (NaN unless every step but the last has them, as in a lock-step bag or an
  in-process run).

Off the paper's script (README.md, "Pass criteria"): :func:`pass_figures` judges a run by the vehicle's own
criteria (settled, inside the limits, not diverged) and :func:`feasibility` its situation (the reference inside
the workspace and the joint ranges); :func:`campaign_metrics` gives both to a campaign.

Seed 003 prints no table of results (its Tables 2-5 are gains: :data:`PAPER_GAINS`); its figures are
curves, which the plots (coordinates against the reference, efforts with their limits, the sliding
surfaces) put beside.  Error channels: e = q_d - q of theta0, theta1, theta2, x, y.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from marine_msgs_py import topics as T
from marine_tools.evaluate import VehicleEvaluation
from marine_tools.evaluation import convergence_time, steady_state_error, total_variation_rate, window_mask
from marine_tools.plots import Figure, Panel
from marine_tools.record import RunRecord
from marine_vehicles.uvms.description import PAPER_COORDINATE_NAMES, load_uvms_description, paper_from_model
from marine_vehicles.uvms.plant import UVMSPlantConfig
from marine_vehicles.uvms.topics import ACTUATORS, GENERALIZED_FORCE, SURFACE, UNALLOCATED
from marine_vehicles.uvms.vehicle import CAMPAIGN_METRICS

__all__ = [
    "CAMPAIGN_METRICS", "CHANNELS", "DIVERGENCE_ERROR", "EFFORT_WEIGHT", "ERROR_WEIGHT", "PAPER_GAINS",
    "PASS_MIN_EXCURSION", "PASS_STEADY_TIME", "SETTLING_FRACTION", "UVMSMetrics", "UVMSRun", "WORKSPACE",
    "campaign_metrics", "evaluate", "feasibility", "figures", "format_metrics", "ga_cost", "metrics", "pass_bands",
    "pass_figures", "run_of", "settling_bands",
]

#: The error channels, paper order.
CHANNELS: tuple[str, ...] = PAPER_COORDINATE_NAMES
SETTLING_FRACTION = 0.02
#: eta and gamma of the GA cost J (seed 003 section 4; the exponents are our reading of the OCR).
ERROR_WEIGHT = 1e3
EFFORT_WEIGHT = 1e-6
#: |e_i| (m, rad) beyond which a run counts as diverged.
DIVERGENCE_ERROR = 50.0

#: Pass criteria (ours; README.md, "Pass criteria"): the settling band is 2 % of the excursion, at least of this
#: one (m or rad: the paper's set point has 0.52 rad on theta0, 2.95 m on x), and a coordinate must have settled
#: this long before the end.
PASS_MIN_EXCURSION = 0.5
PASS_STEADY_TIME = 1.0
#: The workspace of the base (ours): |x|, |y| <= 8 m around the origin.
WORKSPACE = 8.0

_UNITS = ("rad", "rad", "rad", "m", "m")
_EFFORT_UNITS = ("N", "N", "N", "N m", "N m")

#: Seed 003 Tables 2-5 (the paper's GA-tuned gains, our reading of the OCR; README.md, "Printed gains"):
#: table -> (law, case, {gain: values in the paper's order theta0 theta1 theta2 x y}).
PAPER_GAINS: Mapping[str, tuple[str, str, Mapping[str, tuple[float, ...]]]] = {
    "Table 2": ("msismc", "set point", {
        "ki": (0.095, 0.095, 0.092, 0.9, 0.09), "kp": (1e-5, 0.006001, 1e-5, 1e-5, 1e-5),
        "kd": (0.0068, 0.0068, 0.0065, 0.0061, 0.0061), "rho": (300.0, 300.0, 300.0, 150.0, 150.0),
        "phi": (100.0, 100.0, 98.0, 105.0, 105.0)}),
    "Table 3": ("smc", "set point", {
        "k": (20.0, 20.0, 20.0, 18.0, 18.0), "lambda": (0.5, 0.5, 0.5, 0.6, 0.6),
        "phi": (0.0008, 0.0008, 0.0008, 0.0009, 0.0009)}),
    "Table 4": ("msismc", "trajectory", {
        "ki": (0.5, 0.5, 0.52, 0.48, 0.48), "kp": (0.0095, 0.0095, 0.0092, 0.009, 0.009),
        "kd": (0.0068, 0.0068, 0.0065, 0.0061, 0.0061), "rho": (220.0, 220.0, 218.0, 225.0, 225.0),
        "phi": (15.0, 15.0, 13.0, 16.0, 16.0)}),
    "Table 5": ("smc", "trajectory", {
        "k": (22.0, 22.0, 25.0, 17.0, 18.0), "lambda": (0.5, 0.5, 0.5, 0.5, 0.5),
        "phi": (0.006, 0.006, 0.007, 0.003, 0.003)}),
}


@dataclass(frozen=True)
class UVMSRun:
    """The samples of one run at the stamps t_k every loop topic has (rows, model order; efforts in actuator order)."""

    scenario: str
    method: str
    stamps: np.ndarray       # (n,) int64 ns
    t: np.ndarray            # (n,) s, stamp * 1e-9
    position: np.ndarray     # (n, 5) q
    velocity: np.ndarray     # (n, 5)
    reference: np.ndarray    # (n, 5) q_d
    demand: np.ndarray       # (n, 5) generalized force of the law
    efforts: np.ndarray      # (n, 5) allocated efforts, actuator order
    unallocated: np.ndarray  # (n, 5) generalized force the limits refused
    surface: np.ndarray      # (n, 5) sliding surfaces
    applied: Mapping[int, np.ndarray]   # stamp -> efforts the plant applied over [t_k, t_k+1)
    limits: np.ndarray       # (5,) actuator limits (inf = none)
    control_period: float    # s

    @property
    def error(self) -> np.ndarray:
        """e = q_d - q (model order)."""
        return self.reference - self.position

    @property
    def diverged(self) -> bool:
        """True if some |e_i| exceeds :data:`DIVERGENCE_ERROR` (the GA's divergence rule)."""
        return bool(self.t.size) and not float(np.max(np.abs(self.error))) <= DIVERGENCE_ERROR


def run_of(record: RunRecord) -> UVMSRun:
    """The aligned samples of ``record`` (module docstring)."""
    topics = (T.JOINT_STATES, T.JOINT_REFERENCE, GENERALIZED_FORCE, SURFACE, T.ACTUATORS_COMMAND, UNALLOCATED)
    series = [record.series(topic) for topic in topics]
    first = series[0].stamps
    if all(s.stamps == first for s in series[1:]):
        stamps = list(first)
        values = [s.values for s in series]
    else:
        common = set(first).intersection(*(s.stamps for s in series[1:]))
        stamps = [s for s in first if s in common]
        values = []
        for s in series:
            index = {stamp: i for i, stamp in enumerate(s.stamps)}
            values.append([s.values[index[stamp]] for stamp in stamps])
    states, references, demand, surface, efforts, unallocated = values
    applied = record.series(T.ACTUATORS_APPLIED) if record.has(T.ACTUATORS_APPLIED) else None
    plant = UVMSPlantConfig.from_parameters(record.sections.get("plant", {}))
    return UVMSRun(
        scenario=record.scenario, method=record.method,
        stamps=np.asarray(stamps, dtype=np.int64), t=np.asarray(stamps, dtype=np.int64) * 1e-9,
        position=np.array([x[0] for x in states]).reshape(-1, 5),
        velocity=np.array([x[1] for x in states]).reshape(-1, 5),
        reference=np.array([r[0] for r in references]).reshape(-1, 5),
        demand=np.array(demand).reshape(-1, 5), efforts=np.array(efforts).reshape(-1, 5),
        unallocated=np.array(unallocated).reshape(-1, 5), surface=np.array(surface).reshape(-1, 5),
        applied={} if applied is None else {s: np.array(u) for s, u in zip(applied.stamps, applied.values)},
        limits=plant.limits.copy(), control_period=plant.control_period_ns * 1e-9,
    )


def ga_cost(run: UVMSRun, *, error_weight: float = ERROR_WEIGHT, effort_weight: float = EFFORT_WEIGHT) -> float:
    """J = sum_k dt (eta e_k^T e_k + gamma u_k^T u_k) over every step but the last (u_k: ``actuators/applied``
    stamped t_k); NaN if a step has no applied efforts."""
    dt = run.control_period
    cost = 0.0
    for k in range(len(run.stamps) - 1):
        u = run.applied.get(int(run.stamps[k]))
        if u is None:   # a real-time bag: steps without an answer
            return math.nan
        e = run.reference[k] - run.position[k]
        cost += dt * (error_weight * float(e @ e) + effort_weight * float(u @ u))
    return cost


def settling_bands(run: UVMSRun) -> np.ndarray:
    """The 2 % settling band per coordinate (paper order): 2 % of max(|e_i(0)|, half the reference's
    peak-to-peak), 2 % of 1 (m or rad) where both are 0."""
    e0 = paper_from_model(run.error[0])
    ref = paper_from_model(run.reference)
    excursion = np.maximum(np.abs(e0), 0.5 * (ref.max(axis=0) - ref.min(axis=0)))
    return SETTLING_FRACTION * np.where(excursion > 0.0, excursion, 1.0)


@dataclass(frozen=True)
class UVMSMetrics:
    """Figures of one run; per-coordinate tuples are in the paper's order [theta0 theta1 theta2 x y]."""

    settling_time: tuple[float, ...]
    steady_error: tuple[float, ...]
    peak_effort: tuple[float, ...]  # thruster1..3 (N), joint1..2 (N m)
    saturated_time: float  # s with any actuator at its limit
    total_variation: tuple[float, ...]  # per actuator, effort / limit per second
    cost: float
    diverged: bool

    @property
    def settled(self) -> bool:
        """True if every coordinate settled."""
        return not self.diverged and all(math.isfinite(t) for t in self.settling_time)


def metrics(run: UVMSRun, *, tail: float = 1.0) -> UVMSMetrics:
    """Metrics of a run (``tail``: steady-error window, s)."""
    t = run.t
    e = paper_from_model(run.error)
    bands = settling_bands(run)
    settling = tuple(convergence_time(t, e[:, i], float(bands[i])) for i in range(5))
    limits = run.limits
    finite = np.isfinite(limits)
    at_limit = (
        np.any(np.abs(run.efforts[:, finite]) >= limits[finite] * (1.0 - 1e-9), axis=1)
        if finite.any()
        else np.zeros(len(t), dtype=bool)
    )
    dt = float(t[1] - t[0]) if len(t) > 1 else 0.0
    scale = np.where(finite, limits, 1.0)
    return UVMSMetrics(
        settling_time=settling,
        steady_error=tuple(float(x) for x in steady_state_error(t, e, tail)),
        peak_effort=tuple(float(x) for x in np.abs(run.efforts).max(axis=0)),
        saturated_time=float(np.count_nonzero(at_limit) * dt),
        total_variation=tuple(float(x) for x in total_variation_rate(t, run.efforts / scale)),
        cost=ga_cost(run),
        diverged=run.diverged,
    )


def format_metrics(run: UVMSRun, m: UVMSMetrics) -> str:
    """A short text report of one run."""
    names = " ".join(f"{n:>9}" for n in PAPER_COORDINATE_NAMES)
    lines = [
        f"{run.scenario} ({run.method}): {len(run.t)} samples to t = {run.t[-1]:.3f} s, "
        f"cost J = {m.cost:.6g}{', DIVERGED' if m.diverged else ''}",
        f"{'':18}{names}",
        f"{'settling 2 % (s)':18}" + " ".join(f"{x:9.3f}" if math.isfinite(x) else f"{'-':>9}"
                                               for x in m.settling_time) + "   ('-': never settles)",
        f"{'steady |e| (m,rad)':18}" + " ".join(f"{x:9.2e}" for x in m.steady_error),
        "peak efforts T1 T2 T3 (N), tau1 tau2 (N m): " + " ".join(f"{x:.1f}" for x in m.peak_effort),
        f"saturated time {m.saturated_time:.3f} s; total variation (limit/s): "
        + " ".join(f"{x:.3g}" for x in m.total_variation),
    ]
    return "\n".join(lines)


def figures(run: UVMSRun) -> list[Figure]:
    """Coordinates against the reference, efforts with their limits, the sliding surfaces (paper order)."""
    t = run.t
    q, ref, s = (paper_from_model(a) for a in (run.position, run.reference, run.surface))
    coordinates = Figure("coordinates", f"{run.scenario}: coordinates", [
        Panel(f"{name} ({unit})", [(run.method, t, q[:, i]), ("reference", t, ref[:, i])])
        for i, (name, unit) in enumerate(zip(PAPER_COORDINATE_NAMES, _UNITS))])
    efforts = Figure("efforts", f"{run.scenario}: efforts, limits dotted (no paper value)", [
        Panel(f"{name} ({unit})", [(name, t, run.efforts[:, i])],
              limits=(float(run.limits[i]), -float(run.limits[i])) if math.isfinite(run.limits[i]) else ())
        for i, (name, unit) in enumerate(zip(ACTUATORS, _EFFORT_UNITS))])
    # SMC: s = e_dot + lambda e; MS-ISMC: s = Kp e + Ki int e + Kd e_dot with Kd per m/s or rad/s (dimensionless)
    surface_units = tuple(f"{u}/s" for u in _UNITS) if run.method == "smc" else ("1",) * len(_UNITS)
    surfaces = Figure("surfaces", f"{run.scenario}: sliding surfaces", [
        Panel(f"s({name}) ({unit})", [(f"s({name})", t, s[:, i])])
        for i, (name, unit) in enumerate(zip(PAPER_COORDINATE_NAMES, surface_units))])
    return [coordinates, efforts, surfaces]


def _case(record: RunRecord) -> str:
    guidance = record.sections.get("guidance", {})
    moving = any(float(x) != 0.0 for name in ("sin_amplitude", "cos_amplitude") for x in guidance.get(name, ()))
    return "5.3 trajectory tracking" if moving else "5.2 set point"


def evaluate(record: RunRecord, *, window: tuple[float, float] | None = None) -> VehicleEvaluation:
    """e = q_d - q per coordinate (paper order), the figures of :func:`metrics` as actuator figures, the plots."""
    run = run_of(record)
    e = paper_from_model(run.error)
    m = metrics(run)
    act: dict[str, float] = {}
    for i, name in enumerate(CHANNELS):
        act[f"settling_{name}"] = m.settling_time[i]
        act[f"steady_{name}"] = m.steady_error[i]
    for i, name in enumerate(ACTUATORS):
        act[f"peak_{name}"] = m.peak_effort[i]
    act["saturated_time"] = m.saturated_time
    for i, name in enumerate(ACTUATORS):
        act[f"tv_{name}"] = m.total_variation[i]
    act["cost_J"] = m.cost
    return VehicleEvaluation(t=run.t, errors={ch: e[:, i] for i, ch in enumerate(CHANNELS)}, window=window,
                             paper={}, paper_label="seed 003 prints no table of results (figures only)",
                             actuators=act, figures=figures(run), case=_case(record), units=dict(zip(CHANNELS, _UNITS)))


def pass_bands(run: UVMSRun) -> np.ndarray:
    """The pass criteria's settling band per coordinate (paper order): 2 % of max(excursion,
    :data:`PASS_MIN_EXCURSION`), the excursion as in :func:`settling_bands`."""
    return np.maximum(settling_bands(run), SETTLING_FRACTION * PASS_MIN_EXCURSION)


def _joint_ranges(run: UVMSRun, record: RunRecord) -> np.ndarray:
    """|theta1|, |theta2| limits of the run's vehicle (model order entries 3 and 4)."""
    return np.array(load_uvms_description(record.sections.get("plant", {}).get("vehicle_file") or None).joint_ranges)


def pass_figures(run: UVMSRun, record: RunRecord) -> dict[str, float]:
    """The vehicle's pass criteria (README.md, "Pass criteria"): every coordinate settled in its pass band at
    least :data:`PASS_STEADY_TIME` before the end, every applied effort within its limit and both joints
    within their ranges over the whole run, no coordinate's error beyond :data:`DIVERGENCE_ERROR`;
    ``passed`` 1.0 if all hold."""
    t = run.t
    e = paper_from_model(run.error)
    bands = pass_bands(run)
    settling = np.array([convergence_time(t, e[:, i], float(bands[i])) for i in range(5)])
    settled = bool(np.all(np.isfinite(settling)) and np.max(settling) <= t[-1] - t[0] - PASS_STEADY_TIME)
    applied = np.array(list(run.applied.values())) if run.applied else np.zeros((0, 5))
    efforts_ok = bool(np.all(np.abs(applied) <= run.limits * (1.0 + 1e-12)))
    excursion = np.max(np.abs(run.position[:, 3:5]) / _joint_ranges(run, record), axis=0)
    joints_ok = bool(np.all(excursion <= 1.0))
    diverged = run.diverged
    return {
        "passed": float(settled and efforts_ok and joints_ok and not diverged),
        "settled": float(settled),
        "within_limits": float(efforts_ok and joints_ok),
        "diverged": float(diverged),
        "worst_settling": float(np.max(np.where(np.isfinite(settling), settling, t[-1] - t[0]))),
        "worst_final_error": float(np.max(np.abs(e[-1]) / bands)),
        "peak_joint_excursion": float(np.max(excursion)),
        "saturated_share": metrics(run).saturated_time / max(float(t[-1] - t[0]), run.control_period),
    }


def feasibility(run: UVMSRun, record: RunRecord) -> dict[str, float]:
    """The situation's feasibility (README.md, "Pass criteria"): the reference inside the workspace
    (|x|, |y| <= :data:`WORKSPACE`) and both joints' references inside their ranges over the whole run;
    ``reference_excursion`` the largest of those ratios (feasible: <= 1)."""
    ratios = np.concatenate((np.abs(run.reference[:, 0:2]).max(axis=0) / WORKSPACE,
                             np.abs(run.reference[:, 3:5]).max(axis=0) / _joint_ranges(run, record)))
    worst = float(np.max(ratios))
    return {"feasible": float(worst <= 1.0), "reference_excursion": worst}


def campaign_metrics(record: RunRecord, window: tuple[float, float] | None) -> dict[str, float]:
    """:data:`CAMPAIGN_METRICS` of one run: the pass criteria and the feasibility over the whole run (the
    criteria judge the run from its start; ``window`` only has to hold samples)."""
    run = run_of(record)
    window_mask(run.t, window)
    figures = {**pass_figures(run, record), **feasibility(run, record)}
    return {name: figures[name] for name in CAMPAIGN_METRICS}
