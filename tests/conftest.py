"""Shared test setup: every test process talks on loopback only, in its own ROS domain, and the installed
build (what the node executables and commands run) is that of this checkout."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))   # the test helpers: node_bus, waiting

os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
os.environ.setdefault("ROS_DOMAIN_ID", str(1 + os.getpid() % 100))


@pytest.fixture
def context():
    """An rclpy Context of the test's own, shut down afterwards (node tests call callbacks directly)."""
    import rclpy
    from rclpy.context import Context

    ctx = Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.try_shutdown(context=ctx)


def pytest_sessionstart(session: pytest.Session) -> None:
    """Stop at once when the installed wheel was built from other sources than this checkout: its node
    executables and commands, which many tests start, would run the old code."""
    from marine_msgs_py.build_info import install_is_of, installed_build

    if installed_build() and not install_is_of(ROOT):
        pytest.exit("the installed build is not that of this checkout: run 'bash scripts/setup.sh' first", returncode=2)
