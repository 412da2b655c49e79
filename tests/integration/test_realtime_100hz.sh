#!/usr/bin/env bash
# 100 Hz real time for 60 s with recording on (6000 pulses, light settings, SCHED_FIFO 20),
# beside the machine latency probe (--latency-probe: one SCHED_FIFO 21 thread per CPU, 1 ms
# absolute sleeps): every deadline miss is either coincident with a stall of the machine (its
# slot overlaps a wakeup of the probe more than 2 ms late: nothing of the services' priority
# could run then), contention (a probe at the services' own level was late while another
# real-time process ran: another engineer's run on this shared machine) or the software's own. Asserted (docs/hil.md, "The test's bound"): at most
# OWN_MAX (1) misses of the software's own, p99 of state-to-result below 5 ms over the slots
# that overlap no stall, 60 s of wall time within one slot, every pulse recorded. The coincident
# misses and the p99 over all slots are reported, not bounded: this VM stalls a top-priority
# thread for 10-150 ms now and then, more under load (a CI run saw 1408 of 6000 slots overlap a
# stall and an all-slot p99 of 5.7 ms with 0 misses of the software's own).
# test_hosts_realtime_100hz.sh runs the same split over the two test hosts (SPLIT=1).
source "$(dirname "$0")/lib.sh"
SPLIT=${SPLIT:-0}
ARGS=()
if [[ $SPLIT == 1 ]]; then
  source "$(dirname "$0")/hosts_lib.sh"
  in_rig "$@"
  ARGS=(--hosts "$DESPIN_HOSTS_FILE" --place despin-tracer=ground)
fi
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --set laser.rep_rate_hz=100 --duration 60 --no-plots \
  --out "$WORK/rt" --mode distributed --insecure --pacing realtime --rt-priority 20 --latency-probe "${ARGS[@]}" \
  >/dev/null 2>"$WORK/rt.log" \
  || { cat "$WORK/rt.log" >&2; fail "the 100 Hz run failed"; }
S="$WORK/rt/summary.json"
# UDP datagrams dropped because a socket's receive buffer was full (per namespace on the rig):
# a drop is repaired by the writer's next heartbeat, 100 ms = 10 slots later.
udp_drops() { awk '$1 == "Udp:" && $2 ~ /^[0-9]+$/ {print "RcvbufErrors " $6}' "${1:-/proc/net/snmp}"; }
if [[ $SPLIT == 1 ]]; then
  for h in onboard ground; do
    ns=$(awk -v h=$h '$2 == h { for (i = 3; i <= NF; i++) if ($i ~ /^netns=/) print substr($i, 7) }' "$DESPIN_HOSTS_FILE")
    echo "$h: $(ip netns exec "$ns" cat /proc/net/snmp | udp_drops /dev/stdin)"
  done
fi
# Why each slot was missed, by the twin (docs/hil.md): the late stage of every miss.
sed -n '/despin-twin: [0-9]* deadline misses/,/^[^ ]/p' "$WORK/rt.log" | grep -v '^despin-[a-z]*: [^0-9]' || true
misses=$(json "$S" 'j["distributed"]["deadline_misses"]')
p99=$(json "$S" 'j["distributed"]["latency_ms"]["state_to_result"]["p99_ms"]')
wall=$(json "$S" 'j["distributed"]["wall_time_s"]')
echo "100 Hz realtime $([[ $SPLIT == 1 ]] && echo "split over two hosts" || echo "one host"), recording on:" \
     "$(json "$S" 'j["distributed"]["pulses"]') pulses in $wall s, $misses deadline misses," \
     "state-to-result p50 $(json "$S" '"%.3f" % j["distributed"]["latency_ms"]["state_to_result"]["p50_ms"]') ms" \
     "p99 $p99 ms max $(json "$S" '"%.3f" % j["distributed"]["latency_ms"]["state_to_result"]["max_ms"]') ms; load $(cut -d' ' -f1-3 /proc/loadavg)"
M='j["distributed"]["machine_latency"]'
grep '^despin run: machine latency probe' "$WORK/rt.log" || true
json "$S" "'\\n'.join('  probe cpu %d: max %.2f ms, mean %.0f us, stalls > 2 / 5 / 10 ms: %d / %d / %d' % (c['cpu'],
  c['max_late_ms'], c['mean_late_us'], c['over_2ms'], c['over_5ms'], c['over_10ms']) for c in $M['cpus'])"
own=$(json "$S" "$M['misses_own']")
echo "deadline misses: $misses = $(json "$S" "$M['misses_coincident']") coincident with a machine stall +" \
     "$(json "$S" "$M['misses_contention']") contention with other real-time processes $(json "$S" "$M['other_rt_processes']")" \
     "+ $own the software's own; $(json "$S" "$M['slots_with_stall']") of 6000 slots overlap a stall"
free_p99=$(json "$S" "$M['state_to_result_stall_free_ms']['p99_ms']")
echo "state-to-result over the $(json "$S" "$M['state_to_result_stall_free_ms']['count']") slots without a stall:" \
     "p50 $(json "$S" "'%.3f' % $M['state_to_result_stall_free_ms']['p50_ms']") ms p99 $free_p99 ms" \
     "max $(json "$S" "'%.3f' % $M['state_to_result_stall_free_ms']['max_ms']") ms"
json "$S" "'\\n'.join('  own miss %d: state %.2f, disturbance %.2f, aim %.2f, result %.2f, next state %.2f ms into its slot'
  % (o['seq'], o['state_ms'], o['disturbance_ms'], o['aim_ms'], o['result_ms'], o['next_state_ms']) for o in $M['own_misses'])"
if [[ "$(json "$S" "$M['priority_applied']")" != True ]]; then
  echo "SKIP: the latency probe could not take SCHED_FIFO (needs CAP_SYS_NICE): the misses cannot be told apart"
  exit 77
fi
if (( $(json "$S" "$M['state_to_result_stall_free_ms']['count']") < 1000 )); then
  echo "SKIP: fewer than 1000 of 6000 slots free of a machine stall: the software's latency cannot be told"
  exit 77
fi
[[ "$(json "$S" 'j["distributed"]["pulses"]')" == 6000 ]] || fail "expected 6000 pulses"
OWN_MAX=${OWN_MAX:-1}
[[ "$own" -le $OWN_MAX ]] || fail "$own deadline misses not coincident with a machine stall (at most $OWN_MAX allowed)"
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 5.0 else 1)" "$free_p99" \
  || fail "state-to-result p99 $free_p99 ms over the slots without a stall: not below 5 ms"
python3 -c "import sys; w=float(sys.argv[1]); sys.exit(0 if 59.98 <= w <= 60.05 else 1)" "$wall" || fail "wall time $wall s: not paced at 100 Hz"
# A slot the tracer skipped to stay current has no PulseResult (a deadline miss); every result
# the tracer did publish is in the recording, and no more than the misses are absent.
recorded=$(json "$S" 'j["distributed"]["recording"]["counters"]["topics"]["despin_PulseResult"]["written"]')
published=$(json "$S" 'j["distributed"]["services"]["despin-tracer"]["samples_out"]')
[[ "$recorded" == "$published" ]] || fail "the recording holds $recorded PulseResults, the tracer published $published"
[[ "$recorded" -ge $((6000 - misses)) ]] || fail "$recorded PulseResults for 6000 slots with $misses misses"
