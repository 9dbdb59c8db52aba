#!/usr/bin/env bash
# The main job: installs what is missing, builds (Release) and runs the default headless job.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" --target rinscal
"$root/build/app/rinscal" --batch --version
