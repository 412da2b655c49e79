// The page's uPlot charts: one per panel, x = pulse seq. window.despinPlots holds each
// chart and its data arrays (what is drawn), which the page test compares with pulses.csv.
"use strict";
if (!window.uPlot || !window.despinDeps) {
  document.getElementById("note").textContent =
    "The page's libraries are missing (npm/uplot, vendor/despin-deps.js): run deploy/install-deps.sh.";
  throw new Error("despin console: page libraries missing");
}
(() => {
  const width = () => Math.max(560, Math.min(900, (window.innerWidth - 60) / 2));
  const colours = ["#d1495b", "#2e86ab", "#66a182", "#edae49", "#8f5aa8"];
  // Tick labels readable for 1e-6 and 1e6 alike.
  const fmt = (v) => (v === 0 || (Math.abs(v) >= 1e-2 && Math.abs(v) < 1e5) ? String(+v.toPrecision(4)) : v.toExponential(1));
  const ticks = (u, vals) => vals.map(fmt);
  // series: [{label, scale?}]; a series with scale "right" is drawn against a right-hand axis.
  const make = (id, series, rightLabel) => {
    const data = [[], ...series.map(() => [])];
    const axes = [{ label: "pulse seq" }, { scale: "y", values: ticks, size: 70 }];
    if (rightLabel) axes.push({ scale: "right", side: 1, label: rightLabel, values: ticks, size: 70, grid: { show: false } });
    const opts = {
      width: width(),
      height: 220,
      scales: { x: { time: false }, y: {}, ...(rightLabel ? { right: {} } : {}) },
      axes,
      series: [{ label: "seq" }, ...series.map((s, i) => ({ stroke: colours[i % colours.length], width: 1.5, scale: "y", ...s }))],
    };
    const chart = new uPlot(opts, data, document.getElementById(id));
    return { chart, data, dirty: false };
  };
  const plots = {
    omega: make("plot-omega", [{ label: "ω_x" }, { label: "ω_y" }, { label: "ω_z" }]),
    norm: make("plot-norm", [{ label: "|ω|" }, { label: "capture rate", dash: [6, 4] }]),
    dl: make("plot-dl", [{ label: "ΔL_z per pulse" }, { label: "cumulative (right)", scale: "right" }], "cumulative"),
    energy: make("plot-energy", [{ label: "fired" }, { label: "on target" }, { label: "restricted" }, { label: "missed" }]),
    timing: make("plot-timing", [{ label: "state→aim [ms]" }, { label: "aim→pulse [ms]" }, { label: "pulse rate [1/s] (right)", scale: "right" }], "pulses/s"),
  };
  // Inserts one point at x (ascending x; a repeat of x replaces its values).
  const put = (p, x, values) => {
    const xs = p.data[0];
    let i = xs.length;
    while (i > 0 && xs[i - 1] > x) i--;
    if (i > 0 && xs[i - 1] === x) values.forEach((v, k) => (p.data[k + 1][i - 1] = v));
    else {
      xs.splice(i, 0, x);
      values.forEach((v, k) => p.data[k + 1].splice(i, 0, v));
    }
    p.dirty = true;
  };
  // Five redraws a second: enough for an operator, and a page drawing every animation frame
  // at hundreds of pulses/s kept the browser's main thread busy (commands and tests waited).
  const redraw = () => {
    for (const p of Object.values(plots)) {
      if (!p.dirty) continue;
      p.chart.setData(p.data);
      p.dirty = false;
    }
  };
  setInterval(redraw, 200);
  window.despinPlots = { plots, put };
})();
