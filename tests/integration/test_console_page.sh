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

# A frozen service (SIGSTOP) is flagged on the page; the run resumes after SIGCONT.
start_page_run_and_freeze_tracer check-page.mjs $N "http://127.0.0.1:$port/" "$WORK/run" "$WORK/done" \
  "$SHOTS/console" "$WORK"
for _ in $(seq 300); do [[ -e "$WORK/alarm-seen" ]] && break; kill -0 $PAGE 2>/dev/null || break; sleep 0.1; done
kill -CONT "$TRACER"
[[ -e "$WORK/alarm-seen" ]] || { cat "$WORK/page.json" "$WORK/page.err" >&2; fail "the frozen tracer was not flagged"; }
wait $RUN || { cat "$WORK/run.err" >&2; fail "the run did not survive the frozen tracer"; }
touch "$WORK/done"
wait $PAGE || { cat "$WORK/page.json" "$WORK/page.err" >&2; fail "the page's plots differ from pulses.csv"; }
kill -TERM "$CONSOLE"
wait_pid "$CONSOLE" 10
echo "console page: $(cat "$WORK/page.json")"
