// Driving the Skyscape page in the end-to-end tests (page and image): pages that collect what
// the console says, and waits on the program's own clock (frames and simulated time, from
// Module.skyscapeStats()), never on the wall clock. Every timeout here is a safety net.
import assert from 'node:assert/strict';

export const VIEWPORT = { width: 1280, height: 720 };

/*
 * A fresh context (options: playwright's newContext options) and page, with everything the
 * console says collected in `log` (also the test's log) and errors in `errors`; the context is
 * closed when the test ends. Playwright's own waits (navigation, clicks, screenshots) get the
 * suite's --timeout instead of its 30 s.
 */
export async function openPage(t, browser, { initScript, options } = {}) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1, ...options });
  t.cleanup(() => context.close());
  context.setDefaultTimeout(t.options.timeout * 1000);
  if (initScript) await context.addInitScript(initScript);
  const page = await context.newPage();
  const log = [];
  const errors = [];
  t.log(log);
  page.on('console', (message) => {
    log.push(`[${message.type()}] ${message.text()}`);
    if (message.type() === 'error') {
      const where = message.location().url ? ` (${message.location().url})` : '';
      errors.push(`console error: ${message.text()}${where}`);
    }
  });
  page.on('pageerror', (error) => {
    log.push(`[pageerror] ${error.stack || error.message}`);
    errors.push(`uncaught exception: ${error.message}`);
  });
  const requests = [];
  page.on('request', (request) => requests.push(new URL(request.url()).pathname));
  return { context, page, log, errors, requests };
}

export function assertNoErrors(errors) {
  assert.ok(errors.length === 0, `the page reported errors:\n  ${errors.join('\n  ')}`);
}

/* Waits until <body data-state> leaves "loading"; returns "running" or "error". */
export async function waitForStart(page, timeoutMs) {
  try {
    await page.waitForFunction(() => document.body && document.body.dataset.state !== 'loading',
      null, { timeout: timeoutMs, polling: 200 });
  } catch (e) {
    const status = await page.evaluate(() => document.getElementById('loading-status')?.textContent)
      .catch(() => '?');
    throw new Error(`still on the loading screen after ${timeoutMs / 1000} s (it says "${status}")`);
  }
  return page.evaluate(() => document.body.dataset.state);
}

export async function overlayText(page) {
  return page.evaluate(() => {
    const error = document.getElementById('error');
    return error && !error.hidden ? error.innerText : '';
  });
}

/* Waits for the page to run, with the error overlay's text in the failure if it did not. */
export async function expectRunning(page, timeoutMs) {
  const state = await waitForStart(page, timeoutMs);
  assert.equal(state, 'running', `the page did not start; error overlay says: ${await overlayText(page)}`);
  assert.ok(await page.locator('#loading').isHidden(), 'the loading screen is still visible');
}

export async function stats(page) {
  return page.evaluate(() => Module.skyscapeStats());
}

/*
 * Polls on every animation frame until fn(arg), run in the page, returns that frame's stats (it
 * returns null until then); resolves to those stats, not to a later frame's.
 */
export async function waitForStats(page, fn, arg, timeoutMs, what) {
  try {
    const handle = await page.waitForFunction(fn, arg, { timeout: timeoutMs, polling: 'raf' });
    return await handle.jsonValue();
  } catch (e) {
    const now = await stats(page).then((s) => `frames ${s.frames}, simTime ${s.simTime}, pendingTiles ${s.pendingTiles}`,
      (error) => error.message);
    throw new Error(`${what} within ${timeoutMs / 1000} s (now: ${now})`);
  }
}

/* Waits until the program has drawn more than `frames` frames; resolves to the stats of the first such frame. */
export const waitForFrames = (page, frames, timeoutMs) => waitForStats(page, (n) => {
  const s = Module.skyscapeStats();
  return s.frames > n ? s : null;
}, frames, timeoutMs, `frames did not pass ${frames}`);

/*
 * Waits until the program has simulated `seconds` more than it had at `from` (stats; default:
 * now). It may be paused: then it fails. The stats returned are those of the first frame past it.
 */
export async function waitForSimTime(page, seconds, timeoutMs, from = null) {
  const start = (from ?? await stats(page)).simTime;
  return waitForStats(page, (t) => {
    const s = Module.skyscapeStats();
    return s.simTime >= t ? s : null;
  }, start + seconds, timeoutMs, `simulated time did not pass ${start + seconds} s`);
}

/* Waits until every wanted terrain tile is built and uploaded, then two frames more, so that they are drawn. */
export async function waitForTerrain(page, timeoutMs) {
  const loaded = await waitForStats(page, () => {
    if (document.body.dataset.state !== 'running') return null;
    const s = Module.skyscapeStats();
    return s.frames > 5 && s.tiles > 0 && s.pendingTiles === 0 ? s : null;
  }, null, timeoutMs, 'the terrain did not finish loading');
  return waitForFrames(page, loaded.frames + 1, timeoutMs);
}

/* Resolves once the browser has run `n` animation frames (the page's own, whatever the program does). */
export const animationFrames = (page, n) => page.evaluate((count) => new Promise((resolve) => {
  let seen = 0;
  const tick = () => (++seen >= count ? resolve(seen) : requestAnimationFrame(tick));
  requestAnimationFrame(tick);
}), n);
