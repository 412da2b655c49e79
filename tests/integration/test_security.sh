#!/usr/bin/env bash
# DDS Security (docs/security.md), on domain ids DESPIN_DOMAIN_ID..+5 only (the PKI's range):
#  1. make-pki.sh: keys 0600, idempotent, every Cyclone identity's GUID prefix below every
#     Fast DDS one (Cyclone initiates the handshakes);
#  2. a secure distributed lockstep run gives pulses.csv byte-identical to the plain run, and
#     the Cyclone recorder (secure, cross-vendor) records every pulse-cycle sample; with the
#     operator console too (the main job's shape) the console sees every sample and stops cleanly,
#     and its PAUSE, RESUME and STOP are obeyed on the secure domain;
#  3. an expired, a wrongly signed certificate and a permissions file not signed by the CA
#     stop a service (Fast DDS and Cyclone DDS) at start with a clear message;
#  4. injectors without credentials, or with a valid identity that has no permission,
#     publishing AimCommand, PulseResult and RunControl STOP during a secure run: 0 matched
#     readers / writers refused, pulses.csv identical. On a plain run the same injector's
#     samples arrive and are refused by the validators (so it is a real attacker);
#  5. Cyclone -> Fast DDS secure data (replay -> Fast DDS reader), and the replay refused
#     every pulse-cycle topic.
#  6. Secure by default: `despin run --mode distributed` with no flag uses the default PKI
#     ($DESPIN_PKI_DIR here) and refuses to start when it is missing; --insecure is said by the
#     supervisor and every service and the recorder;
#  7. the recording of the secure run is complete and the independent Node reader decodes
#     every message of it (issue 15 test (d)).
source "$(dirname "$0")/lib.sh"
N=50
PKI="$WORK/pki"
TARGET=dmsp-5d2-f11  # the scenario's target name = target_id
PKI_DOMAINS="$DESPIN_DOMAIN_ID-$((DESPIN_DOMAIN_ID + 5))"
"$SRC/deploy/security/make-pki.sh" --out "$PKI" --domains "$PKI_DOMAINS" --despin "$BIN/despin" >"$WORK/pki.log" ||
  fail "make-pki.sh failed"
for k in "$PKI/ca.key" "$PKI"/*/key.pem; do
  [[ "$(stat -c %a "$k")" == 600 ]] || fail "$k has mode $(stat -c %a "$k"), expected 600"
done
before="$(cat "$PKI"/ca.pem "$PKI"/*/cert.pem | sha256sum)"
"$SRC/deploy/security/make-pki.sh" --out "$PKI" --domains "$PKI_DOMAINS" --despin "$BIN/despin" >"$WORK/pki2.log" ||
  fail "make-pki.sh failed the second time"
[[ "$(cat "$PKI"/ca.pem "$PKI"/*/cert.pem | sha256sum)" == "$before" ]] || fail "make-pki.sh is not idempotent"
python3 - "$WORK/pki.log" "$SRC/deploy/topology/despin.topology" <<'PY' || fail "handshake order broken: $(cat "$WORK/pki.log")"
import re, sys
rows = [l.split() for l in open(sys.argv[1]) if "guid-prefix" in l]
processes = len(re.findall(r"^process\s*\{", open(sys.argv[2]).read(), re.M))  # one identity each
pre = {v: [r[-1].split("=")[1] for r in rows if r[1] == v] for v in ("FAST_DDS", "CYCLONE_DDS")}
assert len(rows) == processes and pre["CYCLONE_DDS"] and pre["FAST_DDS"], rows
assert max(pre["CYCLONE_DDS"]) < min(pre["FAST_DDS"]), pre
PY

run() {  # run OUT [flags...]: a light distributed lockstep run, recorded
  local out=$1; shift
  "$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --mode distributed --pacing lockstep \
    --discovery-timeout 60 --out "$out" "$@" >/dev/null 2>"$out.err"
}
count() { json "$1/summary.json" "j['distributed']['recording']['counters']['topics']['$2']['written']"; }

# 6. Without its PKI the default (secure) run refuses at once, naming the path and the way out.
rc=0
DESPIN_PKI_DIR="$WORK/no-pki" timeout 60 "$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots \
  --mode distributed --out "$WORK/nopki" >/dev/null 2>"$WORK/nopki.err" || rc=$?
[[ $rc == 1 ]] || fail "a default run without its PKI exited $rc (expected 1): $(cat "$WORK/nopki.err")"
grep -q "DDS Security is on by default and its PKI $WORK/no-pki is missing" "$WORK/nopki.err" &&
  grep -q "make-pki.sh --out $WORK/no-pki" "$WORK/nopki.err" && grep -q -- "--insecure" "$WORK/nopki.err" ||
  fail "unclear message without a PKI: $(cat "$WORK/nopki.err")"
[[ ! -e "$WORK/nopki" ]] || fail "the refused run created its output folder"

run "$WORK/plain" --insecure || { cat "$WORK/plain.err" >&2; fail "plain run failed"; }
for p in "despin run" despin-twin despin-jitter despin-optimiser despin-tracer despin-recorder; do
  grep -q "^$p: INSECURE" "$WORK/plain.err" || fail "$p does not say INSECURE on an --insecure run: $(cat "$WORK/plain.err")"
done
DESPIN_PKI_DIR="$PKI" run "$WORK/secure" || { cat "$WORK/secure.err" >&2; fail "secure run failed"; }
grep -q "DDS Security on (identities, permissions and governance from $PKI)" "$WORK/secure.err" ||
  fail "the default run is not secure with the default PKI: $(cat "$WORK/secure.err")"
! grep -q "INSECURE" "$WORK/secure.err" || fail "a secure run says INSECURE: $(cat "$WORK/secure.err")"
# The supervisor's recorder restart (a guard for a secure match that never completes) must not
# have been needed: the lost final handshake message is fixed (docs/security.md).
! grep -q "restarting the recorder" "$WORK/secure.err" || fail "a secure recorder had to be restarted: $(cat "$WORK/secure.err")"
cmp "$WORK/plain/pulses.csv" "$WORK/secure/pulses.csv" || fail "secure pulses.csv differs from the plain run's"
# At least every sample of the run: the twin republishes TwinState k when a reader matches
# late (services/twin/README.md), which a secure match sometimes is, and the optimiser and
# jitter answer the repeat; `despin report` below shows every pulse is there exactly.
[[ "$(count "$WORK/secure" despin_TwinState)" -ge $((N + 1)) ]] || fail "secure TwinState recorded $(count "$WORK/secure" despin_TwinState)"
[[ "$(count "$WORK/secure" despin_AimCommand)" -ge $N ]] || fail "secure AimCommand recorded $(count "$WORK/secure" despin_AimCommand)"
[[ "$(count "$WORK/secure" despin_PulseResult)" -ge $N ]] || fail "secure PulseResult recorded $(count "$WORK/secure" despin_PulseResult)"
[[ "$(json "$WORK/secure/summary.json" "j['distributed']['recording']['counters']['dropped']")" == 0 ]] ||
  fail "the secure recorder dropped samples"
# 7. The secure recording decoded by the independent Node reader: every message, every pulse.
if [[ -n "${DESPIN_NODE_CHECK:-}" ]]; then
  # Every topic at least as many messages as the plain run recorded (the pulse cycle may hold
  # a republished state and its answers, see above), RunControl START and STOP and both
  # ScenarioAnnouncements included (the supervisor waits for the recorder's own readers and
  # for each latched sample's acknowledgment before replacing it, docs/security.md), except
  # ServiceStatus: a secure recorder joins after the services' first heartbeats, at least one.
  mapfile -t expect < <(json "$WORK/plain/summary.json" "'\\n'.join(f'--min {t}={c[\"written\"]}' for t, c in
    j['distributed']['recording']['counters']['topics'].items() if t != 'despin_ServiceStatus')" | tr ' ' '\n')
  [[ " ${expect[*]} " == *" despin_RunControl=2 "* ]] || fail "the plain recording has no START and STOP: ${expect[*]}"
  $DESPIN_NODE_CHECK "$WORK/secure/run.mcap" "${expect[@]}" --min despin_ServiceStatus=1 >"$WORK/node.json" ||
    fail "the Node reader refused the secure run.mcap (plain run: ${expect[*]})"
  # Complete enough to stand alone: its own ScenarioAnnouncement rebuilds the run bit for bit.
  "$BIN/despin" report "$WORK/secure/run.mcap" --out "$WORK/secure-report" >/dev/null 2>"$WORK/report.err" ||
    fail "despin report of the secure recording alone failed: $(cat "$WORK/report.err")"
  cmp "$WORK/plain/pulses.csv" "$WORK/secure-report/pulses.csv" || fail "the secure recording does not rebuild pulses.csv"
  echo "secure recording decoded by the Node reader: $(cat "$WORK/node.json")"
else
  fail "DESPIN_NODE_CHECK unset: tests/mcap-reader/node_modules missing (deploy/install-deps.sh installs it)"
fi
echo "secure run: pulses.csv identical, recorder complete"

# 2b. The main job's shape (deploy/quickstart.sh): secure by default, recorded, with the operator
# console, whose secure (Cyclone) participant joins after the services' first heartbeats, beside
# the recorder. It sees the whole run and stops cleanly; pulses.csv is the plain run's.
cport="$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
DESPIN_PKI_DIR="$PKI" run "$WORK/secure-console" --console --console-port "$cport" ||
  { cat "$WORK/secure-console.err" >&2; fail "secure run with the console failed"; }
grep -q "operator console http://127.0.0.1:$cport/" "$WORK/secure-console.err" || fail "no console URL: $(cat "$WORK/secure-console.err")"
! grep -q "INSECURE" "$WORK/secure-console.err" || fail "a secure console run says INSECURE: $(cat "$WORK/secure-console.err")"
cmp "$WORK/plain/pulses.csv" "$WORK/secure-console/pulses.csv" || fail "secure console run: pulses.csv differs from the plain run's"
python3 - "$WORK/secure-console/summary.json" $N <<'PY' || fail "the secure console did not see the whole run"
import json, sys
c, n = json.load(open(sys.argv[1]))["distributed"]["console"], int(sys.argv[2])
assert c["console_exited_cleanly"], c
k = c["counters"]
assert k["dropped"] == 0, k
t = k["topics"]
# At least every sample (a late secure match makes the twin repeat TwinState k, as above).
assert t["despin_TwinState"]["received"] >= n + 1 and t["despin_PointingDisturbance"]["received"] >= n, t
assert t["despin_AimCommand"]["received"] >= n and t["despin_PulseResult"]["received"] >= n, t
assert all(v["writers"] == 0 for v in t.values()), t  # it stopped once the run's writers had left
print(f"secure console: {t['despin_PulseResult']['received']} PulseResults, exited cleanly")
PY

# 2c. Operator commands on the secure domain (docs/console.md, "Commands"): the console's
# RunControl, with the console's identity and the topology's grant, is obeyed. PAUSE freezes the
# twin (its PAUSED heartbeats in the recording keep one last_seq), RESUME continues, STOP ends the
# run as the operator's stop; pulses.csv is the plain run's as far as it goes. The console's GET
# /api/run tells when the twin is paused and when it has gone past the plain run's pulses.
NC=50000  # far more than the commands' few seconds at any speed: STOP ends it
cport2="$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
DESPIN_PKI_DIR="$PKI" "$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $NC --no-plots --mode distributed \
  --pacing lockstep --discovery-timeout 60 --out "$WORK/secure-cmd" --console --console-port "$cport2" \
  >/dev/null 2>"$WORK/secure-cmd.err" &
cmd_run=$!
PIDS+=("$cmd_run")
wait_started "$WORK/secure-cmd.err" 120
auth="Authorization: Bearer $(cat "$WORK/secure-cmd/console.token")"
post() {  # post COMMAND: the HTTP status of the console's answer
  curl -s -o "$WORK/answer.json" -w '%{http_code}' -X POST -H "$auth" \
    -d "{\"command\":\"$1\",\"operator\":\"secure-op\"}" "http://127.0.0.1:$cport2/api/command"
}
until_status() {  # until_status PYTHON-EXPR-ON-j WHAT: polls the console's GET /api/run (60 s at most)
  for _ in $(seq 600); do
    curl -s -o "$WORK/status.json" "http://127.0.0.1:$cport2/api/run" && [[ "$(json "$WORK/status.json" "$1")" == True ]] && return
    sleep 0.1
  done
  fail "the console's /api/run never showed $2: $(cat "$WORK/status.json")"
}
[[ "$(post PAUSE)" == 200 ]] || fail "secure PAUSE refused: $(cat "$WORK/answer.json")"
until_status 'j["state"] == "paused" and j["services"].get("despin-twin", {}).get("state") == "PAUSED"' "the twin PAUSED"
sleep 1.5
[[ "$(post RESUME)" == 200 ]] || fail "secure RESUME refused: $(cat "$WORK/answer.json")"
# Past the plain run's length, however busy the machine, so that all of it is compared below.
until_status "j['state'] == 'running' and bool(j['twin']) and j['twin']['pulses_applied'] > $N" "the twin past $N pulses"
[[ "$(post STOP)" == 200 ]] || fail "secure STOP refused: $(cat "$WORK/answer.json")"
wait $cmd_run || { cat "$WORK/secure-cmd.err" >&2; fail "the commanded secure run failed"; }
grep -q "stopped by the operator (despin-console)" "$WORK/secure-cmd.err" || fail "no operator stop: $(cat "$WORK/secure-cmd.err")"
[[ "$(json "$WORK/secure-cmd/summary.json" 'j["complete"], j["stop_reason"], j["distributed"]["rejected_samples"], j["distributed"]["operator"]')" \
   == "False operator_stop {} {'commands': 3, 'stopped': True}" ]] || fail "commanded secure run: $(cat "$WORK/secure-cmd/summary.json")"
python3 - "$WORK/plain/pulses.csv" "$WORK/secure-cmd/pulses.csv" $N <<'PY' || fail "the commanded secure run's pulses"
import sys
plain, cmd = (open(p).read().splitlines() for p in sys.argv[1:3])
assert len(cmd) > len(plain), f"{len(cmd) - 1} pulses before the STOP: fewer than the plain run's {sys.argv[3]}"
assert cmd[:len(plain)] == plain, "PAUSE / RESUME changed the pulses"
PY
if [[ -n "${DESPIN_NODE_CHECK:-}" ]]; then
  $DESPIN_NODE_CHECK "$WORK/secure-cmd/run.mcap" --expect despin_OperatorAction=3 --dump despin_ServiceStatus \
    >"$WORK/secure-cmd.json" || fail "the commanded secure recording"
  python3 - "$WORK/secure-cmd.json" <<'PY' || fail "PAUSE did not freeze the twin"
import json, sys
beats = [b for b in json.load(open(sys.argv[1]))["dump"]["despin_ServiceStatus"] if b["service_name"] == "despin-twin"]
paused = [int(b["last_seq"]) for b in beats if b["state"] in (3, "SERVICE_PAUSED")]  # ServiceState SERVICE_PAUSED
assert len(paused) >= 3, f"{len(paused)} PAUSED heartbeats of the twin in a 1.5 s pause (it beats at 4 Hz)"
assert len(set(paused)) == 1, f"the twin's last_seq moved while paused: {sorted(set(paused))}"
print(f"secure commands: the twin paused at seq {paused[0]} for {len(paused)} heartbeats")
PY
fi

# 3. Bad identities stop a service at start, with a message naming what is wrong.
BAD="$WORK/pki-bad"; cp -a "$PKI" "$BAD"
subject_of() { openssl x509 -in "$PKI/$1/cert.pem" -noout -subject -nameopt compat | sed 's/^subject=//'; }
reissue() {  # reissue PROCESS CA_PEM CA_KEY DAYS
  openssl req -new -key "$BAD/$1/key.pem" -subj "$(subject_of "$1")" -out "$WORK/$1.csr"
  openssl x509 -req -in "$WORK/$1.csr" -CA "$2" -CAkey "$3" -CAcreateserial -CAserial "$WORK/rogue.srl" \
    -days "$4" -out "$BAD/$1/cert.pem" 2>/dev/null
}
reissue despin-tracer "$PKI/ca.pem" "$PKI/ca.key" -1  # expired yesterday
openssl req -x509 -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -keyout "$WORK/rogue.key" \
  -subj "/C=NL/O=despin/CN=despin-ca" -days 30 -out "$WORK/rogue.pem" 2>/dev/null
reissue despin-twin "$WORK/rogue.pem" "$WORK/rogue.key" 30       # signed by another CA of the same name
reissue despin-recorder "$WORK/rogue.pem" "$WORK/rogue.key" 30
openssl smime -sign -in "$PKI/despin-jitter/permissions.xml" -text -out "$BAD/despin-jitter/permissions.p7s" \
  -signer "$WORK/rogue.pem" -inkey "$WORK/rogue.key"
refused() {  # refused NAME EXPECTED-TEXT COMMAND...
  local name=$1 want=$2; shift 2
  local rc=0
  timeout 60 "$@" >"$WORK/$name.out" 2>&1 || rc=$?
  [[ $rc -ne 0 ]] || fail "$name started with a bad identity"
  [[ $rc -ne 124 ]] || fail "$name hung instead of refusing its identity"
  grep -q -- "$want" "$WORK/$name.out" || { cat "$WORK/$name.out" >&2; fail "$name: no clear message ('$want')"; }
}
common=(--scenario "$SCENARIO" --observers none --discovery-timeout 5 --security-dir "$BAD")
refused despin-tracer "certificate has expired" "$BIN/despin-tracer" "${common[@]}"
refused despin-twin "is refused: certificate signature failure" "$BIN/despin-twin" "${common[@]}"
refused despin-jitter "permissions.p7s: its signature is not a valid signature of the CA" "$BIN/despin-jitter" "${common[@]}"
refused despin-recorder "is refused: certificate signature failure" "$BIN/despin-recorder" -o "$WORK/bad.mcap" --security-dir "$BAD"
[[ ! -e "$WORK/bad.mcap" ]] || fail "the refused recorder created its output file"
echo "bad identities refused at start"

# 5. Cyclone -> Fast DDS, secure: a secure closed-loop run records the plant's
# RotationMeasurements; the secure replay republishes them to a Fast DDS reader holding the
# twin's identity: every one arrives. A replay of a whole recording is refused.
"$BIN/despin" run "$SRC/deploy/scenarios/dmsp-closed-loop.pbtxt" --set optimiser.map_resolution=32 \
  --set laser.rays_per_pulse=2000 --set optimiser.candidates=2 --pulses $N --no-plots --mode distributed \
  --pacing lockstep --discovery-timeout 60 --out "$WORK/closed" --security-dir "$PKI" >/dev/null 2>"$WORK/closed.err" ||
  { cat "$WORK/closed.err" >&2; fail "secure closed-loop run failed"; }
M="$(count "$WORK/closed" despin_RotationMeasurement)"
[[ $M -gt 0 ]] || fail "the secure closed-loop recording has no RotationMeasurement"
"$BIN/security_injector" --listen "$M" 90 --security-dir "$PKI" --identity despin-twin >"$WORK/listen.json" 2>&1 &
PIDS+=($!); listener=$!
# One attempt: the Cyclone -> Fast DDS match that used to stay half-done (the lost final
# handshake message, docs/security.md) must not happen.
"$BIN/despin-replay" "$WORK/closed/run.mcap" --live --security-dir "$PKI" --topics despin_RotationMeasurement \
  --as-fast-as-possible --wait-readers 1 --wait-timeout 30 >"$WORK/replay.json" 2>"$WORK/replay.err" ||
  { cat "$WORK/replay.err" >&2; fail "secure replay of RotationMeasurement failed"; }
wait_pid $listener 100
[[ "$(tail -1 "$WORK/listen.json")" == "{\"received\":$M}" ]] ||
  fail "Fast DDS reader got $(tail -1 "$WORK/listen.json") of $M replayed RotationMeasurements"
rc=0
timeout 60 "$BIN/despin-replay" "$WORK/secure/run.mcap" --live --security-dir "$PKI" --as-fast-as-possible \
  >"$WORK/replay-all.out" 2>&1 || rc=$?
[[ $rc -ne 0 && $rc -ne 124 ]] || fail "the secure replay of a whole recording was not refused (exit $rc)"
grep -q "Not Allowed By Security" "$WORK/replay-all.out" || fail "replay refusal unclear: $(cat "$WORK/replay-all.out")"
echo "Cyclone -> Fast DDS secure: $M of $M RotationMeasurements; replay of the pulse cycle refused"

# 4. Injectors during a secure run: one without credentials, one with the jitter's valid
# identity (no permission for these topics). Started first so they are there all along.
"$BIN/security_injector" "$TARGET" 40 >"$WORK/inj-none.json" 2>"$WORK/inj-none.err" & PIDS+=($!); inj1=$!
"$BIN/security_injector" "$TARGET" 40 --security-dir "$PKI" --identity despin-jitter >"$WORK/inj-jitter.json" \
  2>"$WORK/inj-jitter.err" & PIDS+=($!); inj2=$!
sleep 2
run "$WORK/attacked" --security-dir "$PKI" || { cat "$WORK/attacked.err" >&2; fail "secure run under attack failed"; }
cmp "$WORK/plain/pulses.csv" "$WORK/attacked/pulses.csv" || fail "an injector changed the secure run"
wait_pid $inj1 60; wait_pid $inj2 60
python3 - "$WORK/inj-none.json" "$WORK/inj-jitter.json" <<'PY' || fail "injectors: $(cat "$WORK"/inj-*.json "$WORK"/inj-*.err)"
import json, sys
none, jitter = (json.loads(open(p).read().strip().splitlines()[-1]) for p in sys.argv[1:3])  # Fast DDS logs on stdout too
for t, a in none.items():
    assert a["refused"] == "" and a["written"] > 0 and a["max_matched"] == 0, ("no credentials", t, a)
for t, a in jitter.items():
    assert "security" in a["refused"].lower() or "create_datawriter" in a["refused"], ("jitter identity", t, a)
PY
grep -q "despin_AimCommand topic not found in allow rule" "$WORK/inj-jitter.json" ||
  fail "the jitter identity's AimCommand writer was not refused by access control"
echo "injectors: 0 readers matched without credentials; writers refused without permission; pulses.csv identical"

# Control: on a plain domain the same injector's samples do arrive, and the validators refuse
# them (docs/security.md): counted as unexpected_writer, pulses.csv still identical.
# 2000 pulses (~2.5 s): a new Fast DDS participant may learn of the injector only from its next
# announcement (every 0.5 s, deploy/dds), so a 50-pulse run (0.26 s) could end before the tracer
# had matched it (1 CI run); pulses.csv is compared as far as the plain run goes.
"$BIN/security_injector" "$TARGET" 40 >"$WORK/inj-plain.json" 2>&1 & PIDS+=($!); inj3=$!
sleep 2
N=2000 run "$WORK/plain-attacked" --insecure || { cat "$WORK/plain-attacked.err" >&2; fail "plain run under attack failed"; }
kill $inj3 2>/dev/null || true
cmp -n "$(stat -c %s "$WORK/plain/pulses.csv")" "$WORK/plain/pulses.csv" "$WORK/plain-attacked/pulses.csv" ||
  fail "the injector changed a plain run"
for p in despin-tracer despin-twin; do
  n=$(json "$WORK/plain-attacked/summary.json" "j['distributed']['rejected_samples'].get('$p', {}).get('unexpected_writer', 0)")
  [[ $n -gt 0 ]] || fail "$p refused none of the plain injector's samples: the test above proves nothing"
done
echo "control: on a plain domain the injector's samples arrive and are refused (unexpected_writer)"
