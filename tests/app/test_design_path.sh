#!/usr/bin/env bash
# Path design through rinscal --batch --design-path: a designed
# path for a session length and the shortest one, as rinscal-path/1 files
# that the path validation and a simulated calibration take; the same seed
# gives the same path; the noise comes from a log; bad usage and input exit
# 2 with a message naming the cause, and a session too short to meet the
# limits exits 1; a designed path runs a device session on the emulator.
# No display.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rinscal=$1
emulator=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$here/common.sh"
# shellcheck source=emulator.sh
source "$here/emulator.sh"

# Loose limits (two groups), so that short sessions meet them and the searches take seconds.
cat > loose.json <<'JSON'
{"format": "rinscal-limits/1", "name": "loose",
 "groups": {"gyro_bias": {"max_sigma": 0.05}, "accel_bias": {"max_sigma": 20}}}
JSON

# A given length.
expect_exit 0 "$rinscal" --batch --design-path --duration 120 --limits loose.json --save-path d120.json
[ "$(jq -r .format d120.json)" = rinscal-path/1 ] || fail "format: $(head -c 200 d120.json)"
grep -q "designed 120 s against Table 2's 1800 s: 1680 s saved" out.txt || fail "summary: $(tail -3 out.txt)"
grep -Eq "^gyro.bias.x +[0-9.]+ +0.0034 +0.0500 +deg/h" out.txt || fail "gyro bias row: $(grep gyro.bias.x out.txt)"
# The path validation takes it, and a simulated session of it calibrates (accepted or not: exit 0 or 1).
expect_exit 0 "$rinscal" --batch --show-path --path d120.json
rc=0
"$rinscal" --batch --simulate --path d120.json --duration 120 --rate 200 --limits loose.json > sim.txt 2>&1 || rc=$?
[ "$rc" -le 1 ] || fail "calibration of the designed path: exit $rc: $(tail -3 sim.txt)"
grep -q "^acceptance: " sim.txt || fail "no verdict: $(tail -3 sim.txt)"
# And a device session on the emulator (200 Hz, 100x real time) drives the gimbal through it.
start_emulator --speed 100 --rate 200 --once --idle-exit 20 --serial RINS-EMU-23
"$rinscal" --batch --device "tcp://127.0.0.1:$port" --path d120.json --db dev.sqlite --operator ci \
  --limits loose.json > dev.txt 2> err.txt || [ $? -eq 1 ] || fail "device session: $(cat err.txt; tail -5 dev.txt)"
grep -q "^device session complete: 24000 samples recorded" dev.txt || fail "device: $(grep 'device session' dev.txt)"
grep -q "^backtracking calibration online" dev.txt || fail "device passes: $(tail -5 dev.txt)"
wait_emulator

# The noise of the unit, identified from its log's static dwells (the 600 s test path, 200 Hz).
rc=0
"$rinscal" --batch --simulate --path "$here/short_path.json" --duration 600 --rate 200 --save-log t2.rlog \
  > t2.txt 2>&1 || rc=$?
[ "$rc" -le 1 ] || fail "simulated log: exit $rc: $(tail -3 t2.txt)"
expect_exit 0 "$rinscal" --batch --design-path --duration 120 --limits loose.json --log t2.rlog --save-path dl.json
grep -q "^noise: ARW .* VRW .* (identified from the data)" out.txt || fail "log noise: $(grep noise: out.txt)"
expect_exit 2 "$rinscal" --batch --design-path --duration 120 --log missing.rlog --save-path x.json
grep -q "missing.rlog" err.txt || fail "missing log: $(cat err.txt)"

# As short as possible (the default without --duration), twice with one seed: the same file.
expect_exit 0 "$rinscal" --batch --design-path --shortest --limits loose.json --seed 7 --save-path s1.json
end=$(jq .end_s s1.json)
awk -v e="$end" 'BEGIN { exit !(e >= 26 && e <= 300) }' || fail "shortest: $end s"
grep -q "designed ${end%.*} s against Table 2's 1800 s" out.txt || fail "shortest summary: $(tail -2 out.txt)"
expect_exit 0 "$rinscal" --batch --design-path --limits loose.json --seed 7 --save-path s2.json
cmp -s s1.json s2.json || fail "same seed, another path"

# Bad usage and input: exit 2, saying why.
expect_exit 2 "$rinscal" --batch --design-path --duration 120
grep -q "needs --save-path" err.txt || fail "missing --save-path: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --design-path --duration 120 --shortest --save-path x.json
grep -q "not both" err.txt || fail "both: $(cat err.txt)"
echo '{"format": "rinscal-limits/1", "groups": {"gyro_bias": {"max_sigma": -1}}}' > bad.json
expect_exit 2 "$rinscal" --batch --design-path --limits bad.json --save-path x.json
grep -q "bad.json" err.txt && grep -q "gyro_bias.max_sigma" err.txt || fail "bad limits: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --design-path --limits missing.json --save-path x.json
grep -q "missing.json" err.txt || fail "missing limits: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --design-path --duration 15 --save-path x.json
grep -q "a session of 15 s is too short: a path needs at least 31 s" err.txt || fail "too short: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --design-path --duration abc --save-path x.json
grep -q -- "--duration: expected a number" err.txt || fail "duration: $(cat err.txt)"
[ ! -e x.json ] || fail "a failed design wrote its file"
# The default limits cannot be met in a minute: the best path is written, exit 1.
expect_exit 1 "$rinscal" --batch --design-path --duration 60 --save-path d60.json
grep -q "the best path of 60 s does not meet the limits" err.txt || fail "unmet: $(cat err.txt)"
[ "$(jq .end_s d60.json)" = 60 ] || fail "d60 end: $(jq .end_s d60.json)"
echo "design path: all checks passed"
