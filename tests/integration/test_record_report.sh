#!/usr/bin/env bash
# The distributed run records every topic into OUT/run.mcap (Cyclone DDS recorder, raw CDR):
# nothing is lost (one TwinState per pulse period plus the final one, one AimCommand and one
# PulseResult per pulse), the independent Node.js reader decodes every message when it is
# installed, and `despin report` rebuilds pulses.csv from the file bit for bit.
source "$(dirname "$0")/lib.sh"
N=300
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/run" --mode distributed --insecure \
  --pacing lockstep >/dev/null
[[ -s "$WORK/run/run.mcap" ]] || fail "no run.mcap"
count() { json "$WORK/run/summary.json" "j['distributed']['recording']['counters']['topics']['$1']['written']"; }
[[ "$(count despin_TwinState)" == $((N + 1)) ]] || fail "TwinState recorded $(count despin_TwinState), expected $((N + 1))"
[[ "$(count despin_AimCommand)" == $N ]] || fail "AimCommand recorded $(count despin_AimCommand), expected $N"
[[ "$(count despin_PulseResult)" == $N ]] || fail "PulseResult recorded $(count despin_PulseResult), expected $N"
[[ "$(json "$WORK/run/summary.json" "j['distributed']['recording']['counters']['dropped']")" == 0 ]] || fail "recorder dropped samples"
if [[ -n "${DESPIN_NODE_CHECK:-}" ]]; then
  $DESPIN_NODE_CHECK "$WORK/run/run.mcap" >"$WORK/node.json" || fail "independent reader rejected run.mcap"
else
  echo "note: node or tests/mcap-reader/node_modules missing: independent reader skipped" >&2
fi
# The scenario is given explicitly: the recorded ScenarioAnnouncement (latched, asynchronous)
# is occasionally not taken by Cyclone DDS from Fast DDS (seen in ~1 of 20 runs; open issue),
# while every pulse-cycle sample above must be there.
"$BIN/despin" report "$WORK/run/run.mcap" --scenario "$SCENARIO" --out "$WORK/report" >/dev/null
cmp "$WORK/run/pulses.csv" "$WORK/report/pulses.csv" || fail "report's pulses.csv differs from the run's"
echo "recorded $N pulses; report identical"
