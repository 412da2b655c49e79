# Shared helpers of the ground-segment tests (sourced): test_x.sh BIN_DIR SOURCE_DIR.
# ctest sets DESPIN_DOMAIN_ID (unique per test), CYCLONEDDS_URI and
# FASTRTPS_DEFAULT_PROFILES_FILE (loopback profiles only), DESPIN_NODE_CHECK (may be empty).
set -euo pipefail
BIN="$1"
SRC="$2"
: "${DESPIN_DOMAIN_ID:?ctest sets a unique DESPIN_DOMAIN_ID}"
case "${CYCLONEDDS_URI:-}" in
  file://*/deploy/dds/cyclonedds-loopback.xml) ;;
  *) echo "refusing a non-loopback Cyclone profile: ${CYCLONEDDS_URI:-unset}" >&2; exit 1 ;;
esac
case "${FASTRTPS_DEFAULT_PROFILES_FILE:-}" in
  */deploy/dds/fastdds-loopback.xml) ;;
  *) echo "refusing a non-loopback Fast DDS profile: ${FASTRTPS_DEFAULT_PROFILES_FILE:-unset}" >&2; exit 1 ;;
esac
WORK="$(mktemp -d "${TMPDIR:-/tmp}/despin-mcap-it.XXXXXX")"
PIDS=()

cleanup() {
  local rc=$?
  for pid in "${PIDS[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
  if [[ $rc -eq 0 ]]; then rm -rf "$WORK"; else echo "work folder kept: $WORK" >&2; fi
  exit $rc
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

json() {  # json FILE PYTHON-EXPR-ON-j
  python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"
}

# node_check FILE ARGS...: the independent reader (skipped with a note when node is absent).
node_check() {
  if [[ -z "${DESPIN_NODE_CHECK:-}" ]]; then
    echo "note: node or tests/mcap-reader/node_modules missing: independent reader skipped" >&2
    return 0
  fi
  $DESPIN_NODE_CHECK "$@" || fail "independent reader rejected $1"
}

# start_recorder OUT.mcap ARGS...: starts despin-recorder, sets REC_PID.
start_recorder() {
  local out=$1; shift
  "$BIN/despin-recorder" -o "$out" "$@" >"$out.json" 2>"$out.err" &
  REC_PID=$!
  PIDS+=("$REC_PID")
}

stop_recorder() {
  kill -INT "$REC_PID"
  wait "$REC_PID" || fail "recorder exited with $?: $(cat "$1.err")"
}
