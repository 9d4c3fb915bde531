#!/usr/bin/env bash
# The shared library exports exactly what the public headers declare: every dynamic symbol it
# defines is declared FFACE_API in a header under include/fuzzyface/, and every FFACE_API
# declaration of the core's headers (not the consumers' anim/ and render/) is exported; and it is
# never unloaded (-z nodelete).
# Usage: exports.sh LIBFUZZYFACE.so INCLUDE_DIR
set -euo pipefail
lib=${1:?library}; inc=${2:?include dir}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

# Names declared with FFACE_API: the identifier before '(' (functions) or before '[' / ';' (objects).
declared() {
  grep -h -E '^[[:space:]]*FFACE_API ' "$@" | perl -ne 's{/\*.*?\*/}{}g;
    if (/([A-Za-z_]\w*)\s*\(/) { print "$1\n" } elsif (/([A-Za-z_]\w*)\s*(\[[^]]*\])?\s*;/) { print "$1\n" }' |
    sort -u
}
declared $(find "$inc" -name '*.h') > "$work/public"
declared "$inc"/*.h > "$work/core"
# Dynamic symbols the library defines (functions and objects), without the linker's own.
nm -D --defined-only "$lib" | awk '$2 ~ /^[TDRBV]$/ { print $3 }' | sed 's/@.*//' |
  grep -v -E '^(_init|_fini|_edata|_end|__bss_start)$' | sort -u > "$work/exported"

status=0
extra=$(comm -23 "$work/exported" "$work/public")
if [ -n "$extra" ]; then
  echo "exported but declared by no public header (FFACE_API):"; echo "$extra" | sed 's/^/  /'; status=1
fi
missing=$(comm -13 "$work/exported" "$work/core")
if [ -n "$missing" ]; then
  echo "declared FFACE_API in a core header but not exported:"; echo "$missing" | sed 's/^/  /'; status=1
fi
n=$(wc -l < "$work/exported")
[ "$n" -gt 100 ] || { echo "only $n exported symbols: is $lib the core library?"; status=1; }
# marked never to be unloaded (libfuzzyface/CMakeLists.txt says why)
readelf -d "$lib" | grep -q -E 'FLAGS_1.*NODELETE' || { echo "$lib is not linked with -z nodelete"; status=1; }
[ $status -eq 0 ] && echo "ok: $n exported symbols, each declared by a public header"
exit $status
