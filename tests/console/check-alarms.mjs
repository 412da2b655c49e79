// The operator's alarms on the page, in headless Debian Chromium (puppeteer-core, no browser
// download), during a distributed lockstep run:
//   node check-alarms.mjs PAGE_URL SIGNAL_DIR DONE_FILE SCREENSHOT_PREFIX TOKEN_FILE
// 1. loads the page from despin-console before the run and waits until it is live;
// 2. once 20 pulses are drawn and the tracer heard, writes SIGNAL_DIR/freeze-now (the test script freezes
//    despin-tracer with SIGSTOP) and waits for the console's despin_Alarm
//    service_silent/despin-tracer (RAISED, CRITICAL) in the page's alarm list, shown as an
//    unacknowledged row; saves SCREENSHOT_PREFIX-alarm.png;
// 3. clicks its ACK button with no token in the Commands bar: 401, and the alarm stays
//    unacknowledged; then with the token (from TOKEN_FILE) as operator "alice": 200, and the
//    new Alarm sample (ACKNOWLEDGED by alice) comes back; saves SCREENSHOT_PREFIX-alarm-ack.png
//    and writes SIGNAL_DIR/acked (the script resumes the tracer);
// 4. waits for the CLEARED sample (the tracer beats again), then for DONE_FILE.
// Prints one JSON line and exits 0, or prints "FAIL: ..." and exits 1.
import { existsSync, readFileSync, writeFileSync } from "node:fs";
import { setTimeout as sleep } from "node:timers/promises";
import { closeBrowser, fail, openPage, waitConnected } from "./browser.mjs";

const ID = "service_silent/despin-tracer";
const [url, signalDir, doneFile, shotPrefix, tokenFile] = process.argv.slice(2);
if (!tokenFile) await fail("usage: check-alarms.mjs PAGE_URL SIGNAL_DIR DONE_FILE SCREENSHOT_PREFIX TOKEN_FILE");
const { page, errors: pageErrors } = await openPage(url);
await waitConnected(page);
console.error("check-alarms: page live; waiting for the run");

const alarm = () =>
  page.evaluate((id) => {
    const a = window.despinAlarms.alarms.get(id);
    const row = document.querySelector(`#alarm-rows tr[data-alarm-id="${id}"]`);
    return a && { seq: Number(a.seq), level: a.level, state: a.state, acknowledged_by: a.acknowledged_by,
      acked: a.acknowledged_utc_ns !== 0n, rowClass: row?.className ?? "", button: !!row?.querySelector("button.ack"),
      badge: document.getElementById("alarm-count").textContent };
  }, ID);
const waitAlarm = (pred, what, ms) =>
  page.waitForFunction(pred, { timeout: ms, polling: 100 }, ID).catch(() => fail(`${what} within ${ms / 1000} s`));
const clickAck = async () => {
  const before = await page.evaluate(() => window.despinAlarms.answered);
  await page.click(`#alarm-rows tr[data-alarm-id="${ID}"] button.ack`);
  await page.waitForFunction((n) => window.despinAlarms.answered > n, { timeout: 20000 }, before)
    .catch(() => fail("no answer to ACK within 20 s"));
  return page.evaluate(() => window.despinAlarms.last);
};

// And the tracer's heartbeat heard: a service frozen before the console has discovered it
// (Fast DDS repeats a discovery message Cyclone dropped only after 1 s: docs/console.md) is one
// the console never knew, so no silence of it can be raised.
await page.waitForFunction(() => window.despin.lastPulseSeq >= 20 && window.despin.services.has("despin-tracer"),
  { timeout: 60000 }).catch(() => fail("no 20 pulses drawn and no despin-tracer heartbeat within 60 s"));
const frozenAt = BigInt(Date.now()) * 1000000n;  // an occurrence raised before the freeze (a starved beat) is not it
writeFileSync(`${signalDir}/freeze-now`, "");
await page.waitForFunction((id, t) => {
  const a = window.despinAlarms.alarms.get(id);
  return a?.state === 0 && a.raised_utc_ns > BigInt(t);
}, { timeout: 30000, polling: 100 }, ID, frozenAt.toString()).catch(() => fail("no RAISED alarm for the frozen tracer within 30 s"));
const raised = await alarm();
if (raised.level !== 2) await fail(`the silent tracer's alarm has level ${raised.level}, not CRITICAL`);
if (!raised.rowClass.includes("unack") || !raised.rowClass.includes("alarm-CRITICAL") || !raised.button)
  await fail(`the raised alarm is not shown as unacknowledged CRITICAL with an ACK button (row "${raised.rowClass}")`);
if (!/1 unacknowledged|[0-9]+ unacknowledged/.test(raised.badge)) await fail(`header badge says "${raised.badge}"`);
await page.screenshot({ path: `${shotPrefix}-alarm.png`, fullPage: true });
console.error("check-alarms: raised and shown");

await page.$eval("#cmd-operator", (e) => { e.value = "alice"; });
await page.$eval("#cmd-token", (e) => { e.value = ""; });
const unauthorized = await clickAck();
if (unauthorized.status !== 401) await fail(`ACK without the token: ${unauthorized.status}, expected 401`);
await sleep(500);
if ((await alarm()).acked) await fail("an ACK without the token acknowledged the alarm");

const token = readFileSync(tokenFile, "utf8").split("\n")[0].trim();
await page.$eval("#cmd-token", (e, t) => { e.value = t; }, token);
const accepted = await clickAck();
if (accepted.status !== 200 || accepted.acknowledged !== true) await fail(`ACK with the token: ${JSON.stringify(accepted)}`);
await waitAlarm((id) => window.despinAlarms.alarms.get(id)?.acknowledged_by === "alice", "no acknowledged sample came back", 20000);
const acked = await alarm();
if (acked.state !== 1 || acked.rowClass.includes("unack") || acked.button)
  await fail(`acknowledged alarm shown as ${JSON.stringify(acked)}`);
await page.screenshot({ path: `${shotPrefix}-alarm-ack.png`, fullPage: true });
writeFileSync(`${signalDir}/acked`, "");
console.error("check-alarms: acknowledged from the page");

await waitAlarm((id) => window.despinAlarms.alarms.get(id)?.state === 2, "no CLEARED sample after the tracer resumed", 60000);
const cleared = await alarm();
const t0 = Date.now();
while (!existsSync(doneFile)) {
  if (Date.now() - t0 > 300000) await fail("DONE_FILE did not appear within 300 s");
  await sleep(100);
}
if (pageErrors.length) await fail(`page errors: ${pageErrors.join("; ")}`);
const actions = await page.evaluate(() =>
  window.despin.actions.filter((a) => a.kind === 1).map((a) => ({ alarm_id: a.alarm_id, accepted: a.accepted, operator: a.operator_name })));
console.log(JSON.stringify({ raised, acked, cleared, unauthorized: unauthorized.status, accepted: accepted.status, actions }));
await closeBrowser();
