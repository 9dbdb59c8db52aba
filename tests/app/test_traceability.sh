#!/usr/bin/env bash
# End to end: traceability (docs/formats.md, rinscal-station/1). A bad
# --station-file is exit 2 naming the file and the field, before anything is
# archived; a session on a stand with a valid certificate says so; one with an
# overdue certificate is flagged and accepted, and rejected only when the
# limits say reject_overdue_certificate; --audit prints the chain, each line
# checked against the archive's own columns (sqlite3) and the files' SHA-256.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rinscal=$1
work=$2  # $3, when given: the folder the report's traceability page is rendered into (PNG)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$here/common.sh"

cp "$here/short_path.json" short.json
echo '{"format": "rinscal-limits/1", "name": "short test session"}' > loose.json
echo '{"format": "rinscal-limits/1", "name": "strict stand", "reject_overdue_certificate": true}' > strict.json
station() {  # station ISSUED DUE: a station record on stdout
  cat <<STATION
{"format": "rinscal-station/1",
 "gimbal": {"make": "Acutronic", "model": "AC2247", "serial": "T-0815"},
 "encoder_resolution_arcsec": 0.36,
 "certificate": {"number": "DKD-K-12345", "issued": "$1", "due": "$2"}}
STATION
}
station 2020-01-01 2099-12-31 > station.json
station 2019-07-01 2020-06-30 > overdue.json
sim=(--batch --simulate --path short.json --rate 100 --duration 600 --noise defaults --seed 7)
"$rinscal" "${sim[@]}" --limits loose.json --save-log s.rlog --quiet

# Bad station files: exit 2, the file and the field named, nothing archived.
station 2020-01-01 2027-13-01 > bad-date.json
expect_exit 2 "$rinscal" --batch --log s.rlog --limits loose.json --station-file bad-date.json --db t.sqlite
grep -q "^rinscal: bad-date.json: certificate.due: not a date (YYYY-MM-DD)$" err.txt || fail "bad date: $(cat err.txt)"
sed 's/"serial": "T-0815"//; s/"AC2247",/"AC2247"/' station.json > no-serial.json
expect_exit 2 "$rinscal" --batch --log s.rlog --station-file no-serial.json --db t.sqlite
grep -q "^rinscal: no-serial.json: gimbal.serial: missing$" err.txt || fail "missing serial: $(cat err.txt)"
sed 's/0.36/-1/' station.json > bad-resolution.json
expect_exit 2 "$rinscal" --batch --log s.rlog --station-file bad-resolution.json
grep -q "^rinscal: bad-resolution.json: encoder_resolution_arcsec: expected a number > 0 (arcsec)$" err.txt ||
  fail "bad resolution: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --log s.rlog --station-file missing.json
grep -q "^rinscal: missing.json: cannot open$" err.txt || fail "missing station file: $(cat err.txt)"
[ ! -e t.sqlite ] || [ "$(sqlite3 t.sqlite 'SELECT COUNT(*) FROM sessions')" = 0 ] || fail "a bad station file archived a session"

# Session 1: a valid certificate.
today=$(date -u +%F)
"$rinscal" --batch --log s.rlog --noise defaults --limits loose.json --station-file station.json --db t.sqlite \
  --unit T-1 --operator "li" --acceptance valid.json > valid.txt
grep -q "^station: certificate DKD-K-12345 valid on $today (due 2099-12-31)$" valid.txt ||
  fail "valid certificate: $(grep -i station valid.txt)"
grep -q "^acceptance: ACCEPTED" valid.txt || fail "valid: $(grep acceptance valid.txt)"
jq -e '.certificate.valid and .certificate.state == "valid" and (.certificate.rejects | not)' valid.json > /dev/null ||
  fail "valid acceptance: $(jq -c .certificate valid.json)"

# Session 2: overdue, flagged and accepted under limits that do not reject.
rc=0; "$rinscal" --batch --log s.rlog --noise defaults --limits loose.json --station-file overdue.json --db t.sqlite \
  --unit T-1 --acceptance flagged.json > flagged.txt || rc=$?
[ "$rc" -eq 0 ] || fail "overdue, not rejecting: exit $rc"
grep -q "^station: certificate DKD-K-12345 overdue on $today (due 2020-06-30): flagged, not rejected (reject_overdue_certificate is false)$" \
  flagged.txt || fail "flagged: $(grep -i station flagged.txt)"
grep -q "^acceptance: ACCEPTED" flagged.txt || fail "flagged verdict: $(grep acceptance flagged.txt)"
jq -e '.verdict == "pass" and .certificate.state == "overdue" and (.certificate.valid | not) and
       (.certificate.rejects | not) and .certificate.due == "2020-06-30" and .certificate.session_date == "'"$today"'"' \
  flagged.json > /dev/null || fail "flagged acceptance: $(jq -c .certificate flagged.json)"

# Session 3: overdue under limits that reject: exit 1, the verdict names the certificate.
rc=0; "$rinscal" --batch --log s.rlog --noise defaults --limits strict.json --station-file overdue.json --db t.sqlite \
  --unit T-1 --acceptance rejected.json --report rejected.pdf > rejected.txt || rc=$?
[ "$rc" -eq 1 ] || fail "overdue, rejecting: exit $rc, not 1"
grep -q "^acceptance: REJECTED against strict stand, 0 parameter(s) failed, the stand's certificate is not valid:$" rejected.txt ||
  fail "rejected verdict: $(grep acceptance rejected.txt)"
grep -q "^  station: certificate DKD-K-12345 overdue on $today (due 2020-06-30): rejected (reject_overdue_certificate)$" \
  rejected.txt || fail "rejected reason: $(grep -i station rejected.txt)"
jq -e '.verdict == "fail" and .failed == 0 and .certificate.rejects' rejected.json > /dev/null ||
  fail "rejected acceptance: $(jq -c '{verdict, certificate}' rejected.json)"

# The report: the verdict names the certificate, the last page is the chain.
pages=$(pdfinfo rejected.pdf | awk '/^Pages:/ {print $2}')
pdftotext -layout -f 1 -l 1 rejected.pdf page1.txt
grep -q "Overall verdict: Not accepted: the stand certificate DKD-K-12345 is not valid on $today (due 2020-06-30)." page1.txt ||
  fail "report verdict: $(head -20 page1.txt)"
pdftotext -layout -f "$pages" -l "$pages" rejected.pdf chain.txt
for want in "Traceability" "Acutronic AC2247, serial T-0815" "0.36 arcsec" "DKD-K-12345, issued 2019-07-01, due 2020-06-30" \
    "OVERDUE on $today: the session is rejected" "$(sha256sum s.rlog | cut -d' ' -f1)" "$(sha256sum strict.json | cut -d' ' -f1)" \
    "$(sqlite3 t.sqlite 'SELECT settings_sha256 FROM sessions WHERE id = 3')" "session 3"; do
  grep -qF -- "$want" chain.txt || fail "report chain lacks \"$want\": $(cat chain.txt)"
done
if [ -n "${3:-}" ]; then pdftoppm -r 70 -png -f "$pages" -l "$pages" -singlefile rejected.pdf "$3/report-traceability"; fi

# --audit of session 1, line by line against the archive.
q() { sqlite3 t.sqlite "$1"; }
"$rinscal" --batch --audit --db t.sqlite --session 1 > audit1.txt
field() { sed -n "s/^$1: *//p" audit1.txt; }
[ "$(field unit)" = "$(q 'SELECT serial FROM units JOIN sessions s ON s.unit_id = units.id WHERE s.id = 1')" ] || fail "unit: $(field unit)"
[ "$(field unit)" = T-1 ] || fail "unit: $(field unit)"
[ "$(field operator)" = li ] || fail "operator: $(field operator)"
[ "$(field station)" = "$(q 'SELECT station FROM sessions WHERE id = 1')" ] || fail "station: $(field station)"
[ "$(field gimbal)" = "Acutronic AC2247, serial T-0815, encoder resolution 0.36 arcsec" ] || fail "gimbal: $(field gimbal)"
[ "$(field certificate)" = "DKD-K-12345, issued 2020-01-01, due 2099-12-31: valid on $today (due 2099-12-31)" ] ||
  fail "certificate: $(field certificate)"
[ "$(field software)" = "$(q 'SELECT software_version FROM sessions WHERE id = 1')" ] || fail "software: $(field software)"
"$rinscal" --version | head -2 | tr '\n' ' ' | grep -q "^rinscal $(field software | sed 's/ (\(.*\))/ revision \1/') $" ||
  fail "software $(field software) is not this program's: $("$rinscal" --version | head -2)"
[ "$(field build)" = "$(q 'SELECT software_build FROM sessions WHERE id = 1')" ] || fail "build: $(field build)"
field build | grep -Eq '^[A-Za-z]+ [0-9.]+, (Release|Debug|RelWithDebInfo|MinSizeRel|no build type)$' || fail "build: $(field build)"
[ "$(field log)" = "$(q 'SELECT log_path FROM sessions WHERE id = 1')" ] || fail "log: $(field log)"
[ "$(field log)" = "$PWD/s.rlog" ] || [ "$(field log)" = "s.rlog" ] || fail "log path: $(field log)"
log_sha=$(sha256sum s.rlog | cut -d' ' -f1)
[ "$(q 'SELECT log_sha256 FROM sessions WHERE id = 1')" = "$log_sha" ] || fail "archived log hash"
[ "$(field 'log sha256')" = "$log_sha (the file on disk matches)" ] || fail "log sha256: $(field 'log sha256')"
limits_sha=$(sha256sum loose.json | cut -d' ' -f1)
[ "$(q 'SELECT limits_sha256 FROM sessions WHERE id = 1')" = "$limits_sha" ] || fail "archived limits hash"
[ "$(field 'limits sha256')" = "$limits_sha (matches the limits archived with the verdict)" ] ||
  fail "limits sha256: $(field 'limits sha256')"
q "SELECT writefile('settings.txt', settings_json) FROM sessions WHERE id = 1" > /dev/null
settings_sha=$(sha256sum settings.txt | cut -d' ' -f1)
[ "$(q 'SELECT settings_sha256 FROM sessions WHERE id = 1')" = "$settings_sha" ] || fail "archived settings hash"
[ "$(field 'settings sha256')" = "$settings_sha (matches the archived settings)" ] ||
  fail "settings sha256: $(field 'settings sha256')"
[ "$(grep -c '^parameter set:' audit1.txt)" = "$(q 'SELECT COUNT(*) FROM parameter_sets WHERE session_id = 1')" ] ||
  fail "parameter sets: $(grep '^parameter set:' audit1.txt)"
grep -Eq "^parameter set: +$(q "SELECT id FROM parameter_sets WHERE session_id = 1 AND kind = 'estimate'"), estimate, created " \
  audit1.txt || fail "estimate: $(grep '^parameter set:' audit1.txt)"
grep -Eq "^acceptance: +pass against short test session, judged " audit1.txt || fail "acceptance: $(grep '^acceptance' audit1.txt)"
[ "$(q 'SELECT verdict FROM acceptance_results WHERE session_id = 1')" = pass ] || fail "archived verdict"
grep -Eq "^verdict station: +certificate DKD-K-12345 valid on $today" audit1.txt || fail "verdict station: $(cat audit1.txt)"
[ "$(q 'SELECT station_json FROM sessions WHERE id = 1' | jq -r .certificate.due)" = 2099-12-31 ] || fail "archived station record"

# Session 3: the certificate overdue on the session's date and the rejecting verdict.
"$rinscal" --batch --audit --db t.sqlite --session 3 > audit3.txt
grep -Eq "^certificate: +DKD-K-12345, issued 2019-07-01, due 2020-06-30: overdue on $today \(due 2020-06-30\)$" audit3.txt ||
  fail "overdue audit: $(grep certificate audit3.txt)"
grep -Eq "^acceptance: +fail against strict stand" audit3.txt || fail "rejected audit: $(grep acceptance audit3.txt)"

# The log changed on disk, then gone: the audit says so.
printf 'x' >> s.rlog
"$rinscal" --batch --audit --db t.sqlite --session 1 > changed.txt
grep -Eq "^log sha256: +$log_sha \(the file on disk DIFFERS: $(sha256sum s.rlog | cut -d' ' -f1)\)$" changed.txt ||
  fail "changed log: $(grep 'log sha256' changed.txt)"
rm s.rlog
"$rinscal" --batch --audit --db t.sqlite --session 1 > gone.txt
grep -Eq "^log sha256: +$log_sha \(the file is not on disk here\)$" gone.txt || fail "gone log: $(grep 'log sha256' gone.txt)"

# A session without a station file: no stand, said, not invented.
"$rinscal" "${sim[@]}" --limits loose.json --db t.sqlite --unit T-2 --quiet
"$rinscal" --batch --audit --db t.sqlite --session 4 > audit4.txt
grep -Eq "^certificate: +not recorded$" audit4.txt || fail "no station: $(cat audit4.txt)"
grep -Eq "^log sha256: +no log file" audit4.txt || fail "simulated log: $(grep 'log sha256' audit4.txt)"

expect_exit 2 "$rinscal" --batch --audit --db t.sqlite
grep -q -- "--audit needs --db FILE|URL and --session N" err.txt || fail "audit usage: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --audit --db t.sqlite --session 99
grep -q "t.sqlite: no session 99" err.txt || fail "unknown session: $(cat err.txt)"
echo "traceability: bad station files exit 2; valid, flagged and rejected certificates; --audit matches the archive"
