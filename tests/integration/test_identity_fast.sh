#!/usr/bin/env bash
# The fast pulse cycle (docs/performance.md) keeps the identity of distributed lockstep and
# in-process runs: the same scenario options reach the despin-optimiser and despin-tracer
# services through the scenario, so pulses.csv is bit-identical (400 pulses, jitter on).
source "$(dirname "$0")/lib.sh"
N=400
FAST=(--set optimiser.map_packets=true --set optimiser.candidate_rays=500
      --set laser.ray_sampling=RAY_SAMPLING_EQUAL_ENERGY --set laser.rays_per_pulse=1000)
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" "${FAST[@]}" --pulses $N --no-plots --out "$WORK/inproc" \
  --mode inproc >/dev/null
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" "${FAST[@]}" --pulses $N --no-plots --out "$WORK/dist" \
  --mode distributed --insecure --pacing lockstep >/dev/null
rows=$(($(wc -l <"$WORK/dist/pulses.csv") - 1))
[[ $rows -eq $N ]] || fail "distributed pulses.csv has $rows rows, expected $N"
cmp "$WORK/inproc/pulses.csv" "$WORK/dist/pulses.csv" || fail "pulses.csv differ"
same_summary "$WORK/inproc/summary.json" "$WORK/dist/summary.json" || fail "summary figures differ"
# The options took effect: the same run with the reference cycle is not byte-identical.
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/ref" --mode inproc >/dev/null
if cmp -s "$WORK/inproc/pulses.csv" "$WORK/ref/pulses.csv"; then fail "fast options had no effect"; fi
echo "identical: $N pulses with the fast cycle"
