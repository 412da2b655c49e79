#!/usr/bin/env bash
# despin compare --until-capture picks each target's pulse source from its extrapolation
# (docs/targets.md, "The whole de-spin per target"): within --exact-below-pulses the exact cycle,
# else the model; capture.md/csv say which, and the summary the cell limit it ran under.
# In process only: no DDS (lib.sh for the work folder and cleanup).
source "$(dirname "$0")/lib.sh"
DESPIN="$BIN/despin"
# 20 s of DMSP's mission (1 000 pulses) either way.
common=(--revolutions 0.01 --until-capture --exact-windows 0 --set run.max_duration_s=20)

# 1. DMSP's extrapolation (~70 days at 0.01 revolution, ~3e8 pulses) is within 1e9: exact.
"$DESPIN" compare "$SCENARIO" "${common[@]}" --exact-below-pulses 1000000000 --out "$WORK/e" \
  >"$WORK/e.out" 2>"$WORK/e.err" || fail "exact: $(cat "$WORK/e.err")"
S="$WORK/e/dmsp-5d2-f11/summary.json"
[[ "$(json "$S" "(j['pulse_source'], j['stop_reason'], j['pulses'], 'model' in j)")" == "('exact', 'mission_time_limit', 1000, False)" ]] ||
  fail "exact run: $(json "$S" "(j['pulse_source'], j['stop_reason'], j['pulses'])")"
grep -q "^| dmsp-5d2-f11 | .* | not captured | exact | mission_time_limit | " "$WORK/e/capture.md" || fail "capture.md: $(cat "$WORK/e/capture.md")"
[[ "$(awk -F, 'NR == 2 {print $5}' "$WORK/e/capture.csv")" == exact ]] || fail "capture.csv: $(cat "$WORK/e/capture.csv")"

# 2. The default bound (200 000 pulses) leaves DMSP on the model. Its aligned start reads the tie
# cells of its offset's directions for these 20 s (docs/forecast.md "Near alignment"), well within
# a limit of 100 cells (the limit's own stop: test_forecast
# CaptureStops.ACellLimitEndsTheRunWithItsReasonAndKeepsTheCellsBuilt).
"$DESPIN" compare "$SCENARIO" "${common[@]}" --max-cells 100 --model-cache "$WORK/cache" --out "$WORK/m" \
  >"$WORK/m.out" 2>"$WORK/m.err" || fail "model: $(cat "$WORK/m.err")"
S="$WORK/m/dmsp-5d2-f11/summary.json"
[[ "$(json "$S" "(j['pulse_source'], j['stop_reason'], 1 <= j['model']['cells_built'] <= 100, j['model']['max_cells_built'])")" == "('model', 'mission_time_limit', True, 100)" ]] ||
  fail "model run: $(json "$S" "(j['pulse_source'], j['stop_reason'], j['model']['cells_built'])")"
grep -q "^| dmsp-5d2-f11 | .* | not captured | model | mission_time_limit | " "$WORK/m/capture.md" || fail "capture.md: $(cat "$WORK/m/capture.md")"
echo "compare_capture: OK"
