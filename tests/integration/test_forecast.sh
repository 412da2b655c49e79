#!/usr/bin/env bash
# The forecast the twin keeps (docs/forecast.md): a distributed closed-loop run of
# dmsp-closed-loop (truth coupling 0.7, twin starting at k̂ = 1) records despin_MissionForecast
# into run.mcap; `despin report` writes them to forecast.csv. The twin publishes one after every
# state with accepted resynchronisation measurements (and every forecast_interval_s), and its
# predicted time to capture converges as k̂ does: at the end within 5 % of the truth's own
# time to capture (the plant's |L| and its de-spin rate over the last revolution of
# pulses.csv), with a 1σ that has shrunk with σ_k.
source "$(dirname "$0")/lib.sh"
SCN="$SRC/deploy/scenarios/dmsp-closed-loop.pbtxt"
N=1000
"$BIN/despin" run "$SCN" --pulses $N --out "$WORK/run" --mode distributed --insecure --pacing lockstep --no-plots \
  >"$WORK/run.out" 2>"$WORK/run.err" || { cat "$WORK/run.err" >&2; fail "distributed closed-loop run failed"; }
[[ -s "$WORK/run/run.mcap" ]] || fail "no run.mcap"
written=$(json "$WORK/run/summary.json" "j['distributed']['recording']['counters']['topics'].get('despin_MissionForecast', {}).get('written', 0)")
[[ "$written" -gt 0 ]] || fail "no despin_MissionForecast recorded"
"$BIN/despin" report "$WORK/run/run.mcap" --scenario "$SCN" --out "$WORK/report" >"$WORK/report.out" \
  || fail "despin report failed"
[[ -s "$WORK/report/forecast.csv" ]] || fail "report wrote no forecast.csv"
python3 - "$WORK/report/forecast.csv" "$WORK/run/pulses.csv" "$written" <<'PY' || fail "the forecast did not converge"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
truth = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == int(sys.argv[3]), (len(rows), sys.argv[3])
f_rep, capture = 50.0, 4.0 * math.pi / 180.0
# Published after accepted measurements: the count rises from one forecast to the next.
acc = [int(r["accepted_measurements"]) for r in rows]
assert acc == sorted(acc) and acc[-1] > 300, acc[-1]
assert sum(1 for a, b in zip(acc, acc[1:]) if b > a) >= 100, "too few forecasts after measurements"
valid = [r for r in rows if r["valid"] == "1"]
assert rows[0]["valid"] == "0" and len(valid) > 50, (rows[0]["valid"], len(valid))
# The truth's time to capture at the last pulse: its |L| and d|L|/dt over the last revolution.
def vec(r, p): return [float(r[p + a]) for a in ("x_kgm2_s", "y_kgm2_s", "z_kgm2_s")]
def norm(v): return math.sqrt(sum(x * x for x in v))
last = truth[-1]
w = norm([float(last["omega_B_%s_rad_s" % a]) for a in "xyz"])
n_rev = round(2 * math.pi / w * f_rep)
L_end, L_start = norm(vec(last, "L_N_")), norm(vec(truth[-1 - n_rev], "L_N_"))
rate = (L_end - L_start) / (n_rev / f_rep)
assert rate < 0, rate
T_true = (L_end - L_end * capture / w) / -rate
f = valid[-1]
T, sigma, k = float(f["time_to_capture_s"]), float(f["capture_time_sigma_s"]), float(f["coupling_scale"])
first = valid[0]
T0, s0 = float(first["time_to_capture_s"]), float(first["capture_time_sigma_s"])
print(f"forecasts {len(rows)} ({len(valid)} valid); truth T {T_true/86400:.3f} d; "
      f"first valid (t {float(first['t_s']):.1f} s, k {float(first['coupling_scale']):.4f}): {T0/86400:.3f} +- {s0/86400:.3f} d; "
      f"last (t {float(f['t_s']):.1f} s, k {k:.4f}): {T/86400:.3f} +- {sigma/86400:.3f} d; "
      f"energy to capture {float(f['energy_to_capture_J'])/1e6:.2f} MJ; model error {float(f['model_error']):.4f}")
assert abs(T / T_true - 1) < 0.05, (T, T_true)
assert sigma > 0 and sigma / T < 0.02 and sigma / T < (s0 / T0) / 3, (sigma / T, s0 / T0)
# Converging as k̂ does: every valid forecast's error is the coupling estimate's, to the
# extrapolation's own few per cent (the same response seen by twin and truth).
for r in valid:
    kk, TT = float(r["coupling_scale"]), float(r["time_to_capture_s"])
    assert abs(TT * kk / (T_true * 0.7) - 1) < 0.05, (r["t_s"], TT, kk)
energy = float(f["energy_to_capture_J"])
assert 0 < energy <= 0.42 * f_rep * T * (1 + 1e-9), energy  # at most every pulse fired at 0.42 J
PY
echo "forecast converged"
