#!/usr/bin/env bash
# kill -9 of despin-tracer in the middle of a lockstep run, a new despin-tracer started by hand:
# the twin reports the vanished peer and pauses, the replacement picks up the current pulse
# from the republished samples, the run completes and its pulses.csv is identical to the
# uninterrupted (in-process, identical by test_identity) run of the same scenario and seed.
source "$(dirname "$0")/lib.sh"
N=2500
HEAVY=(--set optimiser.map_resolution=64 --set optimiser.candidates=2
       --set jitter.angle_1.sigma_urad=40 --set jitter.angle_2.sigma_urad=40)
"$BIN/despin" run "$SCENARIO" "${HEAVY[@]}" --pulses $N --no-plots --out "$WORK/ref" --mode inproc >/dev/null

"$BIN/despin" run "$SCENARIO" "${HEAVY[@]}" --pulses $N --no-plots --out "$WORK/dist" --mode distributed --insecure \
  --pacing lockstep --replace-grace 60 --pid-file "$WORK/services.pid" >"$WORK/dist.out" 2>"$WORK/dist.err" &
SUP=$!
PIDS+=("$SUP")
for _ in $(seq 300); do [[ -s "$WORK/services.pid" ]] && break; sleep 0.1; done
[[ -s "$WORK/services.pid" ]] || fail "no pid file"
tracer=$(awk '$1 == "despin-tracer" {print $2}' "$WORK/services.pid")
wait_started "$WORK/dist.err" 60
sleep 2   # a part of the run done
kill -0 "$SUP" 2>/dev/null || fail "the run ended before the tracer could be killed"
kill -9 "$tracer"
sleep 4   # longer than the twin's 3 s peer timeout: the twin reports the loss
"$BIN/despin-tracer" >"$WORK/tracer2.out" 2>"$WORK/tracer2.err" &
PIDS+=("$!")
wait "$SUP" || { cat "$WORK/dist.err" >&2; fail "distributed run failed"; }
cat "$WORK/dist.err" >&2
grep -q "despin-tracer (pid $tracer) killed by signal 9" "$WORK/dist.err" || fail "supervisor did not report the killed tracer"
grep -q "despin-twin: despin-tracer vanished" "$WORK/dist.err" || fail "twin did not report the vanished tracer"
grep -q "despin-twin: despin-tracer is back" "$WORK/dist.err" || fail "twin did not report the replacement"
k=$(sed -n "s/.*killed by signal 9 (Killed) at seq \([0-9]*\).*/\1/p" "$WORK/dist.err" | head -1)
[[ -n "$k" && $k -gt 0 && $k -lt $N ]] || fail "tracer not killed mid-run (seq '$k' of $N)"
cmp "$WORK/ref/pulses.csv" "$WORK/dist/pulses.csv" || fail "pulses.csv differs from the uninterrupted run"
echo "tracer killed at seq $k of $N, replaced; pulses.csv identical"
