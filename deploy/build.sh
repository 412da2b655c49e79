#!/usr/bin/env bash
# Configures and builds despin into build/ (Release, ccache when present).
# Usage: deploy/build.sh [cmake --build args...], e.g. deploy/build.sh --target despin
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DESPIN_BUILD_DIR:-$here/build}"
jobs="${DESPIN_JOBS:-$(nproc)}"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release ${DESPIN_CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j "$jobs" "$@"
