#!/usr/bin/env bash
# Mutation testing of the core: each mutant below is one small semantic change to the library; for
# each, the source is changed, build-mutate/ rebuilt, the tests run (unit, oracle and the fast CLI
# tests), and the mutant counts as caught ("killed") when a test fails. The source is restored after
# each mutant (and on interruption). Prints one line per mutant and the score. Not in CI: run it
# before resolving an issue that touches the core (it takes a while: one rebuild per mutant).
# Usage: scripts/mutate.sh [MUTANT_NUMBER...]   (default: all)
# SPDX-License-Identifier: GPL-3.0-or-later
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build-mutate"
jobs=${FFACE_JOBS:-2}
tests=${FFACE_MUTATE_TESTS:-'^(unit\.|oracle\.|cli\.(sets|fap|library|similarity|rules|complex|greta2007|render|plot)$)'}

# file | exact text | its replacement   (the first occurrence is replaced; the text must be there)
mutants=(
  "libfuzzyface/src/rules/activation.c|case CMP_LE: return rules_is_le(d, t);|case CMP_LE: return rules_is_lt(d, t);"
  "libfuzzyface/src/rules/activation.c|case CMP_GE: return rules_is_ge(d, t);|case CMP_GE: return rules_is_gt(d, t);"
  "libfuzzyface/src/face/library_read.c|const char *text = st->text[0] ? st->text : NULL;|const char *text = st->text;"
  "libfuzzyface/src/render/pose.c|double r = e->pupil_r + 0.5 * fap_value(|double r = e->pupil_r + 1.0 * fap_value("
  "libfuzzyface/src/fuzzy/owa.c|s += (double)(n - 1 - i) * w[i];|s += (double)(n - i) * w[i];"
  "libfuzzyface/src/fuzzy/measures.c|return clamp_unit(inter / uni);|return clamp_unit(inter / (uni + 1e-12));"
  "libfuzzyface/src/base/number.c|for (int digits = 15; digits < FFACE_NUMBER_MAX_PRECISION; digits++) {|for (int digits = 16; digits < FFACE_NUMBER_MAX_PRECISION; digits++) {"
  "libfuzzyface/src/base/text.c|    if (n > BASE_LINE_MAX)|    if (n > BASE_LINE_MAX + 1)"
)

restore() { [ -n "${saved:-}" ] && [ -f "$saved" ] && cp "$saved" "$here/$file" && rm -f "$saved"; saved=""; }
trap 'restore; exit 130' INT TERM

FFACE_BUILD_TYPE=Release "$here/scripts/setup.sh" "$build" -DFFACE_BENCH=OFF -DFFACE_PYTHON=OFF >/dev/null || exit 1
which=("$@")
[ ${#which[@]} -gt 0 ] || which=($(seq 1 ${#mutants[@]}))
killed=0 total=0
for n in "${which[@]}"; do
  IFS='|' read -r file from to <<<"${mutants[$((n - 1))]}"
  saved=$(mktemp)
  cp "$here/$file" "$saved"
  if ! python3 - "$here/$file" "$from" "$to" <<'PY'
import sys
path, a, b = sys.argv[1:4]
s = open(path).read()
if a not in s:
    sys.exit(1)
open(path, "w").write(s.replace(a, b, 1))
PY
  then
    echo "mutant $n: its text is no longer in $file: update the list" >&2
    restore
    continue
  fi
  total=$((total + 1))
  if ! cmake --build "$build" -j "$jobs" >/dev/null 2>&1; then
    verdict="killed (does not build)"
    killed=$((killed + 1))
  elif (cd "$build" && ctest -j "$jobs" -R "$tests" >/dev/null 2>&1); then
    verdict="SURVIVED"
  else
    verdict="killed"
    killed=$((killed + 1))
  fi
  printf 'mutant %2d %-9s %s: %s -> %s\n' "$n" "$verdict" "$file" "$from" "$to"
  restore
done
cmake --build "$build" -j "$jobs" >/dev/null 2>&1
[ "$total" -gt 0 ] && echo "score: $killed of $total mutants killed ($((100 * killed / total)) %)"
