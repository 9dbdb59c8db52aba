#!/usr/bin/env bash
# End to end: simulate a short session, save it as CSV and native log with its
# truth, calibrate from each file against the saved truth, check outputs and
# the error messages of bad input. No display: DISPLAY is unset.
set -euo pipefail
rinscal=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
unset DISPLAY QT_QPA_PLATFORM
fail() { echo "FAIL: $*"; exit 1; }

# 600 s of Table 2 at 100 Hz covers the outer and inner rotations of steps 1-4.
echo '{"format": "rinscal-path/1", "end_s": 600}' > broken.json
rc=0; "$rinscal" --batch --simulate --path broken.json 2> err.txt || rc=$?
[ "$rc" -eq 2 ] || fail "broken path: exit $rc"
grep -q 'broken.json: path: missing array "steps"' err.txt || fail "path error: $(cat err.txt)"

cat > short.json <<'JSON'
{"format": "rinscal-path/1", "name": "short", "end_s": 600, "steps": [
 {"start_s": 120, "axis": "outer", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 180, "axis": "inner", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 240, "axis": "outer", "angle_deg": 180, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 300, "axis": "inner", "angle_deg": 180, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 360, "axis": "outer", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 420, "axis": "inner", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 480, "axis": "outer", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20}]}
JSON
"$rinscal" --batch --simulate --path short.json --rate 100 --duration 600 --seed 7 \
  --save-log s.csv --save-truth truth.json --json sim.json --history hist.csv > sim.txt
grep -q "simulated 60000 samples at 100 Hz" sim.txt || fail "simulation summary: $(head -3 sim.txt)"
grep -q "^summary: .* within 3 sigma" sim.txt || fail "no summary line"
grep -q '"format": "rinscal-params/1"' sim.json || fail "json format"
grep -q '"sigma"' sim.json || fail "json lacks sigma"
[ "$(grep -c . hist.csv)" -gt 1000 ] || fail "history too short"
head -1 s.csv | grep -q "^# rinscal-imu-csv 1" || fail "csv header"

# The CSV round trip gives the same samples, so the same estimate.
"$rinscal" --batch --log s.csv --json csv.json --truth truth.json --save-log s.rlog > csv.txt
cmp sim.json csv.json || fail "calibration from the CSV differs from the in-memory run"
"$rinscal" --batch --log s.rlog --json rlog.json > /dev/null
cmp sim.json rlog.json || fail "calibration from the native log differs"

# Bad input: exit 2 with the file named.
expect_exit() { local want=$1; shift; local rc=0; "$@" 2> err.txt || rc=$?; [ "$rc" -eq "$want" ] || fail "exit $rc, not $want: $*"; }
expect_exit 2 "$rinscal" --batch --log missing.csv
grep -q "missing.csv" err.txt || fail "missing log message: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --simulate --scheme fastest
grep -q -- "--scheme: expected backtracking or traditional" err.txt || fail "bad scheme message"
expect_exit 2 "$rinscal" --batch --simulate --rate 10
grep -q -- "--rate: expected a number >= 50" err.txt || fail "low rate message: $(cat err.txt)"
echo "batch end to end ok"
