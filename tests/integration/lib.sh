# Shared helpers of the integration tests (sourced). Usage: lib.sh is sourced by a test run as
#   test_x.sh BIN_DIR SOURCE_DIR
# ctest sets DESPIN_DOMAIN_ID (unique per test) and FASTRTPS_DEFAULT_PROFILES_FILE (loopback).
set -euo pipefail
BIN="$1"
SRC="$2"
: "${DESPIN_DOMAIN_ID:?ctest sets a unique DESPIN_DOMAIN_ID}"
: "${FASTRTPS_DEFAULT_PROFILES_FILE:?ctest sets the loopback profile}"
case "$FASTRTPS_DEFAULT_PROFILES_FILE" in
  */deploy/dds/fastdds-loopback.xml) ;;
  *) echo "refusing a non-loopback profile: $FASTRTPS_DEFAULT_PROFILES_FILE" >&2; exit 1 ;;
esac
SCENARIO="$SRC/deploy/scenarios/dmsp-5d2-f11.pbtxt"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/despin-it.XXXXXX")"
PIDS=()   # every process a test starts; killed on exit, whatever happened

cleanup() {
  local rc=$?
  for pid in "${PIDS[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
  if [[ -f "$WORK/services.pid" ]]; then
    while read -r _ pid; do kill -9 "$pid" 2>/dev/null || true; done <"$WORK/services.pid"
  fi
  if [[ $rc -eq 0 ]]; then rm -rf "$WORK"; else echo "work folder kept: $WORK" >&2; fi
  exit $rc
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# Light settings: every stage runs (jitter 40 µrad exercises the disturbance path).
LIGHT=(--set optimiser.map_resolution=32 --set laser.rays_per_pulse=2000 --set optimiser.candidates=2
       --set jitter.angle_1.sigma_urad=40 --set jitter.angle_2.sigma_urad=40)

json() {  # json FILE PYTHON-EXPR-ON-j
  python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"
}

# Waits until pid ends; fails after $2 seconds.
wait_pid() {
  local pid=$1 t=$2 i=0
  while kill -0 "$pid" 2>/dev/null; do
    sleep 0.1; i=$((i + 1))
    [[ $i -lt $((t * 10)) ]] || fail "process $pid still running after $t s"
  done
}

# The summary figures of two runs agree except for the mode and its own block.
same_summary() {
  python3 - "$1" "$2" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for j in (a, b):  # the scenario hash covers run.mode and run.pacing, which differ on purpose
    for k in ("mode", "distributed", "scenario_hash"): j.pop(k, None)
diff = [k for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)]
if diff:
    print("summary keys differ:", diff); sys.exit(1)
PY
}

# Starts despin-console on a free port with the given flags, output to $WORK/NAME.json and
# NAME.err: sets CONSOLE (its pid, also in PIDS) and CONSOLE_PORT (its HTTP and WebSocket port).
start_console() {
  local name=$1; shift
  "$BIN/despin-console" --port 0 "$@" >"$WORK/$name.json" 2>"$WORK/$name.err" &
  CONSOLE=$!
  PIDS+=("$CONSOLE")
  for _ in $(seq 100); do grep -q "operator page" "$WORK/$name.err" && break; sleep 0.1; done
  CONSOLE_PORT="$(sed -n 's|.*ws://127.0.0.1:\([0-9]*\)/.*|\1|p' "$WORK/$name.err")"
  [[ -n "$CONSOLE_PORT" ]] || { cat "$WORK/$name.err" >&2; fail "despin-console $* did not start"; }
}

# The console page tests' common start (test_console_page.sh, test_console_alarms.sh): the page
# check tests/console/$1 (its arguments after the pulse count) goes live, a distributed lockstep
# run of $2 pulses into $WORK/run starts attached to the console, and when the page has drawn
# pulses (it touches $WORK/freeze-now) despin-tracer is frozen with SIGSTOP. Sets PAGE, RUN and
# TRACER (the frozen tracer's pid); the page's stdout and stderr are $WORK/page.json, page.err.
start_page_run_and_freeze_tracer() {
  local check=$1 pulses=$2; shift 2
  $DESPIN_CONSOLE_NODE "$SRC/tests/console/$check" "$@" >"$WORK/page.json" 2>"$WORK/page.err" &
  PAGE=$!
  PIDS+=("$PAGE")
  for _ in $(seq 300); do grep -q "page live" "$WORK/page.err" && break; kill -0 $PAGE 2>/dev/null || break; sleep 0.1; done
  grep -q "page live" "$WORK/page.err" || { cat "$WORK/page.json" "$WORK/page.err" >&2; fail "the page did not go live"; }
  "$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses "$pulses" --no-plots --out "$WORK/run" --mode distributed \
    --insecure --pacing lockstep --console-attached --pid-file "$WORK/services.pid" >/dev/null 2>"$WORK/run.err" &
  RUN=$!
  PIDS+=("$RUN")
  for _ in $(seq 600); do [[ -e "$WORK/freeze-now" ]] && break; kill -0 $PAGE 2>/dev/null || break; sleep 0.1; done
  [[ -e "$WORK/freeze-now" ]] || { cat "$WORK/page.json" "$WORK/page.err" >&2; fail "the page drew no pulses"; }
  TRACER="$(awk '$1 == "despin-tracer" {print $2}' "$WORK/services.pid")"
  [[ -n "$TRACER" ]] || fail "no despin-tracer in the pid file"
  kill -STOP "$TRACER"
}

# Waits until the supervisor writing stderr to $1 reports the run started; fails after $2 s.
wait_started() {
  local i=0
  until grep -q "run started" "$1" 2>/dev/null; do
    sleep 0.1; i=$((i + 1))
    [[ $i -lt $(($2 * 10)) ]] || { cat "$1" >&2; fail "the run did not start within $2 s"; }
  done
}
