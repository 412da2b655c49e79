// The operator's commands from the page in headless Debian Chromium (puppeteer-core), two
// distributed lockstep runs in turn (tests/integration/test_console_commands.sh):
//   node check-commands.mjs PAGE_URL TOKEN_FILE SYNC_DIR SCREENSHOT_PREFIX
// Run 1 (after SYNC_DIR/run1-started): PAUSE over HTTP; the page shows the twin PAUSED and
// pulses_applied stays frozen for 2 s; then on the page's buttons RESUME without a token and
// with a wrong one get 401 and change nothing, PAUSE is refused (409, "the run is paused
// already"), RESUME with the token is accepted and pulses go on; while paused, GET /api/run
// says what the page shows. Writes SYNC_DIR/run1-commanded.
// Run 2 (after SYNC_DIR/run2-started): HOLD_FIRE over HTTP, 1 s later RELEASE_FIRE, a second
// RELEASE_FIRE refused ("fire is not held"), PAUSE, then the page's STOP (its confirmation
// accepted). Writes SYNC_DIR/run2-commanded. The held pulses are checked in pulses.csv by the
// test script. The page's OperatorAction table lists every accepted and refused command, none
// of the 401s. Prints one JSON line and exits 0, or "FAIL: ..." and exits 1.
import { existsSync, readFileSync, writeFileSync } from "node:fs";
import { setTimeout as sleep } from "node:timers/promises";
import { closeBrowser, fail, openPage, waitConnected } from "./browser.mjs";

const [url, tokenFile, sync, shotPrefix] = process.argv.slice(2);
if (!shotPrefix) await fail("usage: check-commands.mjs PAGE_URL TOKEN_FILE SYNC_DIR SCREENSHOT_PREFIX");
const token = readFileSync(tokenFile, "utf8").trim();
const { page, errors: pageErrors } = await openPage(url, { height: 1300 });
page.on("dialog", (d) => d.accept());  // STOP's confirmation
await waitConnected(page);
console.error("check-commands: page live; waiting for run 1");

const get = (f) => page.evaluate(f);
const t0 = Date.now();
const step = (what) => console.error(`check-commands: ${((Date.now() - t0) / 1000).toFixed(2)} s: ${what}`);
const waitFor = (f, what, timeout = 30000, ...args) =>
  page.waitForFunction(f, { timeout, polling: 50 }, ...args).catch(() => fail(what));
const post = async (command) => {
  const r = await fetch(new URL("/api/command", url), { method: "POST",
    headers: { Authorization: `Bearer ${token}`, "Content-Type": "application/json" },
    body: JSON.stringify({ command, operator: "it-script" }) });
  return { status: r.status, ...(await r.json()) };
};
const expect = async (answer, status, what) => {
  if (answer.status !== status) await fail(`${what}: status ${answer.status} (${JSON.stringify(answer)}), wanted ${status}`);
};

// A command button pressed in the page (one round trip; the page's own event loop waits for
// the console's answer): a page drawing hundreds of pulses/s on a loaded machine answers
// each puppeteer call late, so commands that must land mid-run come over HTTP from here, and
// the page's buttons are pressed while the run is paused (the feed quiet).
const press = (command, fields = {}) => page.evaluate(async (c, f) => {
  for (const [id, v] of Object.entries(f)) {
    const e = document.getElementById(id);
    e.value = v;
    e.dispatchEvent(new Event("change"));
  }
  const n = window.despinCommands.answered;
  document.getElementById(`cmd-${c}`).click();
  for (const t = performance.now(); window.despinCommands.answered === n && performance.now() - t < 10000;)
    await new Promise((r) => setTimeout(r, 20));
  return window.despinCommands.answered === n ? { status: -1 } : window.despinCommands.last;
}, command, fields);
const started = async (name) => {
  for (let t = Date.now(); !existsSync(`${sync}/${name}-started`);) {
    if (Date.now() - t > 300000) await fail(`${name} did not start within 300 s`);
    await sleep(100);
  }
  await sleep(1000);  // some hundred pulses into the run
};
const pausedOnPage = () => waitFor(() => window.despin.services.get("despin-twin")?.state === 3 && window.despin.run === "PAUSE",
  "the page did not show the twin PAUSED", 60000);

// Run 1.
await started("run1");
await expect(await post("PAUSE"), 200, "PAUSE over HTTP");
await pausedOnPage();
await sleep(500);
const frozen = await get(() => [window.despin.pulsesApplied, window.despin.lastPulseSeq]);
await sleep(2000);
const still = await get(() => [window.despin.pulsesApplied, window.despin.lastPulseSeq]);
if (still[0] !== frozen[0] || still[1] !== frozen[1]) await fail(`paused, yet pulses went on: ${frozen} -> ${still}`);
step(`run 1 paused at ${frozen[0]} pulses`);
// GET /api/run says the same as the page: paused, the twin PAUSED, its last state's pulses.
const status = await (await fetch(new URL("/api/run", url))).json();
if (status.state !== "paused" || status.services?.["despin-twin"]?.state !== "PAUSED" || status.twin?.pulses_applied !== frozen[0])
  await fail(`GET /api/run while paused at ${frozen[0]} pulses: ${JSON.stringify(status)}`);
await expect(await press("RESUME", { "cmd-operator": "it-operator", "cmd-token": "" }), 401, "RESUME without a token");
await expect(await press("RESUME", { "cmd-token": "0".repeat(64) }), 401, "RESUME with a wrong token");
if ((await get(() => window.despin.run)) !== "PAUSE") await fail("a refused command reached the run");
const again = await press("PAUSE", { "cmd-token": token });
await expect(again, 409, "PAUSE while paused");
if (again.reason !== "the run is paused already") await fail(`PAUSE while paused refused for "${again.reason}"`);
await sleep(300);
await page.screenshot({ path: `${shotPrefix}-commands.png`, fullPage: true });
await expect(await press("RESUME"), 200, "RESUME from the page");
await waitFor((n) => window.despin.pulsesApplied > n + 5, "pulses did not go on after RESUME", 60000, frozen[0]);
writeFileSync(`${sync}/run1-commanded`, "");
step("run 1 resumed");

// Run 2.
await started("run2");
await expect(await post("HOLD_FIRE"), 200, "HOLD_FIRE");
step("run 2 fire held");
await sleep(1000);  // pulses go on, held
await expect(await post("RELEASE_FIRE"), 200, "RELEASE_FIRE");
const release = await post("RELEASE_FIRE");
await expect(release, 409, "a second RELEASE_FIRE");
if (release.reason !== "fire is not held") await fail(`a second RELEASE_FIRE refused for "${release.reason}"`);
await expect(await post("PAUSE"), 200, "PAUSE before STOP");
step("run 2 released and paused");
await pausedOnPage();
await expect(await press("STOP"), 200, "STOP from the page");  // its confirmation is accepted (page.on("dialog"))
await waitFor(() => window.despin.run === "STOP", "the page did not see STOP", 30000);
writeFileSync(`${sync}/run2-commanded`, "");
step("run 2 held, released, paused, stopped");
await sleep(500);
const actions = await get(() => window.despin.actions.map((a) => [a.operator_name, a.command, a.accepted, a.reason]));
// The console's history first gives the page the refusal the test script got before run 1.
const want = [["x", 1, false, "no run is going on (no RunControl START seen on the domain)"],
  ["it-script", 1, true, ""], ["it-operator", 1, false, "the run is paused already"], ["it-operator", 2, true, ""],
  ["it-script", 4, true, ""], ["it-script", 5, true, ""], ["it-script", 5, false, "fire is not held"],
  ["it-script", 1, true, ""], ["it-operator", 3, true, ""]];
if (JSON.stringify(actions) !== JSON.stringify(want)) await fail(`OperatorAction samples ${JSON.stringify(actions)}, wanted ${JSON.stringify(want)}`);
if (pageErrors.length) await fail(`page errors: ${pageErrors.join("; ")}`);
await closeBrowser();
console.log(JSON.stringify({ run1_paused_at: frozen[0], actions: actions.length }));
