"""Evaluation of the seed 002 runs: the Serret-Frenet errors beside Tables 6 and 8, fin and thrust figures,
the actuator limits, campaign metrics (README.md, "Evaluation").

The error channels are x_e, y_e, z_e of seed 002 eq. (13), computed from ``odom`` and ``reference`` by the
one home of the formula (:func:`marine_msgs_py.serret_frenet.tracking_errors`, through
:func:`marine_tools.evaluation.serret_frenet_errors`), which the guidance also closes its loop on: the
position and velocity of ``reference`` are carried exactly (an ENU/NED swap) and x_e, y_e, z_e do not
depend on the reference acceleration, so they are the guidance's own errors bit for bit.

Every figure is over the control steps t_0 .. t_N-1: the final stamp t_N, at which the plant publishes
its last state and nothing acts any more, is left out (as seed 002's figures and the campaign metrics
have always been; README.md, deviations).  The steady-state windows are the paper's: Case 1 (Table 6)
40-150 s, Case 2 (Table 8) 50-300 s.  Fins and thrust are what the plant applied at t_k
(``actuators/applied``: the fins at t_k, the thrust held over the last period).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from marine_msgs_py import topics as T
from marine_tools import evaluation as ev
from marine_tools.evaluate import VehicleEvaluation
from marine_tools.plots import Figure, Panel
from marine_tools.record import RecordError, RunRecord
from marine_vehicles.xauv.description import XAUVDescription, load_xauv_description
from marine_vehicles.xauv.situation import run_feasible
from marine_vehicles.xauv.vehicle import CAMPAIGN_METRICS, case_of

__all__ = [
    "CAMPAIGN_METRICS", "CASE_WINDOWS", "CHANNELS", "TABLE6", "TABLE8", "TABLE8_METHODS", "actuators",
    "campaign_metrics", "control_steps", "evaluate", "open_loop_errors", "steady_state_mae", "tracking_errors",
]

CHANNELS: tuple[str, ...] = ("x_e", "y_e", "z_e")

#: Steady-state windows (s) of seed 002's tables: Table 6 (Case 1) and Table 8 (Case 2).
CASE_WINDOWS: Mapping[str, tuple[float, float]] = {
    "1.1": (40.0, 150.0), "1.2": (40.0, 150.0), "1.3": (40.0, 150.0), "1.4": (40.0, 150.0),
    "2": (50.0, 300.0),
}

#: Seed 002 Table 6 (Case 1, 40-150 s): case -> (metric, channel) -> value.
TABLE6: Mapping[str, Mapping[tuple[str, str], float]] = {
    "1.1": {("MAE", "x_e"): 0.0018, ("VAR", "x_e"): 3.7462e-6, ("MAE", "y_e"): 0.0212, ("VAR", "y_e"): 1e-4,
            ("MAE", "z_e"): 0.0085, ("VAR", "z_e"): 3.1243e-5},
    "1.2": {("MAE", "x_e"): 0.0025, ("VAR", "x_e"): 7.6557e-6, ("MAE", "y_e"): 0.0492, ("VAR", "y_e"): 3e-4,
            ("MAE", "z_e"): 0.0195, ("VAR", "z_e"): 8.5429e-5},
    "1.3": {("MAE", "x_e"): 0.0012, ("VAR", "x_e"): 1.9200e-6, ("MAE", "y_e"): 0.0061, ("VAR", "y_e"): 3.9061e-5,
            ("MAE", "z_e"): 0.0070, ("VAR", "z_e"): 1.9558e-5},
    "1.4": {("MAE", "x_e"): 0.2502, ("VAR", "x_e"): 6.2452e-5, ("MAE", "y_e"): 0.0086, ("VAR", "y_e"): 7.6014e-5,
            ("MAE", "z_e"): 0.0064, ("VAR", "z_e"): 1.5026e-5},
}

#: Seed 002 Case 2 methods, the columns of Table 8 in its order.
TABLE8_METHODS: tuple[str, ...] = ("proposed", "LOS+ISMC", "LOS+FPID", "LOS+backstepping")

#: Seed 002 Table 8 (Case 2, 50-300 s): method -> (metric, channel) -> value.
TABLE8: Mapping[str, Mapping[tuple[str, str], float]] = {
    "proposed": {("MAE", "x_e"): 0.0017, ("VAR", "x_e"): 7.1582e-6, ("MAE", "y_e"): 0.0034,
                 ("VAR", "y_e"): 1.0279e-5, ("MAE", "z_e"): 0.0014, ("VAR", "z_e"): 7.9887e-7},
    "LOS+ISMC": {("MAE", "x_e"): 0.0021, ("VAR", "x_e"): 3.9549e-5, ("MAE", "y_e"): 0.0035,
                 ("VAR", "y_e"): 3.1699e-5, ("MAE", "z_e"): 0.0031, ("VAR", "z_e"): 1.3651e-5},
    "LOS+FPID": {("MAE", "x_e"): 0.2725, ("VAR", "x_e"): 0.0010, ("MAE", "y_e"): 0.1655,
                 ("VAR", "y_e"): 0.0168, ("MAE", "z_e"): 0.0379, ("VAR", "z_e"): 0.0014},
    "LOS+backstepping": {("MAE", "x_e"): 0.0020, ("VAR", "x_e"): 2.6512e-5, ("MAE", "y_e"): 0.0254,
                         ("VAR", "y_e"): 0.0009, ("MAE", "z_e"): 0.0316, ("VAR", "z_e"): 0.0014},
}


def control_steps(record: RunRecord) -> RunRecord:
    """The record without the final stamp t_N (nor the estimates published ahead for t_N+1): t_0 .. t_N-1."""
    return record.until(record.final_ns)


def tracking_errors(record: RunRecord) -> tuple[np.ndarray, np.ndarray]:
    """(t, e) on the control steps both ``odom`` and ``reference`` hold: e = (x_e, y_e, z_e) of eq. (13), (n, 3).

    A bag without ``reference`` but with a ``guidance/path`` (another stack's run, its nav_msgs/Path mapped
    there with ``--topic-map``) is measured against the last path it holds, geometrically: the reference is
    the nearest point of the polyline and its tangent (:func:`marine_tools.evaluation.reference_from_path`)."""
    steps = control_steps(record)
    if not record.has(T.REFERENCE) and record.has(T.GUIDANCE_PATH):
        t, state = steps.t(T.ODOM), steps.array(T.ODOM)
        _, waypoints = record.values(T.GUIDANCE_PATH)[-1]
        try:
            position, tangent = ev.reference_from_path(np.asarray(waypoints, dtype=float), state[:, 0:3])
        except ev.EvaluationError as exc:
            msg = f"{T.GUIDANCE_PATH}: {exc}"
            raise RecordError(msg) from None
    else:
        t, (state, reference) = steps.aligned(T.ODOM, T.REFERENCE)
        position, tangent = reference[:, 0, 0:3], reference[:, 1, 0:3]
    full = ev.serret_frenet_errors(state, position, tangent)
    return t, np.column_stack([full[ch] for ch in CHANNELS])


def open_loop_errors(record: RunRecord) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """(t, channels) of a run without guidance (the stand-in's constant command, fins neutral): the depth and
    heading changes since t_0 (m, rad; neutral fins hold both without a disturbance) and the surge speed
    against the drag balance of the applied thrust, u - sqrt(X_T / -X_u|u|) (m/s; README.md, "Parameters")."""
    tu, (state, applied) = control_steps(record).aligned(T.ODOM, T.ACTUATORS_APPLIED)
    x_uu = _description(record).hydro["X_uabsu"]
    balance = np.sqrt(np.maximum(applied[:, 8], 0.0) / -x_uu)
    return tu, {"depth_change": state[:, 2] - state[0, 2], "heading_change": ev.wrap_angle(state[:, 4] - state[0, 4]),
                "surge_vs_drag_balance": state[:, 5] - balance}


def steady_state_mae(record: RunRecord, start: float, end: float) -> tuple[float, float, float]:
    """MAE of (x_e, y_e, z_e) over start <= t <= end (seed 002's steady-state window), m."""
    t, e = tracking_errors(record)
    mae = ev.mae(t, e, (start, end))
    return (float(mae[0]), float(mae[1]), float(mae[2]))


def actuators(record: RunRecord) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(t, fins (n, 4) rad, fin rates (n, 4) rad/s (NaN where not recorded), thrust (n,) N) of
    ``actuators/applied`` on the control steps."""
    steps = control_steps(record)
    applied = steps.array(T.ACTUATORS_APPLIED)
    return steps.t(T.ACTUATORS_APPLIED), applied[:, 0:4], applied[:, 4:8], applied[:, 8]


def _description(record: RunRecord) -> XAUVDescription:
    return load_xauv_description(record.sections.get("plant", {}).get("vehicle_file") or None)


def trajectory_figure(record: RunRecord) -> Figure:
    """The vehicle's track (north over east) and depth over time, beside the reference where the run has one."""
    steps = control_steps(record)
    t, state = steps.t(T.ODOM), steps.array(T.ODOM)
    track = [("vehicle", state[:, 1], state[:, 0])]
    depth = [("vehicle", t, state[:, 2])]
    if record.has(T.REFERENCE):
        tr, (reference,) = steps.aligned(T.REFERENCE)
        track.append(("reference", reference[:, 0, 1], reference[:, 0, 0]))
        depth.append(("reference", tr, reference[:, 0, 2]))
    return Figure("trajectory", f"{record.scenario}: trajectory and reference (NED)", [
        Panel("north x (m)", track, xlabel="east y (m)"), Panel("depth z (m)", depth)])


def evaluate(record: RunRecord, *, window: tuple[float, float] | None = None) -> VehicleEvaluation:
    """x_e, y_e, z_e beside Table 6 / Table 8 over the case's window; fin and thrust figures with the limits
    check; figures of the actuators and of the FTEDO estimate against the disturbance."""
    case = case_of(record.scenario) or ""
    win = window if window is not None else CASE_WINDOWS.get(case)
    label = record.spec.method_label(record.method)
    if record.has(T.REFERENCE) or record.has(T.GUIDANCE_PATH) or record.method != "standin":   # guided
        t, e = tracking_errors(record)
        errors = {ch: e[:, i] for i, ch in enumerate(CHANNELS)}
        units = dict.fromkeys(CHANNELS, "m")
    else:   # no guidance (the open-loop stand-in): what a constant command must do
        t, errors = open_loop_errors(record)
        units = {"depth_change": "m", "heading_change": "rad", "surge_vs_drag_balance": "m/s"}
        label = "open loop"
    if case == "2" and label in TABLE8:
        paper, paper_label = dict(TABLE8[label]), f"seed 002 Table 8, {label}"
    elif case in TABLE6:
        paper, paper_label = dict(TABLE6[case]), f"seed 002 Table 6, Case {case}"
    else:
        paper, paper_label = {}, f"no paper table for this run ({label})"
    if window is None and win is not None and t.size and t[-1] < win[0]:   # a short run (a golden bag)
        paper_label = (f"{paper_label}: its window {win[0]:g}-{win[1]:g} s is after this run's end "
                       f"({t[-1]:g} s), so the whole run, and no paper figure")
        win, paper = None, {}
    act: dict[str, float] = {}
    limits = None
    figures = [trajectory_figure(record)]
    if record.has(T.ACTUATORS_APPLIED):
        ta, fins, rates, thrust = actuators(record)
        desc = _description(record)
        act["fin_peak_deg"] = math.degrees(float(np.max(np.abs(fins))))
        act["fin_tv_deg_s"] = math.degrees(float(np.max(ev.total_variation_rate(ta, fins))))
        act["fin_energy_rad2s"] = ev.fin_energy(ta, fins)
        act["thrust_peak_N"] = float(np.max(np.abs(thrust)))
        act["thrust_tv_N_s"] = float(ev.total_variation_rate(ta, thrust))
        tu, (surge,) = control_steps(record).aligned(T.ODOM)
        if np.array_equal(tu, ta):
            act["propulsion_energy_J"] = ev.propulsion_energy(ta, thrust, surge[:, 5])
        limits = ev.actuator_limits_check(
            ta, fins, thrust, fin_angle_limit=desc.fins.max_angle, fin_rate_limit=desc.fins.max_rate,
            thrust_limit=desc.max_thrust, fin_rates=None if np.isnan(rates).any() else rates)
        angle = math.degrees(desc.fins.max_angle)
        figures.append(Figure("actuators", f"{record.scenario}: applied actuators, limits dotted (no paper value)", [
            Panel("fin angle (deg)", [(n, ta, np.degrees(fins[:, i])) for i, n in enumerate(desc.fins.names)],
                  limits=(angle, -angle)),
            Panel("thrust X_T (N)", [("applied", ta, thrust)], limits=(desc.max_thrust, -desc.max_thrust))]))
    if record.has(T.DISTURBANCE_ESTIMATE) and record.has(T.DISTURBANCE_TRUTH):
        td, (estimate, truth) = control_steps(record).aligned(T.DISTURBANCE_ESTIMATE, T.DISTURBANCE_TRUTH)
        figures.append(Figure("disturbance", f"{record.scenario}: FTEDO estimate and the disturbance (forces)", [
            Panel(f"{name} ({unit})", [("truth", td, truth[:, i]), ("estimate", td, estimate[:, i])])
            for i, name, unit in ((0, "F_u", "N"), (3, "M_q", "N m"), (4, "M_r", "N m"))]))
    return VehicleEvaluation(t=t, errors=errors, window=win, paper=paper, paper_label=paper_label, actuators=act,
                             limits=limits, figures=figures, case=case, units=units)


def campaign_metrics(record: RunRecord, window: tuple[float, float] | None) -> dict[str, float]:
    """:data:`CAMPAIGN_METRICS` of one run: MAE of x_e, y_e, z_e over ``window`` (m; ``mae_sum`` their sum,
    ``max_position_error`` the largest |(x_e, y_e, z_e)| = |p - p_d| in it), the last |p - p_d| (at t_N-1),
    and over the whole run fin energy int delta^T delta dt (rad^2 s), peak |X_T| (N) and peak |delta| (deg)
    of the applied actuators; ``feasible`` 1.0 if the run's path and current are within the vehicle's limits
    (:func:`marine_vehicles.xauv.situation.run_feasible`), else 0.0."""
    t, e = tracking_errors(record)
    mask = ev.window_mask(t, window)
    mae = ev.mae(t[mask], e[mask])
    distance = np.linalg.norm(e, axis=1)
    ta, fins, _, thrust = actuators(record)
    return {
        "mae_x": float(mae[0]), "mae_y": float(mae[1]), "mae_z": float(mae[2]), "mae_sum": float(mae.sum()),
        "max_position_error": float(distance[mask].max()), "final_position_error": float(distance[-1]),
        "fin_energy": ev.fin_energy(ta, fins), "peak_thrust": float(np.abs(thrust).max()),
        "max_fin": math.degrees(float(np.abs(fins).max())),
        "feasible": 1.0 if run_feasible(record) else 0.0,
    }
