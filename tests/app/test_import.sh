#!/usr/bin/env bash
# Import end to end: the default simulated session (Table 2,
# 1000 Hz, 30 min) saved as native log, as NovAtel IMR with a gimbal log, and
# written by awk in two foreign text layouts:
#   (a) rates in deg/s and g, time in ms, axes permuted with sign flips,
#       ';' between fields, decimal comma, three header lines, a comment;
#   (b) pulse increments (0.2 arcsec, 1e-5 m/s) with a sample counter,
#       whitespace-separated, encoder counts;
#   (c) IMR plus its gimbal log thinned to 100 Hz (a tenth of the IMU rate).
# Each is read through --import-profile to the native samples (--export-csv,
# compared column by column to the resolution of its layout) and calibrates
# to the native log's estimates (every parameter, |difference| < 0.01 sigma).
# Then profile and data errors: exit 2, naming the field or file:line: column.
set -euo pipefail
rinscal=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"
data() { grep -v '^#\|^t,' "$1"; }  # the sample rows of an IMU CSV

# The session, its native log and the native calibration (the reference).
# The first run also calibrates: its verdict does not matter here. The native
# log and the imports are calibrated alike with one round: the comparison is
# of the inputs, and one round of each is a third of the time.
"$rinscal" --batch --simulate --rounds 1 --save-log native.rlog --quiet > /dev/null || true
native_rc=0
"$rinscal" --batch --log native.rlog --rounds 1 --json native.json --quiet --save-log c.imr \
  --save-gimbal-log gimbal_full.csv > /dev/null || native_rc=$?
[ "$native_rc" -le 1 ] || fail "native calibration: exit $native_rc"
"$rinscal" --batch --log native.rlog --export-csv native.csv
[ "$(data native.csv | wc -l)" -eq 1800000 ] || fail "native samples: $(data native.csv | wc -l)"
head -c 8 c.imr | grep -q '^\$IMURAW' || fail "c.imr is not IMR"
[ "$(stat -c %s c.imr)" -eq $((512 + 32 * 1800000)) ] || fail "c.imr size $(stat -c %s c.imr)"
head -1 gimbal_full.csv | grep -qx 't_s,outer_deg,inner_deg' || fail "gimbal log header: $(head -1 gimbal_full.csv)"

# (a) rates: each the increment over the interval since the previous stamp
# (the nominal 1 ms for the first), as the profile defines a rate sample.
data native.csv | awk -F, 'BEGIN { pi = atan2(0, -1); prev = -1
    print "RINS-0042 IMU export v2.1"; print "time_ms;count;temp_C;gyro_b;gyro_a;gyro_c;acc_b;acc_a;acc_c;outer;inner"
    print "--------" }
  { dt = prev < 0 ? 0.001 : $1 - prev; prev = $1; n++
    w = 180 / pi / dt; a = 9.80665 * dt
    line = sprintf("%.12g;%d;21.5;%.12g;%.12g;%.12g;%.12g;%.12g;%.12g;%.12g;%.12g", $1 * 1000, n,
                   -$3 * w, $2 * w, $4 * w, -$6 / a, $5 / a, $7 / a, $8, $9)
    gsub(/\./, ",", line); print line
    if (n == 900000) print "# operator: door opened, no effect" }' > a.txt
cat > a.json <<'JSON'
{"format": "rinscal-import/1", "delimiter": ";", "decimal": ",", "skip_lines": 3,
 "time": {"column": 1, "unit": "ms"},
 "gyro":  {"kind": "rate", "unit": "deg/s", "x": "+5", "y": "-4", "z": "+6"},
 "accel": {"kind": "rate", "unit": "g",     "x": "+8", "y": "-7", "z": "+9"},
 "gimbal": {"unit": "deg", "outer": "+10", "inner": "+11"},
 "rate_hz": 1000,
 "site": {"latitude_deg": 39.7, "longitude_deg": 116.3, "height_m": 50.0},
 "unit_serial": "SIM-0001"}
JSON

# (b) pulses and a counter; encoder angles in counts of 2^24 a revolution.
data native.csv | awk -F, 'BEGIN { pi = atan2(0, -1); q = 0.2 * pi / 180 / 3600; c = 16777216 / 360
    print "n gx gy gz ax ay az enc_outer enc_inner" }
  { n++; printf "%d\t%.0f %.0f %.0f\t%.0f %.0f %.0f\t%.0f %.0f\n", n, $3 / q, -$2 / q, $4 / q,
           $6 / 1e-5, $5 / 1e-5, -$7 / 1e-5, $8 * c, $9 * c }' > b.txt
cat > b.json <<'JSON'
{"format": "rinscal-import/1", "delimiter": "whitespace", "skip_lines": 1,
 "time": {"counter": 1, "rate_hz": 1000},
 "gyro":  {"kind": "increment", "unit": "pulse", "scale": 0.2, "x": "-3", "y": "+2", "z": "+4"},
 "accel": {"kind": "increment", "unit": "pulse", "scale": 1e-5, "x": "+6", "y": "+5", "z": "-7"},
 "gimbal": {"unit": "counts", "counts_per_rev": 16777216, "outer": "+8", "inner": "+9"},
 "site": {"latitude_deg": 39.7, "longitude_deg": 116.3, "height_m": 50.0},
 "unit_serial": "SIM-0001"}
JSON

# (c) the gimbal log at 100 Hz: every tenth record, and the last, so that it
# covers the IMU log.
awk 'NR == 1 || (NR - 2) % 10 == 0 { print; printed = NR; next } { last = $0 } END { if (printed != NR) print last }' \
  gimbal_full.csv > c_gimbal.csv
[ "$(($(wc -l < c_gimbal.csv) - 1))" -eq 180001 ] || fail "gimbal log records: $(wc -l < c_gimbal.csv)"
cat > c.json <<'JSON'
{"format": "rinscal-import/1",
 "site": {"latitude_deg": 39.7, "longitude_deg": 116.3, "height_m": 50.0}, "unit_serial": "SIM-0001",
 "gimbal_log": {"delimiter": ",", "skip_lines": 1, "time": {"column": 1, "unit": "s"},
                "outer": "+2", "inner": "+3", "unit": "deg"}}
JSON

# Sample by sample against the native log: |dt| (s), the largest relative
# difference of the increments (|d| / max(|x|, floor)), the largest absolute
# difference of the increments (rad, m/s) and of the angles (deg). Prints
# them; fails when one exceeds its bound.
compare() { # name exported.csv rel_bound gyro_abs accel_abs angle_abs_deg
  paste -d, <(data native.csv) <(data "$2") | awk -F, -v name="$1" -v rel="$3" -v ga="$4" -v aa="$5" -v ang="$6" '
    function abs(x) { return x < 0 ? -x : x }
    { if (NF != 18) { print name ": row " NR " has " NF " fields"; exit 1 }
      d = abs($1 - $10); if (d > mt) mt = d
      for (i = 2; i <= 7; i++) {
        d = abs($i - $(i + 9)); m = abs($i) > 1e-9 ? abs($i) : 1e-9
        if (d / m > mr) mr = d / m
        if (i <= 4) { if (d > mg) mg = d } else { if (d > ma) ma = d }
      }
      for (i = 8; i <= 9; i++) { d = abs($i - $(i + 9)); if (d > 180) d = abs(d - 360); if (d > mang) mang = d } }
    END { printf "%s: %d samples, max |dt| %.3g s, max relative %.3g, max |d gyro| %.3g rad, max |d accel| %.3g m/s, max |d angle| %.3g deg\n",
                 name, NR, mt, mr, mg, ma, mang
          if (NR != 1800000 || mt > 1e-9 || mr > rel || mg > ga || ma > aa || mang > ang) { print name ": beyond its resolution"; exit 1 } }'
}
# Per-parameter |estimate - native| / native sigma, the largest of the 31
# estimates (the 30 parameters and the accelerometer delay).
max_sigma_difference() {
  jq -n --slurpfile a native.json --slurpfile b "$1" '
    [ ($a[0] | del(.format, .sigma, .noise) | paths(numbers)) as $p
      | ((($a[0] | getpath($p)) - ($b[0] | getpath($p))) / ($a[0].sigma | getpath($p)))
      | if . < 0 then -. else . end ] | if length == 31 then max else error("\(length) parameters") end'
}

# (a): %.12g rates and angles (5e-12 relative); the ms stamps are whole and
# come back as the native times, so the intervals are the writer's: 1e-11.
# (b): whole pulses of the simulated quantum: exact to an ulp; angles to half
# an encoder count (1.1e-5 deg). (c): IMR counts of 1e-8 deg and 1e-8 m/s,
# one count at the most a sample; angles linear between 100 Hz records of a
# trapezoidal path (20 deg/s^2): a h^2 / 8 = 2.5e-4 deg.
layouts=(a b c)
for l in "${layouts[@]}"; do
  args=(--log "$l.txt" --import-profile "$l.json")
  [ "$l" = c ] && args=(--log c.imr --import-profile c.json --gimbal-log c_gimbal.csv)
  expect_exit 0 "$rinscal" --batch "${args[@]}" --export-csv "$l.csv"
  grep -q '^# unit_serial=SIM-0001$' "$l.csv" || fail "$l: serial"
  grep -q '^# latitude_deg=39.7 longitude_deg=116.3 height_m=50$' "$l.csv" || fail "$l: site: $(grep latitude "$l.csv")"
  case $l in
    a) compare "(a) rates deg/s, g, ms" "$l.csv" 1e-11 1e-12 1e-12 1e-10 ;;
    b) compare "(b) pulses, counter" "$l.csv" 1e-15 1e-20 1e-20 1.1e-5 ;;
    c) compare "(c) IMR + 100 Hz gimbal log" "$l.csv" 1 1.8e-10 1.01e-8 3e-4 ;;
  esac
  rm "$l.csv"
  rc=0; "$rinscal" --batch "${args[@]}" --rounds 1 --json "$l-result.json" --quiet > /dev/null || rc=$?
  [ "$rc" -eq "$native_rc" ] || fail "$l: calibration exit $rc, the native log's $native_rc"
  d=$(max_sigma_difference "$l-result.json")
  echo "$l: largest |estimate - native| / sigma over the 31 estimates: $d"
  awk -v d="$d" 'BEGIN { exit !(d < 0.01) }' || fail "$l: estimates differ from the native log's by $d sigma"
done
# The comparison itself can fail: one estimate moved by a twentieth of its sigma.
jq '.accel.misalignment_arcsec.zy += .sigma.accel.misalignment_arcsec.zy / 20' native.json > moved.json
d=$(max_sigma_difference moved.json)
awk -v d="$d" 'BEGIN { exit !(d > 0.049 && d < 0.051) }' || fail "a 0.05-sigma change shows as $d sigma"
# Every --log job reads the imports: --allan through profile (b).
expect_exit 0 "$rinscal" --batch --allan --log b.txt --import-profile b.json --json b-noise.json
grep -q "19 static dwell(s)" out.txt || fail "allan on (b): $(head -1 out.txt)"

# Errors: the profile field, or the file, line and column.
short() { head -n "$2" "$1" > "short_$1"; }
short a.txt 20
sed 's/"unit": "g"/"unit": "gee"/' a.json > bad_unit.json
expect_exit 2 "$rinscal" --batch --log short_a.txt --import-profile bad_unit.json --export-csv x.csv
grep -q 'bad_unit.json: accel.unit: expected m/s^2 or g for kind rate, not "gee"' err.txt || fail "unit: $(cat err.txt)"
sed 's/"kind": "rate", "unit": "deg\/s"/"kind": "rates", "unit": "deg\/s"/' a.json > bad_kind.json
expect_exit 2 "$rinscal" --batch --log short_a.txt --import-profile bad_kind.json --export-csv x.csv
grep -q 'bad_kind.json: gyro.kind: expected "rate" or "increment"' err.txt || fail "kind: $(cat err.txt)"
sed 's/"y": "-4"/"y": "+5"/' a.json > twice.json
expect_exit 2 "$rinscal" --batch --log short_a.txt --import-profile twice.json --export-csv x.csv
grep -q 'twice.json: gyro.y: column 5 is already gyro.x' err.txt || fail "axis twice: $(cat err.txt)"
grep -v '"time"' a.json > no_time.json
expect_exit 2 "$rinscal" --batch --log short_a.txt --import-profile no_time.json --export-csv x.csv
grep -q 'no_time.json: time: missing' err.txt || fail "no time: $(cat err.txt)"
sed 's/"rate_hz": 1000,/"rate_hz": 1000, "rate": 5,/' a.json > unknown.json
expect_exit 2 "$rinscal" --batch --log short_a.txt --import-profile unknown.json --export-csv x.csv
grep -q 'unknown.json: rate: unknown field' err.txt || fail "unknown field: $(cat err.txt)"
sed 's/"inner": "+11"/"inner": "+12"/' a.json > beyond.json
expect_exit 2 "$rinscal" --batch --log short_a.txt --import-profile beyond.json --export-csv x.csv
grep -q "short_a.txt:4: column 12: beyond the line's 11 columns (profile field gimbal.inner)" err.txt \
  || fail "column beyond the line: $(cat err.txt)"
sed '7s/^\([^;]*;[^;]*;[^;]*;[^;]*;\)/\1x/' short_a.txt > bad_row.txt
expect_exit 2 "$rinscal" --batch --log bad_row.txt --import-profile a.json --export-csv x.csv
grep -q 'bad_row.txt:7: column 5: "x.*" is not a number (gyro.x)' err.txt || fail "bad row: $(cat err.txt)"
# The gimbal log must cover the IMU log, and be on its clock.
sed '$d' c_gimbal.csv > c_gimbal_short.csv
expect_exit 2 "$rinscal" --batch --log c.imr --import-profile c.json --gimbal-log c_gimbal_short.csv --export-csv x.csv
grep -q 'c_gimbal_short.csv: ends at t = 1799.991 s, before the IMU log.s sample at t = 1799.992 s (c.imr: byte 57600224)' err.txt \
  || fail "short gimbal log: $(cat err.txt)"
awk -F, 'NR == 1 { print; next } { printf "%.3f,%s,%s\n", $1 + 5000, $2, $3 }' c_gimbal.csv > c_gimbal_later.csv
expect_exit 2 "$rinscal" --batch --log c.imr --import-profile c.json --gimbal-log c_gimbal_later.csv --export-csv x.csv
grep -q 'c_gimbal_later.csv: starts at t = 5000.001 s, after the IMU log.s first sample at t = 0.001 s' err.txt \
  || fail "gimbal clock: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --log c.imr --export-csv x.csv
grep -q 'c.imr: a NovAtel IMR log: read it with an import profile' err.txt || fail "IMR without profile: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --log c.imr --import-profile a.json --export-csv x.csv
grep -q 'a.json: time: c.imr is a NovAtel IMR log' err.txt || fail "text profile for IMR: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --log short_a.txt --import-profile a.json --gimbal-log c_gimbal.csv --export-csv x.csv
grep -q 'a.json: gimbal_log: missing: the layout of the gimbal log c_gimbal.csv' err.txt || fail "no section: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --log c.imr --gimbal-log c_gimbal.csv --export-csv x.csv
grep -q -- '--gimbal-log FILE needs --import-profile' err.txt || fail "gimbal log alone: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --simulate --import-profile a.json
grep -q -- '--import-profile goes with --log FILE' err.txt || fail "profile without log: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --log native.rlog --import-profile a.json --export-csv x.csv
grep -q 'native.rlog: a native log carries its own layout' err.txt || fail "native with profile: $(cat err.txt)"
echo "import end to end ok"
