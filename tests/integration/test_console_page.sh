#!/usr/bin/env bash
# despin-console's operator page in headless Debian Chromium (tests/console/check-page.mjs,
# puppeteer-core) during a distributed lockstep run: the page is served by the console from
# its local npm packages, decodes the live CDR itself, and what its uPlot charts hold equals
# the run's pulses.csv; a service frozen with SIGSTOP is flagged silent on the page. Screenshots go to $DESPIN_CONSOLE_SHOTS (docs/img to refresh the
# docs' pictures) or the work folder.
source "$(dirname "$0")/lib.sh"
: "${DESPIN_CONSOLE_NODE:?ctest sets DESPIN_CONSOLE_NODE (node and tests/console/node_modules)}"
[[ -s "$SRC/services/console/page/vendor/despin-deps.js" ]] || fail "no page bundle: run deploy/install-deps.sh"
SHOTS="${DESPIN_CONSOLE_SHOTS:-$WORK}"
N=1500  # long enough to freeze a service in the middle
start_console console --token-file "$WORK/console.token"
port=$CONSOLE_PORT

$DESPIN_CONSOLE_NODE "$SRC/tests/console/check-page.mjs" "http://127.0.0.1:$port/" "$WORK/run" "$WORK/done" \
  "$SHOTS/console" "$WORK" >"$WORK/page.json" 2>"$WORK/page.err" &
PAGE=$!
PIDS+=("$PAGE")
for _ in $(seq 300); do grep -q "page live" "$WORK/page.err" && break; kill -0 $PAGE 2>/dev/null || break; sleep 0.1; done
grep -q "page live" "$WORK/page.err" || { cat "$WORK/page.json" "$WORK/page.err" >&2; fail "the page did not go live"; }

"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/run" --mode distributed --insecure \
  --pacing lockstep --console-attached --pid-file "$WORK/services.pid" >/dev/null 2>"$WORK/run.err" &
RUN=$!
PIDS+=("$RUN")
# A frozen service (SIGSTOP) is flagged on the page; the run resumes after SIGCONT.
for _ in $(seq 600); do [[ -e "$WORK/freeze-now" ]] && break; kill -0 $PAGE 2>/dev/null || break; sleep 0.1; done
[[ -e "$WORK/freeze-now" ]] || { cat "$WORK/page.json" "$WORK/page.err" >&2; fail "the page drew no pulses"; }
tracer="$(awk '$1 == "despin-tracer" {print $2}' "$WORK/services.pid")"
[[ -n "$tracer" ]] || fail "no despin-tracer in the pid file"
kill -STOP "$tracer"
for _ in $(seq 300); do [[ -e "$WORK/alarm-seen" ]] && break; kill -0 $PAGE 2>/dev/null || break; sleep 0.1; done
kill -CONT "$tracer"
[[ -e "$WORK/alarm-seen" ]] || { cat "$WORK/page.json" "$WORK/page.err" >&2; fail "the frozen tracer was not flagged"; }
wait $RUN || { cat "$WORK/run.err" >&2; fail "the run did not survive the frozen tracer"; }
touch "$WORK/done"
wait $PAGE || { cat "$WORK/page.json" "$WORK/page.err" >&2; fail "the page's plots differ from pulses.csv"; }
kill -TERM "$CONSOLE"
wait_pid "$CONSOLE" 10
echo "console page: $(cat "$WORK/page.json")"
