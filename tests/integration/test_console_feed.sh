#!/usr/bin/env bash
# despin-console's Foxglove WebSocket feed during a distributed lockstep run that is also
# recorded: a Foxglove client (tests/console/check-feed.mjs, @foxglove/ws-protocol) connected
# before the run sees every topic advertised with its omgidl schema, and every payload it
# receives is byte-identical to the recorder's MCAP message of the same run, in order
# (--console-attached: the services wait for the console's readers as for the recorder's).
# Then `despin run --console` starts a console of its own, prints its URL and reports what it
# forwarded in summary.json.
source "$(dirname "$0")/lib.sh"
: "${DESPIN_CONSOLE_NODE:?ctest sets DESPIN_CONSOLE_NODE (node and tests/console/node_modules)}"
N=40
start_console console --token-file "$WORK/console.token"
port=$CONSOLE_PORT

# Bad input to the running console is refused with a status and costs it nothing (its run
# below must still be forwarded completely).
python3 - "$port" <<'PY' || fail "despin-console did not refuse bad HTTP/WebSocket input as expected"
import socket, sys
port = int(sys.argv[1])
def status(raw):
    s = socket.create_connection(("127.0.0.1", port), timeout=5)
    s.sendall(raw)
    line = s.recv(4096).split(b"\r\n")[0]
    s.close()
    return int(line.split()[1]) if line.startswith(b"HTTP/1.1") else line
assert status(b"GET /../../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n") == 404
assert status(b"GET / HTTP/1.1\r\nHost: x\r\nX: " + b"a" * 20000 + b"\r\n\r\n") == 431
assert status(b"GET / HTTP/1.1\r\nHost: x\r\nConnection: Upgrade\r\nUpgrade: websocket\r\nSec-WebSocket-Version: 13\r\n"
              b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n\r\n") == 400
s = socket.create_connection(("127.0.0.1", port), timeout=5)  # a valid upgrade, then garbage frames
s.sendall(b"GET / HTTP/1.1\r\nHost: x\r\nConnection: Upgrade\r\nUpgrade: websocket\r\nSec-WebSocket-Version: 13\r\n"
          b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n")
assert s.recv(4096).startswith(b"HTTP/1.1 101")
s.sendall(b"\x83\x05hello" + bytes(range(256)) * 4)
s.close()
PY

$DESPIN_CONSOLE_NODE "$SRC/tests/console/check-feed.mjs" "ws://127.0.0.1:$port/" "$WORK/run/run.mcap" "$WORK/done" \
  >"$WORK/feed.json" 2>"$WORK/feed.err" &
FEED=$!
PIDS+=("$FEED")
for _ in $(seq 200); do grep -q "waiting for the run" "$WORK/feed.err" && break; kill -0 $FEED 2>/dev/null || break; sleep 0.1; done
grep -q "waiting for the run" "$WORK/feed.err" || { cat "$WORK/feed.json" "$WORK/feed.err" >&2; fail "the client did not subscribe"; }

"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/run" --mode distributed --insecure \
  --pacing lockstep --console-attached >/dev/null
touch "$WORK/done"
wait $FEED || { cat "$WORK/feed.json" "$WORK/feed.err" >&2; fail "live feed differs from the recording"; }
kill -TERM "$CONSOLE"
wait_pid "$CONSOLE" 10
python3 - "$WORK/console.json" "$WORK/feed.json" $N <<'PY'
import json, sys
console, feed, n = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), int(sys.argv[3])
assert console["dropped"] == 0, f"console dropped {console['dropped']} frames"
f = feed["forwarded"]
assert f["despin_PulseResult"] == n and f["despin_AimCommand"] == n, f
assert f["despin_TwinState"] == n + 1, f
print(f"console feed: {feed['channels']} channels, {sum(f.values())} messages identical to the recording")
PY

# --mcap: the same recording served through the same protocol (as fast as possible, so the
# client gets it from the history): what it receives is again the recording.
"$BIN/despin-console" --mcap "$WORK/run/run.mcap" --rate 0 --port 0 >"$WORK/playback.json" 2>"$WORK/playback.err" &
PLAYBACK=$!
PIDS+=("$PLAYBACK")
for _ in $(seq 100); do grep -q "operator page" "$WORK/playback.err" && break; sleep 0.1; done
pport="$(sed -n 's|.*ws://127.0.0.1:\([0-9]*\)/.*|\1|p' "$WORK/playback.err")"
[[ -n "$pport" ]] || { cat "$WORK/playback.err" >&2; fail "despin-console --mcap did not start"; }
$DESPIN_CONSOLE_NODE "$SRC/tests/console/check-feed.mjs" "ws://127.0.0.1:$pport/" "$WORK/run/run.mcap" "$WORK/done" \
  >"$WORK/playback-feed.json" 2>"$WORK/playback-feed.err" || { cat "$WORK/playback-feed.json" >&2; fail "--mcap feed differs from the file"; }
kill -TERM "$PLAYBACK"
wait_pid "$PLAYBACK" 10
echo "despin-console --mcap: $(cat "$WORK/playback-feed.json")"

# The front door: despin run --console starts the console, which sees the whole run.
free_port="$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
M=10
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $M --no-plots --out "$WORK/run2" --mode distributed --insecure \
  --pacing lockstep --no-record --console --console-port "$free_port" >/dev/null 2>"$WORK/run2.err"
grep -q "operator console http://127.0.0.1:$free_port/" "$WORK/run2.err" || { cat "$WORK/run2.err" >&2; fail "no console URL printed"; }
python3 - "$WORK/run2/summary.json" $M <<'PY'
import json, sys
c, m = json.load(open(sys.argv[1]))["distributed"]["console"], int(sys.argv[2])
assert c["console_exited_cleanly"], c
t = c["counters"]["topics"]
# The supervisor tells it the run is stopping (SIGUSR1 with the STOP); it stops once the
# services' writers have left, and still has every last sample of theirs.
assert t["despin_TwinState"]["received"] == m + 1 and t["despin_PulseResult"]["received"] == m, t
assert t["despin_AimCommand"]["received"] == m and t["despin_PointingDisturbance"]["received"] == m, t
assert all(v["writers"] == 0 for k, v in t.items() if k in ("despin_TwinState", "despin_PulseResult")), t
print(f"despin run --console: {c['url']}, {t['despin_PulseResult']['received']} PulseResults seen")
PY

# SIGUSR1 to a console with no run on the domain: no writer to wait for, so it stops at once,
# cleanly, with its counters (the signal's default action would kill it).
start_console usr1 --token-file "$WORK/console.token"
kill -USR1 "$CONSOLE"
wait_pid "$CONSOLE" 10
wait "$CONSOLE" || fail "despin-console exited with status $? on SIGUSR1"
python3 -c 'import json, sys; json.load(open(sys.argv[1]))["topics"]' "$WORK/usr1.json" || fail "no counters after SIGUSR1"
echo "despin-console: SIGUSR1 without a run: stopped cleanly"

# --ready-fd (how `despin run --console` knows the console is up before its own participant
# exists): one line on the descriptor once the participant, the readers and the page are up,
# so the page answers at that moment; a descriptor that is not open is refused with its name.
python3 - "$BIN/despin-console" "$WORK/console.token" "$WORK/ready.err" <<'PY' || fail "despin-console --ready-fd"
import os, re, select, signal, socket, subprocess, sys
console, token, err_path = sys.argv[1:4]
r, w = os.pipe()
err = open(err_path, "w")
p = subprocess.Popen([console, "--port", "0", "--token-file", token, "--ready-fd", str(w)], pass_fds=(w,),
                     stdout=subprocess.DEVNULL, stderr=err)
os.close(w)
assert select.select([r], [], [], 30)[0], "no readiness line within 30 s"
assert os.read(r, 64) == b"ready\n"
port = int(re.search(r"ws://127\.0\.0\.1:(\d+)/", open(err_path).read()).group(1))
s = socket.create_connection(("127.0.0.1", port), timeout=5)
s.sendall(b"GET / HTTP/1.1\r\nHost: x\r\n\r\n")
assert s.recv(4096).startswith(b"HTTP/1.1 200"), "the page did not answer once ready"
s.close()
assert os.read(r, 64) == b"", "the console kept its end of the readiness pipe open"
p.send_signal(signal.SIGTERM)
assert p.wait(10) == 0
bad = subprocess.run([console, "--port", "0", "--token-file", token, "--ready-fd", "57"], capture_output=True, text=True, timeout=30)
assert bad.returncode != 0 and "--ready-fd 57 is not an open file descriptor" in bad.stderr, (bad.returncode, bad.stderr)
print("despin-console --ready-fd: ready once the page answers; a closed descriptor refused")
PY

# --below-run as an unprivileged user (an operator's laptop, not root): leaving SCHED_IDLE at the
# stop needs privilege, so the console stays idle for it instead of failing; SIGUSR2 (the run
# started) only raises nice values. It must exit 0 with its counters.
if [[ $(id -u) -eq 0 ]] && command -v runuser >/dev/null && runuser -u nobody -- test -x "$BIN/despin-console"; then
  udir="$(mktemp -d)"; chown nobody "$udir"
  runuser -u nobody -- "$BIN/despin-console" --port 0 --below-run --token-file "$udir/t" >"$WORK/nobody.json" 2>"$WORK/nobody.err" &
  UCON=$!
  PIDS+=("$UCON")
  for _ in $(seq 100); do grep -q "operator page" "$WORK/nobody.err" && break; sleep 0.1; done
  upid="$(pgrep -u nobody -f "despin-console --port 0 --below-run --token-file $udir/t" | head -1)"
  [[ -n "$upid" ]] || { cat "$WORK/nobody.err" >&2; fail "despin-console as nobody did not start"; }
  kill -USR2 "$upid"; sleep 0.3; kill -INT "$upid"
  wait "$UCON" || { cat "$WORK/nobody.err" >&2; fail "despin-console --below-run as nobody exited with status $?"; }
  python3 -c 'import json, sys; json.load(open(sys.argv[1]))["topics"]' "$WORK/nobody.json" || fail "no counters as nobody"
  rm -rf "$udir"
  echo "despin-console --below-run as nobody: SIGUSR2 then SIGINT, exit 0 with its counters"
else
  echo "despin-console --below-run as nobody: not checked (needs root, runuser and a build nobody may run)"
fi
