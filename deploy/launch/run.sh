#!/usr/bin/env bash
# Starts the processes of despin-distributed.launch by hand (one per line), e.g. for a
# hardware-in-the-loop rig where one of them is replaced by real equipment:
#   deploy/launch/run.sh BIN_DIR [--skip NAME]...
# Stops them all on Ctrl-C. A front door must announce the scenario and send START.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bin="${1:?usage: run.sh BIN_DIR [--skip NAME]...}"; shift
skip=()
while [[ $# -gt 0 ]]; do [[ $1 == --skip ]] && skip+=("$2") && shift 2 || { echo "unknown $1" >&2; exit 2; }; done
DOMAIN="${DESPIN_DOMAIN_ID:-0}"
PROFILE="${FASTRTPS_DEFAULT_PROFILES_FILE:-$here/../dds/fastdds-loopback.xml}"
TARGET="${DESPIN_TARGET_ID:-dmsp-5d2-f11}"
pids=()
trap 'for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done; wait' EXIT INT TERM
while read -r name cmd rest; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  [[ " ${skip[*]} " == *" $name "* ]] && continue
  args="${rest//\$DOMAIN/$DOMAIN}"; args="${args//\$PROFILE/$PROFILE}"; args="${args//\$TARGET/$TARGET}"
  # shellcheck disable=SC2086
  "$bin/$cmd" $args &
  pids+=("$!")
  echo "started $name (pid $!)"
done <"$here/despin-distributed.launch"
wait
