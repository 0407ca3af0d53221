# Sourced by the case drivers (cases/common/driver_lib.sh, cases/fb-dpmfoam/Allrun), with the
# driver's arguments: sets BIN, the folder of the executables they run: $RFB_BIN when set (ctest
# sets it to its own build's bin/), else the bin/ of the build that scripts/setup.sh [DIR] made
# last (its path in the repository's .rfb-build-dir). Needs ROOT (the repository). Without a
# build only --help works.
if [[ -n "${RFB_BIN:-}" ]]; then
    BIN="$RFB_BIN"
elif [[ -f "$ROOT/.rfb-build-dir" ]]; then
    BIN="$(< "$ROOT/.rfb-build-dir")/bin"
elif [[ " $* " == *" --help "* || " $* " == *" -h "* ]]; then
    BIN=""
else
    echo "Allrun: error: no build to run: run scripts/setup.sh [DIR] first (it records DIR in $ROOT/.rfb-build-dir), or set RFB_BIN=DIR/bin" >&2
    exit 2
fi
