#!/usr/bin/env bash
# Throughput of fuzzyface's rule engine against fuzzylite 6.0's own `fuzzylite benchmark`, measured
# in the same run on the same engines, the same 1,000 input rows and the same resolutions.
# fuzzylite is given our outputs as expected values and counts its disagreements (tolerance 1e-6;
# the oracle test shows the outputs are in fact bit-identical): the "errors" column must be 0.
# Both sides report their fastest of RUNS passes over the rows (the least disturbed by other
# processes, so that a shared machine biases neither).
# Usage: tests/bench/bench_rules.sh [BUILD_DIR] [RUNS]   (BUILD_DIR built with FFACE_BENCH=ON)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-"$here/build"}
runs=${2:-30}
ex=/usr/share/doc/fuzzylite/examples
command -v fuzzylite >/dev/null || { echo "fuzzylite is not installed" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
engines=("$here/rules/sfr_fake.fll" "$here/rules/compose.fll" "$ex/mamdani/SimpleDimmer.fll"
         "$ex/mamdani/octave/mamdani_tip_calculator.fll" "$ex/mamdani/AllTerms.fll" "$ex/mamdani/Laundry.fll"
         "$ex/takagi-sugeno/octave/heart_disease_risk.fll" "$ex/tsukamoto/tsukamoto.fll")
printf '%-24s %6s %14s %14s %8s %7s\n' engine rows "fuzzyface/s" "fuzzylite/s" ratio errors
for f in "${engines[@]}"; do
  [ -f "$f" ] || continue
  name=$(basename "$f" .fll)
  "$build/tests/rules_oracle" inputs "$f" 1000 7 "$work/$name.in"
  read -r _ rows _ ns ours < <("$build/tests/bench_rules" "$f" "$work/$name.in" "$runs" "$work/$name.expected")
  fuzzylite benchmark "$f" "$work/$name.expected" "$runs" "$work/$name.tsv" >"$work/$name.log" 2>&1
  # fuzzylite's fastest pass (of its t1..tN columns, as ours), and its error count, by header name
  errors=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i } NR == 2 { print $col["errors"] }' \
           "$work/$name.tsv")
  theirs_ns=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "t1") c = i }
                          NR == 2 { for (i = c; i <= NF; i++) print $i }' "$work/$name.tsv" |
              sort -g | head -1)
  theirs=$(awk -v r="$rows" -v ns="$theirs_ns" 'BEGIN { printf "%.0f", r / (ns * 1e-9) }')
  ratio=$(awk -v a="$ours" -v b="$theirs" 'BEGIN { printf "%.1f", a / b }')
  printf '%-24s %6s %14s %14s %7sx %7s\n' "$name" "$rows" "$ours" "$theirs" "$ratio" "$errors"
done
