#!/usr/bin/env bash
# The main demo: seed 002 Case 2 as six ROS 2 processes in lock-step (plant, guidance, observer,
# controller, allocator, recorder), recorded to an MCAP bag, then evaluated from the bag alone.
# Usage: scripts/demo.sh [scenario] [output dir]     (default: xauv_case2, out/demo/<scenario>-<UTC time>)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/setup.sh
. .venv/bin/activate
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$((10 + $$ % 90))}"
scenario=${1:-xauv_case2}
out=${2:-out/demo/${scenario}-$(date -u +%Y%m%dT%H%M%SZ)}
marine run "$scenario" --out "$out/bag"
marine eval "$out/bag" --out "$out/eval"
