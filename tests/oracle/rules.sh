#!/usr/bin/env bash
# Oracle test of the rule engine against fuzzylite 6.0 (Debian package `fuzzylite`, not linked):
# for every .fll of rules/, of tests/oracle/engines/ (coverage of every term, norm, hedge,
# activation and defuzzifier) and of fuzzylite's own examples that use only the supported subset,
# evaluate 1,000 random input rows (fixed seed) with both and require agreement to 1e-9.
# fuzzylite's quirks: its exit code is always 0, so its output is checked for "error" and its rows
# are counted; it writes to a temporary file, never to stdout. Engines using our extension
# "Centroid exact" are skipped (fuzzylite cannot read that line). Skipped examples and why:
# tests/oracle/rules-skip.txt.
set -u
SRC=${FFACE_SRC:?FFACE_SRC unset}
BUILD=${FFACE_BUILD:?FFACE_BUILD unset}
ORACLE="$BUILD/tests/rules_oracle"
EXAMPLES=${FUZZYLITE_EXAMPLES:-/usr/share/doc/fuzzylite/examples}
ROWS=1000
SEED=20070501
TOL=1e-9
if ! command -v fuzzylite >/dev/null 2>&1; then
  echo "skipped: fuzzylite is not installed (scripts/setup.sh installs it)" >&2
  exit 77
fi
[ -x "$ORACLE" ] || { echo "FAIL: $ORACLE is not built" >&2; exit 1; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0 engines=0 values=0 skipped=0 worst=0

fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# check ENGINE LABEL: both evaluate the same rows; compare.
check() {
  local fll=$1 label=$2 n
  n=$(printf '%s' "$label" | tr '/' '_')
  if grep -q "Centroid exact" "$fll"; then
    echo "skip $label: uses 'defuzzifier: Centroid exact' (our extension)"; skipped=$((skipped + 1)); return
  fi
  "$ORACLE" inputs "$fll" "$ROWS" "$SEED" "$WORK/$n.in" || { fail "$label: our parser rejects it"; return; }
  fuzzylite -i "$fll" -of fld -o "$WORK/$n.theirs" -d "$WORK/$n.in" -decimals 17 >"$WORK/$n.log" 2>&1
  if grep -qi "error" "$WORK/$n.log" "$WORK/$n.theirs"; then
    fail "$label: fuzzylite reports: $(grep -i -m1 error "$WORK/$n.log" "$WORK/$n.theirs")"; return
  fi
  local rows; rows=$(($(wc -l <"$WORK/$n.theirs") - 1))
  [ "$rows" -eq "$ROWS" ] || { fail "$label: fuzzylite wrote $rows rows, expected $ROWS"; return; }
  "$ORACLE" eval "$fll" "$WORK/$n.in" "$WORK/$n.ours" || { fail "$label: our evaluation failed"; return; }
  local result
  if ! result=$("$ORACLE" compare "$WORK/$n.ours" "$WORK/$n.theirs" "$TOL"); then
    fail "$label: $result"; return
  fi
  echo "ok   $label: $result"
  engines=$((engines + 1))
  values=$((values + $(echo "$result" | awk '{print $4}')))
  worst=$(echo "$result $worst" | awk '{d = $8 + 0; w = $NF + 0; print (d > w ? d : w)}')
}

for f in "$SRC"/rules/*.fll "$SRC"/tests/oracle/engines/*.fll; do
  check "$f" "${f#"$SRC"/}"
done

skiplist="$SRC/tests/oracle/rules-skip.txt"
if [ -d "$EXAMPLES" ]; then
  while IFS= read -r f; do
    rel=${f#"$EXAMPLES"/}
    reason=$(awk -F'\t' -v p="$rel" '$1 == p {print $2}' "$skiplist")
    if [ -n "$reason" ]; then
      if "$ORACLE" inputs "$f" 1 1 "$WORK/probe" 2>/dev/null; then
        fail "$rel is listed as skipped ($reason) but is now supported: remove it from rules-skip.txt"
      else
        echo "skip examples/$rel: $reason"; skipped=$((skipped + 1))
      fi
      continue
    fi
    check "$f" "examples/$rel"
  done < <(find "$EXAMPLES" -name '*.fll' | sort)
else
  echo "note: fuzzylite's examples are not in $EXAMPLES; only our engines were checked" >&2
fi

echo "engines $engines, values compared $values, max abs difference $worst, skipped $skipped, failures $failures"
[ "$failures" -eq 0 ] && [ "$engines" -gt 0 ]
