"""Evaluation of the seed 004 runs: e1 = eta - eta_r beside Table 1, wrench figures, campaign metrics (README.md).

The error channels are e1,1 .. e1,5 = x, y, z, theta, psi of e1 = eta - eta_r (angles wrapped) on the
samples both ``odom`` and ``reference`` hold, the whole run t_0 .. t_N (seed 004 integrates its errors
over the whole run, Table 1).  The wrench figures read ``wrench/command``; the NDO's error reads
``disturbance/estimate`` against the lumped disturbance tau_d of eq. (9b), which the plant's parameters
give from ``odom`` (:func:`~marine_vehicles.rov5.plant.lumped_disturbance`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from marine_msgs_py import topics as T
from marine_tools import evaluation as ev
from marine_tools.evaluate import VehicleEvaluation
from marine_tools.plots import Figure, Panel
from marine_tools.record import RunRecord

__all__ = ["CAMPAIGN_METRICS", "CHANNELS", "PASS_CRITERIA", "TABLE1", "TIME_MS", "campaign_metrics", "evaluate",
           "pose_error"]

CHANNELS: tuple[str, ...] = ("x", "y", "z", "theta", "psi")
DOFS = ("X", "Y", "Z", "M", "N")
_UNITS = ("m", "m", "m", "rad", "rad")
_WRENCH_UNITS = ("N", "N", "N", "N m", "N m")

#: Seed 004 Table 1: metric -> method -> (e1,1 .. e1,5) = (x, y, z, theta, psi).
TABLE1: Mapping[str, Mapping[str, tuple[float, ...]]] = {
    "IAE": {
        "SMC": (6.17896, 0.08343, 61.87908, 0.24909, 0.46998),
        "BFTSMC": (1.81943, 0.42633, 15.16351, 3.76569, 3.98120),
        "AFSMC": (47.15735, 19.68233, 121.03432, 15.34152, 11.85191),
        "NDOB-BFTSMC": (0.54927, 0.10454, 7.2905, 0.68086, 0.71812),
    },
    "ISE": {
        "SMC": (0.35888, 0.00003, 16.81229, 0.00140, 0.00338),
        "BFTSMC": (0.02260, 0.00035, 5.27161, 0.17486, 0.19674),
        "AFSMC": (4.52796, 0.81758, 31.73684, 0.76993, 0.57654),
        "NDOB-BFTSMC": (0.00641, 0.00003, 2.59959, 0.04092, 0.04398),
    },
    "RMSE": {
        "SMC": (0.02389, 0.00022, 0.16349, 0.00149, 0.00232),
        "BFTSMC": (0.00599, 0.00075, 0.09155, 0.01667, 0.01769),
        "AFSMC": (0.08484, 0.03605, 0.22462, 0.03499, 0.03028),
        "NDOB-BFTSMC": (0.00319, 0.00022, 0.06429, 0.00807, 0.00836),
    },
}

#: Seed 004 "computational time" (ms, the paper's machine; the paper does not say per what).
TIME_MS: Mapping[str, float] = {"SMC": 45.74, "BFTSMC": 43.15, "AFSMC": 129.37, "NDOB-BFTSMC": 48.29}


def pose_error(record: RunRecord) -> tuple[np.ndarray, np.ndarray]:
    """(t, e1) on the stamps of both ``odom`` and ``reference``: e1 = eta - eta_r, angles wrapped, (n, 5)."""
    t, (state, reference) = record.aligned(T.ODOM, T.REFERENCE)
    e = state[:, 0:5] - reference[:, 0, :]
    e[:, 3:] = ev.wrap_angle(e[:, 3:])
    return t, e


def evaluate(record: RunRecord, *, window: tuple[float, float] | None = None) -> VehicleEvaluation:
    """e1 channels beside Table 1; peak, total variation, energy and effort of the demanded wrench."""
    t, e = pose_error(record)
    errors = {ch: e[:, i] for i, ch in enumerate(CHANNELS)}
    label = record.spec.method_label(record.method)
    paper = {(metric, ch): TABLE1[metric][label][i]
             for metric in ("IAE", "ISE", "RMSE") for i, ch in enumerate(CHANNELS)}
    act: dict[str, float] = {}
    figures = []
    if record.has(T.WRENCH_COMMAND):
        tw, (wrench, state) = record.aligned(T.WRENCH_COMMAND, T.ODOM)
        peaks = np.max(np.abs(wrench), axis=0)
        tv = ev.total_variation_rate(tw, wrench)
        for i, dof in enumerate(DOFS):
            act[f"wrench_peak_{dof}"] = float(peaks[i])
            act[f"wrench_tv_{dof}"] = float(tv[i])
        act["wrench_energy_J"] = ev.wrench_energy(tw, wrench, state[:, 5:10])
        act["wrench_effort"] = float(np.sum(ev.wrench_effort(tw, wrench)))
        figures.append(Figure("wrench", f"{record.scenario}: wrench command (FRD; no paper value)",
                              [Panel(f"{d} ({u})", [(d, tw, wrench[:, i])]) for i, (d, u) in
                               enumerate(zip(DOFS, _WRENCH_UNITS))]))
    if record.has(T.DISTURBANCE_ESTIMATE) and record.has(T.DISTURBANCE_TRUTH):
        td, (estimate, truth) = record.aligned(T.DISTURBANCE_ESTIMATE, T.DISTURBANCE_TRUTH)
        figures.append(Figure("disturbance", f"{record.scenario}: NDO estimate and external disturbance tau_ex",
                              [Panel(f"{d} ({u})", [("tau_ex", td, truth[:, i]), ("estimate", td, estimate[:, i])])
                               for i, (d, u) in enumerate(zip(DOFS, _WRENCH_UNITS))]))
    return VehicleEvaluation(t=t, errors=errors, window=window, paper=paper,
                             paper_label=f"seed 004 Table 1, {label}", actuators=act, figures=figures,
                             units=dict(zip(CHANNELS, _UNITS)))


#: Metrics of one campaign run: RMSE and IAE of e1 = eta - eta_r over the window (m, rad),
#: ``rmse_position`` = |(rmse_x, rmse_y, rmse_z)|, ``rmse_attitude`` = |(rmse_theta, rmse_psi)|, and over
#: the whole run the peaks of the demanded wrench: ``peak_force`` max |X|, |Y|, |Z| (N), ``peak_moment``
#: max |M|, |N| (N m).  Off the paper's script (README.md, "Off the paper's script"), over the window:
#: ``late_position_error`` max |p - p_r| (m), ``late_attitude_error`` max |e_theta|, |e_psi| (rad),
#: ``late_force_share`` max |tau_i| / rated_i of the demanded wrench (the rated wrench of
#: :data:`marine_vehicles.rov5.situation.RATED_WRENCH`), ``passed`` (1.0: the pass criteria of
#: :data:`PASS_CRITERIA` all hold) and ``feasible`` (1.0: the situation is,
#: :func:`marine_vehicles.rov5.situation.run_feasible`, from the run's parameters only).
CAMPAIGN_METRICS = (*(f"rmse_{c}" for c in CHANNELS), *(f"iae_{c}" for c in CHANNELS),
                    "rmse_position", "rmse_attitude", "peak_force", "peak_moment",
                    "late_position_error", "late_attitude_error", "late_force_share", "passed", "feasible")

#: The pass criteria off the paper's script, over the late window: metric -> its upper bound (README.md).
PASS_CRITERIA: Mapping[str, float] = {
    "late_position_error": 0.05,       # m
    "late_attitude_error": 0.0175,     # rad (1 deg)
    "late_force_share": 1.0,           # the demanded wrench within the rated wrench on every axis
}


def campaign_metrics(record: RunRecord, window: tuple[float, float] | None) -> dict[str, float]:
    """:data:`CAMPAIGN_METRICS` of one run."""
    from marine_vehicles.rov5.situation import RATED_WRENCH, run_feasible

    t, e = pose_error(record)
    mask = ev.window_mask(t, window)
    rmse = ev.rmse(t[mask], e[mask])
    iae = ev.iae(t[mask], e[mask])
    out = {f"rmse_{c}": float(v) for c, v in zip(CHANNELS, rmse)}
    out.update({f"iae_{c}": float(v) for c, v in zip(CHANNELS, iae)})
    out["rmse_position"] = float(np.linalg.norm(rmse[:3]))
    out["rmse_attitude"] = float(np.linalg.norm(rmse[3:]))
    wrench = record.array(T.WRENCH_COMMAND)
    out["peak_force"] = float(np.abs(wrench[:, :3]).max())
    out["peak_moment"] = float(np.abs(wrench[:, 3:]).max())
    out["late_position_error"] = float(np.linalg.norm(e[mask, :3], axis=1).max())
    out["late_attitude_error"] = float(np.abs(e[mask, 3:]).max())
    tw = record.t(T.WRENCH_COMMAND)
    late = ev.window_mask(tw, window)
    out["late_force_share"] = float((np.abs(wrench[late]) / np.asarray(RATED_WRENCH)).max())
    out["passed"] = float(all(out[name] <= bound for name, bound in PASS_CRITERIA.items()))
    out["feasible"] = float(run_feasible(record))
    return out
