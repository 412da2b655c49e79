#!/usr/bin/env bash
# CI step: builds the fuzz targets in build-fuzz/ (ASan + UBSan) and runs each for a few
# seconds on its seed corpus (DESPIN_FUZZ_CI_SECONDS, default 8). Fails on any crash, hang,
# out-of-memory or leak; the input is left in build-fuzz/artifacts/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/fuzz/build.sh" >/dev/null
DESPIN_FUZZ_NO_BUILD=1 exec "$here/bench/fuzz" "${DESPIN_FUZZ_CI_SECONDS:-8}"
