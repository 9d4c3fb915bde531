#!/usr/bin/env bash
# CLI tests of interruption (tools/common/temps.h): SIGINT and SIGTERM in the middle of a long run
# exit 130 and 143, leave no temporary file or folder and no child process, and the previous output
# is intact; --force replaces a folder so that it is, at every moment, the complete old one or the
# complete new one, even under SIGKILL.
source "$FFACE_SRC/tests/cli/lib.sh"

# A batch long enough to be interrupted: 72 masked pairs, 5 minutes of animation each.
cat > "$WORK/big.xml" <<'EOF'
<stimuli name="big"><envelope attack="0.4" sustain="300" release="0.4" fps="25"/>
<pairs type="masked" expressions="anger joy sadness fear disgust surprise contempt disappointment embarrassment"/></stimuli>
EOF
SMALL="$SRC/datasets/examples/stimuli-paper.xml"

# wait_for GLOB [N] : wait (at most 60 s) until the glob names at least N (default 1) files
wait_for() {
  local n=${2:-1}
  for _ in $(seq 600); do
    # shellcheck disable=SC2086
    [ "$(ls -d $1 2>/dev/null | wc -l)" -ge "$n" ] && return 0
    sleep 0.1
  done
  return 1
}

# no_temporaries DIR : nothing named *.tmp* or *.old* is left in DIR
no_temporaries() {
  checks=$((checks + 1))
  local left
  left=$(find "$1" -maxdepth 1 \( -name '*.tmp*' -o -name '*.old*' \) | head -5)
  [ -z "$left" ] || fail "temporaries left behind: $left"
}

# interrupted SIGNAL STATUS : the last background run ($pid) was sent SIGNAL and exited STATUS
interrupted() {
  local sig=$1 want=$2 kids
  checks=$((checks + 1))
  kids=$(pgrep -P "$pid" | tr '\n' ' ')
  kill -s "$sig" "$pid"
  wait "$pid"
  local got=$?
  [ "$got" -eq "$want" ] || fail "SIG$sig: exited $got, expected $want"
  grep -q "SIG$sig" "$WORK/bg.err" || fail "SIG$sig: no message saying so: $(head -c 300 "$WORK/bg.err")"
  for k in $kids; do   # its children (ffmpeg) are gone too, not even left as zombies
    checks=$((checks + 1))
    if ps -o stat= -p "$k" >/dev/null 2>&1; then fail "SIG$sig: child $k still there"; fi
  done
}

# ---- a stimuli batch replacing an older one (--force): the older one stays as it was ----
expect_status 0 "$FF" stimuli "$SMALL" -o "$WORK/batch" --quiet
cp -r "$WORK/batch" "$WORK/batch.copy"
for sig in INT TERM; do
  want=$([ $sig = INT ] && echo 130 || echo 143)
  # a non-interactive shell starts background jobs with SIGINT ignored: give it back its default
  env --default-signal=INT "$FF" stimuli "$WORK/big.xml" -o "$WORK/batch" --force --quiet --threads 2 \
    2>"$WORK/bg.err" & pid=$!
  wait_for "$WORK/batch.tmp*/*.fap" 3 || fail "SIG$sig: the batch did not start"
  if [ $sig = INT ]; then   # SIGRTMAX-1, the cleanup thread's stop at a normal exit, from another process: ignored
    kill -s RTMAX-1 "$pid"
    sleep 0.3
    checks=$((checks + 1))
    kill -0 "$pid" 2>/dev/null || fail "SIGRTMAX-1 from another process ended the run"
  fi
  interrupted $sig "$want"
  no_temporaries "$WORK"
  expect_status 0 diff -r "$WORK/batch.copy" "$WORK/batch"
done

# ---- a fresh batch interrupted: nothing at all is left ----
"$FF" stimuli "$WORK/big.xml" -o "$WORK/fresh" --quiet 2>"$WORK/bg.err" & pid=$!
wait_for "$WORK/fresh.tmp*/*.fap" 2 || fail "the fresh batch did not start"
interrupted TERM 143
expect_no_file "$WORK/fresh"

# ---- a video (ffmpeg, a child process): the old video stays, ffmpeg is stopped ----
if command -v ffmpeg >/dev/null; then
  expect_status 0 "$FF" complex fake joy --format fap --attack 1 --sustain 2 --release 1 -o "$WORK/short.fap"
  expect_status 0 "$FF" render "$WORK/short.fap" -o "$WORK/video.mp4" --size 64x64 --quiet
  cp "$WORK/video.mp4" "$WORK/video.copy"
  expect_status 0 "$FF" complex fake joy --format fap --attack 1 --sustain 600 --release 1 -o "$WORK/long.fap"
  for sig in INT TERM; do
    want=$([ $sig = INT ] && echo 130 || echo 143)
    env --default-signal=INT "$FF" render "$WORK/long.fap" -o "$WORK/video.mp4" --size 256x256 --quiet \
      2>"$WORK/bg.err" & pid=$!
    wait_for "$WORK/video.mp4.tmp*" || fail "SIG$sig: the video did not start"
    sleep 0.5   # ffmpeg is running and writing
    interrupted $sig "$want"
    no_temporaries "$WORK"
    expect_status 0 cmp "$WORK/video.copy" "$WORK/video.mp4"
  done
  # a folder of PNG frames
  env --default-signal=INT "$FF" render "$WORK/long.fap" -o "$WORK/frames" --size 128x128 --quiet \
    2>"$WORK/bg.err" & pid=$!
  wait_for "$WORK/frames.tmp*/*.png" 5 || fail "the frames did not start"
  interrupted INT 130
  expect_no_file "$WORK/frames"
else
  echo "skipped the video checks: ffmpeg absent"
fi

# ---- --force replaces a folder in one step: killed (SIGKILL, no cleanup) at any moment, the folder
# is the complete old batch or the complete new one ----
expect_status 0 "$FF" stimuli "$SMALL" -o "$WORK/new" --quiet
# the old batch: many files, so that deleting it after the swap takes a while
mkdir "$WORK/old"
(cd "$WORK/old" && seq 1 5000 | sed 's/$/.fap/' | xargs touch && echo old > manifest.csv)
ls "$WORK/old" | sort > "$WORK/old.list"
old_seen=0
new_seen=0
for delay in 0 0.05 0.1 0.2 0.3 0.5 0.8 1.2 2; do
  rm -rf "$WORK/repl" "$WORK"/repl.tmp* "$WORK"/repl.old*
  cp -r "$WORK/old" "$WORK/repl"
  "$FF" stimuli "$SMALL" -o "$WORK/repl" --force --quiet 2>/dev/null & pid=$!
  sleep "$delay"
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  checks=$((checks + 1))
  if [ ! -d "$WORK/repl" ]; then
    fail "killed after ${delay}s: the output folder is missing"
  elif cmp -s <(ls "$WORK/repl" | sort) "$WORK/old.list"; then
    old_seen=$((old_seen + 1))
  elif diff -r "$WORK/new" "$WORK/repl" >/dev/null; then
    new_seen=$((new_seen + 1))
  else
    fail "killed after ${delay}s: the output folder is neither the old nor the new batch"
  fi
done
echo "SIGKILL during --force: old batch found $old_seen times, new batch $new_seen times"
# uninterrupted: the new one is in place and the old one deleted, nothing else left
rm -rf "$WORK/repl" "$WORK"/repl.tmp* "$WORK"/repl.old*
cp -r "$WORK/old" "$WORK/repl"
"$FF" stimuli "$SMALL" -o "$WORK/repl" --force --quiet 2>"$WORK/bg.err"
expect_status 0 diff -r "$WORK/new" "$WORK/repl"
no_temporaries "$WORK"

finish
