#!/usr/bin/env bash
# Configures and builds RINScal (Release) in build/. Extra arguments go to cmake --build.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# ccache: paths relative to the tree, so clones in other folders share the cache.
export CCACHE_BASEDIR="$root"
werror=OFF
[ -n "${CI:-}" ] && werror=ON
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRINSCAL_WERROR=$werror > "$root/build-configure.log" \
  || { cat "$root/build-configure.log"; exit 1; }
cmake --build "$root/build" "$@"
