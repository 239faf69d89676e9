#!/usr/bin/env bash
# Set up .venv, lint and type-check (ruff, mypy: configured in pyproject.toml), then run the whole test
# suite (unit, node, multi-process lock-step, packaging).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/setup.sh
. .venv/bin/activate
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export RMW_IMPLEMENTATION=rmw_fastrtps_cpp
ruff check .
mypy
python -m pytest "$@"
