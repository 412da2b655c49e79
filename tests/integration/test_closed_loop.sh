#!/usr/bin/env bash
# Distributed closed loop (docs/resync.md): the supervisor starts despin-plant beside the four
# services for a scenario with a resync block (the topology's closed-loop launch rule); the
# twin reads its RotationMeasurement and resynchronises. At the end (20 s, 1000 pulses)
# resync.csv, written by the distributed run as by the in-process one, shows the twin's rate
# error against the plant's truth below 1 % and its k̂ within 5 % of 0.7; pulses.csv is the
# truth's, one row per pulse. The same run with the sensors off keeps the 20 % error. kill -9 of
# despin-plant mid-run (it cannot be restarted: its truth is not checkpointed, docs/faults.md):
# the run fails at once naming the plant, its pid, the signal and the seq, and writes what ran
# marked incomplete.
source "$(dirname "$0")/lib.sh"
SCN="$SRC/deploy/scenarios/dmsp-closed-loop.pbtxt"
N=1000

closed_loop() {  # closed_loop NAME [--set ...]
  local name=$1; shift
  "$BIN/despin" run "$SCN" --pulses $N --out "$WORK/$name" --mode distributed --insecure --pacing lockstep --no-record "$@" \
    >"$WORK/$name.out" 2>"$WORK/$name.err" || { cat "$WORK/$name.err" >&2; fail "$name: distributed run failed"; }
  grep -q "despin-plant" "$WORK/$name.err" || fail "$name: the supervisor did not start despin-plant"
  [[ -s "$WORK/$name/resync.csv" ]] || fail "$name: no resync.csv"
  [[ "$(($(wc -l <"$WORK/$name/resync.csv") - 1))" == $N ]] || fail "$name: resync.csv does not have $N rows"
  [[ "$(($(wc -l <"$WORK/$name/pulses.csv") - 1))" == $N ]] || fail "$name: pulses.csv does not have $N rows"
}
last() {  # last NAME COLUMN: the resync.csv value of the last row
  python3 - "$WORK/$1/resync.csv" "$2" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(rows[-1][sys.argv[2]])
PY
}

closed_loop filter
[[ -s "$WORK/filter/resync_rate_error.png" && -s "$WORK/filter/resync_k.png" ]] || fail "no convergence plots"
python3 - "$WORK/filter/resync.csv" <<'PY' || fail "the filter did not converge"
import csv, sys
last = list(csv.DictReader(open(sys.argv[1])))[-1]
assert float(last["rate_error_rel"]) < 0.01, last["rate_error_rel"]
assert abs(float(last["coupling_scale"]) - 0.7) < 0.035, last["coupling_scale"]
assert float(last["coupling_scale_sigma"]) > 0, last["coupling_scale_sigma"]
PY
[[ "$(json "$WORK/filter/summary.json" 'j["resync"]["true_coupling_scale"]')" == 0.7 ]] || fail "summary resync block"

closed_loop blind --set resync.rate.rate_hz=0 --set resync.attitude.rate_hz=0
python3 - "$WORK/blind/resync.csv" <<'PY' || fail "without measurements the error did not stay"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert float(rows[-1]["rate_error_rel"]) > 0.16, rows[-1]["rate_error_rel"]
assert float(rows[-1]["coupling_scale"]) == 1.0, rows[-1]["coupling_scale"]
assert sum(int(r["measurements"]) for r in rows) == 0
PY
# kill -9 of the plant: the supervisor names it and the run fails with what ran, marked incomplete.
rm -f "$WORK/services.pid"
"$BIN/despin" run "$SCN" --pulses 50000 --out "$WORK/plant_killed" --mode distributed --insecure --pacing lockstep --no-record \
  --pid-file "$WORK/services.pid" >"$WORK/plant_killed.out" 2>"$WORK/plant_killed.err" &
sup=$!
PIDS+=("$sup")
wait_started "$WORK/plant_killed.err" 60
plant=$(awk '$1 == "despin-plant" {print $2}' "$WORK/services.pid")
[[ -n "$plant" ]] || fail "no despin-plant in the pid file"
sleep 1
kill -0 "$sup" 2>/dev/null || fail "the closed-loop run ended before the plant could be killed"
kill -9 "$plant"
rc=0; wait "$sup" || rc=$?
[[ $rc -eq 1 ]] || { cat "$WORK/plant_killed.err" >&2; fail "plant killed: the run exited $rc, expected 1"; }
grep -q "despin-plant (pid $plant) killed by signal 9 (Killed) during the run at seq [0-9]*" "$WORK/plant_killed.err" ||
  { cat "$WORK/plant_killed.err" >&2; fail "plant killed: the supervisor did not name it"; }
[[ "$(json "$WORK/plant_killed/summary.json" 'j["complete"]')" == False ]] || fail "plant killed: summary.json not marked incomplete"
echo "plant killed: $(grep -o 'despin-plant (pid [0-9]*) killed by signal 9 (Killed) during the run at seq [0-9]*' "$WORK/plant_killed.err")"
echo "closed loop: rate error $(last filter rate_error_rel), k $(last filter coupling_scale); blind: rate error $(last blind rate_error_rel)"
