#!/usr/bin/env bash
# Runs the core and db tests under AddressSanitizer + UBSan (the fuzz
# corpora run under clang's in scripts/check-fuzz.sh), and the threaded tests
# (online calibration, random cancels, the GUI calibration run and cancel,
# device recording) under ThreadSanitizer; each stops at the first error, and
# leaks fail the run (suppressions only for third-party libraries:
# tests/sanitizers/*.supp).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# ccache: paths relative to the tree, so clones in other folders share the cache.
export CCACHE_BASEDIR="$root"
# These builds carry line tables (-g1), for which ccache hashes the working
# folder unless told not to: without this, every fresh clone recompiled them.
export CCACHE_NOHASHDIR=1
run_suite() {  # name sanitizers gui optimisation tests'-optimisation ctest-regex ctest-exclude targets...
  local name=$1 sanitizers=$2 gui=$3 opt=$4 test_opt=$5 regex=$6 exclude=$7
  shift 7
  local build="$root/build-$name"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$opt -DNDEBUG" -DRINSCAL_SANITIZE="$sanitizers" \
    -DRINSCAL_TEST_OPTIMISATION="$test_opt" \
    -DRINSCAL_BUILD_GUI="$gui" -DRINSCAL_BUILD_BENCH=OFF > "$build-configure.log" \
    || { cat "$build-configure.log"; exit 1; }
  cmake --build "$build" --target "$@"
  (cd "$build" && ctest --output-on-failure -j2 --timeout 1800 -R "$regex" -E "$exclude")
}
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Every core and db test (not the fuzz corpora's replays, which check-fuzz.sh
# runs under clang's sanitizers) but seven whose code other tests
# here run: the accelerometer delay's and the bias drift's full calibrations
# (each with its model check; the delay state and the check are on by default
# in every calibrator test), the online calibration (run under
# ThreadSanitizer below), the shortest path search (the brute-force and
# determinism tests score the same candidates), the verification of a
# calibrated estimate (the truth-compensated verification runs the same
# navigation), the sigma prediction's maps against the direct recursion (the
# prediction against the calibrator composes the same maps) and the 2-hour
# verification against the calibration's uncertainty (the Monte Carlo test
# propagates the same way): six minutes of the stage. The libraries at -O2,
# where the tests spend their time; the tests' own sources at -O1, which
# compile a quarter faster (25 s against 18 s for test_calibrator.cpp).
run_suite asan "address;undefined" OFF -O2 -O1 "." \
  "^fuzz_replay\\.|^(Calibrator\\.(AccelerometerDelayIsEstimated|BiasDriftFoundInTheData|OnlineBacktrackingCatchesUpWithLiveData)|PathDesign\\.ShortestMeetsTheLimits|Verification\\.CalibratedEstimateDrifts|SigmaPrediction\\.MapsAreTheDirectRecursion|VerificationUncertainty\\.TwoHourLog)" \
  test_core test_db rinscal_crash_child rinscal_archive_writer
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitizers/tsan.supp
# The threaded tests: core's online calibration and random cancels, the path
# designer's scoring on both cores (its determinism and cancel tests; the
# brute-force and shortest searches run the same scoring longer, 8 minutes
# under TSan), the GUI calibration run and cancel, the GUI verification, and
# device recording (headless and from the dock) but for the two 30-minute
# Table 2 recordings (5 minutes here): the faults, hang-up and mid-recording
# calibration tests run the same reader, recorder and calibrator threads.
# The GUI tests offscreen only: their threads are the same under Xvfb, which
# renders the 3-D view (the README stage runs both). -O1: TSan's
# instrumentation, not the optimiser, sets these tests' pace, and the GUI
# stack compiles a quarter faster.
run_suite tsan "thread" ON -O1 "" \
  "Online|Cancel|^PathDesign\\.IsDeterministic|^test_calibration_gui\\.offscreen|^test_verification_view\\.offscreen|^device\\.|^test_device_panel\\.offscreen" \
  "^device\\.(tcpTable2Online|ptyTable2)$" \
  test_core test_calibration_gui test_verification_view test_device_session test_device_panel rinscal rins-emulator
