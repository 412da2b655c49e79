#!/usr/bin/env bash
# Restarts in a closed-loop lockstep run (docs/faults.md): the plant holds the truth, the sensor
# generator and the delivery queue, the twin the estimator (k̂, covariance, measurement
# history). In one run of dmsp-closed-loop (2000 pulses): kill -9 of despin-plant, a replacement started by
# hand with the run's --journal; despin-plant frozen 5 s (SIGSTOP / SIGCONT); kill -9 of
# despin-twin, a replacement with the run's --checkpoint. Each replacement resumes from its
# journal (says where), the supervisor names every death (pid, signal, seq) and silence, and pulses.csv (the
# truth) and resync.csv (the estimate against the truth) are byte-identical to the in-process
# closed loop. The journals are removed after the good run.
source "$(dirname "$0")/lib.sh"
SCN="$SRC/deploy/scenarios/dmsp-closed-loop.pbtxt"
N=${DESPIN_RESTART_PULSES:-2000}
"$BIN/despin" run "$SCN" --pulses "$N" --no-plots --out "$WORK/ref" --mode inproc >/dev/null 2>"$WORK/ref.err" ||
  { cat "$WORK/ref.err" >&2; fail "in-process closed loop failed"; }

OUT="$WORK/run"
"$BIN/despin" run "$SCN" --pulses "$N" --no-plots --out "$OUT" --mode distributed --insecure --pacing lockstep \
  --replace-grace 60 --pid-file "$WORK/services.pid" >"$WORK/run.out" 2>"$WORK/run.err" &
SUP=$!
PIDS+=("$SUP")
wait_started "$WORK/run.err" 60
pid_of() { awk -v s="$1" '$1 == s {print $2}' "$WORK/services.pid"; }
alive() { kill -0 "$SUP" 2>/dev/null || { cat "$WORK/run.err" >&2; fail "the run ended before $1"; }; }
wait_for() {  # wait_for TEXT SECONDS: the supervisor's stderr says TEXT
  local i=0
  until grep -q "$1" "$WORK/run.err"; do
    sleep 0.2; i=$((i + 1))
    [[ $i -lt $(($2 * 5)) ]] || { cat "$WORK/run.err" >&2; fail "no '$1' within $2 s"; }
  done
}
sleep 1

# 1. the plant killed and replaced.
alive "the plant was killed"
plant=$(pid_of despin-plant)
kill -9 "$plant"
wait_for "despin-plant (pid $plant) killed by signal 9" 10
"$BIN/despin-plant" --journal "$OUT/plant.journal" >/dev/null 2>"$WORK/plant.2.err" &
plant2=$!
PIDS+=("$plant2")
for _ in $(seq 600); do grep -q "resuming from" "$WORK/plant.2.err" && break; sleep 0.1; done
grep -q "resuming from" "$WORK/plant.2.err" || { cat "$WORK/plant.2.err" >&2; fail "the new plant did not resume within 60 s"; }

# 2. the new plant frozen 5 s, as soon as it runs (its samples reach the others once the dead
# plant's participant lease ends, docs/faults.md).
sleep 0.5
alive "the plant was frozen"
kill -STOP "$plant2"
sleep 5
kill -CONT "$plant2"

# 3. the twin killed and replaced.
alive "the twin was killed"
twin=$(pid_of despin-twin)
kill -9 "$twin"
wait_for "despin-twin (pid $twin) killed by signal 9" 10
"$BIN/despin-twin" --checkpoint "$OUT/twin.checkpoint" >/dev/null 2>"$WORK/twin.2.err" &
PIDS+=("$!")

wait "$SUP" || { cat "$WORK/run.err" >&2; fail "the closed-loop run with restarts failed"; }
err="$WORK/run.err"
kp=$(sed -n "s/.*despin-plant (pid $plant) killed by signal 9 (Killed) at seq \([0-9]*\).*/\1/p" "$err")
kt=$(sed -n "s/.*despin-twin (pid $twin) killed by signal 9 (Killed) at seq \([0-9]*\).*/\1/p" "$err")
[[ -n "$kp" && $kp -gt 0 && -n "$kt" && $kt -ge $kp && $kt -lt $N ]] ||
  { cat "$err" >&2; fail "not killed mid-run in order (plant at '$kp', twin at '$kt' of $N)"; }
grep -q "despin-plant: resuming from $OUT/plant.journal at seq [0-9]* ([0-9]* pulses fired)" "$WORK/plant.2.err" ||
  { cat "$WORK/plant.2.err" >&2; fail "the new plant did not resume from its journal"; }
grep -q "despin-twin: resuming from $OUT/twin.checkpoint at seq [0-9]* ([0-9]* pulses applied" "$WORK/twin.2.err" ||
  { cat "$WORK/twin.2.err" >&2; fail "the new twin did not resume from its journal"; }
cmp "$WORK/ref/pulses.csv" "$OUT/pulses.csv" || fail "pulses.csv (the truth) differs from the in-process closed loop"
cmp "$WORK/ref/resync.csv" "$OUT/resync.csv" || fail "resync.csv (the estimate) differs from the in-process closed loop"
[[ ! -e "$OUT/plant.journal" && ! -e "$OUT/twin.checkpoint" ]] || fail "journals left after a good run"
grep -q "despin-twin: despin-plant vanished" "$err" || { cat "$err" >&2; fail "the twin did not name the plant vanished"; }
grep -q "despin run: despin-plant heard again after" "$err" || fail "the supervisor did not say the plant was heard again"
echo "$(sed -n 's/^despin-plant: \(resuming.*\)/plant \1/p' "$WORK/plant.2.err")"
echo "$(sed -n 's/^despin-twin: \(resuming.*\)/twin \1/p' "$WORK/twin.2.err")"
echo "plant killed at seq $kp, frozen 5 s, twin killed at seq $kt, of $N: pulses.csv and resync.csv identical to the in-process run"
echo PASS
