#!/usr/bin/env bash
# Validation at every subscriber on a plain (insecure) domain (docs/security.md): a peer that
# takes the despin-optimiser's name and publishes, during a distributed lockstep run, NaN aims,
# far-ahead seqs, wrong target_ids, well-formed forged aims and PulseResults and RunControl
# RESUME / PAUSE: every one is refused and counted per reason in summary.json
# rejected_samples, the run completes and pulses.csv is byte-identical to the clean run.
source "$(dirname "$0")/lib.sh"
N=1500  # long enough (seconds) for the injector to join a running run
TARGET=dmsp-5d2-f11  # the scenario's target name = target_id
run() {  # run OUT: a light distributed lockstep run
  local out=$1; shift
  "$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --mode distributed --insecure --pacing lockstep \
    --discovery-timeout 60 --out "$out" "$@" >/dev/null 2>"$out.err"
}
run "$WORK/clean" || { cat "$WORK/clean.err" >&2; fail "clean run failed"; }
[[ "$(json "$WORK/clean/summary.json" "j['distributed']['rejected_samples']")" == "{}" ]] ||
  fail "the clean run rejected samples: $(json "$WORK/clean/summary.json" "j['distributed']['rejected_samples']")"

"$BIN/validation_injector" "$TARGET" 60 --as despin-optimiser >"$WORK/inj.json" 2>"$WORK/inj.err" & PIDS+=($!); inj=$!
run "$WORK/attacked" || { cat "$WORK/attacked.err" >&2; fail "the run under attack failed"; }
kill $inj 2>/dev/null || true
cmp "$WORK/clean/pulses.csv" "$WORK/attacked/pulses.csv" || fail "the forged samples changed pulses.csv"
python3 - "$WORK/attacked/summary.json" <<'PY' || fail "rejections: $(json "$WORK/attacked/summary.json" "j['distributed']['rejected_samples']")"
import json, sys
r = json.load(open(sys.argv[1]))["distributed"]["rejected_samples"]
tracer, twin = r.get("despin-tracer", {}), r.get("despin-twin", {})
for reason in ("non_finite", "unexpected_seq", "wrong_target", "unexpected_writer", "not_allowed"):
    assert tracer.get(reason, 0) > 0, ("despin-tracer", reason, tracer)
for reason in ("non_finite", "unexpected_writer"):
    assert twin.get(reason, 0) > 0, ("despin-twin", reason, twin)
assert r.get("despin", {}).get("non_finite", 0) > 0, ("supervisor", r.get("despin"))
print("rejected:", json.dumps(r, sort_keys=True))
PY
for reason in non_finite unexpected_seq wrong_target unexpected_writer; do
  [[ "$(grep -c "rejected .*($reason)" "$WORK/attacked.err")" -ge 1 ]] || fail "no log line for $reason"
done
lines=$(grep -c "despin-tracer: rejected AimCommand .*(non_finite)" "$WORK/attacked.err")
[[ $lines -eq 1 ]] || fail "the tracer logged non_finite $lines times, expected once"
echo "validation: every forged sample refused and counted, pulses.csv identical"

# A replay never drives a live run (docs/security.md): during a live run, `--live` is refused
# with the reason and publishes nothing; the default replay (partition despin-replay) of the
# clean run's recording, end-of-run state included, leaves the live run identical.
M=3000
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $M --no-plots --mode distributed --insecure --pacing lockstep \
  --discovery-timeout 60 --no-record --out "$WORK/live" >/dev/null 2>"$WORK/live.err" & PIDS+=($!); live=$!
"$BIN/validation_injector" "$TARGET" 60 --wait-running || fail "the live run did not start"
rc=0
"$BIN/despin-replay" "$WORK/clean/run.mcap" --live --as-fast-as-possible >"$WORK/replay-live.out" 2>&1 || rc=$?
[[ $rc -ne 0 ]] || fail "--live replay onto a live run was not refused: $(cat "$WORK/replay-live.out")"
grep -q "a live run is on this domain (despin-" "$WORK/replay-live.out" ||
  fail "--live refusal unclear: $(cat "$WORK/replay-live.out")"
"$BIN/despin-replay" "$WORK/clean/run.mcap" --as-fast-as-possible >"$WORK/replay.json" 2>"$WORK/replay.err" ||
  fail "the default replay failed: $(cat "$WORK/replay.err")"
[[ $(json "$WORK/replay.json" "j['topics']['despin_TwinState']") -gt 0 ]] || fail "the replay published no TwinState"
kill -0 $live 2>/dev/null || fail "the live run ended before the replay finished: the check below proves nothing"
wait $live || { cat "$WORK/live.err" >&2; fail "the live run failed during the replay"; }
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $M --no-plots --mode inproc --out "$WORK/ref" >/dev/null ||
  fail "in-process reference run failed"
cmp "$WORK/ref/pulses.csv" "$WORK/live/pulses.csv" || fail "the replay changed the live run"
echo "replay: --live refused during a live run; the default replay left the live run identical ($M pulses)"
