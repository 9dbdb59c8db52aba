#!/usr/bin/env bash
# Updates resources/translations/*.ts from the sources (lupdate): new strings
# come in unfinished, removed ones are marked vanished. Translate them in Qt
# Linguist (or the XML), then the build compiles the .ts (report/CMakeLists.txt).
# With a .ts argument, updates that file instead (tests/i18n checks a copy).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lupdate=${LUPDATE:-lupdate}
ts_files=("$@")
[ ${#ts_files[@]} -gt 0 ] || ts_files=("$root"/resources/translations/*.ts)
# The include paths let lupdate resolve the classes of the C++17 nested namespaces (rinscal::ui).
includes=()
for d in core db device report ui; do includes+=(-I "$root/$d/include"); done
cd "$root"
"$lupdate" -silent -locations none "${includes[@]}" -recursive ui report -ts "${ts_files[@]}"
