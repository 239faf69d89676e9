"""Evaluation of the seed 001 runs: the four LOS errors beside Table 2, thrust, funnel and pitch figures (README.md).

Read only from the record's topics (what a bag holds), on the stamps of ``target_tracking/errors`` (one
per step) and the samples of ``target_tracking/funnel`` and ``odom`` at them; the thrust is
``wrench/command`` (zero at a stamp the record lacks it: the controller's answer to a bag's last step may
be missing).  Metric definitions (README.md, "Evaluation"), per channel delta - delta~ (m), beta (deg),
alpha (deg), Z_e (m):

* RMSE over the whole run (trapezoid, :func:`marine_tools.evaluation.rmse`), delta~ = eta_1,inf (L_1 +
  eps_1) of the guidance's parameters (0.102 m);
* convergence time: the last exit from a band of 5 % of |e(0)| (:func:`marine_tools.evaluation.convergence_time`);
* funnel violations: samples with an error at or outside its recorded bounds, per channel;
* final x_e, peak |T| and total variation per second of the commanded (X, Z, M, N), peak |pitch| (and
  when), warned about above 60 deg.

Off the paper's script (README.md, "Pass criteria"): :func:`campaign_metrics` judges one run by the
vehicle's own criteria after the transient (the errors inside the paper's unwidened funnels, pitch within
the safe range, no divergence, the thrust off its limits) and the situation by its feasibility (the
target's speed, turn rate and depth rate within half of the vehicle's top speeds under full thrust).

Times are the stamps times 1e-9 (as the figures of README.md were computed).  ``odom`` carries the attitude
as a quaternion, read back with roll 0 and |theta| <= 90 deg: a pitch past 90 deg (a tumbling vehicle)
reads as 180 deg - theta with psi + 180 deg, so the state is unfolded through each such crossing
(:func:`unfolded_attitude`) before its pitch is used.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from controller_nodes.pntsmc import LAW_PARAMETERS, controller_step, law_spec
from guidance_node.target_los import CHANNELS, TargetLOSConfig
from guidance_node.target_monitor import TARGET_ZERO_THRUST
from marine_msgs_py import topics as T
from marine_msgs_py.parameters import resolve_parameters
from marine_tools.evaluate import VehicleEvaluation
from marine_tools.evaluation import convergence_time, rmse, total_variation_rate, window_mask, wrap_angle
from marine_tools.plots import Figure, Panel
from marine_tools.record import RunRecord
from marine_vehicles.rov5.model import ROV5Model, load_rov5_description
from marine_vehicles.target5.plant import Target5Description, load_target5_description
from marine_vehicles.target5.target import TargetPath
from marine_vehicles.target5.topics import TARGET_ERRORS, TARGET_FUNNEL, TARGET_TRANSFORMED
from marine_vehicles.target5.vehicle import CAMPAIGN_METRICS

__all__ = [
    "CAMPAIGN_METRICS", "DIVERGED_RANGE", "FEASIBLE_SHARE", "PITCH_TOLERANCE_DEG", "SATURATION_SHARE",
    "CHANNEL_NAMES", "CHANNEL_UNITS", "CONVERGENCE_FRACTION", "PITCH_WARNING_DEG", "TABLE2", "THRUST_LIMIT",
    "TrackingMetrics", "TrackingSeries", "evaluate", "model_uncertainty", "ratio_table", "rbf_estimate",
    "campaign_metrics", "safe_distance", "top_speeds", "tracking_metrics", "tracking_series", "unfolded_attitude",
]

#: Error channels of the evaluation (delta - delta~ in m, beta and alpha in deg, Z_e in m).
CHANNEL_NAMES = ("delta-delta~", "beta_deg", "alpha_deg", "Z_e")
CHANNEL_UNITS = ("m", "deg", "deg", "m")
#: Above this peak |pitch| the report warns (the pitch is unregulated; README.md).
PITCH_WARNING_DEG = 60.0
#: Convergence band: this fraction of |e(0)|.
CONVERGENCE_FRACTION = 0.05
#: The thrust limit drawn in the plots (seed 001 section 4: +-6000 N, N m).
THRUST_LIMIT = 6000.0
_THRUST = ("X", "Z", "M", "N")
_THRUST_LABELS = ("T_u (N)", "T_w (N)", "T_q (N m)", "T_r (N m)")

#: Seed 001 Table 2: paper name of the method -> RMSE and convergence time per channel delta, beta, alpha, Z_e
#: (m, deg, deg, m; s).
TABLE2: Mapping[str, Mapping[str, tuple[float, float, float, float]]] = {
    "PNTSMC": {"rmse": (0.1870, 0.3791, 3.1786, 0.0097), "convergence": (10.59, 4.351, 4.639, 2.625)},
    "PTSMC": {"rmse": (0.1942, 0.4598, 6.1865, 0.0104), "convergence": (10.7, 4.146, 4.121, 3.951)},
    "TSMC": {"rmse": (0.6008, 0.5070, 6.3648, 0.0109), "convergence": (41.33, 3.18, 4.797, 3.246)},
}


def safe_distance(record: RunRecord) -> float:
    """delta~ = eta_1,inf (L_1 + eps_1) of the run's guidance parameters (Table 1: 0.102 m)."""
    section = record.sections.get("guidance", {})
    given = {k: v for k, v in section.items() if k.startswith(("funnel.", "transform.", "error_"))}
    return TargetLOSConfig.from_parameters(given).safe_distance


@dataclass(frozen=True)
class TrackingSeries:
    """What the figures are computed from, one row per ``target_tracking/errors`` stamp."""

    t: np.ndarray           # (n,) s
    state: np.ndarray       # (n, 10) [x y z theta psi u v w q r] NED/FRD (odom, attitude unfolded)
    target: np.ndarray      # (n, 3) target position NED (target/odom), NaN where the record lacks it
    errors: np.ndarray      # (n, 7) delta beta alpha Z_e x_e y_e z_e
    lower: np.ndarray       # (n, 4) funnel bounds
    upper: np.ndarray       # (n, 4)
    command: np.ndarray     # (n, 4) X Z M N (0 where the record lacks it)
    safe_distance: float

    def channel_errors(self) -> np.ndarray:
        """(n, 4): delta - delta~ (m), beta (deg), alpha (deg), Z_e (m)."""
        e = self.errors[:, 0:4].copy()
        e[:, 0] -= self.safe_distance
        e[:, 1:3] = np.degrees(e[:, 1:3])
        return e


def unfolded_attitude(state: np.ndarray) -> np.ndarray:
    """``state`` rows [x y z theta psi u v w q r] with theta and psi continued through |theta| = 90 deg (module
    docstring): a jump of psi by more than 90 deg between two samples (10 ms apart: no vehicle turns that
    fast) marks a crossing, after which theta reads +-180 deg - theta and psi reads psi - 180 deg; theta is
    then continued through +-180 deg (a vehicle that tumbles over)."""
    out = np.array(state, dtype=float)
    if out.shape[0] < 2:
        return out
    jumps = np.abs(wrap_angle(np.diff(out[:, 4]))) > 0.5 * math.pi
    flipped = np.cumsum(jumps) % 2 == 1
    if flipped.any():
        rows = np.flatnonzero(flipped) + 1
        theta = out[rows, 3]
        out[rows, 3] = np.copysign(math.pi, theta) - theta
        out[rows, 4] = wrap_angle(out[rows, 4] - math.pi)
        if np.any(np.abs(np.diff(out[:, 3])) > math.pi):
            out[:, 3] = np.unwrap(out[:, 3])
    return out


def _at(record: RunRecord, topic: str, stamps: list[int], width: int, fill: float) -> np.ndarray:
    """Rows of ``topic``'s values at ``stamps`` (``fill`` where it has none)."""
    if not record.has(topic):
        return np.full((len(stamps), width), fill)
    series = record.series(topic)
    index = dict(zip(series.stamps, series.values))
    return np.array([np.ravel(index[s])[:width] if s in index else np.full(width, fill) for s in stamps],
                    dtype=float)


def tracking_series(record: RunRecord) -> TrackingSeries:
    """The rows of ``record`` the figures read (module docstring)."""
    errors, odom, funnel = (record.series(topic) for topic in (TARGET_ERRORS, T.ODOM, TARGET_FUNNEL))
    errors_at, odom_at, funnel_at = (dict(zip(x.stamps, x.values)) for x in (errors, odom, funnel))
    stamps = [s for s in errors.stamps if s in odom_at and s in funnel_at]
    return TrackingSeries(
        t=np.array(stamps, dtype=np.int64) * 1e-9,
        state=unfolded_attitude(np.array([odom_at[s] for s in stamps], dtype=float)),
        target=_at(record, T.TARGET_ODOM, stamps, 3, math.nan),
        errors=np.array([errors_at[s][0] for s in stamps], dtype=float),
        lower=np.array([funnel_at[s][0] for s in stamps], dtype=float),
        upper=np.array([funnel_at[s][1] for s in stamps], dtype=float),
        command=_at(record, T.WRENCH_COMMAND, stamps, 4, 0.0),
        safe_distance=safe_distance(record),
    )


@dataclass(frozen=True)
class TrackingMetrics:
    """Figures of one run (channels delta - delta~, beta, alpha, Z_e; thrust X Z M N)."""

    method: str
    duration: float
    rmse: tuple[float, ...]
    convergence: tuple[float, ...]
    final_x_e: float
    final_errors: tuple[float, ...]
    funnel_violations: tuple[int, ...]
    peak_thrust: tuple[float, ...]
    thrust_variation: tuple[float, ...]
    peak_pitch_deg: float
    peak_pitch_time: float

    @property
    def pitch_warning(self) -> bool:
        """True if the peak |pitch| exceeds :data:`PITCH_WARNING_DEG`."""
        return self.peak_pitch_deg > PITCH_WARNING_DEG

    @property
    def violation_steps(self) -> int:
        """Samples with at least one error outside its funnel (the largest per-channel count bounds it)."""
        return max(self.funnel_violations)


def tracking_metrics(record: RunRecord, series: TrackingSeries | None = None) -> TrackingMetrics:
    """The figures of one run (module docstring)."""
    s = tracking_series(record) if series is None else series
    t = s.t
    e = s.channel_errors()
    rms = tuple(float(x) for x in rmse(t, e))
    conv = tuple(convergence_time(t, e[:, j], CONVERGENCE_FRACTION * abs(e[0, j])) for j in range(4))
    raw = s.errors[:, 0:4]
    outside = (raw <= s.lower) | (raw >= s.upper)
    pitch = np.abs(s.state[:, 3])
    k = int(np.argmax(pitch))
    return TrackingMetrics(
        method=record.method, duration=float(t[-1] - t[0]), rmse=rms, convergence=conv,
        final_x_e=float(s.errors[-1, 4]), final_errors=tuple(float(x) for x in e[-1]),
        funnel_violations=tuple(int(x) for x in outside.sum(axis=0)),
        peak_thrust=tuple(float(x) for x in np.max(np.abs(s.command), axis=0)),
        thrust_variation=tuple(float(x) for x in total_variation_rate(t, s.command)),
        peak_pitch_deg=math.degrees(float(pitch[k])), peak_pitch_time=float(t[k]),
    )


def ratio_table(metrics: Mapping[str, TrackingMetrics]) -> list[tuple[str, tuple[float, ...], tuple[float, ...]]]:
    """Per baseline present (paper names): (name, our RMSE ratios baseline/PNTSMC, the paper's) per channel."""
    rows: list[tuple[str, tuple[float, ...], tuple[float, ...]]] = []
    if "PNTSMC" not in metrics:
        return rows
    ours = metrics["PNTSMC"].rmse
    paper = TABLE2["PNTSMC"]["rmse"]
    for name in ("PTSMC", "TSMC"):
        if name in metrics:
            rows.append((name, tuple(b / a for a, b in zip(ours, metrics[name].rmse)),
                         tuple(b / a for a, b in zip(paper, TABLE2[name]["rmse"]))))
    return rows


def rbf_estimate(record: RunRecord) -> tuple[np.ndarray, np.ndarray]:
    """(t, Delta_hat): the RBF estimate of eq. (38) (u, q, r, w; N, N m) the controller computed at each step,
    which no topic carries: its law, built from the record's controller parameters, stepped again over the
    recorded ``odom``, ``target_tracking/errors`` and ``target_tracking/transformed`` (the same numbers, as the
    law is deterministic); zero for the laws without RBF."""
    section = record.sections.get("controller", {})
    spec = law_spec(record.method)
    law = spec.core_class(spec.config_class.from_parameters(
        section, ROV5Model(load_rov5_description(section.get("vehicle_file") or None))))
    odom, errors, transformed = (record.series(topic) for topic in (T.ODOM, TARGET_ERRORS, TARGET_TRANSFORMED))
    odom_at, errors_at = dict(zip(odom.stamps, odom.values)), dict(zip(errors.stamps, errors.values))
    stamps, estimates = [], []
    for stamp, (eps, eps_dot, zeta, zeta_dot, status) in zip(transformed.stamps, transformed.values):
        if stamp not in odom_at or stamp not in errors_at:
            continue
        state, (los, los_rate) = odom_at[stamp], errors_at[stamp]
        out = controller_step(law, stamp, zero_thrust=status == TARGET_ZERO_THRUST, eta=state[0:5], nu=state[5:10],
                              los=los, los_rate=los_rate, eps=eps, eps_dot=eps_dot, zeta=zeta, zeta_dot=zeta_dot)
        stamps.append(stamp)
        estimates.append(out.estimate)
    return np.array(stamps, dtype=np.int64) * 1e-9, np.array(estimates, dtype=float).reshape(-1, 4)


def model_uncertainty(record: RunRecord) -> tuple[np.ndarray, np.ndarray]:
    """(t, Delta(nu)) of eq. (47) along ``odom`` (u, v, w, q, r; N, N m), from the plant's description: what
    the RBF estimate of :func:`rbf_estimate` is meant to approximate."""
    description = load_target5_description(record.sections.get("plant", {}).get("description_file") or None)
    odom = record.series(T.ODOM)
    return (np.array(odom.stamps, dtype=np.int64) * 1e-9,
            np.array([description.uncertainty(state[5:10]) for state in odom.values], dtype=float))


def _figures(record: RunRecord, s: TrackingSeries) -> list[Figure]:
    t = s.t
    scale = (1.0, math.degrees(1.0), math.degrees(1.0), 1.0)
    units = ("m", "deg", "deg", "m")
    errors = [Panel(f"{ch} ({u})", [(ch, t, s.errors[:, j] * scale[j]), ("lower bound", t, s.lower[:, j] * scale[j]),
                                    ("upper bound", t, s.upper[:, j] * scale[j])],
                    limits=(s.safe_distance,) if j == 0 else ())
              for j, (ch, u) in enumerate(zip(CHANNELS, units))]
    thrust = [Panel(label, [(d, t, s.command[:, j])], limits=(-THRUST_LIMIT, THRUST_LIMIT))
              for j, (d, label) in enumerate(zip(_THRUST, _THRUST_LABELS))]
    chase = [Panel("y east (m)", [("target eq. (45)", s.target[:, 0], s.target[:, 1]),
                                  ("vehicle", s.state[:, 0], s.state[:, 1])], xlabel="x north (m)"),
             Panel("z down (m)", [("target eq. (45)", t, s.target[:, 2]), ("vehicle", t, s.state[:, 2])])]
    return [Figure("errors", f"{record.scenario}: LOS errors in their prescribed-performance funnels", errors),
            Figure("thrust", f"{record.scenario}: commanded thrust; dotted: the paper's limits +-{THRUST_LIMIT:g} "
                   "N, N m (seed 001 section 4)", thrust),
            Figure("chase", f"{record.scenario}: the vehicle chasing the target", chase[:1]),
            Figure("depth", f"{record.scenario}: depth of the vehicle and the target", chase[1:])]


def evaluate(record: RunRecord, *, window: tuple[float, float] | None = None) -> VehicleEvaluation:
    """delta - delta~, beta, alpha, Z_e beside Table 2's RMSE; thrust peaks and total variation, funnel
    violations, peak pitch and the final x_e as actuator figures."""
    s = tracking_series(record)
    e = s.channel_errors()
    label = record.spec.method_label(record.method)
    m = tracking_metrics(record, s)
    act = {f"thrust_peak_{d}": v for d, v in zip(_THRUST, m.peak_thrust)}
    act.update({f"thrust_tv_{d}": v for d, v in zip(_THRUST, m.thrust_variation)})
    act.update({"funnel_violation_samples": float(m.violation_steps), "peak_pitch_deg": m.peak_pitch_deg,
                "final_x_e": m.final_x_e})
    return VehicleEvaluation(t=s.t, errors={name: e[:, j] for j, name in enumerate(CHANNEL_NAMES)}, window=window,
                             paper={("RMSE", name): TABLE2[label]["rmse"][j] for j, name in enumerate(CHANNEL_NAMES)},
                             paper_label=f"seed 001 Table 2, {label}", actuators=act, figures=_figures(record, s),
                             units=dict(zip(CHANNEL_NAMES, CHANNEL_UNITS)))


#: The envelope's discrete overshoot allowed beyond the pitch limit (deg).
PITCH_TOLERANCE_DEG = 2.0
#: Largest share of steps after the transient with a thrust command at its limit.
SATURATION_SHARE = 0.05
#: A situation is feasible if the target needs at most this share of the vehicle's top speeds.
FEASIBLE_SHARE = 0.5
#: A vehicle farther than this from the target at the end has diverged (m).
DIVERGED_RANGE = 1.0


def top_speeds(description: Target5Description, model: ROV5Model) -> tuple[float, float, float]:
    """Steady top surge speed, heave speed (m/s) and yaw rate (rad/s) under the full thrust against the nominal
    model's drift (eq. (9)) and the Delta of eq. (47), each DOF alone (bisection)."""
    out = []
    for k in (0, 2, 4):
        def net(x: float, k: int = k) -> float:
            nu = [0.0] * 5
            nu[k] = x
            return model.drift((0.0,) * 5, nu)[k] + model.inverse_inertia[k] * (
                description.max_wrench - description.uncertainty(nu)[k])
        lo, hi = 0.0, 1.0
        while net(hi) > 0.0:
            lo, hi = hi, 2.0 * hi
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if net(mid) > 0.0 else (lo, mid)
        out.append(lo)
    return out[0], out[1], out[2]


def campaign_metrics(record: RunRecord, window: tuple[float, float] | None) -> dict[str, float]:
    """:data:`CAMPAIGN_METRICS` of one run; ``passed`` = 1 if every pass criterion holds (README.md, "Pass
    criteria"), ``feasible`` = 1 if the situation is within the vehicle's reach (module docstring)."""
    s = tracking_series(record)
    late = window_mask(s.t, window)
    e = s.channel_errors()
    rms = rmse(s.t[late], e[late])
    guidance = TargetLOSConfig.from_parameters({k: v for k, v in record.sections.get("guidance", {}).items()
                                                if k.startswith(("funnel.", "transform.", "error_"))})
    nominal = np.array([[ch.bounds(t)[0:2] for ch in guidance.channels] for t in s.t])     # (n, 4, 2)
    raw = s.errors[:, 0:4]
    outside = np.any((raw <= nominal[:, :, 0]) | (raw >= nominal[:, :, 1]), axis=1)
    widening = s.upper / nominal[:, :, 1]
    controller = resolve_parameters(LAW_PARAMETERS, {k: v for k, v in record.sections.get("controller", {}).items()
                                                     if k in {spec.name for spec in LAW_PARAMETERS}})
    limit = float(controller["max_wrench"])
    saturated = (np.abs(s.command[late]) >= limit).any(axis=1)
    pitch = float(np.degrees(np.max(np.abs(s.state[:, 3]))))
    pitch_limit = float(controller["pitch_envelope.limit"])
    final_range = float(np.linalg.norm(s.state[-1, 0:3] - s.target[-1]))
    plant = record.sections.get("plant", {})
    u_top, w_top, r_top = top_speeds(load_target5_description(plant.get("description_file") or None),
                                     ROV5Model(load_rov5_description(plant.get("vehicle_file") or None)))
    path = TargetPath.from_parameters({k: v for k, v in record.sections.get("target", {}).items()
                                       if k.startswith("target.")})
    speed = abs(path.radius * path.angular_rate) + math.hypot(path.drift[0], path.drift[1])
    feasible = (speed <= FEASIBLE_SHARE * u_top and abs(path.drift[2]) <= FEASIBLE_SHARE * w_top
                and abs(path.angular_rate) <= FEASIBLE_SHARE * r_top)
    out = {"late_rmse_delta": float(rms[0]), "late_rmse_beta_deg": float(rms[1]), "late_rmse_alpha_deg": float(rms[2]),
           "late_rmse_Z_e": float(rms[3]), "late_funnel_violations": float(outside[late].sum()),
           "late_widening": float(widening[late].max()), "peak_widening": float(widening.max()),
           "late_saturated_share": float(saturated.mean()), "peak_pitch_deg": pitch, "pitch_limit_deg": pitch_limit,
           "final_range": final_range, "target_speed": speed, "feasible": float(feasible)}
    passed = (out["late_funnel_violations"] == 0.0 and pitch <= pitch_limit + PITCH_TOLERANCE_DEG
              and final_range < DIVERGED_RANGE and out["late_saturated_share"] <= SATURATION_SHARE
              and bool(np.all(np.isfinite(s.state))))
    out["passed"] = float(passed)
    return out
