#!/usr/bin/env bash
# Distributed lockstep and in-process runs of the same DMSP scenario and seed give bit-identical
# pulses.csv (every double printed with 17 significant digits) for 1000 pulses (docs/architecture.md).
source "$(dirname "$0")/lib.sh"
N=1000
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/inproc" --mode inproc >/dev/null
"$BIN/despin" run "$SCENARIO" "${LIGHT[@]}" --pulses $N --no-plots --out "$WORK/dist" --mode distributed --insecure \
  --pacing lockstep >/dev/null
rows=$(($(wc -l <"$WORK/dist/pulses.csv") - 1))
[[ $rows -eq $N ]] || fail "distributed pulses.csv has $rows rows, expected $N"
cmp "$WORK/inproc/pulses.csv" "$WORK/dist/pulses.csv" || fail "pulses.csv differ"
[[ "$(json "$WORK/dist/summary.json" 'j["mode"]')" == distributed ]] || fail "summary mode is not distributed"
[[ "$(json "$WORK/dist/summary.json" 'j["pulses_fired"] > 0')" == True ]] || fail "no pulse fired"
same_summary "$WORK/inproc/summary.json" "$WORK/dist/summary.json" || fail "summary figures differ"
echo "identical: $N pulses; distributed $(json "$WORK/dist/summary.json" 'round(j["distributed"]["pulses_per_s"])') pulses/s"
