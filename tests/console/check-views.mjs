// The operator page's laser's-eye view, mission forecast and playback bar, in headless Debian
// Chromium (puppeteer-core) on `despin-console --mcap FILE --rate 0` (docs/console.md):
//   node check-views.mjs PAGE_URL MCAP_FILE SHOT_PREFIX
// Once the page has drawn the whole recording: the laser's-eye view stands at the recording's
// last FrameTransform (q_BN), draws front faces of the mesh, and holds one aim point per aimed
// pulse of the recording (previous ones plus the current cross); the forecast panel shows the
// last MissionForecast's capture time and plots every valid one (when the run published any);
// the playback bar is shown and its pause button pauses the console (playback.paused). Saves
// SHOT_PREFIX-laser-eye.png, -forecast.png, -playback.png. Exits 0, or "FAIL: ..." and 1.
import { readFileSync } from "node:fs";
import { setTimeout as sleep } from "node:timers/promises";
import { closeBrowser, fail, openPage } from "./browser.mjs";
import { McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { decompress } from "fzstd";

const [url, mcapFile, shots] = process.argv.slice(2);
if (!shots) await fail("usage: check-views.mjs PAGE_URL MCAP_FILE SHOT_PREFIX");

const stream = new McapStreamReader({ decompressHandlers: { zstd: (d, n) => decompress(d, new Uint8Array(Number(n))) } });
stream.append(new Uint8Array(readFileSync(mcapFile)));
const channels = new Map(), schemas = new Map();
let lastTf = null, aimed = 0;
const forecasts = [];
for (let r; (r = stream.nextRecord()) !== undefined; ) {
  if (r.type === "Schema") schemas.set(r.id, r);
  if (r.type === "Channel") channels.set(r.id, r);
  if (r.type !== "Message") continue;
  const c = channels.get(r.channelId);
  if (c.topic === "/despin/tf") lastTf = JSON.parse(new TextDecoder().decode(r.data));
  if (c.topic === "/despin/scene/pulse")
    aimed += JSON.parse(new TextDecoder().decode(r.data)).entities.find((e) => e.id === "aim").spheres.length;
  if (c.topic === "despin_MissionForecast") {
    const s = schemas.get(c.schemaId);
    forecasts.push(new MessageReader(s.name, parseIDL(new TextDecoder().decode(s.data))).readMessage(r.data));
  }
}
if (!lastTf || aimed === 0) await fail("the recording has no FrameTransform or no aimed pulse");

const { page, errors } = await openPage(url);
const wantAims = Math.min(aimed, 2001);
const t0 = Date.now();
let v;
for (;;) {
  v = await page.evaluate(() => {
    const e = window.despinLaserEye, f = window.despinForecast, p = window.despinPlayback;
    return { q: e.q, aims: e.aims.length + (e.current ? 1 : 0), drawn: e.drawn, forecasts: f.samples.length,
      latest: f.latest ? f.latest.capture_time_s : null, plotted: f.data[0].length, done: p.values["playback.done"],
      text: document.getElementById("forecast-figures").textContent };
  });
  if (v.aims >= wantAims && v.done && v.forecasts >= forecasts.length && v.drawn.triangles > 0) break;
  if (Date.now() - t0 > 40000) await fail(`the page did not draw the recording in 40 s: ${JSON.stringify(v)} (want ${wantAims} aims)`);
  await sleep(200);
}
await sleep(500);  // one more redraw of every panel
v = await page.evaluate(() => ({ q: window.despinLaserEye.q, drawn: window.despinLaserEye.drawn }));
const r = lastTf.rotation;
if (v.q[0] !== r.x || v.q[1] !== r.y || v.q[2] !== r.z || v.q[3] !== r.w) await fail(`laser's eye at q ${v.q}, last FrameTransform ${JSON.stringify(r)}`);
if (v.drawn.aims === 0) await fail("no previous aim point drawn on the visible side");
if (forecasts.length > 0) {
  const last = forecasts[forecasts.length - 1];
  const shown = await page.evaluate(() => window.despinForecast.latest.capture_time_s);
  if (shown !== last.capture_time_s) await fail(`forecast panel shows ${shown}, last MissionForecast ${last.capture_time_s}`);
  const valid = forecasts.filter((f) => f.valid).length;
  const plotted = await page.evaluate(() => window.despinForecast.data[0].length);
  if (plotted !== valid) await fail(`forecast plot has ${plotted} points, ${valid} valid forecasts recorded`);
  await (await page.$("#forecast")).screenshot({ path: `${shots}-forecast.png` });
}
await (await page.$("#laser-eye-panel")).screenshot({ path: `${shots}-laser-eye.png` });
// Pause from the page: the console says paused.
if (!(await page.evaluate(() => document.getElementById("playback").classList.contains("on")))) await fail("no playback bar");
await page.click("#pb-play");
for (let i = 0; ; i++) {
  if (await page.evaluate(() => window.despinPlayback.values["playback.paused"] === true)) break;
  if (i > 50) await fail("the page's pause button did not pause the playback");
  await sleep(100);
}
await sleep(300);
await page.screenshot({ path: `${shots}-playback.png`, clip: { x: 0, y: 0, width: 1400, height: 330 } });
if (errors.length) await fail(`page errors: ${errors}`);
console.log(JSON.stringify({ aims: wantAims, triangles_drawn: v.drawn.triangles, aims_drawn: v.drawn.aims, forecasts: forecasts.length }));
await closeBrowser();
