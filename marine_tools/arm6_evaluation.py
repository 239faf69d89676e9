"""Metrics of a seed 000 arm run (SPEC 6), from the in-process loop or from a bag, and PNG plots.

Per joint, e = q - q_d (wrapped):

* ``settling_time``: first time after which |e| stays within ``band`` (default 2 % of |e(0)|,
  at least 1 mrad);
* ``overshoot``: largest excursion past zero on the side opposite to e(0), in % of |e(0)|;
* ``steady_error``: mean |e| over the last ``window`` seconds;
* ``funnel_violations``: samples with e <= -b_L or e >= b_U (FT-PP-SMC-IS's published funnel);
* ``peak_torque`` (N m) and ``saturated_time`` (s with |tau| at its limit) of the applied torque;
* ``torque_variation``: total variation of tau / tau_max per second, summed over the joints
  (SPEC 6's chattering figure); ``torque_variation_per_joint`` per joint;
* ``ee_error_max`` / ``ee_error_rms``: Cartesian distance between the tool and its desired
  position (m).

:func:`run_from_bag` rebuilds an :class:`~marine_tools.arm6_loop.Arm6Run` from a recorded bag, so
every metric is computed from what the bag holds (SPEC 6).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from marine_tools.arm6_loop import Arm6Run

__all__ = [
    "Arm6Metrics", "bag_report", "evaluate_run", "format_metrics", "funnel_violations", "main", "overshoot",
    "plot_run",
    "run_from_bag", "saturated_time", "settling_time", "steady_error", "torque_variation",
]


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


@dataclass(frozen=True)
class Arm6Metrics:
    """The SPEC 6 figures of one run (per-joint arrays, scalars summed or maximised)."""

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


def evaluate_run(run: Arm6Run, *, band: np.ndarray | float | None = None, window: float = 0.5) -> Arm6Metrics:
    """Metrics of ``run`` (see the module docstring)."""
    e = run.error
    if band is None:
        band_arr = np.maximum(0.02 * np.abs(e[0]), 1e-3)
    else:
        band_arr = np.broadcast_to(np.asarray(band, dtype=float), (6,))
    dt = float(np.median(np.diff(run.t))) if len(run.t) > 1 else 0.0
    duration = max(float(run.t[-1] - run.t[0]), dt)
    ee_error = np.linalg.norm(run.ee - run.ee_desired, axis=1)
    return Arm6Metrics(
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


def format_metrics(m: Arm6Metrics) -> str:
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


def run_from_bag(bag_dir: str | Path, method: str = "") -> Arm6Run:
    """The samples of a recorded arm run, stamp-aligned on ``joint_states`` (SPEC 6: from the bag);
    ``method`` defaults to the controller's of the scenario the bag stores."""
    from marine_bags.reader import BagReader, stamp_ns
    from marine_msgs_py.arm6_messages import (
        funnel_from_message,
        joint_command_from_message,
        joint_efforts_from_message,
        joint_reference_from_message,
        joint_states_from_message,
        pose_from_message,
    )
    from marine_msgs_py.arm6_topics import base_frame_of
    from marine_tools.replay import scenario_of_bag
    from marine_vehicles.arm6.description import load_arm6_description

    def by_stamp(reader: Any, topic: str) -> dict[int, Any]:
        if topic not in reader.topics:
            return {}
        return {int(stamp_ns(m) or 0): m for _, m in reader.read_topic(topic)}

    with BagReader(bag_dir) as reader:
        scenario = scenario_of_bag(reader)
        if not method:
            method = str(scenario.parameters("controller").get("method", "ftppsmc_is"))
        frames = {section: base_frame_of(scenario.parameters(section)) for section in ("plant", "guidance")}
        states = by_stamp(reader, "/joint_states")
        reference = by_stamp(reader, "/joint_reference")
        commands = by_stamp(reader, "/joint_commands")
        truth = by_stamp(reader, "/disturbance/truth")
        ee = by_stamp(reader, "/ee_pose")
        ee_d = by_stamp(reader, "/ee_pose/desired")
        funnel = by_stamp(reader, "/controller/funnel")
        aux = by_stamp(reader, "/controller/auxiliary")
    stamps = sorted(s for s in states if s in reference and s in commands)
    if not stamps:
        msg = f"bag {bag_dir} holds no stamp with joint_states, joint_reference and joint_commands"
        raise ValueError(msg)
    q, qdot = zip(*(joint_states_from_message(states[s]) for s in stamps))
    q_d, qdot_d, _ = zip(*(joint_reference_from_message(reference[s]) for s in stamps))
    torque = np.array([joint_command_from_message(commands[s]) for s in stamps])
    limit = np.asarray(load_arm6_description().torque_limit, dtype=float)
    applied = np.clip(torque, -limit, limit)
    bounds = [funnel_from_message(funnel[s]) for s in stamps] if all(s in funnel for s in stamps) else None
    zero3, zero6 = np.zeros((len(stamps), 3)), np.zeros((len(stamps), 6))
    aux_complete = bool(aux) and all(s in aux for s in stamps)
    return Arm6Run(
        method=method, t=np.array(stamps) * 1e-9, q=np.array(q), qdot=np.array(qdot), q_d=np.array(q_d),
        qdot_d=np.array(qdot_d), torque=torque, applied=applied,
        disturbance=np.array([joint_efforts_from_message(truth[s]) for s in stamps]) if truth else zero6,
        ee=np.array([pose_from_message(ee[s], frame_id=frames["plant"])[0] for s in stamps]) if ee else zero3,
        ee_desired=np.array([pose_from_message(ee_d[s], frame_id=frames["guidance"])[0] for s in stamps])
        if ee_d else zero3,
        lower=np.array([b[0] for b in bounds]) if bounds else None,
        upper=np.array([b[1] for b in bounds]) if bounds else None,
        zeta=np.array([joint_efforts_from_message(aux[s]) for s in stamps]) if aux_complete else None,
        torque_limit=limit,
    )


def plot_run(run: Arm6Run, directory: str | Path, name: str) -> list[Path]:
    """PNG plots: joint errors with the funnel, torques with limits, the 3-D tool path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    e = run.error
    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for j, ax in enumerate(axes.flat):
        ax.plot(run.t, e[:, j], label="e = q - q_d")
        if run.lower is not None and run.upper is not None:
            ax.plot(run.t, -run.lower[:, j], "r--", lw=0.8, label="funnel")
            ax.plot(run.t, run.upper[:, j], "r--", lw=0.8)
        ax.set_title(f"joint{j + 1}")
        ax.set_ylabel("rad")
    axes[0, 0].legend()
    fig.suptitle(f"{name} ({run.method}): joint errors")
    fig.tight_layout()
    paths.append(out / f"{name}_errors.png")
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)
    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for j, ax in enumerate(axes.flat):
        ax.plot(run.t, run.applied[:, j], lw=0.6)
        ax.axhline(run.torque_limit[j], color="r", ls="--", lw=0.8)
        ax.axhline(-run.torque_limit[j], color="r", ls="--", lw=0.8)
        ax.set_title(f"joint{j + 1} torque")
        ax.set_ylabel("N m")
    fig.suptitle(f"{name} ({run.method}): applied torques and limits")
    fig.tight_layout()
    paths.append(out / f"{name}_torques.png")
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)
    fig = plt.figure(figsize=(7, 6))
    ax3 = fig.add_subplot(projection="3d")
    ax3.plot(*run.ee_desired.T, "k--", lw=0.8, label="desired")
    ax3.plot(*run.ee.T, lw=1.0, label="tool")
    ax3.set_xlabel("x (m)")
    ax3.set_ylabel("y (m)")
    ax3.set_zlabel("z (m)")
    ax3.legend()
    fig.suptitle(f"{name} ({run.method}): end-effector path")
    paths.append(out / f"{name}_ee_path.png")
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)
    return paths


def bag_report(bag: str | Path, *, plots: str | Path | None = None) -> str:
    """The metrics of an arm bag as text (and the PNG plots into ``plots``): what both
    ``marine-eval BAG`` (the registry's ``bag_report``) and ``python -m marine_tools.arm6_evaluation``
    print."""
    path = Path(bag)
    run = run_from_bag(path)
    lines = [f"{path} ({run.method}): {len(run.t)} samples to t = {run.t[-1]:.3f} s", format_metrics(evaluate_run(run))]
    if plots is not None:
        lines += [f"wrote {p}" for p in plot_run(run, plots, path.name)]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """``python -m marine_tools.arm6_evaluation BAG [--plots DIR]``: the metrics of an arm bag."""
    import argparse

    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("bag", type=Path, help="rosbag2 directory of an arm run")
    parser.add_argument("--plots", type=Path, default=None, help="write PNG plots into this directory")
    args = parser.parse_args(argv)
    print(bag_report(args.bag, plots=args.plots))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
