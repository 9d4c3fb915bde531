# The `fuzzyface` command itself: dispatch, --help, --version, exit statuses, and the output
# files every subcommand writes through cli_out (mode, no leftovers on failure).
source "$FFACE_SRC/tests/cli/lib.sh"

expect_status 0 "$FF" --version && expect_stdout '^fuzzyface [0-9]+\.[0-9]+\.[0-9]+$'
expect_status 0 "$FF" --help
for cmd in fap sets owa library similarity plot complex stimuli rules; do
  expect_stdout "^  $cmd "
done
expect_stdout 'Exit status: 0 success, 1 bad input or failure, 2 usage error'
for cmd in fap sets owa library similarity plot complex stimuli rules; do
  expect_status 0 "$FF" "$cmd" --help && expect_stdout 'Usage: fuzzyface'
done
expect_status 2 "$FF" && expect_stderr 'Usage: fuzzyface COMMAND'
expect_status 2 "$FF" frobnicate && expect_stderr "unknown command 'frobnicate'"

# Outputs get the mode a plain file would (umask applied), not mkstemp's 0600.
smile="$SRC/datasets/examples/smile.fap"
(umask 022 && "$FF" fap convert "$smile" -o "$WORK/smile.csv") >/dev/null 2>&1
checks=$((checks + 1))
[ "$(stat -c %a "$WORK/smile.csv" 2>/dev/null)" = 644 ] || fail "output mode is $(stat -c %a "$WORK/smile.csv") with umask 022"
(umask 077 && "$FF" fap convert "$smile" -o "$WORK/private.csv") >/dev/null 2>&1
checks=$((checks + 1))
[ "$(stat -c %a "$WORK/private.csv" 2>/dev/null)" = 600 ] || fail "output mode ignores umask 077"

# An existing output survives a failed run untouched, and no temporary file is left.
printf 'keep me\n' >"$WORK/keep.csv"
printf '2.1 broken 25 2\n' >"$WORK/broken.fap"
expect_status 1 "$FF" fap convert "$WORK/broken.fap" -o "$WORK/keep.csv"
checks=$((checks + 1))
[ "$(cat "$WORK/keep.csv")" = "keep me" ] || fail "a failed run changed the existing output"
ls "$WORK"/keep.csv.tmp* >/dev/null 2>&1 && fail "a temporary output file was left behind"

# An output in a folder that does not exist: a clear error, exit 1.
expect_status 1 "$FF" fap convert "$smile" -o "$WORK/no/such/dir/out.csv"
expect_stderr 'no/such/dir/out.csv: cannot create output'
finish
