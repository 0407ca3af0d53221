# Shared by the case drivers (cases/common/run_rfb_coupled.sh, run_fb_coupled.sh,
# cases/rfb-dem/Allrun); source it, do not run it. Sets ROOT (the project), BIN (its
# executables: $RFB_BIN when set, as ctest sets it to its own build's bin/, else build/bin), PYTHON (Debian's, which has numpy and matplotlib; override with PYTHON=...),
# WM_PROJECT_DIR for Debian's OpenFOAM tools, and the option checks every driver uses.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BIN="${RFB_BIN:-$ROOT/build/bin}"
PYTHON="${PYTHON:-/usr/bin/python3}"
export WM_PROJECT_DIR=/usr/share/openfoam

die() { echo "Allrun: error: $*" >&2; exit 2; }
need() { [[ $# -ge 2 && -n "$2" ]] || die "option $1 needs a value"; }
number() {  # number NAME VALUE: a plain non-negative decimal (1, 1.5, .5, 1e-3)
    [[ "$2" =~ ^[0-9]+([.][0-9]*)?([eE][-+]?[0-9]+)?$|^[.][0-9]+([eE][-+]?[0-9]+)?$ ]] ||
        die "$1 expects a non-negative number, got '$2'"
}
positive() { number "$1" "$2"; awk -v v="$2" 'BEGIN { exit !(v > 0) }' || die "$1 must be > 0, got '$2'"; }
integer() { [[ "$2" =~ ^[1-9][0-9]*$ ]] || die "$1 expects a positive integer, got '$2'"; }
