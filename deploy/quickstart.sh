#!/usr/bin/env bash
# Installs the dependencies, builds despin and runs the main job: the DMSP 5D-2 F11 de-spin
# (paper §5) for one revolution, printing the laser budget and the mission summary.
# Outputs land in out/quickstart/ (summary.json, pulses.csv, plots).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/deploy/install-deps.sh"
DESPIN_CMAKE_ARGS="${DESPIN_CMAKE_ARGS:-}" "$here/deploy/build.sh" --target despin
bin="${DESPIN_BUILD_DIR:-$here/build}/services/despin/despin"
scenario="$here/deploy/scenarios/dmsp-5d2-f11.pbtxt"
out="${DESPIN_OUT:-$here/out/quickstart}"

echo "== laser budget (paper §3) =="
"$bin" laser-budget
echo
echo "== DMSP 5D-2 F11 de-spin, one revolution, in-process =="
"$bin" run "$scenario" --mode inproc --revolutions 1 --out "$out" "$@"
echo
echo "outputs: $out/summary.json $out/pulses.csv $out/omega.png $out/delta_L.png"
