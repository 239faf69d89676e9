"""The wheel build: pure Python by default; with ``MARINE_MYPYC=1`` the hot-path cores compiled by mypyc.

A module asks to be compiled with a line starting ``# mypyc: compile`` (after its imports); the compiled
modules are extension modules beside their sources in the wheel (as black and mypy ship theirs), so an
install without the switch, and an editable checkout, run the same modules as pure Python.  Every wheel
carries ``marine_msgs_py/_build.py``: the switch's outcome, the compiled modules and the SHA-256 of the
sources it was built from (``marine_msgs_py.build_info`` reads it; nothing is decided at import time).
Everything else of the project's metadata is in ``pyproject.toml``.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT))
from marine_msgs_py.build_info import PROJECT_PACKAGES, source_digest  # noqa: E402 - the tree being built

MARKER = "# mypyc: compile"


def marked() -> list[str]:
    """The sources (relative paths) that ask to be compiled: a line starting ``# mypyc: compile``."""
    found = sorted(p for package in PROJECT_PACKAGES for p in (ROOT / package).rglob("*.py"))
    return [str(p.relative_to(ROOT)) for p in found
            if any(line.startswith(MARKER) for line in p.read_text().splitlines())]


COMPILE = os.environ.get("MARINE_MYPYC", "") == "1"
COMPILED = marked() if COMPILE else []


class BuildWithInfo(build_py):
    """``build_py`` that writes ``marine_msgs_py/_build.py`` into the build."""

    def run(self) -> None:
        super().run()
        modules = sorted(path.removesuffix(".py").replace("/", ".") for path in COMPILED)
        target = Path(self.build_lib) / "marine_msgs_py" / "_build.py"
        target.write_text('"""Written by setup.py when this wheel was built (see marine_msgs_py.build_info)."""\n\n'
                          f"SOURCE_DIGEST = {source_digest(ROOT)!r}\nCOMPILED = {tuple(modules)!r}\n")


def extensions() -> list:
    """The mypyc extension modules of the marked sources (none without ``MARINE_MYPYC=1``)."""
    if not COMPILED:
        return []
    from mypyc.build import mypycify
    return mypycify(["--ignore-missing-imports", *COMPILED], opt_level="3")


setup(ext_modules=extensions(), cmdclass={"build_py": BuildWithInfo})
