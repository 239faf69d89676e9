"""Metrics and plots of a UVMS run (seed 003, SPEC 6 and 8.5), per coordinate in the paper's order.

* settling time (2 %): first time after which |e_i| stays within 2 % of the coordinate's
  excursion, max(|e_i(0)|, half the reference's peak-to-peak), NaN if it never settles;
* steady error: mean |e_i| over the last ``tail`` seconds;
* peak thruster and joint efforts, time with any actuator at its limit;
* control total variation per second, each effort divided by its limit (1/s; chattering measure).

Computed from the recorded samples of :class:`marine_tools.uvms_loop.UVMSResult`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from marine_tools.evaluation import convergence_time, steady_state_error, total_variation_rate
from marine_tools.uvms_loop import UVMSResult
from marine_vehicles.uvms.description import PAPER_COORDINATE_NAMES, load_uvms_description, paper_from_model

__all__ = ["UVMSMetrics", "evaluate", "format_metrics", "plot_result"]

SETTLING_FRACTION = 0.02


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


def evaluate(result: UVMSResult, *, tail: float = 1.0) -> UVMSMetrics:
    """Metrics of a recorded run (``tail``: steady-error window, s)."""
    t = result.t
    e = paper_from_model(result.error)
    ref = paper_from_model(result.reference)
    excursion = np.maximum(np.abs(e[0]), 0.5 * (ref.max(axis=0) - ref.min(axis=0)))
    bands = SETTLING_FRACTION * np.where(excursion > 0.0, excursion, 1.0)
    settling = tuple(convergence_time(t, e[:, i], float(bands[i])) for i in range(5))
    limits = result.limits
    finite = np.isfinite(limits)
    at_limit = (
        np.any(np.abs(result.efforts[:, finite]) >= limits[finite] * (1.0 - 1e-9), axis=1)
        if finite.any()
        else np.zeros(len(t), dtype=bool)
    )
    dt = float(t[1] - t[0]) if len(t) > 1 else 0.0
    scale = np.where(finite, limits, 1.0)
    return UVMSMetrics(
        settling_time=settling,
        steady_error=tuple(float(x) for x in steady_state_error(t, e, tail)),
        peak_effort=tuple(float(x) for x in np.abs(result.efforts).max(axis=0)),
        saturated_time=float(np.count_nonzero(at_limit) * dt),
        total_variation=tuple(float(x) for x in total_variation_rate(t, result.efforts / scale)),
        cost=result.cost,
        diverged=result.diverged,
    )


def format_metrics(result: UVMSResult, m: UVMSMetrics) -> str:
    """A short text report."""
    names = " ".join(f"{n:>9}" for n in PAPER_COORDINATE_NAMES)
    lines = [
        f"{result.scenario} ({result.method}): {len(result.t)} samples to t = {result.t[-1]:.3f} s, "
        f"cost J = {m.cost:.6g}{', DIVERGED' if m.diverged else ''}",
        f"{'':18}{names}",
        f"{'settling 2 % (s)':18}" + " ".join(f"{x:9.3f}" for x in m.settling_time),
        f"{'steady |e| (m,rad)':18}" + " ".join(f"{x:9.2e}" for x in m.steady_error),
        "peak efforts T1 T2 T3 (N), tau1 tau2 (N m): " + " ".join(f"{x:.1f}" for x in m.peak_effort),
        f"saturated time {m.saturated_time:.3f} s; total variation (limit/s): "
        + " ".join(f"{x:.3g}" for x in m.total_variation),
    ]
    return "\n".join(lines)


def plot_result(result: UVMSResult, prefix: str | Path) -> list[Path]:
    """PNG plots: coordinates vs reference, efforts with limits, sliding surfaces."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    prefix = Path(prefix)
    prefix.parent.mkdir(parents=True, exist_ok=True)
    t = result.t
    q, ref, s = (paper_from_model(a) for a in (result.position, result.reference, result.surface))
    paths = []
    fig, axes = plt.subplots(5, 1, figsize=(8, 10), sharex=True)
    for i, ax in enumerate(axes):
        ax.plot(t, q[:, i], label=result.method)
        ax.plot(t, ref[:, i], "--", label="reference")
        ax.set_ylabel(PAPER_COORDINATE_NAMES[i] + (" (rad)" if i < 3 else " (m)"))
    axes[0].legend(loc="upper right")
    axes[-1].set_xlabel("t (s)")
    fig.suptitle(f"{result.scenario}: coordinates")
    paths.append(prefix.with_name(prefix.name + "_coordinates.png"))
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)
    names = load_uvms_description().actuator_names
    fig, axes = plt.subplots(5, 1, figsize=(8, 10), sharex=True)
    for i, ax in enumerate(axes):
        ax.plot(t, result.efforts[:, i])
        if math.isfinite(result.limits[i]):
            for sign in (1, -1):
                ax.axhline(sign * result.limits[i], color="r", ls=":")
        ax.set_ylabel(names[i] + (" (N)" if i < 3 else " (N m)"))
    axes[-1].set_xlabel("t (s)")
    fig.suptitle(f"{result.scenario}: efforts and limits")
    paths.append(prefix.with_name(prefix.name + "_efforts.png"))
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(8, 4))
    for i in range(5):
        ax.plot(t, s[:, i], label=f"s({PAPER_COORDINATE_NAMES[i]})")
    ax.set_xlabel("t (s)")
    ax.legend()
    fig.suptitle(f"{result.scenario}: sliding surfaces")
    paths.append(prefix.with_name(prefix.name + "_surfaces.png"))
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)
    return paths
