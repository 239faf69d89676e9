"""Seed 000 report: the three laws side by side in the paper's two cases, the paper's claims beside ours.

The paper lost its numbers (Table 2 and every gain); what survives is its claims (seed 000 section 4) and
the run time of its 10 s simulation.  For each case the records hold (any of the paper columns
``FT-PP-SMC-IS``, ``NFTSMC``, ``AFTSMC``; README.md "Scenarios"):

* joint step (``arm6_step*``): settling time per joint (band 2 % of the step), steady error (mean |e| over
  the last 0.5 s), overshoot, funnel violations, torque total variation per second and saturated time,
  beside the figures of the reconstruction that defined the arm (README.md "Deviations"), and the claims
  faster response, smaller steady error, overshoot held inside the PPF, smooth torque within the limits,
  AFTSMC chatters, each marked held or not held from our numbers;
* end-effector tracking (``arm6_ee_track*``): Cartesian error max / RMS after T = 2 s (the settling time of
  the PPF: the initial joint error puts the tool 49 mm off at t = 0), funnel violations, torque total
  variation, peak torque over the limit, and the claims errors inside the prescribed bounds, smallest
  tracking error, smooth torque; the wall time of the run (in-process records with stage times) beside the
  paper's MATLAB time.

Figures (under ``out``): the joint errors and the applied torques of the three laws per joint in the step
case, the Cartesian error of the three laws in the tracking case.

:func:`feasible_summary` sums up a campaign off the paper's script (README.md, "Off the paper's script"): per
law and case, the share of the feasible situations that passed.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from marine_tools.plots import Figure, Panel, write_figures
from marine_tools.record import RunRecord
from marine_vehicles.arm6.description import ARM6_JOINTS
from marine_vehicles.arm6.evaluation import ArmMetrics, ArmRun, arm_metrics, run_of

__all__ = ["EE_AFTER_S", "PAPER_RUN_TIME_S", "RECONSTRUCTION", "case_of_record", "feasible_summary", "report"]

#: The Cartesian error of the tracking case is taken from T = 2 s on (the PPF's settling time).
EE_AFTER_S = 2.0
#: Seed 000 section 4: wall time of a 10 s simulation with plotting (MATLAB, i7-7700HQ), s.
PAPER_RUN_TIME_S: Mapping[str, float] = {"NFTSMC": 74.923, "AFTSMC": 71.4174, "FT-PP-SMC-IS": 76.5103}
#: The reconstruction's figures of the two cases (README.md "Deviations"), for orientation, not targets.
RECONSTRUCTION: Mapping[str, str] = {
    "settling": "0.59-0.96 s (FT-PP-SMC-IS)",
    "overshoot": "<= 0.07 % (FT-PP-SMC-IS)",
    "steady": "wrist 4.3 mrad (FT-PP-SMC-IS)",
    "tv": "2.1 / 801 / 2653 (FT-PP-SMC-IS / NFTSMC / AFTSMC)",
    "ee": "2.9 / 1.16, 10.3 / 4.55, 4.1 / 1.0 mm (FT-PP-SMC-IS, NFTSMC, AFTSMC)",
}
_ORDER = ("FT-PP-SMC-IS", "NFTSMC", "AFTSMC")


def case_of_record(record: RunRecord) -> str:
    """``step`` or ``tracking``: the trajectory of the record's reference."""
    trajectory = str(record.sections.get("guidance", {}).get("trajectory", "joint_step"))
    return "tracking" if trajectory == "ee_helix" else "step"


def _cells(values: np.ndarray, fmt: str) -> str:
    return " ".join(fmt.format(v) if math.isfinite(v) else "-" for v in values)


def _figure(x: float, fmt: str) -> str:
    """``x`` formatted, or '-' where the run does not have it (a bag has no wall times; a run shorter than
    the tracking window has no end-effector error)."""
    return format(x, fmt) if math.isfinite(x) else "-"


def _violations(m: ArmMetrics) -> str:
    return "-" if m.funnel_violations is None else str(int(np.sum(m.funnel_violations)))


def _held(ok: bool) -> str:
    return "held" if ok else "NOT held"


def _rows(labels: list[str], rows: list[tuple[str, list[str], str]]) -> list[str]:
    """A text table: a name column, one column per law, the reconstruction's figure last."""
    width = max(len(c) for _, cells, _ in rows for c in (*cells, *labels)) + 3
    out = [f"{'':<34}" + "".join(f"{m:>{width}}" for m in labels) + "   reconstruction"]
    out += [f"{name:<34}" + "".join(f"{c:>{width}}" for c in cells) + (f"   {rec}" if rec else "")
            for name, cells, rec in rows]
    return out


def _step_table(runs: Mapping[str, tuple[ArmRun, ArmMetrics]]) -> list[str]:
    labels = [m for m in _ORDER if m in runs]
    rows: list[tuple[str, list[str], str]] = [
        ("settling time, joints 1-6 (s)", [_cells(runs[m][1].settling_time, "{:.2f}") for m in labels],
         RECONSTRUCTION["settling"]),
        ("steady error, joints 1-3 (mrad)", [_cells(1e3 * runs[m][1].steady_error[:3], "{:.3g}") for m in labels], ""),
        ("steady error, joints 4-6 (mrad)", [_cells(1e3 * runs[m][1].steady_error[3:], "{:.3g}") for m in labels],
         RECONSTRUCTION["steady"]),
        ("overshoot, max over joints (%)", [f"{runs[m][1].overshoot.max():.3g}" for m in labels],
         RECONSTRUCTION["overshoot"]),
        ("funnel violations", [_violations(runs[m][1]) for m in labels], "0"),
        ("torque TV per s", [f"{runs[m][1].torque_variation:.4g}" for m in labels], RECONSTRUCTION["tv"]),
        ("saturated time, joints 1-3 (s)", [_cells(runs[m][1].saturated_time[:3], "{:.3f}") for m in labels], ""),
        ("peak |tau| / limit, max", [f"{runs[m][1].peak_torque_ratio.max():.3g}" for m in labels], ""),
    ]
    lines = ["Joint step (every joint 0 -> 0.8 rad; band 2 % of the step; steady error over the last 0.5 s; "
             "TV = total variation of tau / tau_max per s, summed over the joints)", *_rows(labels, rows)]
    if "FT-PP-SMC-IS" in runs:
        ours = runs["FT-PP-SMC-IS"][1]
        lines += ["", "Paper claims (seed 000 section 4), from the numbers above:"]
        for base in (b for b in ("NFTSMC", "AFTSMC") if b in runs):
            other = runs[base][1]
            faster = int(np.sum(ours.settling_time < other.settling_time))
            smaller = int(np.sum(ours.steady_error < other.steady_error))
            lines.append(f"  faster response than {base}: {_held(faster == 6)} ({faster} of 6 joints settle sooner)")
            lines.append(f"  smaller steady error than {base}: {_held(smaller == 6)} ({smaller} of 6 joints)")
        inside = ours.funnel_violations is not None and int(np.sum(ours.funnel_violations)) == 0
        lines.append(f"  overshoot held inside the PPF: {_held(inside)} (overshoot {ours.overshoot.max():.3g} %, "
                     f"{'no' if inside else 'some'} funnel violation)")
        smooth = all(ours.torque_variation < runs[b][1].torque_variation for b in runs if b != "FT-PP-SMC-IS")
        within = bool(np.all(ours.peak_torque_ratio <= 1.0))
        lines.append(f"  smooth torque within the limits: {_held(smooth and within)} (TV {ours.torque_variation:.3g} "
                     f"per s, peak {ours.peak_torque_ratio.max():.3g} of the limit)")
        if "AFTSMC" in runs:
            aft = runs["AFTSMC"][1].torque_variation
            lines.append(f"  AFTSMC chatters: {_held(aft > 10.0 * ours.torque_variation)} (TV {aft:.4g} per s)")
    return lines


def _wall_s(record: RunRecord) -> float:
    return sum(sum(v) for v in record.stage_ns.values()) * 1e-9 if record.stage_ns else math.nan


def _tracking_table(runs: Mapping[str, tuple[ArmRun, ArmMetrics]], records: Mapping[str, RunRecord]) -> list[str]:
    labels = [m for m in _ORDER if m in runs]
    duration = {m: runs[m][0].t[-1] - runs[m][0].t[0] for m in labels}
    rows = [
        ("EE error max / RMS (mm)", [f"{_figure(1e3 * runs[m][1].ee_error_max, '.3g')} / "
                                     f"{_figure(1e3 * runs[m][1].ee_error_rms, '.3g')}" for m in labels],
         RECONSTRUCTION["ee"]),
        ("funnel violations", [_violations(runs[m][1]) for m in labels], "0"),
        ("torque TV per s (of it joint 6)", [f"{runs[m][1].torque_variation:.4g} "
                                             f"({runs[m][1].torque_variation_per_joint[5]:.3g})" for m in labels], ""),
        ("peak |tau| / limit, max", [f"{runs[m][1].peak_torque_ratio.max():.3g}" for m in labels], ""),
        ("wall time of the run here (s)", [_figure(_wall_s(records[m]), ".3g") for m in labels], ""),
        ("paper: 10 s in MATLAB (s)", [f"{PAPER_RUN_TIME_S[m]:.5g}" for m in labels], ""),
    ]
    lines = ["", f"End-effector tracking (helix; Cartesian error after t = {EE_AFTER_S:g} s; run length "
             + ", ".join(f"{m} {duration[m]:.2f} s" for m in labels) + ")", *_rows(labels, rows)]
    if "FT-PP-SMC-IS" in runs:
        ours = runs["FT-PP-SMC-IS"][1]
        others = [runs[b][1] for b in labels if b != "FT-PP-SMC-IS"]
        inside = ours.funnel_violations is not None and int(np.sum(ours.funnel_violations)) == 0
        rms = [ours.ee_error_rms, *(o.ee_error_rms for o in others)]
        smallest = (_held(all(ours.ee_error_rms < o.ee_error_rms for o in others)) if all(map(math.isfinite, rms))
                    else f"not measured (a run shorter than {EE_AFTER_S:g} s)")
        lines += ["", "Paper claims (seed 000 section 4), from the numbers above:",
                  f"  tracking errors strictly inside the prescribed bounds: {_held(inside)}",
                  f"  smallest tracking error: {smallest} (EE RMS {_figure(1e3 * ours.ee_error_rms, '.3g')} mm)",
                  f"  smooth torque: {_held(all(ours.torque_variation < o.torque_variation for o in others))} "
                  f"(TV {ours.torque_variation:.3g} per s)"]
    return lines


def _figures(step: Mapping[str, ArmRun], tracking: Mapping[str, ArmRun]) -> list[Figure]:
    figures = []
    if step:
        figures.append(Figure("step_errors", "Joint step: e = q - q_d of the three laws",
                              [Panel(f"{joint} e (rad)", [(m, run.t, run.error[:, j]) for m, run in step.items()])
                               for j, joint in enumerate(ARM6_JOINTS)]))
        figures.append(Figure("step_torques", "Joint step: applied torques of the three laws (limits dotted)",
                              [Panel(f"{joint} tau (N m)", [(m, run.t, run.applied[:, j]) for m, run in step.items()],
                                     limits=(float(next(iter(step.values())).torque_limit[j]),
                                             -float(next(iter(step.values())).torque_limit[j])))
                               for j, joint in enumerate(ARM6_JOINTS)]))
    if tracking:
        curves = [(m, run.t, 1e3 * np.linalg.norm(run.ee - run.ee_desired, axis=1)) for m, run in tracking.items()]
        figures.append(Figure("tracking_ee_error", "End-effector tracking: Cartesian error of the three laws",
                              [Panel("|p - p_d| (mm)", curves)]))
    return figures


def report(records: Mapping[str, RunRecord], *, out: Path) -> str:
    """The tables (module docstring) of ``records`` (paper column -> run; each is placed in its case by its
    reference's trajectory and named by its method); the figures go under ``out``."""
    by_case: dict[str, dict[str, tuple[ArmRun, ArmMetrics]]] = {"step": {}, "tracking": {}}
    by_label: dict[str, dict[str, RunRecord]] = {"step": {}, "tracking": {}}
    for record in records.values():
        case = case_of_record(record)
        label = record.spec.method_label(record.method)
        run = run_of(record)
        by_case[case][label] = (run, arm_metrics(run, ee_after=EE_AFTER_S if case == "tracking" else 0.0))
        by_label[case][label] = record
    lines: list[str] = []
    if by_case["step"]:
        lines += _step_table(by_case["step"])
    if by_case["tracking"]:
        lines += _tracking_table(by_case["tracking"], by_label["tracking"])
    figures = _figures({m: by_case["step"][m][0] for m in _ORDER if m in by_case["step"]},
                       {m: by_case["tracking"][m][0] for m in _ORDER if m in by_case["tracking"]})
    for path in write_figures(Path(out), "arm6", figures):
        lines.append(f"wrote {path}")
    return "\n".join(lines)


def feasible_summary(rows: Sequence[Mapping[str, Any]], methods: Sequence[str]) -> str:
    """Per law (``methods``, in order) and case (``case`` of the rows, then all): the runs, the feasible ones
    (metric ``feasible``), how many of those passed (metric ``passed``; an error row has neither and counts as
    infeasible and failed) and their share, and how many infeasible runs passed."""
    cases = sorted({str(row.get("case", "")) for row in rows})
    lines = [f"{'method':<12} {'case':<12} {'runs':>5} {'feasible':>9} {'passed':>7} {'share':>8} "
             f"{'infeasible passed':>18}"]
    for method in methods:
        own = [row for row in rows if row["method"] == method]
        for case in [*cases, "all"]:
            sel = [row for row in own if case == "all" or str(row.get("case", "")) == case]
            feasible = [row for row in sel if row.get("feasible") == 1.0]
            passed = sum(row.get("passed") == 1.0 for row in feasible)
            other = sum(row.get("passed") == 1.0 for row in sel if row.get("feasible") != 1.0)
            share = f"{100.0 * passed / len(feasible):.1f} %" if feasible else "-"
            lines.append(f"{method:<12} {case:<12} {len(sel):>5} {len(feasible):>9} {passed:>7} {share:>8} "
                         f"{other:>18}")
    return "\n".join(lines)
