#!/usr/bin/env bash
# Installs the dependencies, builds despin and its four services and runs the main job: the
# DMSP 5D-2 F11 de-spin (paper §5) for one revolution as five processes over Fast DDS
# (despin run --mode distributed: twin, jitter, optimiser and tracer services plus the
# supervisor, loopback only, DDS Security on with the PKI made by make-pki.sh; despin-recorder writes the MCAP recording, despin-console shows it
# live at http://127.0.0.1:8765/ or $DESPIN_CONSOLE_PORT), printing the laser budget and the
# mission summary.
# Outputs land in out/quickstart/ (summary.json, pulses.csv, plots, run.mcap).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/deploy/install-deps.sh"
DESPIN_CMAKE_ARGS="${DESPIN_CMAKE_ARGS:-}" "$here/deploy/build.sh" \
  --target despin despin-twin despin-jitter despin-optimiser despin-tracer despin-recorder despin-console
bin="${DESPIN_BUILD_DIR:-$here/build}/bin"
# Secure by default (docs/security.md): the run's CA, identities, governance and permissions,
# made once beside the build (build/etc/despin/pki, or $DESPIN_PKI_DIR; kept on later runs).
"$here/deploy/security/make-pki.sh" --despin "$bin/despin" | tail -n 1
scenario="$here/deploy/scenarios/dmsp-5d2-f11.pbtxt"
out="${DESPIN_OUT:-$here/out/quickstart}"
# Every process loads the loopback-only profile (docs/architecture.md).
export FASTRTPS_DEFAULT_PROFILES_FILE="${FASTRTPS_DEFAULT_PROFILES_FILE:-$here/deploy/dds/fastdds-loopback.xml}"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$here/deploy/dds/cyclonedds-loopback.xml}"

echo "== laser budget (paper §3) =="
"$bin/despin" laser-budget
echo
echo "== DMSP 5D-2 F11 de-spin, one revolution, distributed (5 processes over DDS, lockstep) =="
# The operator console (docs/console.md) follows the run live in a browser while it lasts.
console_port="${DESPIN_CONSOLE_PORT:-8765}"
echo "operator console: http://127.0.0.1:$console_port/ (Foxglove WebSocket ws://127.0.0.1:$console_port/;"
echo "  commands with the token in $out/console.token, made 0600 when the run starts)"
"$bin/despin" run "$scenario" --mode distributed --pacing lockstep --revolutions 1 --out "$out" \
  --console --console-port "$console_port" "$@"
echo
echo "outputs: $out/summary.json $out/pulses.csv $out/omega.png $out/delta_L.png $out/run.mcap"
