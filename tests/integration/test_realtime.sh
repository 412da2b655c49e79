#!/usr/bin/env bash
# Real time at 50 Hz for 10 s (500 pulses): the twin paces on the wall clock and every
# PulseResult arrives before the next slot but for misses coincident with a stall of the machine
# (--latency-probe, as integration_realtime_100hz: docs/hil.md "The test's bound") and at most
# one of the software's own. The pacing itself is held tight: 10 s of wall time within one slot,
# p99 of state-to-result below 5 ms over the slots without a machine stall, every miss a held
# pulse. The services run
# under SCHED_FIFO (--rt-priority), as on a hardware-in-the-loop rig, so that compilers and
# other tests sharing the two cores do not steal the 20 ms slots.
source "$(dirname "$0")/lib.sh"
RT=(--set optimiser.map_resolution=32 --set laser.rays_per_pulse=2000 --set optimiser.candidates=2
    --set jitter.angle_1.sigma_urad=40 --set jitter.angle_2.sigma_urad=40)
# Without the recorder: this test measures the pulse cycle's pacing; the recorder (not
# real-time, zstd + disk) once cost 3 slots here on a loaded host (see the closing notes).
"$BIN/despin" run "$SCENARIO" "${RT[@]}" --duration 10 --no-plots --no-record --out "$WORK/rt" --mode distributed --insecure \
  --pacing realtime --rt-priority 20 --latency-probe >/dev/null 2>"$WORK/rt.log" || { cat "$WORK/rt.log" >&2; fail "the run failed"; }
S="$WORK/rt/summary.json"
[[ "$(json "$S" 'j["distributed"]["pulses"]')" == 500 ]] || fail "expected 500 pulses"
misses=$(json "$S" 'j["distributed"]["deadline_misses"]')
wall=$(json "$S" 'j["distributed"]["wall_time_s"]')
echo "realtime 50 Hz, 500 pulses in $wall s, deadline misses $misses"
json "$S" '"\n".join("%s p50 %.3f p99 %.3f max %.3f ms" % (k, v["p50_ms"], v["p99_ms"], v["max_ms"]) for k, v in j["distributed"]["latency_ms"].items())'
M='j["distributed"]["machine_latency"]'
grep '^despin run: machine latency probe' "$WORK/rt.log" || true
if [[ "$(json "$S" "$M['priority_applied']")" != True ]]; then
  echo "SKIP: the latency probe could not take SCHED_FIFO (needs CAP_SYS_NICE): the misses cannot be told apart"
  exit 77
fi
own=$(json "$S" "$M['misses_own']")
[[ "$own" -le 1 ]] || fail "$own of $misses deadline misses not coincident with a machine stall (at most 1 allowed)"
free=$(json "$S" "$M['state_to_result_stall_free_ms']['count']")
(( free >= 100 )) || { echo "SKIP: only $free of 500 slots free of a machine stall"; exit 77; }
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 5.0 else 1)" \
  "$(json "$S" "$M['state_to_result_stall_free_ms']['p99_ms']")" || fail "state-to-result p99 over the $free slots without a stall not below 5 ms"
# Paced, not free-running: 500 slots of 20 ms take 10 s of wall time (1 slot of slack).
python3 -c "import sys; w=float(sys.argv[1]); sys.exit(0 if 9.96 <= w <= 10.1 else 1)" "$wall" \
  || fail "wall time $wall s is not 10 s: not paced at 50 Hz"
[[ "$(json "$S" 'j["pulses_held"]')" == "$misses" ]] || fail "held pulses differ from the deadline misses"
