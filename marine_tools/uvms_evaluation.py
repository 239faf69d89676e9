"""Metrics and plots of a UVMS run (seed 003, SPEC 6 and 8.5), per coordinate in the paper's order.

* settling time (2 %): first time after which |e_i| stays within 2 % of the coordinate's
  excursion, max(|e_i(0)|, half the reference's peak-to-peak), NaN if it never settles;
* steady error: mean |e_i| over the last ``tail`` seconds;
* peak thruster and joint efforts, time with any actuator at its limit;
* control total variation per second, each effort divided by its limit (1/s; chattering measure).

Computed from the recorded samples of :class:`marine_tools.uvms_loop.UVMSResult`: an in-process run's,
or a bag's (:func:`result_from_bag`: the same samples and the same cost, read back from the topics of
:mod:`marine_msgs_py.uvms_topics`; SPEC 6: from the bag)::

    python -m marine_tools.uvms_evaluation BAG [--plot PREFIX]
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from marine_msgs_py.parameters import resolve_parameters
from marine_tools.evaluation import convergence_time, steady_state_error, total_variation_rate
from marine_tools.uvms_loop import COST_PARAMETERS, UVMSResult
from marine_vehicles.uvms.description import PAPER_COORDINATE_NAMES, load_uvms_description, paper_from_model

__all__ = ["UVMSMetrics", "evaluate", "format_metrics", "main", "plot_result", "result_from_bag", "settling_bands"]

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


def settling_bands(result: UVMSResult) -> np.ndarray:
    """The 2 % settling band per coordinate (paper order): 2 % of max(|e_i(0)|, half the reference's
    peak-to-peak), 2 % of 1 (m or rad) where both are 0."""
    e0 = paper_from_model(result.error[0])
    ref = paper_from_model(result.reference)
    excursion = np.maximum(np.abs(e0), 0.5 * (ref.max(axis=0) - ref.min(axis=0)))
    return SETTLING_FRACTION * np.where(excursion > 0.0, excursion, 1.0)


def evaluate(result: UVMSResult, *, tail: float = 1.0) -> UVMSMetrics:
    """Metrics of a recorded run (``tail``: steady-error window, s)."""
    t = result.t
    e = paper_from_model(result.error)
    bands = settling_bands(result)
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


def result_from_bag(bag_dir: str | Path) -> UVMSResult:
    """The samples of a recorded UVMS run, stamp-aligned on ``joint_states``, and its cost J accumulated
    as the in-process run does (e from ``joint_reference`` - ``joint_states``, u from ``actuators/applied``,
    the scenario's ``cost.*`` weights; NaN unless every step has its applied efforts, as in a lock-step bag);
    limits and method from the scenario the bag stores."""
    from marine_bags.reader import BagReader, stamp_ns
    from marine_msgs_py.uvms_messages import (
        actuator_efforts_from_message,
        coordinate_efforts_from_message,
        coordinate_states_from_message,
        reference_from_message,
        surface_from_message,
    )
    from marine_tools.replay import scenario_of_bag
    from marine_vehicles.uvms.plant import UVMSPlantConfig

    def by_stamp(reader: Any, topic: str) -> dict[int, Any]:
        return {int(stamp_ns(m) or 0): m for _, m in reader.read_topic(topic)} if topic in reader.topics else {}

    with BagReader(bag_dir) as reader:
        scenario = scenario_of_bag(reader)
        topics = {t: by_stamp(reader, t) for t in ("/joint_states", "/joint_reference", "/generalized_force/command",
                                                     "/controller/surface", "/actuators/command",
                                                     "/allocator/unallocated", "/actuators/applied")}
    stamps = sorted(s for s in topics["/joint_states"] if all(s in topics[t] for t in list(topics)[:-1]))
    if not stamps:
        msg = f"bag {bag_dir} holds no stamp with every UVMS loop topic"
        raise ValueError(msg)
    q, qdot = zip(*(coordinate_states_from_message(topics["/joint_states"][s]) for s in stamps))
    rows = {key: np.array([parse(topics[topic][s]) for s in stamps]) for key, topic, parse in (
        ("reference", "/joint_reference", lambda m: reference_from_message(m)[0]),
        ("demand", "/generalized_force/command", coordinate_efforts_from_message),
        ("surface", "/controller/surface", surface_from_message),
        ("efforts", "/actuators/command", actuator_efforts_from_message),
        ("unallocated", "/allocator/unallocated", coordinate_efforts_from_message))}
    plant = UVMSPlantConfig.from_parameters(scenario.parameters("plant"))
    weights = resolve_parameters(COST_PARAMETERS, scenario.parameters("scenario"))
    eta, gamma = weights["cost.error_weight"], weights["cost.effort_weight"]
    dt = plant.control_period_ns * 1e-9
    cost = 0.0
    for k, s in enumerate(stamps[:-1]):
        if s not in topics["/actuators/applied"]:   # a real-time bag: steps without an answer
            cost = math.nan
            break
        e = rows["reference"][k] - np.array(q[k])
        u = np.array(actuator_efforts_from_message(topics["/actuators/applied"][s]))
        cost += dt * (eta * float(e @ e) + gamma * float(u @ u))
    return UVMSResult(scenario=scenario.name, method=str(scenario.parameters("controller").get("method", "msismc")),
                      t=np.array(stamps) * 1e-9, position=np.array(q), velocity=np.array(qdot), limits=plant.limits,
                      cost=cost, diverged=False, **rows)


def main(argv: Sequence[str] | None = None) -> int:
    """Console entry: the metrics of a UVMS bag, optionally its plots."""
    parser = argparse.ArgumentParser(description="Metrics of a recorded UVMS run (seed 003), from its bag")
    parser.add_argument("bag", type=Path, help="bag directory (a uvms_* scenario's run)")
    parser.add_argument("--plot", type=Path, default=None, help="write PNG plots with this path prefix")
    args = parser.parse_args(argv)
    result = result_from_bag(args.bag)
    print(format_metrics(result, evaluate(result)))
    if args.plot is not None:
        for path in plot_result(result, args.plot):
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
