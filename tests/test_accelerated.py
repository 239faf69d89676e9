"""The compiled build (marine_msgs_py.accelerated, issue 19): the same floats as the pure-Python
modules on every XAUV and seed 004 in-process scenario, never used when stale, all modules or none."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from marine_msgs_py import accelerated

ROOT = Path(__file__).resolve().parents[1]
XAUV_SCENARIOS = ("xauv_case1_1", "xauv_case1_2", "xauv_case1_3", "xauv_case1_4", "xauv_case2",
                  "xauv_case2_backstepping", "xauv_case2_fpid", "xauv_case2_ismc", "xauv_case2_no_observer")
ROV5_SCENARIOS = ("rov5_ndob", "rov5_bftsmc", "rov5_smc", "rov5_afsmc")

# Runs in a child: the SHA-256 of every float the in-process loop of each scenario records (XAUV
# 20 s, seed 004 10 s), which of MODULES came from the build and which were imported at all.
RECORD_HASHES = textwrap.dedent("""
    import hashlib, json, struct, sys
    import numpy as np
    from marine_tools.xauv_loop import XAUVLoop
    from marine_tools.rov5_loop import run_loop
    from marine_tools.scenario import load_scenario
    from marine_msgs_py import accelerated

    def floats(value):
        if isinstance(value, np.ndarray):
            yield from value.ravel().tolist()
        elif isinstance(value, (tuple, list)):
            for item in value:
                yield from floats(item)
        elif isinstance(value, (int, float)):
            yield float(value)

    def digest_of(record, fields):
        digest = hashlib.sha256()
        for field in fields:
            for x in floats(getattr(record, field)):
                digest.update(struct.pack("<d", x))
        return digest.hexdigest()

    xauv, rov5 = sys.argv[1].split(","), sys.argv[2].split(",")
    out = {name: digest_of(rec, rec.__dataclass_fields__) for name, rec in
           ((name, XAUVLoop.from_file(name).run(20.0)) for name in xauv)}
    out.update({name: digest_of(run_loop(load_scenario(name), duration=10.0),
                                ("t", "eta", "nu", "eta_r", "wrench", "estimate", "truth")) for name in rov5})
    print(json.dumps({"hashes": out, "compiled": accelerated.compiled_modules(),
                      "imported": [m for m in accelerated.MODULES if m in sys.modules]}))
""")


def child(code: str, *args: str, mode: str, directory: Path) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, accelerated.ENVIRONMENT: mode, accelerated.DIRECTORY_ENVIRONMENT: str(directory)}
    return subprocess.run([sys.executable, "-c", code, *args], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=300)


@pytest.fixture(scope="module")
def build_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A valid build: the project's own when it is valid (scripts/setup.sh makes it), else a fresh one."""
    own = accelerated.build_directory()
    if accelerated.check_build(own)[0] is not None:
        return own
    built = accelerated.build_once(tmp_path_factory.mktemp("accelerated") / "build")
    assert built is not None
    return built


def test_compiled_build_records_the_same_floats_as_pure_python(build_dir: Path) -> None:
    scenarios = (",".join(XAUV_SCENARIOS), ",".join(ROV5_SCENARIOS))
    compiled = child(RECORD_HASHES, *scenarios, mode="require", directory=build_dir)
    assert compiled.returncode == 0, compiled.stderr
    pure = child(RECORD_HASHES, *scenarios, mode="0", directory=build_dir)
    assert pure.returncode == 0, pure.stderr
    got, expected = json.loads(compiled.stdout.splitlines()[-1]), json.loads(pure.stdout.splitlines()[-1])
    assert expected["compiled"] == []
    assert got["compiled"] == expected["imported"] == got["imported"]   # every one imported ran compiled
    assert {"marine_vehicles.xauv.plant", "marine_vehicles.rov5.plant", "controller_nodes.ndo"} <= set(got["compiled"])
    assert got["hashes"] == expected["hashes"]
    # the runs differ, so the hash sees the floats
    assert len(set(expected["hashes"].values())) == len(XAUV_SCENARIOS) + len(ROV5_SCENARIOS)


def stale_copy(build_dir: Path, target: Path) -> Path:
    """A copy of the build whose manifest records other source bytes (as after an edit)."""
    shutil.copytree(build_dir, target)
    manifest = json.loads((target / accelerated.MANIFEST).read_text())
    manifest["sources_sha256"] = "0" * 64
    (target / accelerated.MANIFEST).write_text(json.dumps(manifest))
    return target


def test_a_stale_build_is_never_used(build_dir: Path, tmp_path: Path) -> None:
    stale = stale_copy(build_dir, tmp_path / "stale")
    code = "from marine_tools.xauv_loop import XAUVLoop; from marine_msgs_py import accelerated; " \
           "print(accelerated.compiled_modules()); print(accelerated.status())"
    auto = child(code, mode="", directory=stale)
    assert auto.returncode == 0, auto.stderr
    assert auto.stdout.splitlines() == ["[]", f"off: the build in {stale} is stale: a source it was compiled "
                                              "from has changed"]
    required = child(code, mode="require", directory=stale)
    assert required.returncode != 0 and "MARINE_ACCELERATED=require" in required.stderr
    assert "stale" in required.stderr
    missing = child(code, mode="require", directory=tmp_path / "nothing")
    assert missing.returncode != 0 and "no build in" in missing.stderr
    damaged = tmp_path / "damaged"
    damaged.mkdir()
    (damaged / accelerated.MANIFEST).write_text('{"modules": 3}')
    auto = child(code, mode="", directory=damaged)
    assert auto.returncode == 0, auto.stderr
    assert auto.stdout.splitlines() == ["[]", f"off: the manifest of the build in {damaged} is damaged"]


def test_edited_source_changes_the_digest(tmp_path: Path) -> None:
    sources = accelerated.source_closure(accelerated.MODULES)
    assert "marine_vehicles/xauv/model.py" in sources and "marine_msgs_py/mathutils.py" in sources
    assert "controller_nodes/xauv_fttsmc.py" not in sources                  # not imported by them
    assert all(not s.startswith(("marine_tools", "plant_sim_node", "marine_bags")) for s in sources)
    for relative in sources:
        (tmp_path / relative).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / relative, tmp_path / relative)
    before = accelerated.sources_digest(sources, tmp_path)
    assert before == accelerated.sources_digest(sources, ROOT)
    edited = tmp_path / "marine_msgs_py" / "mathutils.py"   # imported by the compiled modules, not compiled
    edited.write_text(edited.read_text() + "\n")
    assert accelerated.sources_digest(sources, tmp_path) not in (None, before)
    edited.unlink()
    assert accelerated.sources_digest(sources, tmp_path) is None


def test_all_compiled_or_none(build_dir: Path) -> None:
    # frames imported from source first: the finder then serves none of the build, the plant included
    code = textwrap.dedent(f"""
        import sys
        from marine_msgs_py import accelerated
        import marine_msgs_py.frames
        extensions, _ = accelerated.check_build(accelerated.build_directory())
        sys.meta_path.insert(0, accelerated.CompiledFinder(extensions))
        import marine_vehicles.xauv.plant
        source = {str(ROOT / "marine_vehicles/xauv/plant.py")!r}
        print(accelerated.compiled_modules(), marine_vehicles.xauv.plant.__file__ == source)
    """)
    proc = child(code, mode="0", directory=build_dir)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["[]", "True"]


def test_status_command(build_dir: Path) -> None:
    code = "from marine_msgs_py.accelerated import main; raise SystemExit(main(['status']))"
    on = child(code, mode="", directory=build_dir)
    assert on.stdout.strip() == f"on: compiled build in {build_dir} ({len(accelerated.MODULES)} modules)"
    off = child(code, mode="0", directory=build_dir)
    assert off.stdout.startswith("off (MARINE_ACCELERATED=0)")
