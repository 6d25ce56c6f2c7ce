#!/bin/sh
# Installs the Debian packages taxisim needs (only those missing), then configures and builds.
# Usage: scripts/setup.sh [BUILD_DIR] [extra cmake -D options...]
set -eu
cd "$(dirname "$0")/.."

packages="build-essential cmake pkg-config libgsl-dev libinih-dev libcjson-dev libcmocka-dev
  libpng-dev libdeflate-dev libfreetype-dev libfontconfig-dev fonts-dejavu-core
  libgl-dev libosmesa6-dev libosmesa6 libegl-dev libegl1 libegl-mesa0 libgl1-mesa-dri pngcheck ffmpeg clang libclang-rt-14-dev valgrind strace parallel"

missing=""
for p in $packages; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
if [ -n "$missing" ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "taxisim setup: missing Debian packages:$missing" >&2
    echo "run this script as root (or: sudo apt-get install$missing)" >&2
    exit 1
  fi
  echo "taxisim setup: installing$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing
fi

build=${1:-build}
[ $# -gt 0 ] && shift
# CC (e.g. clang for the fuzz build) is honoured by cmake on the first configure of a build tree
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
