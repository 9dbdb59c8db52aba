#!/usr/bin/env bash
# Verification by free inertial navigation, end to end through
# rinscal --batch --verify: the first hour of the shipped verification
# scenario at 100 Hz simulated and written to a log, verified with the
# simulated truth (drift within the noise-limited expectation, the nominal
# model at least 10 times worse); all 4 hours at 200 Hz with the truth and
# with a calibrated estimate (the same bounds; the estimate, archived with its
# sigma, consistent with its calibration, the truth without sigma not judged);
# from the log with --params and a drift
# limit (accepted, then rejected by a tighter one), from an archived session
# (kept with it), the report page rendered; a device session running a
# repeated modulation cycle on rins-emulator with the verification scenario,
# its recording verified; bad input named. No display.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
rinscal=$1
work=$2
shots=$3
emulator=$4
rm -rf "$work" && mkdir -p "$work" "$shots" && cd "$work"
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"
# a <= b
le() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a <= b) }'; }

jq '.truth' "$root/resources/scenarios/verification.json" > truth.json
echo '{"format": "rinscal-limits/1", "name": "verification 1 nmi/h", "max_drift_nmi_per_h": 1}' > loose.json
echo '{"format": "rinscal-limits/1", "max_drift_nmi_per_h": 0.01}' > tight.json

expect_exit 0 "$rinscal" --batch --verify --simulate --duration 3600 --rate 100 --save-log v.rlog \
  --limits loose.json --json sim.json --csv v.csv --report v.pdf
grep -q "^compensated " out.txt || fail "no figures: $(cat out.txt)"
grep -q "drift limit: drift .* <= 1 nmi/h: ACCEPTED" out.txt || fail "verdict: $(grep limit out.txt)"
[ "$(jq -r .format sim.json)" = rinscal-verify/1 ] || fail "format"
[ "$(jq -r .parameters sim.json)" = "the simulated truth" ] || fail "parameters: $(jq -r .parameters sim.json)"
for f in max_position_error_m final_position_error_m drift_nmi_per_h final_heading_error_arcsec; do
  jq -e "(.compensated.$f | numbers) and (.uncompensated.$f | numbers)" sim.json > /dev/null || fail "missing $f"
done
c=$(jq .compensated.drift_nmi_per_h sim.json)
p=$(jq .compensated.predicted_drift_nmi_per_h sim.json)
u=$(jq .uncompensated.drift_nmi_per_h sim.json)
# Within 3x the covariance-predicted RMS drift (test_verification.cpp says why 3), and 10x worse uncompensated.
le "$c" "$(awk -v p="$p" 'BEGIN { print 3 * p }')" || fail "drift $c beyond 3 x $p"
le "$(awk -v c="$c" 'BEGIN { print 10 * c }')" "$u" || fail "uncompensated $u not 10 x $c"
# The truth has no sigma: nothing to judge the consistency with the calibration against.
[ "$(jq -r .consistency.verdict sim.json)" = "cannot judge" ] || fail "consistency: $(jq -c .consistency sim.json)"
jq -e '.compensated.predicted_with_calibration == null' sim.json > /dev/null || fail "prediction without sigma"
grep -q "^consistency with the calibration: the parameters have no sigma: CANNOT JUDGE$" out.txt \
  || fail "consistency line: $(grep '^consistency' out.txt)"
[ "$(grep -vc '^#\|^t_s' v.csv)" -ge 2990 ] || fail "csv rows: $(wc -l < v.csv)"
head -3 v.csv | tail -1 | grep -q "^t_s,comp_east_m,.*,nominal_predicted_radial_rms_m$" || fail "csv header"

# The whole shipped scenario, 4 hours at 200 Hz, navigated with the simulated
# truth and with the estimate of the default 30-minute session calibrated at
# 200 Hz (archived, then taken by --session): both within 3x the noise-limited
# drift, the nominal model at least 10 times worse (docs/accuracy.md).
rc=0; "$rinscal" --batch --simulate --rate 200 --db full.sqlite --quiet || rc=$?
[ "$rc" -le 1 ] || fail "calibration exit $rc"
expect_exit 0 "$rinscal" --batch --verify --simulate --json truth4h.json
expect_exit 0 "$rinscal" --batch --verify --simulate --db full.sqlite --session 1 --json estimate4h.json
for j in truth4h.json estimate4h.json; do
  [ "$(jq .duration_s "$j")" = 14400 ] || fail "$j: duration $(jq .duration_s "$j")"
  c=$(jq .compensated.drift_nmi_per_h "$j") p=$(jq .compensated.predicted_drift_nmi_per_h "$j")
  u=$(jq .uncompensated.drift_nmi_per_h "$j")
  echo "$j: drift $c nmi/h, noise-limited $p, uncompensated $u"
  le "$c" "$(awk -v p="$p" 'BEGIN { print 3 * p }')" || fail "$j: drift $c beyond 3 x $p"
  le "$(awk -v c="$c" 'BEGIN { print 10 * c }')" "$u" || fail "$j: uncompensated $u not 10 x $c"
done
# The archived estimate has its sigma: its largest radial error within 3 sigma
# of the prediction with the calibration's uncertainty (test_verification_uncertainty.cpp).
m=$(jq .compensated.max_position_error_m estimate4h.json)
r=$(jq .compensated.predicted_with_calibration.max_radial_rms_m estimate4h.json)
echo "estimate4h.json: largest radial error $m m, predicted RMS with the calibration $r m"
le "$m" "$(awk -v r="$r" 'BEGIN { print 3 * r }')" || fail "largest error $m beyond 3 x $r"
[ "$(jq -r .consistency.verdict estimate4h.json)" = consistent ] || fail "consistency: $(jq -c .consistency estimate4h.json)"
jq -e '(.compensated.predicted_with_calibration.final_radial_rms_m | numbers) and
       (.compensated.predicted_with_calibration.drift_nmi_per_h | numbers)' estimate4h.json > /dev/null \
  || fail "prediction with the calibration: $(jq -c .compensated.predicted_with_calibration estimate4h.json)"

# The same log from the file, with --params and the noise the simulated unit
# declared (the defaults): the same figures.
expect_exit 0 "$rinscal" --batch --verify --log v.rlog --params truth.json --limits loose.json --noise defaults \
  --json log.json
[ "$(jq .compensated sim.json)" = "$(jq .compensated log.json)" ] || fail "log and simulation differ"
[ "$(jq -r .noise.gyro_origin sim.json) $(jq -r .noise.gyro_origin log.json)" = "unit defaults" ] \
  || fail "noise origins: $(jq -c .noise sim.json | head -c 200)"
# A log declares no noise: the prediction takes what its initial dwell shows
# where that is usable: the accelerometers' VRW; the gyros' white noise hides
# under the 0.2-arcsec pulses at 100 Hz, so they keep the default. It says
# so, and navigates as with the declared noise (the drift within 1 %).
expect_exit 0 "$rinscal" --batch --verify --log v.rlog --params truth.json --limits loose.json --json auto.json
grep -q "^noise: ARW 0.0005 deg/sqrt(h) (the default), VRW .* (identified from the data)" out.txt \
  || fail "noise line: $(grep '^noise' out.txt)"
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { r = a / b - 1; if (r < 0) r = -r; exit !(r <= t) }'; }
near "$(jq .compensated.drift_nmi_per_h auto.json)" "$(jq .compensated.drift_nmi_per_h sim.json)" 0.01 \
  || fail "drift $(jq .compensated.drift_nmi_per_h auto.json), declared $(jq .compensated.drift_nmi_per_h sim.json)"
[ "$(jq -r .noise.identified.format auto.json)" = rinscal-noise/1 ] || fail "identified noise: $(jq -c .noise auto.json | head -c 300)"
expect_exit 1 "$rinscal" --batch --verify --log v.rlog --params truth.json --limits tight.json --json tight_out.json
grep -q "drift limit: drift .* > 0.01 nmi/h: REJECTED" out.txt || fail "tight verdict: $(grep limit out.txt)"
[ "$(jq -r .verdict tight_out.json)" = fail ] || fail "tight json verdict"

# The report page: its text, and a picture of it for people.
pdftotext v.pdf v.txt
for w in "Verification by free inertial navigation" ACCEPTED "Radial error growth" "Noise-limited expectation" \
  "Figure 1. Radial position error" "Figure 2. Heading error" "verification 1 nmi/h" \
  "consistency with the calibration not judged"; do
  grep -q "$w" v.txt || fail "report lacks \"$w\""
done
pdftoppm -r 80 -png -singlefile v.pdf "$shots/report-verification"

# From an archived session: a 10-minute calibration archived, then its estimate
# verified and kept with it. Ten minutes of a short path leave about 0.8 nmi/h
# (the gyro biases to ~0.01 deg/h): a 0.5 nmi/h limit rejects it.
rc=0; "$rinscal" --batch --simulate --path "$root/tests/app/short_path.json" --duration 600 --rate 100 --db archive.sqlite --quiet || rc=$?
[ "$rc" -le 1 ] || fail "calibration exit $rc"
echo '{"format": "rinscal-limits/1", "max_drift_nmi_per_h": 0.5}' > half.json
expect_exit 1 "$rinscal" --batch --verify --log v.rlog --db archive.sqlite --session 1 --limits half.json
grep -q "archived with session 1" out.txt || fail "not archived: $(cat out.txt)"
[ "$(sqlite3 archive.sqlite "SELECT session_id || ' ' || verdict || ' ' || json_extract(result_json, '\$.format') FROM verifications")" = "1 fail rinscal-verify/1" ] \
  || fail "archive row: $(sqlite3 archive.sqlite 'SELECT * FROM verifications')"

# The device session runs a path with a repeated cycle on the emulator of the
# verification scenario (100x real time); its recording verifies like a simulation.
# shellcheck source=emulator.sh
source "$root/tests/app/emulator.sh"
cat > cycle.json <<'JSON'
{"format": "rinscal-path/1", "name": "4-position cycle", "end_s": 400, "steps": [],
 "repeat": {"start_s": 100, "period_s": 120, "until_s": 400, "steps": [
  {"start_s": 0, "axis": "inner", "angle_deg": 180, "rate_deg_s": 20, "accel_deg_s2": 20},
  {"start_s": 30, "axis": "outer", "angle_deg": 180, "rate_deg_s": 20, "accel_deg_s2": 20},
  {"start_s": 60, "axis": "inner", "angle_deg": -180, "rate_deg_s": 20, "accel_deg_s2": 20},
  {"start_s": 90, "axis": "outer", "angle_deg": -180, "rate_deg_s": 20, "accel_deg_s2": 20}]}}
JSON
start_emulator --scenario "$root/resources/scenarios/verification.json" --speed 100 --rate 100 --once \
  --idle-exit 20 --save-truth emu_truth.json
rc=0; "$rinscal" --batch --device "tcp://127.0.0.1:$port" --path cycle.json --save-log dev.rlog --tc 400 \
  > dev.txt 2> deverr.txt || rc=$?
[ "$rc" -le 1 ] || fail "device session exit $rc: $(cat deverr.txt)"
grep -q "^device session complete: 40000 samples recorded to dev.rlog, 0 gap(s)" dev.txt \
  || fail "device summary: $(grep 'device session' dev.txt)"
wait_emulator
expect_exit 0 "$rinscal" --batch --verify --log dev.rlog --params emu_truth.json --limits loose.json --json dev.json
[ "$(jq -r .attitude_reference dev.json)" = alignment ] || fail "device log declares no base attitude"
le "$(jq .compensated.drift_nmi_per_h dev.json)" "$(jq '3 * .compensated.predicted_drift_nmi_per_h' dev.json)" \
  || fail "device drift: $(jq -c .compensated dev.json)"

# Bad input, named.
expect_exit 2 "$rinscal" --batch --verify --log v.rlog
grep -q "needs --params P.json, --thermal T.json or --db ARCHIVE --session N" err.txt || fail "$(cat err.txt)"
expect_exit 2 "$rinscal" --batch --verify --log v.rlog --session 1
grep -q "\-\-session N goes with --db" err.txt || fail "$(cat err.txt)"
expect_exit 2 "$rinscal" --batch --verify --log v.rlog --db archive.sqlite --session 7
grep -q "session 7 has no parameter estimate" err.txt || fail "$(cat err.txt)"
echo '{"format": "rinscal-limits/1", "max_drift_nmi_per_h": -1}' > bad.json
expect_exit 2 "$rinscal" --batch --verify --log v.rlog --params truth.json --limits bad.json
grep -q "bad.json: max_drift_nmi_per_h: expected a number > 0" err.txt || fail "$(cat err.txt)"
echo '{"format": "rinscal-path/1", "end_s": 200, "steps": []}' > still.json
"$rinscal" --batch --simulate --path still.json --duration 200 --rate 100 --save-log still.rlog --quiet > /dev/null 2>&1 || true
expect_exit 2 "$rinscal" --batch --verify --log still.rlog --params truth.json
grep -q "still.rlog: cannot verify: the log never leaves its initial static dwell" err.txt || fail "$(cat err.txt)"
echo "ok"
