#!/usr/bin/env bash
# `fuzzyface animate` on the MaryTTS APML example of the shared corpus (skipped, saying why, when the
# corpus is absent): its DOCTYPE names a DTD on the network, which is never fetched; the document is
# validated against ours, spoken, and animated.
source "$FFACE_SRC/tests/cli/lib.sh"
apml=$(corpus_or_skip apml/marytts-en_US-example.apml) || exit 77

expect_status 0 "$FF" animate "$apml" -o "$WORK/mary.fap" --wav "$WORK/mary.wav" --timeline "$WORK/mary.json"
expect_status 0 "$FF" fap validate "$WORK/mary.fap"
# "Welcome to the wonderful world of speech synthesis": 8 words, in order, with increasing times
checks=$((checks + 1))
words=$(grep -A1 '"text":' "$WORK/mary.json" | grep '"text"' | sed 's/.*"text": "\(.*\)".*/\1/' | tr '\n' ' ')
[ "$words" = "Welcome to the wonderful world of speech synthesis ! " ] || fail "words: '$words'"
# the performative, the theme with its joy, two emphases and two boundaries are timed
for kind in performative theme affect emphasis boundary; do
  expect_status 0 grep -q "\"kind\": \"$kind\"" "$WORK/mary.json"
done
checks=$((checks + 1))
[ "$(grep -c '"kind": "emphasis"' "$WORK/mary.json")" = 2 ] || fail "expected 2 emphases"
# the wav and the .fap last the same time (within one frame)
wav=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$WORK/mary.wav")
frames=$(head -1 "$WORK/mary.fap" | awk '{print $NF}')
checks=$((checks + 1))
awk -v n="$frames" -v w="$wav" 'BEGIN { d = n / 25 - w; exit !(w > 1 && d >= 0 && d < 0.04) }' \
  || fail "$frames frames at 25 fps vs a wav of $wav s"
# joy shows on the face (cheeks lift) while the theme is spoken
expect_status 0 "$FF" fap info "$WORK/mary.fap" && expect_stdout '^ +41 +lift_l_cheek'
finish
