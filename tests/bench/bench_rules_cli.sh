#!/usr/bin/env bash
# The whole process as users run it: `fuzzyface rules eval FILE --data IN.fld -o OUT` with the
# default options (outputs in their exact form, fface_number_format) against fuzzylite 6.0's own
# command line on the same FLL and rows (`fuzzylite -i FILE -of fld -d IN.fld -o OUT`, its default
# 3 decimals), 20,000 rows of the bundled SFR engines (and compose) by default.
# Both sides run in alternation (ROUNDS rounds, each one run of ours then one of theirs), so a load
# that changes from second to second hits both. Each run's CPU time (user + system, from
# getrusage, in microseconds) and wall time are taken; the figure is the ratio of the fastest CPU times,
# and "rounds" gives the range of the rounds' own ratios. Wall times are printed as well: on a
# shared machine they measure the other processes too.
# Checks: ours with --decimals 3 is byte for byte fuzzylite's output; when a reference build is
# given (FFACE_REF_BUILD, e.g. the main branch's build directory), our default output is byte for
# byte that build's (the same numbers as before a change to the formatter).
# Usage: tests/bench/bench_rules_cli.sh [BUILD_DIR] [ROWS] [ROUNDS]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-${FFACE_BUILD:-"$here/build"}}
rows=${2:-20000}
rounds=${3:-7}
ref=${FFACE_REF_BUILD:-}
command -v fuzzylite >/dev/null || { echo "fuzzylite is not installed" >&2; exit 1; }
export FUZZYFACE_DATADIR="$here"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ff="$build/tools/fuzzyface"

# One run of the command: prints "CPU WALL" in seconds (CPU = user + system of the command alone,
# from getrusage(RUSAGE_CHILDREN) in microseconds: bash's `time` rounds to milliseconds, a twentieth
# of a 20 ms run). Debian's python3 runs it; its own start-up is in neither figure.
measure() {
  /usr/bin/python3 -c '
import resource, subprocess, sys, time
t = time.perf_counter()
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
w = time.perf_counter() - t
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print("%.6f %.6f" % (r.ru_utime + r.ru_stime, w))' "$@"
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores; $rows rows, $rounds rounds"
printf '%-10s %6s %9s %9s %9s %9s %7s %13s  %s\n' engine rows "ours CPU" "fl CPU" "ours wall" "fl wall" ratio \
  "rounds" "checks"
for f in "$here/rules/sfr_fake.fll" "$here/rules/sfr_felt.fll" "$here/rules/compose.fll"; do
  name=$(basename "$f" .fll)
  "$build/tests/rules_oracle" inputs "$f" "$rows" 16 "$work/$name.in"
  stats=""
  for ((k = 1; k <= rounds; k++)); do
    read -r oc ow < <(measure "$ff" rules eval "$f" --data "$work/$name.in" -o "$work/$name.ours")
    read -r tc tw < <(measure fuzzylite -i "$f" -of fld -d "$work/$name.in" -o "$work/$name.theirs")
    stats="$stats $oc $ow $tc $tw"
  done
  "$ff" rules eval "$f" --data "$work/$name.in" --decimals 3 -o "$work/$name.ours3"
  checks=$(cmp -s "$work/$name.ours3" "$work/$name.theirs" && echo "--decimals 3 = fuzzylite" \
           || echo "--decimals 3 DIFFERS from fuzzylite")
  if [ -n "$ref" ]; then
    "$ref/tools/fuzzyface" rules eval "$f" --data "$work/$name.in" -o "$work/$name.ref"
    checks="$checks; $(cmp -s "$work/$name.ours" "$work/$name.ref" && echo "default = reference build" \
                       || echo "default DIFFERS from the reference build")"
  fi
  n=$(($(wc -l < "$work/$name.ours") - 1))
  awk -v e="$name" -v n="$n" -v s="$stats" -v c="$checks" 'BEGIN {
    k = split(s, v, " ")
    for (i = 1; i <= k; i += 4) {
      r = v[i + 2] / v[i]
      if (i == 1 || v[i] < oc) oc = v[i]; if (i == 1 || v[i + 1] < ow) ow = v[i + 1]
      if (i == 1 || v[i + 2] < tc) tc = v[i + 2]; if (i == 1 || v[i + 3] < tw) tw = v[i + 3]
      if (i == 1 || r < lo) lo = r; if (i == 1 || r > hi) hi = r
    }
    printf "%-10s %6d %9.4f %9.4f %9.4f %9.4f %6.1fx %5.1f-%5.1fx  %s\n", e, n, oc, tc, ow, tw, tc / oc, lo, hi, c }'
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "start-up alone (--version, best of $rounds CPU): ours $(for ((k = 1; k <= rounds; k++)); do measure "$ff" --version; done \
  | sort -n | head -1 | cut -d' ' -f1) s, fuzzylite $(for ((k = 1; k <= rounds; k++)); do measure fuzzylite --version; done \
  | sort -n | head -1 | cut -d' ' -f1) s"
