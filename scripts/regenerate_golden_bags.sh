#!/usr/bin/env bash
# Regenerate the golden bags in bags/ (all shipped scenarios, or the ones named), print the metric
# differences old -> new, check that every node replays bit for bit, rewrite the bags/README.md table.
#   scripts/regenerate_golden_bags.sh                 # every scenarios/*.yaml
#   scripts/regenerate_golden_bags.sh xauv_case2      # one
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ -z "${VIRTUAL_ENV:-}" && -f "$here/.venv/bin/activate" ]]; then
  # shellcheck disable=SC1091
  . "$here/.venv/bin/activate"
fi
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$((10 + $$ % 90))}"
cd "$here"
exec python -m marine_tools.golden "$@"
