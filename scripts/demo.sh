#!/usr/bin/env bash
# The main demo: seed 002 Case 2 as six ROS 2 processes in lock-step (plant, guidance, observer,
# controller, allocator, recorder), recorded to an MCAP bag, then evaluated from the bag alone.
# Usage: scripts/demo.sh [scenario] [bag dir]     (default: xauv_case2, out/<scenario>-<UTC time>)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/setup.sh
. .venv/bin/activate
scenario=${1:-xauv_case2}
bag=${2:-out/${scenario}-$(date -u +%Y%m%dT%H%M%SZ)}
scripts/run_scenario.sh "$scenario" --bag "$bag"
marine-eval "$bag" --plots "$bag-plots"
