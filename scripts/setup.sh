#!/bin/sh
# Set-up used by both README commands: install the Debian packages that are missing (and only
# those), configure and build. A second run installs nothing and rebuilds only what changed.
#   scripts/setup.sh [BUILD_DIR]      (default: build)
#   RFB_VALIDATION=1 scripts/setup.sh [BUILD_DIR]   also the packages of the validation pictures
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build}

PACKAGES="build-essential cmake libgtest-dev openmpi-bin libopenmpi-dev liggghts libliggghts-dev \
python3 python3-numpy python3-scipy python3-matplotlib openfoam libopenfoam dpkg-dev bzip2 xz-utils patch"
# RFB_VALIDATION=1: also what the validation scripts' pictures need (Figs. 6, 7, 12: VTK under a
# virtual X display; the ParaView state file's check). Not needed to build or to run the tests.
if [ "${RFB_VALIDATION:-0}" = 1 ]; then
  PACKAGES="$PACKAGES xvfb paraview python3-paraview"
fi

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

# The project's Python package (python/rfbcoating) for /usr/bin/python3, as an editable install:
# a .pth file naming this tree's python/ in Debian's site directory for local packages (root) or
# the user site. ctest and the case drivers set PYTHONPATH to their own tree's python/ anyway.
if [ "$(id -u)" -eq 0 ]; then
  SITE=$(/usr/bin/python3 -c 'import sys; print("/usr/local/lib/python%d.%d/dist-packages" % sys.version_info[:2])')
else
  SITE=$(/usr/bin/python3 -m site --user-site)
fi
mkdir -p "$SITE"
echo "$ROOT/python" > "$SITE/rfbcoating.pth.tmp" && mv "$SITE/rfbcoating.pth.tmp" "$SITE/rfbcoating.pth"
echo "setup: rfbcoating (python/) for /usr/bin/python3 through $SITE/rfbcoating.pth"

JOBS=$(nproc 2>/dev/null || echo 2)
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD" -j "$JOBS"
# the build the case drivers and validation scripts run when RFB_BIN is not set
# (cases/common/build_dir.sh, rfbcoating.runs.build_bin): the one set up last
BUILD_ABS=$(cd "$BUILD" && pwd)
echo "$BUILD_ABS" > "$ROOT/.rfb-build-dir.tmp" && mv "$ROOT/.rfb-build-dir.tmp" "$ROOT/.rfb-build-dir"
echo "setup: the case drivers run the executables of $BUILD_ABS/bin (recorded in .rfb-build-dir; RFB_BIN overrides)"
