#!/usr/bin/env bash
# A link outage between the two test hosts (docs/hil.md): the ground end of the veth down for
# 5 s, then up, with the tracer on the ground host so that the pulse cycle crosses the link.
# Lockstep: the run waits (the twin names the vanished tracer and pauses) and resumes;
# pulses.csv is byte-identical to the in-process run. Real time (50 Hz, 600 pulses): the twin
# keeps propagating on the wall clock, the ~250 slots of the outage are counted deadline misses
# applied as held pulses, the run continues and ends on time; the recorder on the ground host
# gets every onboard sample once the link is back (writers keep 1024), so the recording marks
# the gap explicitly: `despin report` names the misses and rebuilds the same pulses.csv, held
# rows included.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/hosts_lib.sh"
in_rig "$@"

# outage OUT: link down 1 s after the run started, up 5 s later; sets DOWN_S (measured).
outage() {
  wait_started "$1.log" 60
  sleep 1
  "$HOSTS" link down
  local t0; t0=$(date +%s.%N)
  sleep 5
  "$HOSTS" link up
  DOWN_S=$(python3 -c "import sys,time; print('%.2f' % (time.time() - float(sys.argv[1])))" "$t0")  # after up
}

N=2000
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/inproc" --mode inproc >/dev/null
rig_run "$WORK/lock" --pulses $N --pacing lockstep --place despin-tracer=ground &
run=$!
outage "$WORK/lock"
wait $run || { grep -v ddsi_udp_conn_write "$WORK/lock.log" >&2; fail "lockstep run across the outage failed"; }
grep -q "despin-tracer vanished" "$WORK/lock.log" || fail "the outage was not noticed (link down too late?)"
cmp "$WORK/inproc/pulses.csv" "$WORK/lock/pulses.csv" || fail "pulses.csv differ after the outage"
echo "lockstep: link down $DOWN_S s at $(grep -o 'vanished.*at seq [0-9]*' "$WORK/lock.log" | grep -o '[0-9]*$'), $N pulses identical," \
     "wall $(json "$WORK/lock/summary.json" '"%.1f" % j["distributed"]["wall_time_s"]') s"

R=600  # 12 s at 50 Hz
rig_run "$WORK/rt" --pulses $R --pacing realtime --place despin-tracer=ground &
run=$!
outage "$WORK/rt"
wait $run || { grep -v ddsi_udp_conn_write "$WORK/rt.log" >&2; fail "realtime run across the outage failed"; }
S="$WORK/rt/summary.json"
misses=$(json "$S" 'j["distributed"]["deadline_misses"]')
echo "realtime 50 Hz: link down $DOWN_S s, $misses deadline misses, wall $(json "$S" '"%.2f" % j["distributed"]["wall_time_s"]') s," \
     "twin published $(json "$S" 'j["distributed"]["services"]["despin-twin"]["samples_out"]') states," \
     "recorder TwinState $(json "$S" 'j["distributed"]["recording"]["counters"]["topics"]["despin_TwinState"]["written"]')"
[[ "$(json "$S" 'j["distributed"]["pulses"]')" == $R ]] || fail "expected $R pulses"
# 5 s of 20 ms slots is 250 misses; DOWN_S (5 s + the time of `link up` itself) bounds it above.
python3 -c "import sys; m=int(sys.argv[1]); d=float(sys.argv[2]); sys.exit(0 if 50*4.5 <= m <= 50*(d+1) else 1)" \
  "$misses" "$DOWN_S" || fail "$misses deadline misses for a $DOWN_S s outage at 50 Hz"
[[ "$(json "$S" 'j["pulses_held"]')" == "$misses" ]] || fail "held pulses differ from the deadline misses"
[[ "$(json "$S" 'j["distributed"]["services"]["despin-twin"]["samples_out"]')" == $((R + 1)) ]] \
  || fail "the twin did not propagate through the outage"
python3 -c "import sys; w=float(sys.argv[1]); sys.exit(0 if 11.9 <= w <= 12.2 else 1)" "$(json "$S" 'j["distributed"]["wall_time_s"]')" \
  || fail "not paced through the outage"
[[ "$(json "$S" 'j["distributed"]["services"]["despin-twin"]["deadline_misses"]')" == "$misses" ]] \
  || fail "the twin's own count of deadline misses differs"
"$BIN/despin" report "$WORK/rt/run.mcap" --out "$WORK/report" >/dev/null 2>"$WORK/report.log" \
  || { cat "$WORK/report.log" >&2; fail "despin report of the outage recording failed"; }
grep -q "$misses pulses were deadline misses" "$WORK/report.log" || { cat "$WORK/report.log" >&2; fail "the report does not name the gap"; }
cmp "$WORK/rt/pulses.csv" "$WORK/report/pulses.csv" || fail "the recording does not rebuild the run's pulses.csv"
echo "recording: every state recorded, the report names $misses deadline misses and rebuilds pulses.csv"
