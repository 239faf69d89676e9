"""Evaluation of the seed 000 arm runs from their record (README.md, "Evaluation"): joint errors, funnel,
torques, end-effector error.

Everything is read from the record's topics (what a bag holds), on the stamps that ``joint_states``,
``joint_reference`` and ``joint_commands`` all have (:func:`run_of`).  Per joint, e = q - q_d (wrapped):

* ``settling_time``: first time after which |e| stays within ``band`` (default 2 % of |e(0)|,
  at least 1 mrad);
* ``overshoot``: largest excursion past zero on the side opposite to e(0), in % of |e(0)|;
* ``steady_error``: mean |e| over the last ``window`` seconds;
* ``funnel_violations``: samples with e <= -b_L or e >= b_U (FT-PP-SMC-IS's ``controller/funnel``);
* ``peak_torque`` (N m) and ``saturated_time`` (s with |tau| at its limit) of the applied torque, the
  command clipped to the plant's torque limits (what the plant applies over [t_k, t_k+1));
* ``torque_variation``: total variation of tau / tau_max per second, summed over the joints (the
  chattering figure); ``torque_variation_per_joint`` per joint;
* ``ee_error_max`` / ``ee_error_rms``: Cartesian distance between the tool (``ee_pose``) and its desired
  position (``ee_pose/desired``) (m), from ``ee_after`` seconds on (0: the whole run; NaN for a run that
  ends before).

The seed prints no figure of its own (its Table 2 is lost): :func:`evaluate` gives our channels and
figures; the comparison of the three laws is :mod:`marine_vehicles.arm6.report`.  :func:`campaign_metrics`
judges a run off the paper's script by the arm's pass criteria and its situation by a feasibility check
(README.md, "Off the paper's script").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from controller_nodes.ftppsmc_is import funnel, ppf, ppf_shape
from marine_tools.evaluate import VehicleEvaluation
from marine_tools.evaluation import window_mask
from marine_tools.plots import Figure, Panel
from marine_tools.record import RunRecord
from marine_vehicles.arm6 import topics as T
from marine_vehicles.arm6.description import ARM6_JOINTS, load_arm6_description
from marine_vehicles.arm6.kinematics import Arm6Kinematics
from marine_vehicles.arm6.nominal import NominalArm6
from marine_vehicles.arm6.vehicle import CAMPAIGN_METRICS

__all__ = [
    "FEASIBILITY", "PASS_CRITERIA", "PRESCRIBED_FUNNEL", "ArmMetrics", "ArmRun", "arm_metrics", "campaign_metrics",
    "evaluate", "feasibility", "format_metrics", "funnel_violations", "overshoot", "prescribed_funnel_violations",
    "run_of", "saturated_time", "settling_time", "steady_error", "torque_limit_of", "torque_variation",
    "worst_torque_variation",
]


@dataclass
class ArmRun:
    """The samples of one run, one row per control step t_k (arrays (n,) or (n, 6))."""

    method: str
    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    q_d: np.ndarray
    qdot_d: np.ndarray
    qddot_d: np.ndarray
    torque: np.ndarray            # published command at t_k (already clipped by the law)
    applied: np.ndarray           # what the plant applies over [t_k, t_k+1): the command clipped to its limits
    disturbance: np.ndarray       # d(t_k) (zeros if the record has none)
    ee: np.ndarray                # (n, 3) tool position (zeros if the record has none)
    ee_desired: np.ndarray        # (n, 3)
    lower: np.ndarray | None      # funnel b_L (FT-PP-SMC-IS only)
    upper: np.ndarray | None
    zeta: np.ndarray | None
    torque_limit: np.ndarray

    @property
    def error(self) -> np.ndarray:
        """e = q - q_d, wrapped."""
        return (self.q - self.q_d + np.pi) % (2.0 * np.pi) - np.pi


def torque_limit_of(record: RunRecord) -> np.ndarray:
    """The plant's torque limits (N m), from the description its section names."""
    plant = record.sections.get(record.spec.role("plant").section, {})
    return np.asarray(load_arm6_description(str(plant.get("vehicle_file", "")) or None).torque_limit, dtype=float)


def run_of(record: RunRecord) -> ArmRun:
    """The samples of a record on the stamps that ``joint_states``, ``joint_reference`` and ``joint_commands``
    all have; the funnel and the auxiliary state only if they cover every one of those stamps."""
    series = {topic: record.topics.get(topic) for topic in (
        T.JOINT_STATES, T.JOINT_REFERENCE, T.JOINT_COMMANDS, T.DISTURBANCE_TRUTH, T.EE_POSE, T.EE_POSE_DESIRED,
        T.FUNNEL, T.AUXILIARY)}
    by_stamp = {topic: dict(zip(s.stamps, s.values)) if s is not None else {} for topic, s in series.items()}
    states, reference, commands = (by_stamp[t] for t in (T.JOINT_STATES, T.JOINT_REFERENCE, T.JOINT_COMMANDS))
    stamps = sorted(s for s in states if s in reference and s in commands)
    if not stamps:
        msg = (f"the record of {record.scenario} ({record.source}) holds no stamp with joint_states, "
               "joint_reference and joint_commands")
        raise ValueError(msg)
    n = len(stamps)
    q, qdot = (np.array(x) for x in zip(*(states[s] for s in stamps)))
    q_d, qdot_d, qddot_d = (np.array(x) for x in zip(*(reference[s] for s in stamps)))
    torque = np.array([commands[s] for s in stamps])
    limit = torque_limit_of(record)

    def rows(topic: str, width: int, pick: int | None = None) -> np.ndarray:
        values = by_stamp[topic]
        if not values:
            return np.zeros((n, width))
        return np.array([values[s] if pick is None else values[s][pick] for s in stamps])

    def complete(topic: str) -> bool:
        return bool(by_stamp[topic]) and all(s in by_stamp[topic] for s in stamps)

    funnel = [by_stamp[T.FUNNEL][s] for s in stamps] if complete(T.FUNNEL) else None
    return ArmRun(
        method=record.method, t=np.array(stamps) * 1e-9, q=q, qdot=qdot, q_d=q_d, qdot_d=qdot_d, qddot_d=qddot_d,
        torque=torque,
        applied=np.clip(torque, -limit, limit), disturbance=rows(T.DISTURBANCE_TRUTH, 6),
        ee=rows(T.EE_POSE, 3, 0), ee_desired=rows(T.EE_POSE_DESIRED, 3, 0),
        lower=np.array([b[0] for b in funnel]) if funnel else None,
        upper=np.array([b[1] for b in funnel]) if funnel else None,
        zeta=np.array([by_stamp[T.AUXILIARY][s][1] for s in stamps]) if complete(T.AUXILIARY) else None,
        torque_limit=limit,
    )


# --- metrics -------------------------------------------------------------------------------------
def settling_time(t: np.ndarray, e: np.ndarray, band: np.ndarray) -> np.ndarray:
    """Per joint: the first t after which |e| <= band holds to the end (inf if never)."""
    out = np.full(e.shape[1], np.inf)
    for j in range(e.shape[1]):
        outside = np.nonzero(np.abs(e[:, j]) > band[j])[0]
        if outside.size == 0:
            out[j] = t[0]
        elif outside[-1] < len(t) - 1:
            out[j] = t[outside[-1] + 1]
    return out


def overshoot(e: np.ndarray) -> np.ndarray:
    """Per joint: max excursion of e past 0 opposite to e(0), % of |e(0)| (0 if e(0) = 0)."""
    e0 = e[0]
    scale = np.where(np.abs(e0) > 0.0, np.abs(e0), np.inf)
    past = np.max(-np.sign(e0) * e, axis=0)
    return 100.0 * np.maximum(past, 0.0) / scale


def steady_error(t: np.ndarray, e: np.ndarray, window: float) -> np.ndarray:
    """Per joint: mean |e| over the last ``window`` seconds."""
    mask = t >= t[-1] - window
    return np.mean(np.abs(e[mask]), axis=0)


def funnel_violations(e: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Per joint: samples with e <= -b_L or e >= b_U."""
    return np.sum((e <= -lower) | (e >= upper), axis=0)


def saturated_time(torque: np.ndarray, limit: np.ndarray, dt: float) -> np.ndarray:
    """Per joint: seconds with |tau| at (or above) its limit."""
    return dt * np.sum(np.abs(torque) >= limit * (1.0 - 1e-12), axis=0)


def torque_variation(torque: np.ndarray, limit: np.ndarray, duration: float) -> np.ndarray:
    """Per joint: sum |tau_k+1 - tau_k| / tau_max over the run, per second."""
    return np.sum(np.abs(np.diff(torque, axis=0)), axis=0) / limit / duration


def worst_torque_variation(t: np.ndarray, torque: np.ndarray, limit: np.ndarray, span: float = 1.0) -> np.ndarray:
    """Per joint: the largest :func:`torque_variation` over any ``span`` seconds of the run (the whole run if
    shorter), so that a burst of chatter is not averaged away by a smooth remainder."""
    if t[-1] - t[0] <= span:
        return torque_variation(torque, limit, max(float(t[-1] - t[0]), 1e-9))
    steps = np.concatenate([np.zeros((1, torque.shape[1])), np.cumsum(np.abs(np.diff(torque, axis=0)), axis=0)])
    end = np.searchsorted(t, t + span, side="right") - 1
    starts = np.nonzero(t + span <= t[-1])[0]
    return np.max(steps[end[starts]] - steps[starts], axis=0) / limit / span


@dataclass(frozen=True)
class ArmMetrics:
    """The figures of one run (module docstring; per-joint arrays, scalars summed or maximised)."""

    method: str
    settling_time: np.ndarray
    overshoot: np.ndarray
    steady_error: np.ndarray
    funnel_violations: np.ndarray | None
    peak_torque: np.ndarray
    peak_torque_ratio: np.ndarray
    saturated_time: np.ndarray
    torque_variation_per_joint: np.ndarray
    ee_error_max: float
    ee_error_rms: float
    nan_commands: int

    @property
    def torque_variation(self) -> float:
        """Total variation of tau / tau_max per second, summed over the joints."""
        return float(np.sum(self.torque_variation_per_joint))


def arm_metrics(run: ArmRun, *, band: np.ndarray | float | None = None, window: float = 0.5,
                ee_after: float = 0.0) -> ArmMetrics:
    """Metrics of ``run`` (module docstring)."""
    e = run.error
    if band is None:
        band_arr = np.maximum(0.02 * np.abs(e[0]), 1e-3)
    else:
        band_arr = np.broadcast_to(np.asarray(band, dtype=float), (6,))
    dt = float(np.median(np.diff(run.t))) if len(run.t) > 1 else 0.0
    duration = max(float(run.t[-1] - run.t[0]), dt)
    late = run.t >= ee_after
    ee_error = np.linalg.norm(run.ee[late] - run.ee_desired[late], axis=1) if late.any() else np.full(1, np.nan)
    return ArmMetrics(
        method=run.method,
        settling_time=settling_time(run.t, e, band_arr),
        overshoot=overshoot(e),
        steady_error=steady_error(run.t, e, window),
        funnel_violations=(None if run.lower is None or run.upper is None
                           else funnel_violations(e, run.lower, run.upper)),
        peak_torque=np.max(np.abs(run.applied), axis=0),
        peak_torque_ratio=np.max(np.abs(run.applied), axis=0) / run.torque_limit,
        saturated_time=saturated_time(run.applied, run.torque_limit, dt),
        torque_variation_per_joint=torque_variation(run.applied, run.torque_limit, duration),
        ee_error_max=float(np.max(ee_error)),
        ee_error_rms=float(np.sqrt(np.mean(ee_error ** 2))),
        nan_commands=int(np.sum(~np.isfinite(run.torque))),
    )


def format_metrics(m: ArmMetrics) -> str:
    """Human-readable summary."""
    def row(name: str, values: np.ndarray, fmt: str = "{:.4g}") -> str:
        return f"  {name:<28}" + " ".join(fmt.format(v) for v in values)
    lines = [f"method {m.method}",
             row("settling time (s)", m.settling_time),
             row("overshoot (%)", m.overshoot),
             row("steady error (mrad)", 1e3 * m.steady_error),
             row("peak |tau| / limit", m.peak_torque_ratio),
             row("saturated time (s)", m.saturated_time),
             row("TV(tau/limit) per s", m.torque_variation_per_joint)]
    if m.funnel_violations is not None:
        lines.append(row("funnel violations", m.funnel_violations, "{:d}"))
    lines.append(f"  TV total per s {m.torque_variation:.4g}; EE error max {1e3 * m.ee_error_max:.3f} mm, "
                 f"RMS {1e3 * m.ee_error_rms:.3f} mm; NaN commands {m.nan_commands}")
    return "\n".join(lines)


# --- the one evaluation's hook -------------------------------------------------------------------
def evaluate(record: RunRecord, *, window: tuple[float, float] | None = None) -> VehicleEvaluation:
    """Joint errors e_1 .. e_6 (channels ``joint1`` .. ``joint6``, rad); :func:`arm_metrics` as actuator
    figures; plots of the errors in their funnel, the applied torques with their limits, the tool position
    beside the desired one and the disturbance."""
    run = run_of(record)
    e = run.error
    m = arm_metrics(run)
    act: dict[str, float] = {}
    for j, joint in enumerate(ARM6_JOINTS):
        act[f"settling_time_{joint}"] = float(m.settling_time[j])
        act[f"overshoot_pct_{joint}"] = float(m.overshoot[j])
        act[f"steady_error_{joint}"] = float(m.steady_error[j])
        act[f"peak_torque_ratio_{joint}"] = float(m.peak_torque_ratio[j])
        act[f"saturated_time_{joint}"] = float(m.saturated_time[j])
        act[f"torque_tv_{joint}"] = float(m.torque_variation_per_joint[j])
    act["torque_tv"] = m.torque_variation
    if m.funnel_violations is not None:
        act["funnel_violations"] = float(np.sum(m.funnel_violations))
    act["ee_error_max"] = m.ee_error_max
    act["ee_error_rms"] = m.ee_error_rms
    act["nan_commands"] = float(m.nan_commands)
    t = run.t
    label = record.spec.method_label(record.method)
    error_panels = []
    for j, joint in enumerate(ARM6_JOINTS):
        curves = [("e = q - q_d", t, e[:, j])]
        if run.lower is not None and run.upper is not None:
            curves += [("-b_L", t, -run.lower[:, j]), ("b_U", t, run.upper[:, j])]
        error_panels.append(Panel(f"{joint} e (rad)", curves))
    figures = [
        Figure("joint_errors", f"{record.scenario} ({label}): joint errors and the prescribed funnel", error_panels),
        Figure("torques", f"{record.scenario} ({label}): applied torques, limits dotted (no paper value)",
               [Panel(f"{joint} tau (N m)", [("tau", t, run.applied[:, j])],
                      limits=(float(run.torque_limit[j]), -float(run.torque_limit[j])))
                for j, joint in enumerate(ARM6_JOINTS)]),
        Figure("ee_position", f"{record.scenario} ({label}): tool position and desired position (arm base frame)",
               [Panel(f"{axis} (m)", [("tool", t, run.ee[:, i]), ("desired", t, run.ee_desired[:, i])])
                for i, axis in enumerate("xyz")]),
        Figure("disturbance", f"{record.scenario}: joint disturbance d(t)",
               [Panel(f"{joint} d (N m)", [("d", t, run.disturbance[:, j])]) for j, joint in enumerate(ARM6_JOINTS)]),
    ]
    return VehicleEvaluation(t=t, errors={joint: e[:, j] for j, joint in enumerate(ARM6_JOINTS)}, window=window,
                             paper={}, paper_label="seed 000 prints no figures of its own (its Table 2 is lost)",
                             actuators=act, figures=figures, case=record.spec.cases(record.scenario) or "",
                             units=dict.fromkeys(ARM6_JOINTS, "rad"))


# --- off the paper's script: pass criteria and feasibility (README.md, "Off the paper's script") ----------
#: The funnel every law is judged by, FT-PP-SMC-IS's of the tracking case (10)-(11): rho_inf per joint (rad),
#: T (s), kappa, delta, initial ratio; rho0 = max(|e(0)| / ratio, rho_inf).
PRESCRIBED_FUNNEL = ((0.01, 0.01, 0.01, 0.02, 0.02, 0.02), 2.0, 3.0, 0.1, 0.63)
#: A run passes if it finished (no divergence, no non-finite command) and each of these holds.
PASS_CRITERIA = {"max_torque_tv": 50.0,          # per joint, sum |d tau| / tau_max over any 1 s
                 "funnel_violations": 0.0,       # samples outside PRESCRIBED_FUNNEL
                 "final_error": 0.05}            # max |e| over the last 0.5 s (rad): no drift
#: A situation is feasible if the reference is reached by the IK on one continuous branch and the nominal
#: torque of the funnel's own transition q_d + e(0) h(t) (h the PPF shape) leaves half of every limit free.
FEASIBILITY = {"ik_residual": 1e-6,              # m, |FK(q_d) - p_d| at every sample
               "reference_jump": 0.01,           # rad per sample (10 rad/s at 1 kHz): no branch switch or wrap
               "demand_ratio": 0.5}              # max |M0 qddot + n0| / tau_max along the transition


def prescribed_funnel_violations(run: ArmRun) -> int:
    """Samples with e outside :data:`PRESCRIBED_FUNNEL` built from the run's e(0) (any law)."""
    rho_inf, settling, kappa, delta, ratio = PRESCRIBED_FUNNEL
    e = run.error
    t = run.t - run.t[0]
    count = 0
    for j in range(6):
        rho0 = max(abs(float(e[0, j])) / ratio, rho_inf[j])
        side = 1.0 if e[0, j] >= 0.0 else -1.0
        rows = np.array([funnel(*ppf(float(tk), rho0, rho_inf[j], settling, kappa), rho_inf[j], delta, side)
                         for tk in t])
        count += int(np.sum((e[:, j] <= -rows[:, 0]) | (e[:, j] >= rows[:, 3])))
    return count


def feasibility(record: RunRecord, run: ArmRun, every: int = 10) -> dict[str, float]:
    """The situation's :data:`FEASIBILITY` figures from the record's reference (every ``every``-th sample for
    the IK residual and the demand) and ``feasible`` (1.0 or 0.0)."""
    plant = record.sections.get(record.spec.role("plant").section, {})
    description = load_arm6_description(str(plant.get("vehicle_file", "")) or None)
    kinematics, nominal = Arm6Kinematics(description), NominalArm6(description)
    _, settling, kappa, _, _ = PRESCRIBED_FUNNEL
    e0 = run.error[0]
    residual, demand = 0.0, 0.0
    for k in range(0, len(run.t), every):
        position, _ = kinematics.tool_pose(run.q_d[k])
        residual = max(residual, float(np.linalg.norm(position - run.ee_desired[k])))
        h, dh, ddh = ppf_shape(float(run.t[k] - run.t[0]), settling, kappa)
        q, qdot, qddot = run.q_d[k] + e0 * h, run.qdot_d[k] + e0 * dh, run.qddot_d[k] + e0 * ddh
        mass, bias = nominal.mass_and_bias(q, qdot)
        demand = max(demand, float(np.max(np.abs(mass @ qddot + bias) / run.torque_limit)))
    step = np.diff(run.q_d, axis=0)
    jump = float(np.max(np.abs((step + np.pi) % (2.0 * np.pi) - np.pi))) if len(step) else 0.0
    figures = {"ik_residual": residual, "reference_jump": jump, "demand_ratio": demand}
    figures["feasible"] = float(all(figures[name] <= bound for name, bound in FEASIBILITY.items()))
    return figures


def campaign_metrics(record: RunRecord, window: tuple[float, float] | None) -> dict[str, float]:
    """:data:`CAMPAIGN_METRICS` of one run: the pass criteria (:data:`PASS_CRITERIA`; the torque figures over
    ``window``, the funnel over the whole run, since it starts at e(0)), the feasibility figures
    (:func:`feasibility`) and ``passed`` (1.0 if every pass criterion holds)."""
    run = run_of(record)
    mask = window_mask(run.t, window)
    m = arm_metrics(run)
    applied, t = run.applied[mask], run.t[mask]
    at_limit = np.any(np.abs(applied) >= run.torque_limit * (1.0 - 1e-12), axis=1)
    late = run.t >= run.t[-1] - 0.5
    figures = {
        "max_torque_tv": float(np.max(worst_torque_variation(t, applied, run.torque_limit))),
        "funnel_violations": float(prescribed_funnel_violations(run)),
        "final_error": float(np.max(np.abs(run.error[late]))),
        "peak_torque_ratio": float(np.max(np.abs(applied) / run.torque_limit)),
        "saturated_share": float(np.mean(at_limit)),
        "ee_error_rms": m.ee_error_rms,
    }
    figures["passed"] = float(m.nan_commands == 0 and all(figures[name] <= bound
                                                          for name, bound in PASS_CRITERIA.items()))
    figures.update(feasibility(record, run))
    return {name: figures[name] for name in CAMPAIGN_METRICS}
