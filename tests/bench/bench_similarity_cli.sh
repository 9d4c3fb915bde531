#!/usr/bin/env bash
# The whole process users run: `fuzzyface similarity LIB -o OUT.csv` (default profile and options,
# CSV out) on bench_similarity's synthetic library of N crisp expressions (10-25 FAPs each, N x N
# pairs), with THREADS threads. Baselines measured in the same run, in alternation with it, ROUNDS
# rounds: the same command with 1 thread, and BASELINE (another fuzzyface binary, e.g. main's build
# before a change) with THREADS threads when given. Every output must be byte-identical to the
# first one (the script fails otherwise). Each variant reports its fastest wall time and its least
# CPU time (user + sys) over the rounds, pairs per second of wall and per CPU-second, and the ratio
# to each baseline within each round (the range over the rounds: how much the load moved it). The
# machine's load average is printed before and after: on a shared machine, CPU time is the figure
# that means something; wall time with 2 threads is at best CPU time / 2.
# Usage: tests/bench/bench_similarity_cli.sh [BUILD_DIR] [BASELINE] [ROUNDS] [N] [THREADS]
#   BUILD_DIR built with FFACE_BENCH=ON (default $FFACE_BUILD or build/); BASELINE "" for none.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-${FFACE_BUILD:-"$here/build"}}
baseline=${2:-}
rounds=${3:-3}
n=${4:-2000}
threads=${5:-2}
ff="$build/tools/fuzzyface"
export FUZZYFACE_DATADIR="$here"
[ -x "$ff" ] || { echo "no $ff (build the command)" >&2; exit 1; }
[ -z "$baseline" ] || [ -x "$baseline" ] || { echo "baseline $baseline is not executable" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/tests/bench_similarity" -n "$n" --save-library "$work/lib.xml" --save-only
pairs=$((n * n))

# One timed run: "wall cpu" (seconds) on stdout; the output in $work/$2.csv.
timed() {
  local bin=$1 tag=$2 j=$3 t
  t=$( { TIMEFORMAT='%R %U %S'; time "$bin" similarity "$work/lib.xml" -o "$work/$tag.csv" -j "$j" -q; } 2>&1 )
  awk '{ printf "%.3f %.3f\n", $1, $2 + $3 }' <<<"$t"
}

variants=("new:$ff:$threads" "new-1thread:$ff:1")
[ -n "$baseline" ] && variants+=("baseline:$baseline:$threads")
declare -A best_wall best_cpu
echo "library: $n expressions, $pairs pairs; $threads threads; $rounds rounds; load average $(cut -d' ' -f1-3 /proc/loadavg)"
for ((r = 1; r <= rounds; r++)); do
  declare -A wall cpu
  for v in "${variants[@]}"; do
    IFS=: read -r tag bin j <<<"$v"
    read -r w c < <(timed "$bin" "$tag" "$j")
    wall[$tag]=$w
    cpu[$tag]=$c
    if [ -z "${best_wall[$tag]:-}" ] || awk -v a="$w" -v b="${best_wall[$tag]}" 'BEGIN { exit !(a < b) }'; then best_wall[$tag]=$w; fi
    if [ -z "${best_cpu[$tag]:-}" ] || awk -v a="$c" -v b="${best_cpu[$tag]}" 'BEGIN { exit !(a < b) }'; then best_cpu[$tag]=$c; fi
    cmp -s "$work/new.csv" "$work/$tag.csv" || { echo "FAIL: the output of $tag differs from new's" >&2; exit 1; }
  done
  line="round $r:"
  for v in "${variants[@]}"; do
    IFS=: read -r tag _ _ <<<"$v"
    line+=" $tag ${wall[$tag]} s wall, ${cpu[$tag]} s CPU;"
  done
  for base in new-1thread baseline; do
    [ -n "${cpu[$base]:-}" ] || continue
    rc=$(awk -v a="${cpu[$base]}" -v b="${cpu[new]}" 'BEGIN { printf "%.2f", a / b }')
    rw=$(awk -v a="${wall[$base]}" -v b="${wall[new]}" 'BEGIN { printf "%.2f", a / b }')
    line+=" $base/new: CPU x$rc, wall x$rw;"
  done
  echo "$line load $(cut -d' ' -f1 /proc/loadavg)"
  unset wall cpu
done
echo "outputs byte-identical: $(du -h "$work/new.csv" | cut -f1) of CSV each"
for v in "${variants[@]}"; do
  IFS=: read -r tag bin j <<<"$v"
  awk -v t="$tag" -v j="$j" -v w="${best_wall[$tag]}" -v c="${best_cpu[$tag]}" -v p="$pairs" 'BEGIN {
    printf "%-12s %d thread(s): best wall %.3f s = %.2f M pairs/s; least CPU %.3f s = %.2f M pairs per CPU-second\n",
           t, j, w, p / w / 1e6, c, p / c / 1e6 }'
done
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
