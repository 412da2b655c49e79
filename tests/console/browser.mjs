// The headless Debian Chromium session of the page tests (puppeteer-core with the system
// browser: these machines download nothing). Every request but the page's own 127.0.0.1 origin
// goes to a dead proxy, so a page that reached for a CDN would fail here, not fetch it.
//   const { page, errors } = await openPage(url, { height, requestFailures });
// `errors` collects the page's uncaught errors (and failed requests when asked); fail(why)
// prints "FAIL: why", closes the browser and exits 1; closeBrowser() ends a passing run.
import puppeteer from "puppeteer-core";

let browser;

export const fail = async (why) => {
  console.log(`FAIL: ${why}`);
  if (browser) await browser.close();
  process.exit(1);
};

export const closeBrowser = async () => {
  if (browser) await browser.close();
  browser = undefined;
};

// Opens `url` in a new tab (the browser starts on first use); refuses a non-2xx answer.
export const openPage = async (url, { width = 1400, height = 1100, requestFailures = false } = {}) => {
  browser ??= await puppeteer.launch({
    executablePath: process.env.DESPIN_CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=127.0.0.1"],
  });
  const page = await browser.newPage();
  await page.setViewport({ width, height });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  if (requestFailures) page.on("requestfailed", (r) => errors.push(`request failed: ${r.url()}`));
  const res = await page.goto(url, { waitUntil: "load" });
  if (!res.ok()) await fail(`GET ${url}: ${res.status()}`);
  return { page, errors };
};

// Waits until the page's WebSocket to the console is open (window.despin.connected).
export const waitConnected = (page) =>
  page.waitForFunction(() => window.despin?.connected === true, { timeout: 20000 }).catch(() => fail("page never connected"));
