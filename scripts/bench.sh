#!/usr/bin/env bash
# Build (optimised) and run every benchmark of tests/bench/; figures go to stdout.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
FFACE_BUILD_TYPE=Release "$here/scripts/setup.sh" "$here/build-bench" -DFFACE_TESTS=ON -DFFACE_BENCH=ON >/dev/null
export FUZZYFACE_DATADIR="$here"
for b in "$here"/build-bench/tests/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b" "$@"
done
for s in "$here"/tests/bench/*.sh; do
  [ -e "$s" ] || continue
  echo "== $(basename "$s")"
  FFACE_BUILD="$here/build-bench" bash "$s"
done
