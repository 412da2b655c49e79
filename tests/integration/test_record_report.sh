#!/usr/bin/env bash
# The distributed run records every topic into OUT/run.mcap (Cyclone DDS recorder, raw CDR):
# nothing is lost (one TwinState per pulse period plus the final one, one AimCommand and one
# PulseResult per pulse), the independent Node.js reader decodes every message when it is
# installed, and `despin report` rebuilds pulses.csv from the file bit for bit.
# despin-recorder --ready-fd says when its participant and readers are up, and refuses a closed descriptor.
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

# --ready-fd (how an insecure `despin run` knows the recorder is up before its own participant
# exists): one line once the participant and the readers are up, then the descriptor closed;
# a descriptor that is not open is refused with its name, before any file is made.
python3 - "$BIN/despin-recorder" "$WORK" <<'PY' || fail "despin-recorder --ready-fd"
import os, select, signal, subprocess, sys
recorder, work = sys.argv[1:3]
r, w = os.pipe()
p = subprocess.Popen([recorder, "-o", work + "/ready.mcap", "--ready-fd", str(w)], pass_fds=(w,),
                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
os.close(w)
assert select.select([r], [], [], 30)[0], "no readiness line within 30 s"
assert os.read(r, 64) == b"ready\n"
assert os.read(r, 64) == b"", "the recorder kept its end of the readiness pipe open"
p.send_signal(signal.SIGINT)
assert p.wait(10) == 0
bad = subprocess.run([recorder, "-o", work + "/bad.mcap", "--ready-fd", "57"], capture_output=True, text=True, timeout=30)
assert bad.returncode != 0 and "--ready-fd 57 is not an open file descriptor" in bad.stderr, (bad.returncode, bad.stderr)
assert not os.path.exists(work + "/bad.mcap"), "a refused recorder made its file"
print("despin-recorder --ready-fd: ready line, then closed; a closed descriptor refused")
PY
