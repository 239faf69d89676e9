"""Seed 004 report: the four methods beside seed 004 Table 1 (SPEC 9), effort, cost per step, NDO plot.

Runs (or reads, ``--from-dir``) the scenarios ``rov5_smc``, ``rov5_bftsmc``, ``rov5_afsmc`` and
``rov5_ndob`` in process and prints, per tracking-error channel e1,1..e1,5 (x, y, z, theta, psi),
IAE = int |e| dt, ISE = int e^2 dt and RMSE = sqrt(ISE / T) beside the paper's figures, the peak
wrench per DOF (whole run and after the start-up transient), and the wall time per step of each
core measured here beside the paper's "computational time".  Writes a PNG of the NDO estimation
error tau_hat_d - tau_d (matplotlib, Agg backend).

Console script: ``marine-rov5-report``.  The figures here are computed from the in-process samples;
the bag-based evaluation of SPEC 6 will read the same channels from a recorded run.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from marine_tools import evaluation
from marine_tools.paper_tables import SEED004_TABLE1, SEED004_TIME_MS
from marine_tools.rov5_loop import LoopResult, load_result, load_scenario, run_loop, save_result

__all__ = ["METHOD_SCENARIOS", "PAPER_TABLE1", "error_metrics", "format_report", "main", "plot_ndo_error"]

#: Column order of seed 004 Table 1 -> scenario name.
METHOD_SCENARIOS: dict[str, str] = {
    "SMC": "rov5_smc",
    "BFTSMC": "rov5_bftsmc",
    "AFSMC": "rov5_afsmc",
    "NDOB-BFTSMC": "rov5_ndob",
}
CHANNELS = ("e1,1 x", "e1,2 y", "e1,3 z", "e1,4 theta", "e1,5 psi")
DOFS = ("X", "Y", "Z", "M", "N")

#: Seed 004 Table 1 (SPEC 9): metric -> method -> (e1,1 .. e1,5); computation time in ms (data in paper_tables).
PAPER_TABLE1: Mapping[str, Mapping[str, tuple[float, ...]]] = SEED004_TABLE1
PAPER_TIME_MS: Mapping[str, float] = SEED004_TIME_MS
TRANSIENT_S = 5.0


def error_metrics(t: np.ndarray, e: np.ndarray) -> dict[str, np.ndarray]:
    """IAE, ISE and RMSE per column of ``e`` (the definitions of ``marine_tools.evaluation``)."""
    return {"IAE": evaluation.iae(t, e), "ISE": evaluation.ise(t, e), "RMSE": evaluation.rmse(t, e)}


def _run_one(args: tuple[str, float | None, float, float]) -> LoopResult:
    """One run; ``saturation`` > 0 clips plant and controller, ``kappa_scale`` != 1 scales kappa_eta."""
    name, duration, saturation, kappa_scale = args
    scenario = load_scenario(name)
    overrides: dict[str, dict[str, Any]] = {}
    tag = name
    if saturation > 0.0:
        for node in ("plant", "controller"):
            overrides.setdefault(node, {})["max_wrench"] = [saturation] * 5
        tag += f"_sat{saturation:g}"
    if kappa_scale != 1.0:
        kappa = scenario.parameters("controller").get("bftsmc.kappa_eta", [2.0, 2.0, 2.0, 1.1, 1.1])
        overrides.setdefault("controller", {})["bftsmc.kappa_eta"] = [kappa_scale * k for k in kappa]
        tag += f"_kappa{kappa_scale:g}"
    return run_loop(scenario.with_overrides(overrides, name=tag), duration=duration)


def _fmt(x: float) -> str:
    return f"{x:11.5g}"


def format_report(results: Mapping[str, LoopResult], *, extra: Mapping[str, LoopResult] | None = None) -> str:
    """The comparison tables as text (ours beside seed 004 Table 1, effort, cost per step)."""
    lines: list[str] = []
    metrics = {m: error_metrics(r.t, r.error) for m, r in results.items()}
    span = {m: float(r.t[-1] - r.t[0]) for m, r in results.items()}
    lines.append("Seed 004 Table 1 beside ours (in-process run, T = "
                 + ", ".join(f"{m} {span[m]:.2f} s" for m in results) + ")")
    for metric in ("IAE", "ISE", "RMSE"):
        lines.append("")
        lines.append(f"{metric:<12}" + "".join(f"{m[:11] + ' ours':>17}{'paper':>11}{'ratio':>9}" for m in results))
        for i, ch in enumerate(CHANNELS):
            row = f"{ch:<12}"
            for m in results:
                ours = float(metrics[m][metric][i])
                paper = PAPER_TABLE1[metric].get(m, (math.nan,) * 5)[i]
                ratio = paper / ours if ours > 0 else math.inf
                row += f"{ours:17.5g}{paper:11.5g}{ratio:9.3g}"
            lines.append(row)
    lines.append("")
    lines.append(f"ratio = paper / ours.  RMSE after the {TRANSIENT_S:g} s start-up (ours only; the whole-run"
                 " figures above are dominated by the initial error eta(0) - eta_r(0) = [0 0 -0.5 0.1 -0.1]):")
    for m, r in results.items():
        late = r.t >= TRANSIENT_S
        if np.count_nonzero(late) < 2:
            lines.append(f"{m:<24} (run shorter than {TRANSIENT_S:g} s)")
            continue
        rm = error_metrics(r.t[late], r.error[late])["RMSE"]
        lines.append(f"{m:<24}" + "".join(_fmt(float(x)) for x in rm))
    lines.append("")
    lines.append("Peak |wrench| per DOF (N, N m): whole run | after "
                 f"{TRANSIENT_S:g} s")
    lines.append(f"{'method':<14}" + "".join(f"{d:>12}" for d in DOFS) + " |" + "".join(f"{d:>10}" for d in DOFS))
    for m, r in {**results, **(extra or {})}.items():
        late = r.t >= TRANSIENT_S
        peak = np.max(np.abs(r.wrench), axis=0)
        peak_late = np.max(np.abs(r.wrench[late]), axis=0) if late.any() else np.zeros(5)
        lines.append(f"{m:<14}" + "".join(f"{x:12.1f}" for x in peak) + " |" + "".join(f"{x:10.2f}" for x in peak_late))
    if extra:
        lines.append("")
        lines.append("Variants of NDOB-BFTSMC (sat: plant and controller clip |tau_i|; kappa: kappa_eta scaled),"
                     " beside the paper's NDOB-BFTSMC column")
        paper_ndob = {metric: PAPER_TABLE1[metric]["NDOB-BFTSMC"] for metric in ("IAE", "RMSE")}
        for metric in ("IAE", "RMSE"):
            lines.append(f"{metric + ' paper':<24}" + "".join(_fmt(x) for x in paper_ndob[metric]))
            for m, r in extra.items():
                rm = error_metrics(r.t, r.error)[metric]
                lines.append(f"{metric + ' ' + m:<24}" + "".join(_fmt(float(x)) for x in rm))
    lines.append("")
    lines.append("Wall time per control step here (median / mean, us) beside the paper's computational time (ms;"
                 " the paper does not say per what)")
    lines.append(f"{'method':<14}{'controller':>20}{'NDO':>18}{'reference':>18}{'plant (RK4)':>18}{'paper ms':>10}")
    for m, r in results.items():
        cells = []
        for core in ("controller", "observer", "reference", "plant"):
            v = r.step_ns.get(core)
            cells.append(f"{np.median(v) / 1e3:9.1f} / {np.mean(v) / 1e3:6.1f}" if v is not None and v.size else
                         f"{'-':>18}")
        lines.append(f"{m:<14}" + "".join(f"{c:>18}" for c in cells) + f"{PAPER_TIME_MS.get(m, math.nan):10.2f}")
    if "NDOB-BFTSMC" in results:
        r = results["NDOB-BFTSMC"]
        err = r.estimate - r.truth
        late = r.t >= TRANSIENT_S
        if not late.any():
            late = r.t >= 0.0
        lines.append("")
        lines.append(f"NDO error tau_hat_d - tau_d after {TRANSIENT_S:g} s (N, N m): max |.| "
                     + " ".join(f"{x:.4g}" for x in np.max(np.abs(err[late]), axis=0))
                     + "; RMS " + " ".join(f"{x:.4g}" for x in np.sqrt(np.mean(err[late] ** 2, axis=0))))
    return "\n".join(lines)


def plot_ndo_error(result: LoopResult, path: str | Path) -> None:
    """PNG of the NDO estimation error per DOF: after the start-up transient, and the first 10 s."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    err = result.estimate - result.truth
    fig, axes = plt.subplots(5, 2, figsize=(11, 10), sharex="col")
    first = result.t <= 10.0
    late = result.t >= TRANSIENT_S
    for i, dof in enumerate(DOFS):
        unit = "N" if i < 3 else "N m"
        axes[i, 0].plot(result.t[late], err[late, i], lw=0.4)
        axes[i, 0].set_ylabel(f"{dof} ({unit})")
        axes[i, 1].plot(result.t[first], err[first, i], lw=0.8)
        axes[i, 1].plot(result.t[first], result.truth[first, i], lw=0.8, ls="--", label="tau_d")
        axes[i, 1].plot(result.t[first], result.estimate[first, i], lw=0.8, ls=":", label="tau_hat_d")
        for ax in axes[i]:
            ax.grid(True, lw=0.3)
    axes[0, 1].legend(loc="upper right", fontsize=7)
    axes[0, 0].set_title(f"NDO error tau_hat_d - tau_d, t >= {TRANSIENT_S:g} s")
    axes[0, 1].set_title("first 10 s: error, tau_d, tau_hat_d")
    axes[-1, 0].set_xlabel("t (s)")
    axes[-1, 1].set_xlabel("t (s)")
    fig.suptitle(f"{result.scenario}: seed 004 NDO (eq. (17)), L = 80")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: Sequence[str] | None = None) -> int:
    """Console entry ``marine-rov5-report``."""
    parser = argparse.ArgumentParser(description="Seed 004: four methods beside Table 1")
    parser.add_argument("--from-dir", type=Path, default=None, help="read <scenario>.npz files instead of running")
    parser.add_argument("--save-dir", type=Path, default=None, help="write each run to <scenario>.npz here")
    parser.add_argument("--duration", type=float, default=None, help="override the run length (s); default 200 pi")
    parser.add_argument("--png", type=Path, default=Path("rov5_ndo_error.png"), help="NDO error plot to write")
    parser.add_argument("--saturation", type=float, default=0.0,
                        help="also run NDOB-BFTSMC with |tau_i| clipped at this value (N, N m); 0 = skip")
    parser.add_argument("--kappa-scale", type=float, default=1.0,
                        help="also run NDOB-BFTSMC with kappa_eta scaled by this factor (diagnostic); 1 = skip")
    parser.add_argument("--jobs", type=int, default=1, help="parallel runs (>1 perturbs the timings)")
    args = parser.parse_args(argv)

    results: dict[str, LoopResult] = {}
    extra: dict[str, LoopResult] = {}
    if args.from_dir is not None:
        for method, name in METHOD_SCENARIOS.items():
            path = args.from_dir / f"{name}.npz"
            if path.exists():
                results[method] = load_result(path)
        for path in sorted(args.from_dir.glob("rov5_ndob_*.npz")):
            extra[path.stem.replace("rov5_ndob_", "NDOB ")] = load_result(path)
        if not results:
            print(f"no rov5_*.npz in {args.from_dir}", file=sys.stderr)
            return 1
    else:
        jobs = [(name, args.duration, 0.0, 1.0) for name in METHOD_SCENARIOS.values()]
        if args.saturation > 0.0:
            jobs.append(("rov5_ndob", args.duration, args.saturation, 1.0))
        if args.kappa_scale != 1.0:
            jobs.append(("rov5_ndob", args.duration, 0.0, args.kappa_scale))
        if args.jobs > 1:
            with ProcessPoolExecutor(max_workers=args.jobs) as pool:
                runs = list(pool.map(_run_one, jobs))
        else:
            runs = [_run_one(job) for job in jobs]
        for method, run in zip(METHOD_SCENARIOS, runs):
            results[method] = run
        for run in runs[len(METHOD_SCENARIOS):]:
            extra[run.scenario.replace("rov5_ndob_", "NDOB ")] = run
        if args.save_dir is not None:
            args.save_dir.mkdir(parents=True, exist_ok=True)
            for run in runs:
                save_result(run, args.save_dir / f"{run.scenario}.npz")
    print(format_report(results, extra=extra))
    if "NDOB-BFTSMC" in results:
        plot_ndo_error(results["NDOB-BFTSMC"], args.png)
        print(f"\nwrote {args.png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
