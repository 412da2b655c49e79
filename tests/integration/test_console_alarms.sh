#!/usr/bin/env bash
# The operator's alarms (docs/console.md, "Alarms"): despin-console raises a despin_Alarm from
# the scenario's limits when a service falls silent. During a distributed lockstep run
# (--insecure, recorded) despin-tracer is frozen with SIGSTOP; in headless Debian Chromium
# (tests/console/check-alarms.mjs) the page shows service_silent/despin-tracer raised
# (CRITICAL, unacknowledged), an ACK without the token is refused (401) and one with it is
# accepted; the tracer is resumed and the alarm clears. Over HTTP: an acknowledgement without
# the token gets 401 with WWW-Authenticate, a second one with it 409 "acknowledged already".
# The run's recording holds the raised, acknowledged and cleared Alarm samples and the
# OperatorActions of the acknowledgement (accepted) and of the 409 (refused), none for the 401s.
# Screenshots: $DESPIN_CONSOLE_SHOTS (docs/img to refresh the docs' pictures) or the work folder.
source "$(dirname "$0")/lib.sh"
: "${DESPIN_CONSOLE_NODE:?ctest sets DESPIN_CONSOLE_NODE (node and tests/console/node_modules)}"
: "${DESPIN_NODE_CHECK:?ctest sets DESPIN_NODE_CHECK (node and tests/mcap-reader)}"
[[ -s "$SRC/services/console/page/vendor/despin-deps.js" ]] || fail "no page bundle: run deploy/install-deps.sh"
SHOTS="${DESPIN_CONSOLE_SHOTS:-$WORK}"
N=3000  # long enough to freeze the tracer after 20 pulses at any speed
TOKEN="$WORK/console.token"
ID="service_silent/despin-tracer"

start_console console --token-file "$TOKEN"
port=$CONSOLE_PORT
api="http://127.0.0.1:$port/api/alarm/acknowledge"
ack() { curl -s -o "$WORK/answer.json" -D "$WORK/headers.txt" -w '%{http_code}' -X POST "$@" "$api"; }
[[ "$(ack -d "{\"alarm_id\":\"$ID\",\"operator\":\"x\"}")" == 401 ]] || fail "no token: not 401"
grep -qi '^WWW-Authenticate: Bearer' "$WORK/headers.txt" || fail "401 without WWW-Authenticate"
[[ "$(ack -H "Authorization: Bearer $(cat "$TOKEN")" -d '{"alarm_id":"x"}')" == 400 ]] || fail "no operator: not 400"

start_page_run_and_freeze_tracer check-alarms.mjs $N "http://127.0.0.1:$port/" "$WORK" "$WORK/done" \
  "$SHOTS/console" "$TOKEN"
for _ in $(seq 600); do [[ -e "$WORK/acked" ]] && break; kill -0 $PAGE 2>/dev/null || break; sleep 0.1; done
if [[ ! -e "$WORK/acked" ]]; then
  kill -CONT "$TRACER"
  cat "$WORK/page.json" "$WORK/page.err" "$WORK/console.err" >&2
  fail "the frozen tracer's alarm was not raised and acknowledged on the page"
fi
[[ "$(ack -H "Authorization: Bearer $(cat "$TOKEN")" -d "{\"alarm_id\":\"$ID\",\"operator\":\"bob\"}")" == 409 ]] \
  || { cat "$WORK/answer.json" >&2; fail "a second acknowledgement: not 409"; }
grep -q "acknowledged already (by alice)" "$WORK/answer.json" || fail "409 without the reason: $(cat "$WORK/answer.json")"
kill -CONT "$TRACER"
wait $RUN || { cat "$WORK/run.err" >&2; fail "the run did not survive the frozen tracer"; }
touch "$WORK/done"
wait $PAGE || { cat "$WORK/page.json" "$WORK/page.err" "$WORK/console.err" >&2; fail "the page's alarm checks"; }
kill -TERM "$CONSOLE"
wait_pid "$CONSOLE" 10

# The recording: raised, acknowledged (by alice), cleared; the two OperatorActions.
$DESPIN_NODE_CHECK "$WORK/run/run.mcap" --dump despin_Alarm --dump despin_OperatorAction >"$WORK/mcap.json" \
  || fail "run.mcap does not pass the reader"
python3 - "$WORK/mcap.json" "$ID" <<'PY' || fail "the recording's alarm samples"
import json, sys
j = json.load(open(sys.argv[1])); aid = sys.argv[2]
alarms = [a for a in j["dump"].get("despin_Alarm", []) if a["alarm_id"] == aid]
states = [a["state"] for a in alarms]  # 0 RAISED, 1 ACKNOWLEDGED, 2 CLEARED
assert states.count(1) == 1, f"{aid}: recorded states {states}, expected one ACKNOWLEDGED"
i = states.index(1)
k = alarms[i]  # the occurrence acknowledged: its RAISED sample before, its CLEARED after
r = next(a for a in reversed(alarms[:i]) if a["state"] == 0 and a["raised_utc_ns"] == k["raised_utc_ns"])
c = next(a for a in alarms[i + 1:] if a["state"] == 2)
assert r["level"] == 2 and r["rule"] == "service_silent" and r["subject"] == "despin-tracer", r
assert r["limit"] == 0.5 and r["value"] > 0.5 and r["unit"] == "s", r
assert k["acknowledged_by"] == "alice" and int(k["acknowledged_utc_ns"]) >= int(r["raised_utc_ns"]) > 0, k
assert c["acknowledged_by"] == "alice" and int(c["cleared_utc_ns"]) >= int(k["acknowledged_utc_ns"]), c
assert int(r["seq"]) < int(k["seq"]) < int(c["seq"]), [a["seq"] for a in alarms]
acts = [a for a in j["dump"].get("despin_OperatorAction", []) if a["kind"] == 1]
got = [(a["alarm_id"], a["operator_name"], a["accepted"]) for a in acts]
assert got == [(aid, "alice", True), (aid, "bob", False)], got
assert "acknowledged already" in acts[1]["reason"], acts[1]
print(f"recorded: {aid} RAISED seq {r['seq']} (silent {r['value']:.2f} s > {r['limit']} s), ACKNOWLEDGED by alice, CLEARED; "
      f"{len(j['dump']['despin_Alarm'])} Alarm samples in all")
PY
python3 - "$WORK/console.json" <<'PY' || fail "console counters"
import json, sys
a = json.loads(open(sys.argv[1]).read().strip().splitlines()[-1])["alarms"]
assert a["acknowledged"] == 1 and a["refused"] == 1 and a["unauthorized"] == 2 and a["malformed"] == 1, a
PY
echo "console alarms: $(cat "$WORK/page.json")"
