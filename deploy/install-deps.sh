#!/usr/bin/env bash
# Installs every Debian 12 package despin needs to build, test and run.
# Idempotent and fast when everything is present: apt-get update runs only when a package
# is missing. Needs root (or sudo) only when something has to be installed.
set -euo pipefail

PACKAGES=(
  build-essential cmake ccache pkg-config git
  libeigen3-dev                      # linear algebra, quaternions
  libprotobuf-dev protobuf-compiler  # scenario files (protobuf text format)
  libembree-dev libtbb-dev           # ray tracing, parallel loops
  libassimp-dev                      # mesh import (OBJ/MTL, STL, PLY, glTF 2.0)
  libmuparser-dev                    # merit expressions
  libopencv-imgproc-dev libopencv-imgcodecs-dev  # map filters, PNG pictures and plots
  nlohmann-json3-dev libcli11-dev    # JSON output, command-line parsing
  libfastrtps-dev libfastcdr-dev fastddsgen      # onboard services (Fast DDS)
  cyclonedds-dev cyclonedds-tools    # ground segment (Cyclone DDS, idlc)
  libzstd-dev zlib1g-dev             # MCAP chunk compression and CRC-32
  libgtest-dev libgmock-dev libbenchmark-dev     # tests and benchmarks
  clang libclang-rt-14-dev           # fuzz targets: libFuzzer, ASan, UBSan (fuzz/)
  iproute2 procps                    # ip netns for multi-host tests, pkill/ps
  python3                            # integration test scripts read summary.json
  openssl libssl-dev                 # DDS Security: make-pki.sh, identity checks at start
  libboost-dev                       # despin-console: Boost.Beast (HTTP + WebSocket framing, header-only)
  chromium                           # the console page's test: headless browser for puppeteer-core
)

# Node.js runs the independent MCAP reader test (tests/mcap-reader); Debian's packages only
# when the machine has no node of its own.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  PACKAGES+=(nodejs npm)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# npm packages of the independent MCAP reader (@mcap/core, @foxglove/omgidl-serialization),
# pinned by tests/mcap-reader/package-lock.json; only when they are not there yet.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ ! -d "$here/tests/mcap-reader/node_modules/@mcap/core" ]; then
  if ! npm ci --prefix "$here/tests/mcap-reader" --no-audit --no-fund --loglevel=error; then
    echo "install-deps: WARNING: npm ci failed; the independent MCAP reader test will be skipped" >&2
  fi
fi

# npm packages of the console's end-to-end tests (@foxglove/ws-protocol, @mcap/core, ws,
# puppeteer-core, ajv: the JSON Schema validator of the derived Foxglove channels), pinned by
# tests/console/package-lock.json; only when they are not there yet.
if [ ! -d "$here/tests/console/node_modules/@foxglove/ws-protocol" ] || [ ! -d "$here/tests/console/node_modules/ajv" ]; then
  if ! npm ci --prefix "$here/tests/console" --no-audit --no-fund --loglevel=error; then
    echo "install-deps: WARNING: npm ci in tests/console failed; the console's Node tests are not registered" >&2
  fi
fi
# The operator page's npm packages (uPlot, the omgidl and ws-protocol libraries; esbuild bundles
# the latter into services/console/page/vendor/despin-deps.js, served by despin-console).
page="$here/services/console/page"
if [ ! -s "$page/vendor/despin-deps.js" ] || [ ! -d "$page/node_modules/uplot" ]; then
  if ! { npm ci --prefix "$page" --no-audit --no-fund --loglevel=error && npm run --prefix "$page" build >/dev/null; }; then
    echo "install-deps: WARNING: the console page's npm packages failed to install; its page will not load" >&2
  fi
fi
