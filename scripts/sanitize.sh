#!/bin/sh
# AddressSanitizer + UndefinedBehaviorSanitizer on our code (docs/sanitizers.md): configures and
# builds DIR (default build-asan) with -DRFB_SANITIZE=ON and runs the unit and integration tests
# there. Leaks inside Debian's libraries are suppressed (tests/sanitizers/lsan.supp, each line
# justified); anything ASan or UBSan finds in our code fails the test that hit it. The build
# itself needs the same environment: gtest's test discovery runs the instrumented executables.
#   scripts/sanitize.sh [DIR] [ctest options, e.g. -R voidage]
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build-asan}
[ $# -gt 0 ] && shift
export LSAN_OPTIONS="suppressions=$ROOT/tests/sanitizers/lsan.supp:print_suppressions=0"
# the slow unwinder: Debian's libraries have no frame pointers, and the fast one then loses the
# frames the suppressions match on; Open MPI must keep its components loaded for the same reason
export ASAN_OPTIONS="suppressions=$ROOT/tests/sanitizers/asan.supp:fast_unwind_on_malloc=0:detect_leaks=1:halt_on_error=1"
export OMPI_MCA_mca_base_component_disable_dlclose=1
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cmake -S "$ROOT" -B "$BUILD" -DRFB_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$BUILD" -j "$(nproc 2>/dev/null || echo 2)"
ctest --test-dir "$BUILD" -L "unit|integration" --output-on-failure "$@"
