"""The package.xml files name every runtime dependency with a rosdep key, and a colcon workspace the
repository is cloned into still builds (``COLCON_IGNORE`` with its reason): ``ros/generate_layout.py``."""

from __future__ import annotations

import ast
import importlib.util
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _generator():
    spec = importlib.util.spec_from_file_location("generate_layout", ROOT / "ros" / "generate_layout.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _third_party_imports(package: str) -> set[str]:
    names = set()
    for path in (ROOT / package).rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
                names.add(node.module.split(".")[0])
    return {n for n in names if n not in sys.stdlib_module_names and n != package}


def test_every_import_of_a_ros_package_is_an_exec_depend_with_its_rosdep_key():
    gen = _generator()
    for package in gen.ROS_PACKAGES:
        root = ET.parse(ROOT / "ros" / "share" / package / "package.xml").getroot()
        assert root.tag == "package" and root.get("format") == "3"
        assert root.findtext("name") == package
        depends = {e.text for e in root.findall("exec_depend")}
        text = (ROOT / "ros" / "share" / package / "package.xml").read_text()
        for name in _third_party_imports(package):
            if name in gen.PIP_ONLY:
                assert gen.PIP_ONLY[name] in text, (package, name)     # named in the pip comment
            elif name in gen.ROS_PACKAGES:
                assert name in depends, (package, name)
            elif (ROOT / name / "__init__.py").is_file():
                continue                                             # installed by pip with this repo
            else:
                assert gen.ROSDEP_KEYS.get(name) in depends, (package, name)
        assert {"rclpy", "std_msgs"} <= depends
    xml = (ROOT / "ros" / "share" / "marine_msgs_py" / "package.xml").read_text()
    for key in ("python3-numpy", "rcl_interfaces", "nav_msgs", "diagnostic_msgs"):
        assert f"<exec_depend>{key}</exec_depend>" in xml, key


def test_dependencies_of_the_vehicle_folders_a_node_builds_are_its_own():
    """The generic nodes build the vehicle folders' components at run time (marine_vehicles, pip-installed
    with the repo, found by the registry and never imported by name: docs/PIPELINE.md, "Layout"), which read
    YAML descriptions (through marine_msgs_py's loader of untrusted YAML) and, for the manipulators, Pinocchio
    models: pinocchio and marine_msgs_py, which depends on python3-yaml, are then runtime dependencies of every
    node package."""
    gen = _generator()
    shared, _ = gen.exec_depends("marine_msgs_py")
    assert "python3-yaml" in shared
    for package in gen.NODE_PACKAGES:
        assert "marine_vehicles" not in _third_party_imports(package), package     # a lower floor
        keys, _ = gen.exec_depends(package)
        assert {"marine_msgs_py", "pinocchio"} <= set(keys) and "marine_vehicles" not in keys, (package, keys)


def test_an_unknown_import_fails_the_generator(tmp_path, monkeypatch):
    gen = _generator()
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "mod.py").write_text("import numpy\nimport not_a_known_library\n")
    monkeypatch.setattr(gen, "ROOT", tmp_path)
    try:
        gen.exec_depends("pkg")
    except SystemExit as exc:
        assert "not_a_known_library" in str(exc)
    else:
        raise AssertionError("an import without a rosdep key passed")


def test_colcon_ignore_keeps_a_workspace_building():
    reason = (ROOT / "COLCON_IGNORE").read_text()
    assert "pip" in reason and "rosdep install" in reason
    # colcon would otherwise take the generated package.xml files for ament_python packages (none has a
    # setup.py beside it), and the repository's own setup.py (the wheel build) for a Python package
    xmls = list((ROOT / "ros" / "share").rglob("package.xml"))
    assert xmls and not any((xml.parent / "setup.py").exists() for xml in xmls)
    assert (ROOT / "setup.py").is_file() and (ROOT / "COLCON_IGNORE").is_file()
