#!/usr/bin/env bash
# kill -STOP for 5 s of every service in turn and of the supervisor, and the recorder killed
# (kill -9) mid-run, in one distributed lockstep run (docs/faults.md): the run recovers from
# each, pulses.csv is byte-identical to the in-process run, and what happened is named:
#  - despin-jitter, -optimiser, -tracer frozen: the supervisor says the service went silent and
#    was heard again, the twin names it vanished and back (the lockstep run pauses meanwhile);
#  - despin-twin frozen: the twin says its own loop stalled and calls no peer vanished;
#  - the supervisor frozen (5 s, and until the run went more than the writers' 1024-sample
#    history past it): it says its loop stalled, and takes the samples its readers lost from the
#    recording ("N pulse-cycle samples the supervisor missed ... taken from the recording");
#  - the recorder killed: the supervisor names it, pauses the run, starts a new recorder on
#    run.2.mcap and recovers the cut run.mcap in place at the end; `despin report run.mcap
#    run.2.mcap` rebuilds the same pulses.csv (every sample once: the overlap counted once).
source "$(dirname "$0")/lib.sh"
N=${DESPIN_FREEZE_PULSES:-3000}
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses "$N" --no-plots --out "$WORK/ref" --mode inproc >/dev/null

"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses "$N" --no-plots --out "$WORK/run" --mode distributed --insecure \
  --pacing lockstep --pid-file "$WORK/services.pid" >"$WORK/run.out" 2>"$WORK/run.err" &
SUP=$!
PIDS+=("$SUP")
for _ in $(seq 300); do [[ -s "$WORK/services.pid" ]] && break; sleep 0.1; done
[[ -s "$WORK/services.pid" ]] || fail "no pid file"
wait_started "$WORK/run.err" 60
pid_of() { awk -v s="$1" '$1 == s {print $2}' "$WORK/services.pid"; }
# The twin's last applied seq, from its checkpoint (docs/faults.md; written before each state).
twin_seq() { awk '$1 == "seq" {print $2}' "$WORK/run/twin.checkpoint" 2>/dev/null || echo 0; }
# Waits until the run has gone 100 pulses further (so the faults happen at seqs, not times).
progress() {
  local from t0; from=$(twin_seq); t0=$SECONDS
  while [[ $(twin_seq) -lt $((from + 100)) ]]; do
    sleep 0.1
    [[ $((SECONDS - t0)) -lt 60 ]] || { cat "$WORK/run.err" >&2; fail "no progress from seq $from in 60 s"; }
  done
}
alive() { kill -0 "$SUP" 2>/dev/null || { cat "$WORK/run.err" >&2; fail "the run ended before $1 was frozen (raise DESPIN_FREEZE_PULSES)"; }; }

progress
for svc in despin-jitter despin-optimiser despin-tracer despin-twin; do
  alive "$svc"
  pid=$(pid_of "$svc")
  kill -STOP "$pid"
  sleep 5
  kill -CONT "$pid"
  echo "$svc (pid $pid) frozen 5 s at seq $(twin_seq)"
  progress
done
alive despin-recorder
rec=$(pgrep -P "$SUP" -x despin-recorder)
kill -9 "$rec"
echo "despin-recorder (pid $rec) killed at seq $(twin_seq)"
progress
alive despin
k0=$(twin_seq)
kill -STOP "$SUP"
t0=$SECONDS
sleep 5
# Long enough that the writers' history (1024 per topic) no longer holds what it missed.
while [[ $(twin_seq) -lt $((k0 + 1100)) && $(twin_seq) -lt $((N - 1)) && $((SECONDS - t0)) -lt 30 ]]; do sleep 0.2; done
k1=$(twin_seq)
kill -CONT "$SUP"
echo "supervisor frozen $((SECONDS - t0)) s from seq $k0 to $k1"

wait "$SUP" || { cat "$WORK/run.err" >&2; fail "the run did not recover"; }
err="$WORK/run.err"
cmp "$WORK/ref/pulses.csv" "$WORK/run/pulses.csv" || fail "pulses.csv differs from the uninterrupted run"
for svc in despin-jitter despin-optimiser despin-tracer despin-twin; do
  grep -q "despin run: $svc silent (no heartbeat for 3 s)" "$err" || { cat "$err" >&2; fail "the supervisor did not name the silent $svc"; }
  grep -q "despin run: $svc heard again after" "$err" || { cat "$err" >&2; fail "the supervisor did not say $svc is heard again"; }
done
for svc in despin-jitter despin-optimiser despin-tracer; do
  grep -q "despin-twin: $svc vanished" "$err" || { cat "$err" >&2; fail "the twin did not name the frozen $svc"; }
  grep -q "despin-twin: $svc is back" "$err" || { cat "$err" >&2; fail "the twin did not say $svc is back"; }
done
# Exactly the three frozen peers were called vanished, once each: not after the twin's own stall.
[[ $(grep -c "vanished" "$err") -eq 3 ]] || { cat "$err" >&2; fail "a peer was called vanished that was not frozen"; }
grep -q "despin-twin: own loop stalled for" "$err" || { cat "$err" >&2; fail "the frozen twin did not say its loop stalled"; }
grep -q "despin run: own loop stalled for" "$err" || { cat "$err" >&2; fail "the frozen supervisor did not say its loop stalled"; }
took=$(sed -n 's/^despin run: \([0-9]*\) pulse-cycle samples the supervisor missed.*taken from the recording.*/\1/p' "$err")
if [[ $k1 -ge $((k0 + 1100)) ]]; then
  [[ -n "$took" && $took -gt 0 ]] || { cat "$err" >&2; fail "the supervisor did not take what it missed from the recording"; }
fi
grep -q "despin run: despin-recorder (pid $rec) killed by signal 9 (Killed) during the run at seq [0-9]*; recording goes on in .*run.2.mcap" "$err" ||
  { cat "$err" >&2; fail "the supervisor did not name the killed recorder and its new file"; }
grep -q "despin run: .*/run.mcap (cut when its recorder died) recovered in place" "$err" || { cat "$err" >&2; fail "run.mcap not recovered"; }
[[ -z "$(find "$WORK/run" -name '*.recovering' -o -name '*.partial')" ]] || fail "a half-written file left"
"$BIN/despin" report "$WORK/run/run.mcap" "$WORK/run/run.2.mcap" --out "$WORK/report" >"$WORK/report.out" 2>"$WORK/report.err" ||
  { cat "$WORK/report.err" >&2; fail "despin report of the two files failed"; }
cmp "$WORK/run/pulses.csv" "$WORK/report/pulses.csv" || fail "the two recorded files do not rebuild pulses.csv"
cat "$WORK/report.err"
grep -E "own loop stalled|silent|heard again|vanished|is back|taken from the recording|despin-recorder|recovered" "$err"
echo "every service and the supervisor frozen 5 s in turn, the recorder killed and replaced: $N pulses identical;" \
     "${took:-0} samples the supervisor missed taken from the recording"
