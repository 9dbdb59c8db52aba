#!/usr/bin/env bash
# Installs every Debian package RINScal needs to build, test and package.
# A no-op when all are present. Debian 12 (bookworm).
set -euo pipefail

packages=(
  cmake g++ make pkg-config ninja-build ccache git dpkg-dev file
  qtbase5-dev libqt5sql5-sqlite libqt5svg5-dev libqt5opengl5-dev
  libqt5serialport5-dev libqwt-qt5-dev libvtk9-qt-dev libvtk9-dev
  qt6-base-dev libqt6sql6-sqlite
  libeigen3-dev libsqlite3-dev nlohmann-json3-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang clang-format clang-tidy libclang-rt-14-dev
  postgresql libqt5sql5-psql libqt6sql6-psql
  xvfb xauth poppler-utils jq sqlite3
  qttools5-dev qttools5-dev-tools qttranslations5-l10n fonts-noto-cjk
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update
$sudo apt-get install -y --no-install-recommends "${missing[@]}"
