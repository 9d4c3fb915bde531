#!/usr/bin/env bash
# Set everything up and run the whole test suite: unit, CLI, oracle tests on an optimised build,
# then the unit and CLI tests again on an ASan+UBSan build.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)

"$here/scripts/setup.sh" "$here/build" -DFFACE_WERROR=ON
(cd "$here/build" && ctest --output-on-failure -j "$jobs")

FFACE_BUILD_TYPE=Debug "$here/scripts/setup.sh" "$here/build-asan" -DFFACE_SANITIZE=ON -DFFACE_WERROR=ON -DFFACE_BENCH=OFF
(cd "$here/build-asan" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
   ctest --output-on-failure -j "$jobs" -LE oracle)
