#!/usr/bin/env bash
# The shared archive from the command line, on the real server of CTest's
# pg_server fixture (RINSCAL_TEST_PG): two stations' real calibrations pushed
# (twice: the second copies nothing), a run archived straight into the
# server, hostile text, and a unit's history over 24 sessions (on the server
# and in a file, the same figures, CSV and PDF report).
#   test_archive_server.sh RINSCAL ARCHIVE_WRITER WORKDIR
set -euo pipefail
rinscal=$1 writer=$2 work=$3
source "$(dirname "$0")/common.sh"
[ -n "${RINSCAL_TEST_PG:-}" ] || fail "RINSCAL_TEST_PG is not set: run through CTest"
rm -rf "$work" && mkdir -p "$work" && cd "$work"
newdb() {  # a new database on the test server; prints its URL
  local name="rinscal_app_$$_$1"
  psql -q "$RINSCAL_TEST_PG" -c "CREATE DATABASE $name" >/dev/null
  echo "${RINSCAL_TEST_PG/\/postgres\?//$name?}"
}
lab=$(newdb lab)
quick=(--batch --simulate --rate 50 --rounds 1 --unit RINS-7 --quiet)

# Two stations calibrate the same unit, each into its own file.
"$rinscal" "${quick[@]}" --seed 1 --db bench1.sqlite --station bench-1 || [ $? -eq 1 ]
"$rinscal" "${quick[@]}" --seed 2 --db bench1.sqlite --station bench-1 || [ $? -eq 1 ]
"$rinscal" "${quick[@]}" --seed 3 --db bench2.sqlite --station bench-2 || [ $? -eq 1 ]

expect_exit 0 "$rinscal" --batch --db-push bench1.sqlite --db "$lab"
grep -q "^2 session(s) copied, 0 already there, 0 still recording" out.txt || fail "first push: $(cat out.txt)"
grep -Eq "^copied session 1 \(unit RINS-7, uid [0-9a-f]{32}\) as session 1" out.txt || fail "push line: $(cat out.txt)"
expect_exit 0 "$rinscal" --batch --db-push bench1.sqlite --db "$lab"
grep -q "^0 session(s) copied, 2 already there" out.txt || fail "second push copied again: $(cat out.txt)"
expect_exit 0 "$rinscal" --batch --db-push bench2.sqlite --db "$lab"
grep -q "^1 session(s) copied, 0 already there" out.txt || fail "bench-2 push: $(cat out.txt)"

# A run archived straight into the server, with hostile text as operator and notes.
evil="'); DROP TABLE sessions;--"
"$rinscal" "${quick[@]}" --seed 4 --db "$lab" --station bench-3 --operator "$evil" --notes "$evil" || [ $? -eq 1 ]
expect_exit 0 "$rinscal" --batch --list-sessions --db "$lab"
grep -q "^4 session(s) in $lab" out.txt || fail "list: $(cat out.txt)"
for station in bench-1 bench-2 bench-3; do
  grep -q " $station " out.txt || fail "station $station missing: $(cat out.txt)"
done
grep -qF "$evil" out.txt || fail "hostile operator not read back literally: $(cat out.txt)"
[ "$(psql -tA "$lab" -c "SELECT COUNT(*) FROM sessions WHERE operator = \$\$$evil\$\$ AND notes = \$\$$evil\$\$")" = 1 ] \
  || fail "hostile text not stored literally"
# At most one active set for the unit, whichever station wrote it.
[ "$(psql -tA "$lab" -c "SELECT COUNT(*) FROM parameter_sets WHERE active = 1")" -le 1 ] || fail "two active sets"

# A password in the URL is refused and never printed; an unknown scheme is refused.
expect_exit 2 "$rinscal" --batch --list-sessions --db "postgresql://qe:s3cret@localhost/rinscal"
grep -q "a password in the URL is not taken" err.txt || fail "password: $(cat err.txt)"
grep -q s3cret err.txt out.txt && fail "the password was printed"
expect_exit 2 "$rinscal" --batch --db-push bench1.sqlite --db mysql://lab/rinscal
grep -q 'unknown archive scheme "mysql:"' err.txt || fail "scheme: $(cat err.txt)"
expect_exit 2 "$rinscal" --batch --db-push bench1.sqlite
grep -q "name the shared archive with --db" err.txt || fail "push without --db: $(cat err.txt)"

# A unit's history: 24 sessions, one 40 sigma off in accel.bias.y, two rejected.
history=$(newdb history)
"$writer" history "$history" RINS-H 24
"$writer" history history.sqlite RINS-H 24
for db in "$history" history.sqlite; do
  expect_exit 0 "$rinscal" --batch --unit-history RINS-H --db "$db" --csv history.csv --report history.pdf
  grep -q "^unit RINS-H in $db: 24 session(s), 22 accepted, 2026-01-01T09:00:00Z to 2026-11-19T09:00:00Z" out.txt \
    || fail "history header: $(head -1 out.txt)"
  # Session 10 is the outlier, in accel.bias.y only; the others are over 22 sessions.
  grep -Eq "^accel.bias.y +ug +21 .* 10$" out.txt || fail "outlier: $(grep accel.bias.y out.txt)"
  [ "$(grep -Ec '^(gyro|accel|outer)[^ ]* +[^ ]+ +22 ' out.txt)" = 29 ] || fail "counts: $(cat out.txt)"
  # The sigmas are honest by construction: every sd/sigma within the sampling
  # error of 22 values (relative standard error 0.15; [0.5, 1.5] is 3 of them).
  awk '/^(gyro|accel|outer)/ { if ($7 < 0.5 || $7 > 1.5) { print; bad = 1 } } END { exit bad }' out.txt \
    || fail "a ratio off 1"
  [ "$(wc -l < history.csv)" = $((24 * 30 + 1)) ] || fail "csv rows: $(wc -l < history.csv)"
  grep -q "^10,[0-9a-f]\{32\},[^,]*,2026-05-07T09:00:00Z,yes,accel.bias.y,ug,.*,1.5,yes$" history.csv \
    || fail "csv outlier row: $(grep '^10,.*accel.bias.y' history.csv)"
  # The report: the table on page 1, a plot of each parameter on four more.
  [ "$(pdfinfo history.pdf | awk '/^Pages:/ { print $2 }')" = 5 ] || fail "report pages"
  pdftotext -layout history.pdf history.txt
  grep -q "Unit RINS-H: 24 session(s), 22 accepted, 2026-01-01 to 2026-11-19" history.txt || fail "report summary"
  # The outlier, and the sessions its control chart flagged: 10 and, by the EWMA's memory, each after it.
  grep -Eq "accel.bias.y +ug +21 .* 10 +10–19$" history.txt || fail "report outlier row: $(grep accel.bias.y history.txt | head -2)"
  grep -q "Page 5 of 5" history.txt || fail "report footer"
  grep -v "^report written" out.txt > "history-$([ "$db" = history.sqlite ] && echo file || echo server).txt"
done
cmp <(tail -n +2 history-file.txt) <(tail -n +2 history-server.txt) || fail "the file and the server give other figures"
# The same report in Chinese (--language): headings and table in Chinese,
# parameter names as they are. pdftotext gives some ideographs as their
# Kangxi radicals (test_report_zh.sh); NFKC maps them back.
expect_exit 0 "$rinscal" --batch --unit-history RINS-H --db history.sqlite --report history-zh.pdf --language zh_CN
pdftotext -layout history-zh.pdf - | perl -CSD -MUnicode::Normalize -pe 's/([\x{2F00}-\x{2FD5}])/NFKC($1)/ge' > history-zh.txt
for text in "标定历史" "产品 RINS-H：24 次会话，22 次验收合格" "验收合格会话的重复性" "标准差 / 1σ" "accel.bias.y"; do
  grep -qF "$text" history-zh.txt || fail "Chinese report: no \"$text\""
done
expect_exit 2 "$rinscal" --batch --unit-history NOPE --db "$history"
grep -q "unit NOPE has no finished session with an estimate" err.txt || fail "unknown unit: $(cat err.txt)"
echo "archive server: pushes, history and hostile text OK"
