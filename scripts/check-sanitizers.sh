#!/usr/bin/env bash
# Builds and runs the core and db tests under AddressSanitizer + UBSan, and the
# threaded tests (online calibration, worker threads) under ThreadSanitizer,
# each stopping at the first error; leaks fail the run (suppressions only for
# third-party libraries, tests/sanitizers/*.supp).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
run_suite() {  # name sanitizers ctest-regex
  local name=$1 sanitizers=$2 regex=$3 gui=$4
  local build="$root/build-$name"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRINSCAL_SANITIZE="$sanitizers" \
    -DRINSCAL_BUILD_GUI="$gui" -DRINSCAL_BUILD_BENCH=OFF > "$build-configure.log" \
    || { cat "$build-configure.log"; exit 1; }
  cmake --build "$build"
  (cd "$build" && ctest --output-on-failure -j2 --timeout 1800 -R "$regex")
}
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
run_suite asan "address;undefined" "." OFF
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitizers/tsan.supp
run_suite tsan "thread" "Online|Cancel|Worker|Device|Record" OFF
