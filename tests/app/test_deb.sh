#!/usr/bin/env bash
# Builds the .deb with CPack, unpacks it with dpkg-deb -x and runs the unpacked rinscal.
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$build"
cpack -G DEB -B "$work/pkg" > "$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/pkg/*.deb)
echo "package: $(basename "$deb")"
dpkg-deb -I "$deb" | grep -E "Package|Version|Depends"
# Captured first: with pipefail, grep -q closing the pipe early made dpkg-deb die of SIGPIPE now and then.
info=$(dpkg-deb -I "$deb")
grep -q "libqt5sql5-sqlite" <<< "$info" || { echo "Depends lacks libqt5sql5-sqlite"; exit 1; }
dpkg-deb -x "$deb" "$work/root"
for f in usr/bin/rinscal usr/share/applications/rinscal.desktop usr/share/icons/hicolor/scalable/apps/rinscal.svg \
         usr/share/metainfo/io.rinscal.RINScal.metainfo.xml usr/share/man/man1/rinscal.1.gz; do
  [ -e "$work/root/$f" ] || { echo "missing in package: $f"; exit 1; }
done
"$work/root/usr/bin/rinscal" --version | tee "$work/version.txt"
grep -q "^VTK 9" "$work/version.txt"
help=$(env -u DISPLAY "$work/root/usr/bin/rinscal" --batch --help)
grep -q -- "--batch" <<< "$help"
echo "unpacked rinscal runs"
