"""Evaluation of seed 001 runs, from a bag (SPEC 6: never the nodes' own opinion) or an in-process run.

Metric definitions (SPEC 8.3b), per channel delta - delta~ (m), beta (deg), alpha (deg), Z_e (m):
RMSE over the whole run (``marine_tools.evaluation.rmse``), convergence time = the time after
which the error stays inside a band of 5 % of |e(0)| (the last exit from it), the final x_e, the
funnel violations (samples with an error outside its bounds, counted from
``target_tracking/errors`` against ``target_tracking/funnel``), peak |T| and total variation of
the commanded thrust per second, the peak |pitch| (warned about above 60 deg).  Beside Table 2 the
comparison is relative (SPEC 8.3): which method wins, and the TSMC/PNTSMC and PTSMC/PNTSMC RMSE
ratios next to the paper's.  Plots: 3-D chase, the four errors in their funnels, thrust with limits.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from marine_bags.reader import BagReader
from marine_msgs_py.conversions import state5_from_odometry
from marine_msgs_py.parameters import flatten_parameters
from marine_msgs_py.target5_messages import (
    errors_from_message,
    funnel_from_message,
    target_from_odometry,
    wrench4_from_message,
)
from marine_msgs_py.target5_topics import CHANNELS, TARGET_ERRORS, TARGET_FUNNEL
from marine_msgs_py.topics import ODOM, TARGET_ODOM, WRENCH_COMMAND
from marine_tools.evaluation import convergence_time, rmse, total_variation_rate

__all__ = [
    "CHANNEL_UNITS", "PAPER_TABLE2", "PITCH_WARNING_DEG", "Target5Metrics", "TrackingRecord", "evaluate",
    "format_report", "plot_run", "ratio_table", "record_from_bag", "record_from_loop",
]

#: Above this peak |pitch| the report warns (SPEC 8.3b).
PITCH_WARNING_DEG = 60.0
#: Convergence band: this fraction of |e(0)| (SPEC 8.3b).
CONVERGENCE_FRACTION = 0.05
CHANNEL_UNITS = ("m", "deg", "deg", "m")
#: Thrust limit drawn in the plots (seed 001 section 4).
THRUST_LIMIT = 6000.0

#: Seed 001 Table 2 (SPEC 9): RMSE and convergence time per channel delta, beta, alpha, Z_e.
PAPER_TABLE2: dict[str, dict[str, tuple[float, float, float, float]]] = {
    "pntsmc": {"rmse": (0.1870, 0.3791, 3.1786, 0.0097), "convergence": (10.59, 4.351, 4.639, 2.625)},
    "ptsmc": {"rmse": (0.1942, 0.4598, 6.1865, 0.0104), "convergence": (10.7, 4.146, 4.121, 3.951)},
    "tsmc": {"rmse": (0.6008, 0.5070, 6.3648, 0.0109), "convergence": (41.33, 3.18, 4.797, 3.246)},
}


@dataclass(frozen=True)
class TrackingRecord:
    """What evaluation needs of one run (rows at the stamps t_k)."""

    method: str
    safe_distance: float
    t: np.ndarray           # (n,) s
    state: np.ndarray       # (n, 10) [x y z theta psi u v w q r] NED/FRD
    target: np.ndarray      # (n, 3) target position NED
    errors: np.ndarray      # (n, 7) delta beta alpha Z_e x_e y_e z_e
    lower: np.ndarray       # (n, 4) funnel bounds
    upper: np.ndarray       # (n, 4)
    command: np.ndarray     # (n, 4) X Z M N

    def channel_errors(self) -> np.ndarray:
        """(n, 4): delta - delta~ (m), beta (deg), alpha (deg), Z_e (m)."""
        e = self.errors[:, 0:4].copy()
        e[:, 0] -= self.safe_distance
        e[:, 1:3] = np.degrees(e[:, 1:3])
        return e


def record_from_loop(result: Any) -> TrackingRecord:
    """The record of an in-process run (:class:`marine_tools.target5_loop.LoopResult`)."""
    return TrackingRecord(method=result.method, safe_distance=result.safe_distance, t=result.t, state=result.state,
                          target=result.target[:, 0:3], errors=result.errors, lower=result.lower, upper=result.upper,
                          command=result.command)


def _scenario_facts(reader: BagReader) -> tuple[str, float]:
    """(method, delta~) from the scenario stored in the bag metadata (defaults: pntsmc, Table 1)."""
    from guidance_node.target5_guidance import Target5GuidanceConfig

    text = reader.custom_data.get("marine.scenario", "")
    tree = yaml.safe_load(text) if text else {}
    sections = {k: flatten_parameters((v or {}).get("ros__parameters") or {}) for k, v in (tree or {}).items()
                if isinstance(v, Mapping)}
    method = str(sections.get("controller", {}).get("method", "pntsmc"))
    guidance = Target5GuidanceConfig.from_parameters(
        {k: v for k, v in sections.get("guidance", {}).items() if k.startswith(("funnel.", "transform.", "error_"))})
    return method, guidance.safe_distance


def record_from_bag(path: str | Path, *, method: str | None = None) -> TrackingRecord:
    """The record of a recorded run: the stamps of ``target_tracking/errors`` (one per step)."""
    with BagReader(path) as reader:
        stored_method, safe_distance = _scenario_facts(reader)
        topics = {name: reader.read_topic(name)
                  for name in (ODOM, TARGET_ODOM, TARGET_ERRORS, TARGET_FUNNEL, WRENCH_COMMAND)}

    def by_stamp(topic: str) -> dict[int, Any]:
        return {m.header.stamp.sec * 10**9 + m.header.stamp.nanosec: m for _, m in topics[topic]}

    odom, target, errors, funnel, command = (by_stamp(k) for k in (ODOM, TARGET_ODOM, TARGET_ERRORS, TARGET_FUNNEL,
                                                                     WRENCH_COMMAND))
    stamps = sorted(errors)
    zero = (0.0, 0.0, 0.0, 0.0)
    return TrackingRecord(
        method=method or stored_method, safe_distance=safe_distance, t=np.array(stamps) * 1e-9,
        state=np.array([state5_from_odometry(odom[s]) for s in stamps]),
        target=np.array([target_from_odometry(target[s])[0] for s in stamps]),
        errors=np.array([errors_from_message(errors[s])[0] for s in stamps]),
        lower=np.array([funnel_from_message(funnel[s])[0] for s in stamps]),
        upper=np.array([funnel_from_message(funnel[s])[1] for s in stamps]),
        command=np.array([wrench4_from_message(command[s]) if s in command else zero for s in stamps]),
    )


@dataclass(frozen=True)
class Target5Metrics:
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


def evaluate(record: TrackingRecord) -> Target5Metrics:
    """Metrics of one run with the SPEC 8.3b definitions."""
    t = record.t
    e = record.channel_errors()
    rms = tuple(float(x) for x in rmse(t, e))
    conv = tuple(convergence_time(t, e[:, j], CONVERGENCE_FRACTION * abs(e[0, j])) for j in range(4))
    raw = record.errors[:, 0:4]
    outside = (raw <= record.lower) | (raw >= record.upper)
    pitch = np.abs(record.state[:, 3])
    k = int(np.argmax(pitch))
    return Target5Metrics(
        method=record.method, duration=float(t[-1] - t[0]), rmse=rms, convergence=conv,
        final_x_e=float(record.errors[-1, 4]), final_errors=tuple(float(x) for x in e[-1]),
        funnel_violations=tuple(int(x) for x in outside.sum(axis=0)),
        peak_thrust=tuple(float(x) for x in np.max(np.abs(record.command), axis=0)),
        thrust_variation=tuple(float(x) for x in total_variation_rate(t, record.command)),
        peak_pitch_deg=math.degrees(float(pitch[k])), peak_pitch_time=float(t[k]),
    )


def ratio_table(metrics: Mapping[str, Target5Metrics]) -> list[tuple[str, tuple[float, ...], tuple[float, ...]]]:
    """Per baseline present: (name, our RMSE ratios baseline/PNTSMC, the paper's) per channel."""
    rows: list[tuple[str, tuple[float, ...], tuple[float, ...]]] = []
    if "pntsmc" not in metrics:
        return rows
    ours = metrics["pntsmc"].rmse
    paper = PAPER_TABLE2["pntsmc"]["rmse"]
    for name in ("ptsmc", "tsmc"):
        if name in metrics:
            rows.append((name, tuple(b / a for a, b in zip(ours, metrics[name].rmse)),
                         tuple(b / a for a, b in zip(paper, PAPER_TABLE2[name]["rmse"]))))
    return rows


def format_report(runs: Sequence[Target5Metrics]) -> str:
    """Text table of our figures beside Table 2, the ratios and the warnings."""
    head = "channel".ljust(9) + "".join(f"{c} ({u})".rjust(16) for c, u in zip(CHANNELS, CHANNEL_UNITS))
    lines = []
    for m in runs:
        paper = PAPER_TABLE2.get(m.method)
        lines.append(f"{m.method.upper()} ({m.duration:.1f} s)")
        lines.append("  " + head)
        lines.append("  " + "RMSE".ljust(9) + "".join(f"{x:16.4g}" for x in m.rmse))
        if paper:
            lines.append("  " + "Table 2".ljust(9) + "".join(f"{x:16.4g}" for x in paper["rmse"]))
        lines.append("  " + "t_conv s".ljust(9) + "".join(f"{x:16.4g}" for x in m.convergence))
        if paper:
            lines.append("  " + "Table 2".ljust(9) + "".join(f"{x:16.4g}" for x in paper["convergence"]))
        lines.append(f"  final x_e {m.final_x_e:.4f} m (paper: -> 0.102 m); funnel violations {m.funnel_violations}")
        lines.append("  peak |T| (X Z M N) " + " ".join(f"{x:.0f}" for x in m.peak_thrust)
                     + "; total variation /s " + " ".join(f"{x:.4g}" for x in m.thrust_variation))
        warn = f"  WARNING: above {PITCH_WARNING_DEG:g} deg" if m.pitch_warning else ""
        lines.append(f"  peak |pitch| {m.peak_pitch_deg:.1f} deg at {m.peak_pitch_time:.2f} s{warn}")
    for name, ours, paper_ratios in ratio_table({m.method: m for m in runs}):
        lines.append(f"RMSE ratio {name.upper()}/PNTSMC ours  " + " ".join(f"{x:.3f}" for x in ours))
        lines.append(f"RMSE ratio {name.upper()}/PNTSMC paper " + " ".join(f"{x:.3f}" for x in paper_ratios))
    return "\n".join(lines)


def plot_run(record: TrackingRecord, out_dir: str | Path, *, label: str | None = None) -> list[Path]:
    """Write ``<label>_chase.png``, ``<label>_errors.png``, ``<label>_thrust.png``; return their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    name = label or record.method
    t = record.t
    paths = []
    fig = plt.figure(figsize=(6, 5))
    ax = fig.add_subplot(projection="3d")
    ax.plot(record.target[:, 0], record.target[:, 1], -record.target[:, 2], "k--", label="target eq. (45)")
    ax.plot(record.state[:, 0], record.state[:, 1], -record.state[:, 2], "b", label=f"vehicle ({name})")
    ax.set_xlabel("x north (m)")
    ax.set_ylabel("y east (m)")
    ax.set_zlabel("-z (m)")
    ax.legend()
    paths.append(out / f"{name}_chase.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)
    fig, axes = plt.subplots(4, 1, figsize=(7, 9), sharex=True)
    scale = (1.0, math.degrees(1.0), math.degrees(1.0), 1.0)
    for j, ax in enumerate(axes):
        ax.plot(t, record.errors[:, j] * scale[j], "b", label=CHANNELS[j])
        ax.plot(t, record.lower[:, j] * scale[j], "r--", lw=0.8, label="funnel")
        ax.plot(t, record.upper[:, j] * scale[j], "r--", lw=0.8)
        if j == 0:
            ax.axhline(record.safe_distance, color="g", lw=0.8, label="delta~")
        ax.set_ylabel(f"{CHANNELS[j]} ({CHANNEL_UNITS[j]})")
        ax.legend(loc="upper right", fontsize=7)
    axes[-1].set_xlabel("t (s)")
    paths.append(out / f"{name}_errors.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)
    fig, axes = plt.subplots(4, 1, figsize=(7, 8), sharex=True)
    for j, (ax, what) in enumerate(zip(axes, ("T_u (N)", "T_w (N)", "T_q (N m)", "T_r (N m)"))):
        ax.plot(t, record.command[:, j], "b", lw=0.7)
        for s in (-1.0, 1.0):
            ax.axhline(s * THRUST_LIMIT, color="r", ls="--", lw=0.8)
        ax.set_ylabel(what)
        ax.set_yscale("symlog", linthresh=100.0)
    axes[-1].set_xlabel("t (s)")
    paths.append(out / f"{name}_thrust.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)
    return paths


def main(argv: Sequence[str] | None = None) -> int:
    """Console entry ``marine-target5-report``: evaluate bags, or run the three scenarios in process."""
    from marine_tools.target5_loop import load_scenario, run_loop

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bags", nargs="*", type=Path,
                        help="bag directories (default: run the three scenarios in process)")
    parser.add_argument("--duration", type=float, default=None,
                        help="in-process run length (s; default the scenario's)")
    parser.add_argument("--plots", type=Path, default=None, help="write the PNG plots into this directory")
    args = parser.parse_args(argv)
    if args.bags:
        records = [record_from_bag(b) for b in args.bags]
    else:
        records = [record_from_loop(run_loop(load_scenario(n), duration=args.duration))
                   for n in ("target_tracking", "target_tracking_ptsmc", "target_tracking_tsmc")]
    print(format_report([evaluate(r) for r in records]))
    if args.plots is not None:
        for r in records:
            for p in plot_run(r, args.plots):
                print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
