#!/usr/bin/env bash
# despin run --until-capture end to end (docs/forecast.md): the model built and cached, an
# exact window in summary.json, per-revolution rows; Ctrl-C writes the summary of what ran
# (complete: false, exit 130, no partial file); a damaged cache is named and rebuilt.
# In process only: no DDS (lib.sh for the work folder and cleanup).
source "$(dirname "$0")/lib.sh"
DESPIN="$BIN/despin"
CACHE="$WORK/cache"
json() { python3 -c "import json,sys; j=json.load(open('$1')); print(eval(sys.argv[1]))" "$2"; }

# 1. One hour of the de-spin: cells built, one exact window, rows per revolution.
"$DESPIN" run "$SCENARIO" --until-capture --set run.max_duration_s=3600 --exact-windows 1 \
  --model-cache "$CACHE" --out "$WORK/a" >"$WORK/a.out" 2>"$WORK/a.err" || fail "first run: $(cat "$WORK/a.err")"
S="$WORK/a/summary.json"
[[ "$(json "$S" "j['stop_reason']")" == mission_time_limit ]] || fail "stop reason $(json "$S" "j['stop_reason']")"
[[ "$(json "$S" "j['complete'] and not j['captured'] and j['despin_time_days'] is None")" == True ]] || fail "flags"
[[ "$(json "$S" "j['forecast_error']['count']")" == 1 ]] || fail "no exact window"
[[ "$(json "$S" "j['model']['cells_built'] >= 1 and j['model']['cells_loaded'] == 0")" == True ]] || fail "model not built"
[[ "$(json "$S" "abs(j['forecast_error']['windows'][0]['axial_error']) < 0.01")" == True ]] || fail "model error"
rows=$(($(wc -l <"$WORK/a/pulses.csv") - 1))
[[ "$rows" == "$(json "$S" "j['revolutions']")" ]] || fail "$rows rows for $(json "$S" "j['revolutions']") revolutions"
[[ -s "$WORK/a/despin_curve.png" ]] || fail "no despin_curve.png"
# The cells of run a's hour (a mission-time bound: the same cells on any machine).
cells_a=$(ls "$CACHE"/*.grid)
built_a=$(json "$S" "j['model']['cells_built']")
[[ $(wc -l <<<"$cells_a") == "$built_a" ]] || fail "$built_a cells built, cache holds: $cells_a"

# 2. Ctrl-C in a long run: the model comes from the cache, the summary says what ran.
"$DESPIN" run "$SCENARIO" --until-capture --exact-windows 0 --model-cache "$CACHE" --out "$WORK/b" \
  >"$WORK/b.out" 2>"$WORK/b.err" &
pid=$!
PIDS+=("$pid")
sleep 4
kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
[[ $rc == 130 ]] || fail "Ctrl-C: exit $rc, $(cat "$WORK/b.err")"
S="$WORK/b/summary.json"
[[ "$(json "$S" "(j['complete'], j['stop_reason'])")" == "(False, 'interrupted')" ]] || fail "not marked incomplete"
# The cache is used: a cell found there is loaded, never built again; a cell built is one the
# cache did not hold (how far past run a's hour this run gets in 4 s, and so whether it needs
# a cell more, depends on the machine's speed).
m="j['model']"
new_b=$(( $(ls "$CACHE"/*.grid | wc -l) - built_a ))
[[ "$(json "$S" "$m['cells_loaded'] >= 1 and $m['cells_built'] == $new_b and $m['cells_rebuilt_stale'] == 0 and $m['cells_rebuilt_corrupt'] == 0")" == True ]] ||
  fail "cache not used ($new_b new cell files): $(json "$S" "{k: v for k, v in $m.items() if k.startswith('cells')}")"
[[ "$(json "$S" "j['pulses'] > 0")" == True ]] || fail "nothing ran"
[[ -s "$WORK/b/pulses.csv" && ! -e "$WORK/b/pulses.csv.partial" ]] || fail "pulses.csv of what ran"

# 3. A damaged cache file: named, rebuilt, the run goes on.
# Run c's first minute needs the tie cell of the start (the aligned attitude: its offset's
# direction 0, sector 0; docs/forecast.md "Near alignment"), which run a built first.
f=$(grep -e '-tie0of16\.grid$' <<<"$cells_a")
[[ -n "$f" ]] || fail "no cell of the start in: $cells_a"
printf 'garbage' | dd of="$f" bs=1 seek=300 conv=notrunc status=none
"$DESPIN" run "$SCENARIO" --until-capture --set run.max_duration_s=60 --exact-windows 0 \
  --model-cache "$CACHE" --out "$WORK/c" >"$WORK/c.out" 2>"$WORK/c.err" || fail "damaged cache: $(cat "$WORK/c.err")"
grep -q "response cache $f: checksum mismatch (damaged file); rebuilding" "$WORK/c.err" || fail "no message: $(cat "$WORK/c.err")"
[[ "$(json "$WORK/c/summary.json" "j['model']['cells_rebuilt_corrupt']")" == 1 ]] || fail "not rebuilt"
echo "capture: OK"
