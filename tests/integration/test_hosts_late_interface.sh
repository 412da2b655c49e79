#!/usr/bin/env bash
# A service that starts while its host's rig interface is up but not yet RUNNING (no carrier:
# here the other end of the veth is down for 2 s; a veth made a moment ago, or a NIC at boot,
# is the same for up to ~1 s) waits for it, then discovers and runs: the lockstep split run is
# byte-identical to the in-process one. Fast DDS 2.9 leaves out an interface that is not
# RUNNING when a participant's transport is made, and the participant then has no socket at
# all: the cause of the split 100 Hz runs whose ground tracer discovered nobody (docs/hil.md).
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/hosts_lib.sh"
in_rig "$@"
ons=$(awk '$1 == "host" && $2 == "onboard" { for (i = 3; i <= NF; i++) if ($i ~ /^netns=/) print substr($i, 7) }' "$DESPIN_HOSTS_FILE")
# The services of this run: the built ones, the tracer behind a wrapper that (inside the ground
# host) waits until the onboard services have made their participants (three UDP sockets each:
# two bound ports and the sending one; a link going down while one is being made would cut
# that one off instead), takes the onboard end of the veth down, waits until the ground end is
# no longer RUNNING, starts the tracer, and brings the link up 2 s later.
mkdir "$WORK/bin"
for f in "$BIN"/despin-*; do ln -s "$f" "$WORK/bin/"; done
rm "$WORK/bin/despin-tracer"
cat >"$WORK/bin/despin-tracer" <<WRAPPER
#!/usr/bin/env bash
for i in \$(seq 300); do
  n=0
  for s in '"despin-twin"' '"despin-jitter"' '"despin-optimise'; do
    [[ \$(ip netns exec $ons ss -uapn | grep -c "\$s") -ge 3 ]] && n=\$((n + 1))
  done
  [[ \$n == 3 ]] && break
  sleep 0.1
done
ip -n $ons link set dsp-onboard down
# The ground end loses RUNNING through the kernel's link watch too, a moment later.
for i in \$(seq 250); do ip -o link show dev dsp-ground | grep -q 'state UP' || break; sleep 0.02; done
(sleep 2; ip -n $ons link set dsp-onboard up) &
exec "$BIN/despin-tracer" "\$@"
WRAPPER
chmod +x "$WORK/bin/despin-tracer"
N=100
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/inproc" --mode inproc >/dev/null
rig_run "$WORK/late" --pulses $N --pacing lockstep --place despin-tracer=ground --service-dir "$WORK/bin" \
  --discovery-timeout 30 || { cat "$WORK/late.log" >&2; fail "the run with a late ground interface failed"; }
waited=$(grep -o 'despin-tracer: waited [0-9]* ms for the DDS interface 10\.231\.0\.2' "$WORK/late.log" | grep -o '[0-9]* ms' || true)
[[ -n $waited ]] || { cat "$WORK/late.log" >&2; fail "the tracer did not wait for its interface (the link was down)"; }
[[ ${waited% ms} -ge 1000 ]] || fail "the tracer waited only $waited for an interface without carrier for 2 s"
cmp "$WORK/inproc/pulses.csv" "$WORK/late/pulses.csv" || fail "pulses.csv differ from the in-process run"
echo "a tracer started on a ground interface without carrier waited $waited for it, then ran: $N pulses identical"
