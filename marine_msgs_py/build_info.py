"""What this install is: the package version and which of the project's modules run compiled.

The compiled build (mypyc) is decided when the wheel is built (``MARINE_MYPYC=1``, see ``setup.py``):
a compiled module is an extension module (``.so``) beside its source, an editable checkout runs the
pure modules.  :func:`compiled_modules` tells which of the modules a process has imported are the
compiled ones; nodes log it at start and put it on ``diagnostics``, every command prints it with
``--version``.  No rclpy here.
"""

from __future__ import annotations

import sys
from importlib import metadata

__all__ = ["DISTRIBUTION", "PROJECT_PACKAGES", "compiled_modules", "package_version", "version_line"]

#: The distribution name of the project on PyPI and in ``pip list``.
DISTRIBUTION = "marine-robust-control"
#: The top-level packages of the project (those :func:`compiled_modules` looks at).
PROJECT_PACKAGES = ("marine_msgs_py", "plant_sim_node", "guidance_node", "controller_nodes", "allocator_node",
                    "marine_bags", "marine_tools", "marine_vehicles")
_EXTENSION_SUFFIXES = (".so", ".pyd")


def package_version() -> str:
    """The installed version of the project ("unknown" when it is not installed)."""
    try:
        return metadata.version(DISTRIBUTION)
    except metadata.PackageNotFoundError:
        return "unknown"


def compiled_modules() -> tuple[str, ...]:
    """The project modules imported so far that are compiled extension modules, sorted."""
    names = []
    for name, module in list(sys.modules.items()):
        if name.partition(".")[0] in PROJECT_PACKAGES:
            path = getattr(module, "__file__", None) or ""
            if path.endswith(_EXTENSION_SUFFIXES):
                names.append(name)
    return tuple(sorted(names))


def version_line(program: str) -> str:
    """``<program> (marine-robust-control <version>); compiled modules: <n of m> | none`` for ``--version``."""
    loaded = sorted(n for n in sys.modules if n.partition(".")[0] in PROJECT_PACKAGES)
    compiled = compiled_modules()
    built = f"{len(compiled)} of the {len(loaded)} loaded ({', '.join(compiled)})" if compiled else "none"
    return f"{program} ({DISTRIBUTION} {package_version()}, Python {sys.version.split()[0]}); compiled modules: {built}"
