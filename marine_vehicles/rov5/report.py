"""Seed 004 report: the four methods beside Table 1, peak wrench, cost per step and the NDO's error (README.md).

Per tracking-error channel e1,1 .. e1,5 (x, y, z, theta, psi): IAE = int |e| dt, ISE = int e^2 dt and
RMSE = sqrt(ISE / T) over the whole run beside the paper's figures, the RMSE after the start-up
transient, the peak wrench per DOF (whole run and after the transient), the wall time per control step
of each node's core (in-process runs only) beside the paper's "computational time", and the NDO's error
tau_hat_d - tau_d of the NDOB-BFTSMC run (figure ``rov5_ndo_error.png``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from marine_msgs_py import topics as T
from marine_tools import evaluation as ev
from marine_tools.plots import Figure, Panel, write_figures
from marine_tools.record import RunRecord
from marine_vehicles.rov5.evaluation import DOFS, TABLE1, TIME_MS, pose_error
from marine_vehicles.rov5.plant import ROV5Plant, ROV5PlantConfig

__all__ = ["TRANSIENT_S", "ndo_error", "report"]

#: The start-up transient left out of the "after" figures (s).
TRANSIENT_S = 5.0
_LABELS = ("e1,1 x", "e1,2 y", "e1,3 z", "e1,4 theta", "e1,5 psi")


def ndo_error(record: RunRecord) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, tau_hat_d, tau_d): the NDO's estimate and the lumped disturbance of eq. (9b), which the plant's
    parameters give from ``odom`` (N, N m; rows per sample)."""
    plant = ROV5Plant(ROV5PlantConfig.from_parameters(record.sections["plant"]))
    t, (state, estimate) = record.aligned(T.ODOM, T.DISTURBANCE_ESTIMATE)
    truth = np.asarray([plant.lumped_disturbance_at(ti, si) for ti, si in zip(t, state)])
    return t, estimate, truth


def _table(records: Mapping[str, RunRecord]) -> list[str]:
    errors = {m: pose_error(r) for m, r in records.items()}
    metrics = {m: {"IAE": ev.iae(t, e), "ISE": ev.ise(t, e), "RMSE": ev.rmse(t, e)} for m, (t, e) in errors.items()}
    lines = ["Seed 004 Table 1 beside ours (T = " + ", ".join(f"{m} {t[-1] - t[0]:.2f} s"
                                                                 for m, (t, _) in errors.items()) + ")"]
    for metric in ("IAE", "ISE", "RMSE"):
        lines += ["", f"{metric:<12}" + "".join(f"{m[:11] + ' ours':>17}{'paper':>11}{'ratio':>9}" for m in records)]
        for i, label in enumerate(_LABELS):
            row = f"{label:<12}"
            for m in records:
                ours = float(metrics[m][metric][i])
                paper = TABLE1[metric].get(m, (math.nan,) * 5)[i]
                row += f"{ours:17.5g}{paper:11.5g}{(paper / ours if ours > 0 else math.inf):9.3g}"
            lines.append(row)
    lines += ["", f"ratio = paper / ours.  RMSE after the {TRANSIENT_S:g} s start-up (ours only; the whole-run "
              "figures above are dominated by the initial error eta(0) - eta_r(0) = [0 0 -0.5 0.1 -0.1]):"]
    for m, (t, e) in errors.items():
        late = t >= TRANSIENT_S
        if np.count_nonzero(late) < 2:
            lines.append(f"{m:<24} (run shorter than {TRANSIENT_S:g} s)")
            continue
        lines.append(f"{m:<24}" + "".join(f"{float(x):11.5g}" for x in ev.rmse(t[late], e[late])))
    return lines


def _peaks(records: Mapping[str, RunRecord]) -> list[str]:
    lines = ["", f"Peak |wrench| per DOF (N, N m): whole run | after {TRANSIENT_S:g} s",
             f"{'method':<14}" + "".join(f"{d:>12}" for d in DOFS) + " |" + "".join(f"{d:>10}" for d in DOFS)]
    for m, r in records.items():
        t, wrench = r.t(T.WRENCH_COMMAND), r.array(T.WRENCH_COMMAND)
        late = t >= TRANSIENT_S
        peak = np.max(np.abs(wrench), axis=0)
        after = ("".join(f"{x:10.2f}" for x in np.max(np.abs(wrench[late]), axis=0)) if late.any()
                 else f"  (run shorter than {TRANSIENT_S:g} s)")
        lines.append(f"{m:<14}" + "".join(f"{x:12.1f}" for x in peak) + " |" + after)
    return lines


def _costs(records: Mapping[str, RunRecord]) -> list[str]:
    if not any(r.stage_ns for r in records.values()):
        return []
    lines = ["", "Wall time per control step here (median / mean, us) beside the paper's computational time (ms;"
             " the paper does not say per what)",
             f"{'method':<14}{'controller':>20}{'NDO':>18}{'reference':>18}{'plant (RK4)':>18}{'paper ms':>10}"]
    for m, r in records.items():
        cells = []
        for core in ("controller", "observer", "guidance", "plant"):
            v = np.asarray(r.stage_ns.get(core, []), dtype=float)
            cells.append(f"{np.median(v) / 1e3:9.1f} / {np.mean(v) / 1e3:6.1f}" if v.size else f"{'-':>18}")
        lines.append(f"{m:<14}" + "".join(f"{c:>18}" for c in cells) + f"{TIME_MS.get(m, math.nan):10.2f}")
    return lines


def report(records: Mapping[str, RunRecord], *, out: Path) -> str:
    """The tables (module docstring) for ``records`` (paper column -> run); the NDO figure goes under ``out``."""
    lines = _table(records) + _peaks(records) + _costs(records)
    ndob = records.get("NDOB-BFTSMC")
    if ndob is not None and ndob.has(T.DISTURBANCE_ESTIMATE):
        t, estimate, truth = ndo_error(ndob)
        err = estimate - truth
        late = t >= TRANSIENT_S
        span = f"after {TRANSIENT_S:g} s"
        if not late.any():                                   # a run shorter than the transient: all of it
            late, span = t >= 0.0, f"over the whole run (shorter than {TRANSIENT_S:g} s)"
        lines += ["", f"NDO error tau_hat_d - tau_d {span} (N, N m): max |.| "
                  + " ".join(f"{x:.4g}" for x in np.max(np.abs(err[late]), axis=0))
                  + "; RMS " + " ".join(f"{x:.4g}" for x in np.sqrt(np.mean(err[late] ** 2, axis=0)))]
        units = ("N", "N", "N", "N m", "N m")
        figure = Figure("ndo_error", f"{ndob.scenario}: NDO error tau_hat_d - tau_d (seed 004 eq. (17)), {span}",
                        [Panel(f"{d} error ({u})", [(d, t[late], err[late, i])]) for i, (d, u) in
                         enumerate(zip(DOFS, units))])
        for path in write_figures(out, "rov5", [figure]):
            lines.append(f"wrote {path}")
    return "\n".join(lines)

