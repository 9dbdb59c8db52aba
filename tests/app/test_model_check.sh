#!/usr/bin/env bash
# The model check end to end through rinscal --batch: a Table 2 log whose
# accelerometers sample 0.5 ms after the gyros calibrates within its sigma
# with the defaults (the delay estimated, the check passed); with the delay
# "off" the check finds it and the run is rejected (exit 1), in the output,
# the acceptance JSON and the report. A bad model setting: exit 2 naming the
# field. No display.
set -euo pipefail
default=$(cd "$(dirname "$0")/../.." && pwd)/resources/scenarios/default.json
rinscal=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"

jq '.rate_hz = 200 | .timing.accel_delay_us = 500' "$default" > delay.json
expect_exit 0 "$rinscal" --batch --simulate --scenario delay.json --seed 4 --save-log delay.rlog \
  --save-truth truth.json --acceptance defaults.json
grep -q "^model check: passed: bias drift chi2 [0-9.]* (bound 22.5)$" out.txt \
  || fail "defaults: $(grep -i 'model check' out.txt)"
[ "$(jq .model_check.passed defaults.json)" = true ] || fail "defaults json: $(jq -c .model_check defaults.json)"

echo '{"format": "rinscal-settings/1", "model": {"accel_delay": "off"}}' > off.json
expect_exit 1 "$rinscal" --batch --log delay.rlog --settings off.json --acceptance off-verdict.json --report off.pdf
grep -q "the data show an effect the error model leaves out" out.txt || fail "verdict: $(grep acceptance out.txt)"
grep -Eq "^  model check: the data show an accelerometer delay of (4[89][0-9]|50[0-9])\.[0-9] us \([0-9.]+ sigma, bound 4\)" out.txt \
  || fail "delay off: $(grep -i 'model check' out.txt)"
[ "$(jq .model_check.passed off-verdict.json)" = false ] || fail "off json: $(jq -c .model_check off-verdict.json)"
jq -e '.model_check.accel_delay.z > 4 and .verdict == "fail"' off-verdict.json > /dev/null \
  || fail "off json delay: $(jq -c .model_check off-verdict.json)"
pdftotext -layout off.pdf off.txt
grep -q "Model check (the data against the error model): FAILED: the data show an accelerometer delay" off.txt \
  || fail "report: $(grep -A2 'Model check' off.txt)"

echo '{"format": "rinscal-settings/1", "model": {"bias_drift": "maybe"}}' > bad.json
expect_exit 2 "$rinscal" --batch --log delay.rlog --settings bad.json
grep -q 'bad.json: model.bias_drift: expected "estimate" or "off"' err.txt || fail "bad model: $(cat err.txt)"
echo "model check end to end ok"
