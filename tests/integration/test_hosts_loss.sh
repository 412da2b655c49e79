#!/usr/bin/env bash
# Packet loss between the test hosts (docs/hil.md): every Fast DDS participant of the run sends
# through Fast DDS's test UDPv4 transport dropping P % of its DATA, DATA_FRAG, HEARTBEAT,
# ACKNACK and GAP submessages (DESPIN_TEST_DROP_PERCENT, common/dds/test_loss.hpp), the tracer
# on the ground host. Lockstep at 1, 5 and 20 %: pulses.csv byte-identical to the in-process
# run (reliable QoS repairs every loss). Real time at 50 Hz, 10 s: deadline misses and the p99
# state-to-result latency are tabulated; held pulses equal the misses, and the run stays paced (median state interval 20 ms).
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/hosts_lib.sh"
in_rig "$@"

N=100
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/inproc" --mode inproc >/dev/null
echo "| loss | lockstep $N pulses | lockstep pulses/s | realtime 50 Hz misses of 500 | realtime p99 state-to-result (ms) |"
echo "|---|---|---|---|---|"
for p in 1 5 20; do
  DESPIN_TEST_DROP_PERCENT=$p rig_run "$WORK/lock$p" --pulses $N --pacing lockstep --place despin-tracer=ground \
    || { cat "$WORK/lock$p.log" >&2; fail "lockstep at $p % loss failed"; }
  cmp "$WORK/inproc/pulses.csv" "$WORK/lock$p/pulses.csv" || fail "pulses.csv differ at $p % loss"
  DESPIN_TEST_DROP_PERCENT=$p rig_run "$WORK/rt$p" --duration 10 --pacing realtime --place despin-tracer=ground \
    || { cat "$WORK/rt$p.log" >&2; fail "realtime at $p % loss failed"; }
  S="$WORK/rt$p/summary.json"
  [[ "$(json "$S" 'j["distributed"]["pulses"]')" == 500 ]] || fail "realtime at $p %: expected 500 pulses"
  [[ "$(json "$S" 'j["pulses_held"]')" == "$(json "$S" 'j["distributed"]["deadline_misses"]')" ]] \
    || fail "realtime at $p %: held pulses differ from the deadline misses"
  # Paced: the twin writes its states in 20 ms slots (median interval of their source
  # timestamps: reliable delivery after a loss comes in bursts, the writing does not), and the
  # run ends 10 s after the start plus at most the repair of its last samples (the supervisor
  # waits 2 s for them; a lost heartbeat or ACKNACK costs 100 ms each at 20 %).
  python3 - "$S" <<'PY' || fail "realtime at $p %: not paced: $(json "$S" 'j["distributed"]["latency_ms"]["state_interval"]')"
import json, sys
d = json.load(open(sys.argv[1]))["distributed"]
pace, wall = d["latency_ms"]["state_interval"], d["wall_time_s"]
sys.exit(0 if pace["count"] >= 490 and 19.0 <= pace["p50_ms"] <= 21.0 and 9.96 <= wall <= 12.1 else 1)
PY
  echo "| $p % | identical | $(json "$WORK/lock$p/summary.json" '"%.0f" % j["distributed"]["pulses_per_s"]') |" \
       "$(json "$S" 'j["distributed"]["deadline_misses"]') |" \
       "$(json "$S" '"%.2f" % j["distributed"]["latency_ms"]["state_to_result"]["p99_ms"]') |"
done
