# Install rules: `cmake --install` into a prefix, then a program outside the project builds against
# it twice, through find_package(fuzzyface) and through pkg-config, and runs.
source "$FFACE_SRC/tests/cli/lib.sh"
build=${FFACE_BUILD:?FFACE_BUILD unset}
if grep -q '^FFACE_SANITIZE:BOOL=ON' "$build/CMakeCache.txt"; then
  echo "skipped: the sanitizer build's library needs the sanitizer runtime in every consumer"
  exit 77
fi
prefix="$WORK/prefix"
expect_status 0 cmake --install "$build" --prefix "$prefix"
for f in include/fuzzyface/fuzzyface.h include/fuzzyface/version.h bin/fuzzyface \
         share/fuzzyface/rules/sfr_fake.fll share/fuzzyface/datasets/expressions.xml \
         include/fuzzyface/au.h share/fuzzyface/datasets/aus.xml share/fuzzyface/datasets/aus.rng; do
  checks=$((checks + 1)); [ -e "$prefix/$f" ] || fail "not installed: $f"
done
pc=$(find "$prefix" -name fuzzyface.pc | head -1)
config=$(find "$prefix" -name fuzzyfaceConfig.cmake | head -1)
checks=$((checks + 2)); [ -n "$pc" ] || fail "no fuzzyface.pc"; [ -n "$config" ] || fail "no fuzzyfaceConfig.cmake"

# find_package
expect_status 0 cmake -S "$SRC/tests/cli/data/consumer" -B "$WORK/consumer" -DCMAKE_PREFIX_PATH="$prefix"
expect_status 0 cmake --build "$WORK/consumer"
expect_status 0 "$WORK/consumer/consumer" && expect_stdout '^[0-9.]+ 0\.066667 head_pitch$'

# pkg-config: -lfuzzyface links the shared library libfuzzyface.so.0 (found at run time through
# LD_LIBRARY_PATH, the prefix being no system directory) ...
export PKG_CONFIG_PATH="$(dirname "$pc")"
libdir=$(pkg-config --variable=libdir fuzzyface)
checks=$((checks + 1)); [ -e "$libdir/libfuzzyface.so.0" ] || fail "not installed: libfuzzyface.so.0"
expect_status 0 cc -std=c11 "$SRC/tests/cli/data/consumer/consumer.c" -o "$WORK/consumer-pc" \
  $(pkg-config --cflags --libs fuzzyface)
expect_status 0 env LD_LIBRARY_PATH="$libdir" "$WORK/consumer-pc" && expect_stdout ' 0\.066667 head_pitch$'
checks=$((checks + 1))
env LD_LIBRARY_PATH="$libdir" ldd "$WORK/consumer-pc" | grep -q 'libfuzzyface\.so\.0 => ' || fail "consumer-pc does not load libfuzzyface.so.0"
# ... and with --static the archive libfuzzyface.a, with the private dependencies.
expect_status 0 cc -std=c11 "$SRC/tests/cli/data/consumer/consumer.c" -o "$WORK/consumer-static" \
  $(pkg-config --cflags fuzzyface) "$libdir/libfuzzyface.a" $(pkg-config --libs --static fuzzyface | sed 's/-lfuzzyface//')
expect_status 0 "$WORK/consumer-static" && expect_stdout ' 0\.066667 head_pitch$'

# The installed command runs (its data: $FUZZYFACE_DATADIR, the source tree it was built from, or
# the configured share/fuzzyface).
expect_status 0 env -u FUZZYFACE_DATADIR "$prefix/bin/fuzzyface" library list
expect_status 0 env FUZZYFACE_DATADIR="$prefix/share/fuzzyface" "$prefix/bin/fuzzyface" library aus
expect_stdout '^AU12 +Lip corner puller'
# its media commands run the installed fuzzyface-media (libexec), not the build tree's
checks=$((checks + 1)); [ -x "$prefix/libexec/fuzzyface/fuzzyface-media" ] || fail "not installed: libexec/fuzzyface/fuzzyface-media"
expect_status 0 env -u FUZZYFACE_MEDIA "$prefix/bin/fuzzyface" render --help && expect_stdout '^Usage: fuzzyface render'

# The Python package (when the build has it): installed for Debian's python3 under the prefix, it
# finds the installed library and program by their place relative to itself.
if [ -d "$build/python/fuzzyface" ]; then
  site=$(cd "$prefix" && find . -path '*/dist-packages/fuzzyface/__init__.py' | head -1)
  checks=$((checks + 1)); [ -n "$site" ] || fail "the Python package is not installed"
  pp="$prefix/$(dirname "$(dirname "$site")")"
  expect_status 0 env PYTHONPATH="$pp" /usr/bin/python3 -m fuzzyface --version && expect_stdout '^fuzzyface [0-9.]+ \(Python bindings\)$'
  expect_status 0 env PYTHONPATH="$pp" /usr/bin/python3 -m fuzzyface --info && expect_stdout "^library  $prefix/"
  expect_status 0 env PYTHONPATH="$pp" /usr/bin/python3 -c 'import fuzzyface; print(fuzzyface.similarity().to_csv(), end="")'
  cp "$WORK/out" "$WORK/py.csv"
  expect_status 0 env FUZZYFACE_PROFILE=paper "$prefix/bin/fuzzyface" similarity && checks=$((checks + 1)) && cmp -s "$WORK/out" "$WORK/py.csv" ||
    fail "the installed package's similarity table differs from the installed command's"
fi
finish
