#!/usr/bin/env bash
# rinscal --batch --device against rins-emulator on 127.0.0.1 (port chosen by
# the emulator): a 600 s path at 200 Hz, 100x real time; the parameter table,
# the archive row, the JSON result and the recording compared with what the
# emulator sent; then two sessions without --save-log, recorded into the
# archive's recordings folder, one accepted (exit 0, --acceptance, --report,
# made active) and one rejected (exit 1, the active set kept). The emulator
# is killed on exit, whatever happens.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)  # the short path fixture lives beside the script
rinscal=$1
emulator=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"
# shellcheck source=emulator.sh
source "$here/emulator.sh"

cp "$here/short_path.json" short.json
# A 10-minute session is not held to the 30-minute default limits.
echo '{"format": "rinscal-limits/1", "name": "short test session"}' > loose.json

start_emulator --speed 100 --rate 200 --once --idle-exit 20 --serial RINS-EMU-7 \
  --save-truth truth.json --save-sent sent.rlog

"$rinscal" --batch --device "tcp://127.0.0.1:$port" --path short.json --db a.sqlite --operator ci \
  --json out.json --save-log rec.rlog --truth truth.json --tc 400 --limits loose.json > run.txt 2> err.txt \
  || fail "device session failed: $(cat err.txt; tail -5 run.txt)"
grep -q "unit RINS-EMU-7 (RINS-E dual-axis emulator), 200 Hz" run.txt || fail "identify line: $(head -3 run.txt)"
grep -q "^device session complete: 120000 samples recorded to rec.rlog, 0 gap(s)" run.txt || fail "summary: $(grep 'device session' run.txt)"
grep -q "^link: .* 0 CRC errors" run.txt || fail "link line"
grep -q "^backtracking calibration online, 6 passes" run.txt || fail "passes line"
grep -Eq "^gyro.bias.x +[-0-9.]+ +[0-9.]+ +[-0-9.]+ +[-0-9.]+ +[-0-9.]+  deg/h" run.txt || fail "parameter table"
grep -q "^summary: .* within 3 sigma" run.txt || fail "no summary line"
grep -q "^archived as session 1 in a.sqlite, now the active parameter set of the unit" run.txt || fail "archive line"
grep -q "^acceptance: ACCEPTED against short test session" run.txt || fail "verdict: $(grep acceptance run.txt)"
grep -q '"format": "rinscal-params/1"' out.json || fail "json"
"$rinscal" --batch --list-sessions --db a.sqlite > list.txt
grep -Eq "^ +1  RINS-EMU-7 .* ci +[^ ]+ +device +complete .*rec.rlog" list.txt || fail "archive row: $(cat list.txt)"

wait_emulator   # --once: it exits after the session
grep -q "sent intact" emu.txt || fail "emulator summary: $(cat emu.txt)"
"$rinscal" --batch --log rec.rlog --export-csv rec.csv
"$rinscal" --batch --log sent.rlog --export-csv sent.csv
cmp <(grep -v '^#' rec.csv) <(grep -v '^#' sent.csv | awk -F, 'NR == 1 || $1 <= 600.0000001') \
  || fail "the recording differs from what the emulator sent"

# Without --save-log: the recording goes to the archive's recordings folder,
# named after the unit and the session's start, its path printed and archived
# with its SHA-256. Accepted: exit 0, the verdict file, the report, now active.
start_emulator --speed 100 --rate 200 --once --idle-exit 20 --serial RINS-EMU-7
cat > overdue.json <<'STATION'
{"format": "rinscal-station/1", "gimbal": {"make": "Acutronic", "model": "AC2247", "serial": "T-0815"},
 "encoder_resolution_arcsec": 0.36, "certificate": {"number": "DKD-K-12345", "issued": "2019-07-01", "due": "2020-06-30"}}
STATION
"$rinscal" --batch --device "tcp://127.0.0.1:$port" --path short.json --db lab/b.sqlite --operator ci \
  --tc 400 --limits loose.json --acceptance acc.json --report rep.pdf --station-file overdue.json > run2.txt 2> err2.txt \
  || fail "accepted session: exit $?: $(cat err2.txt; tail -5 run2.txt)"
wait_emulator
rec=$(sed -n 's|^device session complete: 120000 samples recorded to \(.*\), 0 gap(s).*|\1|p' run2.txt)
case "$rec" in "$work"/lab/recordings/RINS-EMU-7-20[0-9][0-9][01][0-9][0-3][0-9]-[0-9][0-9][0-9][0-9][0-9][0-9].rlog) ;;
  *) fail "recording not in the archive's recordings folder: '$rec'" ;; esac
[ -s "$rec" ] || fail "no recording at $rec"
[ -z "$(ls ./*.rlog 2>/dev/null | grep -v rec.rlog | grep -v sent.rlog)" ] || fail "a recording in the working folder: $(ls ./*.rlog)"
grep -q "^archived as session 1 in lab/b.sqlite, now the active parameter set of the unit" run2.txt || fail "archive line 2"
jq -e '.format == "rinscal-acceptance/1" and .verdict == "pass" and .limits == "short test session"' acc.json > /dev/null || fail "acceptance file: $(head -c 300 acc.json)"
[ "$(head -c 5 rep.pdf)" = "%PDF-" ] || fail "no report"
pdftotext rep.pdf rep.txt && grep -q "^ACCEPTED$" rep.txt || fail "report verdict"
"$rinscal" --batch --list-sessions --db lab/b.sqlite > list2.txt
grep -q "$(basename "$rec")" list2.txt || fail "archive row without the recording: $(cat list2.txt)"
sha=$(sha256sum "$rec" | cut -d' ' -f1)
sqlite3 lab/b.sqlite "SELECT log_path, log_sha256 FROM sessions WHERE id = 1" > row.txt
grep -q "^$rec|$sha$" row.txt || fail "archived path and SHA-256: $(cat row.txt), expected $rec|$sha"
# The stand of --station-file: archived, its overdue certificate flagged (not rejected by
# these limits), the report's traceability page with the settings the archive keeps.
grep -q "^station: certificate DKD-K-12345 overdue on .* (due 2020-06-30): flagged, not rejected" run2.txt ||
  fail "device certificate: $(grep -i station run2.txt)"
jq -e '.certificate.state == "overdue" and (.certificate.rejects | not)' acc.json > /dev/null || fail "device acceptance certificate"
[ "$(sqlite3 lab/b.sqlite 'SELECT station_json FROM sessions WHERE id = 1' | jq -r .gimbal.serial)" = T-0815 ] ||
  fail "device session without its stand"
sqlite3 lab/b.sqlite "SELECT writefile('settings.txt', settings_json) FROM sessions WHERE id = 1" > /dev/null
settings_sha=$(sha256sum settings.txt | cut -d' ' -f1)
[ "$(sqlite3 lab/b.sqlite 'SELECT settings_sha256 FROM sessions WHERE id = 1')" = "$settings_sha" ] || fail "device settings hash"
grep -qF "$settings_sha" rep.txt || fail "report without the settings SHA-256"

# Rejected against the default (30-minute) limits: exit 1, the active set kept.
start_emulator --speed 100 --rate 200 --once --idle-exit 20 --serial RINS-EMU-7
rc=0; "$rinscal" --batch --device "tcp://127.0.0.1:$port" --path short.json --db lab/b.sqlite --operator ci \
  --tc 400 --acceptance acc3.json > run3.txt 2> err3.txt || rc=$?
wait_emulator
[ "$rc" -eq 1 ] || fail "rejected session: exit $rc: $(cat err3.txt; tail -5 run3.txt)"
grep -q "^acceptance: REJECTED against Default" run3.txt || fail "verdict 3: $(grep acceptance run3.txt)"
grep -q "^compared with the active parameter set of unit RINS-EMU-7 (session 1)" run3.txt || fail "no comparison"
jq -e '.verdict == "fail"' acc3.json > /dev/null || fail "acceptance file 3"
grep -q "^archived as session 2 in lab/b.sqlite$" run3.txt || fail "archive line 3: $(grep archived run3.txt)"
[ "$(ls lab/recordings | wc -l)" -eq 2 ] || fail "recordings: $(ls lab/recordings)"
# The next comparison is still against session 1.
start_emulator --speed 100 --rate 200 --once --idle-exit 20 --serial RINS-EMU-7
rc=0; "$rinscal" --batch --device "tcp://127.0.0.1:$port" --path short.json --db lab/b.sqlite --tc 400 \
  --limits loose.json > run4.txt 2>&1 || rc=$?
wait_emulator
grep -q "^compared with the active parameter set of unit RINS-EMU-7 (session 1)" run4.txt || fail "active set moved"

# Bad URLs are bad input (exit 2), named in the message.
rc=0; "$rinscal" --batch --device "udp://127.0.0.1:1" 2> err.txt || rc=$?
[ "$rc" -eq 2 ] || fail "bad URL: exit $rc"
grep -q "expected tcp://HOST:PORT or serial://" err.txt || fail "bad URL message: $(cat err.txt)"
rc=0; "$rinscal" --batch --device "tcp://127.0.0.1:1" --simulate 2> err.txt || rc=$?
[ "$rc" -eq 2 ] || fail "two inputs: exit $rc"
echo "device batch ok"
