#!/usr/bin/env bash
# Distributed closed loop (issue 7): despin-plant (the truth: coupling 0.7, spin 20 % faster)
# beside the lockstep run of dmsp-closed-loop; the twin reads its RotationMeasurement and its
# estimator resynchronises. At the end (20 s, 1000 pulses) the twin's rate error against the
# plant's truth is below 1 % and its published coupling_scale within 5 % of 0.7. The same run
# with the plant publishing nothing keeps the 20 % error (the filter does the work).
source "$(dirname "$0")/lib.sh"
SCN="$SRC/deploy/scenarios/dmsp-closed-loop.pbtxt"
N=1000

closed_loop() {  # closed_loop NAME PLANT-FLAGS...
  local name=$1; shift
  "$BIN/despin-plant" --report "$WORK/$name.json" "$@" >"$WORK/$name.plant.out" 2>"$WORK/$name.plant.err" &
  local plant=$!
  PIDS+=("$plant")
  "$BIN/despin" run "$SCN" --pulses $N --no-plots --out "$WORK/$name" --mode distributed --pacing lockstep \
    >"$WORK/$name.out" 2>"$WORK/$name.err" || { cat "$WORK/$name.err" "$WORK/$name.plant.err" >&2; fail "$name: distributed run failed"; }
  wait_pid "$plant" 30
  [[ -s "$WORK/$name.json" ]] || { cat "$WORK/$name.plant.err" >&2; fail "$name: no plant report"; }
}

closed_loop filter
cat "$WORK/filter.json" >&2
grep "resync:" "$WORK/filter.err" >&2 || true
[[ "$(json "$WORK/filter.json" 'j["twin_seq"]')" == $N ]] || fail "the report is not of the last state"
[[ "$(json "$WORK/filter.json" 'j["measurements_published"] > 300')" == True ]] || fail "too few measurements"
[[ "$(json "$WORK/filter.json" 'j["rate_error_rel"] < 0.01')" == True ]] || fail "rate error not below 1 %"
[[ "$(json "$WORK/filter.json" 'abs(j["twin_coupling_scale"] - 0.7) < 0.035')" == True ]] || fail "k not within 5 % of 0.7"

closed_loop blind --no-sensors
[[ "$(json "$WORK/blind.json" 'j["measurements_published"]')" == 0 ]] || fail "blind plant published measurements"
[[ "$(json "$WORK/blind.json" 'j["rate_error_rel"] > 0.16')" == True ]] || fail "without measurements the error did not stay"
[[ "$(json "$WORK/blind.json" 'j["twin_coupling_scale"]')" == 1.0 ]] || fail "k moved without measurements"
echo "closed loop: rate error $(json "$WORK/filter.json" 'j["rate_error_rel"]'), k $(json "$WORK/filter.json" 'j["twin_coupling_scale"]'); blind: rate error $(json "$WORK/blind.json" 'j["rate_error_rel"]')"
