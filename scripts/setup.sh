#!/bin/sh
# Set-up used by both README commands: install the Debian packages that are missing (and only
# those), configure and build. A second run installs nothing and rebuilds only what changed.
#   scripts/setup.sh [BUILD_DIR]      (default: build)
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build}

PACKAGES="build-essential cmake libgtest-dev openmpi-bin libopenmpi-dev liggghts libliggghts-dev \
python3 python3-numpy python3-matplotlib openfoam libopenfoam dpkg-dev bzip2 xz-utils patch"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
if [ -n "$missing" ]; then
  echo "setup: installing missing Debian packages:$missing"
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: error: packages missing and not root; run as root or install:$missing" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends $missing
else
  echo "setup: all Debian packages present"
fi

JOBS=$(nproc 2>/dev/null || echo 2)
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD" -j "$JOBS"
