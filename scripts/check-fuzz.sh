#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for
# RINSCAL_FUZZ_SECONDS (default 60) on a copy of its committed corpus. A crash,
# leak, timeout or uncaught exception fails the run; the reproducer is left in
# build-fuzz/crashes/<target>/ to be added to tests/fuzz/corpus/<target>/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# ccache: paths relative to the tree, so clones in other folders share the cache.
export CCACHE_BASEDIR="$root"
# These builds carry line tables (-g1), for which ccache hashes the working
# folder unless told not to: without this, every fresh clone recompiled them.
export CCACHE_NOHASHDIR=1
seconds=${RINSCAL_FUZZ_SECONDS:-60}
build="$root/build-fuzz"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" -DRINSCAL_FUZZ=ON \
  -DRINSCAL_BUILD_GUI=OFF -DBUILD_TESTING=OFF -DRINSCAL_BUILD_BENCH=OFF > "$build-configure.log" \
  || { cat "$build-configure.log"; exit 1; }
targets=$(cd "$root/tests/fuzz" && ls fuzz_*.cpp | sed 's/\.cpp$//')
# shellcheck disable=SC2086
cmake --build "$build" --target $targets
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# One target: its verdict line, and the log's tail on a failure.
fuzz_one() {
  local t=$1 work="$build/work/$1" crashes="$build/crashes/$1" log="$build/$1.log" execs
  rm -rf "$work" && mkdir -p "$work" "$crashes"
  cp "$root/tests/fuzz/corpus/$t/"* "$work/"
  if "$build/tests/fuzz/$t" "$work" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
       -artifact_prefix="$crashes/" -print_final_stats=1 > "$log" 2>&1; then
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz $t: ${seconds} s, $execs executions, no failure"
  else
    echo "fuzz $t: FAILED, reproducer in $crashes"; tail -40 "$log"; return 1
  fi
}
export -f fuzz_one
export root build seconds
# Each fuzzer is single-threaded: one per core.
# shellcheck disable=SC2086
printf '%s\n' $targets | xargs -P "$(nproc)" -I{} bash -c 'fuzz_one {}'
