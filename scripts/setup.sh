#!/usr/bin/env bash
# Create the project virtualenv (.venv) and install the project with its test tools into it.
# ROS 2 Jazzy comes from PyPI (rclpy, the message packages and the Fast DDS RMW); nothing else is needed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
python=${PYTHON:-python3.11}
command -v "$python" >/dev/null 2>&1 || python=python3
if [ ! -x .venv/bin/python ]; then
  "$python" -m venv .venv
fi
. .venv/bin/activate
python -m pip install --quiet --upgrade pip
python -m pip install --quiet -e ".[test]"
# The compiled build of the hot-path cores (marine_msgs_py/accelerated.py: mypyc, gcc; about a minute,
# skipped while the last build is valid).  Without it everything runs on the same modules in pure Python.
marine-accelerate build || echo "setup: no compiled build (see above); the pure-Python modules will run" >&2
