#!/usr/bin/env bash
# Peak memory and time of `fuzzyface animate` on generated APML documents of about 10 minutes and
# 1 hour of speech (the paragraphs of bench_animate.c, repeated: performatives, themes and rhemes,
# emphases, plain and complex affects, pauses and boundaries; generated text, no corpus). Issue #16:
# memory bounded by a fixed window, one hour of speech in under 200 MB.
# Each document is animated with the .fap and the wav (the streamed outputs), then with every output
# (--timeline and --bml too); peak RSS (maximum resident set size of the child, /usr/bin/time),
# wall time and CPU time (user + sys) are reported, and the 1 h / 10 min ratio of the peaks: a
# bounded run stays near 1, a run that holds everything grows with the duration (about 6).
# BASELINE=/path/to/an/older/fuzzyface measures that binary too, alternating with ours, in the
# same run (e.g. a build of main before the streaming, to show the old figures).
# Usage: tests/bench/bench_animate_memory.sh [BUILD_DIR]   (default $FFACE_BUILD, else build/)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-${FFACE_BUILD:-$here/build}}
ff="$build/tools/fuzzyface"
[ -x "$ff" ] || { echo "no $ff (build the tools first)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (Debian package time)" >&2; exit 1; }
export FUZZYFACE_DATADIR="$here"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# An APML document of n paragraphs, about 3.55 s of speech each (170: 10 minutes, 1020: 1 hour).
make_apml() {
  local n=$1 i a
  local affects=(joy "complex:masked(disappointment,joy)" sadness "complex:fake(surprise)" anger
                 "complex:inhibited(contempt)" surprise fear disgust embarrassment)
  printf '<?xml version="1.0"?>\n<apml xml:lang="en-US">\n'
  for ((i = 0; i < n; i++)); do
    a=${affects[i % 10]}
    case $((i % 4)) in
    0) printf '<performative type="inform"><theme affect="%s">The results of the second study are in</theme><rheme>and they are <emphasis level="strong">much</emphasis> better than we expected<boundary type="LL"/></rheme></performative>\n' "$a" ;;
    1) printf '<performative type="suggest"><theme>Perhaps we should</theme><rheme affect="%s" certainty="uncertain">look at the <emphasis level="medium" x-pitchaccent="LplusHstar">other</emphasis> group first</rheme></performative><pause sec="0.4"/>\n' "$a" ;;
    2) printf '<performative type="disagree"><rheme affect="%s">No, that is <emphasis level="strong">not</emphasis> what the participants said<boundary type="H"/> at all</rheme></performative>\n' "$a" ;;
    3) printf '<performative type="greet"><theme affect="%s">Hello again, and thank you for coming back</theme><rheme meta-cognitive="thinking">we will need <emphasis level="weak">about</emphasis> ten minutes</rheme></performative>\n' "$a" ;;
    esac
  done
  printf '</apml>\n'
}

# run BIN DOC OUTPUTS -> "peak_MB wall_s cpu_s speech_s"
run() {
  local bin=$1 doc=$2 outs=$3 extra=()
  [ "$outs" = all ] && extra=(--timeline "$work/out.json" --bml "$work/out.bml")
  /usr/bin/time -f '%M %e %U %S' -o "$work/time" "$bin" animate "$doc" -o "$work/out.fap" --wav "$work/out.wav" \
    "${extra[@]}" >/dev/null 2>"$work/err" || { cat "$work/err" >&2; exit 1; }
  local frames fps
  read -r _ _ fps frames < <(head -1 "$work/out.fap")
  awk -v f="$frames" -v r="$fps" '{ printf "%.1f %.2f %.2f %.1f\n", $1 / 1024, $2, $3 + $4, f / r }' "$work/time"
}

bins=(ours)
[ -n "${BASELINE:-}" ] && bins+=(baseline)
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores; $(date -u +%FT%TZ)"
printf '%-9s %-8s %-8s %9s %10s %8s %8s\n' binary speech outputs "peak MB" "speech s" "wall s" "cpu s"
make_apml 170 >"$work/10min.apml"
make_apml 1020 >"$work/1h.apml"
declare -A peak
for outs in fap+wav all; do
  for doc in 10min 1h; do
    for b in "${bins[@]}"; do   # ours and the baseline in alternation, on the same document
      bin=$ff
      [ "$b" = baseline ] && bin=$BASELINE
      read -r mb wall cpu speech < <(run "$bin" "$work/$doc.apml" "$outs")
      peak[$b.$outs.$doc]=$mb
      printf '%-9s %-8s %-8s %9s %10s %8s %8s\n' "$b" "$doc" "$outs" "$mb" "$speech" "$wall" "$cpu"
    done
  done
done
echo
for b in "${bins[@]}"; do
  for outs in fap+wav all; do
    awk -v b="$b" -v o="$outs" -v s="${peak[$b.$outs.10min]}" -v l="${peak[$b.$outs.1h]}" \
      'BEGIN { printf "%-9s %-8s peak 1 h / 10 min = %.2f (%.1f MB / %.1f MB); 1 h under 200 MB: %s\n", b, o, l / s, l, s,
               l < 200 ? "yes" : "NO" }'
  done
done
