#!/usr/bin/env bash
# Fails when a translation of resources/translations is not complete: lupdate
# run on a copy of each .ts (scripts/update-translations.sh) must find no
# string unfinished (new in the sources, or never translated) nor vanished or
# obsolete (gone from the sources), and must leave the copy as it is.
# Usage: check_translations.sh ROOT WORK [LUPDATE]
set -euo pipefail
root=$1
work=$2
export LUPDATE=${3:-lupdate}
rm -rf "$work" && mkdir -p "$work"
status=0
for ts in "$root"/resources/translations/*.ts; do
  copy="$work/$(basename "$ts")"
  cp "$ts" "$copy"
  bash "$root/scripts/update-translations.sh" "$copy"
  if grep -Eq 'type="(unfinished|vanished|obsolete)"' "$copy"; then
    echo "FAIL: $(basename "$ts"): strings not translated or gone from the sources:"
    grep -E -B3 'type="(unfinished|vanished|obsolete)"' "$copy" | grep -E '<source>|<translation' | head -40
    status=1
  elif ! cmp -s "$ts" "$copy"; then
    echo "FAIL: $(basename "$ts") is not what lupdate makes of the sources (run scripts/update-translations.sh):"
    diff -u "$ts" "$copy" | head -40
    status=1
  fi
done
[ $status -eq 0 ] && echo "translations complete: $(ls "$root"/resources/translations/*.ts | wc -l) file(s)"
exit $status
