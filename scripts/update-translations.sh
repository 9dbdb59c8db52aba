#!/usr/bin/env bash
# Updates resources/translations/*.ts from the sources (lupdate): new strings
# come in unfinished, strings gone from the sources are dropped. Translate the
# new ones in Qt Linguist (or the XML); the build compiles the .ts
# (report/CMakeLists.txt). With .ts arguments, updates those files instead and
# marks the strings gone as vanished (tests/i18n checks a copy of the tree's).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lupdate=${LUPDATE:-lupdate}
ts_files=("$@")
drop=()
if [ ${#ts_files[@]} -eq 0 ]; then
  ts_files=("$root"/resources/translations/*.ts)
  drop=(-no-obsolete)  # the tree's own files: strings gone from the sources go too
fi
# The include paths let lupdate resolve the classes of the C++17 nested namespaces (rinscal::ui).
includes=()
for d in core db device report ui; do includes+=(-I "$root/$d/include"); done
cd "$root"
"$lupdate" -silent -locations none "${drop[@]}" "${includes[@]}" -recursive ui report -ts "${ts_files[@]}"
