"""Campaign summary: per-method success rate and metric percentiles, ranking across draws, the
failing runs (each written out as a scenario file that re-runs it), and plots.

Ranking: within each draw (and grid point) the methods that finished are ranked by the objective
(1 = lowest); a method that failed or errored ranks last in that draw.  The table gives the mean
rank and the number of draws each method won, so "which method holds up best" is answered over
paired draws (every method sees the same disturbances), not over one run.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from marine_tools.campaign.results import is_number
from marine_tools.campaign.runners import merged_scenario
from marine_tools.campaign.spec import CampaignSpec, Run

__all__ = ["PERCENTILES", "format_summary", "plot_campaign", "ranking", "write_failing_scenarios"]

PERCENTILES = (5, 25, 50, 75, 95)


def _fmt(x: float) -> str:
    return f"{x:.4g}" if is_number(x) else "-"


def _group_key(row: Mapping[str, Any], spec: CampaignSpec) -> tuple[Any, ...]:
    return (row["draw"], *(str(row[g]) for g in spec.grid))


def ranking(rows: Sequence[Mapping[str, Any]], spec: CampaignSpec) -> dict[str, dict[str, float]]:
    """method -> {"mean_rank", "wins", "draws"} over the draws in which every method has a row."""
    methods = list(spec.methods)
    groups: dict[tuple[Any, ...], dict[str, Mapping[str, Any]]] = defaultdict(dict)
    for row in rows:
        groups[_group_key(row, spec)][row["method"]] = row
    ranks: dict[str, list[float]] = {m: [] for m in methods}
    wins = dict.fromkeys(methods, 0)
    for group in groups.values():
        if len(group) != len(methods):
            continue

        def key(m: str, group: Mapping[str, Mapping[str, Any]] = group) -> tuple[int, float]:
            row = group[m]
            value: Any = row.get(spec.objective)
            return (0, float(value)) if row["success"] and is_number(value) else (1, 0.0)

        order = sorted(methods, key=key)
        for rank, m in enumerate(order, start=1):
            ranks[m].append(float(rank) if key(m)[0] == 0 else float(len(methods)))
        if key(order[0])[0] == 0:
            wins[order[0]] += 1
    return {m: {"mean_rank": float(np.mean(r)) if r else math.nan, "wins": wins[m], "draws": len(r)}
            for m, r in ranks.items()}


def _failure_reason(row: Mapping[str, Any], spec: CampaignSpec) -> str:
    if row.get("error"):
        return str(row["error"])
    broken = []
    for metric, (op, bound) in spec.success.items():
        value: Any = row.get(metric)
        if not is_number(value) or (value >= bound if op == "below" else value <= bound):
            broken.append(f"{metric} = {_fmt(value)} not {op} {bound:g}")
    return "; ".join(broken)


def format_summary(rows: Sequence[Mapping[str, Any]], spec: CampaignSpec, *, max_failures: int = 40) -> str:
    """The text summary: success rates, percentiles per method and metric, ranking, failing runs."""
    lines = [f"campaign {spec.name}: {len(rows)} runs of {spec.total_runs} "
             f"({spec.draws} draws x {len(spec.grid_points)} grid points x {len(spec.methods)} methods)"]
    by_method: dict[str, list[Mapping[str, Any]]] = defaultdict(list)
    for row in rows:
        by_method[row["method"]].append(row)
    criteria = ", ".join(f"{m} {op} {b:g}" for m, (op, b) in spec.success.items()) or "finished without error"
    lines.append(f"\nsuccess ({criteria}):")
    lines.append(f"{'method':<16}{'runs':>6}{'errors':>8}{'success':>10}{'rate':>8}")
    for method in spec.methods:
        group = by_method.get(method, [])
        errors = sum(1 for r in group if r.get("error"))
        ok = sum(1 for r in group if r["success"])
        rate = ok / len(group) if group else math.nan
        lines.append(f"{method:<16}{len(group):>6}{errors:>8}{ok:>10}{rate:>8.1%}")
    lines.append(f"\npercentiles over the finished runs ({', '.join(f'p{p}' for p in PERCENTILES)}, max):")
    lines.append(f"{'metric':<22}{'method':<16}" + "".join(f"{'p' + str(p):>11}" for p in PERCENTILES)
                 + f"{'max':>11}")
    for metric in spec.metrics:
        for method in spec.methods:
            values = np.array([r[metric] for r in by_method.get(method, []) if is_number(r.get(metric))])
            cells = ([_fmt(float(v)) for v in np.percentile(values, PERCENTILES)] + [_fmt(float(values.max()))]
                     if values.size else ["-"] * (len(PERCENTILES) + 1))
            lines.append(f"{metric:<22}{method:<16}" + "".join(f"{c:>11}" for c in cells))
    lines.append(f"\nranking by {spec.objective} within each draw (failed runs rank last):")
    for method, r in sorted(ranking(rows, spec).items(), key=lambda kv: kv[1]["mean_rank"]):
        lines.append(f"{method:<16} mean rank {r['mean_rank']:.2f}, best in {r['wins']} of {r['draws']} draws")
    failing = [r for r in rows if not r["success"]]
    lines.append(f"\nfailing runs: {len(failing)}" + (" (scenario files in failing/)" if failing else ""))
    for row in failing[:max_failures]:
        drawn = ", ".join(f"{v} = {_fmt(row[v]) if is_number(row[v]) else row[v]}" for v in spec.variables)
        lines.append(f"  run {row['run']} {row['method']} (draw {row['draw']}; {drawn}): "
                     f"{_failure_reason(row, spec)}")
    if len(failing) > max_failures:
        lines.append(f"  ... and {len(failing) - max_failures} more (results.csv, column 'success')")
    return "\n".join(lines)


def write_failing_scenarios(rows: Sequence[Mapping[str, Any]], runs: Mapping[int, Run], spec: CampaignSpec,
                            out: Path) -> list[Path]:
    """For every failing row: ``out/failing/run_<index>_<method>.yaml``, the run's scenario (base with the
    run's overrides, :func:`~marine_tools.campaign.runners.merged_scenario`) in ROS params-file layout,
    which re-runs it with ``marine-run`` or the in-process runner."""
    paths = []
    for row in rows:
        if row["success"] or row["run"] not in runs:
            continue
        run = runs[row["run"]]
        scenario = merged_scenario(run)
        tree: dict[str, dict[str, Any]] = {section: {"ros__parameters": dict(body)}
                                           for section, body in scenario.sections.items()}
        meta = tree["scenario"]["ros__parameters"]
        meta["name"] = scenario.name
        meta["description"] = f"campaign {spec.name} run {run.index} (draw {run.draw}, {run.method}): " \
                              f"{_failure_reason(row, spec)}"
        path = out / "failing" / f"run_{run.index:05d}_{run.method}.yaml"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(yaml.safe_dump(tree, sort_keys=False))
        paths.append(path)
    return paths


def plot_campaign(rows: Sequence[Mapping[str, Any]], spec: CampaignSpec, out: Path) -> list[Path]:
    """``distributions.png`` (each metric per method) and ``worst_cases.png`` (the objective against each
    random variable, the worst runs of each method labelled with their run index)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    methods = list(spec.methods)
    done = [r for r in rows if not r.get("error")]
    paths = []
    n = len(spec.metrics)
    cols = min(3, n)
    fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(5 * cols, 3.2 * ((n + cols - 1) // cols)),
                             squeeze=False)
    for ax, metric in zip(axes.flat, spec.metrics):
        data = [[r[metric] for r in done if r["method"] == m and is_number(r[metric])] for m in methods]
        ax.boxplot([d if d else [math.nan] for d in data], tick_labels=methods, whis=(5, 95), showfliers=True)
        flat = [v for d in data for v in d]
        if flat and min(flat) > 0 and max(flat) / min(flat) > 100:
            ax.set_yscale("log")
        ax.set_title(metric, fontsize=9)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle(f"{spec.name}: distributions over {len(done)} finished runs (whiskers p5-p95)")
    fig.tight_layout()
    paths.append(out / "distributions.png")
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)
    variables = list(spec.random) or list(spec.grid)
    if variables:
        cols = min(3, len(variables))
        nrows = (len(variables) + cols - 1) // cols
        fig, axes = plt.subplots(nrows, cols, figsize=(4.6 * cols, 3.2 * nrows), squeeze=False)
        for ax in list(axes.flat)[len(variables):]:
            ax.axis("off")
        for ax, var in zip(axes.flat, variables):
            for m in methods:
                pts = [(r[var], r[spec.objective], r["run"]) for r in done
                       if r["method"] == m and is_number(r[var]) and is_number(r[spec.objective])]
                if not pts:
                    continue
                x, y, idx = zip(*pts)
                ax.scatter(x, y, s=8, label=m)
                for k in np.argsort(y)[-2:]:
                    ax.annotate(str(idx[k]), (x[k], y[k]), fontsize=6)
            ax.set_xlabel(var)
            ax.set_ylabel(spec.objective)
            ax.set_yscale("log")
        axes.flat[0].legend(fontsize=7)
        fig.suptitle(f"{spec.name}: {spec.objective} against the drawn variables (worst runs labelled)")
        fig.tight_layout()
        paths.append(out / "worst_cases.png")
        fig.savefig(paths[-1], dpi=110)
        plt.close(fig)
    return paths
