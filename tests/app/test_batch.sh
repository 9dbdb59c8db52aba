#!/usr/bin/env bash
# End to end: simulate a short session, save it as CSV and native log with its
# truth, calibrate from each file against the saved truth, check outputs and
# the error messages of bad input. No display: DISPLAY is unset.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)  # the short path fixture lives beside the script
rinscal=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"

# 600 s of Table 2 at 100 Hz covers the outer and inner rotations of steps 1-4.
echo '{"format": "rinscal-path/1", "end_s": 600}' > broken.json
rc=0; "$rinscal" --batch --simulate --path broken.json 2> err.txt || rc=$?
[ "$rc" -eq 2 ] || fail "broken path: exit $rc"
grep -q 'broken.json: path: missing array "steps"' err.txt || fail "path error: $(cat err.txt)"

cp "$here/short_path.json" short.json
# A 10-minute session is not held to the 30-minute default limits (test_report.sh checks those).
echo '{"format": "rinscal-limits/1", "name": "short test session"}' > loose.json
# --noise defaults: the simulated unit would declare its noise and a log's be identified; the
# round trips below compare the samples, so every run takes the same (default) noise.
"$rinscal" --batch --simulate --path short.json --rate 100 --duration 600 --seed 7 --limits loose.json --noise defaults \
  --save-log s.csv --save-truth truth.json --json sim.json --history hist.csv > sim.txt
grep -q "simulated 60000 samples at 100 Hz" sim.txt || fail "simulation summary: $(head -3 sim.txt)"
grep -q "^summary: .* within 3 sigma" sim.txt || fail "no summary line"
grep -q '"format": "rinscal-params/1"' sim.json || fail "json format"
grep -q '"sigma"' sim.json || fail "json lacks sigma"
[ "$(grep -c . hist.csv)" -gt 1000 ] || fail "history too short"
head -1 s.csv | grep -q "^# rinscal-imu-csv 1" || fail "csv header"

# The CSV round trip gives the same samples, so the same estimate.
"$rinscal" --batch --log s.csv --limits loose.json --noise defaults --json csv.json --truth truth.json --save-log s.rlog > csv.txt
cmp sim.json csv.json || fail "calibration from the CSV differs from the in-memory run"
"$rinscal" --batch --log s.rlog --limits loose.json --noise defaults --json rlog.json > /dev/null
cmp sim.json rlog.json || fail "calibration from the native log differs"

# Archive: two runs of unit RINS-7, listed; a native log converts to CSV.
"$rinscal" --batch --log s.rlog --limits loose.json --db a.sqlite --unit RINS-7 --operator "O'Brien <b>&" > db1.txt
grep -q "archived as session 1 in" db1.txt || fail "first archive run: $(tail -2 db1.txt)"
"$rinscal" --batch --simulate --path short.json --rate 100 --duration 600 --db a.sqlite --unit RINS-8 --quiet --limits loose.json
"$rinscal" --batch --list-sessions --db a.sqlite > list.txt
grep -q "^2 session(s) in a.sqlite" list.txt || fail "list: $(cat list.txt)"
grep -Eq "^ +1  RINS-7 .* O'Brien <b>& +$(hostname) +log +complete .*s.rlog" list.txt || fail "session 1 row: $(cat list.txt)"
grep -Eq "^ +2  RINS-8 .* simulation +complete" list.txt || fail "session 2 row: $(cat list.txt)"
"$rinscal" --batch --list-sessions --db a.sqlite --unit RINS-8 | grep -q "^1 session(s)" || fail "unit filter"
"$rinscal" --batch --log s.rlog --export-csv back.csv
cmp <(grep -v '^#' back.csv) <(grep -v '^#' s.csv) || fail "export-csv differs from the original CSV samples"
echo "garbage" > bad.sqlite
expect_exit 2 "$rinscal" --batch --log s.rlog --db bad.sqlite
grep -q "bad.sqlite" err.txt || fail "bad archive message: $(cat err.txt)"
# A URL for --db is a server or refused, never taken for a file name (it made
# a folder "postgresql:"); a server that is not there is named.
expect_exit 2 "$rinscal" --batch --log s.rlog --db "postgresql://rinscal@localhost:5433/rinscal?host=$PWD"
grep -q "?host=$PWD: cannot connect to the archive server: .*$PWD/.s.PGSQL.5433" err.txt || fail "no server: $(cat err.txt)"
for url in mysql://lab/rinscal postgres:/typo; do
  expect_exit 2 "$rinscal" --batch --log s.rlog --db $url
  grep -q "^rinscal: $url: .*an archive is an SQLite file or postgresql://" err.txt || fail "$url: $(cat err.txt)"
done
ls -d postgres* mysql* 2>/dev/null && fail "a folder was made for a URL"

# Bad input: exit 2 with the file named.
expect_exit 2 "$rinscal" --batch --log missing.csv
grep -q "missing.csv" err.txt || fail "missing log message: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --simulate --scheme fastest
grep -q -- "--scheme: expected backtracking or traditional" err.txt || fail "bad scheme message"
expect_exit 2 "$rinscal" --batch --simulate --rate 10
grep -q -- "--rate: expected a number >= 50" err.txt || fail "low rate message: $(cat err.txt)"
# A header and no samples, or too few: bad input (exit 2) naming the file, what it has and what is needed.
grep '^#\|^t,' s.csv > empty.csv
expect_exit 2 "$rinscal" --batch --log empty.csv
grep -q "empty.csv: 0 usable samples, at least 100 needed to calibrate" err.txt || fail "empty log: $(cat err.txt)"
{ grep '^#\|^t,' s.csv; grep -v '^#\|^t,' s.csv | sed -n 1,40p; } > short.csv
expect_exit 2 "$rinscal" --batch --log short.csv --db a.sqlite
grep -q "short.csv: 40 usable samples, at least 100 needed to calibrate" err.txt || fail "short log: $(cat err.txt)"
"$rinscal" --batch --list-sessions --db a.sqlite | grep -Eq "^ +3  .* failed .*short.csv \(.*40 usable samples" \
  || fail "the short log's session is not archived as failed: $("$rinscal" --batch --list-sessions --db a.sqlite)"
# Temperature: a column of it (20 to 30 degC) calibrates to the same estimate (the filter does not use
# it yet), the native log keeps it, and an absurd reading is bad input (exit 2) naming the line.
awk -F, 'BEGIN { OFS = "," } /^#/ { print; next } /^t,/ { print $0 ",temperature_c"; next } { n++; print $0 "," 20 + n / 6000 }' \
  s.csv > warm.csv
"$rinscal" --batch --log warm.csv --limits loose.json --noise defaults --json warm.json --save-log warm.rlog \
  --db a.sqlite --unit RINS-T --report warm.pdf > warm.txt
cmp sim.json warm.json || fail "the temperature column changed the calibration"
# Sample n of 60000 at 100 Hz reads 20 + n/6000: mean 20 + 60001/12000, span 59999/6000, 1/60 degC/s.
grep -qx "temperature: mean 25.00 degC, span 10.00 degC, rate +60.00 degC/h" warm.txt \
  || fail "temperature line: $(grep temperature warm.txt)"
grep -qx "temperature: not in the log" sim.txt || fail "no temperature line: $(grep temperature sim.txt)"
pdftotext -layout warm.pdf warm-report.txt
grep -Eq "^ *Temperature +mean 25.00 °C, span 10.00 °C, rate \+60.00 °C/h$" warm-report.txt \
  || fail "report temperature: $(grep -i temperature warm-report.txt)"
"$rinscal" --batch --list-sessions --db a.sqlite > list.txt
grep -Eq "^ +4  RINS-T .* complete +25.00 +10.00 +\+60.00  .*warm.csv" list.txt || fail "warm row: $(cat list.txt)"
grep -Eq "^ +1  RINS-7 .* complete +- +- +-  .*s.rlog" list.txt || fail "no temperature row: $(cat list.txt)"
"$rinscal" --batch --unit-history RINS-T --db a.sqlite > warm-history.txt
grep -Eq "^ +4  .* (yes|no) +mean 25.00 degC, span 10.00 degC, rate \+60.00 degC/h$" warm-history.txt \
  || fail "unit history: $(head -4 warm-history.txt)"
"$rinscal" --batch --log warm.rlog --export-csv warm-back.csv
tail -1 warm-back.csv | grep -q ',30$' || fail "last temperature: $(tail -1 warm-back.csv)"
cmp <(grep -v '^#' warm-back.csv) <(grep -v '^#' warm.csv) || fail "the native log did not keep the temperatures"
line=$(($(grep -c '^#\|^t,' warm.csv) + 3))
awk -F, 'BEGIN { OFS = "," } !/^#/ && !/^t,/ { k++; if (k == 3) $NF = 250 } { print }' warm.csv > hot.csv
expect_exit 2 "$rinscal" --batch --log hot.csv
grep -q "hot.csv:$line: column temperature_c: \"250\" degC is outside -100..200 degC" err.txt \
  || fail "absurd temperature: $(cat err.txt)"
awk -F, 'BEGIN { OFS = "," } !/^#/ && !/^t,/ { k++; if (k == 3) $NF = "nan" } { print }' warm.csv > nan.csv
expect_exit 2 "$rinscal" --batch --log nan.csv
grep -q "nan.csv:$line: column temperature_c: \"nan\" is not finite" err.txt || fail "NaN temperature: $(cat err.txt)"
echo "batch end to end ok"
