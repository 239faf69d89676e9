"""The optional compiled build of the hot-path cores (issue 19) and the import hook that uses it.

``marine-accelerate build`` compiles :data:`MODULES` with mypyc (it ships with mypy and needs gcc and
the Python headers; about a minute here) into ``.accelerated/`` beside the project's packages, or
into ``$MARINE_ACCELERATED_DIR``.  The build's manifest records the SHA-256 of every project source it
was compiled from: the compiled modules and the project modules they import, transitively.

:func:`install`, run by the packages that hold those modules, puts :class:`CompiledFinder` first on
``sys.meta_path``.  It serves the compiled modules only while every recorded source is unchanged, and
only all of them or none (compiled code expects its compiled neighbours).  An edited source therefore
never hides behind an old build: the pure-Python modules load, as they do without a build.  The two
compute the same floats; ``tests/test_accelerated.py`` checks it on the records of every XAUV and
seed 004 in-process scenario.

``MARINE_ACCELERATED=0`` turns the build off; ``MARINE_ACCELERATED=require`` makes a missing or stale
build an ImportError (CI uses it, so a broken build cannot pass as the pure one).
``marine-accelerate status`` says which applies and why.
"""

from __future__ import annotations

import hashlib
import importlib.abc
import importlib.machinery
import importlib.util
import json
import os
import sys
from collections.abc import Iterable, Sequence
from pathlib import Path
from types import ModuleType

__all__ = ["MODULES", "CompiledFinder", "build", "build_directory", "build_once", "check_build", "compiled_modules",
           "install", "status"]

MODULES = (
    "marine_vehicles.xauv.model", "marine_vehicles.xauv.plant", "allocator_node.xauv_box_qp",
    "allocator_node.xauv_allocation", "marine_msgs_py.serret_frenet", "marine_msgs_py.frames",
    "marine_msgs_py.mathutils", "marine_msgs_py.stamps", "controller_nodes.ftedo", "guidance_node.xauv_guidance",
    "guidance_node.xauv_reference", "marine_msgs_py.cdr",
    "marine_msgs_py.conversions", "marine_msgs_py.timeutil",
    "marine_vehicles.rov5.model", "marine_vehicles.rov5.plant", "marine_vehicles.integration",
    "marine_vehicles.ocean_current", "controller_nodes.ndo", "guidance_node.rov5_reference",
)
"""The compiled modules: the XAUV model, plant, fin allocation, observer, guidance and reference; the
seed 004 model, plant, NDO and reference; the integrator and ocean current; the path frames, input
checks, stamps, CDR codec and message conversions every node runs.  Not here: the laws whose config
``PARAMETERS`` the law registries read (mypyc takes a dataclass's ClassVar for a field, mypyc issue
1122) and the seed 004 laws' abstract base (a compiled class cannot have interpreted subclasses)."""

ENVIRONMENT = "MARINE_ACCELERATED"            # "0" off, "require", anything else: use it when it is valid
DIRECTORY_ENVIRONMENT = "MARINE_ACCELERATED_DIR"
MANIFEST = "manifest.json"
PROJECT_ROOT = Path(__file__).resolve().parents[1]   # the folder holding the project's packages


def build_directory() -> Path:
    """Where the build lives: ``$MARINE_ACCELERATED_DIR``, else ``.accelerated`` beside the packages."""
    given = os.environ.get(DIRECTORY_ENVIRONMENT)
    return Path(given) if given else PROJECT_ROOT / ".accelerated"


def _source_of(module: str, root: Path) -> Path | None:
    """The source file of project module ``module`` under ``root``; None for a module from elsewhere."""
    base = root.joinpath(*module.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _imported_modules(source: Path) -> set[str]:
    """Every absolute module name ``source`` imports (``from a.b import c`` gives a.b and a.b.c)."""
    # build time only, like the imports of build() and main(): install() runs in every process
    import ast

    names: set[str] = set()
    for node in ast.walk(ast.parse(source.read_text(), str(source))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names.update(f"{node.module}.{alias.name}" for alias in node.names)
    return names


def source_closure(modules: Iterable[str], root: Path = PROJECT_ROOT) -> list[str]:
    """Relative paths of the project sources ``modules`` are built from: theirs and those of every
    project module they import, transitively (the packages' ``__init__`` files included)."""
    found: set[Path] = set()
    pending = list(modules)
    while pending:
        name = pending.pop()
        parts = name.split(".")
        for depth in range(1, len(parts) + 1):
            source = _source_of(".".join(parts[:depth]), root)
            if source is None or source in found:
                continue
            found.add(source)
            pending.extend(_imported_modules(source))
    return sorted(str(path.relative_to(root)) for path in found)


def sources_digest(relative_paths: Sequence[str], root: Path = PROJECT_ROOT) -> str | None:
    """SHA-256 over the names and bytes of the sources; None when one is missing."""
    digest = hashlib.sha256()
    for relative in relative_paths:
        path = root / relative
        if not path.is_file():
            return None
        digest.update(relative.encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


def check_build(directory: Path) -> tuple[dict[str, Path] | None, str]:
    """(module name -> extension file, reason) of a valid build in ``directory``; (None, why not) otherwise."""
    try:
        manifest = json.loads((directory / MANIFEST).read_text())
    except (OSError, ValueError):
        return None, f"no build in {directory} (marine-accelerate build makes one)"
    try:
        if manifest["extension_suffix"] != importlib.machinery.EXTENSION_SUFFIXES[0]:
            return None, f"the build in {directory} is for {manifest['extension_suffix']}, not this Python"
        if tuple(manifest["modules"]) != MODULES:
            return None, f"the build in {directory} compiled other modules than marine_msgs_py.accelerated.MODULES"
        if sources_digest(manifest["sources"]) != manifest["sources_sha256"]:
            return None, f"the build in {directory} is stale: a source it was compiled from has changed"
        extensions = {str(name): directory / relative for name, relative in manifest["extensions"].items()}
    except (KeyError, TypeError, AttributeError):
        return None, f"the manifest of the build in {directory} is damaged"
    if not all(path.is_file() for path in extensions.values()):
        return None, f"the build in {directory} is incomplete"
    return extensions, f"compiled build in {directory} ({len(MODULES)} modules)"


class CompiledFinder(importlib.abc.MetaPathFinder):
    """Finds the compiled build's extension modules; all of them or none (decided at the first one
    asked for: none when one of them was already imported from source)."""

    def __init__(self, extensions: dict[str, Path]) -> None:
        self.extensions = extensions
        self.active: bool | None = None

    def find_spec(self, fullname: str, path: Sequence[str] | None = None,
                  target: ModuleType | None = None) -> importlib.machinery.ModuleSpec | None:
        """The extension module's spec for a compiled module's name; None for every other name."""
        location = self.extensions.get(fullname)
        if location is None:
            return None
        if self.active is None:
            self.active = not any(name in sys.modules for name in self.extensions)
        if not self.active:
            return None
        loader = importlib.machinery.ExtensionFileLoader(fullname, str(location))
        return importlib.util.spec_from_file_location(fullname, location, loader=loader)


_install_checked = False   # install() looks once per process (the packages that hold MODULES all call it)


def install() -> None:
    """Put the finder of a valid build first on ``sys.meta_path`` (once per process; nothing without a
    valid build or with ``MARINE_ACCELERATED=0``).  ImportError under ``MARINE_ACCELERATED=require``
    when there is no valid build."""
    global _install_checked
    if _install_checked:
        return
    _install_checked = True
    mode = os.environ.get(ENVIRONMENT, "")
    if mode == "0":
        return
    extensions, reason = check_build(build_directory())
    if extensions is None:
        if mode == "require":
            raise ImportError(f"{ENVIRONMENT}=require: {reason}")
        return
    sys.meta_path.insert(0, CompiledFinder(extensions))


def compiled_modules() -> list[str]:
    """The :data:`MODULES` imported in this process from the compiled build."""
    suffix = tuple(importlib.machinery.EXTENSION_SUFFIXES)
    return [name for name in MODULES if str(getattr(sys.modules.get(name), "__file__", "")).endswith(suffix)]


def status() -> str:
    """One line: whether this process would use the build, and why."""
    if os.environ.get(ENVIRONMENT, "") == "0":
        return f"off ({ENVIRONMENT}=0): the pure-Python modules"
    extensions, reason = check_build(build_directory())
    return ("on: " if extensions is not None else "off: ") + reason


def build(directory: Path | None = None) -> Path:
    """Compile :data:`MODULES` with mypyc into ``directory`` (default :func:`build_directory`), replacing
    what is there only once the new build is complete.  RuntimeError with mypyc's output on failure."""
    import shutil
    import subprocess
    import tempfile

    directory = directory or build_directory()
    sources = source_closure(MODULES)
    with tempfile.TemporaryDirectory(prefix="marine_accelerate_") as scratch:
        tree = Path(scratch) / "tree"
        for source in sources:    # the sources alone, so mypyc's in-place copies land in the scratch tree
            (tree / source).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(PROJECT_ROOT / source, tree / source)
        # relative paths: a compiled module's traceback then names its source as the project does
        files = [str(source.relative_to(tree)) for source in (_source_of(name, tree) for name in MODULES) if source]
        proc = subprocess.run([sys.executable, "-m", "mypyc", "--ignore-missing-imports", *files], cwd=tree,
                              capture_output=True, text=True, env={**os.environ, ENVIRONMENT: "0"})
        if proc.returncode != 0:
            msg = (f"mypyc failed (it needs mypy, gcc and the Python headers):\n"
                   f"{proc.stdout[-3000:]}{proc.stderr[-2000:]}")
            raise RuntimeError(msg)
        suffix = importlib.machinery.EXTENSION_SUFFIXES[0]
        staging = directory.with_name(directory.name + ".new")
        shutil.rmtree(staging, ignore_errors=True)
        extensions: dict[str, str] = {}
        for built in sorted(tree.rglob(f"*{suffix}")):
            relative = built.relative_to(tree)
            if relative.parts[0] == "build":
                continue
            (staging / relative).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(built, staging / relative)
            name = ".".join(relative.parts)[: -len(suffix)]
            extensions[name] = str(relative)
        missing = [name for name in MODULES if name not in extensions]
        if missing:
            msg = f"mypyc built no extension for {missing}"
            raise RuntimeError(msg)
        manifest = {"modules": list(MODULES), "extension_suffix": suffix, "extensions": extensions,
                    "sources": sources, "sources_sha256": sources_digest(sources)}
        (staging / MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n")
    old = directory.with_name(directory.name + ".old")
    shutil.rmtree(old, ignore_errors=True)
    if directory.exists():
        directory.rename(old)
    staging.rename(directory)
    shutil.rmtree(old, ignore_errors=True)
    return directory


def build_once(directory: Path | None = None, *, force: bool = False) -> Path | None:
    """:func:`build` unless ``directory`` already holds a valid build (then None), one process at a
    time (a lock file beside it: two setups at once build once)."""
    import fcntl

    directory = directory or build_directory()
    directory.parent.mkdir(parents=True, exist_ok=True)
    with open(directory.with_name(directory.name + ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not force and check_build(directory)[0] is not None:
            return None
        return build(directory)


def main(argv: Sequence[str] | None = None) -> int:
    """``marine-accelerate build [--force] | status``: build (when there is no valid build, or always with
    ``--force``), then print the status line."""
    import argparse

    parser = argparse.ArgumentParser(prog="marine-accelerate", description=__doc__.splitlines()[0])
    parser.add_argument("command", choices=("build", "status"))
    parser.add_argument("--force", action="store_true", help="build even when the current build is valid")
    args = parser.parse_args(argv)
    if args.command == "build":
        try:
            built = build_once(force=args.force)
        except RuntimeError as exc:
            print(exc, file=sys.stderr)
            return 1
        if built is not None:
            print(f"built {built}")
    print(status())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
