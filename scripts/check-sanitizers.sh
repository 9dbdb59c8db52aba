#!/usr/bin/env bash
# Runs the core and db tests, and the fuzz corpora, under AddressSanitizer +
# UBSan, and the threaded core tests (online calibration, random cancel)
# under ThreadSanitizer; each stops at the first error, and leaks fail the run
# (suppressions only for third-party libraries: tests/sanitizers/*.supp).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# ccache: paths relative to the tree, so clones in other folders share the cache.
export CCACHE_BASEDIR="$root"
run_suite() {  # name sanitizers ctest-regex targets...
  local name=$1 sanitizers=$2 regex=$3
  shift 3
  local build="$root/build-$name"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRINSCAL_SANITIZE="$sanitizers" \
    -DRINSCAL_BUILD_GUI=OFF -DRINSCAL_BUILD_BENCH=OFF > "$build-configure.log" \
    || { cat "$build-configure.log"; exit 1; }
  cmake --build "$build" --target "$@"
  (cd "$build" && ctest --output-on-failure -j2 --timeout 1800 -R "$regex")
}
fuzz_targets=$(cd "$root/tests/fuzz" && ls fuzz_*.cpp | sed 's/\.cpp$//')
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# shellcheck disable=SC2086
run_suite asan "address;undefined" "." test_core test_db rinscal_crash_child $fuzz_targets
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitizers/tsan.supp
run_suite tsan "thread" "Online|Cancel" test_core
