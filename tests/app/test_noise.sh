#!/usr/bin/env bash
# Noise from the data, end to end through rinscal --batch:
# --allan recovers the simulated noise of a Table 2 log and of a static log
# with bias instability; a calibration identifies a noisier unit's noise and
# is not accepted on a sigma its data contradict; --settings and --noise
# errors name their field. No display.
set -euo pipefail
default=$(cd "$(dirname "$0")/../.." && pwd)/resources/scenarios/default.json
rinscal=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"
# |a/b - 1| <= tol
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { r = a / b - 1; if (r < 0) r = -r; exit !(r <= t) }'; }

# A Table 2 log, 200 Hz, of a unit three times noisier than the defaults, without
# pulse quantization (undithered 0.2-arcsec pulses hide the gyros' white noise
# under a pattern the four IEEE 952 terms do not describe; docs/accuracy.md).
jq '.rate_hz = 200 | .sensors.gyro_arw_deg_sqrt_h = 0.0015 | .sensors.accel_vrw_ug_sqrt_hz = 60
    | .sensors.gyro_quantum_arcsec = 0 | .sensors.accel_quantum_m_s = 0' "$default" > noisy.json
expect_exit 1 "$rinscal" --batch --simulate --scenario noisy.json --seed 3 --save-log noisy.rlog --save-truth truth.json
expect_exit 0 "$rinscal" --batch --allan --log noisy.rlog --json noise.json --csv allan.csv
grep -q "19 static dwell(s)" out.txt || fail "dwells: $(head -1 out.txt)"
[ "$(jq -r .format noise.json)" = rinscal-noise/1 ] || fail "noise format"
# Within 10 %: the Allan deviation of 1636 s of dwells gives the white noise to about 1 % (1-sigma).
for a in 0 1 2; do
  near "$(jq ".gyro.arw_deg_sqrt_h[$a]" noise.json)" 0.0015 0.10 || fail "ARW axis $a: $(jq -c .gyro noise.json)"
  near "$(jq ".accel.vrw_ug_sqrt_hz[$a]" noise.json)" 60 0.10 || fail "VRW axis $a: $(jq -c .accel noise.json)"
done
[ "$(jq '.gyro.bias_instability_deg_h | max' noise.json)" = 0 ] || fail "white noise called bias instability: $(jq -c .terms.gyro noise.json)"
head -2 allan.csv | tail -1 | grep -q "^tau_s,gyro_x_deg_h" || fail "csv header"
[ "$(grep -vc '^#\|^tau' allan.csv)" -ge 10 ] || fail "csv rows: $(wc -l < allan.csv)"

# The calibration is told nothing: it identifies the noise, and its sigma holds.
expect_exit 1 "$rinscal" --batch --log noisy.rlog --truth truth.json --json result.json --acceptance verdict.json
grep -q "^noise: ARW 0.0015.* (identified from the data), VRW 60.* (identified from the data)" out.txt \
  || fail "noise line: $(grep '^noise' out.txt)"
z=$(sed -n 's/^summary: .*RMS(error\/sigma) = \([0-9.]*\)$/\1/p' out.txt)
awk -v z="$z" 'BEGIN { exit !(z >= 0.6 && z <= 1.5) }' || fail "RMS(error/sigma) $z with the identified noise"
[ "$(jq -r .noise.accel_origin result.json)" = identified ] || fail "result json noise origin"
[ "$(jq -r .noise.identified.format result.json)" = rinscal-noise/1 ] || fail "result json identification"
[ "$(jq -r .noise.gyro_origin verdict.json)" = identified ] || fail "acceptance json noise"
# The same log with the noise fixed at the defaults: its errors exceed its sigma, and the
# data say so: rejected on consistency (exit 1) with the reason, whatever the limits.
expect_exit 1 "$rinscal" --batch --log noisy.rlog --truth truth.json --noise defaults --acceptance fixed.json \
  --report fixed.pdf
grep -q "consistency: accelerometer x: the data show white noise 6[0-9.]* +- .* ug/sqrt(Hz), above the filter's 20" out.txt \
  || fail "no consistency failure: $(grep -A4 '^acceptance' out.txt)"
grep -q "consistency: gyro x: the data show white noise 0.001" out.txt || fail "no gyro consistency failure"
[ "$(jq .consistency.ok fixed.json)" = false ] || fail "acceptance json consistency"
# The report's noise page says the same.
pdftotext -layout fixed.pdf fixed.txt
grep -q "Sensor noise" fixed.txt || fail "no noise page in the report"
grep -q "The filter used ARW 0.0005 deg/.h (the default) and VRW 20 ug/.Hz (the default)" fixed.txt \
  || fail "report noise sentence: $(grep -A2 'Sensor noise' fixed.txt)"
grep -q "Consistency: FAILED, the calibration is not accepted on its sigma" fixed.txt || fail "report consistency"
grep -Eq "accel x +60(\.[0-9])? . 0\.[0-9] ug/.Hz" fixed.txt || fail "report noise table: $(grep 'accel x' fixed.txt)"
# A settings file that sets the noise is taken as given, and checked all the same.
echo '{"format": "rinscal-settings/1", "noise": {"gyro_arw_deg_sqrt_h": 0.0015, "accel_vrw_ug_sqrt_hz": 60}}' > set.json
expect_exit 1 "$rinscal" --batch --log noisy.rlog --settings set.json --noise settings
grep -q "^noise: ARW 0.0015 deg/sqrt(h) (from the settings), VRW 60 ug/sqrt(Hz) (from the settings)" out.txt \
  || fail "settings noise: $(grep '^noise' out.txt)"
grep -q "consistency" out.txt && fail "consistent settings reported inconsistent: $(grep consistency out.txt)"

# A static log with flicker bias instability: --allan finds it within a factor of 1.5.
jq '.rate_hz = 200 | .path = {"format": "rinscal-path/1", "end_s": 1800, "steps": []}
    | .sensors.gyro_quantum_arcsec = 0 | .sensors.accel_quantum_m_s = 0
    | .sensors.gyro_bias_model = "flicker" | .sensors.gyro_bias_instability_dph = 0.01 | .sensors.gyro_bias_tau_s = 100
    | .sensors.accel_bias_model = "flicker" | .sensors.accel_bias_instability_ug = 20 | .sensors.accel_bias_tau_s = 100' \
  "$default" > static.json
"$rinscal" --batch --simulate --scenario static.json --seed 4 --save-log static.rlog --quiet > /dev/null 2>&1 || true
expect_exit 0 "$rinscal" --batch --allan --log static.rlog --json static_noise.json
for a in 0 1 2; do
  b=$(jq ".gyro.bias_instability_deg_h[$a]" static_noise.json)
  awk -v b="$b" 'BEGIN { exit !(b >= 0.01 / 1.5 && b <= 0.01 * 1.5) }' || fail "gyro BI axis $a: $b, not 0.01 deg/h"
  b=$(jq ".accel.bias_instability_ug[$a]" static_noise.json)
  awk -v b="$b" 'BEGIN { exit !(b >= 20 / 1.5 && b <= 20 * 1.5) }' || fail "accel BI axis $a: $b, not 20 ug"
done

# A log with no static dwell of 10 s: --allan is bad input, naming the file and why.
jq '.rate_hz = 200 | .duration_s = 120 | .path = {"format": "rinscal-path/1", "end_s": 120,
    "steps": [{"start_s": 0, "axis": "inner", "angle_deg": 2350, "rate_deg_s": 20, "accel_deg_s2": 100}]}' \
  "$default" > spinning.json
"$rinscal" --batch --simulate --scenario spinning.json --save-log spinning.rlog --quiet > /dev/null 2>&1 || true
expect_exit 2 "$rinscal" --batch --allan --log spinning.rlog
grep -q "spinning.rlog: no static dwell of at least 10 s in the data to identify the noise from" err.txt \
  || fail "no-dwell message: $(cat err.txt)"

# Bad settings and options: exit 2 naming the field.
echo '{"format": "rinscal-settings/1", "noise": {"gyro_arw": 1}}' > unknown.json
expect_exit 2 "$rinscal" --batch --log noisy.rlog --settings unknown.json
grep -q "unknown.json: noise.gyro_arw: unknown field" err.txt || fail "unknown field: $(cat err.txt)"
echo '{"format": "rinscal-settings/1", "noise": {"accel_vrw_ug_sqrt_hz": -5, "gyro_arw_deg_sqrt_h": 0.001}}' > negative.json
expect_exit 2 "$rinscal" --batch --log noisy.rlog --settings negative.json
grep -q "negative.json: noise.accel_vrw_ug_sqrt_hz" err.txt || fail "negative noise: $(cat err.txt)"
echo '{"format": "rinscal-settings/1", "noise": {"gyro_arw_deg_sqrt_h": 0.001}}' > half.json
expect_exit 2 "$rinscal" --batch --log noisy.rlog --settings half.json
grep -q "half.json: noise.gyro_arw_deg_sqrt_h and noise.accel_vrw_ug_sqrt_hz are set together" err.txt || fail "half noise: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --log noisy.rlog --noise loud
grep -q -- "--noise: expected auto, settings or defaults, got \"loud\"" err.txt || fail "bad --noise: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --log noisy.rlog --noise settings
grep -q -- "--noise settings: give --settings FILE" err.txt || fail "--noise settings without a file: $(cat err.txt)"
echo "noise identification end to end ok"
