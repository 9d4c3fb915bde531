#!/usr/bin/env bash
# Fuzz one libFuzzer harness (an FFACE_FUZZ=ON build) for a fixed time, as a test:
#   tests/fuzz/run.sh HARNESS SEED_CORPUS WORK_DIR SECONDS SEED
# The seed corpus (with the crashers kept there) is copied into WORK_DIR, which is emptied first, so
# the repository is never written and every run starts from the same inputs with the same -seed.
# A crash, a leak, a sanitizer report, a broken property (the harnesses abort), an out-of-memory or
# a slow input (over 30 s) fails: the log's end and the input libFuzzer wrote
# (WORK_DIR/crash-*, leak-*, timeout-*, oom-*) are printed; add that input to SEED_CORPUS once the
# bug is fixed. Exit 0 when the time ran out with nothing found, 1 otherwise.
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
[ $# -eq 5 ] || { echo "usage: $0 HARNESS SEED_CORPUS WORK_DIR SECONDS SEED" >&2; exit 2; }
harness=$1 seeds=$2 work=$3 seconds=$4 seed=$5

rm -rf "$work"
mkdir -p "$work/corpus"
cp -R "$seeds"/. "$work/corpus/"

# halt at the first report of either sanitizer, leaks included; the symbolizer names the lines
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
rc=0
"$harness" -max_total_time="$seconds" -seed="$seed" -timeout=30 -rss_limit_mb=2048 \
  -error_exitcode=1 -timeout_exitcode=1 -print_final_stats=1 \
  -artifact_prefix="$work/" "$work/corpus" >"$work/log" 2>&1 || rc=$?
if [ "$rc" -ne 0 ]; then
  tail -n 80 "$work/log"
  echo "run.sh: $(basename "$harness") failed (exit $rc) after at most ${seconds} s with -seed=$seed" >&2
  for f in "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-*; do
    [ -e "$f" ] && echo "run.sh: input: $f" >&2
  done
  exit 1
fi
grep -E '^(Done|stat::number_of_executed_units|stat::peak_rss_mb)|INITED|DONE' "$work/log" | tail -n 4 || true
