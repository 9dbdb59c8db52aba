#!/usr/bin/env bash
# End to end: the guard band of rinscal-limits/1 on an estimate near its
# change limit. Session 1 of a unit becomes its active set; session 2's change
# in gyro.bias.x is c with 1-sigma s (read from a first run), and its limit is
# made |c| + 1.5 s: met at k = 0 and k = 1, not at k = 2, where the verdict,
# the table and rinscal-acceptance/1 name the guard band as what decided the
# row. A bad guard_band_sigma is refused naming the field.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rinscal=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"

cp "$here/short_path.json" short.json
echo '{"format": "rinscal-limits/1", "name": "no limits"}' > loose.json
sim=(--batch --simulate --path short.json --rate 100 --duration 600 --noise defaults)
"$rinscal" "${sim[@]}" --seed 7 --limits loose.json --db base.sqlite --unit G-1 --quiet
"$rinscal" "${sim[@]}" --seed 8 --limits loose.json --save-log s8.rlog --quiet

# Session 2 judged against the archive as it stands after session 1: each run on its own copy,
# so that no run's verdict becomes the next one's reference.
judge() {  # judge NAME LIMITS: exit code in rc, stdout in NAME.txt, the acceptance in NAME.json
  cp base.sqlite "$1.sqlite"
  rc=0
  "$rinscal" --batch --log s8.rlog --noise defaults --limits "$2" --db "$1.sqlite" --unit G-1 \
    --acceptance "$1.json" > "$1.txt" 2> "$1.err" || rc=$?
}
judge probe loose.json
[ "$rc" -eq 0 ] || fail "probe: exit $rc ($(cat probe.err))"
[ "$(jq -r .compared_with_previous probe.json)" = true ] || fail "probe not compared with session 1"
row='.parameters[] | select(.name == "gyro.bias.x")'
change=$(jq "$row | .change" probe.json)
sigma=$(jq "$row | .sigma" probe.json)
limit=$(awk -v c="$change" -v s="$sigma" 'BEGIN { if (c < 0) c = -c; printf "%.6g", c + 1.5 * s }')
for k in 0 1 2; do
  cat > "k$k-limits.json" <<LIMITS
{"format": "rinscal-limits/1", "name": "guard test k=$k", "guard_band_sigma": $k,
 "parameters": {"gyro.bias.x": {"max_change": $limit}}}
LIMITS
done
judge k0 k0-limits.json
[ "$rc" -eq 0 ] || fail "k=0: exit $rc (change $change, sigma $sigma, limit $limit)"
grep -q "^acceptance: ACCEPTED" k0.txt || fail "k=0 verdict: $(grep acceptance k0.txt)"
grep -q "guard band" k0.txt && fail "k=0 names a guard band: $(grep 'guard band' k0.txt)"
[ "$(jq 'has("guard_band")' k0.json)" = false ] || fail "k=0 acceptance has a guard band"
judge k1 k1-limits.json
[ "$rc" -eq 0 ] || fail "k=1: exit $rc (change $change, sigma $sigma, limit $limit)"
grep -q "^guard band: 1 sigma .*; it decided no row" k1.txt || fail "k=1 guard line: $(grep guard k1.txt)"
jq -e '.guard_band.sigma == 1 and .guard_band.decided == []' k1.json > /dev/null || fail "k=1: $(jq -c .guard_band k1.json)"
judge k2 k2-limits.json
[ "$rc" -eq 1 ] || fail "k=2: exit $rc, not 1 (change $change, sigma $sigma, limit $limit)"
grep -q "^guard band: 2 sigma .*; it decided gyro.bias.x$" k2.txt || fail "k=2 guard line: $(grep guard k2.txt)"
grep -q "^acceptance: REJECTED against guard test k=2, 1 parameter(s) failed" k2.txt || fail "k=2 verdict"
grep -Eq "^gyro.bias.x .* FAIL \(guard band\)$" k2.txt || fail "k=2 table row: $(grep '^gyro.bias.x' k2.txt)"
grep -Eq "^  gyro.bias.x +FAIL: \|change\| .* \+ 2 x 1-sigma .* exceeds .* deg/h \(guard band\)$" k2.txt ||
  fail "k=2 reason: $(grep 'FAIL:' k2.txt)"
jq -e '.guard_band.sigma == 2 and .guard_band.decided == ["gyro.bias.x"]' k2.json > /dev/null ||
  fail "k=2: $(jq -c .guard_band k2.json)"
[ "$(jq "$row | .guard_band_decided" k2.json)" = true ] || fail "k=2 row not marked"
# The row's guard band is 2 sigma in the row's unit.
jq -e "$row | (.guard_band - 2 * .sigma | fabs) < 1e-12 * .sigma" k2.json > /dev/null ||
  fail "k=2 guard band: $(jq -c "$row" k2.json)"

for bad in -1 '"2"'; do
  echo "{\"format\": \"rinscal-limits/1\", \"guard_band_sigma\": $bad}" > bad.json
  expect_exit 2 "$rinscal" --batch --log s8.rlog --limits bad.json
  grep -q "bad.json: guard_band_sigma: expected a number >= 0 (multiples of the 1-sigma)" err.txt ||
    fail "bad guard band $bad: $(cat err.txt)"
done
echo "guard band: change $change, sigma $sigma deg/h, limit $limit: k=0 and k=1 pass, k=2 fails on the guard band"
