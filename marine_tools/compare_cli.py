"""``marine-compare``: seed 002 Case 2 comparison of the proposed method and the Table 7 baselines.

The comparison core works on per-run arrays (:class:`RunArrays`: time, x_e, y_e, z_e, fin angles,
thrust, surge speed, and the sliding surfaces s_u, s_q, s_r where the law has them) and writes

* Table 8: MAE and variance of x_e, y_e, z_e over 50-300 s, the paper's figure beside each of ours
  (numbers from :mod:`marine_tools.paper_tables`);
* ``energy.png``, like Fig. 15: fin energy int delta^T delta dt and propulsion energy int |X_T u| dt
  per method (:func:`marine_tools.evaluation.fin_energy`, :func:`~marine_tools.evaluation.propulsion_energy`);
* ``sliding_surfaces.png``, like Fig. 12: s_u, s_q, s_r of the proposed method and of Method 1 (ISMC).

x_e, y_e, z_e are always recomputed from the plant state and the reference with
:func:`marine_tools.evaluation.serret_frenet_errors` (which calls
:func:`marine_msgs_py.serret_frenet.tracking_errors`, the one home of eq. (13)).

Two front ends:

* ``marine-compare --inprocess SCENARIO...``: runs each scenario in process
  (:class:`marine_tools.xauv_loop.XAUVLoop`), the law's ``ControlOutput`` giving the surfaces;
* ``marine-compare BAG...``: reads bags with :func:`marine_tools.eval_cli.load_run` (``odom``,
  ``reference``, ``actuators/applied``).  The sliding surfaces are on no topic: they are recomputed
  by replaying the bag's controller core (the law and gains of the scenario stored in the bag's
  metadata) on the recorded ``odom``, ``guidance/command``, ``guidance/command_rate`` and
  ``disturbance/estimate`` of each stamp; without those topics or that scenario the run has no
  surfaces and Fig. 12 leaves it out (said on stdout).

Run energies are trapezoid integrals over the recorded samples (the loop's t_k; a bag's odometry
stamps).  ``--out DIR`` (default ``reports/compare``) receives ``table8.md`` and the two PNGs
(matplotlib, Agg).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from marine_tools.evaluation import fin_energy, mae, propulsion_energy, serret_frenet_errors, variance
from marine_tools.paper_tables import SEED002_CASE_WINDOWS, SEED002_CHANNELS, SEED002_METHODS, SEED002_TABLE8
from marine_tools.registry import get_vehicle

__all__ = [
    "RunArrays", "Table8Row", "compare", "energy_table", "format_table8", "main",
    "run_from_bag", "run_inprocess", "table8", "write_energy_plot", "write_surface_plot",
]

WINDOW = SEED002_CASE_WINDOWS["2"]


@dataclass(frozen=True)
class RunArrays:
    """One run, as the comparison needs it (NED/FRD, SI; ``surfaces`` None where not available)."""

    label: str                      # Table 8 column, e.g. "proposed", "LOS+ISMC"
    t: np.ndarray                   # (n,) s
    errors: np.ndarray              # (n, 3) x_e, y_e, z_e (m)
    fins: np.ndarray                # (n, 4) applied fin angles (rad)
    thrust: np.ndarray              # (n,) applied X_T (N)
    u: np.ndarray                   # (n,) surge speed (m/s)
    surfaces: np.ndarray | None = None   # (n, 3) s_u, s_q, s_r of the law (zeros: the law has none)
    source: str = ""

    def __post_init__(self) -> None:
        n = len(self.t)
        shapes = {"errors": (n, 3), "fins": (n, 4), "thrust": (n,), "u": (n,)}
        for name, shape in shapes.items():
            if np.shape(getattr(self, name)) != shape:
                msg = f"run {self.label!r}: {name} has shape {np.shape(getattr(self, name))}, expected {shape}"
                raise ValueError(msg)
        if self.surfaces is not None and np.shape(self.surfaces) != (n, 3):
            msg = f"run {self.label!r}: surfaces has shape {np.shape(self.surfaces)}, expected {(n, 3)}"
            raise ValueError(msg)


@dataclass(frozen=True)
class Table8Row:
    """Our MAE / VAR of one method beside the paper's."""

    label: str
    mae: tuple[float, float, float]
    var: tuple[float, float, float]
    fin_energy: float
    propulsion_energy: float

    def paper(self, metric: str, channel: str) -> float | None:
        """The paper's Table 8 figure (None for a column the paper does not have)."""
        col = SEED002_TABLE8.get(self.label)
        return None if col is None else col.get((metric, channel))


def table8(runs: Sequence[RunArrays], window: tuple[float, float] = WINDOW) -> list[Table8Row]:
    """MAE, VAR over ``window`` and the run energies of every run."""
    rows = []
    for r in runs:
        m = mae(r.t, r.errors, window)
        v = variance(r.t, r.errors, window)
        rows.append(Table8Row(r.label, (float(m[0]), float(m[1]), float(m[2])), (float(v[0]), float(v[1]), float(v[2])),
                              fin_energy(r.t, r.fins), propulsion_energy(r.t, r.thrust, r.u)))
    return rows


def energy_table(rows: Sequence[Table8Row]) -> str:
    """Fig. 15's numbers as a Markdown table."""
    out = ["| method | fin energy int delta^T delta dt (rad^2 s) | propulsion energy int abs(X_T u) dt (J) |",
           "|---|---|---|"]
    for r in rows:
        out.append(f"| {r.label} | {r.fin_energy:.4f} | {r.propulsion_energy:.1f} |")
    return "\n".join(out)


def _g(x: float | None) -> str:
    return "-" if x is None else f"{x:.4g}"


def format_table8(rows: Sequence[Table8Row], window: tuple[float, float] = WINDOW) -> str:
    """Table 8 as Markdown: one column per method, 'ours / paper' in each cell."""
    head = "| " + f"{window[0]:g}-{window[1]:g} s, ours / paper" + " | " + " | ".join(r.label for r in rows) + " |"
    out = [head, "|---" * (len(rows) + 1) + "|"]
    for ci, ch in enumerate(SEED002_CHANNELS):
        for metric in ("MAE", "VAR"):
            cells = []
            for r in rows:
                ours = (r.mae if metric == "MAE" else r.var)[ci]
                cells.append(f"{ours:.4g} / {_g(r.paper(metric, ch))}")
            out.append(f"| {metric}({ch}) | " + " | ".join(cells) + " |")
    return "\n".join(out)


def _order(runs: Sequence[RunArrays]) -> list[RunArrays]:
    rank = {label: i for i, label in enumerate(SEED002_METHODS)}
    return sorted(runs, key=lambda r: rank.get(r.label, len(rank)))


def write_energy_plot(rows: Sequence[Table8Row], path: str | Path) -> Path:
    """Bar plot like Fig. 15 (two panels: fins, propulsion)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    labels = [r.label for r in rows]
    x = np.arange(len(rows))
    for ax, values, title, unit in (
            (axes[0], [r.fin_energy for r in rows], "X-rudder", "int delta^T delta dt (rad^2 s)"),
            (axes[1], [r.propulsion_energy for r in rows], "propeller", "int |X_T u| dt (J)")):
        bars = ax.bar(x, values, color=["C3", "C0", "C1", "C2", "C4"][: len(rows)])
        ax.set_xticks(x, labels, rotation=20, fontsize=8)
        ax.set_title(f"{title} energy (Fig. 15)")
        ax.set_ylabel(unit)
        for b, v in zip(bars, values):
            ax.annotate(f"{v:.4g}", (b.get_x() + b.get_width() / 2, v), ha="center", va="bottom", fontsize=7)
    fig.tight_layout()
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def write_surface_plot(runs: Sequence[RunArrays], path: str | Path, labels: Sequence[str] = ("proposed", "LOS+ISMC"),
                       ) -> Path | None:
    """Sliding surfaces s_u, s_q, s_r of the runs named in ``labels`` (Fig. 12); None if none has surfaces."""
    chosen = [r for r in runs if r.label in labels and r.surfaces is not None]
    if not chosen:
        return None
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for i, name in enumerate(("s_u (m/s)", "s_q (rad/s)", "s_r (rad/s)")):
        for r in chosen:
            axes[i].plot(r.t, r.surfaces[:, i], lw=0.8, label=r.label)  # type: ignore[index]
        axes[i].set_ylabel(name)
        axes[i].grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[0].set_title("sliding surfaces (Fig. 12)")
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def compare(runs: Sequence[RunArrays], out_dir: str | Path, *, window: tuple[float, float] = WINDOW) -> str:
    """Table 8 + energies (Markdown, also written to ``table8.md``) and the two PNGs in ``out_dir``."""
    runs = _order(runs)
    rows = table8(runs, window)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    text = (f"## Table 8 (Case 2)\n\n{format_table8(rows, window)}\n\n## Energy (Fig. 15, whole run)\n\n"
            f"{energy_table(rows)}\n")
    (out / "table8.md").write_text(text)
    write_energy_plot(rows, out / "energy.png")
    write_surface_plot(runs, out / "sliding_surfaces.png")
    return text


# --- front end 1: in-process runs ----------------------------------------------------------------

class _SurfaceRecorder:
    """Wraps a law core: passes ``step`` through and keeps (s_u, s_q, s_r) of every output."""

    def __init__(self, law: Any) -> None:
        self.law = law
        self.surfaces: list[tuple[float, float, float]] = []

    def step(self, stamp_ns: int, **inputs: Any) -> Any:
        out = self.law.step(stamp_ns, **inputs)
        self.surfaces.append((out.s_u, out.s_q, out.s_r))
        return out


def run_inprocess(scenario: str | Path, *, duration: float | None = None) -> RunArrays:
    """Run one scenario in process and return its arrays (errors recomputed from state and reference)."""
    from marine_tools.scenario import find_scenario
    from marine_tools.xauv_loop import XAUVLoop
    path = find_scenario(scenario)
    loop = XAUVLoop.from_file(path)
    recorder = _SurfaceRecorder(loop.controller)
    loop.controller = recorder
    rec = loop.run(duration)
    a = rec.arrays()
    t, state = a["t"], a["state"]
    refs = np.array([loop.reference.sample(float(ti)) for ti in t])
    e = serret_frenet_errors(state, refs[:, 0:3], refs[:, 3:6], refs[:, 6:9])
    method = str(loop.sections.get("controller", {}).get("method", "fttsmc"))
    return RunArrays(
        label=get_vehicle("xauv").method_label(method), t=t, errors=np.column_stack([e["x_e"], e["y_e"], e["z_e"]]),
        fins=a["fins"], thrust=a["thrust"], u=state[:, 5], surfaces=np.asarray(recorder.surfaces),
        source=str(path),
    )


# --- front end 2: bags -----------------------------------------------------------------------------

def _replay_surfaces(path: str | Path, t_odom_ns: np.ndarray) -> tuple[np.ndarray | None, str]:
    """Recompute s_u, s_q, s_r by replaying the bag's controller core; (None, reason) if impossible."""
    import yaml

    from controller_nodes.xauv_laws import make_law
    from marine_bags import BagReader
    from marine_msgs_py import topics as T
    from marine_msgs_py.conversions import (
        frd_from_twist_stamped,
        frd_from_wrench_stamped,
        ns_from_time,
        state5_from_odometry,
    )
    from marine_msgs_py.parameters import flatten_parameters
    with BagReader(path) as bag:
        text = bag.custom_data.get("marine.scenario", "")
        tree = yaml.safe_load(text) if text else None
        if not isinstance(tree, dict) or "controller" not in tree:
            return None, "no scenario with a controller section in the bag metadata"
        needed = (T.ODOM, T.GUIDANCE_COMMAND, T.GUIDANCE_COMMAND_RATE, T.DISTURBANCE_ESTIMATE)
        missing = [tp for tp in needed if tp not in bag.topics and "/" + tp not in bag.topics]
        if missing:
            return None, f"topics {missing} not recorded"
        params = flatten_parameters((tree["controller"] or {}).get("ros__parameters", {}))
        law = make_law(str(params.get("method", "fttsmc")), params)
        rows: dict[int, dict[str, Any]] = {}
        for m, msg in bag.deserialized(needed):
            stamp = ns_from_time(msg.header.stamp)
            slot = rows.setdefault(stamp, {})
            if m.topic == bag.resolve(T.ODOM):
                slot["state"] = state5_from_odometry(msg)
            elif m.topic == bag.resolve(T.DISTURBANCE_ESTIMATE):
                f, tq = frd_from_wrench_stamped(msg)
                slot["estimate"] = (f[0], tq[1], tq[2])
            else:
                lin, ang = frd_from_twist_stamped(msg)
                key = "command" if m.topic == bag.resolve(T.GUIDANCE_COMMAND) else "rates"
                slot[key] = (lin[0], ang[1], ang[2])
    surfaces = {}
    for stamp in sorted(rows):
        slot = rows[stamp]
        if len(slot) == 4:
            out = law.step(stamp, state=slot["state"], command=slot["command"], command_rates=slot["rates"],
                           estimate_forces=slot["estimate"])
            if not (hasattr(out, "s_u") and hasattr(out, "s_q") and hasattr(out, "s_r")):
                return None, f"method {params.get('method', 'fttsmc')!r} has no sliding surfaces s_u, s_q, s_r"
            surfaces[stamp] = (out.s_u, out.s_q, out.s_r)
    if not surfaces:
        return None, "no stamp with all four controller inputs"
    s = np.array([surfaces.get(int(k), (np.nan, np.nan, np.nan)) for k in t_odom_ns])
    return s, f"replayed {len(surfaces)} controller steps"


def run_from_bag(path: str | Path) -> RunArrays:
    """Arrays of one bag (``odom``, ``reference``, ``actuators/applied``; surfaces by replay)."""
    from marine_tools.eval_cli import load_run
    run = load_run(path)
    e = serret_frenet_errors(run.state, run.ref_eta[:, 0:3], run.ref_vel)
    if "fins" not in run.applied or "thrust" not in run.applied:
        msg = f"{path}: no 'actuators/applied' fins and propeller (needed for the energies)"
        raise ValueError(msg)

    def at_odom(series: Any) -> np.ndarray:
        vals = np.asarray(series.values, dtype=float).reshape(len(series.t), -1)
        return np.column_stack([np.interp(run.t, series.t, vals[:, j]) for j in range(vals.shape[1])])

    fins = at_odom(run.applied["fins"])
    thrust = at_odom(run.applied["thrust"])[:, 0]
    base_ns = None
    surfaces, note = None, ""
    try:
        from marine_bags import BagReader
        from marine_msgs_py import topics as T
        with BagReader(path) as bag:
            stamps = np.asarray([msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
                                 for _, msg in bag.read_topic(T.ODOM)], dtype=np.int64)
        stamps.sort()
        base_ns = stamps[0]
        t_ns = base_ns + np.round(run.t * 1e9).astype(np.int64)
        surfaces, note = _replay_surfaces(path, t_ns)
        if surfaces is not None and np.isnan(surfaces).any():
            surfaces = np.nan_to_num(surfaces, nan=0.0)
            note += " (stamps without all inputs set to 0)"
    except Exception as exc:  # noqa: BLE001 - the table and energies do not need the surfaces
        surfaces, note = None, f"replay failed: {type(exc).__name__}: {exc}"
    print(f"{path}: sliding surfaces: {note}")
    return RunArrays(label=run.method, t=run.t, errors=np.column_stack([e["x_e"], e["y_e"], e["z_e"]]),
                     fins=fins, thrust=thrust, u=run.state[:, 5], surfaces=surfaces, source=str(path))


def main(argv: Sequence[str] | None = None) -> int:
    """``marine-compare [--inprocess] RUN... [--out DIR]``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="bag directories, or scenario names/files with --inprocess")
    parser.add_argument("--inprocess", action="store_true", help="run the scenarios in process instead of reading bags")
    parser.add_argument("--duration", type=float, default=None,
                        help="in-process run length (s; default the scenario's)")
    parser.add_argument("--out", default="reports/compare",
                        help="output directory (table8.md, energy.png, sliding_surfaces.png)")
    args = parser.parse_args(argv)
    if args.inprocess:
        runs = [run_inprocess(s, duration=args.duration) for s in args.runs]
    else:
        runs = [run_from_bag(b) for b in args.runs]
    print(compare(runs, args.out))
    print(f"written to {args.out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
