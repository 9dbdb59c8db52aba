#!/usr/bin/env bash
# End to end: one simulated session calibrated again from copies of its log at
# 0, 20, 40 and 20.5 degC (the last cooling at 6 degC/h), all archived for one
# unit; --thermal-fit over them. The estimates are the same at every
# temperature, so c1 is 0 and the sigmas are the closed forms of equal weights.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rinscal=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$here/common.sh"

# 300 s, five turns: enough for a session the loose limits accept.
cat > short.json <<'PATH'
{"format": "rinscal-path/1", "name": "thermal test", "end_s": 300, "steps": [
 {"start_s": 60, "axis": "outer", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 110, "axis": "inner", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 160, "axis": "outer", "angle_deg": 180, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 210, "axis": "inner", "angle_deg": 180, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 260, "axis": "outer", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20}]}
PATH
echo '{"format": "rinscal-limits/1", "name": "short test session"}' > loose.json
run() { "$rinscal" --batch --limits loose.json --noise defaults --db a.sqlite --unit TH-1 --quiet "$@"; }
# The simulated session's log has no temperature: it is left out, and says why.
run --simulate --path short.json --rate 100 --duration 300 --seed 7 --save-log s.csv --json sim.json
# T0 + rate x t / 3600 in a last column (degC, rate degC/h).
with_temperature() {
  awk -v t0="$1" -v rate="$2" -F, '/^#/ { print; next }
    /^t,/ { print $0 ",temperature_c"; next }
    { printf "%s,%.3f\n", $0, t0 + rate * $1 / 3600 }' s.csv > "$3"
}
with_temperature 0 0 t0.csv
with_temperature 20 0 t20.csv
with_temperature 40 0 t40.csv
with_temperature 20.75 -6 t20c.csv  # 20.75 to 20.25 degC over 300 s: mean 20.5, cooling
for f in t0 t20 t40 t20c; do run --log $f.csv; done


# Change limits compare like with like: the previous accepted set's session was
# 40 degC away, outside the limits' 5 degC window, so no change limit applies;
# within the window it does.
cat > change.json <<'LIM'
{"format": "rinscal-limits/1", "name": "change only",
 "groups": {"accel_bias": {"unit": "ug", "max_change": 50}}, "change_temperature_window_c": 5}
LIM
judge() { "$rinscal" --batch --limits change.json --noise defaults --db b.sqlite --unit TH-2 "$@"; }
judge --log t0.csv --quiet
expect_exit 0 judge --log t40.csv --acceptance acc40.json
grep -q "change limits against: no earlier session within 5 degC: change limit not applied (the previous accepted set at 0.0 degC, this session at 40.0 degC)" \
  out.txt || fail "window: $(grep change out.txt)"
[ "$(jq -r .change_reference.kind acc40.json)" = "none" ] || fail "kind $(jq -c .change_reference acc40.json)"
expect_exit 0 judge --log t20c.csv --acceptance acc20.json
expect_exit 0 judge --log t20.csv --acceptance acc20.json
[ "$(jq -r .change_reference.kind acc20.json)" = "previous" ] || fail "kind $(jq -c .change_reference acc20.json)"
grep -q "change limits against: the previous accepted set at 20.5 degC (this session at 20.0 degC)" out.txt \
  || fail "within the window: $(grep change out.txt)"

expect_exit 0 "$rinscal" --batch --thermal-fit --db a.sqlite --unit TH-1 --save-thermal th.json
grep -q "1 accepted session(s) left out: their log had no temperature" err.txt || fail "left out: $(cat err.txt)"
grep -q "^thermal fit of unit TH-1 in .*a.sqlite: 4 accepted session(s) with a temperature$" out.txt \
  || fail "summary: $(head -3 out.txt)"
grep -Eq "^ +5 +20.50 +-6.00  cooling" out.txt || fail "the cooling session: $(cat out.txt)"
grep -Eq "^ +3 +20.00 +0.00  heating" out.txt || fail "the heating session: $(cat out.txt)"
grep -q "sessions 3 (20.00 degC) - 5 (20.50 degC)" out.txt || fail "hysteresis pair: $(cat out.txt)"
[ "$(jq -r .format th.json)" = "rinscal-thermal/1" ] || fail "format"
[ "$(jq -c .temperature_range_c th.json)" = "[0,40]" ] || fail "range $(jq -c .temperature_range_c th.json)"
[ "$(jq '[.order[]] | unique' -c th.json)" = "[1]" ] || fail "orders: $(jq -c .order th.json)"
[ "$(jq '.sessions | length' th.json)" = "4" ] || fail "sessions"
# d = -20, 0, 20, 0.5 about 20 degC, equal sigmas s: sigma(p_ref) = s sqrt(S2 / D) and
# sigma(c1) = s sqrt(S0 / D), S0 = 4, S1 = 0.5, S2 = 800.25, D = S0 S2 - S1^2; p_ref the
# estimate, c1 0 (to rounding).
jq -r '[.gyro.bias_dph[0], .sigma.gyro.bias_dph[0], .accel.bias_ug[2], .sigma.accel.bias_ug[2]] | @tsv' sim.json > est.txt
jq -r '[.at_reference.gyro.bias_dph[0], .sigma.at_reference.gyro.bias_dph[0], .sigma.per_c.gyro.bias_dph[0],
        .per_c.gyro.bias_dph[0], .at_reference.accel.bias_ug[2], .sigma.at_reference.accel.bias_ug[2],
        .per_c.accel.bias_ug[2]] | @tsv' th.json > fit.txt
paste est.txt fit.txt | awk '{
  d = 4 * 800.25 - 0.25; kr = sqrt(800.25 / d); k1 = sqrt(4 / d)
  if ((($5 - $1) ^ 2) > (1e-9 * $2) ^ 2) { print "gyro x bias p_ref " $5 " vs " $1; bad = 1 }
  if ((($6 - $2 * kr) ^ 2) > (1e-9 * $2) ^ 2) { print "gyro x bias sigma(p_ref) " $6 " vs " $2 * kr; bad = 1 }
  if ((($7 - $2 * k1) ^ 2) > (1e-9 * $2) ^ 2) { print "gyro x bias sigma(c1) " $7 " vs " $2 * k1; bad = 1 }
  if (($8 ^ 2) > (1e-9 * $2) ^ 2) { print "gyro x bias c1 " $8; bad = 1 }
  if ((($9 - $3) ^ 2) > (1e-9 * $4) ^ 2) { print "accel z bias p_ref " $9 " vs " $3; bad = 1 }
  if ((($10 - $4 * kr) ^ 2) > (1e-9 * $4) ^ 2) { print "accel z bias sigma(p_ref)"; bad = 1 }
  if (($11 ^ 2) > (1e-9 * $4) ^ 2) { print "accel z bias c1 " $11; bad = 1 }
  exit bad }' || fail "the coefficients are not the closed forms"
[ "$(jq '.hysteresis.pairs | length' th.json)" = "1" ] || fail "one hysteresis pair"

# The thermal report: the coefficient table in user units, as the JSON has it
# (p(T_ref) to its 6 printed digits, the closed-form sigma(c1) to its 3).
expect_exit 0 "$rinscal" --batch --thermal-fit --db a.sqlite --unit TH-1 --report th.pdf --quiet
pdftotext -layout th.pdf th.txt
for text in "Thermal model" "Campaign" "Hysteresis" "Coefficients" "T_ref = 20.0 °C" "cooling"; do
  grep -qF "$text" th.txt || fail "no \"$text\" in the report"
done
row=$(grep -E '^ *gyro\.bias\.x +deg/h +1 ' th.txt) || fail "no gyro.bias.x row: $(cat th.txt)"
jq -r '[.at_reference.gyro.bias_dph[0], .sigma.per_c.gyro.bias_dph[0]] | @tsv' th.json |
  awk -v row="$row" '{ split(row, c, " +"); i = (c[1] == "" ? 2 : 1)
    if ((c[i + 3] - $1) ^ 2 > (1e-5 * $1) ^ 2) { print "p(T_ref) " c[i + 3] " vs " $1; exit 1 }
    if ((c[i + 6] - $2) ^ 2 > (2e-3 * $2) ^ 2) { print "sigma(c1) " c[i + 6] " vs " $2; exit 1 } }' ||
  fail "the report's gyro.bias.x row: $row"
# In Chinese, the parameter names as they are.
expect_exit 0 "$rinscal" --batch --thermal-fit --db a.sqlite --unit TH-1 --report th_zh.pdf --language zh_CN --quiet
pdftotext -layout th_zh.pdf - | perl -CSD -MUnicode::Normalize -pe 's/([\x{2F00}-\x{2FD5}])/NFKC($1)/ge' > th_zh.txt
for text in "温度模型" "温度试验" "迟滞" "温度系数" "降温" "gyro.bias.x"; do
  grep -qF "$text" th_zh.txt || fail "no \"$text\" in the Chinese report"
done

# Order 2 asked: three plateaus (20 and 20.5 degC are one), so it is fitted.
expect_exit 0 "$rinscal" --batch --thermal-fit --db a.sqlite --unit TH-1 --order 2 --reference-c 25 \
  --save-thermal th2.json --quiet
[ "$(jq '[.order[]] | unique' -c th2.json)" = "[2]" ] || fail "order 2: $(jq -c .order th2.json)"
[ "$(jq .reference_c th2.json)" = "25" ] || fail "reference"

expect_exit 2 "$rinscal" --batch --thermal-fit --db a.sqlite --unit TH-1 --order 3
grep -q -- '--order: expected auto, 1 or 2, got "3"' err.txt || fail "order message: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --thermal-fit --db a.sqlite --unit TH-1 --reference-c 300
grep -q -- '--reference-c: expected a temperature within -100..200 degC' err.txt || fail "reference: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --thermal-fit --db a.sqlite
grep -q -- '--thermal-fit needs --unit SERIAL' err.txt || fail "no unit: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --thermal-fit --db a.sqlite --unit NOPE
grep -q "unit NOPE, 0 accepted session(s) with a temperature: a thermal fit needs sessions at two temperatures" \
  err.txt || fail "unknown unit: $(cat err.txt)"
# The temperature is the archive's, kept at calibration: a log changed or gone since changes nothing.
rm t40.csv
expect_exit 0 "$rinscal" --batch --thermal-fit --db a.sqlite --unit TH-1 --save-thermal th3.json --quiet
cmp -s th.json th3.json || fail "the fit changed without its log"
echo "thermal fit: ok"
