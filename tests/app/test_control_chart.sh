#!/usr/bin/env bash
# End to end: the control charts of --unit-history. 20 accepted sessions of a
# unit drawn around a truth with their stated sigma (rinscal_archive_writer
# step), accel.bias.x stepped by 5 sigma from session 9 on: its chart flags
# session 9 or 10 and none before, in rinscal-unit-history/1 and in the
# printed violations; the limits are the closed forms over the first 8 values
# (recomputed here with jq), sigma the larger of their moving-range sigma and
# the sessions' stated 1.5. 7 sessions: no limits yet, said so.
set -euo pipefail
rinscal=$1
writer=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"

"$writer" step step.sqlite RINS-S 20
expect_exit 0 "$rinscal" --batch --unit-history RINS-S --db step.sqlite --json step.json
cp out.txt step.txt
[ "$(jq -r .format step.json)" = rinscal-unit-history/1 ] || fail "format: $(jq -r .format step.json)"
[ "$(jq -r .unit step.json)" = RINS-S ] || fail "unit"
[ "$(jq '.sessions | length' step.json)" = 20 ] || fail "sessions: $(jq '.sessions | length' step.json)"
jq -e '.sessions[0] | .id == 1 and .date == "2026-01-01T09:00:00Z" and .verdict == "accepted"
       and (.station | type) == "string"' step.json > /dev/null || fail "session 1: $(jq -c '.sessions[0]' step.json)"
jq -e '.chart.sessions == [range(1; 21)] and .chart.baseline_sessions == 8 and .chart.ewma_lambda == 0.2
       and .chart.ewma_l == 3' step.json > /dev/null || fail "chart: $(jq -c .chart step.json)"
# Every parameter the batch prints is a key, and no other.
[ "$(jq '.parameters | length' step.json)" = 30 ] || fail "parameters: $(jq '.parameters | length' step.json)"
for name in $(jq -r '.parameters | keys[]' step.json); do
  grep -Eq "^$name +[^ ]+ +20 " step.txt || fail "parameter $name is not one the batch prints"
done

x='.parameters["accel.bias.x"]'
[ "$(jq "$x.unit" -r step.json)" = ug ] || fail "unit of accel.bias.x"
[ "$(jq "$x.values | length" step.json)" = 20 ] || fail "values"
# The limits: the first 8 values' mean; sigma the larger of their mean moving
# range / 1.128 and the sessions' stated sigma, 1.5; 3 of it either side; to
# 1e-9 of the value, the printing's rounding only. Every parameter.
jq -e '[.parameters[] as $p | ($p.values[0:8] | add / 8) as $c
        | ([range(1; 8) | ($p.values[.] - $p.values[. - 1]) | fabs] | add / 7 / 1.128) as $m
        | ([$m, 1.5] | max) as $s
        | [($p.center - $c), ($p.sigma_moving_range - $m), ($p.sigma_stated - 1.5), ($p.sigma - $s),
           ($p.ucl - $c - 3 * $s), ($p.lcl - $c + 3 * $s)]
        | map(fabs < 1e-9 * ([$c | fabs, 1.5] | max)) | all] | all' step.json > /dev/null \
  || fail "limits: $(jq -c "$x | {center, sigma, sigma_moving_range, sigma_stated, ucl, lcl}" step.json)"
# The step: flagged at session 9 or 10, by rule 1 among others, and nothing before.
first=$(jq "[$x.violations[].session] | min" step.json)
[ "$first" = 9 ] || [ "$first" = 10 ] || fail "first violation of accel.bias.x at session $first"
jq -e "[$x.violations[] | select(.session == $first) | .rule] | index(\"beyond-3-sigma\") != null" step.json \
  > /dev/null || fail "rules at session $first: $(jq -c "$x.violations" step.json)"
# Each rule is one of the six names.
jq -e '[.parameters[].violations[].rule] | unique - ["beyond-3-sigma", "2-of-3-beyond-2-sigma",
       "4-of-5-beyond-1-sigma", "8-on-one-side", "6-trending", "ewma-beyond-limit"] == []' step.json > /dev/null \
  || fail "rule names: $(jq -c '[.parameters[].violations[].rule] | unique' step.json)"
# EWMA: one per value, inside its limits at the first session.
jq -e "$x | (.ewma | length) == 20 and .ewma_lcl[0] < .ewma[0] and .ewma[0] < .ewma_ucl[0]" step.json > /dev/null \
  || fail "ewma"

# Printed: the limits row with its first flagged session, and the violation.
grep -Eq "^  accel.bias.x +ug +[-0-9.e]+ +[-0-9.e]+ +[-0-9.e]+ +[0-9]+  $first$" step.txt \
  || fail "limits row: $(grep '^  accel.bias.x' step.txt)"
grep -Eq "^ +$first  accel.bias.x +1 beyond 3 sigma" step.txt || fail "printed violation: $(grep 'accel.bias.x' step.txt)"

# Fewer sessions than the baseline: no limits, no violation.
"$writer" step short.sqlite RINS-S 7
expect_exit 0 "$rinscal" --batch --unit-history RINS-S --db short.sqlite --json short.json
grep -q "^  no limits yet: 1 more accepted session(s) needed$" out.txt || fail "short: $(tail -3 out.txt)"
jq -e '[.parameters[] | .center == null and .sigma == null and .sigma_moving_range == null and .sigma_stated == null
        and .ucl == null and .lcl == null and .violations == [] and .ewma == []]
       | all' short.json > /dev/null || fail "short json: $(jq -c '.parameters["accel.bias.x"]' short.json)"
echo "control charts OK"
