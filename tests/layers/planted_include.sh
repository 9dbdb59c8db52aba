#!/usr/bin/env bash
# The include check passes on a copy of the tree and fails, naming file and
# include, once a violation is planted. Arguments: source tree, work folder, cmake.
set -euo pipefail
src=$1 work=$2 cmake=$3
rm -rf "$work" && mkdir -p "$work"
cp -r "$src/core" "$src/device" "$work/"
check() { "$cmake" -DROOT="$work" -P "$src/tests/layers/check_includes.cmake" 2>&1; }
check > "$work/clean.txt" || { cat "$work/clean.txt"; echo "FAIL: the unchanged copy fails the check"; exit 1; }
echo '#include <QString>' >> "$work/core/src/math/rotation.cpp"
echo '#include <QWidget>' >> "$work/device/src/device_link.cpp"
echo '#include "rinscal/ui/window/main_window.h"' >> "$work/device/include/rinscal/device/device_link.h"
if check > "$work/planted.txt"; then cat "$work/planted.txt"; echo "FAIL: planted violations pass"; exit 1; fi
for expect in "core/src/math/rotation.cpp: #include <QString>" "device/src/device_link.cpp: #include <QWidget>" \
    "device/include/rinscal/device/device_link.h: #include \"rinscal/ui/window/main_window.h\"" "3 include(s)"; do
  grep -qF "$expect" "$work/planted.txt" || { cat "$work/planted.txt"; echo "FAIL: missing \"$expect\""; exit 1; }
done
echo "planted violations reported:"; cat "$work/planted.txt"
