#!/usr/bin/env bash
# Installs the dependencies, builds everything and runs every test with ctest.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/deploy/install-deps.sh"
"$here/deploy/build.sh"
# Every DDS participant started by a test binds to loopback only (deploy/dds/).
export FASTRTPS_DEFAULT_PROFILES_FILE="$here/deploy/dds/fastdds-loopback.xml"
export CYCLONEDDS_URI="file://$here/deploy/dds/cyclonedds-loopback.xml"
ctest --test-dir "${DESPIN_BUILD_DIR:-$here/build}" --output-on-failure -j 2 "$@"
