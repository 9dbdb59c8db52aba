#!/usr/bin/env bash
# The translation check fails on a planted violation: a copy of the sources
# with a new tr() string nobody translated, and one with a translated string
# removed from the sources.
# Usage: planted_string.sh ROOT WORK LUPDATE
set -euo pipefail
root=$1
work=$2
lupdate=$3
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*"; exit 1; }
plant() {  # plant NAME SED-EXPRESSION: a tree copy with main_window.cpp edited
  local tree="$work/$1"
  rm -rf "$tree" && mkdir -p "$tree"
  cp -r "$root/ui" "$root/report" "$root/scripts" "$tree/"
  mkdir -p "$tree/resources" "$tree/core" "$tree/db" "$tree/device"
  cp -r "$root/resources/translations" "$tree/resources/"
  for d in core db device; do cp -r "$root/$d/include" "$tree/$d/"; done
  sed -i "$2" "$tree/ui/src/window/main_window.cpp"
  cmp -s "$root/ui/src/window/main_window.cpp" "$tree/ui/src/window/main_window.cpp" && fail "$1: nothing planted"
  local rc=0
  bash "$here/check_translations.sh" "$tree" "$tree/check" "$lupdate" > "$tree/out.txt" 2>&1 || rc=$?
  [ $rc -ne 0 ] || fail "$1: the check passed"
  grep -q "not translated or gone from the sources" "$tree/out.txt" || fail "$1: $(cat "$tree/out.txt")"
}
plant unfinished 's/tr("Ready")/tr("Ready, planted")/'
plant vanished 's/tr("Unsaved rotation path")/QStringLiteral("Unsaved rotation path")/'
echo "planted strings fail the check"
