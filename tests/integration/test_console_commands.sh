#!/usr/bin/env bash
# The operator's commands through despin-console (docs/console.md, "Commands"): the token
# file, 401 without the token, GET /api/run, and two distributed lockstep runs commanded from
# the page in headless Debian Chromium (tests/console/check-commands.mjs):
#   run 1: PAUSE (twin PAUSED, pulses_applied frozen 2 s), 401s and a refused PAUSE on the
#          page, RESUME: pulses.csv identical to the uncommanded in-process run;
#   run 2: HOLD FIRE then RELEASE FIRE (one block of held pulses, counted in summary.json,
#          zero energy fired, identical to the uncommanded run before it), PAUSE, then STOP
#          from the page: the run ends cleanly (exit 0, "complete": false, "stop_reason":
#          "operator_stop").
# Every accepted and refused command is an OperatorAction sample in the run's recording (run
# 1's also has the refusal sent before it started; run 2's only its own five).
source "$(dirname "$0")/lib.sh"
: "${DESPIN_CONSOLE_NODE:?ctest sets DESPIN_CONSOLE_NODE (node and tests/console/node_modules)}"
[[ -s "$SRC/services/console/page/vendor/despin-deps.js" ]] || fail "no page bundle: run deploy/install-deps.sh"
SHOTS="${DESPIN_CONSOLE_SHOTS:-$WORK}"
N=4000      # run 1, resumed to its end and compared whole: its PAUSE comes 1 s into the run (9 s at full speed)
N2=50000    # run 2, which the page stops: far more than its commands' few seconds at any speed
TOKEN="$WORK/console.token"

# A token file others may read is refused at start, with its mode.
install -m 0644 /dev/null "$WORK/open.token" && echo 0123456789abcdef0123 >"$WORK/open.token"
if "$BIN/despin-console" --port 0 --token-file "$WORK/open.token" --duration 5 >/dev/null 2>"$WORK/open.err"; then
  fail "a 0644 token file was accepted"
fi
grep -q "mode 0644 lets others read or write it; allowed: 0600" "$WORK/open.err" || { cat "$WORK/open.err" >&2; fail "no mode message"; }

"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/ref" --mode inproc >/dev/null 2>"$WORK/ref.err" \
  || { cat "$WORK/ref.err" >&2; fail "in-process reference run"; }

start_console console --token-file "$TOKEN"
port=$CONSOLE_PORT
grep -q "command token in $TOKEN (made now, mode 0600" "$WORK/console.err" || { cat "$WORK/console.err" >&2; fail "token path not printed"; }
[[ "$(stat -c %a "$TOKEN")" == 600 ]] || fail "token file mode $(stat -c %a "$TOKEN")"
api="http://127.0.0.1:$port/api/command"
code() { curl -s -o "$WORK/answer.json" -w '%{http_code}' "$@"; }
[[ "$(code -X POST -d '{"command":"PAUSE","operator":"x"}' "$api")" == 401 ]] || fail "no token: not 401"
curl -s -D - -o /dev/null -X POST -d '{}' "$api" | grep -qi '^WWW-Authenticate: Bearer' || fail "401 without WWW-Authenticate"
[[ "$(code -X POST -H 'Authorization: Bearer wrong' -d '{"command":"PAUSE","operator":"x"}' "$api")" == 401 ]] || fail "wrong token: not 401"
[[ "$(code "$api")" == 405 ]] || fail "GET /api/command: not 405"
auth="Authorization: Bearer $(cat "$TOKEN")"
[[ "$(code -X POST -H "$auth" -d '{"command":"FIRE","operator":"x"}' "$api")" == 400 ]] || fail "unknown command: not 400"
[[ "$(code -X POST -H "$auth" -d '{"command":"PAUSE","operator":"x"}' "$api")" == 409 ]] || fail "no run: not 409"
grep -q "no run is going on" "$WORK/answer.json" || fail "409 without the reason: $(cat "$WORK/answer.json")"
# GET /api/run: where the run is, for scripts, without the token; nothing yet.
[[ "$(code "http://127.0.0.1:$port/api/run")" == 200 ]] || fail "GET /api/run: not 200"
[[ "$(json "$WORK/answer.json" 'j["state"], j["twin"], j["services"]')" == "none None {}" ]] \
  || fail "GET /api/run before any run: $(cat "$WORK/answer.json")"
[[ "$(code -X POST -H "$auth" -d '{}' "http://127.0.0.1:$port/api/run")" == 405 ]] || fail "POST /api/run: not 405"

$DESPIN_CONSOLE_NODE "$SRC/tests/console/check-commands.mjs" "http://127.0.0.1:$port/" "$TOKEN" "$WORK" "$SHOTS/console" \
  >"$WORK/page.json" 2>"$WORK/page.err" &
PAGE=$!
PIDS+=("$PAGE")
for _ in $(seq 300); do grep -q "page live" "$WORK/page.err" && break; kill -0 $PAGE 2>/dev/null || break; sleep 0.1; done
grep -q "page live" "$WORK/page.err" || { cat "$WORK/page.json" "$WORK/page.err" >&2; fail "the page did not go live"; }

run() {  # run NAME PULSES: a distributed lockstep run with the console attached, commanded by the page script
  "$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses "$2" --no-plots --out "$WORK/$1" --mode distributed --insecure \
    --pacing lockstep --console-attached >/dev/null 2>"$WORK/$1.err" &
  local pid=$!
  PIDS+=("$pid")
  wait_started "$WORK/$1.err" 120
  touch "$WORK/$1-started"
  wait $pid || { cat "$WORK/$1.err" "$WORK/page.json" "$WORK/page.err" >&2; fail "$1 failed"; }
  [[ -e "$WORK/$1-commanded" ]] || { cat "$WORK/$1.err" "$WORK/page.json" "$WORK/page.err" >&2; fail "$1 ended before it was commanded"; }
}
run run1 $N
cmp "$WORK/ref/pulses.csv" "$WORK/run1/pulses.csv" || fail "run 1 (paused, resumed): pulses.csv differs from the uncommanded run"
# The console's commands are the topology's: nobody refused them as an unexpected writer.
[[ "$(json "$WORK/run1/summary.json" 'j["distributed"]["rejected_samples"], j["distributed"]["operator"]')" \
   == "{} {'commands': 2, 'stopped': False}" ]] || fail "run 1: $(json "$WORK/run1/summary.json" 'j["distributed"]')"
run run2 $N2
wait $PAGE || { cat "$WORK/page.json" "$WORK/page.err" >&2; fail "the page's commands"; }
grep -q "stopped by the operator (despin-console)" "$WORK/run2.err" || { cat "$WORK/run2.err" >&2; fail "no operator stop said"; }
! grep -Eq "killing|did not stop|FAIL" "$WORK/run2.err" || { cat "$WORK/run2.err" >&2; fail "run 2 did not stop cleanly"; }
[[ "$(json "$WORK/run2/summary.json" 'j["complete"], j["stop_reason"], j["distributed"]["rejected_samples"], j["distributed"]["operator"]')" \
   == "False operator_stop {} {'commands': 4, 'stopped': True}" ]] || fail "run 2 summary: $(cat "$WORK/run2/summary.json")"
python3 - "$WORK/ref/pulses.csv" "$WORK/run2/pulses.csv" "$WORK/run2/summary.json" "$N2" <<'PY' || fail "run 2's held pulses"
import csv, json, sys
ref, run = ([r for r in csv.DictReader(open(p))] for p in sys.argv[1:3])
summary, n = json.load(open(sys.argv[3])), int(sys.argv[4])
assert 0 < len(run) < n, f"{len(run)} pulses: not stopped early"
# The operator's hold is judged against the uncommanded run, which covers its first len(ref) pulses.
held = [i for i, r in enumerate(run) if r["held"] == "1" and (i >= len(ref) or ref[i]["held"] == "0")]
assert held, "no pulse held by the operator"
assert held[-1] < len(ref), f"held pulses {held[0]}..{held[-1]} past the uncommanded run's {len(ref)}: HOLD FIRE came late"
assert held == list(range(held[0], held[-1] + 1)), f"held pulses not one block: {held}"
assert run[:held[0]] == ref[:held[0]], "before the HOLD FIRE the run differs from the uncommanded one"
assert all(float(run[i]["energy_fired_J"]) == 0.0 for i in held), "a held pulse fired energy"
assert summary["pulses_held"] == sum(r["held"] == "1" for r in run), "summary pulses_held is not the held rows"
print(json.dumps({"pulses": len(run), "held_by_operator": len(held), "held_from_seq": run[held[0]]["seq"]}))
PY
if [[ -n "${DESPIN_NODE_CHECK:-}" ]]; then  # the OperatorAction samples are in each recording
  $DESPIN_NODE_CHECK "$WORK/run1/run.mcap" --expect despin_OperatorAction=4 >/dev/null || fail "run 1's recording: OperatorAction"
  $DESPIN_NODE_CHECK "$WORK/run2/run.mcap" --expect despin_OperatorAction=5 >/dev/null || fail "run 2's recording: OperatorAction"
fi
kill -TERM "$CONSOLE"
wait_pid "$CONSOLE" 10
[[ "$(json "$WORK/console.json" 'j["commands"] == {"accepted": 6, "refused": 3, "unauthorized": 5, "malformed": 1}')" == True ]] \
  || fail "console command counters: $(json "$WORK/console.json" 'j["commands"]')"
echo "console commands: $(cat "$WORK/page.json")"
