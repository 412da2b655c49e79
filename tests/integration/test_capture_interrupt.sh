#!/usr/bin/env bash
# Ctrl-C while a response-model cell is being built (docs/forecast.md, "Stops"): `despin run
# --until-capture` and `despin compare --until-capture` end cleanly — exit 130, the summary of
# what ran marked incomplete, the abandoned cell nowhere in the cache (no file, no temporary).
# In process only: no DDS (lib.sh for the work folder and cleanup).
source "$(dirname "$0")/lib.sh"
DESPIN="$BIN/despin"

# Starts "$@" in the background (stderr to $1.err), waits until it says it is building a cell,
# sends SIGINT and returns the exit status in $rc. A DMSP cell is 1 021 exact pulses (≥ 1 s of
# the two cores); the stderr line comes as the build starts and is polled every 10 ms.
interrupt_during_build() {
  local err=$1; shift
  "$@" >"$err.out" 2>"$err" &
  local pid=$! i=0
  PIDS+=("$pid")
  until grep -q "response model: building the cell" "$err"; do
    kill -0 "$pid" 2>/dev/null || fail "ended before building a cell: $(cat "$err")"
    sleep 0.01; i=$((i + 1))
    [[ $i -lt 12000 ]] || fail "no cell build within 120 s: $(cat "$err")"
  done
  kill -INT "$pid"
  rc=0
  wait "$pid" || rc=$?
}

# The summary says the run was cut in a cell build, and the cache holds nothing.
check_interrupted() {
  local S=$1 cache=$2
  [[ $rc == 130 ]] || fail "exit $rc, expected 130"
  [[ "$(json "$S" "(j['complete'], j['stop_reason'], j['captured'])")" == "(False, 'interrupted', False)" ]] ||
    fail "not marked incomplete: $(json "$S" "(j['complete'], j['stop_reason'])")"
  [[ "$(json "$S" "'interrupted while building the cell' in j['stop_detail']")" == True ]] ||
    fail "stop_detail: $(json "$S" "j.get('stop_detail')")"
  [[ "$(json "$S" "(j['model']['cells_abandoned'], j['model']['cells_built'], j['pulses'])")" == "(1, 0, 0)" ]] ||
    fail "cells: $(json "$S" "{k: v for k, v in j['model'].items() if k.startswith('cells')}"), pulses $(json "$S" "j['pulses']")"
  [[ -z "$(ls -A "$cache" 2>/dev/null)" ]] || fail "the cache holds: $(ls -A "$cache")"
}

# 1. despin run: the first pulse's cell (cold cache) is being built.
interrupt_during_build "$WORK/run.err" "$DESPIN" run "$SCENARIO" --until-capture --exact-windows 0 \
  --model-cache "$WORK/cache-run" --out "$WORK/run"
check_interrupted "$WORK/run/summary.json" "$WORK/cache-run"
grep -q "despin run: interrupted (interrupted while building the cell" "$WORK/run.err" || fail "message: $(cat "$WORK/run.err")"

# 2. despin compare: its first stage started TBB threads before the whole de-spin; SIGINT must
# still reach the stop path, not end the process.
interrupt_during_build "$WORK/cmp.err" "$DESPIN" compare "$SCENARIO" --revolutions 0.01 --until-capture \
  --exact-windows 0 --model-cache "$WORK/cache-cmp" --out "$WORK/cmp"
check_interrupted "$WORK/cmp/dmsp-5d2-f11/summary.json" "$WORK/cache-cmp"
grep -q "^| dmsp-5d2-f11 | .* | model | interrupted | .* | 0 |" "$WORK/cmp/capture.md" || fail "capture.md: $(cat "$WORK/cmp/capture.md")"
grep -q "^Interrupted (Ctrl-C) in dmsp-5d2-f11" "$WORK/cmp/capture.md" || fail "capture.md says nothing of the interruption"
[[ -s "$WORK/cmp/compare.md" ]] || fail "no compare.md of the first stage"
echo "capture_interrupt: OK"
