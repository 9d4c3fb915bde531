#!/usr/bin/env bash
# Install the Debian packages fuzzyface needs (only the missing ones), then configure and build.
# Usage: scripts/setup.sh [BUILD_DIR [extra cmake args...]]
# Environment: FFACE_BUILD_TYPE (default RelWithDebInfo); FFACE_TARGET builds that target only.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
shift || true

packages=(
  build-essential cmake pkg-config git     # toolchain
  clang libclang-rt-14-dev                 # libFuzzer harnesses, sanitizers (clang builds of scripts/test.sh)
  llvm                                     # llvm-symbolizer on PATH: file and line in clang's sanitizer reports
  libomp-dev                               # OpenMP for the clang builds (GCC has its libgomp)
  libgsl-dev                               # interpolation, RNG, statistics, integration
  libxml2-dev libxml2-utils                # XML with RelaxNG/DTD validation
  libcmocka-dev                            # unit tests
  libjansson-dev                           # JSON
  libsndfile1-dev                          # wav
  libespeak-ng-dev espeak-ng-data          # speech synthesis with word and phoneme events (animate)
  libcairo2-dev                            # face drawing (render)
  ffmpeg                                   # video encoding and ffprobe (render, external programs)
  gnuplot-nox                              # plots (external program)
  fuzzylite                                # independent oracle for the rule engine (not linked)
  valgrind                                 # leak checks of the CLI examples
  gcovr                                    # coverage reports (FFACE_COVERAGE, scripts/coverage.sh)
  time                                     # /usr/bin/time -v: peak memory in docs/library.md
  groff-base                               # groff -ww: the man pages checked (tests/cli/man.sh)
  chromium chromium-driver python3-selenium  # browser tests of studies and the face player (tests/web/)
  python3-pil python3-scipy                # screenshot checks; independent beta/t quantiles there
  python3-cffi python3-numpy               # the Python bindings (python/: cffi ABI mode, numpy arrays)
  python3-pytest                           # their tests
  python3-pandas                           # optional for users (to_frame()), installed so that the tests cover it
  python3-matplotlib jupyter-nbconvert python3-ipykernel   # the notebooks, executed headless
)
# node and npm install jsPsych (web/package-lock.json); Debian's unless a node with npm is there already
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# jsPsych for `fuzzyface study`, at the locked versions, offline once installed
if [ ! -f "$here/web/node_modules/.package-lock.json" ] || [ "$here/web/package-lock.json" -nt "$here/web/node_modules/.package-lock.json" ]; then
  (cd "$here/web" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE="${FFACE_BUILD_TYPE:-RelWithDebInfo}" "$@" >/dev/null
cmake --build "$build" -j "$(nproc)" ${FFACE_TARGET:+--target "$FFACE_TARGET"}
