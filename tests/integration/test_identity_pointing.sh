#!/usr/bin/env bash
# With the beam-steering model on (bias, resolution, slew limit, range error), the distributed
# tracer fires through the same FiringChain as the in-process run: pulses.csv stays identical.
source "$(dirname "$0")/lib.sh"
N=300
POINTING=(--set pointing.bias_1_urad=30 --set pointing.bias_2_urad=-20 --set pointing.resolution_urad=15
          --set pointing.max_slew_urad=2000 --set pointing.range_error_m=2)
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" "${POINTING[@]}" --pulses $N --no-plots --out "$WORK/inproc" \
  --mode inproc >/dev/null
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" "${POINTING[@]}" --pulses $N --no-plots --out "$WORK/dist" \
  --mode distributed --insecure --pacing lockstep >/dev/null
cmp "$WORK/inproc/pulses.csv" "$WORK/dist/pulses.csv" || fail "pulses.csv differ with the pointing model on"
# The model is really on: the same run without it differs.
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/plain" --mode inproc >/dev/null
if cmp -s "$WORK/plain/pulses.csv" "$WORK/inproc/pulses.csv"; then fail "pointing model had no effect"; fi
echo "identical with the pointing model: $N pulses"
