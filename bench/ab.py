"""A/B benchmarks in one run: the same measuring script against two code trees of this repository.

A bench script that supports ``--json`` prints its figures as one JSON object on its last stdout
line.  :func:`measure` runs it with ``PYTHONPATH`` set to a code tree, so every project import
resolves to that tree while the measuring code stays the same; :func:`revision_tree` exports a git
revision (``git archive``) to a cached directory to serve as the baseline tree.  Interleaving the
two sides in pairs (:func:`interleaved`) keeps this VM's drifting speed out of the ratio.

    from ab import interleaved, print_pairs
    pairs = interleaved(Path(__file__), ["--duration", "30"], baseline="ef4ef2f", pairs=3)

Only scripts whose imports exist in both trees can be compared; the new side is the working tree
the script sits in.  Both sides import the project from a source tree, i.e. as pure Python (a compiled
build is an installed wheel: README.md, "Compiled build"), so a revision A/B compares code, not builds.
Baseline :data:`PURE` compares builds instead: this tree's sources against what the venv has installed
(the compiled wheel after ``scripts/setup.sh``; the same sources again in an editable install).

:func:`simultaneous` compares two *installed* projects (each side a Python whose environment holds one, e.g. the
compiled wheel of another revision) by running both at once, each pinned to its own CPU and the CPUs swapped
every round: on this shared VM the speed drifts by tens of percent within minutes, and two runs side by side see
the same drift, so their ratio is far steadier than that of runs one after the other (six lock-step processes of
``xauv_case2``, the same two builds on the same day: per-round ratios 0.53-1.77 in sequence, 1.06-1.33 side by side;
bench/results/bench_lockstep.md).
"""

from __future__ import annotations

import functools
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CACHE = Path(tempfile.gettempdir()) / "marine_ab_trees"

__all__ = ["PURE", "REPO", "Side", "interleaved", "measure", "print_pairs", "revision_tree", "simultaneous"]


def revision_tree(ref: str, repo: Path = REPO) -> Path:
    """The files of git revision ``ref`` of ``repo`` in a cached directory (exported once per commit)."""
    sha = subprocess.run(["git", "-C", str(repo), "rev-parse", "--verify", f"{ref}^{{commit}}"],
                         check=True, capture_output=True, text=True).stdout.strip()
    tree = CACHE / sha
    if not (tree / ".complete").exists():
        tree.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile() as archive:
            subprocess.run(["git", "-C", str(repo), "archive", "--format=tar", sha], check=True, stdout=archive)
            archive.seek(0)
            with tarfile.open(fileobj=archive) as tar:
                tar.extractall(tree, filter="data")
        (tree / ".complete").write_text(sha + "\n")
    return tree


def measure(script: Path, args: Sequence[str], tree: Path | None, env: dict[str, str] | None = None, *,
            python: str = sys.executable) -> dict[str, float]:
    """Run ``script *args --json`` with ``python`` and the project imported from ``tree`` (None: the
    installed project, ``PYTHONPATH`` cleared); its last stdout line, parsed (``python``: the environment
    whose node executables the tree's launcher starts)."""
    run_env = dict(os.environ if env is None else env)
    if tree is None:   # the installed project, from a directory with no source tree (no checkout on the path)
        run_env.pop("PYTHONPATH", None)
        cwd = Path(tempfile.gettempdir())
    else:
        src = tree / "src"                    # the layout before the flat one kept the packages there
        run_env["PYTHONPATH"] = str(src if (src / "marine_msgs_py").is_dir() else tree)
        cwd = tree
    proc = subprocess.run([python, str(script), *args, "--json"], cwd=cwd, env=run_env,
                          capture_output=True, text=True)
    return _figures(script, tree, proc.returncode, proc.stdout, proc.stderr)


def _figures(script: Path, where: object, returncode: int, stdout: str, stderr: str) -> dict[str, float]:
    """The figures of one bench run (its last stdout line, JSON); RuntimeError if it failed or printed nothing."""
    if returncode != 0:
        raise RuntimeError(f"{script.name} on {where} failed ({returncode}):\n{stderr[-2000:]}")
    lines = [line for line in stdout.splitlines() if line.strip()]
    if not lines:
        raise RuntimeError(f"{script.name} on {where} printed nothing")
    figures: dict[str, float] = json.loads(lines[-1])
    return figures


@dataclass(frozen=True)
class Side:
    """One side of :func:`simultaneous`: ``python`` of an environment with the project installed, and the
    variables its runs add to the environment (e.g. a revision's switch for its compiled build)."""

    python: str
    env: Mapping[str, str] = field(default_factory=dict)


def simultaneous(script: Path, args: Sequence[str], baseline: Side, new: Side, *, rounds: int,
                 domain_id: int = 80, first_round: int = 0) -> list[tuple[dict[str, float], dict[str, float]]]:
    """``rounds`` (baseline, new) measurements of ``script *args --json``, the two sides started together, each
    pinned with its children to one of the first two CPUs (swapped every round, counted from ``first_round``:
    the baseline on the first CPU in even rounds), each on its own ROS domain (``domain_id`` + 0, 1); both run
    the installed project from a directory with no source tree."""
    cpus = sorted(os.sched_getaffinity(0))[:2]
    if len(cpus) < 2:
        msg = "a simultaneous A/B needs two CPUs"
        raise RuntimeError(msg)
    results = []
    for k in range(first_round, first_round + rounds):
        procs = []
        for i, side in enumerate((baseline, new)):
            cpu = cpus[(i + k) % 2]
            env = {**os.environ, **side.env, "ROS_DOMAIN_ID": str(domain_id + i),
                   "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
            env.pop("PYTHONPATH", None)
            procs.append(subprocess.Popen([side.python, str(script), *args, "--json"], cwd=tempfile.gettempdir(),
                                          env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                          preexec_fn=functools.partial(os.sched_setaffinity, 0, {cpu})))
        outputs = [(p, *p.communicate()) for p in procs]
        base, new_figures = (_figures(script, side.python, p.returncode, out, err)
                             for (p, out, err), side in zip(outputs, (baseline, new), strict=True))
        results.append((base, new_figures))
    return results


PURE = "pure"
"""The baseline name that means: this tree's sources (pure Python), against the installed project as the
new side (the compiled wheel when the venv holds one)."""


def interleaved(script: Path, args: Sequence[str], *, baseline: str, pairs: int,
                new_tree: Path = REPO) -> list[tuple[dict[str, float], dict[str, float]]]:
    """``pairs`` (baseline, new) measurements, alternating which side runs first; ``baseline`` is a git
    revision or :data:`PURE`."""
    base_tree: Path | None
    new_side: Path | None
    base_tree, new_side = (new_tree, None) if baseline == PURE else (revision_tree(baseline), new_tree)
    results = []
    for k in range(pairs):
        if k % 2 == 0:
            base = measure(script, args, base_tree)
            new = measure(script, args, new_side)
        else:
            new = measure(script, args, new_side)
            base = measure(script, args, base_tree)
        results.append((base, new))
    return results


def print_pairs(title: str, pairs: list[tuple[dict[str, float], dict[str, float]]], baseline: str) -> None:
    """Each figure's per-pair values side by side, the median of each side and the median ratio."""
    print(f"{title}: baseline {baseline} vs this tree, {len(pairs)} interleaved pairs")
    for key in pairs[0][0]:
        if key not in pairs[0][1]:
            continue
        base = [b[key] for b, _ in pairs]
        new = [n[key] for _, n in pairs]
        ratios = [b / n for b, n in zip(base, new, strict=True) if n]
        ratio = f"{statistics.median(ratios):6.2f}x" if ratios else "   n/a"
        print(f"  {key:40s} baseline {statistics.median(base):12.4g}  new {statistics.median(new):12.4g}  "
              f"baseline/new {ratio}  pairs: " + " ".join(f"{b:.4g}/{n:.4g}" for b, n in zip(base, new, strict=True)))
