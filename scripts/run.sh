#!/usr/bin/env bash
# The main job: installs what is missing, builds (Release) and runs the default
# calibration headless: the embedded 30-minute Table 2 session (paper-grade
# sensors, Table 4-sized errors) through the backtracking calibrator, printing
# the parameter table with errors against the simulated truth.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" --target rinscal
"$root/build/app/rinscal" --batch --simulate --json "$root/result.json" "$@"
