#!/usr/bin/env node
// What the Skyscape page costs a visitor: its download size against the budget, and the time
// from navigation to the first drawn frame in headless Chromium (SwiftShader) on 127.0.0.1.
//
//   node tests/e2e/page_bench.mjs --dist build/web/dist [--binary FILE] [--loads 3] [--only start,erosion,shadows,trees]
//                                 [--timeout SECONDS]
//
// Sizes: every file in DIST, as stored and gzip-compressed (level 9). A DIST may hold more than
// one build of the program (skyscape.js + .wasm, and skyscape-mt.js + .wasm + .worker.js for
// cross-origin isolated pages); a visitor downloads the shared files and one of them, so that
// sum, for each build, is held against the budget of 1 MB / 400 kB (1 kB = 1024 bytes here). Times: the page's own performance marks
// (skyscape:checked, skyscape:wasm-downloaded, skyscape:runtime-initialized) and the program's start,
// step by step (the stats' startupMs: settings, window, sound, world, start, scene, air, terrain,
// draw, first-frame, view-whole), each measured from navigation start in a fresh browser (nothing
// cached, no earlier page's work still under way), median of the loads, for the threaded page and
// the single-thread one; with --binary the desktop binary's own steps (from the window system's
// start) beside them.
// Figures only: the times are not checked (software WebGL on a shared machine), and the size
// line says OVER BUDGET rather than failing. Exit 1 only if a load did not reach a first frame
// (within --timeout, default 300 s x SKYSCAPE_E2E_TIMEOUT_SCALE: a safety net). Then the frame's
// cost of the sun's shadows in the page (off, low: the page's auto, and high), of the forests (the
// same three), and the erosion filter's cost to the default view (?erosion=off against on).
// As a module: pageSize(dist) and PAGE_BUDGET, also used by the page test.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';
import { execFile } from 'node:child_process';
import os from 'node:os';
import { executableOption, folderWith, runProgram, timeoutOption } from './runner.mjs';

export const PAGE_BUDGET = { raw: 1024 * 1024, gzip: 400 * 1024 };

/* The files one build of the program consists of, given its .wasm. */
const buildFiles = (wasm) => ['.wasm', '.js', '.worker.js'].map((ext) => wasm.replace(/\.wasm$/, ext));

/*
 * Sizes in bytes, as stored (raw) and gzipped, of every file directly in dist ({ raw, gzip, files:
 * [{ name, raw, gzip }] }) and of each download a visitor may get (downloads: [{ build, raw,
 * gzip }]): the files of no build plus those of one build.
 */
export function pageSize(dist) {
  const files = [];
  for (const name of fs.readdirSync(dist).sort()) {
    const file = path.join(dist, name);
    if (!fs.statSync(file).isFile()) continue;
    const bytes = fs.readFileSync(file);
    files.push({ name, raw: bytes.length, gzip: zlib.gzipSync(bytes, { level: 9 }).length });
  }
  const sum = (list, key) => list.reduce((total, f) => total + f[key], 0);
  const builds = files.filter((f) => f.name.endsWith('.wasm')).map((f) => f.name);
  const inBuild = new Set(builds.flatMap(buildFiles));
  const shared = files.filter((f) => !inBuild.has(f.name));
  const downloads = builds.map((wasm) => {
    const own = new Set(buildFiles(wasm));
    const list = [...shared, ...files.filter((f) => own.has(f.name))];
    return { build: wasm.replace(/\.wasm$/, ''), raw: sum(list, 'raw'), gzip: sum(list, 'gzip') };
  });
  return { raw: sum(files, 'raw'), gzip: sum(files, 'gzip'), files, downloads };
}

export const fitsBudget = (d) => d.raw <= PAGE_BUDGET.raw && d.gzip <= PAGE_BUDGET.gzip;

export const kB = (bytes) => `${(bytes / 1024).toFixed(1)} kB`;

const VIEWPORT = { width: 1280, height: 720 };
const MARKS = ['skyscape:checked', 'skyscape:wasm-downloaded', 'skyscape:runtime-initialized', 'skyscape:first-frame'];
// The goals for a visitor: the first frame, and the default view whole, this many ms after navigation.
const GOAL = { firstFrame: 1000, viewWhole: 1500 };

// What the bench measures after the sizes, in this order (--only picks some).
const SECTIONS = ['start', 'erosion', 'shadows', 'trees'];

const OPTIONS = [
  folderWith('dist', ['index.html']),
  { ...executableOption('binary', 'the desktop binary, for its start beside the page\'s'), required: false },
  { name: 'loads', kind: 'number', value: 'N', default: 3, check: (n) => Number.isInteger(n) && n > 0,
    message: '--loads expects a whole number > 0' },
  timeoutOption(300, 'each load'),
  { name: 'only', kind: 'list', value: 'SECTION,...', check: (list) => list.every((x) => SECTIONS.includes(x)),
    message: `--only expects sections of ${SECTIONS.join(', ')}` },
];

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
};

/* One cold load in a browser of its own: the performance marks' and the start's steps in ms from navigation start. */
async function timeLoad(launch, url, timeoutMs, query = '') {
  const browser = await launch();
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  context.setDefaultTimeout(timeoutMs);  // navigation included, instead of Playwright's 30 s
  try {
    const page = await context.newPage();
    await page.goto(`${url}${query}`);
    await page.waitForFunction(() => performance.getEntriesByName('skyscape:first-frame').length > 0 ||
      document.body.dataset.state === 'error', null, { timeout: timeoutMs, polling: 50 });
    const marks = await page.evaluate((names) => {
      if (document.body.dataset.state === 'error') {
        throw new Error(`the page stopped: ${document.getElementById('error').innerText}`);
      }
      const times = Object.fromEntries(names.map((m) => [m, performance.getEntriesByName(m)[0]?.startTime ?? NaN]));
      const wasm = performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname.split('/').pop())
        .filter((name) => name.endsWith('.wasm'));
      return { ...times, wasm: wasm.join(', ') };
    }, MARKS);
    // Then the default view whole, coarse patches standing in where finer ones are not built yet.
    await page.waitForFunction(() => Module.skyscapeStats().startupMs['view-whole'] !== undefined, null, { timeout: timeoutMs, polling: 50 });
    const s = await page.evaluate(() => Module.skyscapeStats());
    return { ...marks, steps: s.startupMs, coveredSeconds: s.coveredSeconds, coveredFrame: s.coveredFrame };
  } finally {
    await browser.close();
  }
}

/* The desktop binary's start: its steps (ms from the window system's start), from a short run's stats. */
async function timeDesktop(binary, timeoutMs) {
  const stats = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'skyscape-bench-')), 'stats.json');
  await new Promise((resolve, reject) => {
    execFile(binary, ['--frames', '60', '--stats', stats, '--width', String(VIEWPORT.width), '--height', String(VIEWPORT.height)],
      { timeout: timeoutMs }, (error) => (error ? reject(error) : resolve()));
  });
  const s = JSON.parse(fs.readFileSync(stats, 'utf8'));
  fs.rmSync(path.dirname(stats), { recursive: true, force: true });
  return s.startupMs;
}

/* "window 352, world 353, ..." for the steps of one start. */
const stepLine = (steps) => Object.entries(steps).map(([name, ms]) => `${name} ${ms.toFixed(0)}`).join(', ');

// The sun's shadows in the page: the range 60 km west of the origin with the sun low behind it
// (the image test's scene), paused, at 1280 x 720, the page's frame time (about the last second,
// from its stats) once the view has loaded and 60 more frames are drawn, with ?shadows=off, low
// (the page's auto) and high, interleaved twice. Wall-clock figures on software WebGL.
const SHADOW_SCENE = 'terrain=continents&seed=1&pos=-60000,2200,-16000&heading=287&time=17.4&view=30000&paused=on&hud=off&msaa=off&trees=off';
const SHADOW_QUALITIES = ['off', 'low', 'high'];

// The forests in the page: 100 m over the densest forest of the default world, paused, 4 km view,
// the page's shadows (low), with ?trees=off, low (the page's auto) and high, interleaved twice.
const FOREST_SCENE = 'terrain=continents&erosion=on&seed=1&pos=-7300,302,2100&heading=20&view=4096&paused=on&hud=off&msaa=off';
const TREE_QUALITIES = ['off', 'low', 'high'];

async function sceneFrame(browser, url, query, timeoutMs) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  context.setDefaultTimeout(timeoutMs);
  try {
    const page = await context.newPage();
    await page.goto(`${url}?${query}`);
    await page.waitForFunction(() => {
      try {
        const s = Module.skyscapeStats();
        return s.frames > 5 && s.pendingTiles === 0;
      } catch {
        return false;  // the runtime is not up yet
      }
    }, null, { timeout: timeoutMs, polling: 100 });
    const start = await page.evaluate(() => Module.skyscapeStats().frames);
    await page.waitForFunction((n) => Module.skyscapeStats().frames >= n, start + 60, { timeout: timeoutMs, polling: 100 });
    return await page.evaluate(() => Module.skyscapeStats());
  } finally {
    await context.close();
  }
}

async function main(options, signal, rig) {
  const size = pageSize(options.dist);
  console.log(`page files: ${size.files.map((f) => `${f.name} ${kB(f.raw)} (${kB(f.gzip)} gz)`).join(', ')}`);
  console.log(`all files in ${path.relative(process.cwd(), options.dist) || '.'}: ${kB(size.raw)} uncompressed, ${kB(size.gzip)} gzipped`);
  const percent = (part, whole) => `${(100 * part / whole).toFixed(0)} %`;
  for (const d of size.downloads) {
    console.log(`page size with ${d.build}: ${kB(d.raw)} uncompressed, ${kB(d.gzip)} gzipped; ` +
      `budget ${kB(PAGE_BUDGET.raw)} / ${kB(PAGE_BUDGET.gzip)}: ${fitsBudget(d) ? 'fits' : 'OVER BUDGET'} ` +
      `(${percent(d.raw, PAGE_BUDGET.raw)} / ${percent(d.gzip, PAGE_BUDGET.gzip)} of it)`);
  }

  // Imported here, so that pageSize() works without playwright-core installed.
  const { closePageRig, startPageRig } = await import('./browser.mjs');
  let rc = 0;
  try {
    await startPageRig(options.dist, { plain: true }, rig);
    const want = (section) => !options.only || options.only.includes(section);
    const launch = () => import('./browser.mjs').then((b) => b.launchChromium());
    const pages = { threaded: rig.isolated.url, 'single-thread': rig.plain.url };
    const loads = { threaded: [], 'single-thread': [] };
    for (let i = 0; i < options.loads && !signal.interrupted && want('start'); ++i) {
      for (const [kind, url] of Object.entries(pages)) {
        const marks = await timeLoad(launch, url, options.timeout * 1000);
        loads[kind].push(marks);
        console.log(`load ${i + 1}, ${kind} page (${marks.wasm}), ms after navigation: checked ${marks['skyscape:checked'].toFixed(0)}, ` +
          `wasm downloaded ${marks['skyscape:wasm-downloaded'].toFixed(0)}, runtime ${marks['skyscape:runtime-initialized'].toFixed(0)}, ` +
          `${stepLine(marks.steps)} (the view whole at frame ${marks.coveredFrame})`);
      }
    }
    for (const [kind, list] of Object.entries(loads).filter(([, l]) => l.length > 0)) {
      const med = (f) => median(list.map(f));
      const steps = Object.fromEntries(Object.keys(list[0]?.steps ?? {}).map((name) => [name, med((l) => l.steps[name] ?? NaN)]));
      const first = med((l) => l['skyscape:first-frame']);
      const whole = steps['view-whole'];
      console.log(`${kind} page, medians of ${list.length} loads, ms after navigation: checked ${med((l) => l['skyscape:checked']).toFixed(0)}, ` +
        `wasm downloaded ${med((l) => l['skyscape:wasm-downloaded']).toFixed(0)}, runtime ${med((l) => l['skyscape:runtime-initialized']).toFixed(0)}, ` +
        `${stepLine(steps)}`);
      console.log(`time to first frame (${kind} page): median ${first.toFixed(0)} ms (goal ${GOAL.firstFrame}: ${first <= GOAL.firstFrame ? 'met' : 'MISSED'}), ` +
        `the default view whole ${whole.toFixed(0)} ms (goal ${GOAL.viewWhole}: ${whole <= GOAL.viewWhole ? 'met' : 'MISSED'}) after navigation, ` +
        `in headless Chromium ${rig.browser.version()}, software WebGL (SwiftShader), ${VIEWPORT.width}x${VIEWPORT.height}, 127.0.0.1`);
    }
    if (options.binary && want('start')) {
      const runs = [];
      for (let i = 0; i < options.loads && !signal.interrupted; ++i) runs.push(await timeDesktop(options.binary, options.timeout * 1000));
      const steps = Object.fromEntries(Object.keys(runs[0] ?? {}).map((name) => [name, median(runs.map((r) => r[name] ?? NaN))]));
      console.log(`desktop binary, medians of ${runs.length} runs, ms after the window system's start: ${stepLine(steps)}`);
    }

    // The erosion filter's cost to the first view: the default view whole with ?erosion=off and
    // on, interleaved loads, the medians and their ratio.
    const covered = { off: [], on: [] };
    for (let i = 0; i < options.loads && !signal.interrupted && want('erosion'); ++i) {
      for (const e of ['off', 'on']) {
        covered[e].push((await timeLoad(launch, rig.isolated.url, options.timeout * 1000, `?erosion=${e}`)).coveredSeconds);
      }
    }
    const coveredMs = (e) => median(covered[e]) * 1000;
    if (want('erosion')) console.log(`erosion and the first view: the default view whole ${coveredMs('off').toFixed(0)} ms after the world began ` +
      `with ?erosion=off, ${coveredMs('on').toFixed(0)} ms with ?erosion=on (x${(coveredMs('on') / coveredMs('off')).toFixed(2)}; ` +
      `medians of ${covered.off.length} loads each: off ${covered.off.map((s) => (s * 1000).toFixed(0)).join(' ')}, ` +
      `on ${covered.on.map((s) => (s * 1000).toFixed(0)).join(' ')})`);

    const frames = Object.fromEntries(SHADOW_QUALITIES.map((q) => [q, []]));
    const last = {};
    for (let round = 0; round < 2 && !signal.interrupted && want('shadows'); ++round) {
      for (const q of SHADOW_QUALITIES) {
        last[q] = await sceneFrame(rig.browser, rig.isolated.url, `${SHADOW_SCENE}&shadows=${q}`, options.timeout * 1000);
        frames[q].push(last[q].recentFrameMs);
      }
    }
    const base = median(frames.off);
    if (want('shadows')) console.log(`shadows in the page (the range, sun low, 30 km view, ${VIEWPORT.width}x${VIEWPORT.height}, paused): frame ms ` +
      SHADOW_QUALITIES.map((q) => `${q} ${frames[q].map((x) => x.toFixed(1)).join(' ')} (median ${median(frames[q]).toFixed(1)}, ` +
        `x${(median(frames[q]) / base).toFixed(2)}; ${last[q].shadowCascades} cascades, ${last[q].shadowDrawCalls} shadow draw calls)`)
        .join(', '));

    const treeFrames = Object.fromEntries(TREE_QUALITIES.map((q) => [q, []]));
    const lastTrees = {};
    for (let round = 0; round < 2 && !signal.interrupted && want('trees'); ++round) {
      for (const q of TREE_QUALITIES) {
        lastTrees[q] = await sceneFrame(rig.browser, rig.isolated.url, `${FOREST_SCENE}&trees=${q}`, options.timeout * 1000);
        treeFrames[q].push(lastTrees[q].recentFrameMs);
      }
    }
    const treeBase = median(treeFrames.off);
    if (want('trees')) console.log(`trees in the page (100 m over a forest, 4 km view, ${VIEWPORT.width}x${VIEWPORT.height}, paused): frame ms ` +
      TREE_QUALITIES.map((q) => `${q} ${treeFrames[q].map((x) => x.toFixed(1)).join(' ')} (median ${median(treeFrames[q]).toFixed(1)}, ` +
        `x${(median(treeFrames[q]) / treeBase).toFixed(2)}; ${lastTrees[q].treeInstances.mesh} meshes, ` +
        `${lastTrees[q].treeInstances.card} cards, ${lastTrees[q].treeTriangles} tree triangles, ${lastTrees[q].drawCalls} draw calls)`)
        .join(', '));
  } catch (e) {
    console.error(`page_bench: ${String(e.message || e).split('Call log:')[0].trim()}`);
    rc = 1;
  } finally {
    await closePageRig(rig);
  }
  return rc;
}

if (process.argv[1] && fs.realpathSync(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const rig = {};
  runProgram({
    script: 'page_bench',
    options: OPTIONS,
    main: (options, signal) => main(options, signal, rig),
    onInterrupt: () => rig.browser?.close().catch(() => {}),  // ends the load under way
  });
}
