#!/usr/bin/env bash
# Throughput of fuzzyface's rule engine against fuzzylite 6.0's own `fuzzylite benchmark`, measured
# in the same run on the same engines, the same 1,000 input rows and the same resolutions.
# fuzzylite is given our outputs as expected values and counts its disagreements (tolerance 1e-6;
# the oracle test shows the outputs are in fact bit-identical): the "errors" column must be 0.
# On a shared machine the load changes from second to second, so the two sides are measured in
# alternation: ROUNDS rounds, each one RUNS passes of ours then RUNS passes of fuzzylite's. Each
# side reports its fastest pass over all rounds (the least disturbed by other processes), and the
# ratio of those is the figure; "rounds" gives the range of the ratios of the rounds' own fastest
# passes, which shows how much the load moved the figure.
# Usage: tests/bench/bench_rules.sh [BUILD_DIR] [RUNS] [ROUNDS]   (BUILD_DIR built with FFACE_BENCH=ON)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-"$here/build"}
runs=${2:-20}
rounds=${3:-5}
ex=/usr/share/doc/fuzzylite/examples
command -v fuzzylite >/dev/null || { echo "fuzzylite is not installed" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
engines=("$here/rules/sfr_fake.fll" "$here/rules/compose.fll" "$ex/mamdani/SimpleDimmer.fll"
         "$ex/mamdani/octave/mamdani_tip_calculator.fll" "$ex/mamdani/AllTerms.fll" "$ex/mamdani/Laundry.fll"
         "$ex/takagi-sugeno/octave/heart_disease_risk.fll" "$ex/tsukamoto/tsukamoto.fll")

# fuzzylite's fastest pass (of its t1..tN columns) and its error count, by header name
theirs_fastest() {
  awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "t1") c = i }
              NR == 2 { for (i = c; i <= NF; i++) print $i }' "$1" | sort -g | head -1
}
theirs_errors() {
  awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i } NR == 2 { print $col["errors"] }' "$1"
}

printf '%-24s %6s %14s %14s %8s %13s %7s\n' engine rows "fuzzyface/s" "fuzzylite/s" ratio rounds errors
for f in "${engines[@]}"; do
  [ -f "$f" ] || continue
  name=$(basename "$f" .fll)
  "$build/tests/rules_oracle" inputs "$f" 1000 7 "$work/$name.in"
  ours_ns="" theirs_ns="" lo="" hi="" errors=0
  for ((k = 1; k <= rounds; k++)); do
    expected=()
    [ "$k" -eq 1 ] && expected=("$work/$name.expected")
    read -r _ rows _ ns _ < <("$build/tests/bench_rules" "$f" "$work/$name.in" "$runs" "${expected[@]}")
    fuzzylite benchmark "$f" "$work/$name.expected" "$runs" "$work/$name.tsv" >"$work/$name.log" 2>&1
    tns=$(theirs_fastest "$work/$name.tsv")
    e=$(theirs_errors "$work/$name.tsv")
    [ "$e" -gt "$errors" ] && errors=$e
    read -r ours_ns theirs_ns lo hi < <(awk -v o="$ns" -v t="$tns" -v O="$ours_ns" -v T="$theirs_ns" \
      -v lo="$lo" -v hi="$hi" 'BEGIN { r = t / o
        if (O == "" || o < O) O = o; if (T == "" || t < T) T = t
        if (lo == "" || r < lo) lo = r; if (hi == "" || r > hi) hi = r
        print O, T, lo, hi }')
  done
  awk -v n="$name" -v r="$rows" -v o="$ours_ns" -v t="$theirs_ns" -v lo="$lo" -v hi="$hi" -v e="$errors" \
    'BEGIN { printf "%-24s %6s %14.0f %14.0f %7.1fx %5.1f-%5.1fx %7s\n", n, r, r / (o * 1e-9), r / (t * 1e-9),
             t / o, lo, hi, e }'
done
