#!/usr/bin/env bash
# Two test hosts of one machine (deploy/hosts/netns-hosts.sh, docs/hil.md): a distributed DMSP
# lockstep run with the tracer on the ground host, so every pulse crosses the veth twice (state,
# aim and disturbance out, PulseResult back), and the recorder on the ground host: pulses.csv
# is byte-identical to the in-process run, and the recording holds every pulse. Also: the hosts
# are removed after a failing command and after SIGINT and SIGTERM.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/hosts_lib.sh"
if [[ -z "${DESPIN_HOSTS_FILE:-}" ]]; then
  "$HOSTS" check || { rc=$?; trap - EXIT; rm -rf "$WORK"; exit $rc; }  # 77: skipped, the reason said
  # Removal on every exit path: a failing command, SIGINT, SIGTERM.
  rc=0; "$HOSTS" run false || rc=$?
  [[ $rc -eq 1 ]] || fail "netns-hosts.sh run false exited $rc, expected 1"
  for sig in INT TERM; do
    # A background job of a script ignores SIGINT; start it with the default disposition.
    python3 -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execvp(sys.argv[1], sys.argv[1:])' \
      "$HOSTS" run sleep 60 &
    pid=$!
    for _ in $(seq 50); do [[ -e /run/netns/despin-$pid-ground ]] && break; sleep 0.1; done
    [[ -e /run/netns/despin-$pid-ground ]] || fail "the hosts of pid $pid did not appear"
    kill -$sig $pid
    t0=$SECONDS; wait $pid || true
    [[ $((SECONDS - t0)) -lt 10 ]] || fail "netns-hosts.sh took $((SECONDS - t0)) s to stop after SIG$sig"
    [[ ! -e /run/netns/despin-$pid-onboard && ! -e /run/netns/despin-$pid-ground ]] || fail "hosts left after SIG$sig"
  done
  [[ -z "$(ip netns list | grep "^despin-$$-")" ]] || fail "hosts left behind"
  echo "hosts removed after a failure, SIGINT and SIGTERM"
fi
in_rig "$@"

N=300
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/inproc" --mode inproc >/dev/null
rig_run "$WORK/rig" --pulses $N --pacing lockstep --place despin-tracer=ground || { cat "$WORK/rig.log" >&2; fail "rig run failed"; }
grep -q "despin-tracer@ground" "$WORK/rig.log" || fail "the tracer was not placed on the ground host"
grep -q "despin-recorder@ground" "$WORK/rig.log" || fail "the recorder was not placed on the ground host"
cmp "$WORK/inproc/pulses.csv" "$WORK/rig/pulses.csv" || fail "pulses.csv differ across the two hosts"
"$BIN/despin" report "$WORK/rig/run.mcap" --out "$WORK/report" >/dev/null 2>&1 || fail "despin report failed"
cmp "$WORK/rig/pulses.csv" "$WORK/report/pulses.csv" || fail "the ground recording does not rebuild pulses.csv"
echo "identical across two hosts: $N pulses, tracer and recorder on the ground host," \
     "$(json "$WORK/rig/summary.json" 'round(j["distributed"]["pulses_per_s"])') pulses/s," \
     "state-to-result p50 $(json "$WORK/rig/summary.json" '"%.3f" % j["distributed"]["latency_ms"]["state_to_result"]["p50_ms"]') ms"
