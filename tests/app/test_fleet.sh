#!/usr/bin/env bash
# End to end: a lot of simulated units of one truth (different noise seeds)
# archived, then a unit whose gyro x bias is planted 0.3 deg/h off (about 11 of
# its sigma); --fleet names it, and only it, and ignores what is not an
# accepted session. Models come from the units table, which no batch job
# writes yet: set with sqlite3.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rinscal=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$here/common.sh"

cat > short.json <<'PATH'
{"format": "rinscal-path/1", "name": "fleet test", "end_s": 300, "steps": [
 {"start_s": 60, "axis": "outer", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 110, "axis": "inner", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 160, "axis": "outer", "angle_deg": 180, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 210, "axis": "inner", "angle_deg": 180, "rate_deg_s": 20, "accel_deg_s2": 20},
 {"start_s": 260, "axis": "outer", "angle_deg": 90, "rate_deg_s": 20, "accel_deg_s2": 20}]}
PATH
echo '{"format": "rinscal-limits/1", "name": "short test session"}' > loose.json
# The default scenario with its gyro x bias, -0.01955 deg/h, planted at +0.28045.
jq '.truth.gyro.bias_dph[0] += 0.3' "$here/../../resources/scenarios/default.json" > planted.json
sim() { "$rinscal" --batch --simulate --path short.json --rate 100 --duration 300 --noise defaults --db a.sqlite --quiet "$@"; }
for i in 1 2 3 4 5 6 7 8; do sim --limits loose.json --unit FL-$i --seed $((10 + i)); done

expect_exit 0 "$rinscal" --batch --fleet --db a.sqlite
grep -q "^fleet in a.sqlite: 8 unit(s), each by its latest accepted session$" out.txt || fail "summary: $(head -2 out.txt)"
grep -qx "no unit stands out" out.txt || fail "identical units: $(cat out.txt)"

# The planted unit; FL-2's later session of the planted truth is rejected by the default limits (a
# 5-minute session's sigmas are beyond them), FL-11 has only such a session, FL-10 another model.
sim --limits loose.json --unit FL-9 --seed 19 --scenario planted.json --json fl9.json
expect_exit 1 sim --unit FL-2 --seed 20 --scenario planted.json
expect_exit 1 sim --unit FL-11 --seed 21
sim --limits loose.json --unit FL-10 --seed 22
sqlite3 a.sqlite "UPDATE units SET model = 'RINS-A' WHERE serial LIKE 'FL-_'; UPDATE units SET model = 'RINS-B' WHERE serial = 'FL-10'"

expect_exit 0 "$rinscal" --batch --fleet --db a.sqlite --json fleet.json
grep -q "^fleet in a.sqlite: 10 unit(s)" out.txt || fail "summary: $(head -2 out.txt)"
grep -q "^not counted, no accepted session with a sigma: FL-11$" out.txt || fail "uncounted: $(cat out.txt)"
grep -Eq "^gyro.bias.x +deg/h .* FL-9 \(\+[0-9.]+\)$" out.txt || fail "gyro x row: $(grep gyro.bias.x out.txt)"
grep -q "^1 unit(s) stand out:$" out.txt || fail "stand out: $(cat out.txt)"
grep -qx "  FL-9: gyro.bias.x" out.txt || fail "FL-9 line: $(cat out.txt)"
grep -Eq "^FL-2 +RINS-A +2 " out.txt || fail "FL-2 by its accepted session 2: $(grep FL-2 out.txt)"
[ "$(jq -r .format fleet.json)" = "rinscal-fleet/1" ] || fail "format"
[ "$(jq -c .outlier_units fleet.json)" = '["FL-9"]' ] || fail "outliers $(jq -c .outlier_units fleet.json)"
[ "$(jq -c .uncounted fleet.json)" = '["FL-11"]' ] || fail "uncounted $(jq -c .uncounted fleet.json)"
[ "$(jq '.units | length' fleet.json)" = 10 ] || fail "units"
# The planted unit's value is its own calibration's (fl9.json), within 3 sigma of the planted truth;
# the median within 3 typical sigma of the common truth; z as (value - median) / scale (the
# values are user units, through JSON and back: to 1e-12).
jq -r --slurpfile e fl9.json --slurpfile t planted.json '.parameters["gyro.bias.x"] as $p
  | (.units | map(.serial) | index("FL-9")) as $i
  | [$p.values[$i], $e[0].gyro.bias_dph[0], $e[0].sigma.gyro.bias_dph[0], $t[0].truth.gyro.bias_dph[0],
     $p.median, $p.typical_sigma, $p.scale, $p.z[$i], $p.outliers[0].unit, $p.outliers[0].z] | @tsv' fleet.json |
  awk '{ if (($1 - $2) ^ 2 > (1e-12 * $2) ^ 2) { print "value " $1 " vs the session estimate " $2; bad = 1 }
         if (($1 - $4) ^ 2 > (3 * $3) ^ 2) { print "planted unit " $1 " vs truth " $4 " sigma " $3; bad = 1 }
         if (($5 + 0.01955) ^ 2 > (3 * $6) ^ 2) { print "median " $5 " vs truth -0.01955"; bad = 1 }
         if ((($1 - $5) / $7 - $8) ^ 2 > 1e-18) { print "z " $8 " vs " ($1 - $5) / $7; bad = 1 }
         if ($9 != "FL-9" || $10 != $8 || $8 < 3.5) { print "outlier " $9 " " $10; bad = 1 }
         printf "gyro x bias: FL-9 %.4f deg/h (truth %.4f), median %.4f, scale %.4f, z %.1f\n", $1, $4, $5, $7, $8 }
       END { exit bad }' || fail "figures"

expect_exit 0 "$rinscal" --batch --fleet --db a.sqlite --model RINS-A --json a.json
grep -q "^fleet in a.sqlite of model RINS-A: 9 unit(s)" out.txt || fail "model A: $(head -1 out.txt)"
[ "$(jq -c '[.model, .outlier_units, .uncounted]' a.json)" = '["RINS-A",["FL-9"],[]]' ] || fail "model A: $(jq -c . a.json | head -c 300)"
expect_exit 0 "$rinscal" --batch --fleet --db a.sqlite --model RINS-B
grep -qx "no unit stands out" out.txt || fail "model B: $(cat out.txt)"
expect_exit 2 "$rinscal" --batch --fleet --db a.sqlite --model RINS-C
grep -qx 'rinscal: a.sqlite: no unit of model "RINS-C"; the archive'"'"'s models: (none), RINS-A, RINS-B' err.txt \
  || fail "unknown model: $(cat err.txt)"
echo "fleet ok"
