#!/usr/bin/env bash
# `fuzzyface animate` and the AU layer (issue #17 with #14's action units): BML 1.0's core face
# lexemes and ext:faceFacs realised through the AU library (the bundled one, or --aus FILE); BML
# out of a library written as AUs (one ext:faceFacs per AU, a complex expression's faceFacs per area
# source) read back to the same .fap; the AU route alone (our ff: extension stripped, as another
# realiser reads the block) shows the same apex; bad faceFacs exit 1 with file:line and no output.
source "$FFACE_SRC/tests/cli/lib.sh"
PY=/usr/bin/python3
EX="$SRC/datasets/examples"
AUS="$SRC/tests/cli/data/au/test-aus.xml"

same_animation() {   # A.fap B.fap: equal frames (the header names the input)
  checks=$((checks + 1))
  cmp -s <(tail -n +2 "$1") <(tail -n +2 "$2") || fail "$1 and $2 differ"
}
# fap_value FILE FRAME FAP: the value of FAP in frame FRAME (68-flag form), "-" when not written
fap_value() {
  "$PY" - "$@" <<'PYEOF'
import sys
lines = open(sys.argv[1]).read().split('\n')
n, fap = int(sys.argv[2]), int(sys.argv[3])
mask, vals = lines[1 + 2 * n].split(), lines[2 + 2 * n].split()
faps = [k + 1 for k, m in enumerate(mask) if m == '1']
print(vals[1 + faps.index(fap)] if fap in faps else '-')
PYEOF
}
expect_value() {   # FILE FRAME FAP WANT
  checks=$((checks + 1))
  local got; got=$(fap_value "$1" "$2" "$3")
  [ "$got" = "$4" ] || fail "$1 frame $2 FAP $3: got $got, wanted $4"
}

# ---- BML in: core lexemes and faceFacs, values by hand with test-aus.xml ----
# AU6 12/13 +60, 41/42 +48; AU12 6/7 +40, 12/13 +100; AU15 12/13 -30; AU26 3 +160. At t = 0.8
# (frame 20) every behaviour is at its hold: FAP 12 = max(100 x 0.5, 60 x 0.8) = 50 (the AU rule,
# not 98); FAP 13 = 50 - 30 = 20; FAP 41 = 48 x 0.8 = 38.4, written as 38; FAP 3 = 160 x 0.5 = 80.
H='start="0" attackPeak="0.4" relax="1.2" end="1.6"'
cat > "$WORK/hand.bml" <<BML
<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" xmlns:ext="http://www.bml-initiative.org/bml/coreextensions-1.0" id="h">
  <faceLexeme id="up" lexeme="RAISE_MOUTH_CORNERS" amount="0.5" $H/>
  <ext:faceFacs id="cheek" au="6" side="LEFT" amount="0.8" $H/>
  <ext:faceFacs id="down" au="15" side="RIGHT" amount="1" $H/>
  <ext:faceFacs id="jaw" au="26" $H/>
</bml>
BML
expect_status 0 "$FF" animate "$WORK/hand.bml" --aus "$AUS" -o "$WORK/hand.fap" --bml "$WORK/hand-out.bml" --no-lips
expect_value "$WORK/hand.fap" 20 12 50
expect_value "$WORK/hand.fap" 20 13 20
expect_value "$WORK/hand.fap" 20 41 38
expect_value "$WORK/hand.fap" 20 3 80
expect_value "$WORK/hand.fap" 0 12 0
expect_status 0 grep -q '<ext:faceFacs id="cheek" au="6" side="LEFT" amount="0.8" start="0"' "$WORK/hand-out.bml"
expect_status 0 "$FF" animate "$WORK/hand-out.bml" --aus "$AUS" -o "$WORK/hand2.fap" --no-lips
same_animation "$WORK/hand.fap" "$WORK/hand2.fap"
# without --aus: the bundled AU library (AU12 moves FAP 59 by 6 mm: 245.76 FAPU x 0.5)
grep -v 'ext:faceFacs' "$WORK/hand.bml" > "$WORK/bundled.bml"
expect_status 0 "$FF" animate "$WORK/bundled.bml" -o "$WORK/bundled.fap" --no-lips
expect_value "$WORK/bundled.fap" 20 59 123

# our example, spoken, and read back from its BML
expect_status 0 "$FF" animate "$EX/facs.bml" -o "$WORK/facs.fap" --wav "$WORK/facs.wav" --bml "$WORK/facs-out.bml"
expect_status 0 "$FF" animate "$WORK/facs-out.bml" -o "$WORK/facs2.fap"
same_animation "$WORK/facs.fap" "$WORK/facs2.fap"

# ---- BML out of a library written as AUs ----
LIB="$EX/facs-faces.xml"
printf '%s\n' '<apml xml:lang="en-US"><performative type="inform"><rheme affect="joy">That is wonderful news, really.</rheme></performative></apml>' > "$WORK/joy.apml"
expect_status 0 "$FF" animate "$WORK/joy.apml" --library "$LIB" -o "$WORK/joy.fap" --bml "$WORK/joy.bml" --no-lips
expect_status 0 grep -q '<ff:faceFap id="face1" ff:expression="joy"' "$WORK/joy.bml"
expect_status 0 grep -q '<ext:faceFacs id="face1_au1" au="6" side="BOTH" amount="0.8"' "$WORK/joy.bml"
expect_status 0 grep -q '<ext:faceFacs id="face1_au2" au="12" side="BOTH" amount="0.8"' "$WORK/joy.bml"
expect_status 0 "$FF" animate "$WORK/joy.bml" -o "$WORK/joy2.fap" --no-lips
same_animation "$WORK/joy.fap" "$WORK/joy2.fap"
# a complex one: the felt disappointment's AUs where its areas show (brows: AU1, AU4), the fake
# joy's where its areas show (lips: AU12); joy's AU6 acts most on the lower lids, which the masked
# expression leaves neutral, so it is not written
expect_status 0 "$FF" animate "$EX/masked.apml" --library "$LIB" -o "$WORK/m.fap" --wav "$WORK/m.wav" --bml "$WORK/m.bml"
expect_status 0 grep -q '<ff:faceFap id="face1" ff:expression="complex:masked(disappointment,joy)"' "$WORK/m.bml"
expect_status 0 grep -q '<ext:faceFacs id="face1_au1felt" au="1" side="BOTH" amount="0.6".* ff:source="felt"/>' "$WORK/m.bml"
expect_status 0 grep -q '<ext:faceFacs id="face1_au2felt" au="4"' "$WORK/m.bml"
expect_status 0 grep -q '<ext:faceFacs id="face1_au2fake" au="12" .* ff:source="fake"/>' "$WORK/m.bml"
checks=$((checks + 1)); grep -q 'au="6"' "$WORK/m.bml" && fail "joy's AU6 written for the masked expression"
checks=$((checks + 1)); grep -q 'au="15"\|au="17"' "$WORK/m.bml" && fail "disappointment's mouth AUs written where joy shows"
expect_status 0 "$FF" animate "$WORK/m.bml" --library "$LIB" -o "$WORK/m2.fap" --wav "$WORK/m2.wav"
same_animation "$WORK/m.fap" "$WORK/m2.fap"

# ---- the AU route: the BML another realiser sees (every ff: element and attribute stripped) ----
# The faceFacs alone hold each AU at amount = intensity x the run's peak from attackPeak to relax,
# where fuzzyface's face model decays to the sustain level (datasets/anim/face_timing.csv) and
# moves on Kochanek-Bartels keys; so only the apex must be equal: during the hold every FAP of joy
# (its FAPs are its AUs combined, no variants) has the value of the planner's attack key (ff:keys).
"$PY" - "$WORK/joy.bml" "$WORK/joy-std.bml" <<'PYEOF'
import sys, xml.etree.ElementTree as ET
FF = '{urn:fuzzyface:bml:1.0}'
ET.register_namespace('', 'http://www.bml-initiative.org/bml/bml-1.0')
ET.register_namespace('ext', 'http://www.bml-initiative.org/bml/coreextensions-1.0')
tree = ET.parse(sys.argv[1])
def strip(e):
    for k in [k for k in e.attrib if k.startswith(FF)]: del e.attrib[k]
    for c in list(e):
        if c.tag.startswith(FF): e.remove(c)
        else: strip(c)
strip(tree.getroot())
tree.write(sys.argv[2], encoding='UTF-8', xml_declaration=True)
PYEOF
checks=$((checks + 1)); grep -q 'ff:' "$WORK/joy-std.bml" && fail "ff: left in the stripped BML"
expect_status 0 "$FF" animate "$WORK/joy-std.bml" -o "$WORK/joy-std.fap" --no-lips --no-head --no-gaze
checks=$((checks + 1))
"$PY" - "$WORK/joy.bml" "$WORK/joy-std.fap" <<'PYEOF' || fail "the AU route's apex differs from the planner's"
import sys, xml.etree.ElementTree as ET
FF = '{urn:fuzzyface:bml:1.0}'
face = ET.parse(sys.argv[1]).getroot().find('{urn:fuzzyface:bml:1.0}faceFap')
faps = [int(f) for f in face.get(FF + 'faps').split()]
attack = [float(x) for x in face.get(FF + 'keys').split()[1].split(':')]
mid = (float(face.get('attackPeak')) + float(face.get('relax'))) / 2
lines = open(sys.argv[2]).read().split('\n')
n = int(round(mid * 25))
mask, vals = lines[1 + 2 * n].split(), lines[2 + 2 * n].split()
got = dict(zip([k + 1 for k, m in enumerate(mask) if m == '1'], [float(v) for v in vals[1:]]))
bad = [(f, v, got.get(f)) for f, v in zip(faps, attack[5:]) if got.get(f) is None or abs(got[f] - v) > 0.5]
if bad or len(faps) < 10:
    sys.exit('FAP, planner, AU route: %s' % bad)
PYEOF

# ---- valgrind: our example, no leak or memory error ----
if vg_usable; then
  expect_status 0 "${VG[@]}" "$FF_MEDIA" animate "$EX/facs.bml" -o "$WORK/vg.fap" \
    --wav "$WORK/vg.wav" --bml "$WORK/vg.bml" --timeline "$WORK/vg.json"
else
  echo "skipped the valgrind check: valgrind absent or an instrumented build"
fi

# ---- bad faceFacs: exit 1, file:line, no output ----
bad() {   # bad NAME CONTENT PATTERN [OPTIONS...]
  local name=$1 content=$2 pattern=$3; shift 3
  printf '%s\n' "$content" > "$WORK/$name"
  expect_status 1 "$FF" animate "$WORK/$name" -o "$WORK/bad.fap" --wav "$WORK/bad.wav" --bml "$WORK/bad.bml" "$@"
  expect_stderr "$pattern"
  expect_no_file "$WORK/bad.fap"; expect_no_file "$WORK/bad.wav"; expect_no_file "$WORK/bad.bml"
}
B='<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" xmlns:ext="http://www.bml-initiative.org/bml/coreextensions-1.0" id="b">'
bad au.bml "$B"$'\n<ext:faceFacs id="f" au="2" start="0"/></bml>' \
  'au.bml:2: <faceFacs id="f"> au: AU2 is not in the AU library test-aus' --aus "$AUS"
bad au99.bml "$B"$'\n<ext:faceFacs id="f" au="99" start="0"/></bml>' 'au99.bml:2: <faceFacs id="f"> au: AU99 is not in the AU library'
bad lex.bml "$B"$'\n<faceLexeme id="f" lexeme="RAISE_BROWS" start="0"/></bml>' \
  'lex.bml:2: <faceLexeme id="f"> lexeme RAISE_BROWS \(AUs 1 2\): AU2 is not in the AU library test-aus' --aus "$AUS"
bad side.bml "$B"$'\n<ext:faceFacs id="f" au="12" side="MIDDLE"/></bml>' \
  "side.bml:2: <faceFacs> side 'MIDDLE' is not one of BOTH, LEFT, RIGHT"
bad amount.bml "$B"$'\n<ext:faceFacs id="f" au="12" amount="2"/></bml>' 'amount.bml:2: <faceFacs> amount = 2 is outside \[0, 1\]'
bad noau.bml "$B"$'\n<ext:faceFacs id="f" amount="0.5"/></bml>' 'noau.bml:2: <faceFacs id="f"> needs au'
bad ausfile.bml "$B"$'\n<ext:faceFacs id="f" au="12"/></bml>' 'no-such-aus.xml' --aus "$WORK/no-such-aus.xml"
finish
