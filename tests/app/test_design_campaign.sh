#!/usr/bin/env bash
# Campaign planning through rinscal --batch --design-campaign with a given
# path (the 600 s test path; no design, so it takes no time): the plateaus up,
# and up and down, their approach, the given soak and the totals against hand
# arithmetic in rinscal-campaign/1, the soak from the time constant; bad input
# exits 2 with a message naming the cause and writes no file. No display.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rinscal=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$here/common.sh"
path="$here/short_path.json"

# 0..40 by 10 from 20 degC ambient at 2 degC/min, 1 h soaks: ramps of 10, 5, 5, 5 and 5 min
# (30 min), 5 soaks of 3600 s and 5 paths of 600 s: 1800 + 18000 + 3000 = 22800 s.
expect_exit 0 "$rinscal" --batch --design-campaign --from 0 --to 40 --step 10 --soak-s 3600 \
  --chamber-rate-c-per-min 2 --path "$path" --save-campaign up.json
[ "$(jq -r .format up.json)" = rinscal-campaign/1 ] || fail "format: $(head -c 200 up.json)"
[ "$(jq -c '[.plateaus[].temperature_c]' up.json)" = "[0,10,20,30,40]" ] || fail "plateaus: $(jq -c '[.plateaus[].temperature_c]' up.json)"
[ "$(jq -c '[.plateaus[].approach]' up.json)" = '["cooling","heating","heating","heating","heating"]' ] ||
  fail "approach: $(jq -c '[.plateaus[].approach]' up.json)"
[ "$(jq -c '.totals | [.plateaus, .transition_s, .soak_s, .path_s, .total_s]' up.json)" = "[5,1800,18000,3000,22800]" ] ||
  fail "totals: $(jq -c .totals up.json)"
[ "$(jq -r '.soak.rule' up.json)" = given ] || fail "soak rule: $(jq -c .soak up.json)"
[ "$(jq -r '.path.format, .path.end_s' up.json | tr '\n' ' ')" = "rinscal-path/1 600 " ] || fail "path: $(jq -c .path up.json)"
# The third path starts after 10 + 5 + 5 min of ramps, three soaks and two paths: 1200 + 10800 + 1200 s.
[ "$(jq '.plateaus[2].path_start_s' up.json)" = 13200 ] || fail "start: $(jq '.plateaus[2]' up.json)"
grep -q "^chamber time 6.33 h: ramps 0.50 h, soaks 5.00 h, paths 0.83 h" out.txt || fail "summary: $(tail -2 out.txt)"

# Up and down: back through 30, 20, 10 and 0 while cooling; the soak from the
# time constant, 1200 ln(20 (1 - e^-0.5) / 0.1) = 5238.68 s after a 10 degC step at 1 degC/min.
expect_exit 0 "$rinscal" --batch --design-campaign --from 0 --to 40 --step 10 --up-and-down --path "$path" \
  --save-campaign both.json
[ "$(jq -c '[.plateaus[].temperature_c]' both.json)" = "[0,10,20,30,40,30,20,10,0]" ] ||
  fail "up and down: $(jq -c '[.plateaus[].temperature_c]' both.json)"
[ "$(jq -r '.plateaus[5].approach' both.json)" = cooling ] || fail "way back: $(jq '.plateaus[5]' both.json)"
awk -v s="$(jq '.plateaus[3].soak_s' both.json)" 'BEGIN { exit !(s > 5238.67 && s < 5238.69) }' ||
  fail "soak: $(jq '.plateaus[3].soak_s' both.json)"
[ "$(jq -r '.soak.rule' both.json)" = time-constant ] || fail "soak rule: $(jq -c .soak both.json)"
grep -q "^campaign: 9 plateaus, 0 to 40 degC by 10 degC and back down" out.txt || fail "header: $(head -1 out.txt)"

# Bad input: exit 2, saying why, and no file.
bad() {
  expect_exit 2 "$rinscal" --batch --design-campaign --path "$path" --save-campaign x.json "${@:2}"
  grep -qF -e "$1" err.txt || fail "$*: $(cat err.txt)"
}
bad "from 50 degC is above to 40 degC" --from 50 --to 40 --step 10
bad "step 0 degC: the step must be positive" --from 0 --to 40 --step 0
bad "step -10 degC: the step must be positive" --from 0 --to 40 --step -10
bad "to 250 degC is beyond -100..200 degC" --from 0 --to 250 --step 10
bad "from -150 degC is beyond -100..200 degC" --from -150 --to 0 --step 10
bad "needs --from C --to C --step C" --from 0 --to 40
bad "--step: expected a number, got \"ten\"" --from 0 --to 40 --step ten
bad "--soak-s: expected a number" --from 0 --to 40 --step 10 --soak-s -1
bad "chamber rate 0 degC/min" --from 0 --to 40 --step 10 --chamber-rate-c-per-min 0
bad "missing.json" --from 0 --to 40 --step 10 --path missing.json
[ ! -e x.json ] || fail "a failed plan wrote its file"
echo "design campaign: all checks passed"
