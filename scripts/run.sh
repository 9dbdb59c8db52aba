#!/usr/bin/env bash
# The main job: installs what is missing, builds (Release) and runs the default
# calibration headless: the embedded 30-minute Table 2 session (paper-grade
# sensors, Table 4-sized errors) through the backtracking calibrator, printing
# the parameter table with errors against the simulated truth and the
# acceptance verdict, writes report.pdf and result.json, and archives the
# session in archive.sqlite (all in the source folder). Exit code: 0 accepted,
# 1 rejected (rinscal --help).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" --target rinscal
"$root/build/app/rinscal" --batch --simulate --json "$root/result.json" --report "$root/report.pdf" \
  --db "$root/archive.sqlite" "$@"
