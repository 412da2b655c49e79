#!/usr/bin/env bash
# Configures and builds despin into build/ (Release, ccache when present).
# Usage: deploy/build.sh [cmake --build args...], e.g. deploy/build.sh --target despin
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DESPIN_BUILD_DIR:-$here/build}"
jobs="${DESPIN_JOBS:-$(nproc)}"
# ccache: paths relative to the checkout, so another clone of the same sources hits the cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release ${DESPIN_CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j "$jobs" "$@"
