#!/usr/bin/env bash
# End to end: acceptance limits, the PDF report and the archive comparison of
# `rinscal --batch`, with no display (DISPLAY and QT_QPA_PLATFORM unset).
# Renders report pages to PNG under the screenshot folder for a person to look at.
# Numbers: the report prints 5 decimals for gyro bias, 3 for the rest; each is
# checked against the --json value to half a unit of its last printed digit.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)  # the short path fixture lives beside the script
rinscal=$1
work=$2
shots=$3
rm -rf "$work" && mkdir -p "$work" "$shots" && cd "$work"
# shellcheck source=common.sh
source "$(dirname "$0")/common.sh"
run() { local want=$1; shift; local rc=0; "$rinscal" --batch "$@" > out.txt 2> err.txt || rc=$?; [ "$rc" -eq "$want" ] || fail "exit $rc, not $want: $* : $(tail -3 err.txt)"; }

cp "$here/short_path.json" short.json
# Limits a 10-minute session meets; the change limits are loose too.
cat > short-limits.json <<'JSON'
{"format": "rinscal-limits/1", "name": "short session limits",
 "groups": {"gyro_bias": {"unit": "deg/h", "max_sigma": 0.05, "max_change": 0.1},
            "gyro_scale": {"max_sigma": 50, "max_change": 100}, "gyro_misalignment": {"max_sigma": 50},
            "accel_bias": {"max_sigma": 50, "max_change": 100}, "accel_scale": {"max_sigma": 50},
            "accel_misalignment": {"max_sigma": 50}, "accel_quadratic": {"max_sigma": 50},
            "inner_lever_arm": {"max_sigma": 5}, "outer_lever_arm": {"max_sigma": 5, "max_change": 5}}}
JSON
sim=(--simulate --path short.json --rate 100 --duration 600)
unit='RINS-<7>&amp;'
op="O'Brien <b>&"

# 1. Accepted, archived: the estimate becomes the unit's active set.
run 0 "${sim[@]}" --seed 7 --limits short-limits.json --unit "$unit" --operator "$op" --notes 'fixture <i>A</i> & co' \
  --db a.sqlite --json r1.json --acceptance a1.json --report r1.pdf --compensation r1.comp --progress
grep -q "acceptance: ACCEPTED against short session limits" out.txt || fail "no accepted line: $(tail -3 out.txt)"
grep -q "now the active parameter set of the unit" out.txt || fail "not activated"
grep -q "^calibrating: forward pass, round 1/3, .*%, ETA" err.txt || fail "no progress lines: $(head -3 err.txt)"
grep -q "^calibrating: done, 100%" err.txt || fail "no final progress line"
head -1 r1.comp | grep -q "rinscal-compensation 1" || fail "compensation header: $(head -1 r1.comp)"
grep -q '"format": "rinscal-acceptance/1"' a1.json || fail "acceptance format"
grep -q '"compared_with_previous": false' a1.json || fail "first run compared with something"
pdftotext -layout r1.pdf r1.txt
[ "$(pdfinfo r1.pdf | awk '/^Pages:/ {print $2}')" -eq 6 ] || fail "page count (header, table, figures 1-4, noise, traceability)"
grep -q "Page size: *595.* x 842" <(pdfinfo r1.pdf) || fail "not A4"
grep -qF "$unit" r1.txt || fail "serial not literal"
grep -qF "$op" r1.txt || fail "operator not literal"
grep -qF 'fixture <i>A</i> & co' r1.txt || fail "notes not literal"
grep -q "ACCEPTED" r1.txt || fail "no verdict"
grep -q "short session limits" r1.txt || fail "no limits name"
grep -q "Figure 4. Convergence: lever arms and quadratic terms" r1.txt || fail "no figure 4"
grep -q "Sign-off" r1.txt || fail "no signature block"
grep -q "UEN" r1.txt || fail "no attitude letters"
# The simulated unit's samples carry no temperature (test_batch.sh checks a log with one).
grep -Eq "^ *Temperature +not in the log$" r1.txt || fail "temperature row: $(grep -i temperature r1.txt)"
[ "$(grep -Ec " PASS *$" r1.txt)" -eq 30 ] || fail "not 30 PASS rows in the accepted report"

# Every parameter: its row holds the --json estimate and sigma (to the printed digits).
jpath() {
  local n=$1 axis=${1##*.}
  local i; case $axis in x) i=0 ;; y) i=1 ;; z) i=2 ;; esac
  case $n in
    gyro.bias.*) echo ".gyro.bias_dph[$i]" ;;
    gyro.scale.*) echo ".gyro.scale_ppm[$i]" ;;
    gyro.misalignment.*) echo ".gyro.misalignment_arcsec.$axis" ;;
    accel.bias.*) echo ".accel.bias_ug[$i]" ;;
    accel.scale.*) echo ".accel.scale_ppm[$i]" ;;
    accel.misalignment.*) echo ".accel.misalignment_arcsec.$axis" ;;
    accel.quadratic.*) echo ".accel.quadratic_ug_per_g2[$i]" ;;
    accel.inner_lever.*) echo ".accel.inner_lever_arm_mm[$i]" ;;
    outer_lever.*) echo ".outer_lever_arm_mm[$i]" ;;
  esac
}
close() {  # printed json: equal to half a unit of the printed last digit
  awk -v p="$1" -v j="$2" 'BEGIN { d = index(p, ".") ? length(p) - index(p, ".") : 0;
    t = 0.5 * 10 ^ -d + 1e-12; e = p - j; if (e < 0) e = -e; exit !(e <= t) }'
}
names=$(jq -r '.parameters[].name' a1.json)
[ "$(echo "$names" | wc -l)" -eq 30 ] || fail "acceptance lists $(echo "$names" | wc -l) parameters"
for n in $names; do
  row=$(grep -E "^ *${n//./\\.} " r1.txt) || fail "no row for $n"
  read -r _ _ pe ps _ <<< "$row"
  p=$(jpath "$n")
  je=$(jq -r "$p" r1.json); js=$(jq -r ".sigma$p" r1.json)
  close "$pe" "$je" || fail "$n estimate: report $pe, json $je"
  close "$ps" "$js" || fail "$n sigma: report $ps, json $js"
  [ "$(jq -r ".parameters[] | select(.name == \"$n\") | .estimate" a1.json)" = "$je" ] || fail "$n: acceptance and params json differ"
done
pdftoppm -r 60 -png -f 1 -l 1 -singlefile r1.pdf "$shots/report-accepted-page1"
pdftoppm -r 60 -png -f 2 -l 2 -singlefile r1.pdf "$shots/report-accepted-parameters"
pdftoppm -r 60 -png -f 3 -l 3 -singlefile r1.pdf "$shots/report-accepted-plots"
pdftoppm -r 60 -png -f 4 -l 4 -singlefile r1.pdf "$shots/report-accepted-plots2"
pdftoppm -r 60 -png -f 5 -l 5 -singlefile r1.pdf "$shots/report-accepted-noise"

# 2. The next session of the unit is compared with the active set; a change
#    limit it exceeds fails those rows, exits 1 and does not replace the active set.
sed 's/"outer_lever_arm": {"max_sigma": 5, "max_change": 5}/"outer_lever_arm": {"max_sigma": 5, "max_change": 0.0001}/' \
  short-limits.json > change-limits.json
run 1 "${sim[@]}" --seed 8 --limits change-limits.json --unit "$unit" --db a.sqlite --acceptance a2.json --report r2.pdf
grep -qF "compared with the active parameter set of unit $unit (session 1)" out.txt || fail "no comparison: $(head -3 out.txt)"
grep -q '"compared_with_previous": true' a2.json || fail "not compared"
[ "$(jq -r '.parameters[] | select(.name == "outer_lever.x") | .verdict' a2.json)" = fail ] || fail "outer_lever.x passed"
jq -e '.parameters[] | select(.name == "outer_lever.x") | .reason | startswith("change ")' a2.json > /dev/null || fail "reason"
prev=$(jq -r '.parameters[] | select(.name == "gyro.bias.x") | .previous' a2.json)
[ "$prev" = "$(jq -r '.gyro.bias_dph[0]' r1.json)" ] || fail "previous gyro.bias.x $prev is not run 1's"
pdftotext -layout r2.pdf r2.txt
grep -q "REJECTED" r2.txt || fail "r2 verdict"
grep -Eq "^ *outer_lever\.x .* FAIL Δ" r2.txt || fail "outer_lever.x row: $(grep outer_lever.x r2.txt)"
grep -q "Change against the active set of session 1" r2.txt || fail "r2 comparison line"
run 0 "${sim[@]}" --seed 9 --limits short-limits.json --unit "$unit" --db a.sqlite --quiet
"$rinscal" --batch --list-sessions --db a.sqlite | grep -q "^3 session(s)" || fail "sessions"

# 3. Tight limits: FAIL rows, REJECTED, exit 1; the outputs are still written.
cat > tight.json <<'JSON'
{"format": "rinscal-limits/1", "name": "tight test limits",
 "groups": {"gyro_bias": {"unit": "deg/h", "max_sigma": 0.0001}},
 "parameters": {"outer_lever.z": {"max_sigma": 0.001}}}
JSON
run 1 "${sim[@]}" --seed 7 --limits tight.json --json r3.json --report r3.pdf --save-log s.rlog
[ -s r3.json ] || fail "no json for a rejected run"
grep -q "acceptance: REJECTED against tight test limits, 4 parameter(s) failed" out.txt || fail "$(grep acceptance out.txt)"
pdftotext -layout r3.pdf r3.txt
grep -q "REJECTED" r3.txt || fail "r3 verdict"
for n in gyro.bias.x gyro.bias.y gyro.bias.z outer_lever.z; do
  grep -Eq "^ *${n//./\\.} .* FAIL σ" r3.txt || fail "$n row not FAIL: $(grep "$n" r3.txt)"
done
grep -Eq "^ *outer_lever\.x .* PASS" r3.txt || fail "outer_lever.x not PASS"
pdftoppm -r 60 -png -f 1 -l 1 -singlefile r3.pdf "$shots/report-rejected-page1"
pdftoppm -r 60 -png -f 2 -l 2 -singlefile r3.pdf "$shots/report-rejected-parameters"
# 3b. From the recorded log: the report names the file and its SHA-256.
run 1 --log s.rlog --limits tight.json --report r4.pdf
pdftotext -layout r4.pdf r4.txt
grep -q "Log file  *s.rlog" r4.txt || fail "log name: $(grep 'Log file' r4.txt)"
grep -q "$(sha256sum s.rlog | cut -d' ' -f1)" r4.txt || fail "log SHA-256: $(grep 'SHA-256' r4.txt)"
run 2 --log s.rlog --report /nonexistent-dir/r.pdf
grep -q "/nonexistent-dir/r.pdf: cannot write" err.txt || fail "unwritable report: $(cat err.txt)"

# 4. Bad limits: exit 2, the file and the field named.
echo '{"format": "rinscal-limits/1", "groups": {"gyro_bias": {"max_sigma": "small"}}}' > bad.json
run 2 "${sim[@]}" --limits bad.json
grep -q "bad.json: groups.gyro_bias.max_sigma: expected a number >= 0 (deg/h)" err.txt || fail "bad limits: $(cat err.txt)"
run 2 "${sim[@]}" --limits missing.json
grep -q "missing.json: cannot open" err.txt || fail "missing limits: $(cat err.txt)"
echo "report end to end ok"
