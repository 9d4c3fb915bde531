#!/usr/bin/env bash
# Set everything up and run the main job on the bundled inputs.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build" >/dev/null
ff="$here/build/tools/fuzzyface"
export FUZZYFACE_DATADIR="$here"

echo "== fuzzyface fap info datasets/examples/smile.fap"
"$ff" fap info "$here/datasets/examples/smile.fap"
