#!/usr/bin/env node
// End-to-end test of the Skyscape web page in headless Chromium (SwiftShader WebGL2).
//
//   node tests/e2e/page_test.mjs --dist build/web/dist [--out DIR] [--timeout SECONDS] [--only loads,fullscreen,...]
//
// Serves DIST in-process on a free 127.0.0.1 port, drives /usr/bin/chromium through
// playwright-core, and ends with one line: "page e2e: N passed, M failed" (exit 1 if M > 0).
// A test that cannot run against this build (e.g. a hook it needs is not exported) says
// "skip" with the reason; skips are counted on a line of their own, before the closing one.
// OUT (default build/web/e2e) receives page.png, restored.png (after a lost context),
// far-view.png and one console log per test. Tests judge the program's frames and simulated time (those that judge
// motion fix the time a frame simulates with ?dt=), never the wall clock; --timeout (default 300 s
// x SKYSCAPE_E2E_TIMEOUT_SCALE) bounds each wait, twice that a whole test, as a safety net.
// CHROMIUM=/path/to/chrome overrides the browser (default /usr/bin/chromium); none is downloaded.
import assert from 'node:assert/strict';
import path from 'node:path';
import { closePageRig, startPageRig } from './browser.mjs';
import { colourDistance, decodePng, luminance, meanColour, show, skyBelowSkyline } from './image.mjs';
import { animationFrames, assertNoErrors, expectRunning, openPage, overlayText, stats, VIEWPORT, waitForFrames,
  waitForSimTime, waitForStart, waitForStats, waitForTerrain } from './page.mjs';
import { fitsBudget, kB, PAGE_BUDGET, pageSize } from './page_bench.mjs';
import { folderWith, REPO_ROOT, runSuite, test, timeoutOption } from './runner.mjs';

const MIN_FRAMES = 30;
// Tests of the page's controls, not of the picture, run small and near-sighted: software WebGL
// then draws several frames a second instead of two or three, and input events (which wait
// for a frame to end) arrive sooner.
const SMALL = { viewport: { width: 640, height: 360 } };
const NEAR = 'view=512';
// Tests that judge motion fix the simulated time per frame, so that a slow frame (a busy
// machine) simulates no more than a quick one: the same flight, only slower to watch.
const FIXED_DT = 'dt=0.04';
// In the air: the default start stands on a runway, where there is no air to steer with.
const IN_FLIGHT = 'runway-start=off';
// The tests that click the HUD's rows at fixed pixels: in the air (on the runway an "ON THE
// GROUND" line heads the HUD and moves the rows below it), in the full layout the pixels were
// measured in, and without the start panel over the view.
const HUD_ROWS = `${IN_FLIGHT}&start-panel=off&hud-layout=full`;
// The default world (continents, seed 1) has sea around the origin; the tests that need ground
// fly from here (the land nearest the origin), on a plain that rises gently towards heading 200
// (as in the desktop tests).
const LAND = { x: -3000, ground: 41.1, z: 3000, heading: 200 };

// Set up once for all tests (setup, below): the page's addresses and the timeout of each wait.
let url, plainUrl, timeoutMs;

/* Init script: keeps every text (and bar value) the loading screen shows, in window.loadingStatuses,
   and the texts it had when the browser was about to paint (at each animation frame), in
   window.paintedStatuses. */
function recordLoadingStatus() {
  window.loadingStatuses = [];
  window.paintedStatuses = [];
  const painted = () => {
    const status = document.getElementById('loading-status');
    if (status && window.paintedStatuses.at(-1) !== status.textContent) window.paintedStatuses.push(status.textContent);
    if (document.body?.dataset.state !== 'running') requestAnimationFrame(painted);
  };
  requestAnimationFrame(painted);
  new MutationObserver(() => {
    const status = document.getElementById('loading-status');
    const bar = document.getElementById('loading-progress');
    if (!status || !bar) return;
    const entry = `${status.textContent} (progress ${bar.hasAttribute('value') ? bar.value : 'indeterminate'})`;
    if (window.loadingStatuses.at(-1) !== entry) window.loadingStatuses.push(entry);
  }).observe(document, { subtree: true, childList: true, characterData: true, attributes: true });
}

/* Sky in the top rows (right of the HUD), something else in the lower middle of the view. */
function checkSkyAndGround(t, png) {
  const image = decodePng(png);
  const sky = meanColour(image, { x0: 0.55, y0: 0.01, x1: 0.98, y1: 0.08 });
  const ground = meanColour(image, { x0: 0.2, y0: 0.75, x1: 0.8, y1: 0.95 });
  t.note(`sky ${show(sky)}, ground ${show(ground)}`);
  assert.ok(sky.b > sky.r && sky.b > 100, `top rows are not sky-blue: ${show(sky)}`);
  assert.ok(colourDistance(ground, sky) > 40, `the lower area looks like sky: ${show(ground)} vs ${show(sky)}`);
}

const isVisible = (page, selector) => page.locator(selector).isVisible();

// ---- Tests -------------------------------------------------------------------------------------

test('loads: loads, hides the loading screen, renders sky, ground and HUD', async (t) => {
  const { page, errors } = await t.open({ initScript: recordLoadingStatus });
  await page.goto(url);
  await expectRunning(page, timeoutMs);
  const statuses = await page.evaluate(() => window.loadingStatuses);
  t.note(`loading screen said: ${statuses.join(' | ')}`);
  assert.ok(statuses.some((s) => /^Downloading skyscape-mt\.wasm: [\d.]+ [kM]B of [\d.]+ [kM]B \(progress 1\)$/.test(s)),
    'the loading screen never showed the finished download as bytes received of Content-Length');
  assert.ok(statuses.some((s) => s.startsWith('Compiling skyscape-mt.wasm')),
    'no "Compiling" step was shown for the worker-thread build');
  // The program's own steps (core/report/startup_log.h), each on the screen while it ran: the
  // browser painted each, in order.
  const painted = await page.evaluate(() => window.paintedStatuses);
  t.note(`painted: ${painted.join(' | ')}`);
  const steps = [/^Starting the program/, /^Making the world/, /^Compiling the shaders/, /^Baking the air/, /^Building the terrain in view/];
  let at = -1;
  for (const step of steps) {
    const found = painted.findIndex((s, i) => i > at && step.test(s));
    assert.ok(found > at, `the loading screen was never painted saying ${step} after "${painted[at] ?? 'nothing'}"`);
    at = found;
  }
  assert.equal(await page.evaluate(() => self.crossOriginIsolated), true,
    'the page is not cross-origin isolated although the server sent COOP/COEP');

  const s = await waitForFrames(page, MIN_FRAMES, timeoutMs);
  t.note(`stats: ${JSON.stringify(s)}`);
  assert.equal(typeof s.frames, 'number');
  assert.equal(typeof s.meanFrameMs, 'number');
  assert.equal(typeof s.worstFrameMs, 'number');
  assert.match(String(s.renderer), /WebGL|OpenGL ES/i, 'renderer should name WebGL / OpenGL ES');
  assert.ok(s.width > 0 && s.height > 0, `drawing buffer is ${s.width}x${s.height}`);
  assert.equal(s.workers, 2, 'the cross-origin isolated page should build terrain on 2 worker threads');

  // The picture once the view's terrain is in (the workers build it at the machine's pace).
  const loaded = await waitForTerrain(page, timeoutMs);
  t.note(`terrain loaded by frame ${loaded.frames}: ${loaded.tiles} tiles`);
  const png = await page.screenshot({ path: path.join(t.out, 'page.png') });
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
  assert.ok(await isVisible(page, '#copy-link') && await isVisible(page, '#fullscreen'), 'the toolbar is not shown');
  assert.ok(!(await isVisible(page, '#touch-controls')), 'touch controls are shown on a screen without touch');
  assertNoErrors(errors);
});

test('bad-parameter: ?seed=notanumber shows a warning banner and the scene still runs', async (t) => {
  const { page, errors } = await t.open();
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

test('no-webgl2: without WebGL2 the page says so instead of loading', async (t) => {
  const { page, requests } = await t.open({
    initScript: () => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
        return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
      };
    },
  });
  await page.goto(url);
  assert.equal(await waitForStart(page, timeoutMs), 'error');
  const text = await overlayText(page);
  t.note(`overlay: ${JSON.stringify(text)}`);
  assert.match(text, /no WebGL2/i);
  assert.match(text, /hardware (\(graphics\) )?acceleration/i);
  assert.ok(!requests.includes('/skyscape.wasm'), 'skyscape.wasm was downloaded although WebGL2 is missing');
});

test('no-simd: without WebAssembly SIMD the page says so instead of loading', async (t) => {
  const { page, requests } = await t.open({
    initScript: () => {
      // A browser without SIMD validates no module that uses it (the shell's probe is one).
      const validate = WebAssembly.validate;
      WebAssembly.validate = (bytes) => (new Uint8Array(bytes).includes(253) ? false : validate(bytes));
    },
  });
  await page.goto(url);
  assert.equal(await waitForStart(page, timeoutMs), 'error');
  const text = await overlayText(page);
  t.note(`overlay: ${JSON.stringify(text)}`);
  assert.match(text, /no WebAssembly SIMD/i);
  assert.match(text, /update the browser/i);
  assert.ok(!requests.includes('/skyscape.wasm'), 'skyscape.wasm was downloaded although SIMD is missing');
});

test('failed-download: a failed wasm download (network error or HTTP 404) is explained', async (t) => {
  for (const [how, route] of [
    ['blocked', (r) => r.abort()],
    ['404', (r) => r.fulfill({ status: 404, contentType: 'text/plain', body: 'Not found' })],
  ]) {
    const { page } = await t.open();
    await page.route(/\/skyscape(-mt)?\.wasm$/, route);
    await page.goto(url);
    assert.equal(await waitForStart(page, timeoutMs), 'error', `${how}: no error shown`);
    const text = await overlayText(page);
    t.note(`${how}: ${JSON.stringify(text)}`);
    assert.match(text, /could not download skyscape(-mt)?\.wasm/i, `${how}: message does not name the download`);
    if (how === '404') assert.match(text, /404/, 'the HTTP status is not shown');
  }
});

test('not-isolated: served without cross-origin isolation headers the page also runs', async (t) => {
  const { page, errors } = await t.open();
  await page.goto(plainUrl);
  await expectRunning(page, timeoutMs);
  assert.equal(await page.evaluate(() => self.crossOriginIsolated), false);
  const s = await waitForFrames(page, MIN_FRAMES, timeoutMs);
  t.note(`frames ${s.frames}, mean ${s.meanFrameMs} ms, ${s.workers} worker threads (time-sliced terrain)`);
  assert.equal(s.workers, 0, 'without isolation the single-thread build should run');
  assertNoErrors(errors);
});

test('url-arguments: URL parameters become program arguments', async (t) => {
  const { page } = await t.open();
  // Only the mapping is checked; skyscape.wasm is held back so the program never starts.
  await page.route(/\/skyscape(-mt)?\.wasm$/, () => {});
  await page.goto(`${url}?seed=7&demo&speed=&name=a%20b&=5`);
  const args = await page.evaluate(() => Module.arguments);
  // One argument a parameter, so the program can name a parameter without a name (?=5).
  assert.deepEqual(args, ['--seed=7', '--demo', '--speed', '--name=a b', '--=5']);
});

test('no-scroll: arrow keys and Space do not scroll the page but still reach the program', async (t) => {
  const { page } = await t.open();
  await page.route(/\/skyscape(-mt)?\.wasm$/, () => {});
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

test('damaged-wasm: a damaged skyscape.wasm is reported as a compile error', async (t) => {
  const { page } = await t.open();
  await page.route(/\/skyscape(-mt)?\.wasm$/, (r) => r.fulfill({
    status: 200, contentType: 'application/wasm', body: Buffer.from('this is not WebAssembly'),
  }));
  await page.goto(url);
  assert.equal(await waitForStart(page, timeoutMs), 'error');
  const text = await overlayText(page);
  t.note(`overlay: ${JSON.stringify(text)}`);
  assert.match(text, /could not compile skyscape(-mt)?\.wasm/i);
});

test('fatal: Module.skyscapeFatal shows the error overlay with its message', async (t) => {
  const { page } = await t.open();
  await page.goto(url);
  await expectRunning(page, timeoutMs);
  await page.evaluate(() => Module.skyscapeFatal('Terrain shader failed to compile:\nERROR: 0:1: oops'));
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'error');
  const text = await overlayText(page);
  assert.match(text, /Terrain shader failed to compile:\nERROR: 0:1: oops/);
});

test('page-size: the whole page fits in 1 MB, 400 kB gzipped', async (t) => {
  // One download: the shared files and one build (skyscape, or skyscape-mt where it is built).
  const size = pageSize(t.options.dist);
  t.note(size.files.map((f) => `${f.name} ${kB(f.raw)} (${kB(f.gzip)} gz)`).join(', '));
  assert.ok(size.downloads.length > 0, 'no .wasm in the page');
  for (const d of size.downloads) {
    t.note(`with ${d.build}: ${kB(d.raw)}, ${kB(d.gzip)} gzipped`);
    assert.ok(fitsBudget(d), `the page with ${d.build} is ${kB(d.raw)} uncompressed, ${kB(d.gzip)} gzipped ` +
      `(limits ${kB(PAGE_BUDGET.raw)}, ${kB(PAGE_BUDGET.gzip)})`);
  }
});

test('fullscreen: the fullscreen button, F11 and a double-click on the view toggle fullscreen', async (t) => {
  const { page, errors } = await t.open({ options: SMALL });
  await page.goto(`${url}?${NEAR}`);
  await expectRunning(page, timeoutMs);
  const waitFullscreen = async (on, how) => {
    try {
      // The element changes first; the button follows at the fullscreenchange event, a moment later.
      await page.waitForFunction((want) => (document.fullscreenElement === document.documentElement) === want &&
        document.getElementById('fullscreen').getAttribute('aria-pressed') === String(want),
        on, { timeout: timeoutMs, polling: 50 });
    } catch (e) {
      const now = await page.evaluate(() => ({ fullscreen: document.fullscreenElement !== null,
        pressed: document.getElementById('fullscreen').getAttribute('aria-pressed') }));
      throw new Error(`${how} did not ${on ? 'enter' : 'leave'} fullscreen (now ${JSON.stringify(now)})`);
    }
  };
  await page.click('#fullscreen');
  await waitFullscreen(true, 'the button');
  await page.click('#fullscreen');
  await waitFullscreen(false, 'the button');

  await page.evaluate(() => {
    window.f11 = [];
    window.addEventListener('keydown', (e) => { if (e.key === 'F11') window.f11.push(e.defaultPrevented); });
  });
  await page.keyboard.press('F11');
  await waitFullscreen(true, 'F11');
  await page.keyboard.press('F11');
  await waitFullscreen(false, 'F11');
  assert.deepEqual(await page.evaluate(() => window.f11), [true, true], 'F11 was left to the browser');

  await page.dblclick('#canvas');
  await waitFullscreen(true, 'a double-click on the view');
  await page.dblclick('#canvas');
  await waitFullscreen(false, 'a double-click on the view');
  assertNoErrors(errors);
});

test('copy-link: "Copy link" copies a link to this place, and opening it starts there', async (t) => {
  const { page, context, errors } = await t.open({ options: SMALL });
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(url).origin });
  // Not the default world, so the link must name it to open the same one.
  await page.goto(`${url}?seed=42&terrain=continents&pos=100,300,-50&heading=90&time=18.5&moon=12.5&${NEAR}`);
  await expectRunning(page, timeoutMs);
  // Paused (P), the program stays where the link says, so the two can be compared exactly.
  await page.keyboard.press('KeyP');
  await page.waitForFunction(() => Module.skyscapeStats().paused, null, { timeout: timeoutMs, polling: 100 });
  const s = await stats(page);
  await page.click('#copy-link');
  await page.locator('#toast').waitFor({ state: 'visible', timeout: timeoutMs });
  const link = await page.evaluate(() => navigator.clipboard.readText());
  t.note(`copied ${link} at ${JSON.stringify({ position: s.position, headingDeg: s.headingDeg, timeOfDay: s.timeOfDay })}`);

  const copied = new URL(link);
  assert.equal(`${copied.origin}${copied.pathname}`, url, 'the link is not to this page');
  const keys = ['seed', 'pos', 'heading', ...(typeof s.timeOfDay === 'number' ? ['time'] : []),
    ...(typeof s.moonAge === 'number' ? ['moon'] : []), 'terrain'];
  assert.deepEqual([...copied.searchParams.keys()], keys);
  assert.equal(copied.searchParams.get('seed'), '42');
  assert.equal(copied.searchParams.get('terrain'), 'continents');
  assert.deepEqual(copied.searchParams.get('pos').split(',').map(Number), s.position.map((v) => Number(v.toFixed(1))));
  assert.equal(Number(copied.searchParams.get('heading')), Number(s.headingDeg.toFixed(1)));
  if (typeof s.timeOfDay === 'number') assert.equal(Number(copied.searchParams.get('time')), Number(s.timeOfDay.toFixed(2)));
  else t.note('stats have no timeOfDay: the link has no time');
  assert.equal(s.moonAge, 12.5, 'the moon\'s age in the address');
  assert.equal(Number(copied.searchParams.get('moon')), 12.5, 'the link keeps the night\'s moon');

  // Without the clipboard (refused, or an insecure origin) the link is shown, selected.
  await page.evaluate(() => {
    navigator.clipboard.writeText = () => Promise.reject(new DOMException('refused', 'NotAllowedError'));
  });
  await page.click('#copy-link');
  await page.locator('#share').waitFor({ state: 'visible', timeout: timeoutMs });
  const box = await page.evaluate(() => {
    const input = document.getElementById('share-url');
    return { value: input.value, focused: document.activeElement === input,
      selected: input.selectionStart === 0 && input.selectionEnd === input.value.length };
  });
  assert.deepEqual(box, { value: link, focused: true, selected: true });
  await page.click('#share-close');
  assert.ok(!(await isVisible(page, '#share')), 'the close button does not hide the link box');

  await page.goto(link);
  await expectRunning(page, timeoutMs);
  const there = await stats(page);
  const linkPos = copied.searchParams.get('pos').split(',').map(Number);
  const distance = Math.hypot(...there.position.map((v, i) => v - linkPos[i]));
  t.note(`opened: ${JSON.stringify({ position: there.position, headingDeg: there.headingDeg, simTime: there.simTime })}`);
  assert.equal(there.seed, 42);
  assert.equal(there.terrain, 'continents', 'the link opened another world');
  // It flies on from there: at most cruise speed (50 m/s) times the time it has flown.
  assert.ok(distance <= 60 * there.simTime + 0.2, `started ${distance.toFixed(1)} m from the link's position after ${there.simTime} s`);
  assert.ok(Math.abs(there.headingDeg - Number(copied.searchParams.get('heading'))) < 0.5, 'the heading differs');
  if (typeof s.timeOfDay === 'number') assert.equal(there.timeOfDay, s.timeOfDay);
  assertNoErrors(errors);
});

test('refusals: refused fullscreen, pointer lock and clipboard are notices, and the scene flies on', async (t) => {
  // The browser refuses as headless Chromium does without a user gesture, set up before the
  // page loads. The window fills the screen (as when fullscreen), so that the program's
  // resize makes Emscripten's GLFW ask for fullscreen by itself.
  const { page, log, errors } = await t.open({
    options: { ...SMALL, screen: SMALL.viewport },
    initScript: () => {
      window.refusals = [];
      window.notices = [];
      const refuse = (what) => function refusedRequest() {
        window.refusals.push(what);
        return Promise.reject(new TypeError('Permissions check failed'));
      };
      Element.prototype.requestFullscreen = refuse('fullscreen');
      Element.prototype.requestPointerLock = refuse('pointer lock');
      if (self.Clipboard) Clipboard.prototype.writeText = refuse('clipboard');
      // Every text the toast shows, in order.
      document.addEventListener('DOMContentLoaded', () => {
        const toast = document.getElementById('toast');
        new MutationObserver(() => { if (!toast.hidden) window.notices.push(toast.textContent); })
          .observe(toast, { attributes: true, childList: true, characterData: true, subtree: true });
      });
    },
  });
  await page.goto(`${url}?${NEAR}`);
  await expectRunning(page, timeoutMs);
  await waitForFrames(page, 2, timeoutMs);

  const stillRunning = async (after) => {
    const state = await page.evaluate(() => document.body.dataset.state);
    assert.equal(state, 'running', `after ${after} the page stopped: ${await overlayText(page)}`);
  };
  const count = (what) => page.evaluate((w) => window.refusals.filter((r) => r === w).length, what);
  /* Does action, then waits for one more refusal of `what` and a notice matching `notice`. */
  const refusedWithNotice = async (after, what, notice, action) => {
    const refusalsBefore = await count(what);
    const noticesBefore = await page.evaluate(() => window.notices.length);
    await action();
    try {
      await page.waitForFunction(([w, n]) => window.refusals.filter((r) => r === w).length > n, [what, refusalsBefore],
        { timeout: timeoutMs, polling: 50 });
    } catch (e) {
      throw new Error(`${after} did not ask for ${what}`);
    }
    try {
      await page.waitForFunction(([n, source]) => window.notices.slice(n).some((text) => new RegExp(source, 'i').test(text)),
        [noticesBefore, notice.source], { timeout: timeoutMs, polling: 50 });
    } catch (e) {
      await stillRunning(after);
      throw new Error(`after ${after} no notice matching ${notice} was shown (notices: ${JSON.stringify(await page.evaluate(() => window.notices))})`);
    }
    await stillRunning(after);
  };

  await refusedWithNotice('the fullscreen button', 'fullscreen', /fullscreen/, () => page.click('#fullscreen'));
  await refusedWithNotice('F11', 'fullscreen', /fullscreen/, () => page.keyboard.press('F11'));
  await refusedWithNotice('a double-click on the view', 'fullscreen', /fullscreen/, () => page.dblclick('#canvas'));
  // The glue asks for pointer lock from a script, and ignores the promise it gets back.
  await refusedWithNotice('a pointer lock request', 'pointer lock', /mouse/, () => page.evaluate(() => {
    document.getElementById('canvas').requestPointerLock();
  }));
  // A refusal from anywhere else that nobody handles is a notice too, not "Skyscape stopped".
  await page.evaluate(() => {
    Promise.reject(new DOMException('Write permission denied.', 'NotAllowedError'));
  });

  // Without the clipboard the link box is the notice.
  const clipboardRefusals = await count('clipboard');
  await page.click('#copy-link');
  await page.locator('#share').waitFor({ state: 'visible', timeout: timeoutMs });
  assert.equal(await count('clipboard'), clipboardRefusals + 1, 'the clipboard was not asked');
  assert.match(await page.inputValue('#share-url'), /\?seed=/, 'the link box holds no link');
  await page.click('#share-close');
  await stillRunning('"Copy link"');

  // The window keeps the screen's size across a resize: the program passes that size to GLFW,
  // whose own fullscreen request must neither stop the page nor take the canvas out of it.
  await page.setViewportSize({ width: SMALL.viewport.width + 1, height: SMALL.viewport.height });
  await page.waitForFunction((w) => Module.skyscapeStats().width === w, SMALL.viewport.width + 1, { timeout: timeoutMs, polling: 50 });
  await page.setViewportSize(SMALL.viewport);
  await page.waitForFunction((w) => Module.skyscapeStats().width === w, SMALL.viewport.width, { timeout: timeoutMs, polling: 50 });
  const s1 = await stats(page);
  const s2 = await waitForFrames(page, s1.frames + 5, timeoutMs);
  await stillRunning('resizing to the screen\'s size');
  assert.equal(await page.evaluate(() => document.getElementById('canvas').parentElement === document.body), true,
    'the canvas was moved out of the page');
  assert.equal(await page.evaluate(() => document.fullscreenElement), null, 'something went fullscreen');

  // The scene still runs: frames and simulated time advance, no error overlay.
  const s3 = await waitForSimTime(page, 0.5, timeoutMs);
  t.note(`refusals: ${JSON.stringify(await page.evaluate(() => window.refusals))}`);
  t.note(`notices: ${JSON.stringify([...new Set(await page.evaluate(() => window.notices))])}`);
  t.note(`frames ${s1.frames} -> ${s2.frames} -> ${s3.frames} after the resize, simTime ${s3.simTime.toFixed(1)} s`);
  assert.ok(s3.frames > s2.frames, 'frames stopped advancing');
  assert.ok(await page.locator('#error').isHidden(), 'the error overlay is shown');
  assert.ok(log.some((line) => /refused \(TypeError: Permissions check failed\)/.test(line)), 'the refusals were not logged');
  assertNoErrors(errors);  // handled refusals are warnings, not uncaught errors
});

test('touch: on a touch screen a stick steers pitch and roll, a slider sets the throttle and a button holds the brakes', async (t) => {
  const { page, errors } = await t.open({
    options: { viewport: { width: 640, height: 400 }, hasTouch: true, isMobile: true },
  });
  // In the air: on the runway the stick has no air to steer with.
  await page.goto(`${url}?${NEAR}&${FIXED_DT}&${IN_FLIGHT}`);
  await expectRunning(page, timeoutMs);
  await page.locator('#stick').waitFor({ state: 'visible', timeout: timeoutMs });
  assert.ok(await isVisible(page, '#throttle'), 'no throttle slider');
  await page.evaluate(() => {
    window.touchCalls = [];
    // The glue's export binds itself on its first call, replacing Module._skyscape_set_touch;
    // call it once (a release, as if untouched) so that the recorder below stays in place.
    Module._skyscape_set_touch(0, 0, 0, 0);
    const setTouch = Module._skyscape_set_touch;
    Module._skyscape_set_touch = (...args) => {
      // With the stats of the last frame drawn: the next frame is the first one steered so.
      window.touchCalls.push({ args, stats: Module.skyscapeStats() });
      return setTouch(...args);
    };
  });
  const lastCall = () => page.evaluate(() => window.touchCalls.at(-1));
  const angles = (s) => `roll ${s.rollDeg.toFixed(1)}, pitch ${s.pitchDeg.toFixed(1)} deg`;
  // Each effect is judged over a window of simulated time that starts where the input did.
  const WINDOW_S = 0.8;

  // Untouched, the plane flies level.
  const s0 = await waitForSimTime(page, 0, timeoutMs);
  const s1 = await waitForSimTime(page, WINDOW_S, timeoutMs, s0);
  t.note(`untouched: ${angles(s0)} -> ${angles(s1)} over ${(s1.simTime - s0.simTime).toFixed(1)} s`);
  assert.ok(Math.abs(s1.rollDeg - s0.rollDeg) < 1 && Math.abs(s1.pitchDeg - s0.pitchDeg) < 1, 'the plane turns untouched');

  // A finger on the stick, pushed up and right: nose up, right wing down.
  const cdp = await page.context().newCDPSession(page);
  const stick = await page.locator('#stick').boundingBox();
  const centre = { x: stick.x + stick.width / 2, y: stick.y + stick.height / 2 };
  const reach = stick.width / 2;
  const finger = (type, x, y) => cdp.send('Input.dispatchTouchEvent',
    { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }] });
  await finger('touchStart', centre.x, centre.y);
  await finger('touchMove', centre.x + 0.2 * reach, centre.y - 0.2 * reach);
  await finger('touchMove', centre.x + 0.4 * reach, centre.y - 0.4 * reach);
  // Moves are delivered with the next animation frame.
  await page.waitForFunction(() => window.touchCalls.at(-1).args[0] > 0.3, null, { timeout: timeoutMs, polling: 50 })
    .catch(() => {});
  const { args: held, stats: before } = await lastCall();
  t.note(`stick held: set_touch(${held.map((v) => v.toFixed(2)).join(', ')})`);
  assert.ok(Math.abs(held[0] - 0.4) < 0.05 && Math.abs(held[1] - 0.4) < 0.05 && held[3] === 1,
    `the stick sent ${held} for (0.4, 0.4)`);
  const s2 = await waitForSimTime(page, WINDOW_S, timeoutMs, before);
  t.note(`stick held: ${angles(before)} -> ${angles(s2)} over ${(s2.simTime - before.simTime).toFixed(2)} s, ` +
    `frames ${before.frames} -> ${s2.frames}`);
  assert.ok(s2.rollDeg - before.rollDeg > 5, `the plane did not roll right: ${angles(before)} -> ${angles(s2)}`);
  assert.ok(s2.pitchDeg - before.pitchDeg > 2, `the nose did not rise: ${angles(before)} -> ${angles(s2)}`);

  // Let go: the knob springs back, and the assist rolls the wings back towards level (the
  // default aero model). The slider, not yet used, says -1: it leaves the lever where it is.
  await finger('touchEnd');
  const released = await lastCall();
  assert.deepEqual(released.args, [0, 0, -1, 0], 'letting go did not release the touch controls');
  assert.deepEqual(await page.evaluate(() => {
    const style = getComputedStyle(document.getElementById('stick'));
    return [style.getPropertyValue('--stick-x').trim(), style.getPropertyValue('--stick-y').trim()];
  }), ['0', '0'], 'the stick did not recentre');
  const s3 = await waitForSimTime(page, 0.1, timeoutMs, released.stats);
  const s4 = await waitForSimTime(page, WINDOW_S, timeoutMs, s3);
  t.note(`let go: ${angles(s3)} -> ${angles(s4)}`);
  assert.ok(s4.rollDeg < s3.rollDeg - 5 && s4.rollDeg > -5,
    `the wings did not roll back towards level after letting go: ${angles(s3)} -> ${angles(s4)}`);

  // Untouched, the slider shows the lever where the start trimmed it.
  const shown = await page.waitForFunction(() => {
    const value = Number(getComputedStyle(document.getElementById('throttle')).getPropertyValue('--throttle'));
    return Math.abs(value - Module.skyscapeStats().throttle) < 0.01 ? value : null;
  }, null, { timeout: timeoutMs, polling: 100 }).then((handle) => handle.jsonValue())
    .catch(() => { throw new Error("the slider does not show the lever's position"); });
  t.note(`the slider shows ${shown}`);
  assert.ok(shown > 0.1, `the slider shows ${shown}, not the start's trim`);
  // A tap near the top of the slider: the throttle lever at full (aero's lever is where the
  // slider is), which stays after the finger lifts.
  const slider = await page.locator('#throttle').boundingBox();
  await page.touchscreen.tap(slider.x + slider.width / 2, slider.y + 4);
  const { args: throttle, stats: s5 } = await lastCall();
  assert.ok(throttle[2] > 0.95 && throttle[3] === 1, `the slider sent ${throttle} for its top`);
  const s6 = await waitForSimTime(page, WINDOW_S, timeoutMs, s5);
  t.note(`full throttle: lever ${s5.throttle.toFixed(2)} -> ${s6.throttle.toFixed(2)}, ${s5.speed.toFixed(1)} -> ${s6.speed.toFixed(1)} m/s`);
  assert.equal(s6.flight, 'aero');
  assert.ok(s5.throttle < 0.5 && s6.throttle > 0.95, `the slider's top did not open the lever: ${s5.throttle} -> ${s6.throttle}`);

  // The brake button holds the wheel brakes (B) while a finger is on it, and lets go with it.
  const brakes = await page.locator('#brakes').boundingBox();
  await finger('touchStart', brakes.x + brakes.width / 2, brakes.y + brakes.height / 2);
  await waitForStats(page, () => (Module.skyscapeStats().brakes ? true : null), null, timeoutMs, 'the brake button held no brakes');
  await finger('touchEnd');
  await waitForStats(page, () => (Module.skyscapeStats().brakes ? null : true), null, timeoutMs, 'the brakes stayed on after the finger lifted');
  assertNoErrors(errors);
});

// The phone's repro: a modest drag (40 x 30 px down-left on a 390 x 844 screen) held for 2 s had
// the plane inverted at 136 degrees of bank; the stick's response curve makes it a modest bank,
// and letting go the assist rolls the wings back to level.
test('phone-stick: a modest drag on a phone is a modest bank, and letting go levels the wings', async (t) => {
  const { page, errors } = await t.open({
    options: { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true },
  });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}&pos=0,2500,0`);  // high above any ground
  await expectRunning(page, timeoutMs);
  await page.locator('#stick').waitFor({ state: 'visible', timeout: timeoutMs });
  const cdp = await page.context().newCDPSession(page);
  const stick = await page.locator('#stick').boundingBox();
  const centre = { x: stick.x + stick.width / 2, y: stick.y + stick.height / 2 };
  const finger = (type, x, y) => cdp.send('Input.dispatchTouchEvent',
    { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }] });
  const start = await waitForSimTime(page, 0.2, timeoutMs);
  await finger('touchStart', centre.x, centre.y);
  await finger('touchMove', centre.x - 20, centre.y + 15);
  await finger('touchMove', centre.x - 40, centre.y + 30);
  const held = await waitForSimTime(page, 2.0, timeoutMs, start);
  t.note(`after 2 s of the drag (stick ${stick.width} px): roll ${held.rollDeg.toFixed(1)}, pitch ${held.pitchDeg.toFixed(1)} deg`);
  assert.ok(held.rollDeg < -10, `the drag did not bank the plane left: ${held.rollDeg}`);
  // Without the curve the same drag banks it 84 degrees here (in the thinner air of 2.5 km; 136 at
  // the default start), with it 49.
  assert.ok(held.rollDeg > -70, `a modest drag rolled the plane past 70 degrees: ${held.rollDeg}`);
  await finger('touchEnd');
  const level = await waitForSimTime(page, 5.0, timeoutMs, held);
  t.note(`5 s after letting go: roll ${level.rollDeg.toFixed(1)}, pitch ${level.pitchDeg.toFixed(1)} deg`);
  assert.ok(Math.abs(level.rollDeg) < 10, `the assist did not level the wings: ${level.rollDeg}`);
  assert.ok(!level.crashed, 'it crashed');
  assertNoErrors(errors);
});

test('drawing-buffer: the drawing buffer is CSS size x devicePixelRatio and follows window resizes', async (t) => {
  const { page, errors } = await t.open({
    options: { viewport: { width: 800, height: 600 }, deviceScaleFactor: 2 },
  });
  await page.goto(url);
  await expectRunning(page, timeoutMs);
  const size = async () => {
    const s = await stats(page);
    const canvas = await page.evaluate(() => [document.getElementById('canvas').width, document.getElementById('canvas').height]);
    return `${s.width}x${s.height} (canvas ${canvas[0]}x${canvas[1]})`;
  };
  const first = await size();
  t.note(`800x600 CSS px at devicePixelRatio 2: ${first}`);
  assert.equal(first, '1600x1200 (canvas 1600x1200)');
  await page.setViewportSize({ width: 1000, height: 500 });
  try {
    await page.waitForFunction(() => Module.skyscapeStats().width === 2000, null, { timeout: timeoutMs, polling: 100 });
  } catch (e) {
    throw new Error(`after resizing to 1000x500 the drawing buffer is ${await size()}`);
  }
  const resized = await size();
  t.note(`resized to 1000x500: ${resized}`);
  assert.equal(resized, '2000x1000 (canvas 2000x1000)');
  assertNoErrors(errors);
});

test('context-loss: a lost WebGL context pauses the scene with a notice, and it carries on once restored', async (t) => {
  const { page, errors, log } = await t.open({ options: { viewport: { width: 800, height: 450 } } });
  await page.goto(url);
  await expectRunning(page, timeoutMs);
  const before = await waitForFrames(page, 5, timeoutMs);
  // The canvas hands back the context the program draws with.
  await page.evaluate(() => {
    window.loseContext = document.getElementById('canvas').getContext('webgl2').getExtension('WEBGL_lose_context');
    window.loseContext.loseContext();
  });
  await page.locator('#context-lost').waitFor({ state: 'visible', timeout: timeoutMs });
  const notice = await page.locator('#context-lost').innerText();
  t.note(`notice: ${JSON.stringify(notice)}`);
  assert.match(notice, /Graphics context lost/);
  // While the browser runs 30 animation frames (each one a chance to draw), the program draws none.
  const lost1 = (await stats(page)).frames;
  const ticks = await animationFrames(page, 30);
  const lost2 = (await stats(page)).frames;
  t.note(`frames: ${before.frames} before (tiles ${before.tiles}, ${before.drawCalls} draw calls), ` +
    `${lost1} -> ${lost2} while lost, over ${ticks} animation frames of the browser`);
  assert.ok(lost2 - lost1 <= 1, `the scene kept drawing without a context (${lost1} -> ${lost2} frames)`);
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'running', 'a lost context was treated as fatal');

  const restoredAt = log.length;
  await page.evaluate(() => window.loseContext.restoreContext());
  await page.locator('#context-lost').waitFor({ state: 'hidden', timeout: timeoutMs });
  await waitForFrames(page, lost2 + 15, timeoutMs);
  // The terrain is streamed again from scratch: judged once it is all in.
  const after = await waitForTerrain(page, timeoutMs);
  t.note(`restored: frames ${after.frames}, tiles ${after.tiles} (${after.pendingTiles} pending), ${after.drawCalls} draw calls`);
  // Objects left from the lost context make WebGL warn (warnings, not errors, in the console).
  // Deleting one is harmless; binding or drawing with one means something was not rebuilt.
  const glWarnings = log.slice(restoredAt).filter((line) => /INVALID_|GL_INVALID/.test(line));
  const staleDeletes = glWarnings.filter((line) => /delete\w*: object does not belong to this context/.test(line));
  const glComplaints = glWarnings.filter((line) => !staleDeletes.includes(line));
  if (staleDeletes.length > 0) t.note(`${staleDeletes.length} glDelete* calls on objects of the lost context (harmless, but noisy)`);
  checkSkyAndGround(t, await page.screenshot({ path: path.join(t.out, 'restored.png') }));
  assert.ok(glComplaints.length === 0, `WebGL complained ${glComplaints.length} times after the restore, first: ${glComplaints[0]}`);
  assertNoErrors(errors);
});

// The page resized while its context is lost (the threaded build's glue read the lost context's
// viewport and stopped the page) waits for the restore, and fits the new size then.
test('resize-lost: a page resized while its WebGL context is lost fits its new size once restored', async (t) => {
  const { page, errors } = await t.open({ options: { viewport: { width: 320, height: 180 } } });
  await page.goto(`${url}?${NEAR}`);
  await expectRunning(page, timeoutMs);
  await waitForFrames(page, 3, timeoutMs);
  await page.evaluate(() => {
    window.loseContext = document.getElementById('canvas').getContext('webgl2').getExtension('WEBGL_lose_context');
    window.loseContext.loseContext();
  });
  await page.locator('#context-lost').waitFor({ state: 'visible', timeout: timeoutMs });
  await page.setViewportSize({ width: 640, height: 360 });
  await animationFrames(page, 20);
  assert.equal(await page.evaluate(() => document.body.dataset.state), 'running', 'a resize without a context stopped the page');
  const frames = (await stats(page)).frames;
  await page.evaluate(() => window.loseContext.restoreContext());
  await page.locator('#context-lost').waitFor({ state: 'hidden', timeout: timeoutMs });
  const after = await waitForFrames(page, frames + 5, timeoutMs);
  const canvas = await page.evaluate(() => [document.getElementById('canvas').width, document.getElementById('canvas').height]);
  t.note(`restored: ${after.width}x${after.height} (canvas ${canvas[0]}x${canvas[1]}), threaded ${await page.evaluate(() => self.crossOriginIsolated)}`);
  assert.deepEqual(canvas, [640, 360], 'the canvas does not fit the page resized while lost');
  assert.equal(after.width, 640, 'the program draws at the old size');
  assertNoErrors(errors);
});

test('abort: a runtime abort shows the error overlay with the message', async (t) => {
  const { page } = await t.open({ options: SMALL });
  await page.goto(`${url}?${NEAR}`);
  await expectRunning(page, timeoutMs);
  const abort = await page.evaluate(() => ['abort', '_abort'].find((name) => typeof Module[name] === 'function'));
  // As a failed assert() does it: the message to stderr, then abort() from the main loop. Where
  // the build does not export abort, the same happens through the hook the glue's abort() calls
  // first (Module.onAbort), and the test says it was skipped.
  await page.evaluate((name) => setTimeout(() => {
    Module.printErr('Assertion failed: tile < kMaxTiles, at src/core/tile_streamer.cpp:42');
    if (name) {
      Module[name]('test abort');
    } else {
      Module.onAbort('test abort');
      throw new WebAssembly.RuntimeError('Aborted(test abort)');
    }
  }), abort || null);
  await page.waitForFunction(() => document.body.dataset.state === 'error', null, { timeout: timeoutMs, polling: 50 });
  const text = await overlayText(page);
  t.note(`overlay: ${JSON.stringify(text)}`);
  assert.match(text, /Skyscape stopped/);
  // abort() from C++ (Module._abort) has no message of its own; the stderr lines follow any.
  assert.match(text, abort === '_abort' ? /Assertion failed: tile < kMaxTiles/ : /test abort\nAssertion failed: tile < kMaxTiles/);
  if (!abort) t.skip('the build exports neither Module.abort nor Module._abort: only the page\'s Module.onAbort hook was checked');
});

test('keys: a real key press (W) speeds the plane up along its heading; Module.skyscapeRunScript plays a script', async (t) => {
  const { page, errors } = await t.open({ options: SMALL });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}&pos=0,400,0&heading=0`);
  await expectRunning(page, timeoutMs);
  // The default (aero) model: W moves the throttle lever (0.5 a second), which stays where it
  // is left, and the speed follows the thrust.
  const s0 = await waitForSimTime(page, 0.3, timeoutMs);
  await page.keyboard.down('KeyW');
  const pushed = await waitForSimTime(page, 2.0, timeoutMs);
  await page.keyboard.up('KeyW');
  const s1 = await waitForSimTime(page, 3.0, timeoutMs, pushed);
  t.note(`W held ${(pushed.simTime - s0.simTime).toFixed(1)} s: lever ${s0.throttle.toFixed(2)} -> ${pushed.throttle.toFixed(2)}; ` +
         `3 s later ${s0.speed.toFixed(1)} -> ${s1.speed.toFixed(1)} m/s, ` +
         `x ${s0.position[0].toFixed(0)} -> ${s1.position[0].toFixed(0)} m, z ${s1.position[2].toFixed(1)} m`);
  assert.ok(pushed.throttle > 0.95 && s1.throttle === pushed.throttle, 'W did not open the lever, or it did not stay');
  assert.ok(s1.speed > s0.speed + 5, 'holding W did not speed the plane up');
  assert.ok(s1.position[0] - s0.position[0] > 50 && Math.abs(s1.position[2]) < 5, 'the plane did not fly along +x (heading 0)');

  const bad = await page.evaluate(() => Module.skyscapeRunScript('0.0 press W\n0.5 jump\n'));
  t.note(`malformed script: ${JSON.stringify(bad)}`);
  assert.match(bad, /line 2/, 'a malformed script is not reported with its line');
  // A NUL inside the text is part of it: what follows is read (and here is an error), not dropped.
  const nul = await page.evaluate(() => Module.skyscapeRunScript('0.0 axis pitch 0\u0000junk\n'));
  t.note(`script with a NUL: ${JSON.stringify(nul)}`);
  assert.match(nul, /line 1/, 'the text after a NUL was dropped');
  const ok = await page.evaluate(() => Module.skyscapeRunScript('0.0 axis pitch 1\n0.8 axis pitch 0\n'));
  assert.equal(ok, '', 'a valid script was refused');
  const s2 = await waitForSimTime(page, 1.0, timeoutMs);
  t.note(`after a scripted pull-up: pitch ${s2.pitchDeg.toFixed(1)} deg`);
  assert.ok(s2.pitchDeg > 10, 'the script did not raise the nose');
  assertNoErrors(errors);
});

// The map (N, or the HUD's Map button; docs/airfields.md#the-map): a real N shows the world around
// the plane from above with its airfields; the wheel over it zooms in and the airfields move out
// from the plane; a click on one starts a flight standing on its runway, facing along it, and
// closes the map.
test('map: N shows the map with its airfields, the wheel zooms, a click on one lines the plane up on its runway', async (t) => {
  const { page, errors } = await t.open({ options: SMALL });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}&pos=0,400,0&heading=0`);
  await expectRunning(page, timeoutMs);
  await waitForSimTime(page, 0.2, timeoutMs);
  const mapWith = (span) => waitForStats(page, (want) => {
    const s = Module.skyscapeStats();
    return s.mapShown && s.mapReady && s.mapSpan === want && Object.keys(s.mapFields).length > 0 ? s : null;
  }, span, timeoutMs, `no map ${span / 1000} km across with airfields on it`);
  await page.keyboard.press('KeyN');
  const wide = await mapWith(80000);
  const png = path.join(t.out, 'map.png');
  const image = decodePng(await page.screenshot({ path: png }));
  const middle = meanColour(image, { x0: 0.3, y0: 0.2, x1: 0.7, y1: 0.8 });
  t.note(`80 km: ${JSON.stringify(wide.mapFields)}; the map's middle ${show(middle)}`);
  // The picture is centred on the plane; the airfield nearest it stays on the map zoomed in.
  const pictureMiddle = (s) => [s.mapPicture[0] + s.mapPicture[2] / 2, s.mapPicture[1] + s.mapPicture[2] / 2];
  const fromPlane = (s, [x, y]) => Math.hypot(x - pictureMiddle(s)[0], y - pictureMiddle(s)[1]);
  const [name, at] = Object.entries(wide.mapFields).sort(([, a], [, b]) => fromPlane(wide, a) - fromPlane(wide, b))[0];
  await page.mouse.move(...pictureMiddle(wide));
  await page.mouse.wheel(0, -120);
  const close = await mapWith(40000);
  const nearer = close.mapFields[name];
  t.note(`40 km: ${name} at ${nearer?.map((v) => v.toFixed(0))}, ${fromPlane(close, nearer).toFixed(1)} px from the plane ` +
         `(80 km: ${at.map((v) => v.toFixed(0))}, ${fromPlane(wide, at).toFixed(1)} px; pictures ${wide.mapPicture}, ${close.mapPicture})`);
  assert.ok(nearer, `${name} left the map when it zoomed in`);
  // Zoomed in about the plane, each airfield twice as far from it on the screen.
  assert.ok(Math.abs(fromPlane(close, nearer) - 2 * fromPlane(wide, at)) < 8, 'the wheel did not zoom in twofold');
  await page.mouse.move(nearer[0], nearer[1]);
  await waitForFrames(page, (await stats(page)).frames + 2, timeoutMs);
  await page.mouse.click(nearer[0], nearer[1]);
  const lined = await waitForStats(page, (want) => {
    const s = Module.skyscapeStats();
    return s.startRunway === want ? s : null;
  }, name, timeoutMs, `the click did not start a flight on ${name}`);
  const s = await waitForSimTime(page, 1.0, timeoutMs, lined);
  await page.screenshot({ path: path.join(t.out, 'map-lined-up.png') });
  t.note(`lined up on ${s.startRunway}: heading ${s.headingDeg.toFixed(1)}, on the ground ${s.onGround}, ${s.speed.toFixed(2)} m/s, ` +
         `at ${s.position.map((v) => v.toFixed(0))}, ${(s.position[1] - s.groundHeight).toFixed(2)} m over the ground`);
  assert.equal(s.mapShown, false, 'the map stayed open');
  assert.equal(s.onGround, true, 'the plane is not on its wheels');
  assert.ok(s.speed < 1, 'the plane is not standing');
  assert.equal(s.crashed, false);
  // The runway's number is its heading in tens of degrees (compass: 0 north); the flight's heading is 0 along +x.
  const compass = (s.headingDeg + 90) % 360;
  const number = Number(name.split(' ').at(-1).split('/')[0]);
  assert.ok(Math.abs(((compass - number * 10 + 540) % 360) - 180) <= 5, `heading ${compass} (compass) is not along runway ${number}`);
  assertNoErrors(errors);
});

// The first minute (docs/flight.md#the-first-minute): with no place asked for, the page opens on
// the start panel over the pilot's HUD, standing on a runway (whose softest landing the browser
// kept is its record); a key flies (and does what it does: W opens the throttle), the panel's
// "Pick a place" opens the map, and on a phone a tap on the view flies.
test('start-panel: the page opens on the start panel and the pilot HUD; a key, its button or a tap dismisses it', async (t) => {
  const panelUp = (page) => waitForStats(page, () => {
    const s = Module.skyscapeStats();
    return s.startPanel && s.startButtons.place ? s : null;
  }, null, timeoutMs, 'no start panel with its buttons');
  // A landing kept from an earlier visit (app/landing_log.h), and a line that is none.
  const { page, errors } = await t.open({
    options: { viewport: { width: 1280, height: 720 } },
    initScript: () => localStorage.setItem('skyscape.landings', 'not a landing\n1 0.75 Lindunis 18/36\n'),
  });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}`);
  await expectRunning(page, timeoutMs);
  const opened = await panelUp(page);
  assert.equal(opened.landingRecord, 0.75, 'the landing kept in the browser\'s storage is not Lindunis\'s record');
  const shot = decodePng(await page.screenshot({ path: path.join(t.out, 'start-panel.png') }));
  // The far trees' cards seen through the haze: once their trunks tinted the air itself pink
  // (the bark's share of the foliage applied after the air), a thousand pixels of this view.
  let pink = 0;
  for (let i = 0; i < shot.pixels.length; i += shot.channels) {
    const [r, g, b] = [shot.pixels[i], shot.pixels[i + 1], shot.pixels[i + 2]];
    if (r > 200 && b > 140 && g < r - 50 && b > g + 20) ++pink;
  }
  t.note(`pink pixels (haze tinted by the cards' trunks): ${pink}`);
  assert.ok(pink < 10, `${pink} pink pixels: the far trees tint the haze`);
  t.note(`opened: HUD ${opened.hudLayout} ${opened.hudRect}, buttons ${JSON.stringify(opened.startButtons)}, on ${opened.startRunway}`);
  assert.equal(opened.hudLayout, 'pilot', 'a large view does not open on the pilot\'s HUD');
  assert.ok(opened.onGround && opened.startRunway, 'the first flight does not stand on a runway');
  assert.deepEqual(Object.keys(opened.startButtons).sort(), ['fly', 'place', 'settings']);

  await page.keyboard.down('KeyW');
  const rolling = await waitForStats(page, () => {
    const s = Module.skyscapeStats();
    return !s.startPanel && s.throttle > 0.2 ? s : null;
  }, null, timeoutMs, 'W did not dismiss the panel and open the throttle');
  await page.keyboard.up('KeyW');
  t.note(`after W: panel ${rolling.startPanel}, throttle ${rolling.throttle.toFixed(2)}`);

  await page.reload();
  await expectRunning(page, timeoutMs);
  const again = await panelUp(page);
  await page.mouse.move(...again.startButtons.place);  // as a hand does: over the button, then a click
  await waitForFrames(page, again.frames + 2, timeoutMs);
  await page.mouse.click(...again.startButtons.place);
  await waitForStats(page, () => {
    const s = Module.skyscapeStats();
    return !s.startPanel && s.mapShown ? s : null;
  }, null, timeoutMs, '"Pick a place" did not open the map');
  assert.equal(await page.evaluate(() => document.pointerLockElement), null, 'the pointer is locked under the map');
  assertNoErrors(errors);

  const phone = await t.open({ options: { viewport: { width: 360, height: 640 }, deviceScaleFactor: 2, hasTouch: true, isMobile: true } });
  await phone.page.goto(`${url}?${NEAR}&${FIXED_DT}`);
  await expectRunning(phone.page, timeoutMs);
  const onPhone = await panelUp(phone.page);
  await phone.page.screenshot({ path: path.join(t.out, 'start-panel-phone.png') });
  t.note(`phone: HUD ${onPhone.hudLayout} ${onPhone.hudRect}, buttons ${JSON.stringify(onPhone.startButtons)}`);
  assert.equal(onPhone.hudLayout, 'compact');
  // The middle of the screen, where a thumb goes first: on the panel's text (60 device pixels
  // above its buttons), which flies too.
  await phone.page.touchscreen.tap(180, (onPhone.startButtons.fly[1] - 60) / 2);
  await waitForStats(phone.page, () => (Module.skyscapeStats().startPanel ? null : true), null, timeoutMs,
    'a tap on the middle of the screen did not dismiss the start panel');
  assertNoErrors(phone.errors);
});

// Every way of changing a value in the panel persists: here a drag of the "Time of day"
// slider, let go, survives a reload (the page keeps settings in localStorage). The HUD's layout
// is ImGui's fixed one at devicePixelRatio 1: the header and the slider are where they are.
test('panel-saved: a value dragged in the settings panel is saved and back after a reload', async (t) => {
  const { page, errors } = await t.open({ options: { viewport: { width: 960, height: 600 } } });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}&${HUD_ROWS}`);
  await expectRunning(page, timeoutMs);
  const frame = async (n = 1) => waitForFrames(page, (await stats(page)).frames + n, timeoutMs);
  await frame(2);
  const before = (await stats(page)).timeOfDay;
  await page.mouse.click(60, 231);  // the "Settings" header opens the panel
  await frame(3);
  await page.screenshot({ path: path.join(t.out, 'settings-panel.png') });
  // The slider's knob sits at 15.5 h of 0..24 along x 18..225.
  const knob = 18 + (225 - 18) * (before / 24);
  await page.mouse.move(knob, 300);
  await frame();
  await page.mouse.down();
  await frame();
  for (const x of [knob - 30, knob - 60, knob - 90, 40]) {
    await page.mouse.move(x, 300);
    await frame();
  }
  await page.mouse.up();
  await frame(3);  // the edit ends; it is saved between frames
  const dragged = (await stats(page)).timeOfDay;
  t.note(`time of day ${before} h -> dragged to ${dragged.toFixed(2)} h`);
  assert.ok(dragged < before - 5, 'the drag did not move the time of day');
  const stored = await page.evaluate(() => localStorage.getItem('skyscape.settings'));
  assert.match(stored ?? '', /^time=/m, 'nothing was saved');

  await page.reload();
  await expectRunning(page, timeoutMs);
  const after = (await waitForFrames(page, 1, timeoutMs)).timeOfDay;
  t.note(`after the reload: ${after.toFixed(2)} h`);
  assert.ok(Math.abs(after - dragged) < 1e-3, `the reloaded page has ${after} h, not the dragged ${dragged} h`);
  assertNoErrors(errors);
});

// Keys typed into the page's text fields are typing, not flying: Ctrl+C in the link box must
// not switch the view; once the box is closed, C does.
test('link-box-keys: keys typed into the link box stay out of the game', async (t) => {
  const { page, errors } = await t.open({
    options: SMALL,
    initScript: () => {
      if (self.Clipboard) Clipboard.prototype.writeText = () => Promise.reject(new DOMException('refused', 'NotAllowedError'));
    },
  });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}`);
  await expectRunning(page, timeoutMs);
  await waitForFrames(page, 2, timeoutMs);
  await page.click('#copy-link');  // refused clipboard: the link box opens, its text selected
  await page.locator('#share').waitFor({ state: 'visible', timeout: timeoutMs });
  assert.equal(await page.evaluate(() => document.activeElement?.id), 'share-url', 'the link box has no focus');
  await page.keyboard.press('Control+KeyC');
  await page.keyboard.press('KeyC');
  await page.keyboard.press('KeyP');
  const typed = await waitForFrames(page, (await stats(page)).frames + 3, timeoutMs);
  t.note(`after Ctrl+C, C and P in the link box: view ${typed.view}, paused ${typed.paused}`);
  assert.equal(typed.view, 'chase', 'a key typed into the link box switched the view');
  assert.equal(typed.paused, false, 'a key typed into the link box paused the game');

  await page.keyboard.press('Escape');  // closes the box; the focus leaves it
  await page.locator('#share').waitFor({ state: 'hidden', timeout: timeoutMs });
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press('KeyC');
  const flown = await waitForStats(page, () => {
    const s = Module.skyscapeStats();
    return s.view === 'cockpit' ? s : null;
  }, null, timeoutMs, 'no cockpit view after C outside the box');
  assert.equal(flown.view, 'cockpit');
  assertNoErrors(errors);
});

// Keys typed into the HUD's own text field (the seed) are typing too: with the field active,
// C, P and W neither switch the view, nor pause, nor move the throttle lever; Enter sets the
// seed typed; after that the keys fly again. The HUD's layout is ImGui's fixed one at
// devicePixelRatio 1, as in test panel-saved: the "Settings" header at y 231, the seed field below it.
test('seed-field-keys: keys typed into the HUD\'s seed field stay out of the game', async (t) => {
  const { page, errors } = await t.open({ options: { viewport: { width: 960, height: 600 } } });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}&${HUD_ROWS}`);
  await expectRunning(page, timeoutMs);
  const frame = async (n = 1) => waitForFrames(page, (await stats(page)).frames + n, timeoutMs);
  await frame(2);
  await page.mouse.click(60, 231);  // opens the settings
  await frame(3);
  await page.mouse.click(60, 254);  // the seed field
  await frame(3);
  const before = await stats(page);
  await page.keyboard.press('Control+KeyA');
  for (const key of ['KeyC', 'KeyP', 'Digit7']) await page.keyboard.press(key);
  await page.keyboard.down('KeyW');
  await waitForSimTime(page, 1.0, timeoutMs);
  await page.keyboard.up('KeyW');
  const typed = await frame(3);
  await page.screenshot({ path: path.join(t.out, 'seed-field.png') });
  t.note(`typing into the seed field: view ${typed.view}, paused ${typed.paused}, lever ${before.throttle.toFixed(2)} -> ` +
    `${typed.throttle.toFixed(2)}, seed ${typed.seed}`);
  assert.equal(typed.view, 'chase', 'C typed into the seed field switched the view');
  assert.equal(typed.paused, false, 'P typed into the seed field paused the game');
  assert.equal(typed.throttle, before.throttle, 'W typed into the seed field moved the throttle lever');
  // Held over frames, as a person's key press is: this Dear ImGui (1.86) reads keys as they
  // are when a frame starts, so a press and release between two frames would not count.
  await page.keyboard.down('Enter');
  await frame(2);
  await page.keyboard.up('Enter');
  const entered = await waitForStats(page, () => {
    const s = Module.skyscapeStats();
    return s.seed === 7 ? s : null;
  }, null, timeoutMs, 'the seed typed was not taken after Enter');
  t.note(`after Enter: seed ${entered.seed}, ${entered.frames - typed.frames} frames later`);

  await page.mouse.click(30, 20);  // the HUD's readout: the field lets go of the keyboard
  await frame(2);
  await page.keyboard.press('KeyC');
  const flown = await waitForStats(page, () => {
    const s = Module.skyscapeStats();
    return s.view === 'cockpit' ? s : null;
  }, null, timeoutMs, 'no cockpit view after C outside the field');
  assert.equal(flown.view, 'cockpit');
  assertNoErrors(errors);
});

test('dive-crash: a scripted dive into the ground crashes the plane, which stops on the surface', async (t) => {
  const { page, errors } = await t.open({ options: SMALL });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}&pos=${LAND.x},${LAND.ground + 150},${LAND.z}&heading=${LAND.heading}`);
  await expectRunning(page, timeoutMs);
  await waitForSimTime(page, 0.2, timeoutMs);
  // Nose down for a second, then hold the dive (the default aero model's assist keeps the flight
  // path the stick left), with thrust.
  const error = await page.evaluate(() => Module.skyscapeRunScript('0.0 press W\n0.0 axis pitch -1\n1.0 axis pitch 0\n'));
  assert.equal(error, '', 'the dive script was refused');
  // The frame of the crash itself (the plane respawns 2 simulated seconds later).
  const s = await waitForStats(page, () => {
    const now = Module.skyscapeStats();
    return now.crashed ? now : null;
  }, null, timeoutMs, 'no crash');
  t.note(`crashed at (${s.position.map((v) => v.toFixed(1)).join(', ')}), ground ${s.groundHeight.toFixed(2)} m, speed ${s.speed}`);
  assert.ok(s.position[1] >= s.groundHeight - 0.01, 'the plane is below the surface');
  assert.ok(s.groundHeight > 0, 'the plane came down on the sea, not on the land');
  assert.equal(s.speed, 0, 'the crashed plane still moves');
  assertNoErrors(errors);
});

// The far view in the page (?lod=on): from 2000 m with a 50 km view the terrain reaches the
// haze, and below the skyline no pixel shows the sky through a hole: the desktop's test lod-holes, with
// the same check (skyBelowSkyline in image.mjs) on the page's WebGL2 picture of a still scene.
test('lod-holes: with lod=on a 50 km view from 2000 m has no holes below the skyline', async (t) => {
  const { page, errors } = await t.open({ options: { viewport: { width: 480, height: 270 } } });
  // Over the default world's land, looking inland (as the desktop's test lod-holes).
  await page.goto(`${url}?lod=on&view=50000&pos=${LAND.x},2000,${LAND.z}&heading=${LAND.heading}&hud=off&msaa=off&paused=on`);
  await expectRunning(page, timeoutMs);
  const s = await waitForTerrain(page, timeoutMs);
  t.note(`${s.drawCalls} draws, ${s.triangles} triangles, patches by level ${JSON.stringify(s.patchesPerLevel)} ` +
    `after ${s.frames} frames`);
  assert.equal(s.lod, true, 'lod=on did not turn the level of detail on');
  assert.ok(s.patchesPerLevel.length >= 6, `no level-5 patches drawn: the view does not reach 50 km (${JSON.stringify(s.patchesPerLevel)})`);
  const image = decodePng(await page.screenshot({ path: path.join(t.out, 'far-view.png') }));
  const { haze, near, counted, allowed } = skyBelowSkyline(image);
  t.note(`haze ${show(haze)}; ${near} of ${counted} pixels below the skyline look like it`);
  assert.ok(near < allowed, `${near} of ${counted} pixels below the skyline show the sky`);
  assert.ok(!(await isVisible(page, '#warning')), 'a URL parameter was refused');
  assertNoErrors(errors);
});

// ---- Runner ------------------------------------------------------------------------------------

// On a phone-sized touch screen the HUD takes its compact layout, worded for fingers, in the
// top-left corner clear of the page's buttons; the HUD button hides it, and a reload keeps it
// hidden.
test('phone-hud: on a phone the HUD is compact and clear of the buttons; its button hides it for good', async (t) => {
  const { page, errors } = await t.open({
    options: { viewport: { width: 360, height: 640 }, deviceScaleFactor: 2, hasTouch: true, isMobile: true },
  });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}`);
  await expectRunning(page, timeoutMs);
  const frame = async (n = 1) => waitForFrames(page, (await stats(page)).frames + n, timeoutMs);
  const s = await frame(2);
  await page.screenshot({ path: path.join(t.out, 'phone-hud.png') });
  const ratio = 2;
  const [x, y, w, h] = s.hudRect.map((v) => v / ratio);  // CSS pixels
  const bar = await page.locator('#toolbar').boundingBox();
  t.note(`${s.hudLayout} HUD ${w}x${h} at ${x},${y} (CSS px), touch ${s.touchScreen}; toolbar ${bar.width}x${bar.height} at ${bar.x},${bar.y}`);
  assert.equal(s.touchScreen, true, 'the page did not see a touch screen');
  assert.equal(s.hudLayout, 'compact');
  assert.ok(w * h < 0.2 * 360 * 640, `the HUD covers ${w}x${h} of 360x640`);
  const overlaps = x < bar.x + bar.width && bar.x < x + w && y < bar.y + bar.height && bar.y < y + h;
  assert.ok(!overlaps, 'the HUD lies under the page\'s buttons');

  await page.click('#hud-toggle');
  await frame(3);
  assert.equal((await stats(page)).hudLayout, 'hidden', 'the HUD button did not hide the compact HUD');
  await page.reload();
  await expectRunning(page, timeoutMs);
  const again = await waitForFrames(page, 2, timeoutMs);
  assert.equal(again.hudLayout, 'hidden', 'the reloaded page shows the HUD again');
  assertNoErrors(errors);
});

// Fullscreen on an ordinary monitor and on a HiDPI one: a page exactly the screen's size (as in
// fullscreen, or a browser already fullscreen) keeps running, draws the whole scene at CSS size
// x devicePixelRatio into a canvas of that size, and the HUD is there; the fullscreen button then
// changes nothing of that. A windowed browser once stopped the page there ("Permissions check
// failed"): the program resized its GLFW window to the canvas, and this Emscripten's GLFW asks
// for fullscreen, without a user gesture, whenever that size is the screen's (and leaves
// fullscreen otherwise). Headless Chromium grants such a request, so the test watches the calls
// themselves: nothing but the button asks for fullscreen (and only within its click's gesture),
// and nothing leaves it.
const watchFullscreen = () => {
  window.fullscreenCalls = [];
  const request = Element.prototype.requestFullscreen;
  Element.prototype.requestFullscreen = function (...args) {
    window.fullscreenCalls.push({ call: 'request', gesture: navigator.userActivation.isActive, id: this.id || this.tagName });
    return request.apply(this, args);
  };
  const exit = Document.prototype.exitFullscreen;
  Document.prototype.exitFullscreen = function (...args) {
    window.fullscreenCalls.push({ call: 'exit', gesture: navigator.userActivation.isActive });
    return exit.apply(this, args);
  };
};
test('screen-sized: a screen-sized page at devicePixelRatio 1 and 2 draws the whole scene and the HUD', async (t) => {
  for (const ratio of [1, 2]) {
    const { page, errors } = await t.open({
      initScript: watchFullscreen,
      options: { viewport: { width: 800, height: 450 }, screen: { width: 800, height: 450 }, deviceScaleFactor: ratio },
    });
    await page.goto(`${url}?${NEAR}&${FIXED_DT}`);
    await expectRunning(page, timeoutMs);
    for (const how of ['screen-sized', 'fullscreen']) {
      if (how === 'fullscreen') {
        await page.click('#fullscreen');
        await page.waitForFunction(() => document.fullscreenElement === document.documentElement, null,
          { timeout: timeoutMs, polling: 50 });
      }
      const s = await waitForFrames(page, (await stats(page)).frames + 3, timeoutMs);
      const png = path.join(t.out, `screen-sized-${ratio}x-${how}.png`);
      const image = decodePng(await page.screenshot({ path: png }));
      const [x, y, w, h] = s.hudRect;
      const sky = meanColour(image, { x0: 0.6, y0: 0.2, x1: 0.9, y1: 0.3 });
      const ground = meanColour(image, { x0: 0.1, y0: 0.85, x1: 0.9, y1: 0.95 });
      t.note(`${ratio}x ${how}: drawing buffer ${s.width}x${s.height}, HUD ${s.hudLayout} ${w}x${h}; sky ${show(sky)}, ground ${show(ground)}`);
      assert.equal(await page.evaluate(() => document.body.dataset.state), 'running', `${ratio}x ${how}: the page stopped`);
      assert.equal(s.width, 800 * ratio, `${ratio}x ${how}: drawing buffer ${s.width} wide`);
      assert.equal(s.height, 450 * ratio);
      const canvas = await page.evaluate(() => [document.getElementById('canvas').width, document.getElementById('canvas').height]);
      assert.deepEqual(canvas, [s.width, s.height], `${ratio}x ${how}: the canvas is ${canvas.join('x')}, the program draws ${s.width}x${s.height}`);
      assert.ok(w > 100 * ratio && h > 40 * ratio, `${ratio}x ${how}: no HUD`);
      assert.ok(sky.b > sky.r + 40, `${ratio}x ${how}: no sky at the top right: ${show(sky)}`);
      assert.ok(colourDistance(sky, ground) > 60, `${ratio}x ${how}: the bottom of the view is not the ground: ${show(ground)}`);
      const calls = await page.evaluate(() => window.fullscreenCalls);
      t.note(`${ratio}x ${how}: fullscreen calls ${JSON.stringify(calls)}`);
      const expected = how === 'fullscreen' ? [{ call: 'request', gesture: true, id: 'HTML' }] : [];
      assert.deepEqual(calls, expected, `${ratio}x ${how}: fullscreen was asked for or left by something other than the button`);
      assert.equal(await page.evaluate(() => document.fullscreenElement?.tagName ?? null), how === 'fullscreen' ? 'HTML' : null,
        `${ratio}x ${how}: not as fullscreen as the button left it`);
    }
    assertNoErrors(errors);
  }
});

// The air in the page (?air=, the same option as the desktop's --air): fog is the original
// design's linear fog, which bakes no atmosphere; a bad value is a warning and the default
// (scattering) stays, its tables baked and their cost in the stats.
test('fog: ?air=fog gives the linear fog, ?air=smog a warning and the scattering air', async (t) => {
  const { page, errors } = await t.open({ options: SMALL });
  await page.goto(`${url}?${NEAR}&air=fog`);
  await expectRunning(page, timeoutMs);
  const fog = await waitForFrames(page, 3, timeoutMs);
  t.note(`air=fog: ${fog.air}, ${fog.airBakes} bakes`);
  assert.equal(fog.air, 'fog');
  assert.equal(fog.airBakes, 0, 'the fog baked the atmosphere');

  await page.goto(`${url}?${NEAR}&air=smog`);
  await expectRunning(page, timeoutMs);
  const banner = page.locator('#warning');
  await banner.waitFor({ state: 'visible', timeout: timeoutMs });
  const text = await banner.innerText();
  t.note(`banner: ${JSON.stringify(text)}`);
  assert.match(text, /'air'/, 'the warning does not name the air');
  const scattering = await waitForFrames(page, 3, timeoutMs);
  t.note(`air=smog: ${scattering.air}, ${scattering.airBakes} bake(s), the last ${scattering.airBakeMs.toFixed(1)} ms, ` +
    `the atmosphere's own tables ${scattering.airSetupMs.toFixed(1)} ms (reported, not judged)`);
  assert.equal(scattering.air, 'scattering', 'a bad value did not keep the default');
  assert.ok(scattering.airBakes >= 1 && scattering.airBakeMs > 0, 'no bake reported');
  assertNoErrors(errors);
});

// The page's shadows: auto is low here (three cascades, one lookup a fragment: the frame budget
// of a phone), ?shadows=high draws four, and a bad value is a warning that keeps auto.
test('shadows: the page\'s auto shadows are low, ?shadows=high draws four cascades, ?shadows=ultra warns', async (t) => {
  const { page, errors } = await t.open({ options: SMALL });
  await page.goto(`${url}?${NEAR}`);
  await expectRunning(page, timeoutMs);
  const auto = await waitForFrames(page, 3, timeoutMs);
  t.note(`auto: ${auto.shadows}, ${auto.shadowCascades} cascades, ${auto.shadowDrawCalls} shadow draw calls`);
  assert.equal(auto.shadows, 'low', 'auto is not low in the page');
  assert.equal(auto.shadowCascades, 3);
  assert.ok(auto.shadowDrawCalls >= 3, 'the shadow pass drew nothing');

  await page.goto(`${url}?${NEAR}&shadows=high`);
  await expectRunning(page, timeoutMs);
  const high = await waitForFrames(page, 3, timeoutMs);
  assert.equal(high.shadows, 'high');
  assert.equal(high.shadowCascades, 4);

  await page.goto(`${url}?${NEAR}&shadows=ultra`);
  await expectRunning(page, timeoutMs);
  const banner = page.locator('#warning');
  await banner.waitFor({ state: 'visible', timeout: timeoutMs });
  const text = await banner.innerText();
  t.note(`banner: ${JSON.stringify(text)}`);
  assert.match(text, /'shadows'/, 'the warning does not name the shadows');
  const kept = await waitForFrames(page, 3, timeoutMs);
  assert.equal(kept.shadows, 'low', 'a bad value did not keep auto');
  assertNoErrors(errors);
});

// The forests in the page: auto is low here; over the densest forest of the default world it draws
// near meshes and far cards, ?trees=high more of them, ?trees=off none; ?trees=many warns and
// keeps auto.
test('trees: the page\'s auto trees are low over a forest, ?trees=high draws more, off none, ?trees=many warns', async (t) => {
  const { page, errors } = await t.open({ options: SMALL });
  const forest = 'seed=1&terrain=continents&erosion=on&pos=-7300,302,2100&heading=20&view=2048&paused=on';
  await page.goto(`${url}?${forest}`);
  await expectRunning(page, timeoutMs);
  const low = await waitForTerrain(page, timeoutMs);
  t.note(`auto: ${low.trees}, ${low.treeInstances.mesh} meshes + ${low.treeInstances.card} cards, ` +
    `${low.treeTriangles} tree triangles, ${low.treeDrawCalls} draw calls`);
  assert.equal(low.trees, 'low', 'auto is not low in the page');
  assert.ok(low.treeInstances.mesh > 100 && low.treeInstances.card > 1000, 'too few trees over the forest');
  assert.ok(low.treeDrawCalls >= 2 && low.treeDrawCalls <= 3);

  await page.goto(`${url}?${forest}&trees=high`);
  await expectRunning(page, timeoutMs);
  const high = await waitForTerrain(page, timeoutMs);
  assert.equal(high.trees, 'high');
  assert.ok(high.treeTriangles > 2 * low.treeTriangles, `high: ${high.treeTriangles} triangles against low's ${low.treeTriangles}`);

  await page.goto(`${url}?${forest}&trees=off`);
  await expectRunning(page, timeoutMs);
  const off = await waitForTerrain(page, timeoutMs);
  assert.equal(off.trees, 'off');
  assert.deepEqual(off.treeInstances, { mesh: 0, card: 0 });

  await page.goto(`${url}?${forest}&trees=many`);
  await expectRunning(page, timeoutMs);
  const banner = page.locator('#warning');
  await banner.waitFor({ state: 'visible', timeout: timeoutMs });
  assert.match(await banner.innerText(), /'trees'/, 'the warning does not name the trees');
  const kept = await waitForTerrain(page, timeoutMs);
  assert.equal(kept.trees, 'low', 'a bad value did not keep auto');
  assertNoErrors(errors);
});

// The sound, heard where Web Audio gets it: every AudioBuffer Emscripten's OpenAL makes from the
// program's samples is kept, and the loudness of those made in a stretch of the program's frames
// is their RMS. Before any gesture the audio context waits (and nothing fails); the first click
// starts it; M and the speaker button mute it; ?volume= sets its loudness (as its square).
// Headless Chromium lets any page play sound, so each context is suspended as it is made, as a
// browser's autoplay policy would have it.
const RECORD_AUDIO = () => {
  window.audioBuffers = [];
  window.audioContexts = [];
  const Context = window.AudioContext;
  window.AudioContext = class extends Context {
    constructor(...args) {
      super(...args);
      this.suspend();
      window.audioContexts.push(this);
    }
    createBuffer(...args) {
      const b = super.createBuffer(...args);
      window.audioBuffers.push(b);
      return b;
    }
  };
};

async function loudness(page, frames) {
  // The buffers made over the next `frames` frames (each filled as it is made).
  const from = await page.evaluate(() => window.audioBuffers.length);
  const start = (await stats(page)).frames;
  await page.waitForFunction((end) => Module.skyscapeStats().frames >= end, start + frames, { timeout: timeoutMs, polling: 50 });
  return page.evaluate((first) => {
    let sum = 0, n = 0;
    for (const b of window.audioBuffers.slice(first)) {
      for (let c = 0; c < b.numberOfChannels; ++c) {
        for (const v of b.getChannelData(c)) { sum += v * v; ++n; }
      }
    }
    return { rms: n ? Math.sqrt(sum / n) : 0, buffers: window.audioBuffers.length - first };
  }, from);
}

test('sound: the first click starts the sound, M and the speaker button mute it, ?volume= sets its loudness', async (t) => {
  const heard = {};
  for (const volume of [100, 50]) {
    const { page, context, errors } = await t.open({ options: SMALL, initScript: RECORD_AUDIO });
    await page.goto(`${url}?${NEAR}&volume=${volume}`);
    await expectRunning(page, timeoutMs);
    // The speakers open at the second frame, out of the first one's way.
    await page.waitForFunction(() => Module.skyscapeStats().audio !== 'starting', null, { timeout: timeoutMs, polling: 50 });
    const before = await page.evaluate(() => ({ contexts: window.audioContexts.map((c) => c.state),
      shown: document.body.dataset.sound }));
    const s = await stats(page);
    t.note(`volume ${volume}, before a gesture: contexts ${JSON.stringify(before.contexts)}, speaker "${before.shown}", stats "${s.audio}"`);
    assert.equal(s.audio, 'playing');
    assert.equal(s.volume, volume);
    assert.deepEqual(before.contexts, ['suspended'], 'the audio context is not waiting for a gesture');
    await page.waitForFunction(() => document.body.dataset.sound === 'waiting', null, { timeout: timeoutMs, polling: 50 });

    await page.click('#sound');  // the gesture: it starts the sound, and does not mute it
    await page.waitForFunction(() => window.audioContexts[0].state === 'running', null, { timeout: timeoutMs, polling: 50 });
    await page.waitForFunction(() => document.body.dataset.sound === 'playing', null, { timeout: timeoutMs, polling: 50 });
    const on = await loudness(page, 10);
    heard[volume] = on.rms;
    t.note(`playing: rms ${on.rms.toFixed(4)} over ${on.buffers} buffers`);
    assert.ok(on.buffers > 0 && on.rms > 0.005, 'no sound reached Web Audio');
    if (volume === 100) {
      await page.keyboard.press('KeyM');
      await page.waitForFunction(() => Module.skyscapeStats().audio === 'muted', null, { timeout: timeoutMs, polling: 50 });
      await loudness(page, 4);  // what was queued before M, and the fade
      const muted = await loudness(page, 6);
      await page.waitForFunction(() => document.body.dataset.sound === 'muted', null, { timeout: timeoutMs, polling: 50 });
      assert.equal(await page.getAttribute('#sound', 'aria-pressed'), 'true');
      t.note(`after M: rms ${muted.rms} over ${muted.buffers} buffers`);
      assert.ok(muted.buffers > 0 && muted.rms === 0, 'M did not silence the sound');
      await page.click('#sound');
      await page.waitForFunction(() => Module.skyscapeStats().audio === 'playing', null, { timeout: timeoutMs, polling: 50 });
      await loudness(page, 4);
      const again = await loudness(page, 6);
      t.note(`the speaker button again: rms ${again.rms.toFixed(4)}`);
      assert.ok(again.rms > 0.005, 'the speaker button did not turn the sound back on');
    }
    assertNoErrors(errors);
    await context.close();  // a page left running would slow the next one down
  }
  const ratio = heard[50] / heard[100];
  t.note(`volume 50 against 100: rms ratio ${ratio.toFixed(3)} (the square: 0.25)`);
  assert.ok(ratio > 0.15 && ratio < 0.4, `volume 50 is ${ratio.toFixed(3)} of volume 100's loudness`);

  // A browser without Web Audio: a notice, and the flight goes on silent.
  const { page, errors } = await t.open({ options: SMALL, initScript: () => {
    delete window.AudioContext;
    delete window.webkitAudioContext;
  } });
  await page.goto(`${url}?${NEAR}`);
  await expectRunning(page, timeoutMs);
  const banner = page.locator('#warning');
  await banner.waitFor({ state: 'visible', timeout: timeoutMs });
  const notice = await banner.innerText();
  t.note(`without Web Audio: ${JSON.stringify(notice)}`);
  assert.match(notice, /no sound/i);
  await waitForFrames(page, (await stats(page)).frames + 10, timeoutMs);
  assert.equal((await stats(page)).audio, 'off');
  await page.waitForFunction(() => document.body.dataset.sound === 'off', null, { timeout: timeoutMs, polling: 50 });
  assertNoErrors(errors);
});

// The HUD's "Scattering air" checkbox (the last of the settings panel, in ImGui's fixed layout
// at devicePixelRatio 1, as in test panel-saved) turns the fog on, and the choice is saved: after a reload
// the page draws the fog.
test('air-checkbox: the HUD\'s air checkbox switches to the fog, and the choice is kept after a reload', async (t) => {
  const { page, errors } = await t.open({ options: { viewport: { width: 960, height: 600 } } });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}&${HUD_ROWS}`);
  await expectRunning(page, timeoutMs);
  const frame = async (n = 1) => waitForFrames(page, (await stats(page)).frames + n, timeoutMs);
  await frame(2);
  assert.equal((await stats(page)).air, 'scattering');
  await page.mouse.click(60, 231);  // the "Settings" header opens the panel
  await frame(3);
  await page.screenshot({ path: path.join(t.out, 'settings-air.png') });
  await page.mouse.click(AIR_CHECKBOX.x, AIR_CHECKBOX.y);
  const switched = await frame(3);
  t.note(`after the click: ${switched.air}`);
  assert.equal(switched.air, 'fog', 'the checkbox did not switch the air to the fog');
  const stored = await page.evaluate(() => localStorage.getItem('skyscape.settings'));
  assert.match(stored ?? '', /^air=fog$/m, 'the choice was not saved');

  await page.reload();
  await expectRunning(page, timeoutMs);
  const after = await waitForFrames(page, 1, timeoutMs);
  t.note(`after the reload: ${after.air}`);
  assert.equal(after.air, 'fog', 'the reloaded page forgot the fog');
  assertNoErrors(errors);
});
const AIR_CHECKBOX = { x: 27, y: 546 };  // its box, below "Ground detail" (the default aero flight shows its assist's line above)

// A saved setting that begins with a NUL (a line the page cannot read) is named in a warning, as
// the desktop's settings.ini's is, and kept through a save with the rest: the texts go between the
// page and the program whole, NULs and all.
test('saved-nul: a saved line beginning with a NUL is warned of and kept through a save', async (t) => {
  const { page, errors } = await t.open({ options: { viewport: { width: 960, height: 600 } } });
  await page.goto(`${url}?${NEAR}&${FIXED_DT}&${HUD_ROWS}`);
  await expectRunning(page, timeoutMs);
  await page.evaluate(() => localStorage.setItem('skyscape.settings', '\u0000note\ntime=9\n'));
  await page.reload();
  await expectRunning(page, timeoutMs);
  const banner = page.locator('#warning');
  await banner.waitFor({ state: 'visible', timeout: timeoutMs });
  const text = await banner.innerText();
  t.note(`banner: ${JSON.stringify(text)}`);
  assert.match(text, /settings line 1/, 'the warning does not name the line');
  assert.match(text, /\\x00note/, 'the warning does not show the NUL');
  const frame = async (n = 1) => waitForFrames(page, (await stats(page)).frames + n, timeoutMs);
  const read = await frame(2);
  assert.equal(read.timeOfDay, 9, 'the line after the NUL was not read');

  await page.mouse.click(60, 231);  // the "Settings" header opens the panel
  await frame(3);
  await page.mouse.click(AIR_CHECKBOX.x, AIR_CHECKBOX.y);  // a change, which saves
  assert.equal((await frame(3)).air, 'fog', 'the checkbox did not switch the air');
  const stored = await page.evaluate(() => localStorage.getItem('skyscape.settings'));
  t.note(`stored: ${JSON.stringify(stored)}`);
  assert.ok((stored ?? '').startsWith('\u0000note\n'), 'the save dropped the line with the NUL');
  assert.match(stored ?? '', /^air=fog$/m, 'the change was not saved');
  assert.match(stored ?? '', /^time=9$/m, 'the save dropped the time');
  assertNoErrors(errors);
});

runSuite({
  suite: 'page',
  script: 'page_test',
  options: [folderWith('dist', ['index.html', 'skyscape.js', 'skyscape.wasm']), timeoutOption(300)],
  defaultOut: path.join(REPO_ROOT, 'build', 'web', 'e2e'),
  logPrefix: 'console',
  testTimeoutMs: (options) => 2 * options.timeout * 1000,  // the whole test, all its page loads included
  async setup(options, env) {
    await startPageRig(options.dist, { plain: true }, env);
    [url, plainUrl, timeoutMs] = [env.isolated.url, env.plain.url, options.timeout * 1000];
    console.log(`serving ${options.dist} at ${url} (isolated) and ${plainUrl} (plain); Chromium ${env.browser.version()}`);
  },
  /* t.open(options): a fresh page (openPage in page.mjs), its console in the test's log, closed at the end. */
  extend: (t, env) => ({ open: (options) => openPage(t, env.browser, options) }),
  // Ctrl-C / SIGTERM: closing the browser ends the running test; no further test starts.
  interrupt: (env) => env.browser?.close().catch(() => {}),
  teardown: closePageRig,
});
