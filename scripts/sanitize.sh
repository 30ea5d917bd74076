#!/usr/bin/env bash
# Builds Tethys with AddressSanitizer + UndefinedBehaviorSanitizer (-DTETHYS_SANITIZE=ON) in
# build-asan and runs the test suite under them; any sanitizer report fails the run.
# Usage: bash scripts/sanitize.sh [--quick] [GTEST_FILTER]
#   --quick         leave out the slowest tests (quadrature grids, xarray, the 1024-panel Hulme
#                   comparison): what CI runs
#   GTEST_FILTER    run only these tests (gtest syntax, e.g. 'BadInput*:Resume*')
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build-asan"
filter="*"
if [[ ${1:-} == --quick ]]; then
  filter="-Grid/DeepWaterIntegralTest.*:NetCdf.Xarray*:HemisphereHulme.*"
  shift
fi
filter=${1:-$filter}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTETHYS_SANITIZE=ON >/dev/null
# -j2: 2 cores here; the CGAL units need ~3 GB each under ASan.
cmake --build "$build" -j2
# halt_on_error: a UBSan report is a failure, not a message; leaks are checked at exit.
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$here/scripts/lsan.supp:print_suppressions=0"
"$build/tests/tethys_tests" --gtest_filter="$filter" --gtest_brief=1
