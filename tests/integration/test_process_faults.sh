#!/usr/bin/env bash
# Process faults of a distributed lockstep run (docs/faults.md), each with its figure:
#  1. kill -9 of despin-jitter, of despin-optimiser, then of despin-twin, a replacement started by
#     hand (the twin with the run's --checkpoint file): the supervisor names the death, the run
#     completes, pulses.csv identical to the in-process run (despin-tracer: test_tracer_restart);
#  2. despin-twin frozen 5 s (SIGSTOP / SIGCONT): the run completes identical, the twin says its
#     own loop stalled and calls no peer "vanished";
#  3. the supervisor killed (kill -9): every service and the recorder stop within 10 s, the
#     recording is a complete MCAP file, no *.partial file is left.
source "$(dirname "$0")/lib.sh"
N=${DESPIN_FAULT_PULSES:-1500}
HEAVY=(--set optimiser.map_resolution=64 --set optimiser.candidates=2
       --set jitter.angle_1.sigma_urad=40 --set jitter.angle_2.sigma_urad=40)
"$BIN/despin" run "$SCENARIO" "${HEAVY[@]}" --pulses "$N" --no-plots --out "$WORK/ref" --mode inproc >/dev/null

# start_run NAME ARGS...: a distributed lockstep run in the background (SUP = its pid), once
# its services are up and the run has started.
start_run() {
  local name=$1; shift
  rm -f "$WORK/services.pid"
  "$BIN/despin" run "$SCENARIO" "${HEAVY[@]}" --pulses "$N" --no-plots --out "$WORK/$name" --mode distributed --insecure \
    --pacing lockstep --pid-file "$WORK/services.pid" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err" &
  SUP=$!
  PIDS+=("$SUP")
  for _ in $(seq 300); do [[ -s "$WORK/services.pid" ]] && break; sleep 0.1; done
  [[ -s "$WORK/services.pid" ]] || fail "$name: no pid file"
  wait_started "$WORK/$name.err" 60
  sleep 2   # a part of the run done
  kill -0 "$SUP" 2>/dev/null || { cat "$WORK/$name.err" >&2; fail "$name: the run ended before the fault"; }
}
pid_of() { awk -v s="$1" '$1 == s {print $2}' "$WORK/services.pid"; }
finish_identical() {  # finish_identical NAME: the run succeeds and matches the in-process run
  wait "$SUP" || { cat "$WORK/$1.err" >&2; fail "$1: distributed run failed"; }
  cmp "$WORK/ref/pulses.csv" "$WORK/$1/pulses.csv" || fail "$1: pulses.csv differs from the uninterrupted run"
}

# 1. kill -9 and a replacement, for each service of the open-loop cycle.
for svc in despin-jitter despin-optimiser despin-twin; do
  start_run "kill_$svc" --replace-grace 60
  pid=$(pid_of "$svc")
  kill -9 "$pid"
  sleep 4   # beyond the twin's 3 s peer timeout: the loss is reported
  args=()
  [[ $svc != despin-twin ]] || args=(--checkpoint "$WORK/kill_$svc/twin.checkpoint")
  "$BIN/$svc" "${args[@]}" >"$WORK/$svc.2.out" 2>"$WORK/$svc.2.err" &
  PIDS+=("$!")
  finish_identical "kill_$svc"
  err="$WORK/kill_$svc.err"
  grep -q "$svc (pid $pid) killed by signal 9" "$err" || { cat "$err" >&2; fail "supervisor did not name the killed $svc"; }
  if [[ $svc == despin-twin ]]; then
    grep -q "despin-twin: resuming from .*twin.checkpoint at seq [0-9]*" "$WORK/$svc.2.err" ||
      { cat "$WORK/$svc.2.err" >&2; fail "the new twin did not resume from the checkpoint"; }
    [[ ! -e "$WORK/kill_$svc/twin.checkpoint" ]] || fail "checkpoint left after a good run"
  else
    grep -q "despin-twin: $svc vanished" "$err" || { cat "$err" >&2; fail "twin did not report the vanished $svc"; }
    grep -q "despin-twin: $svc is back" "$err" || { cat "$err" >&2; fail "twin did not report the replacement $svc"; }
  fi
  k=$(sed -n "s/.*killed by signal 9 (Killed) at seq \([0-9]*\).*/\1/p" "$err" | head -1)
  [[ -n "$k" && $k -gt 0 && $k -lt $N ]] || fail "$svc not killed mid-run (seq '$k' of $N)"
  echo "kill -9 $svc at seq $k of $N, replaced by hand: pulses.csv identical"
done

# 2. the twin frozen for 5 s.
start_run frozen_twin
twin=$(pid_of despin-twin)
kill -STOP "$twin"
sleep 5
kill -CONT "$twin"
finish_identical frozen_twin
err="$WORK/frozen_twin.err"
! grep -q "vanished" "$err" || { cat "$err" >&2; fail "frozen twin: a peer was called vanished"; }
stall=$(sed -n 's/.*despin-twin: own loop stalled for \([0-9.]*\) s.*/\1/p' "$err" | head -1)
[[ -n "$stall" ]] || { cat "$err" >&2; fail "frozen twin: the twin did not say its loop stalled"; }
echo "twin frozen 5 s (stall seen: $stall s): no peer called vanished, pulses.csv identical"

# 3. the supervisor killed: its children get SIGTERM (PR_SET_PDEATHSIG) and stop cleanly.
start_run killed_supervisor
kill -9 "$SUP"
wait "$SUP" 2>/dev/null || true
t0=$(date +%s.%N)
while read -r name pid; do
  while kill -0 "$pid" 2>/dev/null; do
    sleep 0.05
    awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { exit !(b - a > 10) }' &&
      fail "killed supervisor: $name (pid $pid) still running 10 s later"
  done
done <"$WORK/services.pid"
gone=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
[[ -z "$(find "$WORK/killed_supervisor" -name '*.partial')" ]] || fail "killed supervisor: *.partial left behind"
[[ ! -e "$WORK/killed_supervisor/pulses.csv" ]] || fail "killed supervisor: a pulses.csv without its run"
"$BIN/despin" report "$WORK/killed_supervisor/run.mcap" --out "$WORK/killed_report" \
  >"$WORK/killed_report.out" 2>&1 || { cat "$WORK/killed_report.out" >&2; fail "killed supervisor: recording not readable"; }
echo "supervisor killed -9: every service and the recorder gone $gone s later, recording readable, nothing half-written"
echo PASS
