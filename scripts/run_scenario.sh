#!/usr/bin/env bash
# Run a scenario, one process per node: scripts/run_scenario.sh <scenario> [marine run options]
# (the same as `marine run`: --out DIR for the bag, --realtime, --composed, --in-process, --duration S,
# --set SECTION.NAME=VALUE).  Uses the project virtualenv (.venv) when it exists; see README for setup.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ -z "${VIRTUAL_ENV:-}" ] && [ -f "$here/.venv/bin/activate" ]; then
  # shellcheck disable=SC1091
  . "$here/.venv/bin/activate"
fi
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
exec marine run "$@"
