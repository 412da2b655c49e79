// The mission forecast panel (docs/console.md): the twin's MissionForecast samples, when one
// is published — the predicted capture time ± 1σ [days] against the mission time [s] each
// forecast was made at (uPlot), and the latest forecast's figures: capture time ± 1σ, time
// and laser energy to capture, the model error, the coupling scale. window.despinForecast
// holds what is shown (the page test reads it).
"use strict";
(() => {
  if (!window.uPlot || !window.despinListen) return;
  const DAY = 86400;
  const panel = document.getElementById("forecast");
  const text = document.getElementById("forecast-figures");
  const f = { samples: [], data: [[], [], [], []], dirty: false, latest: null };
  window.despinForecast = f;
  const chart = new uPlot({
    width: Math.max(560, Math.min(900, (window.innerWidth - 60) / 2)), height: 220,
    scales: { x: { time: false } },
    axes: [{ label: "forecast made at mission time [s]" }, { label: "capture [days]", size: 60 }],
    legend: { live: false },
    series: [{ label: "t" }, { label: "capture time", stroke: "#2e86ab", width: 2 },
      { label: "+1σ", stroke: "#2e86ab", dash: [5, 4] }, { label: "−1σ", stroke: "#2e86ab", dash: [5, 4] }],
  }, f.data, document.getElementById("plot-forecast"));
  const fmt = (v, d = 2) => (Number.isFinite(v) ? v.toFixed(d) : "—");
  window.despinListen("despin_MissionForecast", (m) => {
    f.samples.push(m);
    f.latest = m;
    panel.classList.remove("empty");
    if (m.valid) {
      const x = m.t_s;
      let i = f.data[0].length;
      while (i > 0 && f.data[0][i - 1] > x) i--;
      f.data[0].splice(i, 0, x);
      f.data[1].splice(i, 0, m.capture_time_s / DAY);
      f.data[2].splice(i, 0, (m.capture_time_s + m.capture_time_sigma_s) / DAY);
      f.data[3].splice(i, 0, (m.capture_time_s - m.capture_time_sigma_s) / DAY);
      f.dirty = true;
    }
    text.textContent = !m.valid
      ? `forecast at seq ${m.seq}: not valid yet (a whole revolution of pulses is needed)`
      : m.captured
        ? `captured (|ω| at or below the capture rate) at mission time ${fmt(m.t_s / DAY, 3)} days`
        : `capture at ${fmt(m.capture_time_s / DAY)} ± ${fmt(m.capture_time_sigma_s / DAY)} days ` +
          `(in ${fmt(m.time_to_capture_s / DAY)} days) · energy to capture ${fmt(m.energy_to_capture_J / 1e6, 3)} MJ · ` +
          `model error ${fmt(100 * m.model_error)} % · coupling scale ${fmt(m.coupling_scale, 3)} ± ${fmt(m.coupling_scale_sigma, 3)} · ` +
          `${m.accepted_measurements} measurements accepted`;
  });
  setInterval(() => {
    if (!f.dirty) return;
    f.dirty = false;
    chart.setData(f.data);
  }, 200);
})();
