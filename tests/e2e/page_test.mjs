#!/usr/bin/env node
// End-to-end test of the Skyscape web page in headless Chromium (SwiftShader WebGL2).
//
//   node tests/e2e/page_test.mjs --dist build/web/dist [--out DIR] [--timeout SECONDS]
//
// Serves DIST in-process on a free 127.0.0.1 port, drives /usr/bin/chromium through
// playwright-core, and ends with one line: "page e2e: N passed, M failed" (exit 1 if M > 0).
// OUT (default build/web/e2e) receives page.png and one console log per test.
// CHROMIUM=/path/to/chrome overrides the browser (default /usr/bin/chromium); none is downloaded.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import zlib from 'node:zlib';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from '../../web/serve.mjs';
import { colourDistance, decodePng, luminance, meanColour, show } from './image.mjs';

const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
// WebGL2 in software through SwiftShader, so the test needs no GPU (slow, but real WebGL2).
const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--enable-unsafe-swiftshader', '--use-angle=swiftshader'];
const VIEWPORT = { width: 1280, height: 720 };
const MIN_FRAMES = 30;

// ---- Command line -------------------------------------------------------------------------

function parseArgs(argv) {
  const options = { dist: null, out: path.join(REPO_ROOT, 'build', 'web', 'e2e'), timeoutS: 60 };
  for (let i = 0; i < argv.length; ++i) {
    const value = () => {
      if (i + 1 >= argv.length) throw new Error(`${argv[i]} needs a value`);
      return argv[++i];
    };
    if (argv[i] === '--dist') options.dist = path.resolve(value());
    else if (argv[i] === '--out') options.out = path.resolve(value());
    else if (argv[i] === '--timeout') options.timeoutS = Number(value());
    else throw new Error(`unknown argument "${argv[i]}"`);
  }
  if (!options.dist) throw new Error('--dist DIR is required');
  for (const file of ['index.html', 'skyscape.js', 'skyscape.wasm']) {
    if (!fs.existsSync(path.join(options.dist, file))) throw new Error(`${options.dist} has no ${file}`);
  }
  if (!(options.timeoutS > 0)) throw new Error('--timeout expects seconds > 0');
  return options;
}

// ---- Page helpers -----------------------------------------------------------------------------

/* A fresh context and page, with everything the console says collected. */
async function openPage(browser, { initScript } = {}) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  if (initScript) await context.addInitScript(initScript);
  const page = await context.newPage();
  const log = [];
  const errors = [];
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

/* Init script: keeps every text (and bar value) the loading screen shows, in window.loadingStatuses. */
function recordLoadingStatus() {
  window.loadingStatuses = [];
  new MutationObserver(() => {
    const status = document.getElementById('loading-status');
    const bar = document.getElementById('loading-progress');
    if (!status || !bar) return;
    const entry = `${status.textContent} (progress ${bar.hasAttribute('value') ? bar.value : 'indeterminate'})`;
    if (window.loadingStatuses.at(-1) !== entry) window.loadingStatuses.push(entry);
  }).observe(document, { subtree: true, childList: true, characterData: true, attributes: true });
}

/* Waits until <body data-state> leaves "loading"; returns "running" or "error". */
async function waitForStart(page, timeoutMs) {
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

async function overlayText(page) {
  return page.evaluate(() => {
    const error = document.getElementById('error');
    return error && !error.hidden ? error.innerText : '';
  });
}

/* Waits for the page to run, with the error overlay's text in the failure if it did not. */
async function expectRunning(page, timeoutMs) {
  const state = await waitForStart(page, timeoutMs);
  assert.equal(state, 'running', `the page did not start; error overlay says: ${await overlayText(page)}`);
  assert.ok(await page.locator('#loading').isHidden(), 'the loading screen is still visible');
}

async function stats(page) {
  return page.evaluate(() => Module.skyscapeStats());
}

async function waitForFrames(page, frames, timeoutMs) {
  try {
    await page.waitForFunction((n) => Module.skyscapeStats().frames > n, frames,
      { timeout: timeoutMs, polling: 250 });
  } catch (e) {
    const now = await stats(page).then((s) => s.frames, (error) => error.message);
    throw new Error(`frames did not pass ${frames} within ${timeoutMs / 1000} s (frames: ${now})`);
  }
  return stats(page);
}

function assertNoErrors(errors) {
  assert.ok(errors.length === 0, `the page reported errors:\n  ${errors.join('\n  ')}`);
}

// ---- Tests -------------------------------------------------------------------------------------

function defineTests(env) {
  const { browser, url, plainUrl, out, timeoutMs } = env;
  const tests = [];
  const test = (name, fn) => tests.push({ name, fn });

  test('a. loads, hides the loading screen, renders sky, ground and HUD', async (t) => {
    const { page, errors } = t.open(await openPage(browser, { initScript: recordLoadingStatus }));
    await page.goto(url);
    await expectRunning(page, timeoutMs);
    const statuses = await page.evaluate(() => window.loadingStatuses);
    t.note(`loading screen said: ${statuses.join(' | ')}`);
    assert.ok(statuses.some((s) => /^Downloading skyscape\.wasm: [\d.]+ [kM]B of [\d.]+ [kM]B \(progress 1\)$/.test(s)),
      'the loading screen never showed the finished download as bytes received of Content-Length');
    assert.ok(statuses.some((s) => s.startsWith('Compiling skyscape.wasm')), 'no "Compiling" step was shown');
    assert.equal(await page.evaluate(() => self.crossOriginIsolated), true,
      'the page is not cross-origin isolated although the server sent COOP/COEP');

    const s = await waitForFrames(page, MIN_FRAMES, timeoutMs);
    t.note(`stats: ${JSON.stringify(s)}`);
    assert.equal(typeof s.frames, 'number');
    assert.equal(typeof s.meanFrameMs, 'number');
    assert.equal(typeof s.worstFrameMs, 'number');
    assert.match(String(s.renderer), /WebGL|OpenGL ES/i, 'renderer should name WebGL / OpenGL ES');
    assert.ok(s.width > 0 && s.height > 0, `drawing buffer is ${s.width}x${s.height}`);

    const png = await page.screenshot({ path: path.join(out, 'page.png') });
    const image = decodePng(png);
    // Sky: top rows, right of where the HUD window sits.
    const sky = meanColour(image, { x0: 0.55, y0: 0.01, x1: 0.98, y1: 0.08 });
    // Ground: the middle-lower part of the view.
    const ground = meanColour(image, { x0: 0.2, y0: 0.75, x1: 0.8, y1: 0.95 });
    // HUD: ImGui's dark, semi-transparent window in the top-left corner (CSS pixels 16..112 x 16..56).
    const hud = meanColour(image, { x0: 16 / VIEWPORT.width, y0: 16 / VIEWPORT.height,
      x1: 112 / VIEWPORT.width, y1: 56 / VIEWPORT.height });
    t.note(`sky ${show(sky)}, ground ${show(ground)}, HUD ${show(hud)}`);
    assert.ok(sky.b > sky.r && sky.b > 100, `top rows are not sky-blue: ${show(sky)}`);
    assert.ok(colourDistance(ground, sky) > 40, `the lower area looks like sky: ${show(ground)} vs ${show(sky)}`);
    assert.ok(colourDistance(hud, sky) > 40 && luminance(hud) < luminance(sky),
      `no dark HUD window at the top left: ${show(hud)} vs sky ${show(sky)}`);
    assertNoErrors(errors);
  });

  test('b. ?seed=notanumber shows a warning banner and the scene still runs', async (t) => {
    const { page, errors } = t.open(await openPage(browser));
    await page.goto(`${url}?seed=notanumber`);
    await expectRunning(page, timeoutMs);
    const banner = page.locator('#warning');
    await banner.waitFor({ state: 'visible', timeout: timeoutMs });
    const text = await banner.innerText();
    t.note(`banner: ${JSON.stringify(text)}`);
    assert.match(text, /seed/i, 'the warning does not mention the seed');

    const before = (await stats(page)).frames;
    const after = await waitForFrames(page, before + 10, timeoutMs);
    t.note(`frames ${before} -> ${after.frames}`);

    await page.click('#warning-dismiss');
    assert.ok(await banner.isHidden(), 'the dismiss button does not hide the banner');
    assertNoErrors(errors);
  });

  test('c. without WebGL2 the page says so instead of loading', async (t) => {
    const { page, requests } = t.open(await openPage(browser, {
      initScript: () => {
        const getContext = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
          return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
        };
      },
    }));
    await page.goto(url);
    assert.equal(await waitForStart(page, timeoutMs), 'error');
    const text = await overlayText(page);
    t.note(`overlay: ${JSON.stringify(text)}`);
    assert.match(text, /no WebGL2/i);
    assert.match(text, /hardware (\(graphics\) )?acceleration/i);
    assert.ok(!requests.includes('/skyscape.wasm'), 'skyscape.wasm was downloaded although WebGL2 is missing');
  });

  test('d. a failed wasm download (network error or HTTP 404) is explained', async (t) => {
    for (const [how, route] of [
      ['blocked', (r) => r.abort()],
      ['404', (r) => r.fulfill({ status: 404, contentType: 'text/plain', body: 'Not found' })],
    ]) {
      const { page } = t.open(await openPage(browser));
      await page.route('**/skyscape.wasm', route);
      await page.goto(url);
      assert.equal(await waitForStart(page, timeoutMs), 'error', `${how}: no error shown`);
      const text = await overlayText(page);
      t.note(`${how}: ${JSON.stringify(text)}`);
      assert.match(text, /could not download skyscape\.wasm/i, `${how}: message does not name the download`);
      if (how === '404') assert.match(text, /404/, 'the HTTP status is not shown');
    }
  });

  test('e. served without cross-origin isolation headers the page also runs', async (t) => {
    const { page, errors } = t.open(await openPage(browser));
    await page.goto(plainUrl);
    await expectRunning(page, timeoutMs);
    assert.equal(await page.evaluate(() => self.crossOriginIsolated), false);
    const s = await waitForFrames(page, MIN_FRAMES, timeoutMs);
    t.note(`frames ${s.frames}, mean ${s.meanFrameMs} ms`);
    assertNoErrors(errors);
  });

  test('f. URL parameters become program arguments', async (t) => {
    const { page } = t.open(await openPage(browser));
    // Only the mapping is checked; skyscape.wasm is held back so the program never starts.
    await page.route('**/skyscape.wasm', () => {});
    await page.goto(`${url}?seed=7&demo&speed=&name=a%20b`);
    const args = await page.evaluate(() => Module.arguments);
    assert.deepEqual(args, ['--seed', '7', '--demo', '--speed', '--name', 'a b']);
  });

  test('g. arrow keys and Space do not scroll the page but still reach the program', async (t) => {
    const { page } = t.open(await openPage(browser));
    await page.route('**/skyscape.wasm', () => {});
    await page.goto(url);
    await page.evaluate(() => {
      window.seenKeys = [];
      const record = (e) => window.seenKeys.push(`${e.type} ${e.key} ${e.defaultPrevented ? 'prevented' : 'default'}`);
      window.addEventListener('keydown', record);
      window.addEventListener('keypress', record);
    });
    for (const key of ['ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight', 'Space', 'KeyW']) await page.keyboard.press(key);
    const seen = await page.evaluate(() => window.seenKeys);
    assert.deepEqual(seen, [
      'keydown ArrowUp prevented', 'keydown ArrowDown prevented',
      'keydown ArrowLeft prevented', 'keydown ArrowRight prevented',
      // Space: keydown is left alone so that the keypress (GLFW's character input) still happens.
      'keydown   default', 'keypress   prevented',
      'keydown w default', 'keypress w default',
    ]);
  });

  test('h. a damaged skyscape.wasm is reported as a compile error', async (t) => {
    const { page } = t.open(await openPage(browser));
    await page.route('**/skyscape.wasm', (r) => r.fulfill({
      status: 200, contentType: 'application/wasm', body: Buffer.from('this is not WebAssembly'),
    }));
    await page.goto(url);
    assert.equal(await waitForStart(page, timeoutMs), 'error');
    const text = await overlayText(page);
    t.note(`overlay: ${JSON.stringify(text)}`);
    assert.match(text, /could not compile skyscape\.wasm/i);
  });

  test('i. Module.skyscapeFatal shows the error overlay with its message', async (t) => {
    const { page } = t.open(await openPage(browser));
    await page.goto(url);
    await expectRunning(page, timeoutMs);
    await page.evaluate(() => Module.skyscapeFatal('Terrain shader failed to compile:\nERROR: 0:1: oops'));
    assert.equal(await page.evaluate(() => document.body.dataset.state), 'error');
    const text = await overlayText(page);
    assert.match(text, /Terrain shader failed to compile:\nERROR: 0:1: oops/);
  });

  test('j. the whole page fits in 1 MB, 400 kB gzipped', async (t) => {
    let raw = 0, gzipped = 0;
    const sizes = [];
    for (const name of fs.readdirSync(env.dist)) {
      const file = path.join(env.dist, name);
      if (!fs.statSync(file).isFile()) continue;
      const bytes = fs.readFileSync(file);
      const packed = zlib.gzipSync(bytes, { level: 9 }).length;
      raw += bytes.length;
      gzipped += packed;
      sizes.push(`${name} ${(bytes.length / 1024).toFixed(1)} kB (${(packed / 1024).toFixed(1)} gz)`);
    }
    t.note(`${(raw / 1024).toFixed(1)} kB, ${(gzipped / 1024).toFixed(1)} kB gzipped: ${sizes.join(', ')}`);
    assert.ok(raw < 1024 * 1024, `the page is ${(raw / 1024).toFixed(1)} kB uncompressed (limit 1024 kB)`);
    assert.ok(gzipped < 400 * 1024, `the page is ${(gzipped / 1024).toFixed(1)} kB gzipped (limit 400 kB)`);
  });

  return tests;
}

// ---- Runner ------------------------------------------------------------------------------------

function withTimeout(promise, ms, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what} timed out after ${ms / 1000} s`)), ms);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

async function runTest(test, out, timeoutMs) {
  const contexts = [];
  const logs = [];
  const notes = [];
  const t = {
    open: (opened) => {
      contexts.push(opened.context);
      logs.push(opened.log);
      return opened;
    },
    note: (text) => notes.push(text),
  };
  const started = Date.now();
  let failure = null;
  try {
    // The whole test, all its page loads included, gets twice the per-wait timeout.
    await withTimeout(test.fn(t), 2 * timeoutMs, test.name);
  } catch (e) {
    failure = e;
  }
  await Promise.all(contexts.map((c) => c.close().catch(() => {})));
  const slug = test.name.split('.')[0];
  fs.writeFileSync(path.join(out, `console-${slug}.txt`), logs.map((l) => l.join('\n')).join('\n----\n') + '\n');

  const seconds = ((Date.now() - started) / 1000).toFixed(1);
  console.log(`${failure ? 'FAIL' : 'ok  '} ${test.name} (${seconds} s)`);
  for (const note of notes) console.log(`       ${note}`);
  if (failure) {
    // Playwright's messages carry a coloured call log; the first part says what went wrong.
    const text = String(failure.message || failure).split('Call log:')[0].replace(/\x1b\[[0-9;]*m/g, '').trim();
    console.log(`       ${text.split('\n').join('\n       ')}`);
  }
  return !failure;
}

async function main() {
  let options;
  try {
    options = parseArgs(process.argv.slice(2));
  } catch (e) {
    console.error(`page_test: ${e.message}\nusage: node tests/e2e/page_test.mjs --dist DIR [--out DIR] [--timeout SECONDS]`);
    console.log('page e2e: 0 passed, 1 failed');
    process.exit(2);
  }
  fs.mkdirSync(options.out, { recursive: true });
  const timeoutMs = options.timeoutS * 1000;

  let passed = 0, failed = 0;
  let isolated = null, plain = null, browser = null;
  const cleanUp = async () => {
    await browser?.close().catch(() => {});
    await isolated?.close();
    await plain?.close();
  };
  // Ctrl-C / SIGTERM: closing the browser ends the running test; no further test starts.
  let interrupted = null;
  for (const signal of ['SIGINT', 'SIGTERM']) {
    process.once(signal, () => {
      interrupted = signal;
      browser?.close().catch(() => {});
    });
  }

  try {
    isolated = await startServer({ dir: options.dist, port: 0, isolation: true });
    plain = await startServer({ dir: options.dist, port: 0, isolation: false });
    browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS,
      handleSIGINT: false, handleSIGTERM: false });
    console.log(`serving ${options.dist} at ${isolated.url} (isolated) and ${plain.url} (plain); Chromium ${browser.version()}`);
    const tests = defineTests({ browser, url: isolated.url, plainUrl: plain.url, dist: options.dist, out: options.out, timeoutMs });
    for (const test of tests) {
      if (interrupted) break;
      if (await runTest(test, options.out, timeoutMs)) ++passed;
      else ++failed;
    }
  } catch (e) {
    console.log(`FAIL setting up: ${e.message}`);
    ++failed;
  } finally {
    await cleanUp();
  }
  if (interrupted) console.log(`stopped by ${interrupted}`);
  console.log(`page e2e: ${passed} passed, ${failed} failed`);
  process.exit(interrupted ? 130 : failed > 0 ? 1 : 0);
}

main();
