#!/usr/bin/env bash
# Builds and tests core and db against Qt 6 (the product's target Qt), warnings as errors.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# ccache: paths relative to the tree, so clones in other folders share the cache.
export CCACHE_BASEDIR="$root"
cmake -S "$root" -B "$root/build-qt6" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRINSCAL_QT_MAJOR=6 \
  -DRINSCAL_WERROR=ON -DRINSCAL_BUILD_BENCH=OFF > "$root/build-qt6-configure.log" \
  || { cat "$root/build-qt6-configure.log"; exit 1; }
cmake --build "$root/build-qt6"
cd "$root/build-qt6"
ctest --output-on-failure -j2 --timeout 1200
