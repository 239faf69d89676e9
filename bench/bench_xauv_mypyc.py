"""What mypyc-compiling the XAUV plant, allocator and frame cores would buy (issue 19); nothing uses that build.

    python bench/bench_xauv_mypyc.py [--pairs 4] [--duration 30] [--keep DIR]

The script exports this repository's HEAD (``git archive``) to a temporary tree. It compiles
:data:`MODULES` there with mypyc, which ships with mypy and needs gcc and the Python headers (a few
minutes on the project VM). Then it checks that every in-process XAUV scenario records the same
floats in both trees: a SHA-256 over the IEEE bits of the whole ``LoopRecord`` of 20 s. Last, it runs
``bench_xauv_loop.py`` on the compiled tree and on this one, in interleaved pairs at nice 5. The
observer, FTTSMC, guidance and reference modules are left out: mypyc takes the ``PARAMETERS``
class attribute of their config dataclasses for a field, and the import fails.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import shutil
import statistics
import struct
import subprocess
import sys
import tarfile
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from ab import REPO, measure, print_pairs

MODULES = (
    "marine_vehicles/xauv/model.py", "marine_vehicles/xauv/plant.py", "allocator_node/xauv_box_qp.py",
    "allocator_node/xauv_allocation.py", "marine_msgs_py/serret_frenet.py", "marine_msgs_py/frames.py",
)
SCENARIOS = ("xauv_case1_1", "xauv_case1_2", "xauv_case1_3", "xauv_case1_4", "xauv_case2",
             "xauv_case2_backstepping", "xauv_case2_fpid", "xauv_case2_ismc", "xauv_case2_no_observer")


def record_hashes(duration: float) -> dict[str, str]:
    """Per scenario, the SHA-256 of every float the in-process loop records over ``duration`` s."""
    from marine_tools.xauv_loop import XAUVLoop

    def floats(value: Any) -> Iterator[float]:
        if isinstance(value, (tuple, list)):
            for item in value:
                yield from floats(item)
        elif value is not None:
            yield float(value)

    out = {}
    for name in SCENARIOS:
        rec = XAUVLoop.from_file(name).run(duration)
        digest = hashlib.sha256()
        for field in rec.__dataclass_fields__:
            for x in floats(getattr(rec, field)):
                digest.update(struct.pack("<d", x))
        out[name] = digest.hexdigest()
    return out


def compiled_tree(target: Path) -> Path:
    """HEAD exported to ``target`` with :data:`MODULES` compiled in place by mypyc."""
    with tempfile.TemporaryFile() as archive:
        subprocess.run(["git", "-C", str(REPO), "archive", "--format=tar", "HEAD"], check=True, stdout=archive)
        archive.seek(0)
        with tarfile.open(fileobj=archive) as tar:
            tar.extractall(target, filter="data")
    mypyc = Path(sys.executable).with_name("mypyc")
    env = {**os.environ, "PYTHONPATH": str(target)}
    proc = subprocess.run([str(mypyc), "--ignore-missing-imports", *MODULES], cwd=target, env=env,
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"mypyc failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-2000:]}")
    return target


def hashes_of(tree: Path, duration: float) -> dict[str, str]:
    """:func:`record_hashes` run with the project imported from ``tree``."""
    code = f"import sys; sys.path.insert(0, {str(Path(__file__).parent)!r}); import bench_xauv_mypyc as b; " \
           f"print(repr(b.record_hashes({duration!r})))"
    out = subprocess.run([sys.executable, "-c", code], cwd=tree, env={**os.environ, "PYTHONPATH": str(tree)},
                         check=True, capture_output=True, text=True).stdout
    result: dict[str, str] = eval(out.strip().splitlines()[-1])   # our own repr of a str -> str dict
    return result


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=4, help="interleaved pairs (default 4)")
    parser.add_argument("--duration", type=float, default=30.0, help="simulated seconds per measurement")
    parser.add_argument("--keep", type=Path, default=None, help="build the compiled tree here and keep it")
    args = parser.parse_args(argv)
    target = args.keep or Path(tempfile.mkdtemp(prefix="xauv_mypyc_"))
    try:
        tree = compiled_tree(target)
        same = hashes_of(tree, 20.0) == hashes_of(REPO, 20.0)
        print(f"recorded floats of {len(SCENARIOS)} XAUV scenarios over 20 s: "
              f"{'identical' if same else 'DIFFERENT'} in the compiled tree")
        os.nice(5)
        script = Path(__file__).with_name("bench_xauv_loop.py")
        loop_args = ["xauv_case2", "--duration", str(args.duration)]
        pairs = []
        for k in range(args.pairs):
            sides = (REPO, tree) if k % 2 == 0 else (tree, REPO)
            got = {side: measure(script, loop_args, side) for side in sides}
            pairs.append((got[REPO], got[tree]))
        print_pairs(f"in-process XAUV loop, xauv_case2, {args.duration:g} s, pure Python (baseline) vs mypyc "
                    f"({', '.join(MODULES)})", pairs, "HEAD pure")
        ratios = [b["us_per_step_median"] / n["us_per_step_median"] for b, n in pairs]
        print(f"  median step ratio pure/mypyc {statistics.median(ratios):.2f}x "
              f"(pairs {min(ratios):.2f}x .. {max(ratios):.2f}x)")
    finally:
        if args.keep is None:
            shutil.rmtree(target, ignore_errors=True)


if __name__ == "__main__":
    main()
