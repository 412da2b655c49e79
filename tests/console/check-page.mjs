// The operator page in headless Debian Chromium (puppeteer-core, no browser download) during
// a distributed lockstep run: node check-page.mjs PAGE_URL RUN_DIR DONE_FILE SCREENSHOT_PREFIX [FREEZE_DIR]
// 1. loads the page from despin-console before the run and waits until it is live;
// 1b. with FREEZE_DIR: once 20 pulses are drawn and the tracer heard it writes FREEZE_DIR/freeze-now (the test
//    script then freezes despin-tracer with SIGSTOP), waits until the services table flags
//    despin-tracer silent, saves SCREENSHOT_PREFIX-silent.png and writes FREEZE_DIR/alarm-seen
//    (the script resumes the tracer with SIGCONT and the run goes on);
// 2. when DONE_FILE exists (the run has ended) and the page has been quiet for 1 s, reads
//    what the page's uPlot charts hold and compares it with RUN_DIR/pulses.csv: for every
//    pulse k, ω_B (°/s) of state k, ΔL_B,z of pulse k and its cumulative sum, and the
//    cumulative energy books (fired, on target, restricted, missed), exactly (the page and
//    this test apply the same double operations to the same doubles);
// 3. checks the services table and saves SCREENSHOT_PREFIX-live.png;
// 4. opens a second page after the run (a late joiner): from the console's history it must
//    draw exactly what the first page drew, every chart and series.
// Prints one JSON line and exits 0, or prints "FAIL: ..." and exits 1.
import { existsSync, readFileSync, writeFileSync } from "node:fs";
import { setTimeout as sleep } from "node:timers/promises";
import { closeBrowser, fail, openPage, waitConnected } from "./browser.mjs";

const [url, runDir, doneFile, shotPrefix, freezeDir] = process.argv.slice(2);
if (!shotPrefix) await fail("usage: check-page.mjs PAGE_URL RUN_DIR DONE_FILE SCREENSHOT_PREFIX");
const { page, errors: pageErrors } = await openPage(url, { requestFailures: true });
await waitConnected(page);
console.error("check-page: page live; waiting for the run");

const readPlots = (p) =>
  p.evaluate(() => {
    const out = {};
    for (const [k, p] of Object.entries(window.despinPlots.plots)) out[k] = p.chart.data.map((a) => Array.from(a));
    out.services = [...window.despin.services.keys()];
    return out;
  });
const quiet = async (p) => {
  let last = -1;
  for (;;) {
    const n = await p.evaluate(() => window.despin.messages);
    if (n === last) return;
    last = n;
    await sleep(1000);
  }
};
if (freezeDir) {
  // And the tracer's heartbeat heard (as check-alarms.mjs: a service frozen before the console
  // discovered it is one it never knew).
  await page.waitForFunction(() => window.despin.lastPulseSeq >= 20 && window.despin.services.has("despin-tracer"),
    { timeout: 60000 }).catch(() => fail("no 20 pulses drawn and no despin-tracer heartbeat within 60 s"));
  writeFileSync(`${freezeDir}/freeze-now`, "");
  await page.waitForFunction(() => window.despin.silent.includes("despin-tracer"), { timeout: 30000, polling: 100 })
    .catch(() => fail("the page did not flag the frozen despin-tracer within 30 s"));
  await page.screenshot({ path: `${shotPrefix}-silent.png`, fullPage: true });
  writeFileSync(`${freezeDir}/alarm-seen`, "");
  console.error("check-page: frozen tracer flagged");
}
const t0 = Date.now();
while (!existsSync(doneFile)) {
  if (Date.now() - t0 > 600000) await fail("DONE_FILE did not appear within 600 s");
  await sleep(100);
}
await quiet(page);
await sleep(300);  // the charts redraw every 200 ms (plots.js)
if (pageErrors.length) await fail(`page errors: ${pageErrors.join("; ")}`);
const drawn = await readPlots(page);

// pulses.csv: one row per pulse k (docs/architecture.md).
const [head, ...rows] = readFileSync(`${runDir}/pulses.csv`, "utf8").trim().split("\n");
const col = Object.fromEntries(head.split(",").map((h, i) => [h, i]));
const csv = rows.map((r) => r.split(",").map(Number));
const DEG = 180 / Math.PI;
const at = (series, seq) => {
  const i = series[0].indexOf(seq);
  return i < 0 ? undefined : series.slice(1).map((s) => s[i]);
};
const cum = { dLz: 0, fired: 0, onTarget: 0, restricted: 0, missed: 0 };
for (const r of csv) {
  const k = r[col.seq];
  const w = at(drawn.omega, k);
  if (!w) await fail(`ω plot has no point for pulse ${k}`);
  const want = ["omega_B_x_rad_s", "omega_B_y_rad_s", "omega_B_z_rad_s"].map((c) => r[col[c]] * DEG);
  if (w.some((v, i) => v !== want[i])) await fail(`pulse ${k}: ω plotted ${w}, pulses.csv ${want}`);
  const n = at(drawn.norm, k);
  const wantNorm = Math.hypot(...["omega_B_x_rad_s", "omega_B_y_rad_s", "omega_B_z_rad_s"].map((c) => r[col[c]])) * DEG;
  if (n[0] !== wantNorm) await fail(`pulse ${k}: |ω| plotted ${n[0]}, pulses.csv ${wantNorm}`);
  cum.dLz += r[col.dL_B_z_kgm2_s];
  cum.fired += r[col.energy_fired_J];
  cum.onTarget += r[col.energy_on_target_J];
  cum.restricted += r[col.energy_restricted_J];
  cum.missed += r[col.energy_missed_J];
  const d = at(drawn.dl, k);
  if (!d || d[0] !== r[col.dL_B_z_kgm2_s] || d[1] !== cum.dLz) await fail(`pulse ${k}: ΔL_z plotted ${d}, pulses.csv ${r[col.dL_B_z_kgm2_s]} (cumulative ${cum.dLz})`);
  const e = at(drawn.energy, k);
  const we = [cum.fired, cum.onTarget, cum.restricted, cum.missed];
  if (!e || e.some((v, i) => v !== we[i])) await fail(`pulse ${k}: energy books plotted ${e}, pulses.csv ${we}`);
}
const capture = drawn.norm[2][0];
if (!(capture > 0)) await fail(`no capture-rate line (${capture})`);
for (const s of ["despin-twin", "despin-jitter", "despin-optimiser", "despin-tracer"])
  if (!drawn.services.includes(s)) await fail(`services table lacks ${s} (${drawn.services})`);
await page.screenshot({ path: `${shotPrefix}-live.png`, fullPage: true });

const { page: late } = await openPage(url);
await late.waitForFunction(() => window.despin?.connected === true && window.despin.messages > 0, { timeout: 20000 })
  .catch(() => fail("the late page got nothing from the history"));
await quiet(late);
await sleep(300);
const lateDrawn = await readPlots(late);
for (const k of ["omega", "norm", "dl", "energy", "timing"])
  if (JSON.stringify(lateDrawn[k]) !== JSON.stringify(drawn[k])) await fail(`late page: chart ${k} differs from the live page's`);
await closeBrowser();
console.log(JSON.stringify({ pulses: csv.length, plotted_states: drawn.omega[0].length, capture_rate_deg_s: capture,
  services: drawn.services, late_page_identical: true, frozen_tracer_flagged: Boolean(freezeDir) }));
