#!/usr/bin/env bash
# Failures say what failed and exit non-zero: a service with a bad scenario, a service whose
# peer never comes, the supervisor with a missing service binary, a service dying mid-run
# (the others are stopped), and Ctrl-C (everything stopped, status 130).
source "$(dirname "$0")/lib.sh"

expect_fail() {  # expect_fail NAME PATTERN -- command...
  local name=$1 pattern=$2; shift 3
  set +e; "$@" >"$WORK/$name.out" 2>"$WORK/$name.err"; local rc=$?; set -e
  [[ $rc -ne 0 ]] || fail "$name: exit status 0"
  grep -q -- "$pattern" "$WORK/$name.err" || { cat "$WORK/$name.err" >&2; fail "$name: no '$pattern' in stderr"; }
  echo "$name: status $rc: $(head -1 "$WORK/$name.err")"
}

# 1. bad scenarios: a value out of range, a syntax error (file and line).
expect_fail bad_value "laser.rep_rate_hz" -- "$BIN/despin-tracer" --scenario "$SCENARIO" --set laser.rep_rate_hz=-5
printf 'name: "broken"\nlaser { wavelength_nm: }\n' >"$WORK/broken.pbtxt"
expect_fail bad_syntax "broken.pbtxt:2" -- "$BIN/despin-jitter" --scenario "$WORK/broken.pbtxt"

# 2. a missing peer: a twin alone says which topic has no partner.
expect_fail missing_peer "missing peer: TwinState readers" -- \
  "$BIN/despin-twin" --scenario "$SCENARIO" --observers none --discovery-timeout 2

# 3. the supervisor with a missing service binary names it and starts nothing.
mkdir "$WORK/partial"
for s in despin-twin despin-jitter despin-optimiser; do ln -s "$BIN/$s" "$WORK/partial/$s"; done
expect_fail missing_binary "despin-tracer not found" -- \
  "$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses 10 --no-plots --out "$WORK/mb" --mode distributed --insecure \
  --service-dir "$WORK/partial"

# 4. a child dying mid-run: the error names it, the other services are stopped and reaped.
HEAVY=(--set optimiser.map_resolution=64 --set optimiser.candidates=2)
run_and_kill() {  # run_and_kill NAME SIGNAL-TARGET SIGNAL
  rm -f "$WORK/services.pid"
  "$BIN/despin" run "$SCENARIO" "${HEAVY[@]}" --pulses 100000 --no-plots --out "$WORK/$1" --mode distributed --insecure \
    --pid-file "$WORK/services.pid" >"$WORK/$1.out" 2>"$WORK/$1.err" &
  local sup=$!
  PIDS+=("$sup")
  for _ in $(seq 300); do [[ -s "$WORK/services.pid" ]] && break; sleep 0.1; done
  wait_started "$WORK/$1.err" 60
  sleep 1
  kill -0 "$sup" 2>/dev/null || { cat "$WORK/$1.err" >&2; fail "$1: run ended early"; }
  if [[ $2 == supervisor ]]; then kill "-$3" "$sup"
  else kill "-$3" "$(awk -v s="$2" '$1 == s {print $2}' "$WORK/services.pid")"; fi
  set +e; wait_pid "$sup" 20; wait "$sup"; RC=$?; set -e
  while read -r name pid; do
    ! kill -0 "$pid" 2>/dev/null || fail "$1: $name (pid $pid) still running after the supervisor exited"
  done <"$WORK/services.pid"
}
run_and_kill dying despin-jitter 9
[[ $RC -ne 0 ]] || fail "dying child: exit status 0"
grep -q "despin-jitter (pid [0-9]*) killed by signal 9 .*the other services were stopped" "$WORK/dying.err" \
  || { cat "$WORK/dying.err" >&2; fail "dying child: error does not name despin-jitter"; }
echo "dying child: status $RC: $(grep despin-jitter "$WORK/dying.err" | head -1)"
# ... and the pulses that ran are written, marked incomplete (summary "complete": false).
[[ -s "$WORK/dying/pulses.csv" && -s "$WORK/dying/summary.json" ]] || fail "dying child: no outputs of what ran"
rows=$(($(wc -l <"$WORK/dying/pulses.csv") - 1))
[[ $rows -gt 0 ]] || fail "dying child: pulses.csv holds no pulse"
[[ $(json "$WORK/dying/summary.json" "j['complete']") == False ]] || fail "dying child: summary not marked incomplete"
json "$WORK/dying/summary.json" "j['failure']" | grep -q "despin-jitter (pid [0-9]*) killed by signal 9" ||
  fail "dying child: summary failure does not name despin-jitter"
grep -q "the $rows pulses that ran are in $WORK/dying/pulses.csv and summary.json (\"complete\": false)" "$WORK/dying.err" ||
  { cat "$WORK/dying.err" >&2; fail "dying child: the error does not point at the outputs"; }
echo "dying child: $rows pulses that ran written, summary marked incomplete"

# 5. Ctrl-C (SIGINT to the supervisor): services stopped and reaped, status 130.
run_and_kill interrupted supervisor INT
[[ $RC -eq 130 ]] || { cat "$WORK/interrupted.err" >&2; fail "Ctrl-C: exit status $RC, expected 130"; }
grep -q "interrupted at seq" "$WORK/interrupted.err" || fail "Ctrl-C: no message"
echo "Ctrl-C: status 130: $(grep interrupted "$WORK/interrupted.err" | head -1)"
