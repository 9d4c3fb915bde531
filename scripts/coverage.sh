#!/usr/bin/env bash
# Line and branch coverage of the library (libfuzzyface/src) by the test suite: an instrumented
# build (FFACE_COVERAGE=ON, -O0) in build-coverage/, the tests run there, then gcovr's report
# (summary on stdout, build-coverage/coverage/index.html). Fails when the lines fall below
# FFACE_COVERAGE_MIN_LINES (default 95) or the branches below FFACE_COVERAGE_MIN_BRANCHES (default 90;
# the full suite reached 91.6 % on 2026-12-25, allocation failures included: tests/unit/oom/).
# Usage: scripts/coverage.sh [ctest arguments, e.g. -L unit]   (default: every test but the web ones
#        and cli.install)
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build-coverage"
FFACE_BUILD_TYPE=Debug "$here/scripts/setup.sh" "$build" -DFFACE_COVERAGE=ON -DFFACE_BENCH=OFF \
  -DFFACE_COVERAGE_MIN_LINES="${FFACE_COVERAGE_MIN_LINES:-95}" \
  -DFFACE_COVERAGE_MIN_BRANCHES="${FFACE_COVERAGE_MIN_BRANCHES:-90}"
find "$build" -name '*.gcda' -delete   # counts of earlier runs
args=("$@")
# Left out by default: the web study (a browser, no library code), cli.install, whose consumers link
# the installed library without gcov's runtime, and abi.exports (the instrumented shared library
# exports gcov's own symbols too; the check holds for every other build).
[ ${#args[@]} -gt 0 ] || args=(-E 'study_web|web\.|cli\.install|abi\.exports')
# -O0 and instrumentation make the slowest tests (the fit of the default profile) several times slower.
(cd "$build" && ctest -j "${FFACE_JOBS:-2}" --timeout 3600 --output-on-failure "${args[@]}") || echo "coverage: some tests failed; the report covers what ran" >&2
cmake --build "$build" --target coverage
