#!/usr/bin/env bash
# A thermal model put to use through rinscal --batch: --verify --thermal on a
# log at 35 degC navigates as the truth does, better than the model's
# parameters at its 20 degC reference; --at-temperature states the
# parameters (and their compensation); --compensation writes the model for
# the navigation computer, coefficients or a table; bad input exits 2 naming
# the cause. No display.
#
# thermal_35c.json: fit_thermal (order 1) of three sessions at 0, 20 and 40
# degC whose estimates are the verification scenario's truth plus c1 (T - 35)
# (c1: gyro bias 0.002, -0.0015, 0.001 deg/h per degC, gyro scale 0.5, -0.3,
# 0.4 ppm per degC, accelerometer bias -2, 1, 3 ug per degC, accelerometer
# scale 1, 0.5, -0.5 ppm per degC) with a sigma of 0.01 user units each: at
# 35 degC the model is the truth (to 1e-17 SI), at 20 degC 15 c1 off it.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
rinscal=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$here/common.sh"
model="$here/thermal_35c.json"
# |a - b| <= tol
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'; }

# 700 s of the verification scenario at 100 Hz (its first rotations start at 600 s), at 35 degC.
expect_exit 0 "$rinscal" --batch --verify --simulate --duration 700 --rate 100 --save-log plain.csv
awk -F, '/^#/ { print; next } /^t,/ { print $0 ",temperature_c"; next } { print $0 ",35" }' plain.csv > warm.csv
jq '.truth' "$root/resources/scenarios/verification.json" > truth.json

expect_exit 0 "$rinscal" --batch --verify --log warm.csv --params truth.json --json truth.json.out
expect_exit 0 "$rinscal" --batch --verify --log warm.csv --thermal "$model" --json thermal.json
grep -q "^thermal model: the parameters at each sample's temperature; the log 35.00 degC (35.00 to 35.00)" out.txt ||
  fail "thermal line: $(grep thermal out.txt)"
[ ! -s err.txt ] || fail "a warning within the model's range: $(cat err.txt)"
[ "$(jq -r '.thermal, .temperature.mean_c, .parameters' thermal.json | tr '\n' ' ')" = \
  "true 35 $model at the log's temperature " ] || fail "json: $(jq -c '{thermal, temperature, parameters}' thermal.json)"
[ "$(jq -r '.thermal' truth.json.out)" = false ] || fail "truth json thermal: $(jq .thermal truth.json.out)"
t=$(jq .compensated.max_position_error_m truth.json.out)
m=$(jq .compensated.max_position_error_m thermal.json)
near "$t" "$m" 0.001 || fail "thermal $m m against the truth's $t m"
# The model at its reference, 15 degC away from the log: worse.
expect_exit 0 "$rinscal" --batch --thermal "$model" --at-temperature 20 --json at20.json
expect_exit 0 "$rinscal" --batch --verify --log warm.csv --params at20.json --json at20.verify.json
r=$(jq .compensated.max_position_error_m at20.verify.json)
awk -v r="$r" -v m="$m" 'BEGIN { exit !(r > 2 * m) }' || fail "at 20 degC $r m, not worse than $m m"
echo "max position error: truth $t m, thermal model $m m, at the 20 degC reference $r m"
# A log without a temperature has nothing to follow.
expect_exit 2 "$rinscal" --batch --verify --log plain.csv --thermal "$model"
grep -q "plain.csv: no IMU temperature in the log: --thermal needs one" err.txt || fail "no temperature: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --verify --log warm.csv --thermal "$model" --params truth.json
grep -q "give one of --params FILE, --thermal FILE" err.txt || fail "both: $(cat err.txt)"

# The parameters at 35 degC: the truth, with the sigma of the model there.
expect_exit 0 "$rinscal" --batch --thermal "$model" --at-temperature 35 --json at35.json --compensation at35.comp
[ "$(jq -r '.format, .temperature_c' at35.json | tr '\n' ' ')" = "rinscal-params/1 35 " ] || fail "at35: $(head -c 300 at35.json)"
for f in .gyro.bias_dph .accel.bias_ug .gyro.scale_ppm .accel.scale_ppm; do
  for i in 0 1 2; do
    near "$(jq "$f[$i]" at35.json)" "$(jq "$f[$i]" truth.json)" 1e-9 || fail "$f[$i]: $(jq "$f[$i]" at35.json)"
  done
done
jq -e '.sigma.gyro.bias_dph[0] > 0' at35.json > /dev/null || fail "no sigma: $(jq -c .sigma.gyro at35.json)"
grep -q "^gyro.bias.x .* deg/h$" out.txt || fail "table: $(head -5 out.txt)"
[ "$(head -1 at35.comp)" = "# rinscal-compensation 1" ] || fail "at35.comp: $(head -1 at35.comp)"

# Beyond the fitted 0..40 degC the model extrapolates, and says so.
expect_exit 0 "$rinscal" --batch --thermal "$model" --at-temperature 60 --quiet
grep -q "60 degC is beyond the thermal model's range (0 to 40 degC): the model extrapolates" err.txt ||
  fail "extrapolation: $(cat err.txt)"

# The model for the navigation computer: coefficients, or a table over 0..40 degC by 10.
expect_exit 0 "$rinscal" --batch --thermal "$model" --compensation coeff.comp
[ "$(head -1 coeff.comp)" = "# rinscal-compensation 2" ] || fail "coeff.comp: $(head -1 coeff.comp)"
grep -q "^gyro_matrix_per_c = " coeff.comp && grep -q "^thermal_range_c = 0 40$" coeff.comp || fail "coefficients: $(grep -v '^#' coeff.comp)"
expect_exit 0 "$rinscal" --batch --thermal "$model" --compensation table.comp --table-step 10
[ "$(grep -c '^table_row = ' table.comp)" = 5 ] || fail "table rows: $(grep -c '^table_row' table.comp)"
grep -q "^table_row = 40 " table.comp || fail "last row: $(grep '^table_row' table.comp | tail -1 | cut -c1-40)"
expect_exit 0 "$rinscal" --batch --thermal "$model" --compensation wide.comp --table-step 25 --from -20 --to 60
[ "$(grep '^table_row' wide.comp | cut -d' ' -f3 | tr '\n' ' ')" = "-20 5 30 55 60 " ] || fail "wide rows"

# Bad input: exit 2, saying why.
expect_exit 2 "$rinscal" --batch --thermal "$model" --compensation x.comp --table-step 0
grep -q "table step 0 degC: it must be positive" err.txt || fail "step: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --thermal "$model" --at-temperature 300
grep -q -- "--at-temperature: 300 degC is beyond -100..200 degC" err.txt || fail "300: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --thermal "$model"
grep -q "give --at-temperature C, --compensation OUT or --verify" err.txt || fail "nothing: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --thermal missing.json --at-temperature 20
grep -q "missing.json" err.txt || fail "missing: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --thermal "$model" --at-temperature 20 --table-step 5 --compensation x.comp
grep -q -- "--table-step goes with --compensation OUT without --at-temperature" err.txt || fail "table at T: $(cat err.txt)"
[ ! -e x.comp ] || fail "a failed job wrote its file"
echo "thermal use: all checks passed"
