"""The compiled build (setup.py with ``MARINE_MYPYC=1``, marine_msgs_py/build_info.py): the modules marked
``# mypyc: compile`` are the compiled set, an installed compiled build records the same floats as the pure
modules of this checkout in an in-process run of one scenario per vehicle, and ``marine --version`` names
the compiled modules.

The build is decided when the wheel is built (README.md, scripts/setup.sh): an editable install runs the
pure modules, so there the comparison of the two builds has nothing to compare and is skipped.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import runpy
import subprocess
import sys
import textwrap
from importlib import metadata
from pathlib import Path

import pytest
import setuptools

from marine_msgs_py import build_info

ROOT = Path(__file__).resolve().parents[1]
MARKER = "# mypyc: compile"

#: Hashes every float (and stamp) of the record of one short in-process run of the default scenario of
#: each registered vehicle, its golden-bag length: ``record_hashes()`` -> {vehicle: SHA-256}.  Run by the
#: installed package in a child (``python -P``) and by this checkout in the test's process.
HASHES = textwrap.dedent("""
    import hashlib, struct
    import numpy as np
    from marine_msgs_py.registry import get_vehicle, known_vehicles
    from marine_tools.runner import run_scenario

    def feed(digest, value):
        if isinstance(value, np.ndarray):
            value = value.tolist()
        if isinstance(value, bool):
            digest.update(b"T" if value else b"F")
        elif isinstance(value, int):
            digest.update(b"i" + struct.pack("<q", value))
        elif isinstance(value, float):
            digest.update(b"d" + struct.pack("<d", value))
        elif value is None:
            digest.update(b"N")
        elif isinstance(value, str):
            digest.update(b"s" + value.encode() + b"\\0")
        elif isinstance(value, (tuple, list)):
            digest.update(b"(" + struct.pack("<q", len(value)))
            for item in value:
                feed(digest, item)
        else:
            raise TypeError(f"no float of {type(value).__name__} {value!r} is hashed")

    def record_hashes():
        out = {}
        for vehicle in known_vehicles():
            spec = get_vehicle(vehicle)
            record = run_scenario(spec.default_scenario, duration=spec.golden_duration)
            digest = hashlib.sha256()
            for topic in sorted(record.topics):
                series = record.topics[topic]
                digest.update(topic.encode() + b"\\0")
                feed(digest, series.stamps)
                feed(digest, series.values)
            out[vehicle] = digest.hexdigest()
        return out
""")

#: The child: the hashes, the compiled modules it ran and every project module it imported.
CHILD = HASHES + textwrap.dedent("""
    import json, sys
    from marine_msgs_py.build_info import PROJECT_PACKAGES, compiled_modules
    hashes = record_hashes()
    imported = sorted(n for n in sys.modules if n.partition(".")[0] in PROJECT_PACKAGES)
    print(json.dumps({"hashes": hashes, "compiled": list(compiled_modules()), "imported": imported,
                      "sources": sys.modules["marine_msgs_py"].__file__}))
""")


def marked_modules() -> list[str]:
    """The modules of the project's packages with a line starting ``# mypyc: compile``, sorted (read here, not
    by setup.py)."""
    found = []
    for package in build_info.PROJECT_PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            if any(line.startswith(MARKER) for line in path.read_text().splitlines()):
                found.append(".".join(path.relative_to(ROOT).with_suffix("").parts))
    return sorted(found)


def setup_marked(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """What setup.py's ``marked()`` compiles with MARINE_MYPYC=1, as module names (setup.py run without
    building anything: its ``setup()`` call is replaced, the switch left off)."""
    monkeypatch.delenv("MARINE_MYPYC", raising=False)
    monkeypatch.setattr(setuptools, "setup", lambda **kwargs: None)
    monkeypatch.setattr(sys, "path", list(sys.path))       # setup.py puts the checkout first
    namespace = runpy.run_path(str(ROOT / "setup.py"), run_name="setup")
    assert namespace["COMPILED"] == []                     # without the switch: nothing compiled
    return sorted(p.removesuffix(".py").replace("/", ".") for p in namespace["marked"]())


def installed_compiled() -> tuple[str, ...]:
    """The COMPILED modules of the installed distribution's build record (() for a pure or editable install)."""
    return tuple(build_info.installed_build().get("COMPILED", ()))   # type: ignore[arg-type]


def test_the_marked_modules_are_the_compiled_set_and_each_exists(monkeypatch: pytest.MonkeyPatch) -> None:
    marked = marked_modules()
    assert marked == setup_marked(monkeypatch)
    assert {"marine_vehicles.xauv.plant", "marine_vehicles.rov5.plant", "controller_nodes.ndo"} <= set(marked)
    for name in marked:
        spec = importlib.util.find_spec(name)
        assert spec is not None and spec.origin is not None, name
        source = ROOT / Path(*name.split(".")).with_suffix(".py")
        assert source.is_file(), name
        lines = source.read_text().splitlines()
        marker = next(i for i, line in enumerate(lines) if line.startswith(MARKER))
        imports = [i for i, line in enumerate(lines) if re.match(r"(from \S+ )?import ", line)]
        assert not imports or marker > max(imports), f"{name}: the marker comes after its imports"
    compiled = installed_compiled()
    if compiled:      # a compiled install: it compiled exactly these, each an extension module of the wheel
        assert list(compiled) == marked
        wheel = next(d for d in metadata.distributions(name=build_info.DISTRIBUTION)   # not a checkout's egg-info
                     if Path(str(d.locate_file("marine_msgs_py/_build.py"))).is_file())
        files = {str(f) for f in wheel.files or ()}
        for name in compiled:
            stem = "/".join(name.split("."))
            assert any(f.startswith(stem + ".") and f.endswith((".so", ".pyd")) for f in files), name


def _child_environment() -> dict[str, str]:
    """This environment without a PYTHONPATH: the child imports the installed package."""
    return {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}


def checkout_hashes() -> dict[str, str]:
    """:data:`HASHES` from this checkout's pure modules: in this process when it imports them (``python -m
    pytest`` from the checkout, scripts/test.sh), else in a child that imports the checkout first."""
    import marine_msgs_py

    if _in_checkout(marine_msgs_py.__file__):
        namespace: dict[str, object] = {}
        exec(HASHES, namespace)                                     # the code above
        hashes: dict[str, str] = namespace["record_hashes"]()      # type: ignore[operator]
        assert build_info.compiled_modules() == ()                  # the checkout holds no extension module
        return hashes
    code = HASHES + "import json, sys\nfrom marine_msgs_py.build_info import compiled_modules\n" \
        "print(json.dumps([record_hashes(), list(compiled_modules())]))"
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env={**_child_environment(), "PYTHONPATH": str(ROOT)},
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    hashes, compiled = json.loads(proc.stdout.splitlines()[-1])
    assert compiled == []
    return hashes


def _in_checkout(path: str) -> bool:
    """True if ``path`` is a source of this checkout (not of an install, even one in the checkout's .venv)."""
    resolved = Path(path).resolve()
    return resolved.is_relative_to(ROOT) and "site-packages" not in resolved.parts


def test_the_compiled_build_records_the_same_floats_as_the_pure_modules() -> None:
    compiled = installed_compiled()
    if not compiled:
        pytest.skip("the installed distribution is not a compiled build (editable or pure install): "
                    "install one with 'MARINE_MYPYC=1 pip install --no-build-isolation --no-deps .' (scripts/setup.sh)")
    proc = subprocess.run([sys.executable, "-P", "-c", CHILD], cwd=ROOT, env=_child_environment(),
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    child = json.loads(proc.stdout.splitlines()[-1])
    assert not _in_checkout(child["sources"])                                 # the installed package ran
    ran = child["compiled"]
    assert ran == sorted(set(compiled) & set(child["imported"]))                # every compiled one it imported
    assert {"marine_vehicles.xauv.plant", "marine_vehicles.rov5.plant", "controller_nodes.ndo"} <= set(ran)
    expected = checkout_hashes()
    assert child["hashes"] == expected
    assert len(set(expected.values())) == len(expected)                         # the runs differ: the hash sees them


def test_marine_version_names_the_compiled_modules() -> None:
    marine = Path(sys.executable).parent / "marine"
    proc = subprocess.run([str(marine), "--version"], cwd=ROOT, env=_child_environment(), capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    line = proc.stdout.strip()
    assert line.startswith(f"marine ({build_info.DISTRIBUTION} {build_info.package_version()}, Python ")
    named = re.fullmatch(r".*; compiled modules: (?:none|\d+ of the \d+ loaded \((.*)\))", line)
    assert named is not None, line
    compiled = installed_compiled()
    if not compiled:
        assert line.endswith("compiled modules: none")
    else:
        assert named.group(1) is not None and named.group(1).split(", ") == list(compiled), line


def test_a_node_logs_which_of_its_modules_run_compiled(capfd: pytest.CaptureFixture[str]) -> None:
    from marine_msgs_py.build_info import compiled_modules
    from marine_msgs_py.node_base import MarineNode, run_node

    assert run_node(lambda: MarineNode("build_probe", ()), [], spin=lambda node: 0) == 0
    line = next(ln for ln in capfd.readouterr().err.splitlines() if "build_probe (marine-robust-control" in ln)
    compiled = compiled_modules()
    assert line.endswith("compiled modules: none") if not compiled else all(m in line for m in compiled)
