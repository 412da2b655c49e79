#!/usr/bin/env bash
# The derived Foxglove channels (docs/console.md, "Derived channels") of a distributed lockstep
# run that is also recorded: a @foxglove/ws-protocol client (tests/console/check-derived.mjs)
# connected before the run finds FrameTransform, SceneUpdate (mesh, pulse marks) and Log
# advertised with @foxglove/schemas' JSON Schemas, every message valid, the FrameTransforms equal
# to the TwinStates' q_BN, the mesh's triangle count the loaded mesh's, the aims the
# AimCommands'; the recording has the same channels with the same messages; a client joining
# once the console's history has expired still gets the mesh (latched). Then the recording is
# played back with pause, seek and rate (tests/console/check-playback.mjs) and the page's views
# checked in headless Chromium (tests/console/check-views.mjs).

source "$(dirname "$0")/lib.sh"
: "${DESPIN_CONSOLE_NODE:?ctest sets DESPIN_CONSOLE_NODE (node and tests/console/node_modules)}"
N=40
mesh="$(sed -n 's/^ *mesh_path: *"\(.*\)".*/\1/p' "$SCENARIO" | head -1)"
[[ "$mesh" = /* ]] || mesh="$(dirname "$SCENARIO")/$mesh"
triangles="$("$BIN/despin" inspect-mesh "$mesh" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["triangle_count"])')"
[[ "$triangles" -gt 0 ]] || fail "despin inspect-mesh gave no triangle count for $mesh"

# A 1 s history: the client below subscribes before the run (live samples need no history), and a
# client joining 2 s after the run must still get the latched mesh, and nothing else.
start_console console --history 1 --token-file "$WORK/console.token"
port=$CONSOLE_PORT

$DESPIN_CONSOLE_NODE "$SRC/tests/console/check-derived.mjs" "ws://127.0.0.1:$port/" "$WORK/run/run.mcap" "$WORK/done" \
  "$triangles" >"$WORK/derived.json" 2>"$WORK/derived.err" &
CHECK=$!
PIDS+=("$CHECK")
for _ in $(seq 200); do grep -q "waiting for the run" "$WORK/derived.err" && break; kill -0 $CHECK 2>/dev/null || break; sleep 0.1; done
grep -q "waiting for the run" "$WORK/derived.err" || { cat "$WORK/derived.json" "$WORK/derived.err" >&2; fail "the client did not subscribe"; }

"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/run" --mode distributed --insecure \
  --pacing lockstep --console-attached >/dev/null
touch "$WORK/done"
wait $CHECK || { cat "$WORK/derived.json" "$WORK/derived.err" >&2; fail "derived channels wrong"; }
sleep 2
$DESPIN_CONSOLE_NODE "$SRC/tests/console/check-late-mesh.mjs" "ws://127.0.0.1:$port/" "$triangles" >"$WORK/late.out" \
  || { cat "$WORK/late.out" >&2; fail "a late client got no mesh"; }
kill -TERM "$CONSOLE"
wait_pid "$CONSOLE" 10
python3 - "$WORK/derived.json" "$WORK/console.json" $N "$triangles" <<'PY'
import json, sys
d, c, n, tri = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), int(sys.argv[3]), int(sys.argv[4])
for where in ("live", "recording"):
    assert d[where]["frames"] == n + 1 and d[where]["pulses"] == n and d[where]["triangles"] == tri, d
assert d["live"]["aimed"] > 0, d
assert c["dropped"] == 0 and c["derived_published"] > 0, c
print(f"derived channels: {d['live']['frames']} FrameTransforms = TwinStates' q_BN, mesh {tri} triangles, "
      f"{d['live']['pulses']} pulse scenes ({d['live']['aimed']} aimed), {d['live']['logs']} log events; recording identical")
PY

# Playback of the recording: play, pause, seek and rate through the protocol's parameters
# (tests/console/check-playback.mjs): after a seek the data are the recording's from there.
start_console pb --mcap "$WORK/run/run.mcap" --paused
PB=$CONSOLE pbport=$CONSOLE_PORT
$DESPIN_CONSOLE_NODE "$SRC/tests/console/check-playback.mjs" "ws://127.0.0.1:$pbport/" "$WORK/run/run.mcap" || fail "playback control"
# The page on the same console (its history: the recording from the last seek on): the
# laser's-eye view at the last FrameTransform with every aim, the forecast panel, the
# playback bar's pause (tests/console/check-views.mjs; screenshots to $DESPIN_CONSOLE_SHOTS).
if [[ -x /usr/bin/chromium ]]; then
  $DESPIN_CONSOLE_NODE "$SRC/tests/console/check-views.mjs" "http://127.0.0.1:$pbport/" "$WORK/run/run.mcap" \
    "${DESPIN_CONSOLE_SHOTS:-$WORK}/console" || fail "the page's laser's-eye, forecast or playback view"
else
  echo "integration_console_derived: /usr/bin/chromium missing, the page's views not checked" >&2
fi
kill -TERM "$PB"
wait_pid "$PB" 10
